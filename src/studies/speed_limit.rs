//! Question 5: the largest constant head speed on the turnaround path for
//! which no handle ever exceeds a speed limit (2 m/s).
//!
//! Every handle speed is the head speed times a ratio ρ_i that depends only
//! on where the dragon is (the projection rule is linear in the speeds), so
//! with the head at 1 m/s the answer is v_max = limit / max_{i,t} ρ_i(t).
//!
//! Where the maximum can be: a board lying on one spiral has the curvature
//! monotone along it, so its factor ρ_{k+1}/ρ_k is ≤ 1 on the coil-in spiral
//! (the curvature grows towards the front) and ≥ 1 on the coil-out spiral.
//! Before the head enters the S-curve every ratio is therefore ≤ 1, and at
//! any instant the handles behind the first board lying wholly on the coil-in
//! spiral are slower than that board's front handle. The scan covers t from
//! `t_start` (default 0, the head at the entry) until the tail is
//! `tail_clearance` past the end of the S-curve, and at each instant solves
//! the chain only down to the first two handles on the coil-in spiral.
//!
//! Method: ρ_i is sampled on a time grid of step `sample_dt`; every grid
//! local maximum of every handle that could reach the grid maximum (its
//! value plus its rise over its neighbours, less `refine_margin`) is refined by Brent's maximisation over its two
//! neighbouring grid intervals, solving only handles 0..=i. ρ_i has kinks
//! where a handle ahead crosses a joint between pieces; Brent's golden
//! steps handle a kinked maximum.

use super::turnaround::turnaround_model;
use super::StudyError;
use crate::analytic::{check_continuity, AnalyticModel, ContinuityOptions, ModelError};
use crate::cancel::CancelToken;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::numeric::{try_brent_max, Tolerance};
use crate::path::CompositePath;
use crate::units::{Meter, MeterPerSecond, Second};
use rayon::prelude::*;

/// Settings of the speed-limit search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedLimitOptions {
    /// Largest speed any handle may have (m/s) (default: `2.0`).
    pub speed_limit: MeterPerSecond,
    /// Start of the scan (s, head at 1 m/s, t = 0 at the S-curve start) (default: `0.0`).
    pub t_start: Second,
    /// Grid step of the scan (s) (default: `0.5`).
    pub sample_dt: Second,
    /// Slack (relative) of the refinement test: a grid local maximum r_k of
    /// a handle is refined when r_k plus its rise over its neighbours reaches
    /// (1 − margin) × the grid maximum (default: `0.01`).
    pub refine_margin: f64,
    /// Accuracy in time of each refined maximum (s) (default: `1e-9`).
    pub time_tol: Second,
    /// Arc length (m) past the end of the S-curve the tail must reach for the
    /// scan to end (default: `5.0`).
    pub tail_clearance: Meter,
}

impl Default for SpeedLimitOptions {
    fn default() -> Self {
        Self {
            speed_limit: 2.0,
            t_start: 0.0,
            sample_dt: 0.5,
            refine_margin: 0.01,
            time_tol: 1e-9,
            tail_clearance: 5.0,
        }
    }
}

/// Result of [`max_head_speed`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedLimitResult {
    /// Largest head speed (m/s) keeping every handle at or below the limit.
    pub max_head_speed: MeterPerSecond,
    /// Largest ratio handle speed / head speed over the passage.
    pub peak_ratio: f64,
    /// First handle reaching it (0 = head's front handle).
    pub peak_handle: usize,
    /// First and last handle sharing the peak (to 1e-9 relative): handles on
    /// one circular arc have equal speeds.
    pub peak_handles: (usize, usize),
    /// Time of the peak with the head at 1 m/s (s, t = 0 at the S-curve start).
    pub peak_time_unit_speed: Second,
    /// Time of the peak with the head at `max_head_speed` (s).
    pub peak_time: Second,
    /// Arc length of the head at the peak (m).
    pub peak_head_s: Meter,
    /// The largest ratio on the grid alone, its time and handle.
    pub grid_peak: (f64, Second, usize),
    /// End of the scan (s, head at 1 m/s).
    pub t_end: Second,
    /// Number of local maxima refined.
    pub refined: usize,
}

