//! The default preset turns rapier's joint warm start off because in rapier
//! 0.36 it does nothing but cost time (`src/engine/adaptive.rs`). This test
//! is the guard on that choice: with it on and off the engine must give the
//! same chain, on the smooth spiral (one sweep) and on the serpentine's
//! lead-in onto its first arc, where the error control raises the sweeps.
//! If a rapier upgrade makes the warm start work, this fails, and the
//! default should be measured again.

use benchdragon::engine::{EngineModel, EngineSettings};
use benchdragon::run::head_motion;
use benchdragon::scene::load_scene;

/// Largest distance (m) between the handles of the two runs at `t_end` (s),
/// and the sweeps of the run with the warm start on.
fn difference(scene_name: &str, t_end: f64) -> (f64, u64) {
    let p = format!("{}/scenes/{scene_name}.ron", env!("CARGO_MANIFEST_DIR"));
    let scene = load_scene(std::path::Path::new(&p)).expect("scene");
    let run = |warm: bool| {
        let settings = EngineSettings {
            warmstart_joints: warm,
            ..scene.engine
        };
        let mut m = EngineModel::new(
            scene.path.as_ref(),
            &scene.dragon,
            head_motion(&scene),
            settings,
            scene.times[0],
        )
        .expect("engine");
        m.advance_to(scene.times[0] + t_end).expect("runs");
        (m.state(), m.sweep_stats().total_sweeps)
    };
    let ((on, sweeps), (off, _)) = (run(true), run(false));
    let d = on
        .position
        .iter()
        .zip(&off.position)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    (d, sweeps)
}

/// Measured: 5.7e-15 m (question 1, 5 s) and 3.2e-14 m (serpentine, 12 s),
/// round-off; a warm start that worked would move the chain by the engine's
/// error, 1e-6 m or more (m).
const BOUND: f64 = 1e-12;

#[test]
fn rapier_joint_warm_start_changes_nothing() {
    for (scene, span) in [("q1_coil_in", 5.0), ("formation_serpentine", 12.0)] {
        let (d, sweeps) = difference(scene, span);
        println!("{scene} over {span} s: warm start on vs off {d:.3e} m ({sweeps} sweeps)");
        assert!(d < BOUND, "{scene}: warm start moved the chain by {d:.3e} m");
    }
}
