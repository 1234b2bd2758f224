//! Issue 10, files: the tool never loses or damages anything that is not
//! its own. Through the binary:
//!
//! - a scene whose stem is `.`, `..`, too long or holds a separator is
//!   refused before any file operation, and nothing outside `OUT/STEM/` is
//!   touched;
//! - with several scenes, every output name is checked before any runs,
//!   two scenes of one stem are refused naming both, and nothing is
//!   written unless every scene's folder can be;
//! - `render`/`animate -o` write through a symbolic link (the link stays)
//!   and refuse a FIFO, a folder or a link to nothing, leaving them as
//!   they were; an `OUT/STEM` that is a link or holds a subfolder is not
//!   replaced;
//! - a run killed while it swaps a folder leaves the old or the new folder
//!   whole, and the next run removes what it left behind;
//! - runs into one `--out` at the same time all succeed (they take turns).

use assert_cmd::cargo::cargo_bin_cmd;
use predicates::prelude::*;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::{tiny, write_scene};

/// Every name in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// `benchdragon run SCENES --out OUT -q`, expected to fail without a panic.
fn run_fails(scenes: &[&Path], out: &Path, needles: &[&str]) {
    let mut cmd = cargo_bin_cmd!("benchdragon");
    cmd.arg("run").args(scenes).arg("--out").arg(out).arg("-q");
    let mut a = cmd
        .assert()
        .failure()
        .code(1)
        .stderr(predicate::str::contains("panicked").not());
    for n in needles {
        a = a.stderr(predicate::str::contains(*n));
    }
}

fn run_ok(scenes: &[&Path], out: &Path) {
    let mut cmd = cargo_bin_cmd!("benchdragon");
    cmd.arg("run").args(scenes).arg("--out").arg(out).arg("-q");
    cmd.assert().success();
}

#[test]
fn stems_that_leave_the_output_folder_are_refused_and_nothing_outside_is_touched() {
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path().join("work");
    write_scene(&work, "keep.txt", "the user's file");
    let out = work.join("out");
    std::fs::create_dir_all(out.join("older")).unwrap();
    // `...ron` has the stem `..`, `..ron` the stem `.`.
    for (file, stem) in [("...ron", "\"..\""), ("..ron", "\".\"")] {
        let scene = write_scene(dir.path(), file, &tiny("x"));
        run_fails(&[&scene], &out, &[stem, "`.` or `..`"]);
        assert_eq!(
            std::fs::read_to_string(work.join("keep.txt")).unwrap(),
            "the user's file"
        );
        assert_eq!(names(&out), ["older"], "{file}");
    }
    // A backslash is a plain character in a Linux file name, a separator elsewhere.
    let scene = write_scene(dir.path(), "a\\b.ron", &tiny("x"));
    run_fails(&[&scene], &out, &["path separator"]);
    // Long enough for the folder, too long once the temporary suffix is added.
    let scene = write_scene(dir.path(), &format!("{}.ron", "x".repeat(240)), &tiny("x"));
    run_fails(&[&scene], &out, &["240 bytes long; at most 200"]);
    assert_eq!(names(&out), ["older"]);
}

