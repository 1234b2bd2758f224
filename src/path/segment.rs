//! Straight lines and circular arcs: the pieces a turnaround is built from.
//!
//! Both are parameterised by their own arc length, q = s ∈ [0, length], so
//! |dP/dq| = 1 everywhere and the inverse arc length is exact.
//!
//! Symbols: c centre, r radius, φ₀ start angle, Δφ signed sweep (positive
//! counter-clockwise), φ(s) = φ₀ + sign(Δφ)·s/r.

use super::{Path, PathSample};
use crate::units::{Meter, PerMeter, Radian};
use nalgebra::{Point2, Vector2};

/// A straight segment from `start` along the unit vector `direction`,
/// `length` metres long. q = s ∈ [0, length].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    start: Point2<f64>,
    direction: Vector2<f64>,
    length: Meter,
}

impl Line {
    /// The segment from `start` to `end` (m); `None` if they coincide or a
    /// coordinate is not finite.
    pub fn new(start: Point2<f64>, end: Point2<f64>) -> Option<Self> {
        let d = end - start;
        let length = d.norm();
        (length > 0.0 && length.is_finite()).then(|| Self {
            start,
            direction: d / length,
            length,
        })
    }

    /// The segment from `start` along `direction` (normalised here) for
    /// `length` m (> 0); `None` for a zero direction or a non-positive length.
    pub fn from_direction(start: Point2<f64>, direction: Vector2<f64>, length: Meter) -> Option<Self> {
        let n = direction.norm();
        (n > 0.0 && n.is_finite() && length > 0.0 && length.is_finite()).then(|| Self {
            start,
            direction: direction / n,
            length,
        })
    }

    /// Start point (m).
    pub fn start(&self) -> Point2<f64> {
        self.start
    }
    /// End point (m).
    pub fn end(&self) -> Point2<f64> {
        self.start + self.direction * self.length
    }
    /// Unit direction of travel.
    pub fn direction(&self) -> Vector2<f64> {
        self.direction
    }
    /// Length (m).
    pub fn length(&self) -> Meter {
        self.length
    }
}

impl Path for Line {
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
        PathSample {
            point: self.start + self.direction * q,
            dp: self.direction,
            ddp: Vector2::zeros(),
        }
    }
    fn analytic_on(&self, _q_lo: f64, _q_hi: f64) -> bool {
        true
    }

    fn curvature_bound(&self, _q_lo: f64, _q_hi: f64) -> PerMeter {
        0.0
    }
}

/// A circular arc: centre `c`, radius `r` (m), from polar angle φ₀ (rad)
/// through the signed sweep Δφ (rad, positive counter-clockwise).
/// q = s ∈ [0, r·|Δφ|].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    centre: Point2<f64>,
    radius: Meter,
    start_angle: Radian,
    sweep: Radian,
}

impl Arc {
    /// An arc of centre `centre`, radius `radius` (m, > 0), starting at polar
    /// angle `start_angle` and sweeping `sweep` (rad, ≠ 0; > 0 turns left).
    /// `None` if the radius or the sweep is zero, negative (radius) or not finite.
    pub fn new(centre: Point2<f64>, radius: Meter, start_angle: Radian, sweep: Radian) -> Option<Self> {
        let ok = radius > 0.0
            && radius.is_finite()
            && sweep != 0.0
            && sweep.is_finite()
            && start_angle.is_finite()
            && centre.coords.iter().all(|c| c.is_finite());
        ok.then_some(Self {
            centre,
            radius,
            start_angle,
            sweep,
        })
    }

    /// Centre (m).
    pub fn centre(&self) -> Point2<f64> {
        self.centre
    }
    /// Radius (m).
    pub fn radius(&self) -> Meter {
        self.radius
    }
    /// Polar angle of the start point about the centre (rad).
    pub fn start_angle(&self) -> Radian {
        self.start_angle
    }
    /// Signed sweep (rad): positive counter-clockwise (a left turn).
    pub fn sweep(&self) -> Radian {
        self.sweep
    }
    /// Length r·|Δφ| (m).
    pub fn length(&self) -> Meter {
        self.radius * self.sweep.abs()
    }
    /// Start point (m).
    pub fn start(&self) -> Point2<f64> {
        self.sample(0.0).point
    }
    /// End point (m).
    pub fn end(&self) -> Point2<f64> {
        self.sample(self.length()).point
    }
    /// Polar angle φ (rad) about the centre at arc length `s` (m).
    pub fn angle_at(&self, s: Meter) -> Radian {
        self.start_angle + self.sweep.signum() * s / self.radius
    }
}

impl Path for Arc {
    fn q_range(&self) -> (f64, f64) {
        (0.0, self.length())
    }
    fn s_of_q(&self, q: f64) -> Meter {
        q
    }
    fn q_of_s(&self, s: Meter) -> f64 {
        s.clamp(0.0, self.length())
    }
    fn sample(&self, q: f64) -> PathSample {
        let sign = self.sweep.signum();
        let (sin, cos) = self.angle_at(q).sin_cos();
        let radial = Vector2::new(cos, sin);
        PathSample {
            point: self.centre + radial * self.radius,
            dp: Vector2::new(-sin, cos) * sign,
            ddp: -radial / self.radius,
        }
    }
    fn analytic_on(&self, _q_lo: f64, _q_hi: f64) -> bool {
        true
    }

    fn curvature_bound(&self, _q_lo: f64, _q_hi: f64) -> PerMeter {
        1.0 / self.radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_arc_ends_where_expected_and_turns_left() {
        let a = Arc::new(Point2::new(1.0, 2.0), 2.0, 0.0, std::f64::consts::FRAC_PI_2).unwrap();
        assert!((a.end() - Point2::new(1.0, 4.0)).norm() < 1e-15);
        let smp = a.sample(0.3);
        assert!((smp.curvature() - 0.5).abs() < 1e-15);
        assert!((smp.dp.norm() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn a_clockwise_arc_has_negative_curvature_and_matching_derivatives() {
        let a = Arc::new(Point2::new(0.0, 0.0), 1.5, 1.0, -2.0).unwrap();
        let h = 1e-5;
        let (m, p) = (a.sample(1.0 - h), a.sample(1.0 + h));
        let mid = a.sample(1.0);
        assert!(((p.point - m.point) / (2.0 * h) - mid.dp).norm() < 1e-9);
        assert!(((p.dp - m.dp) / (2.0 * h) - mid.ddp).norm() < 1e-9);
        assert!((mid.curvature() + 1.0 / 1.5).abs() < 1e-14);
    }

    #[test]
    fn a_line_runs_at_unit_speed() {
        let l = Line::new(Point2::new(0.0, 0.0), Point2::new(3.0, 4.0)).unwrap();
        assert_eq!(l.length(), 5.0);
        assert!((l.point(2.5) - Point2::new(1.5, 2.0)).norm() < 1e-15);
        assert!(Line::new(Point2::origin(), Point2::origin()).is_none());
    }
}
