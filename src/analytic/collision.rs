//! Exact board-overlap tests and the time of first contact.
//!
//! Only boards that are not neighbours can collide. For a pair (A, B) the
//! continuous separation is the signed separating-axis gap g(t)
//! ([`crate::dragon::sat_gap`]): g > 0 apart, g = 0 touching, g < 0
//! overlapping.
//!
//! The search is *conservative advancement* (Mirtich 1996): seen from A,
//! B moves rigidly with the relative velocity field w(p) and turns at
//! Δω = ω_B − ω_A, so g falls no faster than
//! R = |w(c_B)| + |Δω|·(ρ_B + |c_B − c_A| + 1.5·ρ_A), ρ a bounding radius.
//! A step h = g / (1.25·R) therefore cannot pass a contact, and the bound is
//! re-checked at the end of each step (a step whose end bound exceeds
//! 1.25·R is halved). Pairs farther apart than the broad-phase margin D
//! cannot meet within D / (1.25·R_max), R_max twice the fastest board
//! point. No contact window is skipped, however short. Near contact the
//! closing pair is probed ahead, and the root of its g(t) is found by
//! Brent's method to `time_tol`.

use super::{AnalyticModel, ModelError};
use crate::chain::{board_twists, BoardTwist, ChainState};
use crate::dragon::{sat_gap, BoardPose};
use crate::numeric::{brent, Tolerance};
use crate::units::{Meter, Second};

/// Settings of the contact search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactOptions {
    /// Start of the search (s).
    pub t_start: Second,
    /// End of the search (s).
    pub t_end: Second,
    /// Broad-phase margin D (m): pairs whose bounding circles are closer
    /// than this are tracked (default: `2.0`).
    pub broad_margin: Meter,
    /// Largest advancement step (s) (default: `2.0`).
    pub max_step: Second,
    /// Accuracy of the contact time (s) (default: `1e-11`).
    pub time_tol: Second,
    /// Cap on advancement steps (default: `1_000_000`).
    pub max_steps: usize,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            t_start: 0.0,
            t_end: f64::INFINITY,
            broad_margin: 2.0,
            max_step: 2.0,
            time_tol: 1e-11,
            max_steps: 1_000_000,
        }
    }
}

/// The first contact found.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// Time of first contact (s).
    pub time: Second,
    /// The touching boards, 0-based, front one first.
    pub boards: (usize, usize),
    /// Whether the boards already overlapped at the start of the search.
    pub at_start: bool,
    /// All handles at the contact time.
    pub state: ChainState,
    /// Number of advancement steps taken.
    pub steps: usize,
}

/// A gap between a pair of boards at an instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairGap {
    /// Time (s).
    pub t: Second,
    /// Signed separating-axis gap (m).
    pub gap: Meter,
    /// The pair, 0-based, front one first.
    pub boards: (usize, usize),
}

/// Safety factor on the closing-rate bound.
const SAFETY: f64 = 1.25;
/// Gap (m) below which a closing pair is probed ahead for a sign change.
const PROBE_GAP: Meter = 1e-3;

/// A tracked pair at the current instant.
#[derive(Clone, Copy, Debug)]
struct Tracked {
    a: usize,
    b: usize,
    gap: Meter,
    rate: f64,
}

/// Whether every pair tracked in both frames closes no faster at the end of
/// the step than the bound used for it. Both lists are sorted by pair.
fn rates_held(before: &[Tracked], after: &[Tracked]) -> bool {
    let mut j = 0;
    for p in before {
        while j < after.len() && (after[j].a, after[j].b) < (p.a, p.b) {
            j += 1;
        }
        if let Some(n) = after.get(j).filter(|n| (n.a, n.b) == (p.a, p.b)) {
            if n.rate > SAFETY * p.rate {
                return false;
            }
        }
    }
    true
}

/// Board poses of a state.
fn poses(model: &AnalyticModel<'_>, st: &ChainState, out: &mut Vec<BoardPose>) {
    out.clear();
    out.extend((0..st.len() - 1).map(|k| st.board(model.dragon, k)));
}

/// Non-neighbour pairs whose bounding circles come within `margin`, found
/// by sort and sweep on x; O(n log n + pairs).
pub(crate) fn broad_phase(boards: &[BoardPose], margin: Meter, out: &mut Vec<(usize, usize)>) {
    out.clear();
    let mut order: Vec<usize> = (0..boards.len()).collect();
    let lo = |k: usize| boards[k].centre.x - boards[k].bounding_radius() - 0.5 * margin;
    let hi = |k: usize| boards[k].centre.x + boards[k].bounding_radius() + 0.5 * margin;
    order.sort_unstable_by(|&i, &j| lo(i).total_cmp(&lo(j)));
    let mut active: Vec<usize> = Vec::new();
    for &k in &order {
        let x = lo(k);
        active.retain(|&j| hi(j) >= x);
        for &j in &active {
            let (a, b) = if j < k { (j, k) } else { (k, j) };
            if b < a + 2 {
                continue;
            }
            let reach = boards[a].bounding_radius() + boards[b].bounding_radius() + margin;
            if (boards[a].centre - boards[b].centre).norm_squared() < reach * reach {
                out.push((a, b));
            }
        }
        active.push(k);
    }
    out.sort_unstable();
}

