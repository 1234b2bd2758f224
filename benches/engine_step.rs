//! The engine model's cost: one step of the contest's 223-board dragon on
//! the question 1 spiral (default and fast settings), and the whole engine
//! runs the speed goals name: the 300 s of question 1 (goal ≤ 5 s) and the
//! 200 s of question 4 (goal ≤ 10 s), both at the default settings.
//!
//! `engine_step/turnaround_32_sweeps` times the step that dominates
//! question 4: on the S-curve at 32 Gauss–Seidel sweeps per substep.
//!
//! The step bench times 600 steps (5 s of simulated time) on a model built
//! afresh, untimed, for each iteration, and reports the time per step:
//! stepped on for ever, the head would reach the spiral's centre (at 60 Hz
//! after about 442 s) and the model would stop.

use benchdragon::analytic::{HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{EngineError, EngineModel, EngineSettings};
use benchdragon::path::Spiral;
use benchdragon::run::{head_motion, run_engine};
use benchdragon::scene::load_scene;
use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkGroup, Criterion, Throughput};
use std::time::Duration;

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// Steps per timed iteration: 5 s of simulated time at 120 Hz.
const STEPS: u64 = 600;

fn engine_step(c: &mut Criterion) {
    let path = Spiral::coil_in(0.55);
    let dragon = DragonSpec::contest();
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let mut group = c.benchmark_group("engine_step");
    group.throughput(Throughput::Elements(STEPS));
    for (name, settings) in [("default", EngineSettings::default()), ("fast", EngineSettings::fast())] {
        let build = || {
            let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
            EngineModel::new(&path, &dragon, head, settings, 0.0)
        };
        if let Err(e) = build() {
            eprintln!("engine model could not be built for {name}: {e}");
            continue;
        }
        bench_steps(&mut group, name, &build, STEPS);
    }
    group.finish();
}

/// Benches `steps` engine steps as `name`; each iteration steps a fresh
/// model from `build`, built untimed.
fn bench_steps<'p>(
    group: &mut BenchmarkGroup<'_, WallTime>,
    name: &str,
    build: &dyn Fn() -> Result<EngineModel<'p>, EngineError>,
    steps: u64,
) {
    group.bench_function(name, |b| {
        b.iter_batched(
            || build().expect("engine model"),
            |mut model| {
                for _ in 0..steps {
                    model.step().expect("engine step");
                }
                model
            },
            BatchSize::PerIteration,
        )
    });
}

/// One engine step on question 4's S-curve at the most sweeps the error
/// control uses (32 per substep), which it holds from the turnaround on:
/// about half of question 4's 24,000 steps are these, and they take about
/// four fifths of its instructions (8.8 M each against 2.0 M at one
/// sweep). 120 steps (1 s) from t = 5 s, on a model built afresh, untimed,
/// for each iteration.
fn engine_step_turnaround(c: &mut Criterion) {
    const TURN_STEPS: u64 = 120;
    let file = format!("{}/scenes/q4_turnaround.ron", env!("CARGO_MANIFEST_DIR"));
    let scene = match load_scene(std::path::Path::new(&file)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("q4_turnaround: {e}");
            return;
        }
    };
    let settings = EngineSettings {
        pgs_iterations: scene.engine.max_pgs_iterations,
        ..scene.engine
    };
    let build = || EngineModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene), settings, 5.0);
    if let Err(e) = build() {
        eprintln!("engine model could not be built for the turnaround: {e}");
        return;
    }
    let mut group = c.benchmark_group("engine_step");
    group.throughput(Throughput::Elements(TURN_STEPS));
    bench_steps(&mut group, "turnaround_32_sweeps", &build, TURN_STEPS);
    group.finish();
}

/// One whole engine run of a scene in `scenes/` at its default settings.
fn engine_runs(c: &mut Criterion) {
    let mut group = c.benchmark_group("engine_run");
    group.sample_size(10).measurement_time(Duration::from_secs(60));
    for (name, stem) in [("q1_300s", "q1_coil_in"), ("q4_200s", "q4_turnaround")] {
        let file = format!("{}/scenes/{stem}.ron", env!("CARGO_MANIFEST_DIR"));
        let mut scene = match load_scene(std::path::Path::new(&file)) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{stem}: {e}");
                continue;
            }
        };
        // The trajectory only: question 4's shortening study is analytic.
        if let benchdragon::scene::Study::Turnaround { report_times, .. } = &mut scene.study {
            report_times.clear();
        }
        group.bench_function(name, |b| {
            b.iter(|| {
                if let Err(e) = run_engine(&scene) {
                    panic!("{stem}: {e}");
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, engine_step, engine_step_turnaround, engine_runs);
criterion_main!(benches);
