//! Question 3: the smallest pitch for which the head coils in from the
//! 16th turn (θ = 32π) to the turnaround circle without a collision.
//!
//! Measure: the *clearance* g(p) = min over the passage t ∈ [0, t_end] and
//! over non-neighbour board pairs of the signed separating-axis gap
//! ([`crate::dragon::sat_gap`]), t_end being the moment the head's front
//! handle reaches the circle. g is continuous in p, and p is feasible when
//! g(p) > 0; the answer is the smallest root of g.
//!
//! Method:
//! 1. g(p) is sampled every `sample_dt` over the last `window_turns` turns
//!    of the head before t_end (all of the passage with
//!    `f64::INFINITY`), for boards up to `outer_turns` turns outside the head
//!    (all boards with `f64::INFINITY`): two adjacent turns close in as the
//!    radius falls (the chords' sagitta L²/8r grows), so the tightest pairs
//!    are those near the head at the end of the passage. Tests check this
//!    restriction against the whole passage and the whole dragon.
//! 2. Promising sampled local minima are refined in time by Brent's
//!    minimisation ([`super::window_clearance`]), so contact windows that open and
//!    close between samples are not missed.
//! 3. Pitches are scanned over `scan` (feasibility is reported monotone or
//!    not), and the first infeasible → feasible change is refined by
//!    Brent's root finding on g to `pitch_tol`.

use super::clearance::{window_clearance, ClearanceOptions};
use super::StudyError;
use crate::analytic::{AnalyticModel, HeadMotion, HeadSpec, ModelError};
use crate::cancel::CancelToken;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::numeric::{brent, Tolerance};
use crate::path::{Path, Spiral};
use crate::units::{Meter, Radian, Second};
use rayon::prelude::*;

/// Settings of the minimum-pitch search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinPitchOptions {
    /// Radius of the turnaround circle (m) (default: `4.5`).
    pub circle_radius: Meter,
    /// Polar angle of the head at t = 0 (rad) (default: `32π`, the 16th turn).
    pub start_theta: Radian,
    /// Pitches scanned (m), ends included (default: `(0.30, 0.55)`).
    pub scan: (Meter, Meter),
    /// Step of the pitch scan (m) (default: `0.01`).
    pub scan_step: Meter,
    /// Accuracy of the minimum pitch (m) (default: `1e-9`).
    pub pitch_tol: Meter,
    /// Time between clearance samples (s) (default: `0.5`).
    pub sample_dt: Second,
    /// Accuracy in time of each refined local minimum (s) (default: `1e-9`).
    pub time_tol: Second,
    /// Head turns before the end of the passage that are sampled
    /// (default: `2.0`; `f64::INFINITY` for the whole passage).
    pub window_turns: f64,
    /// Turns outside the head whose boards are checked (default: `2.0`;
    /// `f64::INFINITY` for every board).
    pub outer_turns: f64,
    /// Broad-phase margin (m) of the pair search (default: `0.5`).
    pub broad_margin: Meter,
}

impl Default for MinPitchOptions {
    fn default() -> Self {
        Self {
            circle_radius: 4.5,
            start_theta: 32.0 * std::f64::consts::PI,
            scan: (0.30, 0.55),
            scan_step: 0.01,
            pitch_tol: 1e-9,
            sample_dt: 0.5,
            time_tol: 1e-9,
            window_turns: 2.0,
            outer_turns: 2.0,
            broad_margin: 0.5,
        }
    }
}

/// The clearance of one pitch: the smallest gap over the passage.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clearance {
    /// Pitch (m).
    pub pitch: Meter,
    /// Smallest signed gap (m) over the passage and the pairs checked
    /// (`broad_margin` if no pair came within it).
    pub min_gap: Meter,
    /// Time (s) of the smallest gap (head at θ = 32π at t = 0, 1 m/s).
    pub time: Second,
    /// The closest pair of boards (0-based, front one first).
    pub boards: (usize, usize),
    /// Distance of the head from the centre at that time (m).
    pub head_radius: Meter,
    /// Time (s) at which the head reaches the circle.
    pub end_time: Second,
    /// Number of boards checked.
    pub boards_checked: usize,
}

impl Clearance {
    /// Whether the coil-in is free of collisions (gap > 0 everywhere).
    pub fn feasible(&self) -> bool {
        self.min_gap > 0.0
    }
}

/// Result of [`min_pitch`].
#[derive(Clone, Debug, PartialEq)]
pub struct MinPitchResult {
    /// The smallest collision-free pitch (m), to `pitch_tol`.
    pub min_pitch: Meter,
    /// Whether feasibility rose monotonically (infeasible, then feasible)
    /// over the scan.
    pub monotone: bool,
    /// The scan, one entry per pitch.
    pub scan: Vec<Clearance>,
    /// The clearance at `min_pitch` (its gap is zero to round-off).
    pub critical: Clearance,
    /// Evaluations of g in the root refinement.
    pub root_evaluations: usize,
}

