//! The contest's two analytic workloads, timed by criterion:
//! - `q1_table`: question 1's full table, all 224 handles (positions and
//!   speeds) at every second of 0..=300 s;
//! - `q2_contact`: question 2's first contact, searched from t = 0.
//!
//! Run with `cargo bench --bench contest`.

use benchdragon::analytic::{first_contact, AnalyticModel, ContactOptions};
use benchdragon::run::head_motion;
use benchdragon::scene::load_scene;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn contest(c: &mut Criterion) {
    // The shipped scene, so that this runs what `run` runs.
    let scene = load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/q1_coil_in.ron"
    )))
    .expect("the shipped scene loads");
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    let times = scene.times.clone();

    c.bench_function("q1_table", |b| {
        b.iter(|| {
            let states = model.trajectory(black_box(&times)).unwrap();
            assert_eq!(states.len(), 301);
            states
        })
    });

    let q2 = load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/q2_collision.ron"
    )))
    .expect("the shipped scene loads");
    let model = AnalyticModel::new(q2.path.as_ref(), &q2.dragon, head_motion(&q2));
    c.bench_function("q2_contact", |b| {
        b.iter(|| {
            let contact = first_contact(&model, black_box(ContactOptions::default()))
                .unwrap()
                .unwrap();
            assert_eq!(contact.boards, (0, 8));
            contact.time
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = contest
}
criterion_main!(benches);