#[test]
fn with_several_scenes_nothing_is_written_unless_every_output_name_is_good() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let good = write_scene(dir.path(), "good.ron", &tiny("good"));
    let nul = write_scene(
        dir.path(),
        "nul.ron",
        &tiny("nul").replace(r#"xlsx: "result1""#, r#"xlsx: "res\u{0}ult""#),
    );
    run_fails(&[&good, &nul], &out, &["nul.ron", "outputs.xlsx", "NUL"]);
    assert!(names(&out).is_empty(), "{:?}", names(&out));
    let long = write_scene(
        dir.path(),
        "long.ron",
        &tiny("long").replace(r#""result1""#, &format!("{:?}", "r".repeat(300))),
    );
    run_fails(&[&good, &long], &out, &["long.ron", "outputs.xlsx", "at most 200"]);
    assert!(names(&out).is_empty(), "{:?}", names(&out));
}

#[test]
fn two_scenes_with_one_stem_are_refused_naming_both() {
    let dir = tempfile::tempdir().unwrap();
    let a = write_scene(dir.path(), "a/q.ron", &tiny("a"));
    let b = write_scene(dir.path(), "b/q.ron", &tiny("b"));
    let out = dir.path().join("out");
    run_fails(
        &[&a, &b],
        &out,
        &[&a.display().to_string(), &b.display().to_string(), "both write"],
    );
    assert!(names(&out).is_empty());
}

#[test]
fn render_and_animate_write_through_links_and_refuse_fifos_folders_and_dangling_links() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "s.ron", &tiny("s"));
    // The page the link points to is one the tool wrote (a person's own
    // file is refused: see the next test).
    let real = dir.path().join("real.html");
    cargo_bin_cmd!("benchdragon")
        .args(["animate", scene.to_str().unwrap(), "-o", real.to_str().unwrap()])
        .assert()
        .success();
    let first = std::fs::read_to_string(&real).unwrap();
    let link = dir.path().join("link.html");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    cargo_bin_cmd!("benchdragon")
        .args(["animate", scene.to_str().unwrap(), "-o", link.to_str().unwrap()])
        .assert()
        .success();
    assert!(
        link.symlink_metadata().unwrap().file_type().is_symlink(),
        "the link was replaced"
    );
    assert_eq!(std::fs::read_to_string(&real).unwrap(), first);

    // Each command's own kind of name (animate -o must end in .html).
    for (sub, ext) in [("render", "svg"), ("animate", "html")] {
        let fifo = dir.path().join(format!("fifo.{ext}"));
        assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
        let dangling = dir.path().join(format!("dangling.{ext}"));
        std::os::unix::fs::symlink(dir.path().join("nothing"), &dangling).unwrap();
        let folder = dir.path().join(format!("folder.{ext}"));
        std::fs::create_dir(&folder).unwrap();
        for (target, why) in [
            (&fifo, "is a FIFO, not a regular file"),
            (&dangling, "symbolic link to nothing"),
            (&folder, "is a folder, not a regular file"),
        ] {
            cargo_bin_cmd!("benchdragon")
                .args([sub, scene.to_str().unwrap(), "-o", target.to_str().unwrap()])
                .assert()
                .failure()
                .stderr(predicate::str::contains("--out"))
                .stderr(predicate::str::contains(why))
                .stderr(predicate::str::contains("panicked").not());
        }
        use std::os::unix::fs::FileTypeExt as _;
        assert!(fifo.symlink_metadata().unwrap().file_type().is_fifo());
        assert!(dangling.symlink_metadata().unwrap().file_type().is_symlink());
        assert!(folder.is_dir());
    }
    assert!(!dir.path().join("nothing").exists());
}

/// `render -o` and `animate -o` replace a file only if the tool wrote it
/// and nobody changed it since: a person's own page, or the tool's page
/// edited by hand, is left as it is, with an error naming it.
#[test]
fn render_and_animate_replace_only_files_they_wrote_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "s.ron", &tiny("s"));
    for (sub, name) in [("animate", "index.html"), ("render", "picture.svg")] {
        let mine = write_scene(dir.path(), name, "a person's own file");
        let attempt = || {
            cargo_bin_cmd!("benchdragon")
                .args([sub, scene.to_str().unwrap(), "-o", mine.to_str().unwrap()])
                .assert()
        };
        attempt()
            .code(1)
            .stderr(predicate::str::contains("--out"))
            .stderr(predicate::str::contains(name))
            .stderr(predicate::str::contains("did not write"))
            .stderr(predicate::str::contains("panicked").not());
        assert_eq!(std::fs::read_to_string(&mine).unwrap(), "a person's own file");
        // Once removed, the tool writes it, and may write it again.
        std::fs::remove_file(&mine).unwrap();
        attempt().success();
        let written = std::fs::read(&mine).unwrap();
        attempt().success();
        assert_eq!(std::fs::read(&mine).unwrap(), written);
        // Edited by hand, it is the person's again.
        let mut edited = written.clone();
        edited.extend_from_slice(b"\n<!-- my note -->\n");
        std::fs::write(&mine, &edited).unwrap();
        attempt().code(1).stderr(predicate::str::contains("changed since"));
        assert_eq!(std::fs::read(&mine).unwrap(), edited);
    }
}

