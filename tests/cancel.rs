//! An engine run stops at its next step once its token is cancelled, from
//! this thread or another, and says so as `SceneError::Cancelled`.

use benchdragon::cancel::CancelToken;
use benchdragon::run::run_engine_with_progress;
use benchdragon::scene::{load_scene, SceneError};
use std::path::Path;

fn scene(name: &str) -> benchdragon::scene::Scene {
    load_scene(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name)).expect("scene loads")
}

#[test]
fn a_cancelled_token_stops_the_run_before_its_first_step() {
    let token = CancelToken::new();
    token.cancel();
    let err = run_engine_with_progress(&scene("q1_coil_in.ron"), &|_| (), &token).expect_err("cancelled");
    match err {
        SceneError::Cancelled { t, ref file } => {
            assert_eq!(t, 0.0);
            assert!(file.ends_with("q1_coil_in.ron"), "{file}");
        }
        other => panic!("expected Cancelled, got {other}"),
    }
}

#[test]
fn cancelling_from_the_progress_callback_stops_at_the_next_step() {
    // The callback cancels once the run passes t = 2 s; the run stops within
    // one step (1/120 s) after the next sample.
    let token = CancelToken::new();
    let reached = std::cell::Cell::new(0.0_f64);
    let err = run_engine_with_progress(
        &scene("q1_coil_in.ron"),
        &|t| {
            reached.set(t);
            if t >= 2.0 {
                token.cancel();
            }
        },
        &token,
    )
    .expect_err("cancelled");
    match err {
        SceneError::Cancelled { t, .. } => {
            assert!(
                t >= 2.0 && t <= reached.get() + 1.0 / 60.0,
                "stopped at {t} s, last sample {} s",
                reached.get()
            );
        }
        other => panic!("expected Cancelled, got {other}"),
    }
}

#[test]
fn a_contact_search_is_cancelled_from_another_thread() {
    let token = CancelToken::new();
    let remote = token.clone();
    let stopper = std::thread::spawn(move || {
        std::thread::sleep(std::time::Duration::from_millis(300));
        remote.cancel();
    });
    let err = run_engine_with_progress(&scene("q2_collision.ron"), &|_| (), &token).expect_err("cancelled");
    stopper.join().unwrap();
    assert!(matches!(err, SceneError::Cancelled { .. }), "{err}");
}
