//! An engine run checks its own table against the analytic model at the
//! same sample times (`summary.json`'s `analytic_check`) and warns on
//! stderr, even with `-q`, when it is off by more than 2e-2 m or 0.3 m/s
//! (`src/run/analytic_check.rs`; README, "The engine model and the
//! comparison"). Session 9's black-box review: a head speed profile that
//! brakes hard and `engine.step_hz: 4` gave tables centimetres off with
//! exit 0 and no word.

use assert_cmd::cargo::cargo_bin_cmd;
use predicates::prelude::*;
use serde_json::Value;

mod common;
use common::write_scene;

/// The thresholds as the README and `src/run/analytic_check.rs` give them.
const POSITION_THRESHOLD: f64 = 2e-2;
const SPEED_THRESHOLD: f64 = 0.3;

/// The shipped question-1 scene over `0..=end` s every `step` s, its
/// head's constant speed replaced by `head` (e.g. a profile) when given,
/// `engine` appended, without pictures or workbook.
fn q1(end: &str, step: &str, head: Option<&str>, engine: &str) -> String {
    let text = std::fs::read_to_string("scenes/q1_coil_in.ron").unwrap();
    let mut text = text
        .replace("end: 300.0, step: 1.0", &format!("end: {end}, step: {step}"))
        .replace(
            "report_times: [0.0, 60.0, 120.0, 180.0, 240.0, 300.0]",
            "report_times: [0.0]",
        );
    if let Some(head) = head {
        text = text.replace("speed: 1.0,", head);
    }
    let outputs = text.lines().find(|l| l.trim_start().starts_with("outputs:")).unwrap();
    let text = text.replace(
        outputs,
        &format!("    outputs: (trajectory_csv: false, pictures: None, animation: false),\n    {engine}"),
    );
    assert!(text.contains(&format!("end: {end}")) && text.contains("report_times: [0.0]"));
    text
}

/// The head braking from 1 to 0.1 m/s within 0.05 s (a profile over time).
const BRAKING: &str = "profile: Some(Points(over: Time, points: [(0.0, 1.0), (0.05, 0.1)], interpolation: Linear)),";

/// Runs `text` as `name.ron` with the engine (`-q`) and returns its
/// summary.json and stderr; asserts success.
fn run_engine(name: &str, text: &str) -> (Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), &format!("{name}.ron"), text);
    let out = dir.path().join("out");
    let output = cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--model", "engine", "-q", "--out"])
        .arg(&out)
        .assert()
        .success()
        .stderr(predicate::str::contains("panicked").not())
        .get_output()
        .clone();
    let summary = std::fs::read_to_string(out.join(name).join("summary.json")).unwrap();
    (
        serde_json::from_str(&summary).unwrap(),
        String::from_utf8(output.stderr).unwrap(),
    )
}

/// `compare`'s own summary.json of `text` as `name.ron`.
fn compare(name: &str, text: &str) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), &format!("{name}.ron"), text);
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args(["compare", scene.to_str().unwrap(), "-q", "--out"])
        .arg(&out)
        .assert()
        .success();
    let summary = std::fs::read_to_string(out.join(format!("{name}-compare")).join("summary.json")).unwrap();
    serde_json::from_str(&summary).unwrap()
}

/// The warning lines of `stderr` that are the analytic check's.
fn check_warnings(stderr: &str) -> Vec<&str> {
    stderr
        .lines()
        .filter(|l| l.starts_with("warning: ") && l.contains("off the analytic model"))
        .collect()
}

/// An error site's time and handle.
fn site(v: &Value) -> (f64, u64) {
    (v["t"].as_f64().unwrap(), v["handle"].as_u64().unwrap())
}

/// Question 1 at 4 Hz (measured 4.89e-2 m at the tail at t = 6 s, speeds
/// 1.9e-2 m/s off): one line, with the position figure, time and handle,
/// and nothing said of the speed, which is within its threshold.
#[test]
fn a_table_at_four_hertz_warns_with_its_position_error() {
    let (summary, stderr) = run_engine("hz4", &q1("10.0", "1.0", None, "engine: (step_hz: 4.0),"));
    let check = &summary["analytic_check"];
    assert!(check["reason"].is_null(), "{check}");
    assert_eq!(check["samples"], 11, "{check}");
    assert_eq!(check["position_threshold"].as_f64(), Some(POSITION_THRESHOLD));
    assert_eq!(check["speed_threshold"].as_f64(), Some(SPEED_THRESHOLD));
    let p = check["max_position_error"].as_f64().unwrap();
    let v = check["max_speed_error"].as_f64().unwrap();
    assert!(p > 2.0 * POSITION_THRESHOLD && p < 0.1, "{check}");
    assert!(v < SPEED_THRESHOLD, "{check}");
    assert_eq!(site(&check["max_position_error_at"]), (6.0, 223), "{check}");
    let lines = check_warnings(&stderr);
    assert_eq!(lines.len(), 1, "{stderr}");
    let line = lines[0];
    for part in [
        "warning: ",
        "hz4.ron: the engine table is off the analytic model by ",
        &format!("{p:.3e} m in position at t = 6 s, handle 223 (tail (rear)) (threshold 0.02 m)"),
        "over its 11 samples",
        "summary.json: analytic_check",
    ] {
        assert!(line.contains(part), "{part:?} not in {line}");
    }
    assert!(!line.contains("in speed"), "{line}");
}

