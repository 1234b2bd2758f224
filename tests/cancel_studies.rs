//! The studies that build their own models (minimum pitch, question 3;
//! shortening, question 4; speed limit, question 5) stop at their next
//! chain solve once the run's token is cancelled, not only between phases:
//! a study cancelled from another thread midway returns `Cancelled` within
//! a fraction of its uncancelled time, and an uncancelled token gives the
//! contest's answers.
//!
//! How promptly: each run below takes at least a second of CPU uncancelled;
//! cancelled, it returns within milliseconds of the cancel (measured
//! 0.3–14 ms at load average 4–6 on the 2-core machine; printed with
//! `--nocapture`). The bound asserted, [`PROMPT`], leaves room for a loaded
//! machine's scheduling, and is far below the time the study would still
//! have needed had it stopped only between phases.

use benchdragon::analytic::ModelError;
use benchdragon::cancel::CancelToken;
use benchdragon::dragon::DragonSpec;
use benchdragon::path::{SCurve, TurnaroundSpec};
use benchdragon::run::run_analytic_cancellable;
use benchdragon::scene::{parse_scene, SceneError};
use benchdragon::studies::{
    max_head_speed_cancellable, min_pitch_cancellable, shortening_study_cancellable, MinPitchOptions,
    ShorteningOptions, SpeedLimitOptions, StudyError,
};
use std::path::Path;
use std::time::{Duration, Instant};

/// Most time (from the cancel to the study's return) a cancelled study may
/// take: about 20 times the largest latency measured, to survive a loaded machine.
const PROMPT: Duration = Duration::from_millis(250);

/// Runs `work` with a token cancelled from another thread after `after`,
/// and returns its result and how long after the cancel it returned. The
/// work runs in a thread pool of its own: in the shared one, the other
/// tests' uncancelled tasks would hold up its last tasks.
fn cancelled_after<T: Send>(after: Duration, work: impl FnOnce(&CancelToken) -> T + Send) -> (T, Duration) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a thread pool");
    let token = CancelToken::new();
    let remote = token.clone();
    let stopper = std::thread::spawn(move || {
        std::thread::sleep(after);
        remote.cancel();
        Instant::now()
    });
    let result = pool.install(|| work(&token));
    let returned = Instant::now();
    let cancelled_at = stopper.join().expect("stopper thread");
    (result, returned.saturating_duration_since(cancelled_at))
}

fn assert_cancelled<T>(what: &str, result: Result<T, StudyError>, latency: Duration) {
    match result {
        Err(StudyError::Model(ModelError::Cancelled { .. })) => {}
        Err(other) => panic!("{what}: expected Cancelled, got {other}"),
        Ok(_) => panic!("{what}: the study finished although cancelled"),
    }
    assert_prompt(what, latency);
}

fn assert_prompt(what: &str, latency: Duration) {
    println!(
        "{what}: returned {:.3} ms after the cancel",
        latency.as_secs_f64() * 1e3
    );
    assert!(latency < PROMPT, "{what}: returned {latency:?} after the cancel");
}

#[test]
fn a_minimum_pitch_scan_stops_inside_its_clearances() {
    // 251 pitches sampled over the whole passage: seconds of chain solves.
    let opts = MinPitchOptions {
        scan_step: 0.001,
        window_turns: f64::INFINITY,
        ..MinPitchOptions::default()
    };
    let dragon = DragonSpec::contest();
    let (result, latency) = cancelled_after(Duration::from_millis(50), |c| min_pitch_cancellable(&dragon, &opts, c));
    assert_cancelled("minimum pitch", result, latency);
}

#[test]
fn a_speed_limit_scan_stops_inside_its_grid() {
    // A 5 ms grid: 100 times the default's chain solves.
    let sc = SCurve::design(TurnaroundSpec::default()).expect("the contest's S-curve");
    let path = sc.path().expect("its path");
    let opts = SpeedLimitOptions {
        sample_dt: 0.005,
        ..SpeedLimitOptions::default()
    };
    let dragon = DragonSpec::contest();
    let (result, latency) = cancelled_after(Duration::from_millis(50), |c| {
        max_head_speed_cancellable(&path, sc.length(), &dragon, &opts, c)
    });
    assert_cancelled("speed limit", result, latency);
}

#[test]
fn a_shortening_study_stops_inside_its_collision_checks() {
    // The contest's 25 candidates, each checked over its whole passage.
    let opts = ShorteningOptions {
        ratios: vec![1.0, 1.5, 2.0, 3.0, 4.0],
        entry_radii: vec![4.5, 4.0, 3.5, 3.0, 2.5],
        ..ShorteningOptions::default()
    };
    let dragon = DragonSpec::contest();
    let (result, latency) = cancelled_after(Duration::from_millis(100), |c| {
        shortening_study_cancellable(&dragon, &opts, c)
    });
    assert_cancelled("shortening", result, latency);
}

fn scene(name: &str) -> benchdragon::scene::Scene {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name);
    let text = std::fs::read_to_string(&file).expect("scene file");
    parse_scene(&text, name).expect("scene parses")
}

#[test]
fn a_scene_run_passes_its_token_to_the_studies() {
    // Question 4's scene runs its shortening study (about 4 s of CPU).
    let q4 = scene("q4_turnaround.ron");
    let (result, latency) = cancelled_after(Duration::from_millis(300), |c| run_analytic_cancellable(&q4, c));
    match result {
        Err(SceneError::Cancelled { file, .. }) => assert_eq!(file, "q4_turnaround.ron"),
        Err(other) => panic!("expected Cancelled, got {other}"),
        Ok(_) => panic!("the run finished although cancelled"),
    }
    assert_prompt("question 4's scene", latency);
}

#[test]
fn uncancelled_studies_give_the_contest_answers() {
    let token = CancelToken::new();
    let dragon = DragonSpec::contest();
    let q3 = min_pitch_cancellable(&dragon, &MinPitchOptions::default(), &token).expect("question 3");
    assert!((q3.min_pitch - 0.4503373930).abs() < 1e-9, "{}", q3.min_pitch);
    let sc = SCurve::design(TurnaroundSpec::default()).expect("the contest's S-curve");
    let path = sc.path().expect("its path");
    let q5 = max_head_speed_cancellable(&path, sc.length(), &dragon, &SpeedLimitOptions::default(), &token)
        .expect("question 5");
    assert!((q5.max_head_speed - 1.2462663582).abs() < 1e-9, "{}", q5.max_head_speed);
    // The shortening study's lengths, without the collision checks.
    let opts = ShorteningOptions {
        ratios: vec![1.0, 2.0, 4.0],
        entry_radii: vec![4.5],
        check_collisions: false,
        ..ShorteningOptions::default()
    };
    let q4 = shortening_study_cancellable(&dragon, &opts, &token).expect("question 4");
    for row in &q4.rows {
        assert!((row.length - 13.6212449068).abs() < 1e-9, "{}", row.length);
    }
    assert!(!token.is_cancelled());
}
