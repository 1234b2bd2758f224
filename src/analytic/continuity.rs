//! Continuity of a table: every handle moves forward along the path, and
//! between two samples by as much as its speeds say.
//!
//! Why: the chain solver places each handle at the *first* point behind
//! the handle ahead at its board's spacing. Where the path turns tighter
//! than the boards can follow (a turnaround circle of 0.5 m, half circles
//! of 0.9 m), that first root disappears as a chord turns tangent to the
//! path (a fold), and the next sample finds another root metres away: the
//! handle *jumps*. Just before the fold its projected speed grows without
//! bound; where the board ahead turns back towards it, its speed is
//! negative (it would walk backwards). Every such table is physically
//! impossible, and this module finds them.
//!
//! Symbols: s_h(t) arc length of handle h (m), v_h(t) its speed along the
//! path (m/s), Δs = s_h(t₁) − s_h(t₀), E = (v_h(t₀) + v_h(t₁))·(t₁ − t₀)/2
//! the trapezoid rule on the speeds.
//!
//! Method. Every sampled speed must be finite and ≥ −1e-9·|v_head|. For
//! every pair of consecutive samples and every handle, a continuous motion
//! with speeds v_h has Δs = ∫v_h dt, which the trapezoid rule E matches up
//! to O(Δt³·v̈). The interval is accepted when
//! |Δs − E| ≤ `rel`·max(v_h(t₀), v_h(t₁))·Δt + `abs`·max(1, |s_h|) and
//! Δs ≥ −`abs`·max(1, |s_h|), and the speed changes by no more than half:
//! |v_h(t₁) − v_h(t₀)| ≤ max(v_h(t₀), v_h(t₁))/2 + |v_head|/100. An interval
//! that fails is bisected (the model solves its midpoint) and both halves
//! are checked again: a smooth motion passes once the halves are short
//! enough (the mismatch falls as Δt³, the allowance as Δt, the speed change
//! as Δt), while a jump keeps its size as Δt → 0 and is reported once the
//! interval is shorter than `time_tol`, with the handle, its advance and
//! the bracket in time. The speed test matters where a new first root
//! appears (a fold ahead of the handle): the handle jumps to it, and its
//! speed just after is unbounded (∝ 1/√(t − t_f)), which on a coarse
//! interval makes the trapezoid rule cover the jump; the interval across
//! t_f keeps failing the speed test at every scale and leads to the fold.
//!
//! Guarantee and its limit: every reported discontinuity is real to
//! `time_tol` (the bracket is that short, and a continuous motion cannot
//! advance |Δs − E| > `abs` in it with finite speeds at both ends). The
//! check is sampled, not certified: two jumps inside one sample interval
//! that cancel (a handle jumping back and forth by the same amount), or a
//! speed excursion between samples that leaves both ends and the advance
//! consistent, are not seen. The chain solver's first-root certificate
//! (see `chain::solver`) certifies each sample, not the motion between.

use super::{AnalyticModel, ModelError};
use crate::chain::ChainState;
use crate::units::{Meter, MeterPerSecond, Second};

/// Settings of [`check_continuity`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContinuityOptions {
    /// Allowed mismatch between a handle's advance and the trapezoid rule
    /// on its speeds, per metre the faster end travels in the interval
    /// (default: `0.25`). Only the cost depends on it: smooth intervals
    /// that fail it are bisected until they pass.
    pub rel: f64,
    /// Allowed mismatch (m) per metre of max(1, |s|), for rounding
    /// (default: `1e-9`, the accuracy of every handle's placement).
    pub abs: Meter,
    /// A mismatch that persists in an interval this short (s) is a jump
    /// (default: `1e-9`).
    pub time_tol: Second,
    /// Largest number of midpoints one table may need solved (default:
    /// `10_000`); beyond it the interval at hand is reported as a jump,
    /// since no continuous motion needs that many.
    pub max_refinements: usize,
}

impl Default for ContinuityOptions {
    fn default() -> Self {
        Self {
            rel: 0.25,
            abs: 1e-9,
            time_tol: 1e-9,
            max_refinements: 10_000,
        }
    }
}

/// Why a table is not a continuous forward motion of every handle.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Discontinuity {
    /// A sampled speed is not finite, or negative (the handle would walk
    /// backwards along the path).
    #[error("at t = {t} s handle {handle} has speed {speed} m/s")]
    BadSpeed {
        /// Time (s).
        t: Second,
        /// Handle (0 = head).
        handle: usize,
        /// Its speed (m/s).
        speed: MeterPerSecond,
    },
    /// A handle's speed changes by more than half over an interval no
    /// longer than `time_tol`: it grows without bound there, as a chord
    /// turns tangent to the path (where a new first root appears, at
    /// infinite speed, and the handle jumps to it).
    #[error(
        "between t = {t0} s and t = {t1} s the speed of handle {handle} changes from {v0:.6} to {v1:.6} m/s, \
         at arc length {s0:.6} m"
    )]
    Singular {
        /// Start of the bracket (s).
        t0: Second,
        /// End of the bracket (s).
        t1: Second,
        /// Handle (0 = head).
        handle: usize,
        /// Its arc length at `t0` (m).
        s0: Meter,
        /// Its speed at `t0` (m/s).
        v0: MeterPerSecond,
        /// Its speed at `t1` (m/s).
        v1: MeterPerSecond,
    },
    /// A handle's advance over an interval no longer than `time_tol`
    /// disagrees with its speeds: it jumps along the path.
    #[error(
        "between t = {t0} s and t = {t1} s handle {handle} moves {advance:.6} m along the path, where its speeds \
         allow {expected:.6} m: it jumps, from arc length {s0:.6} m"
    )]
    Jump {
        /// Start of the bracket (s).
        t0: Second,
        /// End of the bracket (s).
        t1: Second,
        /// Handle (0 = head).
        handle: usize,
        /// Its arc length at `t0` (m).
        s0: Meter,
        /// Its advance Δs over the bracket (m).
        advance: Meter,
        /// The trapezoid rule E on its end speeds (m).
        expected: Meter,
    },
}

