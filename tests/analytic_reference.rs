//! The analytic model against the independent reference
//! (`tests/reference/`) on question 1, and against the seed paper's tables.
//!
//! The reference shares no code with the crate: the head's θ comes from
//! bisection on the closed-form arc length, each following handle from a
//! march in θ for the first sign change of |P(θ) − P_i| − L behind θ_i,
//! narrowed by a bracketing method, and speeds from the projection rule in
//! its own code. Question 1 must agree with it at all 224 handles and every
//! second of 0..=300 s. Questions 2 to 5 are checked against the same
//! reference in `tests/independent_q*.rs`.
//!
//! The seed paper's mistakes are listed, each with its cause, in
//! `docs/seed_differences.md`; the lists below are the same.

#[path = "independent_crate/mod.rs"]
mod independent_crate;
#[path = "reference/mod.rs"]
mod reference;

use benchdragon::analytic::AnalyticModel;
use benchdragon::chain::ChainState;
use benchdragon::dragon::{BoardPose, DragonSpec};
use nalgebra::Point2;
use reference::chain::Motion;
use reference::path::CoilIn;

/// The question-2 contact time (s) as the independent reference finds it
/// (`tests/independent_q2_contact.rs` checks that it does, to 1e-10 s).
const REFERENCE_CONTACT_TIME: f64 = 412.473_837_682_1;

/// The contest model, head at θ = 32π at t = 0, 1 m/s inward.
fn with_model<R>(f: impl FnOnce(&AnalyticModel<'_>) -> R) -> R {
    independent_crate::with_coil_in(reference::PITCH_Q1, reference::START_THETA, 430.0, f)
}

fn reference_path() -> CoilIn {
    CoilIn::with_pitch(reference::PITCH_Q1)
}

fn reference_motion(path: &CoilIn) -> Motion<'_, CoilIn> {
    Motion::contest_coil_in(path)
}

#[test]
fn question_one_agrees_with_the_independent_reference_at_every_handle_and_second() {
    let times: Vec<f64> = (0..=300).map(f64::from).collect();
    let states = with_model(|m| m.trajectory(&times).unwrap());
    let path = reference_path();
    let motion = reference_motion(&path);
    let spacings = reference::spacings();
    let (mut worst_p, mut worst_v): (f64, f64) = (0.0, 0.0);
    for (st, &t) in states.iter().zip(&times) {
        let (chain, speeds) = motion.state(t, &spacings);
        assert_eq!(chain.points.len(), 224);
        for (i, (p, v)) in chain.points.iter().zip(&speeds).enumerate() {
            let dp = (st.position[i] - p).norm();
            let dv = (st.speed[i] - v).abs();
            worst_p = worst_p.max(dp);
            worst_v = worst_v.max(dv);
            // Measured at worst: 1.7e-11 m and 7.0e-15 m/s.
            assert!(dp < 5e-11, "t = {t} handle {i}: position off by {dp} m");
            assert!(dv < 3e-14, "t = {t} handle {i}: speed off by {dv} m/s");
        }
    }
    eprintln!("largest differences from the reference: {worst_p:.3e} m, {worst_v:.3e} m/s");
}

// ---------------------------------------------------------------------------
// The seed paper's Table 1 (positions at 0, 60, …, 300 s).

/// Handles of the paper's rows: "first", "second", "52nd", "102nd",
/// "152nd", "202nd" and "last rigid body".
const TABLE1_HANDLES: [usize; 7] = [0, 1, 51, 101, 151, 201, 223];
const TABLE1_TIMES: [f64; 6] = [0.0, 60.0, 120.0, 180.0, 240.0, 300.0];
/// The paper's Table 1 as printed: an x row and a y row per handle.
const TABLE1: [[&str; 6]; 14] = [
    ["8.8", "5.799209", "-0.04885", "-2.96361", "2.594492", "4.420274"],
    ["0", "-5.77109", "-6.30448", "6.094781", "-5.35674", "2.320429"],
    ["8.363824", "7.456758", "-1.44547", "-5.23712", "4.82122", "2.459488"],
    ["2.826544", "-3.4404", "-7.40588", "4.359628", "-3.56195", "4.402476"],
    ["-9.51873", "-8.68632", "-5.54315", "2.890456", "5.98001", "-6.30135"],
    ["1.341137", "2.540108", "6.377946", "7.249289", "-3.82776", "0.465829"],
    ["2.913983", "5.687115", "5.361938", "1.898794", "-4.91737", "-6.23772"],
    ["-9.91831", "-8.00138", "-7.55764", "-8.47161", "-6.37987", "8.936007"],
    ["10.86173", "6.682312", "2.388757", "1.005155", "2.96538", "7.04074"],
    ["1.828753", "8.134544", "9.772411", "9.424751", "8.39972", "4.393014"],
    ["4.555102", "-6.61966", "-10.6272", "-9.28772", "-7.45715", "-7.45866"],
    ["10.72512", "9.02557", "1.359848", "-4.24667", "-6.18073", "-5.26335"],
    ["-5.30544", "7.364557", "10.97435", "7.838896", "3.240153", "1.785032"],
    ["-10.6766", "-8.79799", "0.843473", "7.49237", "9.469336", "9.301126"],
];