/// Upper bound of the rate (m/s) at which the gap of A and B can fall.
fn closing_rate(pa: &BoardPose, pb: &BoardPose, ta: &BoardTwist, tb: &BoardTwist) -> f64 {
    let w = tb.velocity - ta.velocity_at(tb.centre);
    let d_omega = (tb.omega - ta.omega).abs();
    w.norm() + d_omega * (pb.bounding_radius() + (pb.centre - pa.centre).norm() + 1.5 * pa.bounding_radius())
}

/// Fastest speed (m/s) of any material point of any board.
fn fastest_point(poses: &[BoardPose], twists: &[BoardTwist]) -> f64 {
    poses
        .iter()
        .zip(twists)
        .map(|(p, t)| t.velocity.norm() + t.omega.abs() * p.bounding_radius())
        .fold(0.0, f64::max)
}

/// Scratch state of the search at one instant.
struct Frame {
    state: ChainState,
    poses: Vec<BoardPose>,
    twists: Vec<BoardTwist>,
    pairs: Vec<(usize, usize)>,
    tracked: Vec<Tracked>,
    r_max: f64,
}

impl Frame {
    fn new() -> Self {
        Self {
            state: ChainState::default(),
            poses: Vec::new(),
            twists: Vec::new(),
            pairs: Vec::new(),
            tracked: Vec::new(),
            r_max: 0.0,
        }
    }

    fn build(
        &mut self,
        model: &AnalyticModel<'_>,
        t: Second,
        warm: Option<&ChainState>,
        margin: Meter,
    ) -> Result<(), ModelError> {
        model.state_into(t, warm, &mut self.state)?;
        poses(model, &self.state, &mut self.poses);
        board_twists(&self.state, model.dragon, &mut self.twists);
        broad_phase(&self.poses, margin, &mut self.pairs);
        self.tracked.clear();
        for &(a, b) in &self.pairs {
            let (pa, pb) = (&self.poses[a], &self.poses[b]);
            let rate = closing_rate(pa, pb, &self.twists[a], &self.twists[b]).max(closing_rate(
                pb,
                pa,
                &self.twists[b],
                &self.twists[a],
            ));
            self.tracked.push(Tracked {
                a,
                b,
                gap: sat_gap(pa, pb),
                rate,
            });
        }
        self.r_max = 2.0 * fastest_point(&self.poses, &self.twists);
        Ok(())
    }

    fn min_gap(&self) -> Option<Tracked> {
        self.tracked.iter().copied().min_by(|x, y| x.gap.total_cmp(&y.gap))
    }
}

/// Gap of boards (a, b) at time t (only the handles up to b+1 are solved).
fn pair_gap_at(
    model: &AnalyticModel<'_>,
    t: Second,
    a: usize,
    b: usize,
    warm: &ChainState,
    scratch: &mut ChainState,
) -> Result<Meter, ModelError> {
    let warm_part = ChainState {
        q: warm.q[..b + 2].to_vec(),
        ..ChainState::default()
    };
    model.partial_state_into(t, b + 1, Some(&warm_part), scratch)?;
    Ok(sat_gap(
        &scratch.board(model.dragon, a),
        &scratch.board(model.dragon, b),
    ))
}

/// Earliest zero of the gap of each listed pair within `[t_lo, t_hi]`, where
/// each pair is apart at `t_lo` and overlapping at `t_hi`.
fn earliest_root(
    model: &AnalyticModel<'_>,
    pairs: &[(usize, usize)],
    t_lo: Second,
    t_hi: Second,
    warm: &ChainState,
    tol: Second,
) -> Result<Option<(Second, (usize, usize))>, ModelError> {
    let mut best: Option<(Second, (usize, usize))> = None;
    let mut scratch = ChainState::default();
    for &(a, b) in pairs {
        let mut err = None;
        let root = brent(
            |t| match pair_gap_at(model, t, a, b, warm, &mut scratch) {
                Ok(g) => g,
                Err(e) => {
                    err = Some(e);
                    f64::NAN
                }
            },
            t_lo,
            t_hi,
            Tolerance::absolute(tol),
        );
        if let Some(e) = err {
            return Err(e);
        }
        if let Ok(t) = root {
            if best.is_none_or(|(bt, _)| t < bt) {
                best = Some((t, (a, b)));
            }
        }
    }
    Ok(best)
}

