//! The engine's carrier forces (rapier's joint impulses and momentum, see
//! `src/engine/loads.rs`) against the analytic inverse dynamics.
//!
//! Contract, question 1, one substep, the error control's sweeps:
//! - a single step's force differs from the analytic one by the solver's
//!   ringing, whose amplitude does not fall with the step (measured at
//!   240 / 960 Hz over 30 s: drive 0.088 / 0.26 N, rail 0.022 / 0.065 N;
//!   the analytic peaks there are 0.90 N and 1.48 N);
//! - through the triangular window of half-width 4·N steps
//!   (`EngineModel::ringing_period`) the difference falls about as the step:
//!   measured here at 240 / 480 / 960 Hz over the samples whose window
//!   lies inside t = 0..30 s (drive, largest rail force), see
//!   `MEASURED_WINDOWED`; the bounds are three times those, and 960 Hz must
//!   be at least twice as close as 240 Hz.
//!
//! On the turnaround (480 Hz) the engine's window means follow the
//! analytic forces averaged over the same window within 3.1 % of the
//! largest force, up the rise to the near-divergence at t = 12.86 s.
//!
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

/// Largest drive and rail force differences (N) between the engine at
/// `step_hz` × 1 substep and the analytic model, at the whole seconds of
/// 1..=30 s whose window of half-width `half_width` (s) lies inside the run
/// (all of them for 0).
fn differences(step_hz: f64, half_width: Option<f64>) -> (f64, f64) {
    let (path, dragon, head) = setup();
    let model = AnalyticModel::new(&path, &dragon, head.clone());
    let settings = EngineSettings {
        step_hz,
        substeps: 1,
        ..EngineSettings::default()
    };
    let mut engine = EngineModel::new(&path, &dragon, head, settings, 0.0).unwrap();
    let h = half_width.unwrap_or_else(|| engine.ringing_period());
    let times: Vec<f64> = (0..=30).map(f64::from).collect();
    let (states, loads) = engine.run_with_loads(&times, h).unwrap();
    assert_eq!(states.len(), 31);
    // Windows of overlapping samples each get a record; with h = 0 the
    // start has none (no step ends there).
    assert_eq!(loads.len(), if h > 0.0 { 31 } else { 30 });
    let (mut drive, mut rail) = (0.0_f64, 0.0_f64);
    let inside: Vec<_> = loads.iter().filter(|l| l.t >= h && l.t <= 30.0 - h).collect();
    assert!(inside.len() >= 20, "{} samples inside the run", inside.len());
    for l in inside {
        let a = &loads_at(&model, &model.state(l.t).unwrap())[0];
        drive = drive.max((a.force[0] - l.force[0]).norm());
        for i in 1..a.force.len() {
            rail = rail.max((a.force[i] - l.force[i]).norm());
        }
    }
    eprintln!("engine vs analytic, {step_hz} Hz, half-width {h:.3} s: drive {drive:.3e} N, rail {rail:.3e} N");
    (drive, rail)
}

/// Measured (drive, rail) differences (N) through the window at 240, 480
/// and 960 Hz.
const MEASURED_WINDOWED: [(f64, f64, f64); 3] = [
    (240.0, 4.62e-2, 1.21e-2),
    (480.0, 2.93e-2, 7.46e-3),
    (960.0, 1.17e-2, 3.06e-3),
];

#[test]
fn a_single_steps_force_carries_the_solvers_ringing() {
    let (drive, rail) = differences(240.0, Some(0.0));
    // Measured 8.8e-2 N and 2.2e-2 N: the ringing's amplitude, not a
    // discretisation error.
    assert!(drive < 0.2 && rail < 0.05, "drive {drive} N, rail {rail} N");
}

