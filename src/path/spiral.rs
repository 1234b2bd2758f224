//! The Archimedean ("equidistant") spiral r = b·θ, b = p/(2π).
//!
//! Arc length from the centre has the closed form
//! S(θ) = (b/2)·(θ·√(1+θ²) + asinh θ); its inverse is found by Newton's
//! method on S, which is convex, from the asymptotic guess θ ≈ √(2S/b).
//! Curvature |κ|(θ) = (θ²+2) / (b·(θ²+1)^{3/2}) decreases with θ.

use super::{Path, PathSample};
use crate::units::{Meter, PerMeter, Radian};
use nalgebra::{Matrix2, Point2, Vector2};
use serde::{Deserialize, Serialize};

/// Which way the spiral is walked.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpiralDirection {
    /// Towards the centre, θ decreasing (clockwise when not mirrored). Native
    /// parameter q = −θ, arc length s = −S(θ) ≤ 0, s = 0 at the centre.
    Inward,
    /// Away from the centre, θ increasing. q = θ, s = S(θ) ≥ 0.
    Outward,
}

/// An Archimedean spiral of pitch `p` (m), optionally mirrored in the x axis
/// and then rotated about the centre.
#[derive(Clone, Debug, PartialEq)]
pub struct Spiral {
    b: f64,
    direction: SpiralDirection,
    /// Maps the canonical spiral b·θ·(cos θ, sin θ) to the plane.
    frame: Matrix2<f64>,
    rotation: Radian,
    mirrored: bool,
}

impl Spiral {
    /// A spiral of pitch `pitch` (m, > 0), walked in `direction`, mirrored in
    /// the x axis when `mirrored`, then rotated by `rotation` (rad) about the
    /// centre.
    pub fn new(pitch: Meter, direction: SpiralDirection, rotation: Radian, mirrored: bool) -> Self {
        let (s, c) = rotation.sin_cos();
        let rot = Matrix2::new(c, -s, s, c);
        let mirror = if mirrored {
            Matrix2::new(1.0, 0.0, 0.0, -1.0)
        } else {
            Matrix2::identity()
        };
        Self {
            b: pitch / (2.0 * std::f64::consts::PI),
            direction,
            frame: rot * mirror,
            rotation,
            mirrored,
        }
    }

    /// The contest's coil-in spiral: pitch `pitch`, inward, clockwise.
    pub fn coil_in(pitch: Meter) -> Self {
        Self::new(pitch, SpiralDirection::Inward, 0.0, false)
    }

    /// The centrally symmetric copy (rotated by π), walked the other way.
    pub fn central_reflection_reversed(&self) -> Self {
        let direction = match self.direction {
            SpiralDirection::Inward => SpiralDirection::Outward,
            SpiralDirection::Outward => SpiralDirection::Inward,
        };
        Self::new(
            self.pitch(),
            direction,
            self.rotation + std::f64::consts::PI,
            self.mirrored,
        )
    }

    /// Spiral constant b = p/(2π) (m/rad).
    pub fn b(&self) -> f64 {
        self.b
    }
    /// Pitch p (m): distance between successive turns.
    pub fn pitch(&self) -> Meter {
        self.b * 2.0 * std::f64::consts::PI
    }
    /// Direction of travel.
    pub fn direction(&self) -> SpiralDirection {
        self.direction
    }
    /// Rotation about the centre (rad).
    pub fn rotation(&self) -> Radian {
        self.rotation
    }
    /// Whether the canonical spiral is mirrored in the x axis.
    pub fn mirrored(&self) -> bool {
        self.mirrored
    }

    /// θ (rad) of native parameter `q`.
    pub fn theta_of_q(&self, q: f64) -> Radian {
        match self.direction {
            SpiralDirection::Inward => -q,
            SpiralDirection::Outward => q,
        }
    }
    /// Native parameter of θ (rad).
    pub fn q_of_theta(&self, theta: Radian) -> f64 {
        self.theta_of_q(theta)
    }

