//! The chain's velocity limit curve v_lim(s) = min(limit / max_i r_i(s),
//! head speed limit), cut into pieces on which it is analytic.
//!
//! r_i(s) is handle i's speed over the head's with the head at arc length
//! s (the chain's velocity solve at unit head speed); handle 0 is the
//! head, r_0 = 1. On a grid of head positions every ratio is solved (on a
//! turnaround only down to the first two handles on the coil-in spiral,
//! see [`super::speed_limit`]); the binding handle b(s) is the first within
//! [`TIE`] of the largest. v_lim has kinks where
//! - the binding handle changes: Brent's root of r_b − r_c between the two
//!   samples;
//! - a handle ahead of the binding one, or it, crosses a joint of the path
//!   where the curvature jumps: the joint's parameter by bisection on
//!   [`Path::analytic_on`] (paths that do not report analyticity get no
//!   such cuts, and the quadrature bisects the kink instead), then the head
//!   position that brings the handle there by Brent's root;
//! - limit / r_b crosses the head speed limit: Brent's root.
//!
//! Between two cuts the binding handle is fixed, found at the piece's
//! midpoint among the handles within `refine_margin` of the largest at
//! either end, and v_lim(s) = min(limit / r_b(s), head speed limit) solves
//! only handles 0..=b.

use super::passage_profile::LimitPiece;
use super::speed_limit::solve_front;
use super::StudyError;
use crate::analytic::{AnalyticModel, ModelError};
use crate::chain::ChainState;
use crate::numeric::{try_brent, Tolerance};
use crate::path::Path;
use crate::units::{Meter, MeterPerSecond};
use rayon::prelude::*;

/// Relative difference under which two ratios tie (handles on one circular
/// arc have equal ratios): the binding handle is the first of a tie.
pub const TIE: f64 = 1e-9;

/// Bisection steps on the path parameter for a joint (2⁻⁶⁰ of the interval).
const JOINT_BISECTIONS: usize = 60;

/// One grid sample: the ratios and path parameters of the handles that can
/// bind, with the head at `s`.
#[derive(Clone, Debug)]
pub(super) struct RatioSample {
    /// Head arc length (m).
    pub s: Meter,
    /// r_i for the handles that can bind.
    pub ratio: Vec<f64>,
    /// Their native path parameters.
    pub q: Vec<f64>,
}

impl RatioSample {
    /// The largest ratio and the first handle within [`TIE`] of it.
    pub fn peak(&self) -> (f64, usize) {
        peak_of(&self.ratio)
    }
}

/// The largest of `ratio` and the first index within [`TIE`] of it.
fn peak_of(ratio: &[f64]) -> (f64, usize) {
    let max = ratio.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let b = ratio.iter().position(|&r| r >= max * (1.0 - TIE)).unwrap_or(0);
    (max, b)
}

/// The chain with its head at unit speed: t = s − from.
pub(super) struct ChainRatios<'a> {
    /// The model (head at `from` at t = 0, 1 m/s).
    pub model: AnalyticModel<'a>,
    /// Head arc length at t = 0 (m).
    pub from: Meter,
    /// End of the coil-in spiral (m), if the path is a turnaround.
    pub coil_in_end: Option<Meter>,
}

impl ChainRatios<'_> {
    /// Solves the handles that can bind with the head at `s` (m); returns
    /// how many there are.
    fn solve(
        &self,
        s: Meter,
        hint: usize,
        warm: Option<&ChainState>,
        out: &mut ChainState,
    ) -> Result<usize, ModelError> {
        let t = s - self.from;
        match self.coil_in_end {
            Some(end) => solve_front(&self.model, t, hint, end, warm, out),
            None => {
                self.model.state_into(t, warm, out)?;
                Ok(out.len())
            }
        }
    }

    /// Solves handles 0..=i with the head at `s` (m).
    fn partial(&self, s: Meter, i: usize, out: &mut ChainState) -> Result<(), ModelError> {
        self.model.partial_state_into(s - self.from, i.max(1), None, out)
    }

    /// r_i with the head at `s` (m).
    pub fn ratio(&self, s: Meter, i: usize, st: &mut ChainState) -> Result<f64, ModelError> {
        self.partial(s, i, st)?;
        Ok(st.speed[i])
    }

    /// Every ratio that can bind, at each of `grid` (m, increasing), in
    /// parallel runs of 32 warm-started samples.
    pub fn sample(&self, grid: &[Meter]) -> Result<Vec<RatioSample>, ModelError> {
        const CHUNK: usize = 32;
        let runs = grid
            .par_chunks(CHUNK)
            .map(|chunk| -> Result<Vec<RatioSample>, ModelError> {
                let mut out = Vec::with_capacity(chunk.len());
                let mut st = ChainState::default();
                let mut warm = ChainState::default();
                let mut hint = 4;
                for (j, &s) in chunk.iter().enumerate() {
                    let n = self.solve(s, hint, (j > 0).then_some(&warm), &mut st)?;
                    hint = n;
                    let n = n.min(st.len());
                    out.push(RatioSample {
                        s,
                        ratio: st.speed[..n].to_vec(),
                        q: st.q[..n].to_vec(),
                    });
                    std::mem::swap(&mut st, &mut warm);
                }
                Ok(out)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(runs.into_iter().flatten().collect())
    }
}

/// Counts of the cuts made.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CutCounts {
    /// Where the binding handle changes.
    pub binding_switches: usize,
    /// Where a handle that matters crosses a joint of the path.
    pub joint_crossings: usize,
    /// Where the head speed limit starts or stops binding.
    pub head_limit_crossings: usize,
}

