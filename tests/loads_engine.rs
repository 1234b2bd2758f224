//! The engine's carrier forces (rapier's joint impulses and momentum, see
//! `src/engine/loads.rs`) against the analytic inverse dynamics.
//!
//! Contract, question 1, t = 1..30 s, one substep: at 240 Hz the drive force
//! is within 0.2 N of the analytic one (measured 8.8e-2 N; its peak there
//! is 0.90 N) and every rail force within 0.05 N (measured 2.2e-2 N; peak
//! 1.48 N). The difference does not fall with the step: measured drive /
//! rail differences 2.3 / 0.60 N at 120 Hz (a start-up transient in the
//! first 2 s), 0.088 / 0.022 N at 240 Hz, 0.17 / 0.043 N at 480 Hz and
//! 0.26 / 0.066 N at 960 Hz; more Gauss–Seidel sweeps made it larger
//! (240 Hz with 8 / 32 sweeps: 0.42 / 2.3 N). It is the solver's ringing
//! and position correction, which the boards' motion hardly shows (the
//! handles stay within microns of the analytic ones) but the forces, being
//! second derivatives, do. A mean over ±0.25 s changed it by 15 %.
//! With more than one substep rapier's stored impulses are not the step's
//! force, so the engine refuses to report loads.

use benchdragon::analytic::{loads_at, AnalyticModel, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{EngineError, EngineModel, EngineSettings};
use benchdragon::path::Spiral;

fn setup() -> (Spiral, DragonSpec, HeadMotion) {
    let path = Spiral::coil_in(0.55);
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let head = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
    (path, DragonSpec::contest(), head)
}

#[test]
fn engine_forces_stay_within_the_measured_bound_of_the_analytic_ones_on_question_one() {
    let (path, dragon, head) = setup();
    let model = AnalyticModel::new(&path, &dragon, head.clone());
    let settings = EngineSettings {
        step_hz: 240.0,
        substeps: 1,
        ..EngineSettings::default()
    };
    let mut engine = EngineModel::new(&path, &dragon, head, settings, 0.0).unwrap();
    let times: Vec<f64> = (0..=30).map(f64::from).collect();
    let (states, loads) = engine.run_with_loads(&times, 0.0).unwrap();
    assert_eq!(states.len(), 31);
    assert_eq!(loads.len(), 30, "no record before the first step");
    let (mut drive, mut rail) = (0.0_f64, 0.0_f64);
    for l in &loads {
        let a = &loads_at(&model, &model.state(l.t).unwrap())[0];
        drive = drive.max((a.force[0] - l.force[0]).norm());
        for i in 1..a.force.len() {
            rail = rail.max((a.force[i] - l.force[i]).norm());
        }
    }
    eprintln!("engine vs analytic, 240 Hz x 1 substep: drive {drive:.3e} N, rail {rail:.3e} N");
    assert!(drive < 0.2 && rail < 0.05, "drive {drive} N, rail {rail} N");
}

#[test]
fn the_engine_refuses_loads_with_more_than_one_substep() {
    let (path, dragon, head) = setup();
    let mut engine = EngineModel::new(&path, &dragon, head, EngineSettings::default(), 0.0).unwrap();
    match engine.run_with_loads(&[1.0], 0.0) {
        Err(EngineError::InvalidSetting { field, .. }) => assert_eq!(field, "substeps"),
        other => panic!("expected a refusal, got {other:?}"),
    }
}

#[test]
fn the_load_comparison_finds_the_largest_differences_and_skips_unmatched_instants() {
    use benchdragon::chain::{CarrierLoads, CurvatureSide};
    use benchdragon::compare::compare_loads;
    use nalgebra::Vector2;
    let rec = |t: f64, side, f: [[f64; 2]; 3]| CarrierLoads {
        t,
        side,
        force: f.iter().map(|v| Vector2::new(v[0], v[1])).collect(),
    };
    let analytic = [
        rec(0.0, CurvatureSide::At, [[1.0, 0.0], [0.0, 2.0], [0.0, 1.0]]),
        rec(1.0, CurvatureSide::Before, [[1.0, 0.0], [0.0, 2.0], [0.0, 1.0]]),
        rec(1.0, CurvatureSide::After, [[5.0, 0.0], [0.0, 2.0], [0.0, 1.0]]),
    ];
    let engine = [
        rec(1.0, CurvatureSide::At, [[4.5, 0.0], [0.0, 2.0], [0.0, 1.25]]),
        rec(2.0, CurvatureSide::At, [[9.0, 9.0], [9.0, 9.0], [9.0, 9.0]]),
    ];
    let c = compare_loads(&analytic, &engine);
    assert_eq!(c.per_time.len(), 1, "t = 2 has no analytic record");
    // The nearer side (after) counts: drive 0.5 N, rail 0.25 N at handle 2.
    assert_eq!(c.max_drive, (0.5, 1.0));
    assert_eq!(c.max_rail, (0.25, 2, 1.0));
    assert_eq!((c.peak_drive, c.peak_rail), (5.0, 2.0));
    assert!(c.csv().starts_with("t,drive_error,rail_error,rail_handle\n1,0.5"));
}