    /// Arc length (m) from the centre to polar angle θ ≥ 0, in closed form.
    ///
    /// For θ ≥ 1, asinh θ is evaluated as ln(θ + √(1+θ²)), which reuses the
    /// square root and loses nothing to cancellation there (`f64::asinh`
    /// goes through `hypot` and `ln_1p`, three times dearer).
    pub fn arc_length_from_centre(&self, theta: Radian) -> Meter {
        let root = (1.0 + theta * theta).sqrt();
        let asinh = if theta >= 1.0 {
            (theta + root).ln()
        } else {
            theta.asinh()
        };
        0.5 * self.b * (theta * root + asinh)
    }

    /// Polar angle θ ≥ 0 at arc length `len` ≥ 0 (m) from the centre:
    /// the closed-form arc length inverted by Newton's method (converged to
    /// 1e-15 relative; at most 60 steps).
    pub fn theta_at_arc_length(&self, len: Meter) -> Radian {
        if len <= 0.0 {
            return 0.0;
        }
        let u = len / self.b;
        // S/b ≈ θ²/2 + ln(2θ)/2 + 1/4 for large θ; S/b ≈ θ for small θ.
        let mut theta = if u > 1.0 { (2.0 * u).sqrt() } else { u };
        for _ in 0..60 {
            let f = self.arc_length_from_centre(theta) / self.b - u;
            let df = (1.0 + theta * theta).sqrt();
            let next = (theta - f / df).max(0.0);
            if (next - theta).abs() <= 1e-15 * next.max(1e-300) {
                return next;
            }
            theta = next;
        }
        theta
    }

    /// The point at polar angle θ (m).
    pub fn point_at_theta(&self, theta: Radian) -> Point2<f64> {
        let (s, c) = theta.sin_cos();
        Point2::from(self.frame * Vector2::new(c, s) * (self.b * theta))
    }

    /// θ of the spiral point that is within `tol` (m) of `p`, if any.
    pub fn theta_of_point(&self, p: Point2<f64>, tol: Meter) -> Option<Radian> {
        let local = self.frame.transpose() * p.coords;
        let r = local.norm();
        let phi = local.y.atan2(local.x);
        let two_pi = 2.0 * std::f64::consts::PI;
        let k = ((r / self.b - phi) / two_pi).round();
        let theta = (phi + two_pi * k).max(0.0);
        ((self.point_at_theta(theta) - p).norm() <= tol).then_some(theta)
    }

    /// |κ| (1/m) at polar angle θ ≥ 0.
    pub fn curvature_at_theta(&self, theta: Radian) -> PerMeter {
        let t2 = theta * theta;
        (t2 + 2.0) / (self.b * (t2 + 1.0) * (t2 + 1.0).sqrt())
    }
}

impl Path for Spiral {
    fn q_range(&self) -> (f64, f64) {
        match self.direction {
            SpiralDirection::Inward => (f64::NEG_INFINITY, 0.0),
            SpiralDirection::Outward => (0.0, f64::INFINITY),
        }
    }

    fn s_of_q(&self, q: f64) -> Meter {
        let len = self.arc_length_from_centre(self.theta_of_q(q));
        match self.direction {
            SpiralDirection::Inward => -len,
            SpiralDirection::Outward => len,
        }
    }

    fn q_of_s(&self, s: Meter) -> f64 {
        match self.direction {
            SpiralDirection::Inward => -self.theta_at_arc_length(-s),
            SpiralDirection::Outward => self.theta_at_arc_length(s),
        }
    }

    fn sample(&self, q: f64) -> PathSample {
        let theta = self.theta_of_q(q);
        let (s, c) = theta.sin_cos();
        let b = self.b;
        let p = Vector2::new(b * theta * c, b * theta * s);
        let dp = Vector2::new(b * (c - theta * s), b * (s + theta * c));
        let ddp = Vector2::new(b * (-2.0 * s - theta * c), b * (2.0 * c - theta * s));
        let sign = match self.direction {
            SpiralDirection::Inward => -1.0,
            SpiralDirection::Outward => 1.0,
        };
        PathSample {
            point: Point2::from(self.frame * p),
            dp: self.frame * dp * sign,
            ddp: self.frame * ddp,
        }
    }

