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
