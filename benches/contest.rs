//! The contest's two analytic workloads, timed by criterion:
//! - `q1_table`: question 1's full table, all 224 handles (positions and
//!   speeds) at every second of 0..=300 s;
//! - `q2_contact`: question 2's first contact, searched from t = 0.
//!
//! Run with `cargo bench --bench contest`.

use benchdragon::analytic::{first_contact, AnalyticModel, ContactOptions, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::path::Spiral;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn contest(c: &mut Criterion) {
    let path = Spiral::coil_in(0.55);
    let dragon = DragonSpec::contest();
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let head = HeadMotion::new(
        &path,
        HeadSpec {
            q0,
            speed: 1.0,
            integrator: HeadIntegrator::ClosedForm,
            t_min: 0.0,
            t_max: 300.0,
        },
    );
    let model = AnalyticModel::new(&path, &dragon, head);
    let times: Vec<f64> = (0..=300).map(f64::from).collect();

    c.bench_function("q1_table", |b| {
        b.iter(|| {
            let states = model.trajectory(black_box(&times)).unwrap();
            assert_eq!(states.len(), 301);
            states
        })
    });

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
