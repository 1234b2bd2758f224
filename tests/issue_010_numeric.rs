//! Issue 10, numeric part: never panic, never write garbage without a word.
//!
//! Contract:
//! - subnormal, huge and overflowing values (a pitch of 5e-324, an S-curve
//!   ratio of 5e-324 or 1e300, `body_count` near u64::MAX, boards 1e155 m
//!   wide, a board 1e300 m long) are refused at the field to change, with a
//!   non-zero exit and no panic, by `run` and `sweep`;
//! - on paths the chain cannot follow (a turnaround in a 0.5 m circle, an
//!   S-curve entered at 1 m, a serpentine of 0.9 m half circles) `run`
//!   refuses, naming the time, the handle and the field, and writes nothing;
//! - the contest's tables pass the continuity check untouched, and a table
//!   with a handle moved between two samples is caught at that interval.
//!
//! Each of the first two classes ran (panic, or exit 0 with garbage) on the
//! main branch before this change.

use assert_cmd::cargo::cargo_bin_cmd;
use benchdragon::analytic::{check_continuity, AnalyticModel, ContinuityOptions, Discontinuity};
use benchdragon::run::head_motion;
use benchdragon::scene::{load_scene, parse_scene};
use predicates::prelude::*;

/// The body of a small trajectory scene around `path` and `dragon`.
fn scene(dragon: &str, path: &str, head: &str, time: &str, study: &str) -> String {
    format!("Scene(dragon: {dragon}, path: {path}, head: {head}, time: {time}, study: {study})")
}

fn spiral_scene(dragon: &str, pitch: &str) -> String {
    scene(
        dragon,
        &format!("Spiral(pitch: {pitch})"),
        "(speed: 1.0, start: Turn(16.0))",
        "(start: 0.0, end: 3.0, step: 1.0)",
        "Trajectory()",
    )
}

fn turnaround_scene(path_args: &str) -> String {
    scene(
        "Standard()",
        &format!("Turnaround({path_args})"),
        "(speed: 1.0, start: ArcLength(0.0))",
        "(start: -100.0, end: 100.0, step: 1.0)",
        "Turnaround()",
    )
}

