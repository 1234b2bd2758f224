//! The analytic carriers' forces averaged exactly the way the engine reads
//! its own (`src/engine/loads.rs`), so that `compare` sets like against
//! like: on the engine's step grid (between consecutive samples, the fewest
//! equal steps of at most 1/`step_hz`, the first step of the run left out
//! as the engine leaves it out), the force at each step's midpoint τ, taken
//! in the frame of the board carrying each handle (board i − 1 for handle
//! i ≥ 1, board 0 for the head's front handle), weighted by the triangle
//! 1 − |τ − t|/h over the steps within h of the sample t, and turned back
//! with that board at t. Where τ stands on a curvature jump the side after
//! it is used. The steps are shared by every sample whose window holds
//! them, so the cost is one chain solve per engine step, not per step and
//! sample.

use super::loads::loads_at;
use super::{AnalyticModel, ModelError};
use crate::chain::{CarrierLoads, ChainState, CurvatureSide};
use crate::units::Second;
use nalgebra::{Rotation2, Vector2};
use rayon::prelude::*;

/// The direction (rad) of the board carrying each handle.
fn carrying_angles(st: &ChainState) -> Vec<f64> {
    (0..st.position.len())
        .map(|i| {
            let k = i.saturating_sub(1);
            let d = st.position[k] - st.position[k + 1];
            d.y.atan2(d.x)
        })
        .collect()
}

/// The midpoints (s) of the engine's steps over `sample_times` (ascending)
/// at `step_hz`, without the run's first step.
fn step_midpoints(sample_times: &[Second], step_hz: f64) -> Vec<Second> {
    let mut mids = Vec::new();
    for pair in sample_times.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let n = ((b - a) * step_hz - 1e-9).ceil().max(0.0) as usize;
        let dt = (b - a) / n.max(1) as f64;
        mids.extend((0..n).map(|j| a + (j as f64 + 0.5) * dt));
    }
    if !mids.is_empty() {
        mids.remove(0);
    }
    mids
}

/// Per sample, the weighted sum of the forces in the carrying boards'
/// frames (handle-major within a sample) and the sum of the weights, over
/// the step midpoints `mids`.
fn accumulate(
    model: &AnalyticModel<'_>,
    mids: &[Second],
    sample_times: &[Second],
    h: Second,
    handles: usize,
) -> Result<(Vec<Vector2<f64>>, Vec<f64>), ModelError> {
    let mut acc = vec![Vector2::zeros(); sample_times.len() * handles];
    let mut weights = vec![0.0; sample_times.len()];
    // The chain at the previous step warm-starts the next; the two buffers
    // swap rather than copy.
    let mut st = ChainState::default();
    let mut prev = ChainState::default();
    for (k, &tau) in mids.iter().enumerate() {
        model.state_into(tau, (k > 0).then_some(&prev), &mut st)?;
        let loads = loads_at(model, &st);
        if let Some(l) = loads.last() {
            let angles = carrying_angles(&st);
            let local: Vec<Vector2<f64>> = l
                .force
                .iter()
                .zip(&angles)
                .map(|(f, &a)| Rotation2::new(-a) * f)
                .collect();
            let first = sample_times.partition_point(|&t| t <= tau - h);
            for (j, &t) in sample_times.iter().enumerate().skip(first) {
                if t >= tau + h {
                    break;
                }
                let w = 1.0 - (tau - t).abs() / h;
                for (a, f) in acc[j * handles..(j + 1) * handles].iter_mut().zip(&local) {
                    *a += f * w;
                }
                weights[j] += w;
            }
        }
        std::mem::swap(&mut st, &mut prev);
    }
    Ok((acc, weights))
}

/// The analytic forces at every time of `sample_times` (s, ascending) as
/// the engine at `step_hz` (Hz) reports its own through a window of
/// half-width `half_width` (s); a sample without any step in its window
/// has no record, as in the engine.
pub fn load_window_series(
    model: &AnalyticModel<'_>,
    sample_times: &[Second],
    half_width: Second,
    step_hz: f64,
) -> Result<Vec<CarrierLoads>, ModelError> {
    let handles = model.dragon.handle_count();
    let mids = step_midpoints(sample_times, step_hz);
    if half_width <= 0.0 || mids.is_empty() {
        return Ok(Vec::new());
    }
    let pieces = (4 * rayon::current_num_threads()).max(1);
    let chunk = mids.len().div_ceil(pieces);
    let parts: Vec<_> = mids
        .par_chunks(chunk)
        .map(|c| accumulate(model, c, sample_times, half_width, handles))
        .collect::<Result<_, _>>()?;
    let mut acc = vec![Vector2::zeros(); sample_times.len() * handles];
    let mut weights = vec![0.0; sample_times.len()];
    for (a, w) in parts {
        acc.iter_mut().zip(a).for_each(|(x, y)| *x += y);
        weights.iter_mut().zip(w).for_each(|(x, y)| *x += y);
    }
    sample_times
        .par_iter()
        .enumerate()
        .filter(|&(j, _)| weights[j] > 0.0)
        .map(|(j, &t)| {
            let angles = carrying_angles(&model.state(t)?);
            let force = acc[j * handles..(j + 1) * handles]
                .iter()
                .zip(angles)
                .map(|(a, angle)| Rotation2::new(angle) * (a / weights[j]))
                .collect();
            Ok(CarrierLoads {
                t,
                side: CurvatureSide::At,
                force,
            })
        })
        .collect()
}