#[test]
fn through_the_ringing_window_the_engine_forces_approach_the_analytic_ones_as_the_step_shrinks() {
    let mut found = Vec::new();
    for &(hz, drive_measured, rail_measured) in &MEASURED_WINDOWED {
        let (drive, rail) = differences(hz, None);
        assert!(
            drive < 3.0 * drive_measured && rail < 3.0 * rail_measured,
            "{hz} Hz: drive {drive} N (measured {drive_measured}), rail {rail} N (measured {rail_measured})"
        );
        found.push((drive, rail));
    }
    let (coarse, fine) = (found[0], found[2]);
    assert!(
        fine.0 < 0.5 * coarse.0 && fine.1 < 0.5 * coarse.1,
        "240 Hz {coarse:?}, 960 Hz {fine:?}"
    );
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

/// The analytic forces at `t` (s) averaged as the engine averages its own:
/// the triangle of half-width `h` (s), each handle's force in the frame of
/// the board carrying it, turned back with that board at `t` (midpoint rule
/// on `m` points).
fn analytic_window_mean(model: &AnalyticModel<'_>, t: f64, h: f64, m: usize) -> Vec<nalgebra::Vector2<f64>> {
    use nalgebra::{Rotation2, Vector2};
    let angles = |st: &benchdragon::chain::ChainState| -> Vec<f64> {
        (0..st.position.len())
            .map(|i| {
                let k = i.saturating_sub(1);
                let d = st.position[k] - st.position[k + 1];
                d.y.atan2(d.x)
            })
            .collect()
    };
    let mut acc: Vec<Vector2<f64>> = Vec::new();
    let mut weight = 0.0;
    for j in 0..m {
        let tau = t - h + (j as f64 + 0.5) * 2.0 * h / m as f64;
        let w = 1.0 - (tau - t).abs() / h;
        let st = model.state(tau).unwrap();
        let loads = loads_at(model, &st);
        let l = loads.last().unwrap();
        acc.resize(l.force.len(), Vector2::zeros());
        for ((a, f), an) in acc.iter_mut().zip(&l.force).zip(angles(&st)) {
            *a += Rotation2::new(-an) * f * w;
        }
        weight += w;
    }
    let st = model.state(t).unwrap();
    acc.iter()
        .zip(angles(&st))
        .map(|(a, an)| Rotation2::new(an) * (a / weight))
        .collect()
}

#[test]
fn on_the_turnaround_the_engines_window_means_follow_the_analytic_ones_up_the_near_divergence() {
    use benchdragon::run::head_motion;
    use benchdragon::scene::load_scene;
    let scene = load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/loads_q4.ron"
    )))
    .unwrap();
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    // The scene's 480 Hz x 1 substep, started on the analytic chain at
    // t = 8 s, run to 14 s: the windows (h = 1.86 s) of t = 10, 11 and 12 s
    // lie inside, the last reaching past the 21 kN peak at t = 12.863 s.
    let mut engine = EngineModel::new(
        scene.path.as_ref(),
        &scene.dragon,
        head_motion(&scene),
        scene.engine,
        8.0,
    )
    .unwrap();
    let h = engine.ringing_period();
    let (_, loads) = engine.run_with_loads(&[10.0, 11.0, 12.0, 14.0], h).unwrap();
    let mut worst = 0.0_f64;
    for l in loads.iter().filter(|l| l.t <= 12.0) {
        let a = analytic_window_mean(&model, l.t, h, 2000);
        let scale = a.iter().map(|f| f.norm()).fold(0.0, f64::max);
        let diff = a.iter().zip(&l.force).map(|(a, e)| (a - e).norm()).fold(0.0, f64::max);
        eprintln!(
            "t = {} s: drive {:.1} N (analytic window mean {:.1} N), largest difference {diff:.1} N of {scale:.1} N",
            l.t,
            l.force[0].norm(),
            a[0].norm()
        );
        worst = worst.max(diff / scale);
    }
    // Measured 3.1e-2 (t = 12 s; 5.6e-3 at 10 s, 1.9e-2 at 11 s); at 960 Hz
    // (h = 0.93 s) 2.5e-2, 1.5e-3 and 3.7e-4.
    assert!(worst < 0.1, "relative difference {worst}");
}

/// `compare` sets the engine's window means against the analytic forces
/// averaged over the same window on the engine's own steps
/// (`analytic::load_window_series`): its means agree with a direct sum
/// written here, step by step, for samples inside and at the ends of a
/// 6 s run through the near-divergence.
#[test]
fn the_window_means_compare_uses_agree_with_a_direct_sum_over_the_engines_steps() {
    use benchdragon::analytic::load_window_series;
    use benchdragon::run::head_motion;
    use benchdragon::scene::load_scene;
    use nalgebra::{Rotation2, Vector2};
    let scene = load_scene(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/loads_q4.ron"
    )))
    .unwrap();
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(&scene));
    let hz = scene.engine.step_hz;
    let h = benchdragon::engine::ringing_period(scene.dragon.board_count(), hz);
    let times: Vec<f64> = (0..=60).map(|k| 8.0 + 0.1 * k as f64).collect();
    let series = load_window_series(&model, &times, h, hz).unwrap();
    assert_eq!(series.len(), times.len());
    // The engine's steps: 48 equal ones between samples 0.1 s apart, the
    // run's first left out.
    let mids: Vec<f64> = (1..60 * 48).map(|k| 8.0 + (k as f64 + 0.5) / hz).collect();
    let angle = |st: &benchdragon::chain::ChainState, i: usize| {
        let k = i.saturating_sub(1);
        let d = st.position[k] - st.position[k + 1];
        d.y.atan2(d.x)
    };
    let mut worst = 0.0_f64;
    for j in [0, 10, 30, 49, 60] {
        let t = times[j];
        let mut acc = vec![Vector2::zeros(); scene.dragon.handle_count()];
        let mut weight = 0.0;
        for &tau in mids.iter().filter(|&&tau| (tau - t).abs() < h) {
            let st = model.state(tau).unwrap();
            let l = loads_at(&model, &st).pop().unwrap();
            let w = 1.0 - (tau - t).abs() / h;
            for (i, (a, f)) in acc.iter_mut().zip(&l.force).enumerate() {
                *a += Rotation2::new(-angle(&st, i)) * f * w;
            }
            weight += w;
        }
        let st = model.state(t).unwrap();
        let direct: Vec<Vector2<f64>> = acc
            .iter()
            .enumerate()
            .map(|(i, a)| Rotation2::new(angle(&st, i)) * (a / weight))
            .collect();
        let scale = direct.iter().map(|f| f.norm()).fold(0.0, f64::max);
        let diff = direct
            .iter()
            .zip(&series[j].force)
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max);
        eprintln!("t = {t:.1} s: largest difference {diff:.3e} N of {scale:.1} N");
        worst = worst.max(diff / scale);
    }
    assert!(worst < 1e-9, "relative difference {worst}");
}
