//! The command line, driven through the binary: good runs write whole
//! output folders; bad input gives an error naming file, line and field, a
//! non-zero exit, no panic and no files.

use assert_cmd::cargo::cargo_bin_cmd;
use calamine::{open_workbook, Data, Reader, Xlsx};
use predicates::prelude::*;

mod common;
use common::{write_scene, TINY};

/// Runs `benchdragon run` on `text` and expects failure with `needles` in stderr.
fn fails_with(text: &str, needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "bad.ron", text);
    let out = dir.path().join("out");
    let mut assert = cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .assert()
        .failure()
        .code(1)
        .stderr(predicate::str::contains("panicked").not())
        .stderr(predicate::str::contains("bad.ron"));
    for n in needles {
        assert = assert.stderr(predicate::str::contains(*n));
    }
    let left: Vec<_> = std::fs::read_dir(&out).map(|d| d.collect()).unwrap_or_default();
    assert!(left.is_empty(), "a failed run left files in --out: {left:?}");
}

#[test]
fn a_tiny_scene_writes_csv_workbook_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("out");
    let output = cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json"])
        .assert()
        .success()
        .stderr(predicate::str::contains("tiny [trajectory"))
        .get_output()
        .stdout
        .clone();
    let line = String::from_utf8(output).unwrap();
    let v: serde_json::Value = serde_json::from_str(line.trim()).unwrap();
    assert_eq!(v["scene"], "tiny");
    assert_eq!(v["study"], "trajectory");
    let csv = std::fs::read_to_string(out.join("tiny/trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,handle,x,y,speed"));
    assert_eq!(lines.count(), 11 * 6);
    assert!(csv.contains("\n0,0,8.800000000000,"));
    let mut wb: Xlsx<_> = open_workbook(out.join("tiny/result1.xlsx")).unwrap();
    let pos = wb.worksheet_range("positions").unwrap();
    assert_eq!(pos.get_size(), (1 + 2 * 6, 1 + 11));
    assert_eq!(pos.get_value((0, 1)), Some(&Data::String("0 s".into())));
    assert_eq!(pos.get_value((1, 0)), Some(&Data::String("head x (m)".into())));
    assert_eq!(pos.get_value((12, 0)), Some(&Data::String("tail (rear) y (m)".into())));
    let speeds = wb.worksheet_range("speeds").unwrap();
    assert_eq!(speeds.get_value((5, 0)), Some(&Data::String("tail (m/s)".into())));
}

#[test]
fn chinese_labels_follow_the_contest_template() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--labels",
            "zh",
            "-q",
        ])
        .assert()
        .success();
    let mut wb: Xlsx<_> = open_workbook(out.join("tiny/result1.xlsx")).unwrap();
    let pos = wb.worksheet_range("位置").unwrap();
    assert_eq!(pos.get_value((1, 0)), Some(&Data::String("龙头x (m)".into())));
    assert_eq!(pos.get_value((3, 0)), Some(&Data::String("第1节龙身x (m)".into())));
    assert_eq!(pos.get_value((12, 0)), Some(&Data::String("龙尾（后）y (m)".into())));
    let sp = wb.worksheet_range("速度").unwrap();
    assert_eq!(sp.get_value((1, 0)), Some(&Data::String("龙头 (m/s)".into())));
}

#[test]
fn a_syntax_error_names_the_line() {
    // The closing parenthesis of `time` is missing: the reader notices at `study`.
    fails_with(
        &TINY.replace("step: 1.0),", "step: 1.0"),
        &["bad.ron:8:5:", "Expected comma"],
    );
}

#[test]
fn an_unknown_field_is_named() {
    fails_with(&TINY.replace("speed: 1.0,", "sped: 1.0,"), &["bad.ron:6:", "sped"]);
}

#[test]
fn a_wrong_type_is_named() {
    fails_with(&TINY.replace("pitch: 0.55", "pitch: \"wide\""), &["bad.ron:5:"]);
}

#[test]
fn a_non_positive_pitch_is_refused() {
    fails_with(
        &TINY.replace("pitch: 0.55", "pitch: -0.55"),
        &["bad.ron:5:", "path.pitch", "> 0"],
    );
    fails_with(&TINY.replace("pitch: 0.55", "pitch: 0.0"), &["path.pitch"]);
}

