//! Each contest scene as `run` does it, with its shipped outputs: load the
//! scene, run its study, make every file (table, workbook, summary,
//! pictures, animation) and write the folder. Compare with the compute-only
//! benches in `contest.rs` and `turnaround.rs`: the goal is question 1 in at
//! most 50 ms and every other scene in at most twice its compute plus 30 ms.
//!
//! Run with `cargo bench --bench end_to_end`.

use benchdragon::output::{scene_files, write_report, FileOptions};
use benchdragon::run::run_analytic;
use benchdragon::scene::load_scene;
use criterion::{criterion_group, criterion_main, Criterion};
use std::path::Path;

/// The binary's allocator (see `Cargo.toml`), so that the benches time what `run` does.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn end_to_end(c: &mut Criterion) {
    let out = tempfile::tempdir().expect("a temporary folder");
    let mut group = c.benchmark_group("run");
    group.sample_size(10);
    for name in [
        "q1_coil_in",
        "q2_collision",
        "q3_min_pitch",
        "q4_turnaround",
        "q5_speed_limit",
    ] {
        let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("scenes/{name}.ron"));
        group.bench_function(name, |b| {
            b.iter(|| {
                let scene = load_scene(&file).expect("scene loads");
                let report = run_analytic(&scene).expect("scene runs");
                let options = FileOptions {
                    labels: report.outputs.labels,
                    pictures: report.outputs.pictures,
                    animation: report.outputs.animation,
                };
                let files = scene_files(&report, Some(scene.path.as_ref()), options).expect("files");
                write_report(out.path(), &report.scene, &files).expect("folder written")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, end_to_end);
criterion_main!(benches);
