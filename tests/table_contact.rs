//! A `Trajectory` table in which boards pass through each other is still
//! written, with a warning on stderr and `first_contact` in summary.json;
//! checked against question 2's independently certified contact time.

use assert_cmd::cargo::cargo_bin_cmd;
use predicates::prelude::*;

mod common;
use common::write_scene;

/// Question 2's first contact (README, "Question 2"): the independent
/// reference's certified scan brackets it in 412.4738376727..412.4738376822 s
/// and puts the zero of boards 1 and 9's gap at 412.4738376821147 s.
const Q2_CONTACT: f64 = 412.473_837_682_114_7;

/// Accuracy asked of the warning's time (s): the RK4 head of question 1
/// agrees with the closed form to about 1e-13 m.
const TIME_TOL: f64 = 1e-6;

/// Runs `text` as `name.ron` (with `extra` flags) and returns the summary
/// and stderr; asserts success and that the table was written.
fn run(name: &str, text: &str, extra: &[&str]) -> (serde_json::Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), &format!("{name}.ron"), text);
    let out = dir.path().join("out");
    let output = cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
        .args(extra)
        .assert()
        .success()
        .stderr(predicate::str::contains("panicked").not())
        .get_output()
        .clone();
    let summary = std::fs::read_to_string(out.join(name).join("summary.json")).unwrap();
    let stderr = String::from_utf8(output.stderr).unwrap();
    (serde_json::from_str(&summary).unwrap(), stderr)
}

/// The shipped question-1 scene with its time span ending at `end` (s).
fn q1_to(end: &str) -> String {
    let text = std::fs::read_to_string("scenes/q1_coil_in.ron").unwrap();
    assert!(text.contains("end: 300.0"));
    text.replace("end: 300.0", &format!("end: {end}"))
}

#[test]
fn question_1_past_question_2_warns_at_the_contact() {
    let (summary, stderr) = run("q1_425", &q1_to("425.0"), &[]);
    let fc = &summary["first_contact"];
    let t = fc["t"].as_f64().unwrap();
    assert!(
        (t - Q2_CONTACT).abs() < TIME_TOL,
        "first contact at {t} s, not {Q2_CONTACT} s"
    );
    assert_eq!(fc["boards"], serde_json::json!([1, 9]));
    assert_eq!(fc["at_start"], false);
    // The table goes on past the contact: every second of 0..=425 s.
    assert_eq!(summary["samples"], 426);
    assert!(
        stderr.contains("warning: ")
            && stderr.contains("q1_425.ron")
            && stderr.contains("boards 1 and 9 touch at t = 412.473837")
            && stderr.contains("pass through each other"),
        "{stderr}"
    );
}

#[test]
fn question_1_as_shipped_has_no_contact() {
    let (summary, stderr) = run("q1", &q1_to("300.0"), &[]);
    assert!(summary["first_contact"].is_null(), "{}", summary["first_contact"]);
    assert!(summary.as_object().unwrap().contains_key("first_contact"));
    assert!(!stderr.contains("warning"), "{stderr}");
}

/// A short dragon started at turn 5 of question 1's spiral: boards 1 and 9
/// stand as in question 2 once the head has come as far along the spiral,
/// so they touch at question 2's time less the spiral's arc length from
/// turn 16 to turn 5 (r = bθ, b = 0.55/2π, L(θ) = b/2 (θ√(1+θ²) + asinh θ)).
const SHORT: &str = r#"
Scene(
    name: "short",
    dragon: Standard(body_count: 12),
    path: Spiral(pitch: 0.55, direction: Inward),
    head: (speed: 1.0, start: Turn(5.0)),
    time: (start: 0.0, end: 30.0, step: 1.0),
    study: Trajectory(report_times: [0.0]),
)
"#;

fn short_contact() -> f64 {
    let b = 0.55 / (2.0 * std::f64::consts::PI);
    let arc = |th: f64| b / 2.0 * (th * (1.0 + th * th).sqrt() + th.asinh());
    let pi = std::f64::consts::PI;
    Q2_CONTACT - (arc(32.0 * pi) - arc(10.0 * pi))
}

