//! How the cost grows with the dragon: 223, 2,000 and 20,000 boards of the
//! contest's sizes (a 3.41 m head, 2.20 m body and tail boards, 0.30 m wide)
//! on the question 1 spiral (pitch 0.55 m, coiling in), head at θ = 32π.
//! Coiling in, the dragon trails outward, where the spiral never ends, so
//! every size fits behind the contest's start: 20,000 boards (33 km of
//! handle spacing) reach θ ≈ 874 rad, the 139th turn.
//!
//! Groups, each parameterised by board count:
//! - `sample`: one analytic sample, chain solve and speeds, warm-started
//!   from the state 1 s earlier (what `trajectory` does per instant);
//! - `min_separation`: the grid broad phase over bounding circles plus the
//!   separating-axis gap of every candidate pair, at one state;
//! - `contact_interval`: the contact search's first certified interval
//!   (`first_contact` over [0, 2] s: two frames, the check at the start,
//!   and every pair whose swept discs meet), before the shift symmetry
//!   applies;
//! - `contact_search_30s`: `first_contact` over [0, 30] s (15 intervals of
//!   2 s): after the first, only the pairs of the first two boards are
//!   certified, so the cost is mostly the 16 chain solves;
//! - `engine_step`: one rapier step of the engine model (223 and 2,000),
//!   default settings (120 Hz, 4 substeps), in the first 60 s of question 1.
//!
//! Run with `cargo bench --bench scale`.

use benchdragon::analytic::{first_contact, min_separation, AnalyticModel, ContactOptions, HeadMotion, HeadSpec};
use benchdragon::chain::ChainState;
use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{EngineModel, EngineSettings};
use benchdragon::path::Spiral;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// Board counts measured.
const SIZES: [usize; 3] = [223, 2_000, 20_000];

/// A dragon of `boards` boards with the contest's board sizes.
fn dragon(boards: usize) -> DragonSpec {
    DragonSpec::standard(3.41, 2.20, 2.20, boards - 2, 0.30, 0.275)
}

fn analytic(c: &mut Criterion) {
    let path = Spiral::coil_in(0.55);
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let mut sample = c.benchmark_group("sample");
    sample.sample_size(20).measurement_time(Duration::from_secs(3));
    for &n in &SIZES {
        let d = dragon(n);
        let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
        let model = AnalyticModel::new(&path, &d, head);
        let warm = model.state(100.0).expect("state at 100 s");
        let mut out = ChainState::default();
        sample.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                model
                    .state_into(black_box(101.0), Some(&warm), &mut out)
                    .expect("state at 101 s");
                black_box(out.speed[n]);
            })
        });
    }
    sample.finish();

    let mut broad = c.benchmark_group("min_separation");
    broad.sample_size(10).measurement_time(Duration::from_secs(3));
    for &n in &SIZES {
        let d = dragon(n);
        let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
        let model = AnalyticModel::new(&path, &d, head);
        let st = model.state(100.0).expect("state at 100 s");
        broad.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| black_box(min_separation(&model, &st, 0.0)))
        });
    }
    broad.finish();

    // The search's first interval, and a search over 30 s.
    for (name, t_end) in [("contact_interval", 2.0), ("contact_search_30s", 30.0)] {
        let mut group = c.benchmark_group(name);
        group.sample_size(10).measurement_time(Duration::from_secs(5));
        for &n in &SIZES {
            let d = dragon(n);
            let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
            let model = AnalyticModel::new(&path, &d, head);
            let opts = ContactOptions {
                t_start: 0.0,
                t_end,
                ..ContactOptions::default()
            };
            group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
                b.iter(|| black_box(first_contact(&model, opts).expect("contact search")))
            });
        }
        group.finish();
    }
}

fn engine(c: &mut Criterion) {
    let path = Spiral::coil_in(0.55);
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let mut group = c.benchmark_group("engine_step");
    group.sample_size(10).measurement_time(Duration::from_secs(5));
    for n in [223, 2_000] {
        let d = dragon(n);
        let build = || {
            let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
            EngineModel::new(&path, &d, head, EngineSettings::default(), 0.0)
        };
        if let Err(e) = build() {
            eprintln!("engine model could not be built for {n} boards: {e}");
            continue;
        }
        // Only the steps are timed; the model is rebuilt (untimed) every
        // 60 s of simulated time, well before the dragon coils in tight.
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter_custom(|iters| {
                let mut model = build().expect("engine model");
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    if model.time() > 60.0 {
                        model = build().expect("engine model");
                    }
                    let start = Instant::now();
                    model.step().expect("engine step");
                    total += start.elapsed();
                }
                total
            })
        });
    }
    group.finish();
}

criterion_group!(benches, analytic, engine);
criterion_main!(benches);
