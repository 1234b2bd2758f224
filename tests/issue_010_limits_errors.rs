//! Issue 10, limits and errors: unbounded work is refused before it
//! starts, in the user's terms, and every error names what to change.
//! Through the binary:
//!
//! - a scene file past the size cap fails at once, naming the file and the
//!   cap; a sweep grid past its cap, and an engine run past its step cap
//!   (`engine.step_hz` × the span), are refused before any point or step
//!   runs, naming the `--set` or `engine.step_hz`;
//! - `--set` errors name the `--set` argument, not a scene line; a UTF-8
//!   byte-order mark is accepted; numbers in errors are short (`1e300`);
//!   an I/O error's reason appears once; `--out` that is a file says so;
//!   `render --at` outside the span or not a number names `--at`;
//! - `report_times` unsorted or repeated are sorted and given once, and a
//!   time between samples is kept, placed exactly.
//!
//! Each guard has a generous timeout: before this issue these inputs ran
//! for minutes or hours, and the test must fail, not hang.

use assert_cmd::cargo::cargo_bin_cmd;
use std::path::Path;
use std::time::Duration;

mod common;
use common::{write_scene, TINY};

/// A guard against runs that never end; far above what the checks take.
const GUARD: Duration = Duration::from_secs(30);

/// Runs the binary with `args` and expects it to fail, with no panic, every
/// needle in stderr and none of `absent`; returns stderr.
fn fails(args: &[&str], needles: &[&str], absent: &[&str]) -> String {
    let out = cargo_bin_cmd!("benchdragon")
        .args(args)
        .timeout(GUARD)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    // 1 for the tool's errors, 2 for clap's (a --set it cannot parse).
    assert!(
        matches!(out.status.code(), Some(1 | 2)),
        "{args:?}: {:?} {err}",
        out.status
    );
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    for a in absent {
        assert!(!err.contains(a), "{args:?}: `{a}` in: {err}");
    }
    err
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `benchdragon run SCENE --out OUT -q`, expected to succeed.
fn run_ok(scene: &Path, out: &Path) {
    cargo_bin_cmd!("benchdragon")
        .args(["run", s(scene), "--out", s(out), "-q"])
        .timeout(GUARD)
        .assert()
        .success();
}

#[test]
fn a_scene_file_past_the_size_cap_is_refused_naming_the_file_and_the_cap() {
    let dir = tempfile::tempdir().unwrap();
    // A valid scene padded with 17 MiB of spaces: RON would parse it.
    let padded = format!("{TINY}{}", " ".repeat(17 * 1024 * 1024));
    let big = write_scene(dir.path(), "big.ron", &padded);
    let out = dir.path().join("out");
    fails(&["run", s(&big), "--out", s(&out)], &["big.ron", "16 MiB"], &[]);
    fails(
        &["sweep", s(&big), "--set", "path.pitch=0.5", "--out", s(&out)],
        &["big.ron", "16 MiB"],
        &[],
    );
    fails(&["run", "/dev/zero", "--out", s(&out)], &["/dev/zero", "16 MiB"], &[]);
    assert!(!out.exists());
}

#[test]
fn a_sweep_grid_past_the_cap_is_refused_before_any_point_runs() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("out");
    // 400 × 400 = 160,000 points: each --set alone is allowed.
    fails(
        &[
            "sweep",
            s(&scene),
            "--set",
            "path.pitch=0.50:0.899:0.001",
            "--set",
            "head.speed=1:4.99:0.01",
            "--out",
            s(&out),
        ],
        &["--set", "1.600e5 points", "400 × 400", "at most 100000"],
        &[],
    );
    // A range whose count overflows any integer.
    fails(
        &[
            "sweep",
            s(&scene),
            "--set",
            "path.pitch=0:1e300:1e-300",
            "--out",
            s(&out),
        ],
        &["--set", "at most 100000"],
        &[],
    );
    assert!(!out.exists());
}

