//! [`Bend`]: a circular arc given by its start, start tangent, signed
//! curvature and length, accurate as the curvature goes to zero (a biarc
//! half through nearly collinear points), beside [`Line`](super::Line) and
//! [`Arc`](super::Arc).

use super::{Path, PathSample};
use crate::units::{Meter, PerMeter, Radian};
use nalgebra::{Point2, Vector2};
use std::f64::consts::PI;

/// A circular arc given by its start point A, unit start tangent T, signed
/// curvature κ (1/m, > 0 turning left; 0 for a straight line) and length ℓ
/// (m): P(s) = A + T·sin(κs)/κ + N·(1 − cos κs)/κ, N the left normal of T,
/// q = s ∈ [0, ℓ]. Unlike [`Arc`](super::Arc), it stays accurate as κ → 0, which a
/// biarc half through nearly collinear points needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bend {
    start: Point2<f64>,
    tangent: Vector2<f64>,
    curvature: PerMeter,
    length: Meter,
}

impl Bend {
    /// The bend from `start` with unit tangent `tangent` (normalised here),
    /// signed curvature `curvature` (1/m) and `length` (m, > 0); `None` for
    /// a zero tangent, a non-positive length or a non-finite value.
    pub fn new(start: Point2<f64>, tangent: Vector2<f64>, curvature: PerMeter, length: Meter) -> Option<Self> {
        let n = tangent.norm();
        let ok = n > 0.0
            && n.is_finite()
            && curvature.is_finite()
            && length > 0.0
            && length.is_finite()
            && start.coords.iter().all(|c| c.is_finite());
        ok.then(|| Self {
            start,
            tangent: tangent / n,
            curvature,
            length,
        })
    }

    /// The bend from `a` with unit tangent `t` that ends at `b`: half turning
    /// angle φ = ∠(T, b − a), κ = 2·sin φ / |b − a|, ℓ = |b − a|·φ / sin φ.
    /// `Ok(None)` when `b = a`; `None` (outer) when `b` lies straight behind `a`.
    pub(super) fn through(a: Point2<f64>, t: Vector2<f64>, b: Point2<f64>) -> Option<Option<Self>> {
        let c = b - a;
        let chord = c.norm();
        if chord == 0.0 {
            return Some(None);
        }
        let phi = (t.x * c.y - t.y * c.x).atan2(t.dot(&c));
        if phi.abs() >= PI - 1e-12 {
            return None;
        }
        let sinc = if phi.abs() < 1e-8 {
            1.0 - phi * phi / 6.0
        } else {
            phi.sin() / phi
        };
        Some(Self::new(a, t, 2.0 * phi.sin() / chord, chord / sinc))
    }

    /// Start point (m).
    pub fn start(&self) -> Point2<f64> {
        self.start
    }
    /// Unit tangent at the start.
    pub fn start_tangent(&self) -> Vector2<f64> {
        self.tangent
    }
    /// Signed curvature (1/m), positive turning left.
    pub fn signed_curvature(&self) -> PerMeter {
        self.curvature
    }
    /// Length (m).
    pub fn length(&self) -> Meter {
        self.length
    }
    /// Signed turning angle κ·ℓ (rad).
    pub fn sweep(&self) -> Radian {
        self.curvature * self.length
    }
}

impl Path for Bend {
    fn q_range(&self) -> (f64, f64) {
        (0.0, self.length)
    }
    fn s_of_q(&self, q: f64) -> Meter {
        q
    }
    fn q_of_s(&self, s: Meter) -> f64 {
        s.clamp(0.0, self.length)
    }
    fn sample(&self, q: f64) -> PathSample {
        let k = self.curvature;
        let t = self.tangent;
        let n = Vector2::new(-t.y, t.x);
        let (sin, cos) = (k * q).sin_cos();
        // sin(κq)/κ and (1 − cos κq)/κ = 2·sin²(κq/2)/κ, both without cancellation.
        let (along, across) = if k == 0.0 {
            (q, 0.0)
        } else {
            let half = (0.5 * k * q).sin();
            (sin / k, 2.0 * half * half / k)
        };
        PathSample {
            point: self.start + t * along + n * across,
            dp: t * cos + n * sin,
            ddp: (n * cos - t * sin) * k,
        }
    }
    fn analytic_on(&self, _q_lo: f64, _q_hi: f64) -> bool {
        true
    }

    fn curvature_bound(&self, _q_lo: f64, _q_hi: f64) -> PerMeter {
        self.curvature.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bend_with_tiny_curvature_ends_where_it_was_aimed() {
        let a = Point2::new(1.0, 2.0);
        let t = Vector2::new(1.0, 0.0);
        for b in [
            Point2::new(11.0, 2.0 + 1e-12),
            Point2::new(11.0, 2.0 + 1e-6),
            Point2::new(3.0, 5.0),
        ] {
            let bend = Bend::through(a, t, b).unwrap().unwrap();
            assert!((bend.sample(bend.length()).point - b).norm() < 1e-13, "{b}");
        }
    }

    #[test]
    fn a_bend_matches_its_derivatives() {
        let bend = Bend::new(Point2::new(0.5, -1.0), Vector2::new(0.6, 0.8), -0.7, 5.0).unwrap();
        let h = 1e-5;
        let (m, p, mid) = (bend.sample(2.0 - h), bend.sample(2.0 + h), bend.sample(2.0));
        assert!(((p.point - m.point) / (2.0 * h) - mid.dp).norm() < 1e-9);
        assert!(((p.dp - m.dp) / (2.0 * h) - mid.ddp).norm() < 1e-9);
        assert!((mid.curvature() + 0.7).abs() < 1e-14);
    }
}