#[test]
fn an_output_folder_that_the_tool_did_not_write_is_not_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let scene = write_scene(dir.path(), "s.ron", &tiny("s"));
    let out = dir.path().join("out");
    let elsewhere = dir.path().join("elsewhere");
    write_scene(&elsewhere, "precious.txt", "keep");
    std::fs::create_dir_all(&out).unwrap();
    std::os::unix::fs::symlink(&elsewhere, out.join("s")).unwrap();
    run_fails(&[&scene], &out, &["is a symbolic link, not an output folder"]);
    assert!(out.join("s").symlink_metadata().unwrap().file_type().is_symlink());
    std::fs::remove_file(out.join("s")).unwrap();
    write_scene(&out, "s/sub/precious.txt", "keep");
    run_fails(
        &[&scene],
        &out,
        &["sub", "is a folder; an output folder holds only regular files"],
    );
    assert_eq!(std::fs::read_to_string(out.join("s/sub/precious.txt")).unwrap(), "keep");
    assert_eq!(std::fs::read_to_string(elsewhere.join("precious.txt")).unwrap(), "keep");
}

/// Waits up to 60 s for `ready`, panicking (after killing `child`) if it
/// never holds.
fn wait_for(child: &mut std::process::Child, what: &str, ready: impl Fn() -> bool) {
    let until = Instant::now() + Duration::from_secs(60);
    while !ready() {
        if Instant::now() > until || child.try_wait().unwrap().is_some() {
            let _ = child.kill();
            panic!("never saw: {what}");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn summary_name(folder: &Path) -> Option<String> {
    let text = std::fs::read_to_string(folder.join("summary.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    v["name"].as_str().map(String::from)
}

/// The folder holds exactly the three files of a `tiny` run, all readable.
fn assert_whole(folder: &Path, name: &str) {
    assert_eq!(names(folder), ["result1.xlsx", "summary.json", "trajectory.csv"]);
    assert_eq!(summary_name(folder).as_deref(), Some(name));
    assert_eq!(
        std::fs::read_to_string(folder.join("trajectory.csv"))
            .unwrap()
            .lines()
            .count(),
        1 + 11 * 6
    );
}

/// The temporary folders and records a run left for `s` (not its record
/// of what it wrote, `.s.files`, which stays).
fn partials(out: &Path) -> Vec<String> {
    names(out)
        .into_iter()
        .filter(|n| n.starts_with(".s.") && n != ".s.files")
        .collect()
}

#[test]
fn a_run_killed_during_the_swap_leaves_a_whole_folder_and_the_next_run_cleans_up() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("s.ron");
    let out = dir.path().join("out");
    write_scene(dir.path(), "s.ron", &tiny("old"));
    run_ok(&[&scene], &out);
    write_scene(dir.path(), "s.ron", &tiny("new"));
    let spawn = || {
        Command::new(env!("CARGO_BIN_EXE_benchdragon"))
            .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
            .env("BENCHDRAGON_TEST_PAUSE_BEFORE_SWAP_MS", "4000")
            .stderr(Stdio::null())
            .spawn()
            .unwrap()
    };
    // Killed once the new folder is complete, before the swap.
    let mut child = spawn();
    let partial_done = || {
        partials(&out)
            .iter()
            .any(|p| summary_name(&out.join(p)).as_deref() == Some("new"))
    };
    wait_for(&mut child, "a complete temporary folder", partial_done);
    child.kill().unwrap();
    child.wait().unwrap();
    assert_whole(&out.join("s"), "old");
    assert_eq!(partials(&out).len(), 1);
    // Killed after the swap, before the old folder is removed.
    let mut child = spawn();
    wait_for(&mut child, "the new folder in place", || {
        summary_name(&out.join("s")).as_deref() == Some("new")
    });
    child.kill().unwrap();
    child.wait().unwrap();
    assert_whole(&out.join("s"), "new");
    let left = partials(&out);
    assert_eq!(
        left.len(),
        1,
        "the first run's partial folder was not cleaned: {left:?}"
    );
    assert_whole(&out.join(&left[0]), "old");
    // A later run removes what the killed ones left.
    run_ok(&[&scene], &out);
    assert_whole(&out.join("s"), "new");
    assert!(partials(&out).is_empty(), "{:?}", partials(&out));
}

#[test]
fn runs_into_one_output_folder_at_the_same_time_take_turns_and_all_succeed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let scene = write_scene(dir.path(), "s.ron", &tiny("s"));
    for round in 0..3 {
        let children: Vec<_> = (0..6)
            .map(|_| {
                Command::new(env!("CARGO_BIN_EXE_benchdragon"))
                    .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
                    .stderr(Stdio::piped())
                    .spawn()
                    .unwrap()
            })
            .collect();
        for c in children {
            let o = c.wait_with_output().unwrap();
            assert!(
                o.status.success(),
                "round {round}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
        }
        assert_whole(&out.join("s"), "s");
        assert!(partials(&out).is_empty());
    }
}

#[test]
fn a_scene_kept_in_the_folder_its_results_would_replace_is_not_deleted() {
    // A person keeps `ok.ron` and notes in `sc/ok/` and runs it with
    // `--out sc`: its results would replace `sc/ok/`, scene and all.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sc");
    let scene = write_scene(&out.join("ok"), "ok.ron", &tiny("ok"));
    std::fs::write(out.join("ok/notes.csv"), b"mine\n").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_benchdragon"))
        .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "the run replaced the folder holding its scene");
    assert!(err.contains("is not a file this tool wrote"), "{err}");
    assert_eq!(std::fs::read_to_string(&scene).unwrap(), tiny("ok"));
    assert_eq!(std::fs::read(out.join("ok/notes.csv")).unwrap(), b"mine\n");
    assert!(!out.join("ok/summary.json").exists());
}

#[cfg(unix)]
#[test]
fn a_fifo_as_a_scene_or_a_speed_profile_is_refused_at_once_and_a_pipe_with_a_writer_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let fifo = dir.path().join("fifo.ron");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let csv = dir.path().join("fifo.csv");
    assert!(Command::new("mkfifo").arg(&csv).status().unwrap().success());
    let profiled = tiny("p").replace(
        "head: (speed: 1.0, start: Turn(16.0))",
        "head: (start: Turn(16.0), profile: Some(Csv(file: \"fifo.csv\", over: ArcLength)))",
    );
    let profiled = write_scene(dir.path(), "p.ron", &profiled);
    for (scene, needle) in [
        (
            &fifo,
            "fifo.ron: cannot read the scene: it is a FIFO (named pipe), and no scene text came through it",
        ),
        (&profiled, "not a regular file"),
    ] {
        // Before, opening a FIFO with no writer blocked forever.
        let mut child = Command::new(env!("CARGO_BIN_EXE_benchdragon"))
            .args(["run", scene.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let start = std::time::Instant::now();
        while child.try_wait().unwrap().is_none() {
            if start.elapsed() > std::time::Duration::from_secs(30) {
                child.kill().unwrap();
                panic!("{}: still waiting after 30 s", scene.display());
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            !o.status.success() && err.contains(needle),
            "{}: {err}",
            scene.display()
        );
    }
    assert!(!out.exists());
    // A pipe with a writer (as `run <(sed … scene.ron)` gives) is read.
    let mut child = Command::new(env!("CARGO_BIN_EXE_benchdragon"))
        .args(["run", "/dev/stdin", "--out", out.to_str().unwrap(), "-q"])
        .stdin(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::io::Write::write_all(child.stdin.as_mut().unwrap(), tiny("piped").as_bytes()).unwrap();
    drop(child.stdin.take());
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.join("stdin/summary.json").is_file());
}
