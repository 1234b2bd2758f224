//! Issue 16's `FastestPassage` on the shipped q5 scenes (question 4's
//! path, the head from −100 m to +100 m, limit 2 m/s), timed by criterion;
//! the goal is under 0.5 s each on the 2-core machine:
//! - `q5_fastest_passage`: no acceleration limit;
//! - `fastest_passage_accel`: head acceleration limited to 0.5 m/s².
//!
//! Run with `cargo bench --bench fastest_passage`.

use benchdragon::scene::{load_scene, Study};
use benchdragon::studies::fastest_passage;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn passage(c: &mut Criterion) {
    let mut group = c.benchmark_group("fastest_passage");
    group.sample_size(10);
    for name in ["q5_fastest_passage", "fastest_passage_accel"] {
        let file = format!("{}/scenes/{name}.ron", env!("CARGO_MANIFEST_DIR"));
        let scene = load_scene(std::path::Path::new(&file)).expect("the shipped scene loads");
        let Study::FastestPassage { options } = scene.study.clone() else {
            panic!("{name} is a FastestPassage scene");
        };
        group.bench_function(name, |b| {
            b.iter(|| fastest_passage(&scene.dragon, scene.path.as_ref(), black_box(&options)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, passage);
criterion_main!(benches);