#[test]
fn a_non_finite_number_is_refused() {
    fails_with(&TINY.replace("pitch: 0.55", "pitch: NaN"), &["path.pitch", "finite"]);
    fails_with(
        &TINY.replace("speed: 1.0", "speed: inf"),
        &["bad.ron:6:", "head.speed", "finite"],
    );
}

#[test]
fn a_step_the_times_cannot_resolve_is_refused() {
    // A head slow enough to stay on the spiral until t = 1e16 s, where a
    // double steps by 2 s: 1e16 + 1 is 1e16, and the samples collapse.
    let slow = TINY.replace("speed: 1.0", "speed: 1e-17");
    fails_with(
        &slow.replace(
            "time: (start: 0.0, end: 10.0, step: 1.0)",
            "time: (start: 1e16, end: 10000000000000010.0, step: 1.0)",
        ),
        &[
            "bad.ron:7:",
            "field `time.step`: a step of 1 s is below the resolution of times",
            "at least 1e-12 × |t| = 1.000000000000001e4 s",
            "(time.start + step = 1e16 s)",
        ],
    );
    // Distinct, but below 1e-12 × |t|: unevenly spaced samples.
    fails_with(
        &slow.replace(
            "time: (start: 0.0, end: 10.0, step: 1.0)",
            "time: (start: 1e6, end: 1000000.000001, step: 1e-7)",
        ),
        &[
            "bad.ron:7:",
            "field `time.step`",
            "at least 1e-12 × |t| = 1.000000000001e-6 s",
        ],
    );
}

#[test]
fn a_non_positive_spacing_is_refused() {
    fails_with(
        &TINY.replace("Standard(body_count: 3)", "Standard(body_count: 3, hole_offset: 1.2)"),
        &["bad.ron:4:", "dragon.", "handle spacing"],
    );
}

#[test]
fn a_start_the_dragon_cannot_trail_behind_is_refused() {
    fails_with(
        &TINY
            .replace("Spiral(pitch: 0.55)", "Spiral(pitch: 0.55, direction: Outward)")
            .replace("Turn(16.0)", "Turn(0.5)"),
        &["bad.ron:6:", "head.start", "cannot trail behind"],
    );
}

#[test]
fn a_head_that_reaches_the_centre_is_refused() {
    fails_with(
        &TINY.replace("end: 10.0", "end: 500.0"),
        &["bad.ron:7:", "time.end", "centre"],
    );
}

#[test]
fn a_start_point_off_the_path_is_refused() {
    fails_with(
        &TINY.replace("Turn(16.0)", "Point(8.8, 0.1)"),
        &["head.start", "not on the path"],
    );
}

/// Ten boards on a circle of 2 m radius (12.6 m round): the dragon's 20 m
/// of chain lies on itself at the start.
const WRAPPED: &str = r#"
Scene(
    name: "wrapped",
    dragon: Standard(body_count: 8),
    path: Circle(radius: 2.0, laps: 4),
    head: (speed: 1.0, start: Fit),
    time: (start: 0.0, end: 2.0, step: 1.0),
    study: Trajectory(report_times: [0.0]),
)
"#;

#[test]
fn a_path_under_the_dragon_that_it_lies_on_twice_is_refused() {
    fails_with(
        WRAPPED,
        &["bad.ron:6:", "head.start", "overlap", "crosses", "allow_overlap"],
    );
}

#[test]
fn an_overlap_at_the_start_is_run_when_the_scene_allows_it() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(
        dir.path(),
        "wrapped.ron",
        &WRAPPED.replace(
            "Trajectory(report_times: [0.0])",
            "Trajectory(report_times: [0.0], allow_overlap: true)",
        ),
    );
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
        .assert()
        .success();
    assert!(out.join("wrapped/summary.json").is_file());
}