/// Entries the paper mistyped: (row, column, the correct value to 1e-6).
/// Rows count from 0 in `TABLE1`; columns are the times. Each is off by
/// more than 100 units of its last printed digit.
const TABLE1_TYPOS: [(usize, usize, f64); 5] = [
    (0, 2, -4.084887), // head x at 120 s: "-0.04885", digits dropped
    (7, 5, 3.936008),  // body 101 y at 300 s: "8.936007", 3 typed as 8
    (9, 2, 9.727411),  // body 151 y at 120 s: "9.772411", digits swapped
    (12, 3, 7.383896), // tail-rear x at 180 s: "7.838896", digits swapped
    (12, 4, 3.241051), // tail-rear x at 240 s: "3.240153", digits reordered
];

/// Entries off by 1.5 to 100 units of the last printed digit: the paper's
/// own numerical error (its `fsolve` tolerance, growing down the chain),
/// with the correct value to 1e-6.
const TABLE1_INACCURATE: [(usize, usize, f64); 3] = [
    (0, 4, 2.594494),   // head x at 240 s: 1.7 units
    (11, 5, -5.263384), // body 201 y at 300 s: 3.4 units (of 1e-5)
    (13, 5, 9.301164),  // tail-rear y at 300 s: 38 units
];

/// Entries off by more than half and at most 1.5 units of the last printed
/// digit: truncated instead of rounded, or a last-digit error.
const TABLE1_LAST_DIGIT: [(usize, usize); 11] = [
    (1, 3),  // head y at 180 s: 6.094781 vs 6.0947802
    (2, 5),  // body 1 x at 300 s: 2.459488 vs 2.4594885 (truncated)
    (3, 3),  // body 1 y at 180 s: 4.359628 vs 4.3596273
    (4, 3),  // body 51 x at 180 s: 2.890456 vs 2.8904553
    (6, 1),  // body 101 x at 60 s: 5.687115 vs 5.6871155 (truncated)
    (6, 2),  // body 101 x at 120 s: 5.361938 vs 5.3619387 (truncated)
    (8, 1),  // body 151 x at 60 s: 6.682312 vs 6.6823115
    (8, 3),  // body 151 x at 180 s: 1.005155 vs 1.0051540
    (9, 5),  // body 151 y at 300 s: 4.393014 vs 4.3930131
    (11, 2), // body 201 y at 120 s: 1.359848 vs 1.3598472
    (12, 5), // tail-rear x at 300 s: 1.785032 vs 1.7850327 (truncated)
];

/// Number of decimals printed in `s`.
fn decimals(s: &str) -> i32 {
    s.split('.').nth(1).map_or(0, |d| d.len() as i32)
}

#[test]
fn the_seed_papers_table_one_is_reproduced_except_its_listed_mistakes() {
    let states = with_model(|m| m.trajectory(&TABLE1_TIMES).unwrap());
    let (mut typos, mut inaccurate, mut last_digit) = (Vec::new(), Vec::new(), Vec::new());
    for (row, printed) in TABLE1.iter().enumerate() {
        let handle = TABLE1_HANDLES[row / 2];
        for (col, text) in printed.iter().enumerate() {
            let p = states[col].position[handle];
            let computed = if row % 2 == 0 { p.x } else { p.y };
            let paper: f64 = text.parse().unwrap();
            // Error in units of the last printed digit; at most 0.5 means
            // the entry is the computed value correctly rounded (to 1e-6
            // where six decimals are printed).
            let units = (computed - paper).abs() / 10f64.powi(-decimals(text));
            if units > 100.0 {
                typos.push((row, col, computed));
            } else if units > 1.5 {
                inaccurate.push((row, col, computed));
            } else if units > 0.5 + 1e-6 {
                last_digit.push((row, col));
            }
        }
    }
    eprintln!("typos {typos:?}\ninaccurate {inaccurate:?}\nlast digit {last_digit:?}");
    for (found, listed) in [(&typos, &TABLE1_TYPOS[..]), (&inaccurate, &TABLE1_INACCURATE[..])] {
        assert_eq!(found.len(), listed.len(), "{found:?}");
        for (f, l) in found.iter().zip(listed) {
            assert_eq!((f.0, f.1), (l.0, l.1));
            assert!(
                (f.2 - l.2).abs() < 1e-6,
                "({}, {}): computed {} vs listed {}",
                f.0,
                f.1,
                f.2,
                l.2
            );
        }
    }
    assert_eq!(last_digit, TABLE1_LAST_DIGIT);
}

