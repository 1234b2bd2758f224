//! Paths the handles walk along.
//!
//! A [`Path`] is a plane curve with a *native parameter* `q` (for a spiral,
//! ±θ; for lines and arcs, the arc length itself) that increases in the
//! direction of travel, and an arc-length coordinate `s` (m) that increases
//! the same way. The chain solver works in `q`, because a spiral point is
//! cheap from θ and costly from `s`; everything a user sees is in `s`.
//!
//! Symbols: θ polar angle (rad), b = p/(2π) spiral constant (m/rad), s arc
//! length (m), κ curvature (1/m).

mod bend;
mod composite;
mod fit;
mod formations;
mod scurve;
mod segment;
mod spiral;
mod spline;

pub use self::bend::Bend;
pub use self::composite::{CompositeError, CompositePath, JointTolerance, PathPiece};
pub use self::fit::start_for;
pub use self::formations::{circle, double_spiral, figure_eight, serpentine, FormationError};
pub use self::scurve::{SCurve, TurnaroundError, TurnaroundSpec, MAX_RADIUS_RATIO};
pub use self::segment::{Arc, Line};
pub use self::spiral::{Spiral, SpiralDirection};
pub use self::spline::{spline, SplineOptions};

use crate::units::{Meter, PerMeter};
use nalgebra::{Point2, Vector2};

/// Position and the first two derivatives with respect to the native
/// parameter `q`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathSample {
    /// Point on the path (m).
    pub point: Point2<f64>,
    /// dP/dq.
    pub dp: Vector2<f64>,
    /// d²P/dq².
    pub ddp: Vector2<f64>,
}

impl PathSample {
    /// Unit tangent in the direction of travel.
    pub fn tangent(&self) -> Vector2<f64> {
        self.dp / self.dp.norm()
    }

    /// Signed curvature (1/m), positive when the path turns left.
    pub fn curvature(&self) -> PerMeter {
        let n = self.dp.norm();
        (self.dp.x * self.ddp.y - self.dp.y * self.ddp.x) / (n * n * n)
    }
}

/// A plane curve parameterised by a native parameter `q` and by arc length
/// `s`, both increasing in the direction of travel.
pub trait Path: Send + Sync + std::fmt::Debug {
    /// Domain `[q_min, q_max]` of the native parameter (ends may be infinite).
    fn q_range(&self) -> (f64, f64);
    /// Arc length (m) at native parameter `q`; cheap.
    fn s_of_q(&self, q: f64) -> Meter;
    /// Native parameter at arc length `s` (m); may iterate. Clamped to the
    /// domain.
    fn q_of_s(&self, s: Meter) -> f64;
    /// Point and derivatives at `q`.
    fn sample(&self, q: f64) -> PathSample;
    /// |dP/dq| at `q`: the rate ds/dq (m per unit of `q`) that the head's
    /// RK4 integrates. The default takes the norm of a full
    /// [`Path::sample`]; a path with a closed form (the spiral's b·√(1+θ²))
    /// overrides it, without the sines and second derivatives.
    fn speed(&self, q: f64) -> f64 {
        self.sample(q).dp.norm()
    }
    /// An upper bound of |κ| (1/m) over the parameter interval `[q_lo, q_hi]`.
    fn curvature_bound(&self, q_lo: f64, q_hi: f64) -> PerMeter;
    /// Whether the path is one analytic piece on `[q_lo, q_hi]` (no joint
    /// where a derivative jumps), so that a Taylor expansion of
    /// [`Path::sample`] across the interval converges (default: `false`,
    /// which is always safe; it only costs the chain solver a sample).
    fn analytic_on(&self, _q_lo: f64, _q_hi: f64) -> bool {
        false
    }

    /// Domain in arc length (m).
    fn s_range(&self) -> (Meter, Meter) {
        let (a, b) = self.q_range();
        (self.s_of_q(a), self.s_of_q(b))
    }
    /// Point at arc length `s` (m).
    fn point(&self, s: Meter) -> Point2<f64> {
        self.sample(self.q_of_s(s)).point
    }
    /// Unit tangent at arc length `s` (m), in the direction of travel.
    fn tangent(&self, s: Meter) -> Vector2<f64> {
        self.sample(self.q_of_s(s)).tangent()
    }
    /// Signed curvature (1/m) at arc length `s` (m).
    fn curvature(&self, s: Meter) -> PerMeter {
        self.sample(self.q_of_s(s)).curvature()
    }
    /// Native parameter of the path point nearest to `p`, searched by Newton's
    /// method on the squared distance from the hint `q_hint`. Converged when
    /// a step moves the point by at most 1e-13·(1 + |P|) m (measured along
    /// the path, so that composite paths, whose pieces round off in their
    /// own parameters, converge too). Returns `None` when the search does
    /// not converge in 50 steps.
    fn nearest_q(&self, p: Point2<f64>, q_hint: f64) -> Option<f64> {
        let (lo, hi) = self.q_range();
        let mut q = q_hint.clamp(lo, hi);
        for _ in 0..50 {
            let smp = self.sample(q);
            let r = smp.point - p;
            let g = r.dot(&smp.dp);
            let speed2 = smp.dp.norm_squared();
            let h = speed2 + r.dot(&smp.ddp);
            let step = if h > 0.0 { g / h } else { g / speed2 };
            let next = (q - step).clamp(lo, hi);
            if !next.is_finite() {
                return None;
            }
            if (next - q).abs() * speed2.sqrt() <= 1e-13 * (1.0 + smp.point.coords.norm()) {
                return Some(next);
            }
            q = next;
        }
        None
    }
    /// Distance (m) from `p` to the path, searched near `q_hint`.
    fn distance_to(&self, p: Point2<f64>, q_hint: f64) -> Option<Meter> {
        self.nearest_q(p, q_hint).map(|q| (self.sample(q).point - p).norm())
    }
}
