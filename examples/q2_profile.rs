//! Runs question 2's contact search repeatedly, for profiling:
//! `cargo run --release --example q2_profile -- 20`.

use benchdragon::analytic::{first_contact, AnalyticModel, ContactOptions};
use benchdragon::run::head_motion;
use benchdragon::scene::load_scene;

fn main() {
    let reps: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let max_step: f64 = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(2.0);
    // The shipped scene, so that this runs what `run` runs.
    let scene = load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/q2_collision.ron"
    )))
    .expect("the shipped scene loads");
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    let start = std::time::Instant::now();
    let mut last = None;
    for _ in 0..reps {
        last = first_contact(
            &model,
            ContactOptions {
                max_step,
                ..ContactOptions::default()
            },
        )
        .unwrap();
    }
    let c = last.unwrap();
    println!(
        "contact {:.9} s boards {:?} steps {} ; {:.2} ms per search",
        c.time,
        c.boards,
        c.steps,
        start.elapsed().as_secs_f64() * 1e3 / reps as f64
    );
}
