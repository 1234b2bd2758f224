//! Every formation scene in `scenes/` runs in both models: the analytic
//! model over the scene's span with every chord equal to its spacing, and the
//! engine model over its first 10 s close to the analytic model. "Close" is
//! 1e-3 m where the path's curvature is continuous; where it jumps (the
//! figure of eight's meeting point, the serpentine's reversals, the
//! S-turn's arcs) the engine's handle prediction, from the previous step's
//! acceleration, lags and the error is measured at up to 5.5e-3 m with the
//! full dragon at 120 Hz (the serpentine's 8 m half circles): a known limit
//! of the engine model, stated in the README, that these bounds hold it to.

use benchdragon::compare::compare_states;
use benchdragon::run::{run_analytic, run_engine};
use benchdragon::scene::load_scene;

fn check(name: &str, engine_tol: f64) {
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
    scene.times.retain(|&t| t <= t0 + 10.0);
    if let benchdragon::scene::Study::Trajectory { report_times, .. } = &mut scene.study {
        report_times.clear();
    }
    let analytic = run_analytic(&scene).unwrap();
    let (engine, figures) = run_engine(&scene).unwrap_or_else(|e| panic!("{name}: {e}"));
    let c = compare_states(&analytic.states, &engine.states);
    assert_eq!(c.per_time.len(), scene.times.len());
    assert!(
        c.max_position_error < engine_tol,
        "{name}: engine {:.3e} m off",
        c.max_position_error
    );
    assert!(
        figures.max_joint_error < 1e-3,
        "{name}: joint error {:.3e} m",
        figures.max_joint_error
    );
}

#[test]
fn the_circle_runs_in_both_models() {
    check("formation_circle", 1e-6);
}

#[test]
fn the_figure_of_eight_runs_in_both_models() {
    check("formation_figure_eight", 1e-3);
}

#[test]
fn the_serpentine_runs_in_both_models() {
    check("formation_serpentine", 1e-2);
}

#[test]
fn the_double_spiral_runs_in_both_models() {
    check("formation_double_spiral", 1e-2);
}

#[test]
fn the_spline_runs_in_both_models() {
    check("formation_spline", 1e-3);
}