/// The first instant in `[opts.t_start, opts.t_end]` at which two
/// non-neighbouring boards touch, or `None` if they never do.
pub fn first_contact(model: &AnalyticModel<'_>, opts: ContactOptions) -> Result<Option<Contact>, ModelError> {
    let margin = opts.broad_margin;
    let mut cur = Frame::new();
    let mut next = Frame::new();
    let mut t = opts.t_start;
    cur.build(model, t, None, margin)?;
    if let Some(m) = cur.min_gap().filter(|m| m.gap <= 0.0) {
        return Ok(Some(Contact {
            time: t,
            boards: (m.a, m.b),
            at_start: true,
            state: cur.state.clone(),
            steps: 0,
        }));
    }
    let mut prev_min: Option<(Second, Tracked)> = None;
    for steps in 0..opts.max_steps {
        if t >= opts.t_end {
            return Ok(None);
        }
        let mut h = opts.max_step.min(opts.t_end - t);
        if cur.r_max > 0.0 {
            h = h.min(margin / (SAFETY * cur.r_max));
        }
        for p in &cur.tracked {
            if p.rate > 0.0 {
                h = h.min(p.gap / (SAFETY * p.rate));
            }
        }
        // Close to contact: probe ahead along the closing pair's own rate.
        if let (Some(m), Some((tp, pm))) = (cur.min_gap(), prev_min) {
            let slope = (m.gap - pm.gap) / (t - tp);
            if m.a == pm.a && m.b == pm.b && slope < 0.0 && m.gap < PROBE_GAP {
                let horizon = 100.0 * m.gap / (SAFETY * m.rate);
                let t_probe = (t + (2.0 * m.gap / -slope).min(horizon)).min(opts.t_end);
                let mut scratch = ChainState::default();
                // A probe past the end of the path is no probe.
                let g_probe = pair_gap_at(model, t_probe, m.a, m.b, &cur.state, &mut scratch).unwrap_or(f64::NAN);
                if g_probe < 0.0 {
                    if let Some(c) = resolve(model, &cur, t, t_probe, (m.a, m.b), opts, steps)? {
                        return Ok(Some(c));
                    }
                }
            }
        }
        // Advance, halving until the rate bound holds at the end too.
        let mut accepted = false;
        for _ in 0..60 {
            let t_new = t + h;
            next.build(model, t_new, Some(&cur.state), margin)?;
            let bound_ok = next.r_max <= SAFETY * cur.r_max.max(1e-300) && rates_held(&cur.tracked, &next.tracked);
            let overlap = next.min_gap().filter(|m| m.gap <= 0.0);
            if let Some(m) = overlap {
                // A sign change within the step (possible only if the bound
                // was violated): solve it.
                if let Some(c) = resolve(model, &cur, t, t_new, (m.a, m.b), opts, steps)? {
                    return Ok(Some(c));
                }
            }
            if bound_ok || h <= opts.time_tol {
                accepted = true;
                break;
            }
            h *= 0.5;
        }
        if !accepted {
            break;
        }

        prev_min = cur.min_gap().map(|m| (t, m));
        t += h;
        std::mem::swap(&mut cur, &mut next);
    }
    Err(ModelError::Chain {
        t,
        source: crate::chain::ChainError::NoRoot {
            handle: 0,
            ahead: 0,
            spacing: 0.0,
        },
    })
}

/// Given that pair `hint` overlaps at `t_hi` and nothing overlapped at
/// `t_lo` (frame `lo`), finds the earliest contact among all pairs that
/// overlap at `t_hi`.
fn resolve(
    model: &AnalyticModel<'_>,
    lo: &Frame,
    t_lo: Second,
    t_hi: Second,
    hint: (usize, usize),
    opts: ContactOptions,
    steps: usize,
) -> Result<Option<Contact>, ModelError> {
    let mut hi = Frame::new();
    hi.build(model, t_hi, Some(&lo.state), 0.0)?;
    let mut pairs: Vec<(usize, usize)> = hi.tracked.iter().filter(|p| p.gap <= 0.0).map(|p| (p.a, p.b)).collect();
    if !pairs.contains(&hint) {
        pairs.push(hint);
    }
    let Some((time, boards)) = earliest_root(model, &pairs, t_lo, t_hi, &lo.state, opts.time_tol)? else {
        return Ok(None);
    };
    let mut state = ChainState::default();
    model.state_into(time, Some(&lo.state), &mut state)?;
    Ok(Some(Contact {
        time,
        boards,
        at_start: false,
        state,
        steps,
    }))
}

/// Smallest gap (m) over all non-neighbour pairs at the states given.
pub fn min_separation(model: &AnalyticModel<'_>, st: &ChainState, margin: Meter) -> Option<PairGap> {
    let mut ps = Vec::new();
    poses(model, st, &mut ps);
    let mut pairs = Vec::new();
    broad_phase(&ps, margin, &mut pairs);
    pairs
        .iter()
        .map(|&(a, b)| PairGap {
            t: st.t,
            gap: sat_gap(&ps[a], &ps[b]),
            boards: (a, b),
        })
        .min_by(|x, y| x.gap.total_cmp(&y.gap))
}
