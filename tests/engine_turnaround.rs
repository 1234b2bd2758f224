//! The engine model through question 4's turnaround, at its default settings.
//!
//! Contract: from t = −3 s (head on the coil-in spiral) to t = 16 s, which
//! takes the head onto the S-curve's first arc (t = 0), across the joint of
//! the two arcs (t ≈ 9.08 s, where the curvature jumps from +1/3.005 to
//! −1/1.503 1/m) and past the speed-ratio peak (t ≈ 14.5 s), the engine
//! runs without stopping, its joints stay closed and its handles on the path
//! far inside the run's tolerances, and it stays within a bound of the
//! analytic model of about three times the error measured at the defaults.
//! That error (2.7e-3 m at the tail) is far above the issue's
//! 1e-4 m goal: the chain is stretched along the path by unconverged hinge
//! rows (`src/engine/adaptive.rs`); the bound guards against it growing.

use benchdragon::compare::{compare_states, locate};
use benchdragon::run::{run_analytic, run_engine};
use benchdragon::scene::{load_scene, Study};

/// About three times the largest position error measured at the defaults
/// (2.71e-3 m, at the tail at t = 15 s) (m).
const BOUND_POSITION: f64 = 8e-3;
/// About three times the largest speed error measured at the defaults
/// (0.137 m/s, at the tail at t = 13 s) (m/s).
const BOUND_SPEED: f64 = 0.4;

#[test]
fn the_engine_follows_the_turnaround_across_both_arcs() {
    let p = format!("{}/scenes/q4_turnaround.ron", env!("CARGO_MANIFEST_DIR"));
    let mut scene = load_scene(std::path::Path::new(&p)).expect("scene");
    scene.times = (-3..=16).map(f64::from).collect();
    scene.t_end = 16.0;
    if let Study::Turnaround { report_times, .. } = &mut scene.study {
        report_times.clear();
    }
    let analytic = run_analytic(&scene).expect("analytic");
    let (engine, figures) = run_engine(&scene).expect("the engine runs through the turnaround");
    let c = compare_states(&analytic.states, &engine.states);
    let worst = c.worst_position.expect("rows");
    let site = locate(scene.path.as_ref(), &analytic.states, &worst, worst.position_error).expect("site");
    println!(
        "q4 −3..16 s: max position error {:.3e} m at {site:?}, speed {:.3e} m/s, joint {:.3e} m, path {:.3e} m, {:?}",
        c.max_position_error, c.max_speed_error, figures.max_joint_error, figures.max_path_error, figures.sweeps
    );
    assert_eq!(c.per_time.len(), 20);
    assert!(c.max_position_error < BOUND_POSITION, "{:.3e} m", c.max_position_error);
    assert!(c.max_speed_error < BOUND_SPEED, "{:.3e} m/s", c.max_speed_error);
    assert!(
        figures.max_joint_error < 1e-3 / 2.0,
        "joint {:.3e} m",
        figures.max_joint_error
    );
    assert!(
        figures.max_path_error < 1e-3 / 2.0,
        "path {:.3e} m",
        figures.max_path_error
    );
    assert!(
        figures.sweeps.raised_steps > 0,
        "the error control never raised the sweeps"
    );
}
