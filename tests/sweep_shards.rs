//! Sharded sweeps (issue 17): shards of question 2's pitch sweep merge into
//! the bytes of the unsharded sweep, a shard killed midway and resumed
//! gives the same bytes, and the merge refuses missing, duplicated, foreign
//! and unfinished shards, naming them.
//!
//! The truth the bytes are checked against is the in-memory sweep
//! ([`sweep`], no files, no shards) written by [`sweep_csv`] and
//! [`sweep_figure`]: the path that existed before shards did.

use assert_cmd::cargo::cargo_bin_cmd;
use benchdragon::scene::parse_set;
use benchdragon::sweep::{sweep, sweep_csv, sweep_figure};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/q2_collision.ron");
/// 13 points: enough for 7 shards of two points (one of one).
const PITCHES: &str = "path.pitch=0.44:0.56:0.01";
/// A guard against runs that never end; far above what these take.
const GUARD: Duration = Duration::from_secs(120);

/// The sweep folder under `out`.
fn folder(out: &Path) -> PathBuf {
    out.join("q2_collision-sweep")
}

/// `benchdragon ARGS` with `env`, expected to succeed.
fn ok(args: &[&str], env: &[(&str, &str)]) {
    let mut cmd = cargo_bin_cmd!("benchdragon");
    cmd.args(args).arg("-q").timeout(GUARD);
    cmd.env_remove("SLURM_ARRAY_TASK_ID").env_remove("JOB_COMPLETION_INDEX");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.assert().success();
}

/// `benchdragon ARGS`, expected to fail without a panic; returns stderr.
fn fails(args: &[&str], env: &[(&str, &str)]) -> String {
    let mut cmd = cargo_bin_cmd!("benchdragon");
    cmd.args(args).timeout(GUARD);
    cmd.env_remove("SLURM_ARRAY_TASK_ID").env_remove("JOB_COMPLETION_INDEX");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let out = cmd.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    err
}

fn merge(dir: &Path) -> String {
    let out = cargo_bin_cmd!("benchdragon")
        .args(["sweep-merge", dir.to_str().unwrap()])
        .timeout(GUARD)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!err.contains("panicked"), "{err}");
    if out.status.success() {
        String::new()
    } else {
        assert_eq!(out.status.code(), Some(1), "{err}");
        err
    }
}

/// `sweep SCENE --set SET --out OUT EXTRA…`.
fn sweep_args<'a>(scene: &'a str, set: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["sweep", scene, "--set", set, "--out", out];
    args.extend_from_slice(extra);
    args
}

/// Runs shard `k` of `n` of `set` into `out`.
fn shard(out: &Path, set: &str, k: usize, n: usize) {
    let spec = format!("{k}/{n}");
    ok(&sweep_args(SCENE, set, out.to_str().unwrap(), &["--shard", &spec]), &[]);
}

/// The in-memory sweep's `sweep.csv` and `sweep.svg`.
fn truth(set: &str) -> (Vec<u8>, Vec<u8>) {
    let source = std::fs::read_to_string(SCENE).unwrap();
    let points = sweep(&source, SCENE, &[parse_set(set).unwrap()], &|| ()).unwrap();
    (sweep_csv(&points).unwrap(), sweep_figure(&points).unwrap())
}

fn assert_bytes(dir: &Path, (csv, svg): &(Vec<u8>, Vec<u8>), what: &str) {
    assert!(
        std::fs::read(dir.join("sweep.csv")).unwrap() == *csv,
        "{what}: sweep.csv differs"
    );
    assert!(
        std::fs::read(dir.join("sweep.svg")).unwrap() == *svg,
        "{what}: sweep.svg differs"
    );
}

#[test]
fn one_three_and_seven_shards_merge_into_the_unsharded_bytes() {
    let want = truth(PITCHES);
    let tmp = tempfile::tempdir().unwrap();
    let whole = tmp.path().join("whole");
    ok(&sweep_args(SCENE, PITCHES, whole.to_str().unwrap(), &[]), &[]);
    assert_bytes(&folder(&whole), &want, "unsharded");
    for n in [1, 3, 7] {
        let out = tmp.path().join(format!("n{n}"));
        // Run in reverse: the merge must not depend on the order shards ran.
        for k in (1..=n).rev() {
            shard(&out, PITCHES, k, n);
        }
        assert!(!folder(&out).join("sweep.csv").exists(), "a shard wrote sweep.csv");
        assert_eq!(merge(&folder(&out)), "");
        assert_bytes(&folder(&out), &want, &format!("{n} shards"));
    }
}

