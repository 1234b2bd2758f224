//! The smallest board-to-board gap over a time window: the continuous
//! collision measure shared by the minimum-pitch and turnaround studies.
//!
//! g(t) = min over non-neighbour pairs of the signed separating-axis gap
//! ([`crate::dragon::sat_gap`]) is sampled every `sample_dt`; every sampled
//! local minimum g_k whose drop from its neighbours,
//! δ_k = max(g_{k−1} − g_k, g_{k+1} − g_k), leaves room for a value at or
//! below the smallest sample (g_k − δ_k ≤ min g) is refined by Brent's
//! minimisation over its two neighbouring intervals. Contact windows that
//! open and close between samples are thus refined rather than skipped,
//! and the result is a continuous function of the path's parameters
//! (a pitch, an entry radius), so roots of it can be bracketed.

use crate::analytic::{min_separation, AnalyticModel, ModelError};
use crate::chain::ChainState;
use crate::numeric::{try_brent_min, Tolerance};
use crate::units::{Meter, Second};

/// Settings of a clearance scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClearanceOptions {
    /// Time between samples (s) (default: `0.5`).
    pub sample_dt: Second,
    /// Accuracy in time of each refined local minimum (s) (default: `1e-9`).
    pub time_tol: Second,
    /// Broad-phase margin (m): pairs farther apart are not measured, and
    /// gaps are capped at it (default: `0.5`).
    pub broad_margin: Meter,
}

impl Default for ClearanceOptions {
    fn default() -> Self {
        Self {
            sample_dt: 0.5,
            time_tol: 1e-9,
            broad_margin: 0.5,
        }
    }
}

/// The smallest gap found over a window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindowClearance {
    /// Smallest signed gap (m), capped at the broad-phase margin.
    pub min_gap: Meter,
    /// Its time (s).
    pub time: Second,
    /// The pair, 0-based, front board first (`(0, 0)` if none was near).
    pub boards: (usize, usize),
    /// Local minima refined.
    pub refined: usize,
    /// Largest ratio, over handles and consecutive samples, of a handle's
    /// arc-length advance to the head's: about the peak speed ratio when the
    /// chain moves continuously; a large value (or a negative advance) means
    /// a handle jumped between samples (a chord tangent to the path).
    pub max_advance_ratio: f64,
    /// Smallest such ratio (negative if a handle moved backwards).
    pub min_advance_ratio: f64,
    /// Largest mismatch (m) between a handle's advance over a sample
    /// interval and the trapezoid rule on its speeds: small when the chain
    /// moves continuously, about the jump when a handle jumps.
    pub max_jump: Meter,
}

/// Over consecutive samples: the largest and smallest handle advance per
/// head advance, and the largest gap (m) between a handle's advance and the
/// trapezoid rule on its speeds (about the jump when a handle jumps).
fn advances(states: &[ChainState]) -> (f64, f64, Meter) {
    let (mut max_adv, mut min_adv, mut max_jump) = (f64::NEG_INFINITY, f64::INFINITY, 0.0f64);
    for w in states.windows(2) {
        let head = w[1].s[0] - w[0].s[0];
        let dt = w[1].t - w[0].t;
        for i in 0..w[0].len().min(w[1].len()) {
            let advance = w[1].s[i] - w[0].s[i];
            let r = advance / head;
            max_adv = max_adv.max(r);
            min_adv = min_adv.min(r);
            let trapezoid = 0.5 * (w[0].speed[i] + w[1].speed[i]) * dt;
            max_jump = max_jump.max((advance - trapezoid).abs());
        }
    }
    (max_adv, min_adv, max_jump)
}

/// The smallest gap over `[t_lo, t_hi]` (s) among the first `boards`
/// boards of `model`; see the module docs.
pub fn window_clearance(
    model: &AnalyticModel<'_>,
    (t_lo, t_hi): (Second, Second),
    boards: usize,
    opts: &ClearanceOptions,
) -> Result<WindowClearance, ModelError> {
    let margin = opts.broad_margin;
    let gap_of = |st: &ChainState| -> (Meter, (usize, usize)) {
        min_separation(model, st, margin).map_or((margin, (0, 0)), |g| (g.gap.min(margin), g.boards))
    };
    let n_steps = ((t_hi - t_lo) / opts.sample_dt).ceil().max(1.0) as usize;
    let mut states: Vec<ChainState> = Vec::with_capacity(n_steps + 1);
    let mut gaps: Vec<(Second, Meter, (usize, usize))> = Vec::with_capacity(n_steps + 1);
    for k in 0..=n_steps {
        let t = if k == n_steps {
            t_hi
        } else {
            t_lo + k as f64 * (t_hi - t_lo) / n_steps as f64
        };
        let mut st = ChainState::default();
        model.partial_state_into(t, boards, states.last(), &mut st)?;
        let (g, pair) = gap_of(&st);
        gaps.push((t, g, pair));
        states.push(st);
    }
    let (max_adv, min_adv, max_jump) = advances(&states);
    let g_min = gaps.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
    let mut best = *gaps
        .iter()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("at least one sample");
    let mut scratch = ChainState::default();
    let mut refined = 0;
    for i in 0..gaps.len() {
        let g = gaps[i].1;
        let d_left = if i == 0 { 0.0 } else { gaps[i - 1].1 - g };
        let d_right = if i + 1 == gaps.len() { 0.0 } else { gaps[i + 1].1 - g };
        if !(d_left >= 0.0 && d_right >= 0.0 && g - d_left.max(d_right) <= g_min && g < margin) {
            continue;
        }
        refined += 1;
        let lo = gaps[i.saturating_sub(1)].0;
        let hi = gaps[(i + 1).min(gaps.len() - 1)].0;
        let warm = &states[i];
        let m = try_brent_min(
            |t| {
                model
                    .partial_state_into(t, boards, Some(warm), &mut scratch)
                    .map(|()| gap_of(&scratch).0)
            },
            lo,
            hi,
            Tolerance::absolute(opts.time_tol),
        )?;
        if m.value < best.1 {
            model.partial_state_into(m.x, boards, Some(warm), &mut scratch)?;
            let (g, pair) = gap_of(&scratch);
            best = (m.x, g, pair);
        }
    }
    Ok(WindowClearance {
        min_gap: best.1,
        time: best.0,
        boards: best.2,
        refined,
        max_advance_ratio: max_adv,
        min_advance_ratio: min_adv,
        max_jump,
    })
}
