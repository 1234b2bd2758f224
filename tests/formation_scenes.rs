//! Every formation scene in `scenes/` runs in both models: the analytic
//! model over the scene's span with every chord equal to its spacing, and the
//! engine model at its default settings over the first 30 s (45 s for the
//! double spiral, whose head starts 30 m before its S-curve), which take the
//! chain over curvature jumps (the serpentine's first arc and its first
//! reversal at about 25 s, the double spiral's S-curve arcs, the spline's
//! biarc joints; the figure of eight's radius-60 m circles), close to the
//! analytic model. Each bound is about three times the error measured at
//! the defaults (in the README's engine table); where curvature jumps, the
//! engine is short of the 1e-4 m goal because rapier's Gauss–Seidel
//! sweeps leave the hinge rows unconverged (see `src/engine/adaptive.rs`).

use benchdragon::compare::compare_states;
use benchdragon::run::{run_analytic, run_engine};
use benchdragon::scene::load_scene;

fn check(name: &str, span: f64, engine_tol: f64, speed_tol: f64) {
    let p = format!("{}/scenes/{name}.ron", env!("CARGO_MANIFEST_DIR"));
    let mut scene = load_scene(std::path::Path::new(&p)).unwrap();
    let report = run_analytic(&scene).unwrap_or_else(|e| panic!("{name}: {e}"));
    for st in &report.states {
        for (k, &l) in scene.dragon.spacings().iter().enumerate() {
            let d = (st.position[k] - st.position[k + 1]).norm();
            assert!((d - l).abs() < 1e-9, "{name}: board {k} chord {d} at t = {}", st.t);
        }
    }
    let t0 = scene.times[0];
    scene.times.retain(|&t| t <= t0 + span);
    if let benchdragon::scene::Study::Trajectory { report_times, .. } = &mut scene.study {
        report_times.clear();
    }
    let analytic = run_analytic(&scene).unwrap();
    let (engine, figures) = run_engine(&scene).unwrap_or_else(|e| panic!("{name}: {e}"));
    let c = compare_states(&analytic.states, &engine.states);
    println!(
        "{name}: first {span} s, max position error {:.3e} m at {:?}, speed {:.3e} m/s, joint {:.3e} m, {:?}",
        c.max_position_error,
        c.worst_position.map(|r| (r.t, r.handle)),
        c.max_speed_error,
        figures.max_joint_error,
        figures.sweeps
    );
    assert_eq!(c.per_time.len(), scene.times.len());
    assert!(
        c.max_position_error < engine_tol,
        "{name}: engine {:.3e} m off",
        c.max_position_error
    );
    assert!(
        c.max_speed_error < speed_tol,
        "{name}: engine speeds {:.3e} m/s off",
        c.max_speed_error
    );
    assert!(
        figures.max_joint_error < 1e-3,
        "{name}: joint error {:.3e} m",
        figures.max_joint_error
    );
}

#[test]
fn the_circle_runs_in_both_models() {
    // Measured 4.3e-8 m, 2.0e-6 m/s.
    check("formation_circle", 30.0, 1.5e-7, 6e-6);
}

#[test]
fn the_figure_of_eight_runs_in_both_models() {
    // Measured 1.56e-4 m, 2.9e-3 m/s.
    check("formation_figure_eight", 30.0, 5e-4, 1e-2);
}

#[test]
fn the_serpentine_runs_in_both_models() {
    // Measured 2.5e-4 m, 4.4e-3 m/s (the first reversal at about 25 s).
    check("formation_serpentine", 30.0, 8e-4, 1.5e-2);
}

#[test]
fn the_double_spiral_runs_in_both_models() {
    // The head starts 30 m before the S-curve: 45 s take it over both arcs.
    // Measured 6.7e-4 m, 1.2e-2 m/s.
    check("formation_double_spiral", 45.0, 2e-3, 4e-2);
}

#[test]
fn the_spline_runs_in_both_models() {
    // Measured 1.43e-4 m, 2.8e-3 m/s.
    check("formation_spline", 30.0, 5e-4, 1e-2);
}

#[test]
fn the_speed_profile_scene_runs_in_both_models() {
    // Measured 7.2e-5 m, 5.5e-4 m/s (8.2e-7 m at constant speed: the
    // engine's error under an accelerating head, tests/head_profile.rs).
    check("formation_speed_profile", 30.0, 2e-4, 2e-3);
}
