//! Question 4 against the independent reference (`tests/reference/`): the
//! S-curve's radii, centres, tangent point and length from the reference's
//! own tangency construction (`reference/scurve.rs`), and the whole table
//! (all 224 handles, every second of −100..100 s, positions and speeds)
//! from the reference's own path and chain, speeds by the projection rule
//! and, at instants where no handle crosses a joint, by central differences.
//!
//! Tolerances are a few times the differences measured (in the comments).

#[path = "reference/mod.rs"]
mod reference;

use benchdragon::dragon::DragonSpec;
use benchdragon::path::{SCurve as CrateSCurve, TurnaroundSpec};
use benchdragon::studies::q4_trajectory;
use reference::chain::Motion;
use reference::path::{RefPath, Turnaround};
use reference::scurve::SCurve;

fn reference_s_curve() -> SCurve {
    SCurve::construct(
        reference::PITCH_Q4,
        0.5 * reference::CIRCLE_DIAMETER,
        reference::ARC_RATIO,
    )
}

#[test]
fn the_s_curve_has_the_references_radii_centres_tangent_point_and_length() {
    let ours = reference_s_curve();
    let theirs = CrateSCurve::design(TurnaroundSpec::default()).unwrap();
    let [r1, r2] = theirs.radii();
    let [c1, c2] = theirs.centres();
    let d = [
        (ours.radii[0] - r1).abs(),
        (ours.radii[1] - r2).abs(),
        (ours.centres[0] - c1).norm(),
        (ours.centres[1] - c2).norm(),
        (ours.tangent_point - theirs.tangent_point).norm(),
        (ours.entry - theirs.entry).norm(),
        (ours.exit - theirs.exit).norm(),
        (ours.length() - theirs.length()).abs(),
    ];
    let worst = d.iter().copied().fold(0.0, f64::max);
    eprintln!(
        "reference: R1 {:.12} m, R2 {:.12} m, length {:.12} m ({:.12} + {:.12}); largest difference {worst:.2e} m",
        ours.radii[0],
        ours.radii[1],
        ours.length(),
        ours.arc_lengths()[0],
        ours.arc_lengths()[1]
    );
    // Measured: 1.6e-15 m.
    assert!(worst < 1e-14, "{d:?}");
    // The README's figures, to their printed digits.
    assert!((ours.radii[0] - 3.005418).abs() < 5e-7 && (ours.radii[1] - 1.502709).abs() < 5e-7);
    assert!((ours.length() - 13.621245).abs() < 5e-7);
}

#[test]
fn the_table_agrees_with_the_reference_at_every_handle_and_second() {
    let dragon = DragonSpec::contest();
    let traj = q4_trajectory(&dragon, TurnaroundSpec::default(), 1.0, (-100.0, 100.0, 1.0)).unwrap();
    let path = Turnaround {
        s_curve: reference_s_curve(),
    };
    let motion = Motion::turnaround(&path, reference::HEAD_SPEED);
    let spacings = reference::spacings();
    let (mut dp, mut dv): (f64, f64) = (0.0, 0.0);
    for (k, st) in traj.states.iter().enumerate() {
        let t = -100.0 + k as f64;
        assert_eq!(st.t, t);
        let (chain, speed) = motion.state(t, &spacings);
        assert_eq!(chain.points.len(), 224);
        for (i, (p, v)) in chain.points.iter().zip(&speed).enumerate() {
            let e = (st.position[i] - p).norm();
            let f = (st.speed[i] - v).abs();
            // Measured at worst: 3.5e-12 m and 2.1e-13 m/s.
            assert!(e < 1e-11 && f < 1e-12, "t = {t} s, handle {i}: {e:.2e} m, {f:.2e} m/s");
            dp = dp.max(e);
            dv = dv.max(f);
        }
    }
    eprintln!("largest differences over 201 × 224: {dp:.2e} m, {dv:.2e} m/s");
}

#[test]
fn the_references_projection_speeds_agree_with_its_central_differences() {
    let path = Turnaround {
        s_curve: reference_s_curve(),
    };
    let motion = Motion::turnaround(&path, reference::HEAD_SPEED);
    let spacings = reference::spacings();
    let h = 1e-4;
    let joints = {
        let [a, b] = path.s_curve.arc_lengths();
        [0.0, a, a + b]
    };
    let mut worst: f64 = 0.0;
    for t in [-100.0, -50.0, -0.5, 3.3, 7.7, 12.1, 50.0, 100.0] {
        let (chain, v) = motion.state(t, &spacings);
        let fd = motion.fd_speeds(t, h, &spacings);
        for i in 0..224 {
            // Skip handles within a step of a joint (the speed has a kink there).
            let s = path.arc(chain.w[i]);
            if joints.iter().any(|j| (s - j).abs() < 10.0 * h) {
                continue;
            }
            worst = worst.max((v[i] - fd[i]).abs());
        }
    }
    eprintln!("projection vs central differences: {worst:.2e} m/s");
    // Measured: 6.5e-9 m/s (the differences' own truncation error).
    assert!(worst < 3e-8, "{worst}");
}