impl Discontinuity {
    /// The handle concerned.
    pub fn handle(&self) -> usize {
        match self {
            Discontinuity::BadSpeed { handle, .. }
            | Discontinuity::Jump { handle, .. }
            | Discontinuity::Singular { handle, .. } => *handle,
        }
    }
    /// The time concerned (s): the sample, or the start of the bracket.
    pub fn time(&self) -> Second {
        match self {
            Discontinuity::BadSpeed { t, .. } => *t,
            Discontinuity::Jump { t0, .. } | Discontinuity::Singular { t0, .. } => *t0,
        }
    }
}

/// The first speed of `st` that is not finite or is negative beyond
/// rounding (−1e-9·|head speed|).
fn bad_speed(st: &ChainState) -> Option<Discontinuity> {
    let floor = -1e-9 * st.speed.first().map_or(1.0, |v| v.abs());
    st.speed
        .iter()
        .position(|&v| !(v.is_finite() && v >= floor))
        .map(|handle| Discontinuity::BadSpeed {
            t: st.t,
            handle,
            speed: st.speed[handle],
        })
}

/// The first handle whose motion from `a` to `b` breaks the criterion of
/// the module docs: as a [`Discontinuity::Jump`] if its advance disagrees
/// with its speeds, else as a [`Discontinuity::Singular`] if its speed
/// changes by more than half the larger end speed (plus 1 % of the head's).
fn mismatch(a: &ChainState, b: &ChainState, opts: &ContinuityOptions) -> Option<Discontinuity> {
    let dt = b.t - a.t;
    let floor = 0.01 * a.speed.first().map_or(1.0, |v| v.abs());
    (0..a.len().min(b.len())).find_map(|h| {
        let (v0, v1) = (a.speed[h], b.speed[h]);
        let advance = b.s[h] - a.s[h];
        let expected = 0.5 * (v0 + v1) * dt;
        let round = opts.abs * 1f64.max(a.s[h].abs()).max(b.s[h].abs());
        let allow = opts.rel * v0.max(v1) * dt + round;
        if !(advance >= -round && (advance - expected).abs() <= allow) {
            return Some(Discontinuity::Jump {
                t0: a.t,
                t1: b.t,
                handle: h,
                s0: a.s[h],
                advance,
                expected,
            });
        }
        ((v1 - v0).abs() > 0.5 * v0.max(v1) + floor).then_some(Discontinuity::Singular {
            t0: a.t,
            t1: b.t,
            handle: h,
            s0: a.s[h],
            v0,
            v1,
        })
    })
}

/// Checks that `states` (a table of `model`, in increasing time, each with
/// all handles or the same leading ones) is a continuous forward motion of
/// every handle; see the module docs for the method and its guarantee.
/// Returns the first discontinuity found (earliest sample interval first),
/// or `None`; an error only when the model cannot solve a midpoint.
pub fn check_continuity(
    model: &AnalyticModel<'_>,
    states: &[ChainState],
    opts: &ContinuityOptions,
) -> Result<Option<Discontinuity>, ModelError> {
    // The earliest trouble wins: a jump before the first bad speed, else
    // that speed.
    let first_bad = states.iter().position(|st| bad_speed(st).is_some());
    let clean = &states[..first_bad.unwrap_or(states.len())];
    if let Some(jump) = first_jump(model, clean, opts)? {
        return Ok(Some(jump));
    }
    Ok(first_bad.and_then(|k| bad_speed(&states[k])))
}

/// The first jump in `states` (all speeds already checked finite and ≥ 0).
fn first_jump(
    model: &AnalyticModel<'_>,
    states: &[ChainState],
    opts: &ContinuityOptions,
) -> Result<Option<Discontinuity>, ModelError> {
    let mut budget = opts.max_refinements;
    for w in states.windows(2) {
        if mismatch(&w[0], &w[1], opts).is_none() {
            continue;
        }
        // Depth-first bisection, earlier half first, so the earliest jump
        // is the one reported.
        let boards = w[0].len().saturating_sub(1);
        let mut stack: Vec<(ChainState, ChainState)> = vec![(w[0].clone(), w[1].clone())];
        while let Some((a, b)) = stack.pop() {
            let Some(d) = mismatch(&a, &b, opts) else {
                continue;
            };
            if b.t - a.t <= opts.time_tol || budget == 0 {
                return Ok(Some(d));
            }
            budget -= 1;
            let mut mid = ChainState::default();
            model.partial_state_into(0.5 * (a.t + b.t), boards, Some(&a), &mut mid)?;
            if let Some(d) = bad_speed(&mid) {
                return Ok(Some(d));
            }
            stack.push((mid.clone(), b));
            stack.push((a, mid));
        }
    }
    Ok(None)
}
