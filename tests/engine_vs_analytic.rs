//! The engine model against the analytic model.
//!
//! Contract: at default settings the engine's handles stay within 1e-5 m of
//! the analytic ones on question 1; its first contact on question 2 falls
//! within 4e-4 s of the analytic 412.473837682 s (measured 7.6e-5 s, one
//! step is 8.3e-3 s), between boards 0 and 8; without the path correction
//! the chain leaves the path by 0.05 m within 1.2 s (measured 1.075 s, the
//! README's "0.05 m by 1.1 s"). The measurement tables (ignored tests) assert
//! that the errors fall with the step rate.

use benchdragon::analytic::{AnalyticModel, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::engine::{EngineError, EngineModel, EngineSettings};
use benchdragon::path::Spiral;
use std::time::Instant;

const ANALYTIC_CONTACT_TIME: f64 = 412.473837682;

fn question_one() -> (Spiral, DragonSpec) {
    (Spiral::coil_in(0.55), DragonSpec::contest())
}

fn head(path: &Spiral, t_max: f64) -> HeadMotion {
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    HeadMotion::new(
        path,
        HeadSpec {
            q0,
            speed: 1.0,
            integrator: HeadIntegrator::ClosedForm,
            t_min: 0.0,
            t_max,
        },
    )
}

/// CPU time (s) of the calling thread, from `/proc/thread-self/stat`
/// (clock ticks of 10 ms); `NaN` where that file does not exist. The
/// machine the figures come from is shared, so CPU time is the fairer cost.
fn thread_cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/thread-self/stat") else {
        return f64::NAN;
    };
    // Fields after the parenthesised command name: state is field 3, utime 14, stime 15.
    let rest = stat.rsplit(')').next().unwrap_or("");
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| {
        fields
            .get(i - 3)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    (ticks(14) + ticks(15)) / 100.0
}

/// Largest position and speed errors of the engine against the analytic
/// model at every whole second from 0 to `t_end` (s), and the wall and CPU
/// time (s) of the engine run.
fn compare(settings: EngineSettings, t_end: f64) -> Result<(f64, f64, f64, f64), EngineError> {
    let (path, dragon) = question_one();
    let times: Vec<f64> = (0..=t_end as usize).map(|t| t as f64).collect();
    let analytic = AnalyticModel::new(&path, &dragon, head(&path, t_end))
        .trajectory(&times)
        .expect("analytic trajectory");
    let start = Instant::now();
    let cpu_start = thread_cpu_seconds();
    let mut engine = EngineModel::new(&path, &dragon, head(&path, t_end), settings, 0.0)?;
    let states = engine.run(&times)?;
    let wall = start.elapsed().as_secs_f64();
    let cpu = thread_cpu_seconds() - cpu_start;
    let (mut pos, mut speed) = (0.0_f64, 0.0_f64);
    for (e, a) in states.iter().zip(&analytic) {
        for i in 0..a.len() {
            pos = pos.max((e.position[i] - a.position[i]).norm());
            speed = speed.max((e.speed[i] - a.speed[i]).abs());
        }
    }
    Ok((pos, speed, wall, cpu))
}

#[test]
fn engine_follows_the_analytic_chain_within_ten_micrometres_for_forty_seconds() {
    let (pos, speed, wall, cpu) = compare(EngineSettings::default(), 40.0).expect("engine run");
    println!("40 s at default settings: max position error {pos:.3e} m, speed error {speed:.3e} m/s, {wall:.2} s wall, {cpu:.2} s CPU");
    assert!(pos < 1e-5, "max position error {pos:e} m");
}

#[test]
fn engine_finds_the_question_two_contact_within_one_step() {
    let (path, dragon) = question_one();
    let settings = EngineSettings::default();
    let mut engine = EngineModel::new(&path, &dragon, head(&path, 420.0), settings, 405.0).expect("engine at 405 s");
    let contact = engine
        .first_contact(420.0)
        .expect("engine run")
        .expect("a contact before 420 s");
    println!("{contact:?}, error {:.3e} s", contact.time - ANALYTIC_CONTACT_TIME);
    assert_eq!(contact.boards, (0, 8));
    // Measured 7.6e-5 s (1.55e-4 s before the error control): the linear
    // interpolation of the manifold distance between two readings.
    let err = (contact.time - ANALYTIC_CONTACT_TIME).abs();
    assert!(
        err < 4e-4,
        "contact {err:.3e} s from the analytic time (one step is {:.3e} s)",
        settings.dt()
    );
}

#[test]
fn without_path_correction_the_chain_leaves_the_path() {
    let (path, dragon) = question_one();
    let settings = EngineSettings {
        path_correction: false,
        path_tolerance: 0.05,
        joint_tolerance: f64::INFINITY,
        ..EngineSettings::default()
    };
    let mut engine = EngineModel::new(&path, &dragon, head(&path, 30.0), settings, 0.0).expect("engine");
    match engine.advance_to(30.0) {
        Err(EngineError::OffPath { t, distance, .. }) => {
            println!("left the path by {distance:.3} m at t = {t:.3} s");
            assert!(distance > 0.05, "{distance} m");
            assert!(t < 1.2, "0.05 m off the path only at t = {t} s");
        }
        other => panic!("expected the chain to leave the path, got {other:?}"),
    }
}

#[test]
fn a_sample_time_in_the_past_is_an_error() {
    let (path, dragon) = question_one();
    let mut engine = EngineModel::new(&path, &dragon, head(&path, 10.0), EngineSettings::fast(), 1.0).expect("engine");
    assert!(matches!(engine.run(&[0.5]), Err(EngineError::SampleInPast { .. })));
}