#[test]
fn an_engine_run_past_the_step_cap_is_refused_at_once_naming_engine_step_hz() {
    let dir = tempfile::tempdir().unwrap();
    let heavy = TINY
        .replace("end: 10.0", "end: 2.0")
        .replace("[0.0, 10.0]", "[0.0, 2.0]")
        .replace("outputs:", "engine: (step_hz: 1e7),\n    outputs:");
    let heavy = write_scene(dir.path(), "heavy.ron", &heavy);
    let light = write_scene(dir.path(), "light.ron", TINY);
    let out = dir.path().join("out");
    let needles = [
        "heavy.ron:",
        "field `engine.step_hz`",
        "10000000 Hz",
        "at most 1e7 steps",
    ];
    fails(
        &["run", s(&light), s(&heavy), "--model", "engine", "--out", s(&out)],
        &needles,
        &[],
    );
    fails(&["compare", s(&heavy), "--out", s(&out)], &needles, &[]);
    fails(
        &["animate", s(&heavy), "--engine", "-o", s(&dir.path().join("a.html"))],
        &needles,
        &[],
    );
    assert!(
        !out.exists(),
        "the light scene ran and wrote before the heavy one was refused"
    );
    // The contest's dragon: 1e6 Hz over 2 s is 2e6 steps, but 4.5e8 board-steps.
    let contest = TINY
        .replace("end: 10.0", "end: 2.0")
        .replace("[0.0, 10.0]", "[0.0, 2.0]")
        .replace("body_count: 3", "body_count: 221")
        .replace("outputs:", "engine: (step_hz: 1e6),\n    outputs:");
    let contest = write_scene(dir.path(), "contest.ron", &contest);
    fails(
        &["run", s(&contest), "--model", "engine", "--out", s(&out)],
        &["field `engine.step_hz`", "223 boards", "board-steps"],
        &[],
    );
    // Substeps and multibody chunks multiply the work: at the default 120 Hz
    // over 300 s the contest's dragon is 8.1e6 board-steps (allowed), but
    // 1000 substeps (×250, a measured 33 min) and chunks of 223 boards
    // (×2000, 73 min) are refused before any step, naming the setting.
    for (setting, field) in [
        ("substeps: 1000", "field `engine.substeps`"),
        ("chunk_boards: 223", "field `engine.chunk_boards`"),
        ("substeps: 1000, chunk_boards: 223", "field `engine.chunk_boards`"),
    ] {
        let slow = TINY
            .replace("end: 10.0", "end: 300.0")
            .replace("[0.0, 10.0]", "[0.0, 300.0]")
            .replace("body_count: 3", "body_count: 221")
            .replace("outputs:", &format!("engine: ({setting}),\n    outputs:"));
        let slow = write_scene(dir.path(), "slow.ron", &slow);
        let started = std::time::Instant::now();
        fails(
            &["run", s(&slow), "--model", "engine", "--out", s(&out)],
            &[field, "board-steps of work"],
            &[],
        );
        assert!(
            started.elapsed() < std::time::Duration::from_secs(20),
            "{setting}: refused only after {:?}",
            started.elapsed()
        );
    }
    assert!(!out.exists(), "a refused engine run wrote its folder");
}

#[test]
fn set_errors_name_the_set_argument_not_a_scene_line() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("out");
    for (set, needle) in [
        (
            "path.pitch=-1",
            "--set path.pitch=-1: field `path.pitch`: the pitch must be > 0 m",
        ),
        (
            "path.nothing=1",
            "--set path.nothing=1: the scene has no field `nothing` there",
        ),
        (
            "dragon.body_count=1e20",
            "--set dragon.body_count=1e20: the field takes a whole number",
        ),
        ("dragon.body_count=2.5", "--set dragon.body_count=2.5"),
        (
            "path.pitch=1e300",
            "--set path.pitch=1e300: field `path.pitch`: the pitch must lie in",
        ),
    ] {
        fails(
            &["sweep", s(&scene), "--set", set, "--out", s(&out)],
            &[needle],
            &["tiny.ron:?", "00000000000000000000"],
        );
    }
    // A field no --set touched keeps its line, and the grid point is added.
    let bad = write_scene(dir.path(), "bad.ron", &TINY.replace("speed: 1.0", "speed: -1.0"));
    fails(
        &["sweep", s(&bad), "--set", "path.pitch=0.5", "--out", s(&out)],
        &["bad.ron:6: field `head.speed`", "(at path.pitch=0.5)"],
        &[],
    );
}

#[test]
fn a_scene_saved_with_a_byte_order_mark_runs() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "bom.ron", &format!("\u{feff}{TINY}"));
    let out = dir.path().join("out");
    run_ok(&scene, &out);
    assert!(out.join("bom/trajectory.csv").is_file());
}

#[test]
fn numbers_in_errors_are_short_and_io_reasons_appear_once() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let scene = write_scene(dir.path(), "fast.ron", &TINY.replace("speed: 1.0", "speed: -1e300"));
    fails(
        &["run", s(&scene), "--out", s(&out)],
        &["got -1e300"],
        &["00000000000000000000"],
    );
    let scene = write_scene(dir.path(), "slow.ron", &TINY.replace("speed: 1.0", "speed: -5e-324"));
    fails(
        &["run", s(&scene), "--out", s(&out)],
        &["got -5e-324"],
        &["00000000000000000000"],
    );
    let err = fails(
        &["run", s(&dir.path().join("missing.ron")), "--out", s(&out)],
        &["missing.ron"],
        &[],
    );
    assert_eq!(err.matches("os error 2").count(), 1, "{err}");
}

