//! What the engine model and `compare` say must be what happened
//! (session 8's black-box findings): a contact already there when the
//! search starts, a question-3 check with nothing to check, figures of runs
//! that did run, no error figures for trajectories never compared, and
//! errors that name the right hole, the path's own end and a field that is
//! not in the file.

use assert_cmd::cargo::cargo_bin_cmd;
use predicates::prelude::*;

mod common;
use common::write_scene;

/// 30 bodies (32 boards) on a circle of radius 3 m, head fitted to its
/// end of three laps. The circumference is 2π·3 = 18.850 m; the head board
/// spans arc lengths 0..2.86 m behind the head, body k (board k + 1) spans
/// 2.86 + 1.65·(k − 1) .. + 1.65 m, so board 11 spans 17.71..19.36 m: it
/// lies on board 1 one lap later. The boards touch at t = 0.
const WRAPPED_CIRCLE: &str = r#"
Scene(
    dragon: Standard(body_count: 30),
    path: Circle(radius: 3.0, laps: 3),
    head: (speed: 1.0, start: Fit),
    time: (start: 0.0, end: 1.0, step: 0.5),
    study: FirstContact(),
    engine: (),
)
"#;

fn run_stdout(dir: &std::path::Path, scene: &std::path::Path, model: &str) -> String {
    let out = dir.join(format!("out-{model}"));
    let o = cargo_bin_cmd!("benchdragon")
        .args([
            "run",
            scene.to_str().unwrap(),
            "--model",
            model,
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr)
}

/// Before, the engine watched the touching pair for a zero crossing that
/// never came and said "no contact".
#[test]
fn the_engine_finds_boards_touching_when_its_search_starts() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "wrapped.ron", WRAPPED_CIRCLE);
    let engine = run_stdout(dir.path(), &scene, "engine");
    let analytic = run_stdout(dir.path(), &scene, "analytic");
    let line = "first contact at t = 0.000000000 s between boards 1 and 11";
    assert!(engine.contains(line), "engine: {engine}");
    assert!(analytic.contains(line), "analytic: {analytic}");
}

/// Question 3 with the head starting at r = 30 turns × 0.285 m ≈ 8.6 m,
/// inside a circle of radius 20 m: before, both checks ran no step, said
/// "checked" with t_circle ≈ −3600 s and exited 0.
#[test]
fn a_min_pitch_check_with_the_head_inside_the_circle_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(
        dir.path(),
        "inside.ron",
        r#"
Scene(
    dragon: Standard(body_count: 30),
    path: Spiral(pitch: 0.55, direction: Inward),
    head: (speed: 1.0, start: Turn(30.0)),
    time: (start: 0.0, end: 0.0),
    study: MinPitch(circle_radius: 20, scan: (0.05, 0.55), scan_step: 0.01, tolerance: 1e-9),
    engine: (),
)
"#,
    );
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args(["compare", scene.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("inside.ron:7: field `study.circle_radius`"))
        .stderr(predicate::str::contains("inside the turnaround circle"));
    assert!(!out.join("inside-compare").exists());
}

fn compare_json(scene: &str, quiet: bool) -> (serde_json::Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "s.ron", scene);
    let out = dir.path().join("out");
    let mut args = vec![
        "compare",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--json",
    ];
    if quiet {
        args.push("-q");
    }
    let o = cargo_bin_cmd!("benchdragon").args(&args).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{stderr}");
    (serde_json::from_slice(&o.stdout).unwrap(), stderr)
}

/// Question 3's two coil-ins are engine runs: their steps and gaps are
/// counted (before: 0 steps, 0.0 m), and no trajectory error is made up.
#[test]
fn a_min_pitch_compare_counts_the_checks_and_compares_no_trajectory() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q3_min_pitch.ron")).unwrap();
    let (v, stderr) = compare_json(&text, false);
    let hz = v["engine_step_hz"].as_f64().unwrap();
    let check = &v["engine_min_pitch_check"];
    // Each coil-in starts 20 s before its head reaches the circle; above
    // runs to the circle, below stops one step past its contact reading.
    let below = &check["below"];
    let t_start = below["t_circle"].as_f64().unwrap() - 20.0;
    let to_contact = (below["contact_time"].as_f64().unwrap() - t_start) * hz;
    let (lo, hi) = (
        20.0 * hz + to_contact.floor(),
        20.0 * hz + 1.0 + to_contact.ceil() + 2.0,
    );
    let steps = v["engine_steps"].as_f64().unwrap();
    assert!(
        steps >= lo && steps <= hi,
        "engine_steps {steps} outside [{lo}, {hi}]: {v}"
    );
    assert!(v["max_joint_error"].as_f64().unwrap() > 0.0, "{v}");
    assert!(v["max_path_error"].as_f64().unwrap() > 0.0, "{v}");
    assert_eq!(v["samples"], 0);
    assert!(v["max_position_error"].is_null(), "{v}");
    assert!(v["rms_position_error"].is_null(), "{v}");
    assert!(v["max_speed_error"].is_null(), "{v}");
    assert!(stderr.contains("no trajectory compared"), "{stderr}");
    assert!(!stderr.contains("over 0 samples"), "{stderr}");
}