#[test]
fn one_bad_scene_writes_nothing_for_the_good_ones() {
    let dir = tempfile::tempdir().unwrap();
    let good = write_scene(dir.path(), "good.ron", TINY);
    let bad = write_scene(dir.path(), "bad.ron", &TINY.replace("end: 10.0", "end: 500.0"));
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args([
            "run",
            good.to_str().unwrap(),
            bad.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .assert()
        .failure();
    let left: Vec<_> = std::fs::read_dir(&out).map(|d| d.collect()).unwrap_or_default();
    assert!(left.is_empty());
}

#[test]
fn a_missing_scene_file_is_an_error() {
    cargo_bin_cmd!("benchdragon")
        .args(["run", "no/such/scene.ron", "--out", "unused"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("no/such/scene.ron"));
}

#[test]
fn render_draws_a_picture_at_a_time() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let png = dir.path().join("dragon.png");
    cargo_bin_cmd!("benchdragon")
        .args([
            "render",
            scene.to_str().unwrap(),
            "--at",
            "5",
            "-o",
            png.to_str().unwrap(),
        ])
        .assert()
        .success();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let svg = dir.path().join("dragon.svg");
    cargo_bin_cmd!("benchdragon")
        .args(["render", scene.to_str().unwrap(), "-o", svg.to_str().unwrap()])
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(text.matches("<polygon").count(), 5, "one polygon per board");
}

#[test]
fn render_refuses_an_unknown_picture_format_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("dragon.gif");
    cargo_bin_cmd!("benchdragon")
        .args(["render", scene.to_str().unwrap(), "-o", out.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains(".svg or .png"));
    assert!(!out.exists());
}

#[test]
fn animate_writes_one_self_contained_page() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let html = dir.path().join("dragon.html");
    cargo_bin_cmd!("benchdragon")
        .args([
            "animate",
            scene.to_str().unwrap(),
            "-o",
            html.to_str().unwrap(),
            "--engine",
        ])
        .assert()
        .success();
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("<canvas"));
    assert!(
        !page.contains("src=\"http") && !page.contains("href=\"http"),
        "no external resources"
    );
    assert!(
        page.contains("\"engine\"") && page.contains("\"analytic\""),
        "both models drawn"
    );
}

#[test]
fn animate_and_render_never_write_over_their_scene_or_a_name_of_another_kind() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let refused = |args: &[&str], needle: &str| {
        cargo_bin_cmd!("benchdragon")
            .current_dir(dir.path())
            .args(args)
            .assert()
            .failure()
            .code(1)
            .stderr(predicate::str::contains("panicked").not())
            .stderr(predicate::str::contains(needle));
    };
    // The page must be named .html: the scene itself, or any other name, is refused.
    refused(&["animate", "tiny.ron", "-o", "tiny.ron"], "must end in .html");
    refused(&["animate", "tiny.ron", "-o", "page.txt"], "must end in .html");
    assert!(!dir.path().join("page.txt").exists());
    // A scene whose name is the output's, reached however the name is written.
    std::fs::copy(&scene, dir.path().join("s.html")).unwrap();
    std::fs::copy(&scene, dir.path().join("s.svg")).unwrap();
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    std::os::unix::fs::symlink("s.html", dir.path().join("link.html")).unwrap();
    for out in ["s.html", "./s.html", "sub/../s.html", "link.html"] {
        refused(
            &["animate", "s.html", "-o", out],
            "that this command reads; not replaced",
        );
    }
    refused(
        &["render", "s.svg", "-o", "sub/../s.svg"],
        "that this command reads; not replaced",
    );
    for name in ["tiny.ron", "s.html", "s.svg"] {
        assert_eq!(
            std::fs::read_to_string(dir.path().join(name)).unwrap(),
            TINY,
            "{name} was touched"
        );
    }
    // Another page beside the scene is written, and written again.
    for _ in 0..2 {
        cargo_bin_cmd!("benchdragon")
            .current_dir(dir.path())
            .args(["animate", "s.html", "-o", "page.HTML"])
            .assert()
            .success();
    }
    assert!(std::fs::read_to_string(dir.path().join("page.HTML"))
        .unwrap()
        .contains("<canvas"));
}