/// Solves handles down to the first two on the coil-in spiral (s ≤
/// `coil_in_end`, m), extending the solve when needed; `hint` is the number
/// of boards solved last time. Returns the number of handles that can
/// matter: those ahead of the first on the coil-in spiral, and it.
pub(super) fn solve_front(
    model: &AnalyticModel<'_>,
    t: Second,
    hint: usize,
    coil_in_end: Meter,
    warm: Option<&ChainState>,
    out: &mut ChainState,
) -> Result<usize, ModelError> {
    let all = model.dragon.board_count();
    let mut boards = (hint + 4).min(all);
    loop {
        model.partial_state_into(t, boards, warm, out)?;
        let n = out.len();
        if boards == all || (out.s[n - 1] <= coil_in_end && out.s[n - 2] <= coil_in_end) {
            let first_in = out.s.iter().position(|&s| s <= coil_in_end).unwrap_or(n - 1);
            return Ok(first_in + 1);
        }
        boards = (boards * 2).min(all);
    }
}

/// The largest head speed on `path` (a turnaround composite with s = 0 at
/// the S-curve start and the S-curve `scurve_length` m long); see the
/// module docs.
pub fn max_head_speed(
    path: &CompositePath,
    scurve_length: Meter,
    dragon: &DragonSpec,
    opts: &SpeedLimitOptions,
) -> Result<SpeedLimitResult, StudyError> {
    max_head_speed_cancellable(path, scurve_length, dragon, opts, &CancelToken::default())
}

/// Like [`max_head_speed`], but stopping with [`ModelError::Cancelled`]
/// (as [`StudyError::Model`]) at the next chain solve once `cancel` is
/// cancelled: inside the continuity table, the ratio grid and every
/// refinement.
pub fn max_head_speed_cancellable(
    path: &CompositePath,
    scurve_length: Meter,
    dragon: &DragonSpec,
    opts: &SpeedLimitOptions,
    cancel: &CancelToken,
) -> Result<SpeedLimitResult, StudyError> {
    let model = turnaround_model(path, dragon, 1.0).with_cancel(cancel.clone());
    let (_, t_end) = super::turnaround::passage_window(&model, scurve_length, 0.0, opts.tail_clearance)?;
    check_passage(&model, opts.t_start, t_end)?;
    let n = ((t_end - opts.t_start) / opts.sample_dt).ceil() as usize;
    let times: Vec<Second> = (0..=n)
        .map(|k| opts.t_start + (t_end - opts.t_start) * k as f64 / n as f64)
        .collect();
    let grid = ratio_grid(&model, &times)?;
    let mut grid_peak = (f64::NEG_INFINITY, 0.0, 0);
    for (k, row) in grid.iter().enumerate() {
        for (i, &r) in row.iter().enumerate() {
            if r > grid_peak.0 {
                grid_peak = (r, times[k], i);
            }
        }
    }
    let candidates = local_maxima(&grid, grid_peak.0 * (1.0 - opts.refine_margin));
    let refined: Vec<(f64, Second, usize)> = candidates
        .par_iter()
        .map(|&(i, k)| refine_peak(&model, &times, i, k, opts.time_tol))
        .collect::<Result<_, _>>()?;
    let best = refined
        .iter()
        .copied()
        .chain(std::iter::once(grid_peak))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .expect("the grid peak is a candidate");
    let max_head_speed = opts.speed_limit / best.0;
    // Handles on one circular arc share their ratio (a board on a circle has
    // equal angles at both ends): report the whole run of them.
    let mut st = ChainState::default();
    model.state_into(best.1, None, &mut st)?;
    let tie = |i: usize| st.speed[i] >= best.0 * (1.0 - 1e-9);
    let first = (0..=best.2).find(|&i| tie(i)).unwrap_or(best.2);
    let last = (best.2..st.len()).take_while(|&i| tie(i)).last().unwrap_or(best.2);
    Ok(SpeedLimitResult {
        max_head_speed,
        peak_ratio: best.0,
        peak_handle: first,
        peak_handles: (first, last),
        peak_time_unit_speed: best.1,
        peak_time: best.1 / max_head_speed,
        peak_head_s: best.1,
        grid_peak,
        t_end,
        refined: refined.len(),
    })
}

