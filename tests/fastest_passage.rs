//! The fastest passage (issue 16).

use benchdragon::dragon::DragonSpec;
use benchdragon::path::{SCurve, TurnaroundSpec};
use benchdragon::studies::{fastest_passage, PassageOptions};

#[test]
fn smoke() {
    let path = SCurve::design(TurnaroundSpec::default()).unwrap().path().unwrap();
    let dragon = DragonSpec::contest();
    for accel in [None, Some(0.5)] {
        let t0 = std::time::Instant::now();
        let r = fastest_passage(
            &dragon,
            &path,
            &PassageOptions {
                coil_in_end: Some(0.0),
                head_accel_limit: accel,
                ..PassageOptions::default()
            },
        )
        .unwrap();
        eprintln!(
            "{:?}: T={} const={} Tc={} peak={} at {} h{} cuts={:?} samples={} evals={} err={} bind={:?} segs={} {:?}",
            accel,
            r.min_passage_time,
            r.constant_speed,
            r.constant_speed_time,
            r.peak_ratio,
            r.peak_s,
            r.peak_handle,
            r.cuts,
            r.samples,
            r.evaluations,
            r.time_error,
            r.binding_handles,
            r.segments.len(),
            t0.elapsed()
        );
    }
}