#[test]
fn env_shards_take_slurm_from_one_and_kubernetes_from_zero() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    let args = sweep_args(SCENE, PITCHES, o, &["--shard", "env/3"]);
    ok(&args, &[("SLURM_ARRAY_TASK_ID", "1")]);
    ok(&args, &[("JOB_COMPLETION_INDEX", "1")]);
    ok(&args, &[("SLURM_ARRAY_TASK_ID", "3"), ("JOB_COMPLETION_INDEX", "0")]);
    let fixed = tmp.path().join("fixed");
    for k in 1..=3 {
        shard(&fixed, PITCHES, k, 3);
        let name = format!("shard-{k}-of-3.csv");
        assert_eq!(
            std::fs::read(folder(&out).join(&name)).unwrap().lines_count(),
            std::fs::read(folder(&fixed).join(&name)).unwrap().lines_count()
        );
    }
    assert_eq!(merge(&folder(&out)), "");
    assert_bytes(&folder(&out), &truth(PITCHES), "env shards");
    let e = fails(&args, &[]);
    assert!(
        e.contains("SLURM_ARRAY_TASK_ID") && e.contains("JOB_COMPLETION_INDEX"),
        "{e}"
    );
    let e = fails(&args, &[("SLURM_ARRAY_TASK_ID", "0")]);
    assert!(e.contains("SLURM_ARRAY_TASK_ID=0 is out of range 1 to 3"), "{e}");
    let e = fails(&args, &[("JOB_COMPLETION_INDEX", "3")]);
    assert!(e.contains("JOB_COMPLETION_INDEX=3 is out of range 0 to 2"), "{e}");
    let e = fails(&sweep_args(SCENE, PITCHES, o, &["--shard", "1/14"]), &[]);
    assert!(e.contains("the grid has 13 points, so at most 13 shards"), "{e}");
}

trait LinesCount {
    fn lines_count(&self) -> usize;
}
impl LinesCount for Vec<u8> {
    fn lines_count(&self) -> usize {
        self.iter().filter(|&&b| b == b'\n').count()
    }
}

/// The number of complete point lines in a shard file (after the header and
/// the column line).
fn points_in(path: &Path) -> usize {
    std::fs::read(path).map_or(0, |b| b.lines_count().saturating_sub(2))
}

