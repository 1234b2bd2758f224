//! The spline formation: a G1 curve through the user's points, made of
//! [`Bend`](super::Bend)s, with an optional straight lead-in.
//!
//! The spline is a biarc interpolant (Bolton 1975; Sabin 1977): through
//! points P₀ … P_{n−1} with unit tangents T_i from the Bessel rule (the
//! tangent at P_i of the parabola through P_{i−1}, P_i, P_{i+1} in chord-length
//! parameterisation; at the ends, of the parabola through the first or last
//! three points), each interval gets two arcs of equal control-leg length d,
//! d = |v|² / (v·t + √((v·t)² + 2(1 − T₀·T₁)|v|²)), v = P₁ − P₀,
//! t = T₀ + T₁, meeting at J = (P₀ + d·T₀ + P₁ − d·T₁)/2. The curve is G1
//! (curvature jumps at the points and at each J), with exact arc length and
//! curvature bound on every piece.

use super::formations::{count, non_negative, FormationError};
use super::Bend;
use super::{CompositePath, JointTolerance, Line, PathPiece};
use crate::units::Meter;
use nalgebra::{Point2, Vector2};

/// Options of [`spline`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SplineOptions {
    /// Whether the points form a loop: the curve returns to the first point
    /// with its starting tangent, and the tangents there use the Bessel rule
    /// across the closure (default: `false`). A last point equal to the
    /// first is dropped.
    pub closed: bool,
    /// Times a closed loop is walked (≥ 1; ignored for an open curve)
    /// (default: `1`).
    pub laps: u32,
    /// Length (m, ≥ 0) of a straight lead-in ending at the first point along
    /// the curve's starting tangent, so a dragon can trail behind it
    /// (default: `0.0`, none).
    pub lead_in: Meter,
}

impl Default for SplineOptions {
    fn default() -> Self {
        Self {
            closed: false,
            laps: 1,
            lead_in: 0.0,
        }
    }
}

/// A G1 curve through `points` (m) in order: a biarc per interval, with
/// Bessel tangents (see the module docs), optionally closed and walked
/// `opts.laps` times, after an optional straight lead-in. Two points give
/// a straight line.
pub fn spline(points: &[Point2<f64>], opts: SplineOptions) -> Result<CompositePath, FormationError> {
    let lead_in = non_negative("lead_in", opts.lead_in)?;
    let laps = if opts.closed { count("laps", opts.laps)? } else { 1 };
    for (index, p) in points.iter().enumerate() {
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Err(FormationError::NonFinitePoint { index, x: p.x, y: p.y });
        }
    }
    let mut pts = points.to_vec();
    if opts.closed && pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
    }
    let (kind, needed) = if opts.closed { ("closed", 3) } else { ("open", 2) };
    let n = pts.len();
    for i in 0..n.saturating_sub(1) {
        if pts[i] == pts[i + 1] {
            return Err(FormationError::RepeatedPoint {
                index: i,
                next: i + 1,
                x: pts[i].x,
                y: pts[i].y,
            });
        }
    }
    if opts.closed && n > 1 && pts[0] == pts[n - 1] {
        return Err(FormationError::RepeatedPoint {
            index: n - 1,
            next: 0,
            x: pts[0].x,
            y: pts[0].y,
        });
    }
    if n < needed {
        return Err(FormationError::TooFewPoints { kind, needed, count: n });
    }
    let tangents = bessel_tangents(&pts, opts.closed);
    let intervals = if opts.closed { n } else { n - 1 };
    let mut lap = Vec::with_capacity(2 * intervals);
    for i in 0..intervals {
        let j = (i + 1) % n;
        let [a, b] =
            biarc(pts[i], tangents[i], pts[j], tangents[j]).ok_or(FormationError::NoBiarc { index: i, next: j })?;
        lap.extend([a, b].into_iter().flatten());
    }
    let mut pieces = Vec::with_capacity(1 + lap.len() * laps as usize);
    if let Some(line) = Line::from_direction(pts[0] - tangents[0] * lead_in, tangents[0], lead_in) {
        pieces.push(PathPiece::whole(line));
    }
    for _ in 0..laps {
        pieces.extend(lap.iter().map(|&b| PathPiece::whole(b)));
    }
    // The biarc joints are exact to a few ulps of the point coordinates.
    let scale = pts.iter().map(|p| p.coords.amax()).fold(1.0, f64::max);
    let tol = JointTolerance {
        position: 1e-12 * scale,
        tangent: 1e-12,
    };
    Ok(CompositePath::with_tolerance(pieces, tol)?)
}

/// Unit tangents at the points by the Bessel rule (chord-length parabolas).
fn bessel_tangents(pts: &[Point2<f64>], closed: bool) -> Vec<Vector2<f64>> {
    let n = pts.len();
    // Chord slope Δ_i = (P_{i+1} − P_i)/h_i and length h_i of interval i.
    let chord = |i: usize| {
        let v = pts[(i + 1) % n] - pts[i];
        let h = v.norm();
        (v / h, h)
    };
    let middle = |(d0, h0): (Vector2<f64>, f64), (d1, h1): (Vector2<f64>, f64)| (d0 * h1 + d1 * h0) / (h0 + h1);
    let unit = |v: Vector2<f64>, fallback: Vector2<f64>| {
        let len = v.norm();
        if len > 1e-12 {
            v / len
        } else {
            fallback
        }
    };
    if n == 2 && !closed {
        let (d, _) = chord(0);
        return vec![d, d];
    }
    (0..n)
        .map(|i| {
            if closed {
                let prev = chord((i + n - 1) % n);
                let next = chord(i);
                unit(middle(prev, next), next.0)
            } else if i == 0 {
                let (d0, h0) = chord(0);
                let (d1, h1) = chord(1);
                unit((d0 * (2.0 * h0 + h1) - d1 * h0) / (h0 + h1), d0)
            } else if i == n - 1 {
                let (d0, h0) = chord(n - 3);
                let (d1, h1) = chord(n - 2);
                unit((d1 * (2.0 * h1 + h0) - d0 * h1) / (h0 + h1), d1)
            } else {
                let next = chord(i);
                unit(middle(chord(i - 1), next), next.0)
            }
        })
        .collect()
}

/// The equal-leg biarc from `p0` (unit tangent `t0`) to `p1` (unit tangent
/// `t1`), or `None` when none exists. A half of zero length is `None` in
/// its slot.
fn biarc(p0: Point2<f64>, t0: Vector2<f64>, p1: Point2<f64>, t1: Vector2<f64>) -> Option<[Option<Bend>; 2]> {
    let v = p1 - p0;
    let t = t0 + t1;
    let vt = v.dot(&t);
    let disc = vt * vt + 2.0 * (1.0 - t0.dot(&t1)) * v.norm_squared();
    let denom = vt + disc.max(0.0).sqrt();
    if denom.is_nan() || denom <= 0.0 {
        return None;
    }
    let d = v.norm_squared() / denom;
    let q0 = p0 + t0 * d;
    let q1 = p1 - t1 * d;
    let joint = Point2::from((q0.coords + q1.coords) * 0.5);
    let leg = q1 - q0;
    let tj = if leg.norm() > 0.0 { leg / leg.norm() } else { t0 };
    let first = Bend::through(p0, t0, joint)?;
    let second = Bend::through(joint, tj, p1)?;
    (first.is_some() || second.is_some()).then_some([first, second])
}