/// A piece of the limit curve with its binding handle.
#[derive(Clone, Debug)]
pub(super) struct BoundPiece {
    /// The samples (s, v_lim) (m, m/s).
    pub piece: LimitPiece,
    /// The binding handle (0 = head).
    pub binding: usize,
}

/// Settings of [`limit_pieces`].
pub(super) struct CutSettings {
    /// The handle speed limit (m/s).
    pub speed_limit: MeterPerSecond,
    /// The head speed limit (m/s), if any.
    pub head_speed_limit: Option<MeterPerSecond>,
    /// Relative margin under the largest ratio for a handle to be a
    /// candidate in a grid interval.
    pub refine_margin: f64,
    /// Accuracy of every cut (m).
    pub s_tol: Meter,
}

/// The grid samples cut into analytic pieces (module docs).
pub(super) fn limit_pieces(
    chain: &ChainRatios<'_>,
    samples: &[RatioSample],
    set: &CutSettings,
) -> Result<(Vec<BoundPiece>, CutCounts), StudyError> {
    let path = chain.model.path;
    let tol = Tolerance {
        max_iter: 300,
        ..Tolerance::absolute(set.s_tol)
    };
    let reports_joints = {
        let q = samples[0].q[0];
        let dq = 1e-6 * (1.0 + q.abs());
        path.analytic_on(q - dq, q + dq) || path.analytic_on(q, q + dq)
    };
    let cap = set.head_speed_limit.unwrap_or(f64::INFINITY);
    let v_of = |r: f64| (set.speed_limit / r).min(cap);
    let mut counts = CutCounts::default();
    let mut pieces = Vec::new();
    let mut st = ChainState::default();
    let mut pending: Vec<(Meter, MeterPerSecond)> = Vec::new();
    let mut pending_binding: Option<usize> = None;
    for w in samples.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let (ra, ba) = a.peak();
        let (rb, bb) = b.peak();
        let n = a.ratio.len().min(b.ratio.len());
        let top = ra.max(rb);
        let candidates: Vec<usize> = (0..n)
            .filter(|&i| a.ratio[i].max(b.ratio[i]) >= top * (1.0 - set.refine_margin))
            .collect();
        let reach = candidates.iter().copied().chain([ba, bb]).max().unwrap_or(0);
        let mut cuts: Vec<Meter> = Vec::new();
        // Binding switches.
        if ba != bb && ba < n && bb < n {
            let d = |s: Meter, st: &mut ChainState| -> Result<f64, ModelError> {
                chain.partial(s, ba.max(bb), st)?;
                Ok(st.speed[bb] - st.speed[ba])
            };
            let (da, db) = (d(a.s, &mut st)?, d(b.s, &mut st)?);
            let tie = TIE * top;
            if da < -tie && db > tie {
                if let Ok(x) = try_brent(|s| d(s, &mut st), a.s, b.s, tol)? {
                    cuts.push(x);
                    counts.binding_switches += 1;
                }
            }
        }
        // Joint crossings of handles 0..=reach.
        if reports_joints {
            for i in 0..=reach.min(n - 1) {
                let (q_lo, q_hi) = (a.q[i].min(b.q[i]), a.q[i].max(b.q[i]));
                if path.analytic_on(q_lo, q_hi) {
                    continue;
                }
                let q_joint = find_joint(path, q_lo, q_hi);
                let s_joint = path.s_of_q(q_joint);
                let f = |s: Meter, st: &mut ChainState| -> Result<f64, ModelError> {
                    chain.partial(s, i, st)?;
                    Ok(st.s[i] - s_joint)
                };
                if i == 0 {
                    cuts.push(s_joint.clamp(a.s, b.s));
                    counts.joint_crossings += 1;
                } else if let Ok(x) = try_brent(|s| f(s, &mut st), a.s, b.s, tol)? {
                    cuts.push(x);
                    counts.joint_crossings += 1;
                }
            }
        }
        cuts.retain(|&x| x > a.s && x < b.s);
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|x, y| (*x - *y).abs() <= set.s_tol);
        // The binding handle of each sub-interval, at its midpoint; a cut of
        // the head speed limit inside any.
        let mut knots = vec![a.s];
        knots.extend(&cuts);
        knots.push(b.s);
        let mut sub: Vec<(Meter, usize)> = Vec::with_capacity(knots.len());
        for k in 0..knots.len() - 1 {
            let mid = 0.5 * (knots[k] + knots[k + 1]);
            let binding = if cuts.is_empty() && ba == bb {
                ba
            } else {
                chain.partial(mid, reach, &mut st)?;
                let mut set: Vec<usize> = candidates
                    .iter()
                    .copied()
                    .chain([ba, bb])
                    .filter(|&i| i < st.len())
                    .collect();
                set.sort_unstable();
                set.dedup();
                let max = set.iter().map(|&i| st.speed[i]).fold(f64::NEG_INFINITY, f64::max);
                set.into_iter()
                    .find(|&i| st.speed[i] >= max * (1.0 - TIE))
                    .unwrap_or(ba)
            };
            sub.push((knots[k], binding));
        }
        // Every cut closes a piece, and so does a sample where the binding
        // handle changes.
        for (k, &(s, binding)) in sub.iter().enumerate() {
            let v = if k == 0 {
                v_of(ra)
            } else {
                v_of(chain.ratio(s, binding, &mut st)?)
            };
            if k > 0 || pending_binding != Some(binding) {
                if let Some(pb) = pending_binding {
                    pending.push((s, v));
                    pieces.push(BoundPiece {
                        piece: LimitPiece {
                            samples: std::mem::take(&mut pending),
                        },
                        binding: pb,
                    });
                }
                pending_binding = Some(binding);
            }
            pending.push((s, v));
        }
    }
    let last = &samples[samples.len() - 1];
    let pb = pending_binding.unwrap_or(0);
    pending.push((last.s, v_of(last.peak().0)));
    pieces.push(BoundPiece {
        piece: LimitPiece { samples: pending },
        binding: pb,
    });
    if let Some(cap) = set.head_speed_limit {
        pieces = cut_at_head_limit(chain, pieces, cap, set, tol, &mut counts)?;
    }
    Ok((pieces, counts))
}