#[test]
#[ignore = "full 300 s of question 1; run with --ignored"]
fn engine_follows_the_analytic_chain_for_the_full_three_hundred_seconds() {
    let (pos, speed, wall, cpu) = compare(EngineSettings::default(), 300.0).expect("engine run");
    println!(
        "300 s at default settings: max position error {pos:.3e} m, speed error {speed:.3e} m/s, {wall:.2} s wall, {cpu:.2} s CPU"
    );
    assert!(pos < 1e-5, "max position error {pos:e} m");
}

#[test]
#[ignore = "measurement: prints the contact time at each step rate; run with --ignored --nocapture"]
fn contact_time_table() {
    let (path, dragon) = question_one();
    println!("| step (Hz) | contact time (s) | error vs analytic (s) | step (s) | boards |");
    let mut errors = Vec::new();
    for hz in [60.0, 120.0, 240.0, 480.0] {
        let settings = EngineSettings {
            step_hz: hz,
            ..EngineSettings::default()
        };
        let contact = EngineModel::new(&path, &dragon, head(&path, 420.0), settings, 405.0)
            .and_then(|mut m| m.first_contact(420.0));
        match contact {
            Ok(Some(c)) => {
                println!(
                    "| {hz} | {:.9} | {:.2e} | {:.2e} | {:?} |",
                    c.time,
                    c.time - ANALYTIC_CONTACT_TIME,
                    1.0 / hz,
                    c.boards
                );
                assert_eq!(c.boards, (0, 8));
                assert!(
                    (c.time - ANALYTIC_CONTACT_TIME).abs() < 1.0 / hz,
                    "{hz} Hz: not within one step"
                );
                errors.push((c.time - ANALYTIC_CONTACT_TIME).abs());
            }
            other => panic!("| {hz} | {other:?} | | | |"),
        }
    }
    assert!(
        errors[3] < errors[0] / 4.0,
        "the contact time does not converge: {errors:?}"
    );
}

#[test]
#[ignore = "measurement: prints the convergence table; run with --ignored --nocapture"]
fn convergence_table() {
    let env = |k: &str| std::env::var(k).ok().and_then(|s| s.parse::<f64>().ok());
    let span = env("ENGINE_SPAN").unwrap_or(300.0);
    let base = EngineSettings {
        substeps: env("ENGINE_SUBSTEPS").map_or(EngineSettings::default().substeps, |v| v as usize),
        warmstart_joints: env("ENGINE_WARM").map_or(EngineSettings::default().warmstart_joints, |v| v != 0.0),
        ..EngineSettings::default()
    };
    let rates: Vec<f64> = std::env::var("ENGINE_HZ")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_else(|| vec![60.0, 120.0, 240.0, 480.0]);
    println!("span {span} s, {base:?}");
    println!("| step (Hz) | max position error (m) | max speed error (m/s) | wall (s) | CPU (s) |");
    let mut rows = Vec::new();
    for hz in rates {
        let settings = EngineSettings { step_hz: hz, ..base };
        match compare(settings, span) {
            Ok((pos, speed, wall, cpu)) => {
                println!("| {hz} | {pos:.2e} | {speed:.2e} | {wall:.2} | {cpu:.2} |");
                rows.push((hz, pos, speed));
            }
            Err(e) => panic!("| {hz} | failed: {e} | | |"),
        }
    }
    // The error must fall as the step rate rises: from the slowest rate to
    // the fastest, the speed error (first order in the step) by at least the
    // rate ratio over two, the position error by at least that too.
    let (first, last) = (rows[0], rows[rows.len() - 1]);
    let gain = last.0 / first.0 / 2.0;
    assert!(
        last.1 < first.1 / gain,
        "position error does not fall with the step rate: {rows:?}"
    );
    assert!(
        last.2 < first.2 / gain,
        "speed error does not fall with the step rate: {rows:?}"
    );
}

#[test]
fn engine_accepts_an_rk4_head_and_stays_within_ten_micrometres() {
    let (path, dragon) = question_one();
    let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
    let rk4 = || {
        HeadMotion::new(
            &path,
            HeadSpec {
                q0,
                speed: 1.0,
                integrator: HeadIntegrator::Rk4 { step: 0.1 },
                t_min: 0.0,
                t_max: 10.0,
            },
        )
    };
    let times: Vec<f64> = (0..=10).map(f64::from).collect();
    let analytic = AnalyticModel::new(&path, &dragon, rk4())
        .trajectory(&times)
        .expect("analytic");
    let mut engine = EngineModel::new(&path, &dragon, rk4(), EngineSettings::default(), 0.0).expect("engine");
    let states = engine.run(&times).expect("engine run");
    let err = states
        .iter()
        .zip(&analytic)
        .flat_map(|(e, a)| e.position.iter().zip(&a.position).map(|(p, q)| (p - q).norm()))
        .fold(0.0, f64::max);
    assert!(err < 1e-5, "max position error {err:e} m");
    assert!(engine.max_joint_gap() < 1e-5 && engine.max_path_distance() < 1e-5);
}

#[test]
fn settings_load_from_a_scene_and_reject_unknown_fields() {
    let s: EngineSettings = ron::from_str("(step_hz: 60.0, substeps: 2)").expect("settings");
    assert_eq!((s.step_hz, s.substeps), (60.0, 2));
    assert!(s.path_correction);
    assert!(ron::from_str::<EngineSettings>("(step_hertz: 60.0)").is_err());
}

#[test]
fn invalid_settings_are_an_error_naming_the_field() {
    let (path, dragon) = question_one();
    let settings = EngineSettings {
        step_hz: 0.0,
        ..EngineSettings::default()
    };
    let err = EngineModel::new(&path, &dragon, head(&path, 1.0), settings, 0.0).expect_err("step_hz = 0");
    assert!(err.to_string().contains("step_hz"), "{err}");
}
