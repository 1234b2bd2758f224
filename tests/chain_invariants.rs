//! Invariants of the analytic chain on question 1 (pitch 0.55 m, head at
//! θ = 32π at t = 0, 1 m/s inward), at every second of 0..=300 s:
//! - every chord |P_i − P_{i+1}| equals its board's handle spacing to 1e-9 m;
//! - every handle lies on the spiral to 1e-9 m, measured without the
//!   solver's own parameter (the radial residual of the polar point);
//! - every speed equals the central difference of the positions in time to
//!   1e-6 m/s;
//! - the RK4 head converges to the closed form at fourth order.

use benchdragon::analytic::{AnalyticModel, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::chain::ChainState;
use benchdragon::dragon::DragonSpec;
use benchdragon::path::Spiral;
use nalgebra::Point2;
use std::f64::consts::PI;

const PITCH: f64 = 0.55;

fn question_one_times() -> Vec<f64> {
    (0..=300).map(f64::from).collect()
}

fn trajectory(path: &Spiral, dragon: &DragonSpec, times: &[f64]) -> Vec<ChainState> {
    let q0 = path.q_of_theta(32.0 * PI);
    let head = HeadMotion::new(path, HeadSpec::closed_form(q0, 1.0));
    AnalyticModel::new(path, dragon, head).trajectory(times).unwrap()
}

/// Distance (m) from `p` to the spiral r = bθ, measured radially: the
/// smallest |r − b·(φ + 2πk)| over whole turns k, φ the polar angle of `p`.
fn radial_residual(p: Point2<f64>, b: f64) -> f64 {
    let r = p.coords.norm();
    let phi = p.y.atan2(p.x);
    let k = ((r / b - phi) / (2.0 * PI)).round();
    [k - 1.0, k, k + 1.0]
        .iter()
        .map(|k| (r - b * (phi + 2.0 * PI * k)).abs())
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn every_chord_equals_its_spacing_at_every_second_of_question_one() {
    let path = Spiral::coil_in(PITCH);
    let dragon = DragonSpec::contest();
    let states = trajectory(&path, &dragon, &question_one_times());
    assert_eq!(states.len(), 301);
    let mut worst: f64 = 0.0;
    for st in &states {
        assert_eq!(st.len(), 224);
        for (k, l) in dragon.spacings().iter().enumerate() {
            let chord = (st.position[k] - st.position[k + 1]).norm();
            worst = worst.max((chord - l).abs());
            assert!((chord - l).abs() < 1e-9, "t = {} board {k}: chord {chord} vs {l}", st.t);
        }
    }
    eprintln!("largest chord error: {worst:.3e} m");
}

#[test]
fn every_handle_lies_on_the_spiral_at_every_second_of_question_one() {
    let path = Spiral::coil_in(PITCH);
    let dragon = DragonSpec::contest();
    let states = trajectory(&path, &dragon, &question_one_times());
    let mut worst: f64 = 0.0;
    for st in &states {
        for (i, p) in st.position.iter().enumerate() {
            let res = radial_residual(*p, path.b());
            worst = worst.max(res);
            assert!(res < 1e-9, "t = {} handle {i} is {res} m off the spiral", st.t);
        }
        // Handles trail the head: θ increases down the chain.
        assert!(
            st.q.windows(2).all(|w| w[1] < w[0]),
            "t = {}: handles out of order",
            st.t
        );
    }
    eprintln!("largest distance from the spiral: {worst:.3e} m");
}

#[test]
fn speeds_equal_central_differences_of_positions_in_time() {
    let path = Spiral::coil_in(PITCH);
    let dragon = DragonSpec::contest();
    let times = question_one_times();
    let dt = 1e-3;
    let before: Vec<f64> = times.iter().map(|t| t - dt).collect();
    let after: Vec<f64> = times.iter().map(|t| t + dt).collect();
    let now = trajectory(&path, &dragon, &times);
    let lo = trajectory(&path, &dragon, &before);
    let hi = trajectory(&path, &dragon, &after);
    let mut worst: f64 = 0.0;
    for ((st, a), b) in now.iter().zip(&lo).zip(&hi) {
        for i in 0..st.len() {
            let fd = (b.position[i] - a.position[i]).norm() / (2.0 * dt);
            worst = worst.max((fd - st.speed[i]).abs());
            assert!(
                (fd - st.speed[i]).abs() < 1e-6,
                "t = {} handle {i}: speed {} vs central difference {fd}",
                st.t,
                st.speed[i]
            );
        }
    }
    eprintln!("largest speed vs central-difference error: {worst:.3e} m/s");
}

#[test]
fn the_rk4_head_converges_to_the_closed_form_at_fourth_order() {
    let path = Spiral::coil_in(PITCH);
    let q0 = path.q_of_theta(32.0 * PI);
    let exact = HeadMotion::new(&path, HeadSpec::closed_form(q0, 1.0));
    // Near the centre (t = 412 s, r ≈ 2.3 m) the error is well above round-off.
    let t = 412.0;
    let q_exact = exact.q_at(&path, t).unwrap();
    let err = |step: f64| {
        let rk = HeadMotion::new(
            &path,
            HeadSpec {
                q0,
                speed: 1.0,
                integrator: HeadIntegrator::Rk4 { step },
                t_min: 0.0,
                t_max: 420.0,
            },
        );
        (rk.q_at(&path, t).unwrap() - q_exact).abs()
    };
    let errors: Vec<f64> = [2.0, 1.0, 0.5].iter().map(|&h| err(h)).collect();
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (12.0..20.0).contains(&ratio),
            "halving the step gave ratio {ratio} ({errors:?})"
        );
    }
    // At the seed paper's kind of step the two methods agree to far below 1e-6 m.
    assert!(err(0.1) * path.b() * 80.0 < 1e-9);
}