/// The parameter of the first joint in `[q_lo, q_hi]` (the path not
/// analytic there), by bisection on [`Path::analytic_on`].
fn find_joint(path: &dyn Path, mut q_lo: f64, mut q_hi: f64) -> f64 {
    for _ in 0..JOINT_BISECTIONS {
        let mid = 0.5 * (q_lo + q_hi);
        if mid <= q_lo || mid >= q_hi {
            break;
        }
        if path.analytic_on(q_lo, mid) {
            q_lo = mid;
        } else {
            q_hi = mid;
        }
    }
    0.5 * (q_lo + q_hi)
}

/// Splits every piece where limit / r_b crosses the head speed limit `cap`
/// (m/s) between two of its samples.
fn cut_at_head_limit(
    chain: &ChainRatios<'_>,
    pieces: Vec<BoundPiece>,
    cap: MeterPerSecond,
    set: &CutSettings,
    tol: Tolerance,
    counts: &mut CutCounts,
) -> Result<Vec<BoundPiece>, StudyError> {
    let mut st = ChainState::default();
    let mut out = Vec::with_capacity(pieces.len());
    for bp in pieces {
        let b = bp.binding;
        let f = |s: Meter, st: &mut ChainState| -> Result<f64, ModelError> {
            Ok(set.speed_limit / chain.ratio(s, b, st)? - cap)
        };
        let smp = &bp.piece.samples;
        let mut current: Vec<(Meter, MeterPerSecond)> = vec![smp[0]];
        for w in smp.windows(2) {
            let (fa, fb) = (f(w[0].0, &mut st)?, f(w[1].0, &mut st)?);
            if (fa < 0.0) != (fb < 0.0) && fa != 0.0 && fb != 0.0 {
                if let Ok(x) = try_brent(|s| f(s, &mut st), w[0].0, w[1].0, tol)? {
                    current.push((x, cap));
                    out.push(BoundPiece {
                        piece: LimitPiece {
                            samples: std::mem::replace(&mut current, vec![(x, cap)]),
                        },
                        binding: b,
                    });
                    counts.head_limit_crossings += 1;
                }
            }
            current.push(w[1]);
        }
        out.push(BoundPiece {
            piece: LimitPiece { samples: current },
            binding: b,
        });
    }
    Ok(out)
}