#[test]
fn an_out_that_is_a_regular_file_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let file = write_scene(dir.path(), "file", "the user's file");
    for sub in ["run", "compare"] {
        fails(
            &[sub, s(&scene), "--out", s(&file)],
            &["--out", "is a file, not a folder"],
            &["os error"],
        );
    }
    fails(
        &["run", s(&scene), "--out", s(&file.join("sub"))],
        &["--out", "is a file, so the output folder"],
        &["os error"],
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "the user's file");
}

#[test]
fn render_at_a_time_that_is_not_in_the_span_names_the_at_flag() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let pic = dir.path().join("p.svg");
    for at in ["NaN", "inf", "-1", "10.5", "1e300"] {
        let at = format!("--at={at}");
        fails(
            &["render", s(&scene), &at, "-o", s(&pic)],
            &["--at", "0..=10 s"],
            &["time.end`", "t = NaN"],
        );
    }
    assert!(!pic.exists());
    cargo_bin_cmd!("benchdragon")
        .args(["render", s(&scene), "--at", "10", "-o", s(&pic)])
        .timeout(GUARD)
        .assert()
        .success();
}

#[test]
fn report_times_are_sorted_and_each_given_once_and_none_is_dropped() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(
        dir.path(),
        "times.ron",
        &TINY.replace("report_times: [0.0, 10.0]", "report_times: [10.0, 0.0, 3.5, 3.5, 10.0]"),
    );
    let out = dir.path().join("out");
    run_ok(&scene, &out);
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("times/summary.json")).unwrap()).unwrap();
    let rows = v["report"].as_array().unwrap();
    let times: Vec<f64> = rows.iter().map(|r| r["t"].as_f64().unwrap()).collect();
    let mut once = times.clone();
    once.dedup();
    assert_eq!(once, [0.0, 3.5, 10.0], "{times:?}");
    // The head at 3.5 s is 3.5 m along the spiral from its start (8.8, 0):
    // between the samples at 3 and 4 s, on the spiral r = 0.55 θ / 2π.
    let head = |t: f64| {
        rows.iter()
            .find(|r| r["t"].as_f64() == Some(t) && r["handle"] == 0)
            .map(|r| (r["x"].as_f64().unwrap(), r["y"].as_f64().unwrap()))
            .unwrap()
    };
    let (x, y) = head(3.5);
    // Independent truth: the closed-form arc length of r = bθ,
    // s(θ) = (b/2)(θ√(1+θ²) + asinh θ), from the start θ = 32π.
    let b = 0.55 / (2.0 * std::f64::consts::PI);
    let arc = |th: f64| b / 2.0 * (th * (1.0 + th * th).sqrt() + th.asinh());
    let theta = 32.0 * std::f64::consts::PI - y.atan2(x).abs();
    assert!((x.hypot(y) - b * theta).abs() < 1e-9, "({x}, {y}) is off the spiral");
    let walked = arc(32.0 * std::f64::consts::PI) - arc(theta);
    assert!((walked - 3.5).abs() < 1e-9, "the head at 3.5 s has walked {walked} m");
}

/// The turnaround studies' work grows with the square of the dragon's
/// handles (every candidate or design is checked for collisions over its
/// passage): a big dragon with the shipped settings is refused at once, at
/// the field that sets the amount of work, before any of it is done.
#[test]
fn turnaround_studies_on_a_huge_dragon_are_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let scenes = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/");
    let huge = |stem: &str| {
        let text = std::fs::read_to_string(format!("{scenes}{stem}.ron")).unwrap();
        assert!(text.contains("dragon: Standard()"), "{stem}");
        let text = text.replace("dragon: Standard()", "dragon: Standard(body_count: 4463)");
        write_scene(dir.path(), &format!("{stem}.ron"), &text)
    };
    let cases = [
        ("q4_turnaround", "field `study.ratios`", "candidates × handles²"),
        (
            "turnaround_design",
            "field `study.max_iterations`",
            "evaluations × handles²",
        ),
    ];
    for (stem, field, unit) in cases {
        let scene = huge(stem);
        let started = std::time::Instant::now();
        fails(&["run", s(&scene), "--out", s(&out), "-q"], &[field, unit], &[]);
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "{stem}: refused only after the work"
        );
    }
    // 200 m at a 5 mm grid with 4465 handles: 1.8e8 grid samples × handles.
    let text = std::fs::read_to_string(format!("{scenes}q5_fastest_passage.ron")).unwrap();
    let text = text
        .replace("dragon: Standard()", "dragon: Standard(body_count: 4463)")
        .replacen("study: FastestPassage(", "study: FastestPassage(grid_step: 0.005, ", 1);
    let scene = write_scene(dir.path(), "passage.ron", &text);
    fails(
        &["run", s(&scene), "--out", s(&out), "-q"],
        &["field `study.grid_step`", "grid samples × handles"],
        &[],
    );
    assert!(!out.exists(), "a refused scene wrote a folder");
}
