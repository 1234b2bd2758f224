//! Where a dragon fits on a path: [`start_for`] gives the head an arc length
//! with enough path behind it for every board (a chord is shorter than its
//! arc, so a curved path needs more arc than the sum of the spacings).

use super::formations::{positive, FormationError};
use super::Path;
use crate::units::Meter;
use std::f64::consts::FRAC_PI_2;

/// The default head start (arc length, m, at t = 0) on a formation `path`
/// for a dragon of handle `spacings` (m, head board first): a point with
/// enough path behind it for the whole dragon, its tail near the path's
/// start. On a path unbounded behind (the [`double_spiral`](super::double_spiral)) it is the
/// formation's first joint, s = 0 (the S-curve's entry), as in question 4.
///
/// Method: a chord is shorter than its arc, so each board needs more arc
/// than its spacing L. Where |κ| ≤ κ_max, a chord of arc σ ≤ π/κ_max is at
/// least (2/κ_max)·sin(κ_max·σ/2) long (Schur's comparison theorem), so the
/// first chord root behind a handle lies within σ ≤ (2/κ_max)·asin(κ_max·L/2)
/// ≤ (π/2)·L. Walking from the path's start to the head, board by board from
/// the tail, with κ_max the path's curvature bound over the next (π/2)·L of
/// arc, gives a start from which the chain solver finds every handle on the
/// path (exact for a circle; plus 1e-9 of relative margin).
///
/// Fails when a spacing is not finite and > 0, when the path curves too
/// tightly for a spacing (κ_max·L/2 ≥ 1: no chord of that length may exist),
/// or when the path is too short for the dragon.
pub fn start_for(path: &dyn Path, spacings: &[Meter]) -> Result<Meter, FormationError> {
    for &l in spacings {
        positive("spacing", l)?;
    }
    let (s_min, s_max) = path.s_range();
    if s_min == f64::NEG_INFINITY {
        return Ok(0.0_f64.min(s_max));
    }
    let mut s = s_min;
    for &l in spacings.iter().rev() {
        let reach = (s + FRAC_PI_2 * l).min(s_max);
        let kappa = path.curvature_bound(path.q_of_s(s), path.q_of_s(reach));
        let x = 0.5 * kappa * l;
        if x >= 1.0 {
            return Err(FormationError::TooCurved {
                spacing: l,
                radius: 1.0 / kappa,
                s,
            });
        }
        s += if x > 0.0 { 2.0 * x.asin() / kappa } else { l };
    }
    let start = s + (s - s_min) * 1e-9 + 1e-9;
    if start > s_max {
        return Err(FormationError::TooShort {
            needed: start - s_min,
            available: s_max - s_min,
        });
    }
    Ok(start)
}
