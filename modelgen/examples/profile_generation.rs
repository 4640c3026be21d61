//! Where generation time goes, per stage, for one layout (default: the
//! serial upper limb): `cargo run --release -p modelgen --example profile_generation [LAYOUT]`.

use std::time::Instant;

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| format!("{}/../generated/layouts/upper_limb_serial.yaml", env!("CARGO_MANIFEST_DIR")));
    let text = std::fs::read_to_string(&path).expect("layout file");
    let mut best = [f64::INFINITY; 5];
    for _ in 0..10 {
        let t0 = Instant::now();
        let layout = modelgen::Layout::from_yaml(&text, &path).expect("valid layout");
        let t1 = Instant::now();
        let model = modelgen::Model::new(&layout);
        let t2 = Instant::now();
        let tokens = modelgen::emit::emit_tokens(&model, &Default::default());
        let t3 = Instant::now();
        let file: syn::File = syn::parse2(tokens).expect("valid Rust");
        let t4 = Instant::now();
        let text = prettyplease::unparse(&file);
        let t5 = Instant::now();
        assert!(!text.is_empty());
        for (k, d) in [t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4].iter().enumerate() {
            best[k] = best[k].min(d.as_secs_f64());
        }
    }
    println!(
        "{path}: best of 10 [ms]: validate {:.2}, model {:.2}, tokens {:.2}, parse {:.2}, format {:.2}",
        best[0] * 1e3,
        best[1] * 1e3,
        best[2] * 1e3,
        best[3] * 1e3,
        best[4] * 1e3
    );
}