/// A head braking from 1 to 0.1 m/s within 0.05 s: the engine's tail runs
/// on (measured 4.88e-2 m at t = 0.25 s, 0.62 m/s fast at t = 0.5 s), and
/// both figures are in the one line.
#[test]
fn a_braking_head_warns_on_position_and_speed() {
    let (summary, stderr) = run_engine("brake", &q1("2.0", "0.25", Some(BRAKING), ""));
    let check = &summary["analytic_check"];
    let p = check["max_position_error"].as_f64().unwrap();
    let v = check["max_speed_error"].as_f64().unwrap();
    assert!(p > POSITION_THRESHOLD && v > SPEED_THRESHOLD, "{check}");
    assert_eq!(site(&check["max_speed_error_at"]).1, 223, "{check}");
    let lines = check_warnings(&stderr);
    assert_eq!(lines.len(), 1, "{stderr}");
    let (tp, hp) = site(&check["max_position_error_at"]);
    let (tv, hv) = site(&check["max_speed_error_at"]);
    for part in [
        format!(
            "brake.ron: the engine table is off the analytic model by {p:.3e} m in position at t = {tp} s, handle {hp}"
        ),
        format!("and by {v:.3e} m/s in speed at t = {tv} s, handle {hv} (tail (rear)) (threshold 0.3 m/s)"),
    ] {
        assert!(lines[0].contains(&part), "{part:?} not in {}", lines[0]);
    }
}

/// Question 1 over its first 10 s follows the analytic model to about
/// 1e-6 m: no warning, and the figure far below the threshold.
#[test]
fn question_1_does_not_warn() {
    let (summary, stderr) = run_engine("q1", &q1("10.0", "1.0", None, ""));
    let check = &summary["analytic_check"];
    assert_eq!(check["samples"], 11, "{check}");
    assert!(check["max_position_error"].as_f64().unwrap() < 1e-5, "{check}");
    assert!(check["max_speed_error"].as_f64().unwrap() < 1e-3, "{check}");
    assert!(check_warnings(&stderr).is_empty(), "{stderr}");
    assert!(!stderr.contains("warning"), "{stderr}");
}

/// The check's figures are `compare`'s, read from `compare`'s own
/// summary.json: the same samples, errors and sites, on a table that is
/// off and on one that is not.
#[test]
fn the_check_is_what_compare_reports() {
    for (name, text) in [
        ("hz4", q1("10.0", "1.0", None, "engine: (step_hz: 4.0),")),
        ("q1", q1("5.0", "1.0", None, "")),
    ] {
        let (summary, _) = run_engine(name, &text);
        let check = &summary["analytic_check"];
        let compared = compare(name, &text);
        for key in [
            "samples",
            "max_position_error",
            "rms_position_error",
            "max_speed_error",
            "max_position_error_at",
            "max_speed_error_at",
        ] {
            assert_eq!(check[key], compared[key], "{name}: {key}");
            assert!(!check[key].is_null(), "{name}: {key}");
        }
    }
}

/// A contact study checks the samples before the engine's contact and the
/// state at it: `compare` lines up only the samples before both models'
/// contacts, so the check has one instant more (a 14-board dragon coiled
/// in from turn 5, boards 1 and 9 touching at t = 13.28 s).
#[test]
fn a_contact_study_checks_its_samples_and_the_contact() {
    let text = r#"
Scene(
    name: "short",
    dragon: Standard(body_count: 12),
    path: Spiral(pitch: 0.55, direction: Inward),
    head: (speed: 1.0, start: Turn(5.0)),
    time: (start: 0.0, end: 30.0, step: 1.0),
    study: FirstContact(),
)
"#;
    let (summary, stderr) = run_engine("short", text);
    let check = &summary["analytic_check"];
    let compared = compare("short", text);
    let t = summary["collision_time"].as_f64().unwrap();
    assert!((t - 13.2835).abs() < 1e-3, "{t}");
    assert_eq!(check["samples"], 15, "0..=13 s and the contact: {check}");
    assert_eq!(compared["samples"], 14);
    let p = check["max_position_error"].as_f64().unwrap();
    assert!(
        p >= compared["max_position_error"].as_f64().unwrap() && p < 1e-4,
        "{check}"
    );
    assert!(check_warnings(&stderr).is_empty(), "{stderr}");
}