/// The clearance g(p) of pitch `pitch` (m); see the module docs.
pub fn coil_in_clearance(dragon: &DragonSpec, pitch: Meter, opts: &MinPitchOptions) -> Result<Clearance, ModelError> {
    coil_in_clearance_cancellable(dragon, pitch, opts, &CancelToken::default())
}

/// Like [`coil_in_clearance`], but failing with [`ModelError::Cancelled`]
/// at the next chain solve once `cancel` is cancelled (every clearance
/// sample and every step of the time refinement).
pub fn coil_in_clearance_cancellable(
    dragon: &DragonSpec,
    pitch: Meter,
    opts: &MinPitchOptions,
    cancel: &CancelToken,
) -> Result<Clearance, ModelError> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let sp = Spiral::coil_in(pitch);
    let theta_end = (opts.circle_radius / sp.b()).min(opts.start_theta);
    let q0 = sp.q_of_theta(opts.start_theta);
    let s0 = sp.s_of_q(q0);
    let end_time = sp.s_of_q(sp.q_of_theta(theta_end)) - s0;
    let theta_w = (theta_end + opts.window_turns * two_pi).min(opts.start_theta);
    let t_w = sp.s_of_q(sp.q_of_theta(theta_w)) - s0;
    let head = HeadMotion::new(&sp, HeadSpec::closed_form(q0, 1.0));
    let model = AnalyticModel::new(&sp, dragon, head).with_cancel(cancel.clone());
    // Boards whose front handle can come within `outer_turns` of the head:
    // a handle's arc distance behind the head is at least the sum of the
    // spacings ahead of it.
    let all = dragon.board_count();
    let boards = if opts.outer_turns.is_finite() {
        let theta_lim = theta_w + opts.outer_turns * two_pi;
        let reach = sp.arc_length_from_centre(theta_lim) - sp.arc_length_from_centre(theta_end);
        let mut sum = 0.0;
        let mut n = 0;
        while n < all && sum <= reach {
            sum += dragon.spacings()[n];
            n += 1;
        }
        (n + 1).min(all)
    } else {
        all
    };
    let copts = ClearanceOptions {
        sample_dt: opts.sample_dt,
        time_tol: opts.time_tol,
        broad_margin: opts.broad_margin,
    };
    let best = window_clearance(&model, (t_w, end_time), boards, &copts)?;
    let mut scratch = ChainState::default();
    model.partial_state_into(best.time, 0, None, &mut scratch)?;
    Ok(Clearance {
        pitch,
        min_gap: best.min_gap,
        time: best.time,
        boards: best.boards,
        head_radius: scratch.position[0].coords.norm(),
        end_time,
        boards_checked: boards,
    })
}

/// The smallest collision-free pitch; see the module docs.
pub fn min_pitch(dragon: &DragonSpec, opts: &MinPitchOptions) -> Result<MinPitchResult, StudyError> {
    min_pitch_cancellable(dragon, opts, &CancelToken::default())
}

/// Like [`min_pitch`], but stopping with [`ModelError::Cancelled`] (as
/// [`StudyError::Model`]) at the next chain solve of any pitch once
/// `cancel` is cancelled: inside every clearance scan, not only between
/// the pitches.
pub fn min_pitch_cancellable(
    dragon: &DragonSpec,
    opts: &MinPitchOptions,
    cancel: &CancelToken,
) -> Result<MinPitchResult, StudyError> {
    let (lo, hi) = opts.scan;
    let n = ((hi - lo) / opts.scan_step).round() as usize;
    let pitches: Vec<Meter> = (0..=n).map(|k| lo + (hi - lo) * k as f64 / n.max(1) as f64).collect();
    let scan: Vec<Clearance> = pitches
        .par_iter()
        .map(|&p| coil_in_clearance_cancellable(dragon, p, opts, cancel))
        .collect::<Result<_, _>>()?;
    let first_feasible = scan.iter().position(Clearance::feasible);
    let monotone = match first_feasible {
        Some(j) => scan[j..].iter().all(Clearance::feasible),
        None => true,
    };
    let j = match first_feasible {
        Some(j) if j > 0 => j,
        _ => {
            return Err(StudyError::NoBracket {
                what: "minimum pitch",
                lo,
                hi,
            })
        }
    };
    let mut evaluations = 0;
    let mut failure = None;
    let root = brent(
        |p| {
            evaluations += 1;
            match coil_in_clearance_cancellable(dragon, p, opts, cancel) {
                Ok(c) => c.min_gap,
                Err(e) => {
                    failure = Some(e);
                    f64::NAN
                }
            }
        },
        scan[j - 1].pitch,
        scan[j].pitch,
        Tolerance::absolute(opts.pitch_tol),
    );
    if let Some(e) = failure {
        return Err(e.into());
    }
    let min_pitch = root.map_err(|_| StudyError::NoBracket {
        what: "minimum pitch",
        lo: scan[j - 1].pitch,
        hi: scan[j].pitch,
    })?;
    let critical = coil_in_clearance_cancellable(dragon, min_pitch, opts, cancel)?;
    Ok(MinPitchResult {
        min_pitch,
        monotone,
        scan,
        critical,
        root_evaluations: evaluations,
    })
}
