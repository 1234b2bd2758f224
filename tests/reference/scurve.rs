//! The question-4 S-curve, by its own tangency construction.
//!
//! The head meets the turnaround circle (radius R) on the coil-in spiral at
//! θ_e = R / b, the point P_e = P(θ_e), travelling along d = −P'(θ_e)/|P'(θ_e)|
//! (θ decreasing). The coil-out spiral is Q(θ) = −P(θ) walked with θ
//! increasing, so it leaves the circle at P_x = −P_e travelling along
//! −P'(θ_e)/|P'(θ_e)| = d: entry and exit directions are equal.
//!
//! Let n = (d_y, −d_x), the right-hand normal of d. Arc 1 (radius R1) is
//! tangent to the coil-in at P_e, so its centre is C1 = P_e ± R1·n; arc 2
//! (radius R2) is tangent to the coil-out at P_x, C2 = P_x ∓ R2·n (the arcs
//! of an S turn opposite ways). Tangent to each other, externally:
//! |C1 − C2| = R1 + R2. With D = P_e − P_x, the upper signs give
//! |D + (R1+R2)n|² = (R1+R2)², i.e. R1 + R2 = −|D|² / (2 D·n), and the
//! lower ones R1 + R2 = +|D|² / (2 D·n); exactly one is positive. Here
//! D·n < 0 (n points into the circle), so arc 1 turns right (clockwise,
//! centre C1 = P_e + R1·n) and arc 2 left. With R1 = k·R2:
//! R2 = (R1 + R2)/(k + 1). The arcs touch at T = C1 + R1·(C2 − C1)/|C2 − C1|.

use super::spiral::Spiral;
use nalgebra::{Point2, Vector2};
use std::f64::consts::PI;

/// The two arcs; w is arc length from P_e along arc 1, then arc 2.
#[derive(Clone, Copy, Debug)]
pub struct SCurve {
    pub spiral: Spiral,
    pub entry_theta: f64,
    pub entry: Point2<f64>,
    pub exit: Point2<f64>,
    pub radii: [f64; 2],
    pub centres: [Point2<f64>; 2],
    pub tangent_point: Point2<f64>,
    /// Start angles (rad) of arc 1 about C1 and arc 2 about C2.
    start_angles: [f64; 2],
    /// Angles swept (rad, positive): arc 1 clockwise, arc 2 anticlockwise.
    pub sweeps: [f64; 2],
}

fn angle(v: Vector2<f64>) -> f64 {
    v.y.atan2(v.x)
}

impl SCurve {
    /// The S-curve for coil-in `pitch` (m), circle radius `radius` (m) and
    /// radius ratio `ratio` = R1 / R2.
    pub fn construct(pitch: f64, radius: f64, ratio: f64) -> Self {
        let spiral = Spiral::with_pitch(pitch);
        let th_e = radius / spiral.b;
        let entry = spiral.point(th_e);
        let exit = Point2::from(-entry.coords);
        let d = -spiral.unit_tangent(th_e);
        let n = Vector2::new(d.y, -d.x);
        let big_d = entry - exit;
        let dn = big_d.dot(&n);
        assert!(dn < 0.0, "the right-hand normal must point into the circle");
        let sum = -big_d.norm_squared() / (2.0 * dn);
        let r2 = sum / (ratio + 1.0);
        let r1 = ratio * r2;
        let c1 = entry + r1 * n;
        let c2 = exit - r2 * n;
        let t = c1 + r1 * (c2 - c1).normalize();
        let a1 = [angle(entry - c1), angle(t - c1)];
        let a2 = [angle(t - c2), angle(exit - c2)];
        Self {
            spiral,
            entry_theta: th_e,
            entry,
            exit,
            radii: [r1, r2],
            centres: [c1, c2],
            tangent_point: t,
            start_angles: [a1[0], a2[0]],
            sweeps: [
                (a1[0] - a1[1]).rem_euclid(2.0 * PI),
                (a2[1] - a2[0]).rem_euclid(2.0 * PI),
            ],
        }
    }

    /// Lengths of arc 1 and arc 2 (m).
    pub fn arc_lengths(&self) -> [f64; 2] {
        [self.radii[0] * self.sweeps[0], self.radii[1] * self.sweeps[1]]
    }

    /// Total length (m).
    pub fn length(&self) -> f64 {
        let [a, b] = self.arc_lengths();
        a + b
    }

    /// Which arc and the angle about its centre at arc length w.
    fn at(&self, w: f64) -> (usize, f64) {
        let l1 = self.arc_lengths()[0];
        if w <= l1 {
            (0, self.start_angles[0] - w / self.radii[0])
        } else {
            (1, self.start_angles[1] + (w - l1) / self.radii[1])
        }
    }

    /// The point at arc length w ∈ [0, length].
    pub fn point(&self, w: f64) -> Point2<f64> {
        let (j, a) = self.at(w);
        self.centres[j] + self.radii[j] * Vector2::new(a.cos(), a.sin())
    }

    /// Unit direction of travel at arc length w.
    pub fn direction(&self, w: f64) -> Vector2<f64> {
        let (j, a) = self.at(w);
        if j == 0 {
            Vector2::new(a.sin(), -a.cos())
        } else {
            Vector2::new(-a.sin(), a.cos())
        }
    }
}
