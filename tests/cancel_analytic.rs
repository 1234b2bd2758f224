//! An analytic run stops early once its token is cancelled, before its
//! first state or from another thread midway through its table, and says
//! so as `SceneError::Cancelled` (never a finished report); an uncancelled
//! token changes nothing.

use benchdragon::cancel::CancelToken;
use benchdragon::run::{run_analytic, run_analytic_cancellable};
use benchdragon::scene::{parse_scene, Scene, SceneError};
use std::path::Path;

/// Question 1's scene, its table sampled every `step` seconds, without its
/// workbook.
fn q1(step: &str) -> Scene {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/q1_coil_in.ron");
    let text = std::fs::read_to_string(&file).expect("scenes/q1_coil_in.ron");
    let old = "time: (start: 0.0, end: 300.0, step: 1.0)";
    assert!(text.contains(old), "question 1's time span is where the test edits it");
    let text = text
        .replacen(old, &format!("time: (start: 0.0, end: 300.0, step: {step})"), 1)
        // A workbook holds at most 16,384 columns of samples.
        .replacen("xlsx: Some(\"result1\")", "xlsx: None", 1);
    parse_scene(&text, "q1_coil_in.ron").expect("scene parses")
}

#[test]
fn a_cancelled_token_stops_the_run_at_its_start_check() {
    let token = CancelToken::new();
    token.cancel();
    match run_analytic_cancellable(&q1("1.0"), &token) {
        Err(SceneError::Cancelled { t, file }) => {
            assert_eq!(t, 0.0);
            assert_eq!(file, "q1_coil_in.ron");
        }
        other => panic!("expected Cancelled, got {:?}", other.map(|r| r.states.len())),
    }
}

#[test]
fn a_table_is_cancelled_from_another_thread_before_its_end() {
    // 30,001 instants: a few hundred milliseconds of chain solves at the
    // least, cancelled after 20 ms.
    let scene = q1("0.01");
    let token = CancelToken::new();
    let remote = token.clone();
    let stopper = std::thread::spawn(move || {
        std::thread::sleep(std::time::Duration::from_millis(20));
        remote.cancel();
    });
    let result = run_analytic_cancellable(&scene, &token);
    stopper.join().expect("stopper thread");
    match result {
        Err(SceneError::Cancelled { t, .. }) => assert!((0.0..300.0).contains(&t), "stopped at t = {t} s"),
        Err(other) => panic!("expected Cancelled, got {other}"),
        Ok(r) => panic!("the run finished ({} states) although cancelled", r.states.len()),
    }
}

#[test]
fn an_uncancelled_token_gives_the_plain_run() {
    let scene = q1("1.0");
    let plain = run_analytic(&scene).expect("runs");
    let with_token = run_analytic_cancellable(&scene, &CancelToken::new()).expect("runs");
    assert_eq!(plain.states.len(), with_token.states.len());
    for (a, b) in plain.states.iter().zip(&with_token.states) {
        assert!(a.position == b.position && a.speed == b.speed, "t = {} s differs", a.t);
    }
}
