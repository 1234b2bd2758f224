//! Runs question 1's table repeatedly, for profiling:
//! `cargo run --release --example q1_profile -- 200`.

use benchdragon::analytic::AnalyticModel;
use benchdragon::run::head_motion;
use benchdragon::scene::load_scene;

fn main() {
    let reps: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(200);
    // The shipped scene, so that this runs what `run` runs.
    let scene = load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/q1_coil_in.ron"
    )))
    .expect("the shipped scene loads");
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    let times = scene.times.clone();
    let start = std::time::Instant::now();
    let mut sum = 0.0;
    for _ in 0..reps {
        let states = model.trajectory(&times).unwrap();
        sum += states[300].speed[223];
    }
    println!(
        "tail speed {:.9} ; {:.3} ms per table",
        sum / reps as f64,
        start.elapsed().as_secs_f64() * 1e3 / reps as f64
    );
}
