//! Generation time of every shipped layout: YAML text → validated layout →
//! symbolic model → formatted Rust file (what a build script pays).
//!
//! `cargo bench -p modelgen --bench generation`. Target: the full upper-limb
//! kinematics (every point's position, velocity, acceleration, the Jacobians)
//! generated in under 0.05 s; the figures go to BENCHMARKS.md.

#![allow(missing_docs)] // criterion_group! defines undocumented functions

use criterion::{criterion_group, criterion_main, Criterion};
use std::path::PathBuf;

fn generation(c: &mut Criterion) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../generated/layouts");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    files.sort();
    let mut group = c.benchmark_group("generate");
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        group.bench_function(&name, |b| {
            b.iter(|| {
                let layout = modelgen::Layout::from_yaml(&text, &name).unwrap();
                let model = modelgen::Model::new(&layout);
                modelgen::emit::emit_file(&model, &Default::default())
            })
        });
        group.bench_function(format!("{name}/model_only"), |b| {
            let layout = modelgen::Layout::from_yaml(&text, &name).unwrap();
            b.iter(|| modelgen::Model::new(&layout).node_count())
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = generation
}
criterion_main!(benches);
