//! Times each writer of a scene's outputs in process, the best of N runs
//! (robust on a loaded machine):
//! `cargo run --release --example writer_times -- scenes/q1_coil_in.ron 10`.

use benchdragon::output::{report_animation, report_pictures, trajectory_csv, trajectory_workbook, ImageFormat};
use std::time::Instant;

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
    let (csv, csv_bytes) = best(reps, || trajectory_csv(&report));
    let (xlsx, xlsx_bytes) = best(reps, || trajectory_workbook(&report, report.outputs.labels).unwrap());
    let (pics, pictures) = best(reps, || {
        report_pictures(&report, Some(scene.path.as_ref()), ImageFormat::Svg).unwrap()
    });
    let (anim, html) = best(reps, || report_animation(&report, Some(scene.path.as_ref())).unwrap());
    println!("best of {reps} (ms): load {load:.1}, run {run:.1}, csv {csv:.1}, xlsx {xlsx:.1}, svg pictures {pics:.1}, animation {anim:.1}");
    println!(
        "sizes (bytes): csv {}, xlsx {}, animation {}",
        csv_bytes.len(),
        xlsx_bytes.len(),
        html.len()
    );
    for (n, b) in &pictures {
        println!("  {n}: {} bytes", b.len());
    }
}
