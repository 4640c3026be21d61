//! Where generation time goes, per stage, for one layout (default: the
//! serial upper limb), best of 10 in one process (what `modelgen emit
//! --timings` prints for one run):
//! `cargo run --release -p modelgen --example profile_generation [LAYOUT]`.

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| format!("{}/../generated/layouts/upper_limb_serial.yaml", env!("CARGO_MANIFEST_DIR")));
    let request = modelgen::Request::file(&path, &path);
    let mut best: Vec<(String, f64)> = Vec::new();
    for _ in 0..10 {
        let mut timings = modelgen::Timings::new();
        let text = request.code_with_timings(&mut timings).expect("a valid layout");
        assert!(!text.is_empty());
        for (name, elapsed) in timings.stages() {
            let ms = elapsed.as_secs_f64() * 1e3;
            match best.iter_mut().find(|(n, _)| n == name) {
                Some((_, b)) => *b = b.min(ms),
                None => best.push((name.clone(), ms)),
            }
        }
    }
    println!("{path}: best of 10 [ms]");
    for (name, ms) in best {
        println!("  {name:<24} {ms:>8.2}");
    }
}
