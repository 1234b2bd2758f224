//! Times each writer of a scene's outputs in process, the best of N runs
//! (robust on a loaded machine), and all of them made together as `run`
//! makes them (`scene_files`):
//! `cargo run --release --example writer_times -- scenes/q1_coil_in.ron 10`.

use benchdragon::output::{
    contact_workbook, report_animation, report_pictures, scene_files, trajectory_csv, trajectory_workbook, FileOptions,
    ImageFormat,
};
use std::time::Instant;

/// The binary's allocator (see `Cargo.toml`), so that the times are `run`'s.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn best<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..reps {
        let t = Instant::now();
        let v = f();
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        out = Some(v);
    }
    (best, out.expect("reps > 0"))
}

fn main() {
    let file = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "scenes/q1_coil_in.ron".into());
    let reps: usize = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10)
        .max(1);
    let (load, scene) = best(reps, || {
        benchdragon::scene::load_scene(std::path::Path::new(&file)).unwrap()
    });
    let (run, report) = best(reps, || benchdragon::run::run_analytic(&scene).unwrap());
    let labels = report.outputs.labels;
    let (csv, csv_bytes) = best(reps, || trajectory_csv(&report));
    // The scene's own workbook: the one-instant sheet of a contact, else
    // the positions and speeds.
    let (xlsx, xlsx_bytes) = best(reps, || match &report.contact {
        Some(c) => contact_workbook(&report.dragon, &c.state, labels, report.outputs.xlsx_decimals).unwrap(),
        None => trajectory_workbook(&report, labels).unwrap(),
    });
    let (pics, pictures) = best(reps, || {
        report_pictures(&report, Some(scene.path.as_ref()), ImageFormat::Svg).unwrap()
    });
    let (anim, html) = best(reps, || report_animation(&report, Some(scene.path.as_ref())).unwrap());
    let options = FileOptions {
        labels,
        pictures: report.outputs.pictures,
        animation: report.outputs.animation,
    };
    let (all, files) = best(reps, || {
        scene_files(&report, Some(scene.path.as_ref()), options).unwrap()
    });
    println!(
        "best of {reps} (ms): load {load:.1}, run {run:.1}, csv {csv:.1}, xlsx {xlsx:.1}, svg pictures {pics:.1}, \
         animation {anim:.1}; all the scene's files together {all:.1}"
    );
    println!(
        "sizes (bytes): csv {}, xlsx {}, animation {}, {} files {}",
        csv_bytes.len(),
        xlsx_bytes.len(),
        html.len(),
        files.len(),
        files.iter().map(|(_, b)| b.len()).sum::<usize>()
    );
    for (n, b) in &pictures {
        println!("  {n}: {} bytes", b.len());
    }
}