#[test]
fn a_name_svg_cannot_hold_is_refused_and_every_svg_written_is_xml() {
    let dir = tempfile::tempdir().unwrap();
    let pictures = TINY.replace(
        r#"xlsx: "result1")"#,
        r#"xlsx: "result1", pictures: Some(Svg), animation: true)"#,
    );
    // Control characters (written as RON escapes), a noncharacter, and a
    // file stem with a control character when the scene has no name.
    for (file, name) in [
        ("ctl.ron", r#"name: "bad\u{1}name","#),
        ("del.ron", r#"name: "bad\u{7f}","#),
        ("tab.ron", r#"name: "one\ttwo","#),
        ("nonchar.ron", r#"name: "x\u{fffe}","#),
        ("linesep.ron", r#"name: "a\u{2028}b","#),
        ("stem\u{1b}[31m.ron", ""),
    ] {
        let text = pictures.replace(r#"name: "tiny","#, name);
        let scene = write_scene(dir.path(), file, &text);
        let out = dir.path().join("out");
        cargo_bin_cmd!("benchdragon")
            .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap()])
            .assert()
            .failure()
            .code(1)
            .stderr(predicate::str::contains("panicked").not())
            .stderr(predicate::str::contains("field `name`"))
            .stderr(predicate::str::contains(", at character "));
        assert!(!out.exists(), "{file}: a refused scene wrote files");
    }
    // What XML escapes is kept, and every picture written parses as XML.
    let text = pictures.replace(r#"name: "tiny","#, r#"name: "a & <b> \"c\" 'd' ]]> é 龙 \u{10348}","#);
    let scene = write_scene(dir.path(), "escaped.ron", &text);
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
        .assert()
        .success();
    let mut svgs = 0;
    for entry in std::fs::read_dir(out.join("escaped")).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "svg") {
            let text = std::fs::read_to_string(&p).unwrap();
            let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            svgs += 1;
            if p.ends_with("dragon_start.svg") {
                let titled = doc.descendants().any(|n| {
                    n.text()
                        .is_some_and(|t| t.contains("a & <b> \"c\" 'd' ]]> é 龙 \u{10348}"))
                });
                assert!(titled, "the title is not in {}", p.display());
            }
        }
    }
    assert_eq!(svgs, 4, "dragon_start, dragon_end, trajectories, speeds");
}

#[test]
fn a_negative_zero_is_written_as_zero_in_the_json() {
    let dir = tempfile::tempdir().unwrap();
    // A span from -0.0: every report row at its start has t = -0.0.
    let text = TINY
        .replace("start: 0.0, end: 10.0", "start: -0.0, end: 10.0")
        .replace("report_times: [0.0, 10.0]", "report_times: [-0.0, 10.0]");
    let scene = write_scene(dir.path(), "negzero.ron", &text);
    let out = dir.path().join("out");
    let stdout = cargo_bin_cmd!("benchdragon")
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--json",
            "-q",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let line = String::from_utf8(stdout).unwrap();
    let file = std::fs::read_to_string(out.join("negzero/summary.json")).unwrap();
    fn negative_zeros(v: &serde_json::Value) -> usize {
        match v {
            serde_json::Value::Number(n) => usize::from(n.as_f64().is_some_and(|x| x == 0.0 && x.is_sign_negative())),
            serde_json::Value::Array(a) => a.iter().map(negative_zeros).sum(),
            serde_json::Value::Object(o) => o.values().map(negative_zeros).sum(),
            _ => 0,
        }
    }
    for json in [&line, &file] {
        let v: serde_json::Value = serde_json::from_str(json.trim()).unwrap();
        assert_eq!(negative_zeros(&v), 0, "{json}");
        assert_eq!(v["report"][0]["t"].to_string(), "0.0");
    }
}

#[test]
fn a_sweep_refuses_a_field_set_twice() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("out");
    let sweep = |sets: &[&str]| {
        let mut args = vec!["sweep", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"];
        for set in sets {
            args.extend(["--set", set]);
        }
        cargo_bin_cmd!("benchdragon").args(args).assert()
    };
    for (sets, needle) in [
        (
            ["path.pitch=0.5,0.6", "path.pitch=0.55"],
            "--set path.pitch: is given twice; give each field one --set",
        ),
        (
            ["path.pitch=0.5", "path.Spiral.pitch=0.55"],
            "--set path.Spiral.pitch: sets the field `path.Spiral.pitch`, as --set path.pitch does",
        ),
    ] {
        sweep(&sets)
            .failure()
            .code(1)
            .stderr(predicate::str::contains("panicked").not())
            .stderr(predicate::str::contains(needle));
        let left: Vec<_> = std::fs::read_dir(&out).map(|d| d.collect()).unwrap_or_default();
        assert!(left.is_empty(), "a refused sweep left files: {left:?}");
    }
    // Two fields make a grid, as before.
    sweep(&["path.pitch=0.5,0.6", "head.speed=1,2"]).success();
    let csv = std::fs::read_to_string(out.join("tiny-sweep/sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 4);
}

#[test]
fn an_out_that_leaves_a_missing_folder_by_dotdot_makes_no_folder() {
    let dir = tempfile::tempdir().unwrap();
    write_scene(dir.path(), "tiny.ron", TINY);
    let bench = |args: &[&str]| {
        cargo_bin_cmd!("benchdragon")
            .current_dir(dir.path())
            .args(args)
            .assert()
    };
    for out in ["o3/../o4", "./o3/../o4", "x/o3/../../o4"] {
        for args in [
            vec!["run", "tiny.ron", "--out", out, "-q"],
            vec!["sweep", "tiny.ron", "--set", "head.speed=1,2", "--out", out, "-q"],
        ] {
            bench(&args)
                .failure()
                .code(1)
                .stderr(predicate::str::contains("panicked").not())
                .stderr(predicate::str::contains(format!("--out: {out}: ")))
                .stderr(predicate::str::contains("does not exist, and reaching `..` from it"));
            let mut left: Vec<_> = std::fs::read_dir(dir.path())
                .unwrap()
                .map(|e| e.unwrap().file_name().into_string().unwrap())
                .collect();
            left.sort();
            assert_eq!(left, ["tiny.ron"], "{args:?} made folders");
        }
    }
    // Through a folder that exists, `..` is as good as any path.
    std::fs::create_dir(dir.path().join("o3")).unwrap();
    bench(&["run", "tiny.ron", "--out", "o3/../o4", "-q"]).success();
    assert!(dir.path().join("o4/tiny/summary.json").is_file());
    assert_eq!(std::fs::read_dir(dir.path().join("o3")).unwrap().count(), 0);
}

#[test]
fn run_writes_pictures_and_the_animation_when_asked() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("out");
    cargo_bin_cmd!("benchdragon")
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--pictures",
            "svg",
            "--animate",
        ])
        .assert()
        .success();
    for f in [
        "dragon_start.svg",
        "dragon_end.svg",
        "trajectories.svg",
        "speeds.svg",
        "animation.html",
    ] {
        assert!(out.join("tiny").join(f).exists(), "{f} missing");
    }
}

#[test]
fn compare_writes_errors_and_a_plot() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "tiny.ron", TINY);
    let out = dir.path().join("out");
    let stdout = cargo_bin_cmd!("benchdragon")
        .args([
            "compare",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--json",
        ])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let v: serde_json::Value = serde_json::from_str(String::from_utf8(stdout).unwrap().trim()).unwrap();
    assert!(v["max_position_error"].as_f64().unwrap() < 1e-5, "{v}");
    for f in ["comparison.csv", "summary.json", "error.svg"] {
        assert!(out.join("tiny-compare").join(f).exists(), "{f} missing");
    }
}

#[test]
fn render_refuses_a_time_that_run_refuses() {
    // Question 1's spiral coiled on to 440 s: at 432.875 s handle 1 would
    // move backwards (run refuses the table); render drew it before.
    let dir = tempfile::tempdir().unwrap();
    let scene = TINY
        .replace("Standard(body_count: 3)", "Standard()")
        .replace("end: 10.0", "end: 440.0")
        .replace("[0.0, 10.0]", "[0.0, 430.0]");
    let scene = write_scene(dir.path(), "tight.ron", &scene);
    let out = dir.path().join("late.svg");
    cargo_bin_cmd!("benchdragon")
        .args([
            "render",
            scene.to_str().unwrap(),
            "--at",
            "435",
            "-o",
            out.to_str().unwrap(),
        ])
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "field `path.pitch`: at t = 432.875 s handle 1",
        ))
        .stderr(predicate::str::contains("would move backwards"));
    assert!(!out.exists());
    // Before the fold the picture is drawn.
    cargo_bin_cmd!("benchdragon")
        .args([
            "render",
            scene.to_str().unwrap(),
            "--at",
            "300",
            "-o",
            out.to_str().unwrap(),
        ])
        .assert()
        .success();
    assert!(out.is_file());
}
