//! Runs question 1's table repeatedly, for profiling:
//! `cargo run --release --example q1_profile -- 200`.

use benchdragon::analytic::{AnalyticModel, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::path::Spiral;

fn main() {
    let reps: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(200);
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
    let times: Vec<f64> = (0..=300).map(f64::from).collect();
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