    /// |dP/dq| = b·√(1+θ²) in closed form (the frame is a rotation, or a
    /// mirror then a rotation, so it keeps lengths): equal to the norm of
    /// [`Path::sample`]'s `dp` to a few ulps, at a square root's cost.
    fn speed(&self, q: f64) -> f64 {
        let theta = self.theta_of_q(q);
        self.b * (1.0 + theta * theta).sqrt()
    }

    fn analytic_on(&self, _q_lo: f64, _q_hi: f64) -> bool {
        true
    }

    fn curvature_bound(&self, q_lo: f64, q_hi: f64) -> PerMeter {
        let (a, b) = (self.theta_of_q(q_lo), self.theta_of_q(q_hi));
        self.curvature_at_theta(a.min(b).max(0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_contest_start_point_is_at_eight_point_eight_metres() {
        let sp = Spiral::coil_in(0.55);
        let p = sp.point_at_theta(32.0 * std::f64::consts::PI);
        assert!((p.x - 8.8).abs() < 1e-12 && p.y.abs() < 1e-12);
    }

    #[test]
    fn arc_length_inverse_round_trips() {
        let sp = Spiral::coil_in(0.55);
        for &th in &[1e-6, 0.1, 1.0, 10.0, 100.53, 1000.0] {
            let s = sp.arc_length_from_centre(th);
            assert!((sp.theta_at_arc_length(s) - th).abs() < 1e-12 * th.max(1.0));
        }
    }

    #[test]
    fn closed_form_arc_length_matches_quadrature() {
        let sp = Spiral::coil_in(0.55);
        // Simpson on |dP/dθ| = b·√(1+θ²) over [0, 32π].
        let n = 20_000;
        let h = 32.0 * std::f64::consts::PI / n as f64;
        let f = |t: f64| sp.b() * (1.0 + t * t).sqrt();
        let mut sum = f(0.0) + f(n as f64 * h);
        for k in 1..n {
            sum += f(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        let quad = sum * h / 3.0;
        assert!((quad - sp.arc_length_from_centre(32.0 * std::f64::consts::PI)).abs() < 1e-9);
    }

    #[test]
    fn inward_travel_is_clockwise_and_unit_tangent_matches_arc_length() {
        let sp = Spiral::coil_in(0.55);
        let q = -20.0;
        let smp = sp.sample(q);
        let h = 1e-6;
        let ds = (sp.s_of_q(q + h) - sp.s_of_q(q - h)) / (2.0 * h);
        assert!((ds - smp.dp.norm()).abs() < 1e-6);
        // Clockwise: the cross product of position and velocity is negative.
        let cross = smp.point.x * smp.dp.y - smp.point.y * smp.dp.x;
        assert!(cross < 0.0);
        assert!((smp.curvature().abs() - sp.curvature_at_theta(20.0)).abs() < 1e-12);
    }

    #[test]
    fn closed_form_speed_equals_the_sampled_tangent_norm() {
        // Both directions, mirrored and rotated, from the centre to far out.
        for sp in [
            Spiral::coil_in(0.55),
            Spiral::new(1.7, SpiralDirection::Outward, 0.3, true),
        ] {
            for &th in &[0.0, 1e-3, 0.7, 10.0, 32.0 * std::f64::consts::PI, 1e4] {
                let q = sp.q_of_theta(th);
                let sampled = sp.sample(q).dp.norm();
                // A few ulps: the two differ only in rounding.
                assert!((sp.speed(q) - sampled).abs() <= 4.0 * f64::EPSILON * sampled);
            }
        }
    }

    #[test]
    fn the_central_reflection_is_the_point_reflection() {
        let sp = Spiral::coil_in(1.7);
        let out = sp.central_reflection_reversed();
        let p = sp.point_at_theta(7.0);
        let o = out.point_at_theta(7.0);
        assert!((p.coords + o.coords).norm() < 1e-12);
    }
}
