//! Runs question 2's contact search repeatedly, for profiling:
//! `cargo run --release --example q2_profile -- 20`.

use benchdragon::analytic::{first_contact, AnalyticModel, ContactOptions, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::path::Spiral;

fn main() {
    let reps: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let max_step: f64 = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(2.0);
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
