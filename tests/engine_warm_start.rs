//! The default preset turns rapier's joint warm start off because in rapier
//! 0.36 it does nothing but cost time (`src/engine/adaptive.rs`). This test
//! is the guard on that choice: with it on and off the engine must give the
//! same chain, on the smooth spiral (one sweep) and on the serpentine's
//! lead-in onto its first arc, where the error control raises the sweeps.
//! If a rapier upgrade makes the warm start work, this fails, and the
//! default should be measured again.

use benchdragon::run::run_engine;
use benchdragon::scene::{load_scene, Study};

/// Largest distance (m) between the handles of the two runs over the first
/// `span` (s) of `scene_name`, sampled every second, and the mean sweeps
/// per step of the run with the warm start on.
fn difference(scene_name: &str, span: f64) -> (f64, f64) {
    let p = format!("{}/scenes/{scene_name}.ron", env!("CARGO_MANIFEST_DIR"));
    let mut scene = load_scene(std::path::Path::new(&p)).expect("scene");
    let t0 = scene.times[0];
    scene.times = (0..=span as usize).map(|k| t0 + k as f64).collect();
    scene.t_end = t0 + span;
    if let Study::Trajectory { report_times, .. } | Study::Turnaround { report_times, .. } = &mut scene.study {
        report_times.clear();
    }
    let mut run = |warm: bool| {
        scene.engine.warmstart_joints = warm;
        run_engine(&scene).expect("engine runs")
    };
    let (on, figures) = run(true);
    let (off, _) = run(false);
    let mut d = 0.0f64;
    for (a, b) in on.states.iter().zip(&off.states) {
        for (p, q) in a.position.iter().zip(&b.position) {
            d = d.max((p - q).norm());
        }
    }
    assert_eq!(on.states.len(), off.states.len());
    (d, figures.sweeps.total_sweeps as f64 / figures.steps as f64)
}

/// Measured: 6.4e-15 m (question 1, 5 s) and 5.7e-14 m (serpentine, 12 s),
/// round-off; a warm start that worked would move the chain by the engine's
/// error, 1e-6 m or more (m).
const BOUND: f64 = 1e-12;

#[test]
fn rapier_joint_warm_start_changes_nothing() {
    for (scene, span) in [("q1_coil_in", 5.0), ("formation_serpentine", 12.0)] {
        let (d, sweeps) = difference(scene, span);
        println!("{scene} over {span} s: warm start on vs off {d:.3e} m ({sweeps:.1} sweeps per step)");
        assert!(d < BOUND, "{scene}: warm start moved the chain by {d:.3e} m");
    }
}
