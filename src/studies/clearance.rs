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
/// trapezoid rule on its speeds (about the jump when a handle jumps),
/// gathered one sample interval at a time.
#[derive(Clone, Copy, Debug)]
struct Advances {
    max_adv: f64,
    min_adv: f64,
    max_jump: Meter,
}

impl Advances {
    fn new() -> Self {
        Self {
            max_adv: f64::NEG_INFINITY,
            min_adv: f64::INFINITY,
            max_jump: 0.0,
        }
    }

    /// Takes in the interval from `a` to `b`.
    fn add(&mut self, a: &ChainState, b: &ChainState) {
        let head = b.s[0] - a.s[0];
        let dt = b.t - a.t;
        for i in 0..a.len().min(b.len()) {
            let advance = b.s[i] - a.s[i];
            let r = advance / head;
            self.max_adv = self.max_adv.max(r);
            self.min_adv = self.min_adv.min(r);
            let trapezoid = 0.5 * (a.speed[i] + b.speed[i]) * dt;
            self.max_jump = self.max_jump.max((advance - trapezoid).abs());
        }
    }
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
    // Only two states are held while sampling (the last one warm-starts the
    // next), and a sampled local minimum's state is kept for its refinement
    // only while it can still pass the test below: the smallest sample can
    // only fall, so one that fails against the smallest so far fails at the
    // end too, and each new smallest sample drops the minima it rules out.
    // Memory is thus the states of the minima still in the running, a few
    // on a passage (66 MB for a 2,216-handle one of 7,400 samples, which
    // held 0.9 GB per candidate before), at most every other sample.
    let mut gaps: Vec<(Second, Meter, (usize, usize))> = Vec::with_capacity(n_steps + 1);
    let mut kept: Vec<(usize, ChainState)> = Vec::new();
    let mut advances = Advances::new();
    let mut g_min = f64::INFINITY;
    let mut prev = ChainState::default();
    let mut cur = ChainState::default();
    for k in 0..=n_steps {
        let t = if k == n_steps {
            t_hi
        } else {
            t_lo + k as f64 * (t_hi - t_lo) / n_steps as f64
        };
        std::mem::swap(&mut prev, &mut cur);
        model.partial_state_into(t, boards, (k > 0).then_some(&prev), &mut cur)?;
        let (g, pair) = gap_of(&cur);
        gaps.push((t, g, pair));
        if g < g_min {
            g_min = g;
            // Minima kept that the new smallest gap rules out.
            kept.retain(|(i, _)| may_refine(&gaps, *i, g_min, margin));
        }
        if k > 0 {
            advances.add(&prev, &cur);
            // Sample k − 1 is now complete with both its neighbours.
            if may_refine(&gaps, k - 1, g_min, margin) {
                kept.push((k - 1, prev.clone()));
            }
        }
    }
    if may_refine(&gaps, n_steps, g_min, margin) {
        kept.push((n_steps, cur.clone()));
    }
    let Advances {
        max_adv,
        min_adv,
        max_jump,
    } = advances;
    let mut best = *gaps
        .iter()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("at least one sample");
    let mut scratch = ChainState::default();
    let mut refined = 0;
    for (i, warm) in &kept {
        let i = *i;
        if !may_refine(&gaps, i, g_min, margin) {
            continue;
        }
        refined += 1;
        let lo = gaps[i.saturating_sub(1)].0;
        let hi = gaps[(i + 1).min(gaps.len() - 1)].0;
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

/// Whether the sampled local minimum at `i` may hide a value at or below
/// `g_min` between its neighbours: its drop from them, δ = max(g_{i−1} −
/// g_i, g_{i+1} − g_i), with both drops ≥ 0, leaves g_i − δ ≤ `g_min`, and
/// the gap is below the broad-phase `margin` (m) at which gaps are capped.
fn may_refine(gaps: &[(Second, Meter, (usize, usize))], i: usize, g_min: Meter, margin: Meter) -> bool {
    let g = gaps[i].1;
    let d_left = if i == 0 { 0.0 } else { gaps[i - 1].1 - g };
    let d_right = if i + 1 == gaps.len() { 0.0 } else { gaps[i + 1].1 - g };
    d_left >= 0.0 && d_right >= 0.0 && g - d_left.max(d_right) <= g_min && g < margin
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analytic::{HeadMotion, HeadSpec};
    use crate::dragon::DragonSpec;
    use crate::path::{SCurve, Spiral, TurnaroundSpec};
    use crate::studies::turnaround::{passage_window, turnaround_model};

    /// The scan as it was written before it streamed its samples (its
    /// formulas inline, as they were): every state kept, the advances over
    /// all of them, every sample tested against the final smallest gap.
    /// The reference the streaming scan must match bit for bit.
    fn keep_all(
        model: &AnalyticModel<'_>,
        (t_lo, t_hi): (Second, Second),
        boards: usize,
        opts: &ClearanceOptions,
    ) -> WindowClearance {
        let margin = opts.broad_margin;
        let gap_of = |st: &ChainState| -> (Meter, (usize, usize)) {
            min_separation(model, st, margin).map_or((margin, (0, 0)), |g| (g.gap.min(margin), g.boards))
        };
        let n = ((t_hi - t_lo) / opts.sample_dt).ceil().max(1.0) as usize;
        let mut states: Vec<ChainState> = Vec::new();
        let mut gaps = Vec::new();
        for k in 0..=n {
            let t = if k == n {
                t_hi
            } else {
                t_lo + k as f64 * (t_hi - t_lo) / n as f64
            };
            let mut st = ChainState::default();
            model.partial_state_into(t, boards, states.last(), &mut st).unwrap();
            let (g, pair) = gap_of(&st);
            gaps.push((t, g, pair));
            states.push(st);
        }
        let (mut max_adv, mut min_adv, mut max_jump) = (f64::NEG_INFINITY, f64::INFINITY, 0.0f64);
        for w in states.windows(2) {
            let head = w[1].s[0] - w[0].s[0];
            let dt = w[1].t - w[0].t;
            for i in 0..w[0].len().min(w[1].len()) {
                let advance = w[1].s[i] - w[0].s[i];
                max_adv = max_adv.max(advance / head);
                min_adv = min_adv.min(advance / head);
                let trapezoid = 0.5 * (w[0].speed[i] + w[1].speed[i]) * dt;
                max_jump = max_jump.max((advance - trapezoid).abs());
            }
        }
        let g_min = gaps.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
        let mut best = *gaps.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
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
            let (lo, hi) = (gaps[i.saturating_sub(1)].0, gaps[(i + 1).min(gaps.len() - 1)].0);
            let m = try_brent_min(
                |t| {
                    model
                        .partial_state_into(t, boards, Some(&states[i]), &mut scratch)
                        .map(|()| gap_of(&scratch).0)
                },
                lo,
                hi,
                Tolerance::absolute(opts.time_tol),
            )
            .unwrap();
            if m.value < best.1 {
                model
                    .partial_state_into(m.x, boards, Some(&states[i]), &mut scratch)
                    .unwrap();
                let (g, pair) = gap_of(&scratch);
                best = (m.x, g, pair);
            }
        }
        WindowClearance {
            min_gap: best.1,
            time: best.0,
            boards: best.2,
            refined,
            max_advance_ratio: max_adv,
            min_advance_ratio: min_adv,
            max_jump,
        }
    }

    /// Question 4's turnaround at three clear candidates of its shortening
    /// study, and a spiral coiled in below the minimum pitch, where boards
    /// touch.
    #[test]
    fn the_streaming_scan_matches_the_scan_that_kept_every_state() {
        let dragon = DragonSpec::contest();
        let opts = ClearanceOptions::default();
        for (entry, k) in [(4.5, 2.0), (4.0, 1.5), (3.0, 1.0)] {
            let sc = SCurve::design(TurnaroundSpec {
                pitch: 1.7,
                circle_radius: 4.5,
                ratio: k,
                entry_radius: Some(entry),
            })
            .unwrap();
            let path = sc.path().unwrap();
            let model = turnaround_model(&path, &dragon, 1.0);
            let window = passage_window(&model, sc.length(), 10.0, 5.0).unwrap();
            let streamed = window_clearance(&model, window, dragon.board_count(), &opts).unwrap();
            let reference = keep_all(&model, window, dragon.board_count(), &opts);
            assert_eq!(streamed, reference, "entry {entry} m, k = {k}");
            assert!(streamed.refined > 0, "entry {entry} m, k = {k}: no minimum refined");
            assert!(streamed.min_gap > 0.0, "entry {entry} m, k = {k}");
        }
        // A coil-in at 0.40 m, below the minimum pitch: boards touch.
        let sp = Spiral::coil_in(0.40);
        let q0 = sp.q_of_theta(32.0 * std::f64::consts::PI);
        let model = AnalyticModel::new(&sp, &dragon, HeadMotion::new(&sp, HeadSpec::closed_form(q0, 1.0)));
        let window = (150.0, 300.0);
        let streamed = window_clearance(&model, window, dragon.board_count(), &opts).unwrap();
        assert_eq!(streamed, keep_all(&model, window, dragon.board_count(), &opts));
        assert!(streamed.min_gap < 0.0 && streamed.refined > 0, "{streamed:?}");
    }
}
