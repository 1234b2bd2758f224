//! The Archimedean spiral r = b·θ, b = pitch / 2π, and its arc length
//! s(θ) = (b/2)(θ√(1+θ²) + asinh θ) from the centre, inverted by bisection.

use nalgebra::{Point2, Vector2};
use std::f64::consts::PI;

/// r = b·θ.
#[derive(Clone, Copy, Debug)]
pub struct Spiral {
    /// b = pitch / 2π (m/rad).
    pub b: f64,
}

impl Spiral {
    pub fn with_pitch(pitch: f64) -> Self {
        Self { b: pitch / (2.0 * PI) }
    }

    /// The point at polar angle θ.
    pub fn point(&self, theta: f64) -> Point2<f64> {
        Point2::new(self.b * theta * theta.cos(), self.b * theta * theta.sin())
    }

    /// Unit vector along dP/dθ (outward along the spiral).
    pub fn unit_tangent(&self, theta: f64) -> Vector2<f64> {
        let (s, c) = theta.sin_cos();
        Vector2::new(c - theta * s, s + theta * c) / (1.0 + theta * theta).sqrt()
    }

    /// |dP/dθ| = b√(1+θ²) (m/rad).
    pub fn speed(&self, theta: f64) -> f64 {
        self.b * (1.0 + theta * theta).sqrt()
    }

    /// Arc length from the centre to θ ≥ 0 (m), closed form.
    pub fn arc(&self, theta: f64) -> f64 {
        0.5 * self.b * (theta * (1.0 + theta * theta).sqrt() + theta.asinh())
    }

    /// θ at arc length `s` ≥ 0 from the centre, by bisection (the arc length
    /// is increasing in θ; s(θ) ≥ bθ²/2, so θ ≤ √(2s/b) + 1 brackets it).
    pub fn theta_of_arc(&self, s: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, (2.0 * s / self.b).sqrt() + 1.0);
        assert!(self.arc(hi) >= s);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if self.arc(mid) < s {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}