/// Question 5's compare prints both models' speed limits, and no
/// trajectory error.
#[test]
fn a_speed_limit_compare_prints_both_limits() {
    let (v, stderr) = compare_json(
        r#"
Scene(
    dragon: Standard(body_count: 10),
    path: Turnaround(pitch: 1.7, circle_radius: 10.0, ratio: 2.0),
    head: (speed: 1.0, start: ArcLength(0.0)),
    time: (start: 0.0, end: 0.0),
    study: MaxHeadSpeed(speed_limit: 2.0),
    engine: (),
)
"#,
        false,
    );
    assert!(v["max_position_error"].is_null(), "{v}");
    let e = v["engine_max_head_speed"].as_f64().unwrap();
    let a = v["analytic_max_head_speed"].as_f64().unwrap();
    let line = format!("maximum head speed: engine {e:.6} m/s, analytic {a:.6} m/s");
    assert!(stderr.contains(&line), "{line} not in {stderr}");
    assert!(v["engine_steps"].as_u64().unwrap() > 0, "{v}");
}

/// A head that runs off a circle's end is told so, not sent to "the
/// spiral's centre". 2 laps of a 5 m circle are 62.83 m, less than the
/// 200 m the head travels in the 200 s span at 1 m/s.
#[test]
fn running_off_a_circle_names_the_circle_s_end() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(
        dir.path(),
        "circ.ron",
        r#"
Scene(
    dragon: Standard(body_count: 3),
    path: Circle(radius: 5.0, laps: 2),
    head: (speed: 1.0, start: Fit),
    time: (start: 0.0, end: 200.0, step: 1.0),
    study: Trajectory(report_times: [0.0]),
)
"#,
    );
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("the end of the circle's last lap"))
        .stderr(predicate::str::contains("spiral").not());
}

/// An error about a field the file does not write (here the engine's
/// step rate, its cost over 60000 s of 202 boards far above the limit)
/// names no line and says the default applies; before, `file:?:`.
#[test]
fn an_error_about_an_unwritten_field_says_its_default_applies() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(
        dir.path(),
        "costly.ron",
        r#"
Scene(
    dragon: Standard(body_count: 200),
    path: Circle(radius: 50.0, laps: 1000),
    head: (speed: 1.0, start: Fit),
    time: (start: 0.0, end: 60000.0, step: 100.0),
    study: Trajectory(report_times: [0.0]),
)
"#,
    );
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args([
            "run",
            scene.to_str().unwrap(),
            "--model",
            "engine",
            "--out",
            out.to_str().unwrap(),
        ])
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "costly.ron: field `engine.step_hz` (not in the file, its default applies):",
        ))
        .stderr(predicate::str::contains(":?:").not());
}

/// The `Fast` preset's figure in README and `EnginePreset::Fast` against
/// the analytic model on question 1's first 30 s (measured 1.305e-4 m;
/// the 2e-5 m written before was measured with one fixed sweep, before the
/// error control).
#[test]
fn the_fast_preset_is_as_accurate_as_documented_on_question_1() {
    let (v, _) = compare_json(
        r#"
Scene(
    dragon: Standard(head_length: 3.41, body_length: 2.20, tail_length: 2.20, body_count: 221, width: 0.30, hole_offset: 0.275),
    path: Spiral(pitch: 0.55, direction: Inward),
    head: (speed: 1.0, start: Turn(16.0), integrator: Rk4(step: 0.01)),
    time: (start: 0.0, end: 30.0, step: 1.0),
    study: Trajectory(report_times: [0.0]),
    engine: (preset: Fast),
)
"#,
        true,
    );
    let e = v["max_position_error"].as_f64().unwrap();
    assert!(e > 1.2e-4 && e < 1.4e-4, "{e:.4e} m, documented 1.3e-4 m");
    assert_eq!(v["engine_step_hz"].as_f64(), Some(60.0));
}

/// An engine that diverges (two steps a second, no path correction, the
/// tolerances out of the way) says so, naming the handle and its predicted
/// position; it used to print "inf m off the path, above the tolerance
/// 0.000e0 m" (session 9's black-box review).
#[test]
fn a_diverging_engine_says_it_diverged() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("scenes/q1_coil_in.ron")
        .unwrap()
        .replace("end: 300.0", "end: 60.0")
        .replace(
            "report_times: [0.0, 60.0, 120.0, 180.0, 240.0, 300.0]",
            "report_times: [0.0, 60.0]",
        )
        .replace(
            "\n)",
            "\n    engine: (step_hz: 2.0, joint_tolerance: 1e9, path_tolerance: 1e9, path_correction: false),\n)",
        );
    assert!(text.contains("step_hz: 2.0") && text.contains("end: 60.0"));
    let scene = write_scene(dir.path(), "diverge.ron", &text);
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args([
            "run",
            scene.to_str().unwrap(),
            "--model",
            "engine",
            "--out",
            out.to_str().unwrap(),
            "-q",
        ])
        .assert()
        .code(1)
        .stderr(
            predicate::str::contains("diverge.ron:")
                .and(predicate::str::contains("field `engine`"))
                .and(predicate::str::contains("the engine diverged"))
                .and(predicate::str::contains("predicted position ("))
                .and(predicate::str::contains("tolerance 0.000e0").not())
                .and(predicate::str::contains("panicked").not()),
        );
    assert!(!out.join("diverge").exists(), "no partial folder");
}
