//! An independent reference for the contest's answers: small, slow and
//! written to be checked by eye. It shares no code with the crate (it never
//! names `benchdragon`), only the problem's numbers, each typed once below
//! from the problem statement.
//!
//! - [`spiral`]: r = b·θ, its closed-form arc length, inverted by bisection.
//! - [`scurve`]: the question-4 S-curve by its own tangency construction.
//! - [`path`]: the coil-in path and the turnaround path, each point found
//!   from a monotone path parameter.
//! - [`chain`]: each handle the first point behind the one ahead at chord
//!   distance, by a march and a bracketing root search; speeds by the
//!   projection rule and by central differences of arc length.
//! - [`board`]: board rectangles and their separating-axis gap.
//! - [`scan`]: a certified brute-force contact scan (every non-neighbour
//!   pair, a proven bound on how fast a gap can close), refined by
//!   bisection.
//!
//! Test files include it with `#[path = "reference/mod.rs"] mod reference;`.
#![allow(dead_code, reason = "each test file uses a different part of the reference")]

pub mod board;
pub mod chain;
pub mod path;
pub mod scan;
pub mod scurve;
pub mod spiral;

use std::f64::consts::PI;

// The problem's numbers, once each (PROBLEM.md: "The dragon", the questions).

/// Head board length (m).
pub const HEAD_LENGTH: f64 = 3.41;
/// Body and tail board length (m).
pub const BODY_LENGTH: f64 = 2.20;
/// Number of body boards (between head and tail).
pub const BODY_COUNT: usize = 221;
/// Board width (m).
pub const WIDTH: f64 = 0.30;
/// Distance from each board end to its hole centre (m).
pub const HOLE_OFFSET: f64 = 0.275;
/// Question 1 and 2 pitch (m).
pub const PITCH_Q1: f64 = 0.55;
/// Polar angle of the head at t = 0 in questions 1–3: the 16th turn (rad).
pub const START_THETA: f64 = 32.0 * PI;
/// Head speed of questions 1–4 (m/s).
pub const HEAD_SPEED: f64 = 1.0;
/// Diameter of the turnaround circle (m).
pub const CIRCLE_DIAMETER: f64 = 9.0;
/// Question 4 and 5 coil-in pitch (m).
pub const PITCH_Q4: f64 = 1.7;
/// Question 4: the first arc's radius over the second's.
pub const ARC_RATIO: f64 = 2.0;
/// Question 5: no handle may exceed this speed (m/s).
pub const SPEED_LIMIT: f64 = 2.0;

/// Board lengths (m), front to back: head, bodies, tail.
pub fn board_lengths() -> Vec<f64> {
    let mut v = vec![HEAD_LENGTH];
    v.extend(std::iter::repeat_n(BODY_LENGTH, BODY_COUNT + 1));
    v
}

/// Handle spacings (m): length − 2 × hole offset.
pub fn spacings() -> Vec<f64> {
    board_lengths().iter().map(|l| l - 2.0 * HOLE_OFFSET).collect()
}
