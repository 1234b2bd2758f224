//! Steps the engine model of a shipped scene at its default settings, for
//! profiling one step (`valgrind --tool=callgrind`, `perf`):
//! `cargo run --release --example engine_profile -- q1_coil_in 0 600`
//! builds question 1 at t = 0 s and takes 600 steps. Prints the steps taken,
//! the mean sweeps per substep and the CPU time per step.

use benchdragon::engine::EngineModel;
use benchdragon::run::head_motion;
use benchdragon::scene::load_scene;

/// The binary's allocator (see `Cargo.toml`), so that this profiles what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let mut args = std::env::args().skip(1);
    let stem = args.next().unwrap_or_else(|| "q1_coil_in".into());
    let t_start: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let steps: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(600);
    let file = format!("{}/scenes/{stem}.ron", env!("CARGO_MANIFEST_DIR"));
    let scene = match load_scene(std::path::Path::new(&file)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let mut model = match EngineModel::new(
        scene.path.as_ref(),
        &scene.dragon,
        head_motion(&scene),
        scene.engine,
        t_start,
    ) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let start = std::time::Instant::now();
    for _ in 0..steps {
        if let Err(e) = model.step() {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
    let elapsed = start.elapsed().as_secs_f64();
    let sweeps = model.sweep_stats();
    println!(
        "{stem}: {} steps to t = {:.3} s, {:.2} sweeps per substep, {:.1} µs per step",
        model.steps(),
        model.time(),
        sweeps.total_sweeps as f64 / model.steps().max(1) as f64,
        elapsed * 1e6 / steps.max(1) as f64
    );
}
