//! One step of the engine model with the contest's 223-board dragon on the
//! question 1 spiral, at the default and the fast settings.
//!
//! Each iteration is one `EngineModel::step()`: head drive, path-joint
//! re-anchoring, rapier's step and the health checks. The model is built
//! once per settings (at t = 0 s) and stepped on; the benchmark stays well
//! inside the 300 s the question covers.

use benchdragon::analytic::{HeadIntegrator, HeadMotion};
use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{EngineModel, EngineSettings};
use benchdragon::path::Spiral;
use criterion::{criterion_group, criterion_main, Criterion};

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn engine_step(c: &mut Criterion) {
    let path = Spiral::coil_in(0.55);
    let dragon = DragonSpec::contest();
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let mut group = c.benchmark_group("engine_step");
    for (name, settings) in [("default", EngineSettings::default()), ("fast", EngineSettings::fast())] {
        let head = HeadMotion::new(&path, q0, 1.0, HeadIntegrator::ClosedForm, 0.0, 400.0);
        let Ok(mut model) = EngineModel::new(&path, &dragon, head, settings, 0.0) else {
            eprintln!("engine model could not be built for {name}");
            continue;
        };
        group.bench_function(name, |b| {
            b.iter(|| {
                if let Err(e) = model.step() {
                    panic!("engine step failed: {e}");
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, engine_step);
criterion_main!(benches);
