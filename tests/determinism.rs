//! The same scene gives byte-identical `trajectory.csv` and `summary.json`
//! on every run and with any number of rayon threads, and question 1's
//! trajectory hashes to a stored constant (FNV-1a, 64 bits), as box2d's
//! `test_determinism.c` does. A change of the constant is a change of the
//! numbers: check why before updating it.

use benchdragon::output::report_files;
use benchdragon::run::run_analytic;
use benchdragon::scene::{load_scene, Labels};
use std::path::Path;

/// FNV-1a 64 of question 1's `trajectory.csv` (scenes/q1_coil_in.ron).
/// A change of the chain solver that moves a handle by less than its
/// tolerance can still flip a printed last digit; the value was last
/// renewed when the solver began expanding the root's sample in a Taylor
/// series (the table then moved by at most 1.3e-11 m and 1e-12 m/s).
const Q1_TRAJECTORY_FNV1A: u64 = 0xa4d5_c4ff_7cb3_d308;

/// FNV-1a, 64 bits: stable across Rust versions, unlike `std::hash`.
fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// `trajectory.csv` and `summary.json` of `scene` run in a pool of `threads`.
fn files(scene: &str, threads: usize) -> (Vec<u8>, Vec<u8>) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(scene);
    let scene = load_scene(&path).expect("scene loads");
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    let report = pool.install(|| run_analytic(&scene)).expect("scene runs");
    let files = report_files(&report, Labels::En).expect("files");
    let get = |name: &str| {
        files
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, b)| b.clone())
            .expect(name)
    };
    (get("trajectory.csv"), get("summary.json"))
}

#[test]
fn question_one_is_byte_identical_across_runs_and_thread_counts() {
    let reference = files("q1_coil_in.ron", 1);
    for threads in [1, 2, 4] {
        let again = files("q1_coil_in.ron", threads);
        assert!(again.0 == reference.0, "trajectory.csv differs with {threads} threads");
        assert!(again.1 == reference.1, "summary.json differs with {threads} threads");
    }
}

#[test]
fn question_two_is_byte_identical_across_thread_counts() {
    let reference = files("q2_collision.ron", 1);
    for threads in [2, 4] {
        let again = files("q2_collision.ron", threads);
        assert!(again.0 == reference.0, "trajectory.csv differs with {threads} threads");
        assert!(again.1 == reference.1, "summary.json differs with {threads} threads");
    }
}

#[test]
fn question_one_trajectory_matches_its_stored_hash() {
    let (csv, _) = files("q1_coil_in.ron", 2);
    let h = fnv1a64(&csv);
    assert_eq!(h, Q1_TRAJECTORY_FNV1A, "FNV-1a of trajectory.csv is {h:#018x}");
}