/// `benchdragon ARGS… SCENE --out OUT` fails with exit 1, no panic, the
/// field named and each of `needles` in stderr, and leaves `OUT` empty.
fn refused(cmd: &[&str], text: &str, field: &str, needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.ron");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let mut args: Vec<&str> = cmd.to_vec();
    args.extend([file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let mut a = cargo_bin_cmd!("benchdragon")
        .args(&args)
        .assert()
        .failure()
        .code(1)
        .stderr(predicate::str::contains("panicked").not())
        .stderr(predicate::str::contains(format!("field `{field}`")));
    for n in needles {
        a = a.stderr(predicate::str::contains(*n));
    }
    let left: Vec<_> = std::fs::read_dir(&out).map(|d| d.collect()).unwrap_or_default();
    assert!(left.is_empty(), "a refused run left files: {left:?}");
}

#[test]
fn subnormal_and_huge_values_are_refused_at_their_field_without_a_panic() {
    let run = ["run"];
    refused(&run, &spiral_scene("Standard()", "5e-324"), "path.pitch", &["1e-9"]);
    refused(&run, &spiral_scene("Standard()", "2.2e-308"), "path.pitch", &[]);
    refused(
        &run,
        &spiral_scene("Standard(width: 1e155)", "0.55"),
        "dragon.width",
        &["1e9"],
    );
    refused(
        &run,
        &spiral_scene("Standard(body_length: 1e300)", "0.55"),
        "dragon.body_length",
        &[],
    );
    refused(
        &run,
        &spiral_scene("Boards([(length: 2.2, width: 5e-324, hole_offset: 0.275)])", "0.55"),
        "dragon.width",
        &[],
    );
    for count in ["18446744073709551615", "18446744073709551614", "9007199254740993"] {
        refused(
            &run,
            &spiral_scene(&format!("Standard(body_count: {count})"), "0.55"),
            "dragon.body_count",
            &["at most"],
        );
    }
    refused(&run, &turnaround_scene("pitch: 1.7, ratio: 5e-324"), "path.ratio", &[]);
    refused(&run, &turnaround_scene("pitch: 1.7, ratio: 1e300"), "path.ratio", &[]);
    refused(
        &run,
        &turnaround_scene("pitch: 1.7, entry_radius: Some(5e-324)"),
        "path.entry_radius",
        &[],
    );
    refused(
        &run,
        &turnaround_scene("pitch: 1.7, circle_radius: 1e200"),
        "path.circle_radius",
        &[],
    );
    refused(
        &run,
        &scene(
            "Standard()",
            "Turnaround(pitch: 1.7)",
            "(speed: 1.0, start: ArcLength(0.0))",
            "(start: 0.0, end: 1.0)",
            "Turnaround(ratios: [1.0], entry_radii: [5e-324])",
        ),
        "study.entry_radii",
        &[],
    );
    refused(
        &run,
        &scene(
            "Standard()",
            "Spiral(pitch: 0.55)",
            "(speed: 1.0, start: Turn(16.0))",
            "(start: 0.0, end: 0.0)",
            "MinPitch(circle_radius: 5e-324, scan: (0.4, 0.6), scan_step: 0.05, tolerance: 1e-6)",
        ),
        "study.circle_radius",
        &[],
    );
    refused(
        &run,
        &scene(
            "Standard()",
            "Circle(radius: 1e200)",
            "(speed: 1.0, start: Fit)",
            "(start: 0.0, end: 1.0, step: 1.0)",
            "Trajectory()",
        ),
        "path.radius",
        &[],
    );
}

#[test]
fn a_sweep_to_a_body_count_of_1e20_is_refused_at_its_set_argument() {
    // The --set value is refused before it reaches the scene (an integer
    // field takes at most 2^53), naming the argument, not a scene line.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.ron");
    std::fs::write(&file, spiral_scene("Standard()", "0.55")).unwrap();
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args([
            "sweep",
            "--set",
            "dragon.body_count=1e20",
            file.to_str().unwrap(),
            "--out",
        ])
        .arg(&out)
        .assert()
        .failure()
        .code(1)
        .stderr(predicate::str::contains("panicked").not())
        .stderr(predicate::str::contains(
            "--set dragon.body_count=1e20: the field takes a whole number",
        ));
    assert!(
        !out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(),
        "nothing written"
    );
}

/// The three paths of the issue: each ran with exit 0 and speeds from −20
/// to +10 m/s.
#[test]
fn paths_the_chain_cannot_follow_are_refused_with_time_handle_and_field() {
    let run = ["run"];
    refused(
        &run,
        &turnaround_scene("pitch: 1.7, circle_radius: 0.5"),
        "path.circle_radius",
        &["at t = ", "handle ", "backwards"],
    );
    refused(
        &run,
        &turnaround_scene("pitch: 1.7, entry_radius: Some(1.0)"),
        "path.entry_radius",
        &["at t = ", "handle ", "backwards"],
    );
    refused(
        &run,
        &scene(
            "Standard()",
            "Serpentine(radius: 0.9, arcs: 12, lead_in: 400.0)",
            "(speed: 1.0, start: Fit)",
            "(start: 0.0, end: 60.0, step: 1.0)",
            "Trajectory()",
        ),
        "path.radius",
        &["at t = ", "handle 1 (body 1)"],
    );
}

/// Found by the property tests: a short dragon on a turnaround whose
/// handle 1 jumps forward 0.45 m at t = 75.246 s with positive speeds at
/// every sample (a new first root appears ahead of it, where its speed is
/// unbounded); the trapezoid rule on the samples' speeds covered the jump.
#[test]
fn a_handle_that_jumps_forward_with_positive_speeds_is_refused() {
    let text = "Scene(dragon: Standard(head_length: 3.112780373948409, body_length: 0.6, tail_length: 0.6, \
                body_count: 0, width: 0.05, hole_offset: 0.06516005983429636), \
                path: Turnaround(pitch: 1.9981008046623787, circle_radius: 3.633138790533186, \
                ratio: 1.4716289726099603), head: (start: ArcLength(-64.02839675212252)), \
                time: (start: -25.109597512063445, end: 75.8159543245495), study: Trajectory())";
    refused(&["run"], text, "path.circle_radius", &["t = 75.24", "jumps"]);
}

/// The engine model is refused the same motion, in the same terms, before
/// it stops on a joint gap.
#[test]
fn the_engine_model_refuses_the_same_paths_at_the_same_field() {
    refused(
        &["run", "--model", "engine"],
        &turnaround_scene("pitch: 1.7, circle_radius: 0.5"),
        "path.circle_radius",
        &["backwards"],
    );
}

#[test]
fn a_circle_tighter_than_a_board_blames_its_radius_not_the_start() {
    refused(
        &["run"],
        &scene(
            "Standard()",
            "Circle(radius: 1.0, laps: 100)",
            "(speed: 1.0, start: Fit)",
            "(start: 0.0, end: 1.0, step: 1.0)",
            "Trajectory()",
        ),
        "path.radius",
        &["at least half"],
    );
}

fn shipped(name: &str) -> benchdragon::scene::Scene {
    load_scene(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenes")
            .join(name),
    )
    .unwrap()
}

#[test]
fn the_contest_tables_are_continuous() {
    for name in [
        "q1_coil_in.ron",
        "q4_turnaround.ron",
        "formation_serpentine.ron",
        "formation_circle.ron",
    ] {
        let sc = shipped(name);
        let model = AnalyticModel::new(sc.path.as_ref(), &sc.dragon, head_motion(&sc));
        let states = model.trajectory(&sc.times).unwrap();
        let found = check_continuity(&model, &states, &ContinuityOptions::default()).unwrap();
        assert_eq!(found, None, "{name}");
    }
}

/// A table whose handle 100 is moved 0.3 m back at one sample (as a jump
/// would move it) is caught in the interval before that sample, to 1e-9 s.
#[test]
fn a_handle_moved_between_samples_is_caught_at_that_interval() {
    let sc = shipped("q1_coil_in.ron");
    let model = AnalyticModel::new(sc.path.as_ref(), &sc.dragon, head_motion(&sc));
    let mut states = model.trajectory(&sc.times[..40]).unwrap();
    states[20].s[100] -= 0.3;
    let found = check_continuity(&model, &states, &ContinuityOptions::default()).unwrap();
    let Some(Discontinuity::Jump {
        t0,
        t1,
        handle,
        advance,
        ..
    }) = found
    else {
        panic!("not caught: {found:?}");
    };
    assert_eq!(handle, 100);
    assert!(t1 - t0 <= 1e-9 && (t1 - 20.0).abs() <= 1e-9, "[{t0}, {t1}]");
    assert!((advance + 0.3).abs() < 1e-6, "advance {advance}");
}

/// A negative speed at a sample is reported with its time and handle.
#[test]
fn a_negative_speed_is_reported_with_its_time_and_handle() {
    let sc = shipped("q1_coil_in.ron");
    let model = AnalyticModel::new(sc.path.as_ref(), &sc.dragon, head_motion(&sc));
    let mut states = model.trajectory(&sc.times[..10]).unwrap();
    states[7].speed[42] = -0.5;
    let found = check_continuity(&model, &states, &ContinuityOptions::default()).unwrap();
    assert_eq!(
        found,
        Some(Discontinuity::BadSpeed {
            t: 7.0,
            handle: 42,
            speed: -0.5
        })
    );
}

/// The S-curve candidates of question 4's shortening study still load: the
/// ratio bound (1e-4..=1e4) leaves the contest's 1–4 alone.
#[test]
fn question_4_still_loads() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q4_turnaround.ron")).unwrap();
    parse_scene(&text, "q4.ron").unwrap();
}

/// Refusing a 99,998-board dragon wound 440 times round a 60 m circle took
/// 3.9 GB (the start check collected every pair of boards whose discs
/// meet, billions of them): it must now be refused under a 500 MB
/// address-space limit, naming the overlap.
#[cfg(target_os = "linux")]
#[test]
fn refusing_a_dragon_wound_on_itself_costs_bounded_memory() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("s.ron");
    std::fs::write(
        &file,
        scene(
            "Standard(body_count: 99996)",
            "Circle(radius: 60.0, laps: 1000)",
            "(speed: 1.0, start: Fit)",
            "(start: 0.0, end: 1.0, step: 1.0)",
            "Trajectory()",
        ),
    )
    .unwrap();
    let out = dir.path().join("out");
    std::process::Command::new("sh")
        .args([
            "-c",
            "ulimit -v 500000 && exec \"$0\" \"$@\"",
            env!("CARGO_BIN_EXE_benchdragon"),
            "run",
        ])
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .output()
        .map(|o| {
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{err}");
            assert!(
                err.contains("field `head.start`") && err.contains("overlap by"),
                "{err}"
            );
        })
        .unwrap();
}