// ---------------------------------------------------------------------------
// The seed paper's Table 2 (the state "when collision").

/// Handles of Table 2's rows. Its "last rigid body" is handle 222 (the
/// tail's front handle), not 223 as in Table 1.
const TABLE2_HANDLES: [usize; 7] = [0, 1, 51, 101, 151, 201, 222];
/// The paper's Table 2: x, y, speed.
const TABLE2: [[f64; 3]; 7] = [
    [1.607860, 1.600338, 0.997888],
    [-1.216456, 2.050716, 0.989396],
    [1.761035, 4.143629, 0.975835],
    [-1.042984, -5.803967, 0.973732],
    [0.458904, -7.003208, 0.972875],
    [-7.950194, -0.722214, 0.972410],
    [3.045285, 7.780078, 0.972272],
];

#[test]
fn the_seed_papers_table_two_is_the_state_at_413_s_not_at_the_contact() {
    with_model(|m| {
        let at_413 = m.state(413.0).unwrap();
        let at_contact = m.state(REFERENCE_CONTACT_TIME).unwrap();
        for (row, &h) in TABLE2_HANDLES.iter().enumerate() {
            let p = at_413.position[h];
            // Positions: the state at the first whole second after contact,
            // rounded (or truncated) to 6 decimals.
            assert!(
                (p.x - TABLE2[row][0]).abs() < 1.5e-6,
                "row {row} x: {} vs {}",
                p.x,
                TABLE2[row][0]
            );
            assert!(
                (p.y - TABLE2[row][1]).abs() < 1.5e-6,
                "row {row} y: {} vs {}",
                p.y,
                TABLE2[row][1]
            );
            // Not the contact state: the head has moved 0.526 m since.
            assert!((at_contact.position[h] - p).norm() > 0.1);
            // Speeds: within 3e-3 of the projection-rule speeds (measured
            // 2.1e-3 for the head, falling to 4.6e-6 at body 201), but not
            // them: the head's is 0.997888 where the problem makes it
            // exactly 1 m/s. No finite difference of positions over 1 s or
            // 0.5 s reproduces them (tried: backward, forward, central).
            let v = at_413.speed[h];
            if row == 0 {
                assert!((v - TABLE2[0][2]).abs() > 2e-3, "head speed {}", TABLE2[0][2]);
            }
            assert!(
                (v - TABLE2[row][2]).abs() < 3e-3,
                "row {row} speed {v} vs {}",
                TABLE2[row][2]
            );
        }
        assert_eq!(at_413.speed[0], 1.0);
    });
}

// ---------------------------------------------------------------------------
// Question 2: an overlap test of another library at the reference's contact.

fn poses(dragon: &DragonSpec, st: &ChainState) -> Vec<BoardPose> {
    (0..dragon.board_count()).map(|k| st.board(dragon, k)).collect()
}

fn parry_overlaps(a: &BoardPose, b: &BoardPose) -> bool {
    use parry2d_f64::math::{Pose, Vector};
    use parry2d_f64::query::intersection_test;
    use parry2d_f64::shape::Cuboid;
    let pose = |p: &BoardPose| Pose::new(Vector::new(p.centre.x, p.centre.y), p.axis.y.atan2(p.axis.x));
    let cuboid = |p: &BoardPose| Cuboid::new(Vector::new(p.half_length, p.half_width));
    intersection_test(&pose(a), &cuboid(a), &pose(b), &cuboid(b))
        .unwrap()
        .intersecting
}

#[test]
fn parry_sees_the_head_and_board_nine_apart_before_the_reference_contact_and_overlapping_after() {
    with_model(|m| {
        let before = poses(m.dragon, &m.state(REFERENCE_CONTACT_TIME - 1e-6).unwrap());
        let after = poses(m.dragon, &m.state(REFERENCE_CONTACT_TIME + 1e-6).unwrap());
        assert!(!parry_overlaps(&before[0], &before[8]));
        assert!(parry_overlaps(&after[0], &after[8]));
    });
}

#[test]
fn the_reference_places_the_contest_start_at_8_8_m() {
    let path = reference_path();
    let p: Point2<f64> = reference_motion(&path).chain(0.0, &[]).points[0];
    assert!((p - Point2::new(8.8, 0.0)).norm() < 1e-12);
}