#[test]
fn a_shard_killed_midway_and_resumed_gives_the_same_bytes() {
    // 60 points in shard 2 of 2 of 121: long enough (about 0.5 s on two
    // cores) to be killed midway.
    let set = "path.pitch=0.44:0.56:0.001";
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    let file = folder(&out).join("shard-2-of-2.csv");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_benchdragon"))
        .args(["sweep", SCENE, "--set", set, "--out", o, "--shard", "2/2", "-q"])
        .spawn()
        .unwrap();
    let start = Instant::now();
    while points_in(&file) < 3 && start.elapsed() < GUARD {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let written = points_in(&file);
    assert!(
        (3..61).contains(&written),
        "killed after {written} of 61 points: not midway"
    );
    // A torn last line, as a kill during a write leaves it: discarded.
    let mut bytes = std::fs::read(&file).unwrap();
    bytes.extend_from_slice(b"7,0.447,41");
    std::fs::write(&file, &bytes).unwrap();
    ok(&sweep_args(SCENE, set, o, &["--shard", "2/2", "--resume"]), &[]);
    assert_eq!(points_in(&file), 60);
    // Shard 1 killed by truncation inside a line, then resumed twice (the
    // second resume finds everything done).
    shard(&out, set, 1, 2);
    let full = std::fs::read(folder(&out).join("shard-1-of-2.csv")).unwrap();
    let cut = full.len() * 2 / 3;
    std::fs::write(folder(&out).join("shard-1-of-2.csv"), &full[..cut]).unwrap();
    assert!(merge(&folder(&out)).contains("shard-1-of-2.csv: holds"));
    for _ in 0..2 {
        ok(&sweep_args(SCENE, set, o, &["--shard", "1/2", "--resume"]), &[]);
    }
    assert_eq!(points_in(&folder(&out).join("shard-1-of-2.csv")), 61);
    assert_eq!(merge(&folder(&out)), "");
    assert_bytes(&folder(&out), &truth(set), "killed and resumed");
    // The unsharded sweep resumes too.
    let whole = tmp.path().join("whole");
    ok(&sweep_args(SCENE, PITCHES, whole.to_str().unwrap(), &[]), &[]);
    let one = folder(&whole).join("shard-1-of-1.csv");
    let full = std::fs::read(&one).unwrap();
    std::fs::write(&one, &full[..full.len() / 2]).unwrap();
    std::fs::remove_file(folder(&whole).join("sweep.csv")).unwrap();
    ok(&sweep_args(SCENE, PITCHES, whole.to_str().unwrap(), &["--resume"]), &[]);
    assert_bytes(&folder(&whole), &truth(PITCHES), "unsharded, resumed");
}

#[test]
fn merge_refuses_missing_duplicated_foreign_and_unfinished_shards() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let dir = folder(&out);
    for k in 1..=3 {
        shard(&out, PITCHES, k, 3);
    }
    // Missing.
    let two = dir.join("shard-2-of-3.csv");
    let saved = std::fs::read(&two).unwrap();
    std::fs::remove_file(&two).unwrap();
    let e = merge(&dir);
    assert!(e.contains("missing 1 of 3 shards: shard-2-of-3.csv"), "{e}");
    assert!(!dir.join("sweep.csv").exists(), "a refused merge wrote sweep.csv");
    std::fs::write(&two, &saved).unwrap();
    // Duplicated.
    std::fs::write(dir.join("shard-02-of-3.csv"), &saved).unwrap();
    let e = merge(&dir);
    assert!(
        e.contains("shard 2 of 3 is duplicated: shard-02-of-3.csv, shard-2-of-3.csv"),
        "{e}"
    );
    std::fs::remove_file(dir.join("shard-02-of-3.csv")).unwrap();
    // Foreign: shard 3 of another pitch grid, and of another scene text.
    let other = tmp.path().join("other");
    shard(&other, "path.pitch=0.44:0.56:0.02", 3, 3);
    let three = dir.join("shard-3-of-3.csv");
    let saved3 = std::fs::read(&three).unwrap();
    std::fs::copy(folder(&other).join("shard-3-of-3.csv"), &three).unwrap();
    let e = merge(&dir);
    assert!(
        e.contains("shard-3-of-3.csv: a foreign shard, of other --set values (path.pitch (7 values)"),
        "{e}"
    );
    let edited = tmp.path().join("edited/q2_collision.ron");
    std::fs::create_dir_all(edited.parent().unwrap()).unwrap();
    std::fs::write(&edited, std::fs::read_to_string(SCENE).unwrap() + "\n// edited\n").unwrap();
    let spare = tmp.path().join("spare");
    ok(
        &sweep_args(
            edited.to_str().unwrap(),
            PITCHES,
            spare.to_str().unwrap(),
            &["--shard", "3/3"],
        ),
        &[],
    );
    std::fs::copy(folder(&spare).join("shard-3-of-3.csv"), &three).unwrap();
    let e = merge(&dir);
    assert!(e.contains("shard-3-of-3.csv: a foreign shard, of another scene"), "{e}");
    // A renamed shard, and a file that is not a shard at all.
    std::fs::write(&three, &saved3).unwrap();
    std::fs::copy(&three, dir.join("shard-1-of-3.csv")).unwrap();
    std::fs::write(dir.join("shard-4-of-3 (1).csv"), b"hello").unwrap();
    let e = merge(&dir);
    assert!(e.contains("shard-1-of-3.csv: its header says shard 3 of 3"), "{e}");
    assert!(e.contains("shard-4-of-3 (1).csv: not named shard-K-of-N.csv"), "{e}");
    std::fs::remove_file(dir.join("shard-4-of-3 (1).csv")).unwrap();
    shard(&out, PITCHES, 1, 3);
    // Unfinished: the merge says to resume it.
    let full = std::fs::read(&three).unwrap();
    std::fs::write(&three, &full[..full.len() - 5]).unwrap();
    let e = merge(&dir);
    assert!(
        e.contains("shard-3-of-3.csv: holds 3 of its 4 points and a torn last line")
            && e.contains("rerun shard 3 of 3 with --resume"),
        "{e}"
    );
    // Resuming it from another sweep's command line is refused.
    let e = fails(
        &sweep_args(
            SCENE,
            "path.pitch=0.44:0.56:0.02",
            out.to_str().unwrap(),
            &["--shard", "3/3", "--resume"],
        ),
        &[],
    );
    assert!(e.contains("was written for another sweep: other --set values"), "{e}");
    ok(
        &sweep_args(SCENE, PITCHES, out.to_str().unwrap(), &["--shard", "3/3", "--resume"]),
        &[],
    );
    assert_eq!(merge(&dir), "");
    assert_bytes(&dir, &truth(PITCHES), "after the repairs");
}

#[test]
fn a_sweep_that_fails_at_a_grid_point_leaves_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let e = fails(&sweep_args(SCENE, "path.pitch=0.5,-1", out.to_str().unwrap(), &[]), &[]);
    assert!(e.contains("--set path.pitch=-1"), "{e}");
    assert!(!out.exists(), "a failed sweep left {}", out.display());
}