#[test]
fn both_models_warn_on_a_short_dragon_coiled_past_contact() {
    let expect = short_contact();
    for model in ["analytic", "engine"] {
        let (summary, stderr) = run("short", SHORT, &["--model", model]);
        let fc = &summary["first_contact"];
        let t = fc["t"].as_f64().unwrap();
        assert!(
            (t - expect).abs() < TIME_TOL,
            "{model}: first contact at {t} s, not {expect} s"
        );
        assert_eq!(fc["boards"], serde_json::json!([1, 9]), "{model}");
        assert!(stderr.contains(&format!("the {model} table")), "{stderr}");
    }
}

/// A long, clear circle for a long dragon: 2,003 handles over 34,000 s of
/// motion, far more than the search's work limit allows it.
const LONG_CIRCLE: &str = "Scene(
    name: \"long circle\",
    dragon: Standard(body_count: 2000),
    path: Circle(radius: 600.0, laps: 10),
    head: (speed: 1.0, start: Fit),
    time: (start: 0.0, end: 34000.0, step: 500.0),
    study: STUDY,
    outputs: (trajectory_csv: true, pictures: None, animation: false),
)";

/// The documented bound (README, "Limits and guarantees"): at most
/// 3e7 certified intervals × handles, so 14,977 intervals for 2,003
/// handles, each at most 2 s long.
const LONG_CIRCLE_INTERVALS: u64 = 30_000_000 / 2_003;

#[test]
fn a_table_search_past_its_work_limit_says_how_far_it_checked() {
    let text = LONG_CIRCLE.replace("STUDY", "Trajectory(report_times: [0.0])");
    let (summary, stderr) = run("long_circle", &text, &[]);
    let fc = &summary["first_contact"];
    assert_eq!(fc["stopped"], "work_limit", "{fc}");
    assert!(fc["t"].is_null(), "{fc}");
    assert_eq!(fc["intervals"].as_u64(), Some(LONG_CIRCLE_INTERVALS), "{fc}");
    let reached = fc["searched_to"].as_f64().unwrap();
    // Intervals on this smooth motion are the longest allowed, 2 s.
    assert!(
        reached > 0.9 * 2.0 * LONG_CIRCLE_INTERVALS as f64 && reached <= 2.0 * LONG_CIRCLE_INTERVALS as f64,
        "searched to {reached} s"
    );
    // The table itself is whole: every 500 s of 0..=34000 s.
    assert_eq!(summary["samples"], 69);
    assert!(
        stderr.contains("warning: ")
            && stderr.contains("long_circle.ron")
            && stderr.contains("stopped at t = ")
            && stderr.contains("work limit")
            && stderr.contains("not checked"),
        "{stderr}"
    );
}

#[test]
fn a_contact_study_past_its_work_limit_fails_at_the_span() {
    let dir = tempfile::tempdir().unwrap();
    let text = LONG_CIRCLE.replace("STUDY", "FirstContact()");
    let scene = write_scene(dir.path(), "long_contact.ron", &text);
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
        .assert()
        .code(1)
        .stderr(
            predicate::str::contains("long_contact.ron:")
                .and(predicate::str::contains("field `time.end`"))
                .and(predicate::str::contains("work limit"))
                .and(predicate::str::contains(format!(
                    "{LONG_CIRCLE_INTERVALS} certified intervals"
                )))
                .and(predicate::str::contains("panicked").not()),
        );
    assert!(!out.join("long_contact").exists(), "no partial folder");
}

/// A span that the last interval the limit allows just reaches is searched
/// whole: no warning, `first_contact` null.
#[test]
fn a_span_the_last_allowed_interval_reaches_is_searched_whole() {
    let end = 2 * LONG_CIRCLE_INTERVALS;
    let text = LONG_CIRCLE.replace("STUDY", "Trajectory(report_times: [0.0])").replace(
        "end: 34000.0, step: 500.0",
        &format!("end: {end}.0, step: {LONG_CIRCLE_INTERVALS}.0"),
    );
    assert!(text.contains(&format!("end: {end}.0")));
    let (summary, stderr) = run("long_circle", &text, &[]);
    assert!(summary["first_contact"].is_null(), "{}", summary["first_contact"]);
    assert!(!stderr.contains("warning"), "{stderr}");
}