/// The ratios mean something only if every handle moves continuously over
/// the passage `[t_start, t_end]` (s): checked on a 1 s table of the whole
/// chain.
pub(super) fn check_passage(model: &AnalyticModel<'_>, t_start: Second, t_end: Second) -> Result<(), StudyError> {
    let m = ((t_end - t_start).ceil().max(1.0)) as usize;
    let check_times: Vec<Second> = (0..=m)
        .map(|k| t_start + (t_end - t_start) * k as f64 / m as f64)
        .collect();
    let table = model.trajectory(&check_times)?;
    match check_continuity(model, &table, &ContinuityOptions::default())? {
        Some(d) => Err(StudyError::Discontinuous(d)),
        None => Ok(()),
    }
}

/// The speed ratios of the handles solved at each of `times` (the front
/// of the chain, down to the first two handles on the coil-in spiral), on
/// all cores in chunks that warm-start each solve from the last.
fn ratio_grid(model: &AnalyticModel<'_>, times: &[Second]) -> Result<Vec<Vec<f64>>, ModelError> {
    const CHUNK: usize = 32;
    Ok(times
        .par_chunks(CHUNK)
        .map(|chunk| -> Result<Vec<Vec<f64>>, ModelError> {
            let mut out = Vec::with_capacity(chunk.len());
            let mut st = ChainState::default();
            let mut warm = ChainState::default();
            let mut hint = 4;
            for (j, &t) in chunk.iter().enumerate() {
                hint = solve_front(model, t, hint, 0.0, (j > 0).then_some(&warm), &mut st)?;
                out.push(st.speed[..hint.min(st.len())].to_vec());
                std::mem::swap(&mut st, &mut warm);
            }
            Ok(out)
        })
        .collect::<Result<Vec<_>, _>>()?
        .into_iter()
        .flatten()
        .collect())
}

/// Every (handle, sample) of `grid` that is a local maximum in time whose
/// rise over its neighbours leaves room for a value at or above
/// `threshold`: the peaks worth refining.
fn local_maxima(grid: &[Vec<f64>], threshold: f64) -> Vec<(usize, usize)> {
    let ratio = |k: usize, i: usize| grid[k].get(i).copied().unwrap_or(f64::NEG_INFINITY);
    let handles = grid.iter().map(Vec::len).max().unwrap_or(0);
    let mut candidates = Vec::new();
    for i in 0..handles {
        for k in 0..grid.len() {
            let r = ratio(k, i);
            if !r.is_finite() {
                continue;
            }
            let rise_left = if k == 0 { 0.0 } else { r - ratio(k - 1, i) };
            let rise_right = if k + 1 == grid.len() { 0.0 } else { r - ratio(k + 1, i) };
            let rise = rise_left.max(rise_right);
            if rise_left >= 0.0 && rise_right >= 0.0 && r + rise.min(r) >= threshold {
                candidates.push((i, k));
            }
        }
    }
    candidates
}

/// Handle `i`'s ratio maximised over the samples around sample `k` of
/// `times`, to `time_tol` (s): (ratio, time, handle).
fn refine_peak(
    model: &AnalyticModel<'_>,
    times: &[Second],
    i: usize,
    k: usize,
    time_tol: Second,
) -> Result<(f64, Second, usize), ModelError> {
    let lo = times[k.saturating_sub(1)];
    let hi = times[(k + 1).min(times.len() - 1)];
    let mut warm = ChainState::default();
    model.partial_state_into(times[k], i.max(1), None, &mut warm)?;
    let mut st = ChainState::default();
    let m = try_brent_max(
        |t| {
            model
                .partial_state_into(t, i.max(1), Some(&warm), &mut st)
                .map(|()| st.speed[i])
        },
        lo,
        hi,
        Tolerance {
            max_iter: 300,
            ..Tolerance::absolute(time_tol)
        },
    )?;
    Ok((m.value, m.x, i))
}
