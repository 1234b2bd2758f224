//! The two paths of the contest, each walked by a parameter w that grows
//! along the direction of travel (θ on spiral pieces, arc length on
//! circular arcs), with its arc length s(w) in closed form.
//!
//! - [`CoilIn`]: the coil-in spiral alone (questions 1–3), w = −θ.
//! - [`Turnaround`]: coil-in spiral, the two arcs of the S-curve, coil-out
//!   spiral (questions 4 and 5), w = 0 and s = 0 where the S-curve starts.

use super::scurve::SCurve;
use super::spiral::Spiral;
use nalgebra::{Point2, Vector2};

/// A path walked by a monotone parameter w.
pub trait RefPath {
    /// The point at w.
    fn point(&self, w: f64) -> Point2<f64>;
    /// Unit direction of travel at w.
    fn direction(&self, w: f64) -> Vector2<f64>;
    /// Arc length coordinate at w (m), increasing along travel.
    fn arc(&self, w: f64) -> f64;
    /// The w at arc length coordinate `s`.
    fn w_of_arc(&self, s: f64) -> f64;
    /// Step of the chain's march in w: small against the curve's radius of
    /// curvature, so that the chord cannot reach its length and fall back
    /// within one step.
    fn march_step(&self, w: f64) -> f64;
    /// A σ ≥ 0 for which the arc from w − σ to w is at most `len` (m): the
    /// chord over it is shorter than `len`, so the first point at chord
    /// `len` behind w lies at σ or beyond. This default is exact.
    fn chord_start(&self, w: f64, len: f64) -> f64 {
        (w - self.w_of_arc(self.arc(w) - len)).max(0.0)
    }
}

/// The spiral's chord start behind polar angle θ: with Δ_max =
/// len / (b√(1+θ²)) (the arc over [θ, θ+Δ_max] is at least len, as |dP/dθ|
/// grows with θ), Δ = len / (b√(1+(θ+Δ_max)²)) has an arc of at most len.
fn spiral_chord_start(sp: &Spiral, theta: f64, len: f64) -> f64 {
    let d_max = len / sp.speed(theta);
    len / sp.speed(theta + d_max)
}

/// The coil-in spiral, w = −θ.
#[derive(Clone, Copy, Debug)]
pub struct CoilIn {
    pub spiral: Spiral,
}

impl CoilIn {
    pub fn with_pitch(pitch: f64) -> Self {
        Self {
            spiral: Spiral::with_pitch(pitch),
        }
    }
    /// The w of polar angle θ.
    pub fn w_of_theta(&self, theta: f64) -> f64 {
        -theta
    }
}

impl RefPath for CoilIn {
    fn point(&self, w: f64) -> Point2<f64> {
        self.spiral.point(-w)
    }
    fn direction(&self, w: f64) -> Vector2<f64> {
        -self.spiral.unit_tangent(-w)
    }
    fn arc(&self, w: f64) -> f64 {
        -self.spiral.arc(-w)
    }
    fn w_of_arc(&self, s: f64) -> f64 {
        -self.spiral.theta_of_arc(-s)
    }
    fn march_step(&self, _w: f64) -> f64 {
        2e-3
    }
    fn chord_start(&self, w: f64, len: f64) -> f64 {
        spiral_chord_start(&self.spiral, -w, len)
    }
}

/// Coil-in spiral (w < 0: θ = θ_e − w), arc 1 (w ∈ [0, L1], arc length),
/// arc 2 (w ∈ [L1, L1 + L2]) and the coil-out spiral, the coil-in turned
/// half a turn (w = L1 + L2 + θ − θ_e, point −P(θ)).
#[derive(Clone, Copy, Debug)]
pub struct Turnaround {
    pub s_curve: SCurve,
}

impl Turnaround {
    fn spiral(&self) -> &Spiral {
        &self.s_curve.spiral
    }
    fn lengths(&self) -> (f64, f64) {
        let [a, b] = self.s_curve.arc_lengths();
        (a, b)
    }
}

impl RefPath for Turnaround {
    fn point(&self, w: f64) -> Point2<f64> {
        let (l1, l2) = self.lengths();
        let th_e = self.s_curve.entry_theta;
        if w < 0.0 {
            self.spiral().point(th_e - w)
        } else if w <= l1 + l2 {
            self.s_curve.point(w)
        } else {
            Point2::from(-self.spiral().point(th_e + w - l1 - l2).coords)
        }
    }
    fn direction(&self, w: f64) -> Vector2<f64> {
        let (l1, l2) = self.lengths();
        let th_e = self.s_curve.entry_theta;
        if w < 0.0 {
            -self.spiral().unit_tangent(th_e - w)
        } else if w <= l1 + l2 {
            self.s_curve.direction(w)
        } else {
            -self.spiral().unit_tangent(th_e + w - l1 - l2)
        }
    }
    fn arc(&self, w: f64) -> f64 {
        let (l1, l2) = self.lengths();
        let th_e = self.s_curve.entry_theta;
        let se = self.spiral().arc(th_e);
        if w < 0.0 {
            se - self.spiral().arc(th_e - w)
        } else if w <= l1 + l2 {
            w
        } else {
            l1 + l2 + self.spiral().arc(th_e + w - l1 - l2) - se
        }
    }
    fn w_of_arc(&self, s: f64) -> f64 {
        let (l1, l2) = self.lengths();
        let th_e = self.s_curve.entry_theta;
        let se = self.spiral().arc(th_e);
        if s < 0.0 {
            th_e - self.spiral().theta_of_arc(se - s)
        } else if s <= l1 + l2 {
            s
        } else {
            l1 + l2 + self.spiral().theta_of_arc(se + s - l1 - l2) - th_e
        }
    }
    fn march_step(&self, _w: f64) -> f64 {
        2e-3
    }
    fn chord_start(&self, w: f64, len: f64) -> f64 {
        if w <= 0.0 {
            spiral_chord_start(self.spiral(), self.s_curve.entry_theta - w, len)
        } else {
            (w - self.w_of_arc(self.arc(w) - len)).max(0.0)
        }
    }
}
