//! Nearest path points for handles that are already close to a known path
//! point: one Newton step on F(q) = |P(q) − x|² from a sample taken near the
//! answer, which is what every step of the engine needs (a handle is never
//! more than a prediction error, about 1e-6 m, from the point it was aimed
//! at). Newton converges quadratically, so from δ away one step leaves an
//! error of order κ·δ² (below 1e-12 m for δ < 1e-6 m). A step longer than
//! [`NEWTON_REACH`] falls back to the path's full search.

use crate::path::{Path, PathSample};
use crate::units::Meter;
use nalgebra::Point2;

/// Each handle's path parameter and the path sample there.
#[derive(Clone, Debug, Default)]
pub(crate) struct OnPath {
    /// Native path parameter of each handle.
    pub q: Vec<f64>,
    /// Path sample at each `q`.
    pub at: Vec<PathSample>,
}

impl OnPath {
    /// The samples of `path` at the parameters `q`.
    pub fn from_q(path: &dyn Path, q: &[f64]) -> Self {
        Self {
            q: q.to_vec(),
            at: q.iter().map(|&q| path.sample(q)).collect(),
        }
    }
}

/// Longest Newton step (m of arc) trusted without the full search.
const NEWTON_REACH: Meter = 1e-5;

/// Native parameter and sample of the path point nearest `x`, starting from
/// `near`, the sample at `q0`. `None` when the full search fails.
pub(crate) fn project(path: &dyn Path, x: Point2<f64>, q0: f64, near: &PathSample) -> Option<(f64, PathSample)> {
    let (lo, hi) = path.q_range();
    let r = near.point - x;
    let speed2 = near.dp.norm_squared();
    let h = speed2 + r.dot(&near.ddp);
    if h > 0.0 {
        let dq = -r.dot(&near.dp) / h;
        if dq.abs() * speed2.sqrt() <= NEWTON_REACH {
            let q = (q0 + dq).clamp(lo, hi);
            return Some((q, path.sample(q)));
        }
    }
    let q = path.nearest_q(x, q0)?;
    Some((q, path.sample(q)))
}
