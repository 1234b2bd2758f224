//! Formations beyond the contest's spiral: ready-made paths for a dragon to
//! dance along, each built from pieces with exact arc length and an exact
//! curvature bound (circular arcs, lines, the Archimedean spiral), as the
//! chain solver needs.
//!
//! | constructor | pieces | s = 0 at |
//! |---|---|---|
//! | [`circle`] | one arc of sweep 2π·laps | the end of the last lap |
//! | [`figure_eight`] | 2·laps full circles, left then right | the end of the first circle |
//! | [`serpentine`] | lead-in line, then half circles left, right, … | the end of the lead-in (or of the first arc) |
//! | [`double_spiral`] | coil-in spiral, S-curve of 2 arcs, coil-out spiral | the S-curve's entry |
//! | [`spline`] | optional lead-in line, then 2 [`Bend`]s per interval (a biarc) | the first joint |
//!
//! Every path ends where the formation ends; the dragon trails behind the
//! head, so the head must start far enough along: [`start_for`] gives an
//! arc length at which a dragon of given handle spacings fits behind it
//! (a chord is shorter than its arc, so a curved path needs more arc than
//! the sum of the spacings; see its docs for the bound).
//!
//! A chord of length L exists on a circle of radius r only when L ≤ 2r: the
//! radii here should exceed half the longest handle spacing of the dragon
//! (1.43 m for the contest's head), or the chain solver reports that it
//! found no root.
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

use super::{Arc, CompositeError, CompositePath, JointTolerance, Line, Path, PathPiece, PathSample};
use super::{SCurve, TurnaroundError, TurnaroundSpec};
use crate::units::{Meter, PerMeter, Radian};
use nalgebra::{Point2, Vector2};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Why a formation cannot be built or started.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FormationError {
    /// A size is not a finite number > 0.
    #[error("formation `{field}` must be a finite number > 0, got {value}")]
    NotPositive {
        /// Name of the parameter.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A length that may be zero is negative or not finite.
    #[error("formation `{field}` must be a finite number ≥ 0, got {value}")]
    Negative {
        /// Name of the parameter.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A count is zero.
    #[error("formation `{field}` must be at least 1, got 0")]
    ZeroCount {
        /// Name of the parameter.
        field: &'static str,
    },
    /// A spline needs at least two points (three for a closed one).
    #[error("a {kind} spline needs at least {needed} distinct points, got {count}")]
    TooFewPoints {
        /// "open" or "closed".
        kind: &'static str,
        /// Points needed.
        needed: usize,
        /// Points given (after dropping a closing repeat of the first).
        count: usize,
    },
    /// A point has a coordinate that is not finite.
    #[error("spline point {index} ({x}, {y}) has a coordinate that is not a finite number")]
    NonFinitePoint {
        /// Index of the point (0-based).
        index: usize,
        /// Its x coordinate (m).
        x: f64,
        /// Its y coordinate (m).
        y: f64,
    },
    /// Two consecutive points coincide.
    #[error("spline points {index} and {next} coincide at ({x}, {y}); remove the repeat")]
    RepeatedPoint {
        /// Index of the first of the two (0-based).
        index: usize,
        /// Index of the second.
        next: usize,
        /// x coordinate (m).
        x: f64,
        /// y coordinate (m).
        y: f64,
    },
    /// The tangents at an interval's ends both point back along it, so no
    /// biarc joins them (a cusp in the given points).
    #[error("spline points {index} and {next}: the curve would have to reverse between them; add a point there")]
    NoBiarc {
        /// Index of the interval's first point (0-based).
        index: usize,
        /// Index of its last point.
        next: usize,
    },
    /// The path is too short for the dragon behind the head.
    #[error(
        "the formation has {available:.6} m of path, but the dragon needs {needed:.6} m of it behind the head; \
         add laps or a longer lead-in"
    )]
    TooShort {
        /// Arc length the dragon needs (m), more than the sum of its spacings where the path curves.
        needed: Meter,
        /// Arc length of the whole path (m).
        available: Meter,
    },
    /// The path curves too tightly for a board: no chord of its spacing may exist.
    #[error(
        "a handle spacing of {spacing} m needs a path radius of at least half of it, but the formation has a \
         radius of {radius:.6} m near s = {s:.6} m"
    )]
    TooCurved {
        /// Handle spacing of the board (m).
        spacing: Meter,
        /// Smallest radius of curvature there (m).
        radius: Meter,
        /// Arc length where the board would lie (m).
        s: Meter,
    },
    /// The S-curve of a double spiral cannot be designed.
    #[error("double spiral: {0}")]
    Turnaround(#[from] TurnaroundError),
    /// The pieces do not join (a numerical failure; should not happen).
    #[error("the formation's pieces do not join: {0}")]
    Joint(#[from] CompositeError),
}

impl FormationError {
    /// The formation's parameter to change (`radius`, `lead_in`, `points`,
    /// `pitch`, …), or `None` when no single parameter is to blame.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            FormationError::NotPositive { field, .. }
            | FormationError::Negative { field, .. }
            | FormationError::ZeroCount { field } => Some(field),
            FormationError::TooFewPoints { .. }
            | FormationError::NonFinitePoint { .. }
            | FormationError::RepeatedPoint { .. }
            | FormationError::NoBiarc { .. } => Some("points"),
            FormationError::Turnaround(t) => t.field(),
            FormationError::TooShort { .. } | FormationError::TooCurved { .. } | FormationError::Joint(_) => None,
        }
    }
}

fn positive(field: &'static str, value: f64) -> Result<f64, FormationError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(FormationError::NotPositive { field, value })
    }
}

fn non_negative(field: &'static str, value: f64) -> Result<f64, FormationError> {
    if value >= 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(FormationError::Negative { field, value })
    }
}

fn count(field: &'static str, value: u32) -> Result<u32, FormationError> {
    if value == 0 {
        Err(FormationError::ZeroCount { field })
    } else {
        Ok(value)
    }
}

/// A circle of `radius` (m, > 0) about the origin walked counter-clockwise
/// `laps` (≥ 1) times: one [`Arc`] of sweep 2π·laps starting at (radius, 0),
/// so q and s run on continuously across laps, s ∈ [−2π·radius·laps, 0].
pub fn circle(radius: Meter, laps: u32) -> Result<CompositePath, FormationError> {
    let radius = positive("radius", radius)?;
    let laps = count("laps", laps)?;
    let arc = Arc::new(Point2::origin(), radius, 0.0, TAU * f64::from(laps)).ok_or(FormationError::NotPositive {
        field: "radius",
        value: radius,
    })?;
    Ok(CompositePath::new(vec![PathPiece::whole(arc)])?)
}

/// A figure of eight walked `laps` (≥ 1) times: two circles of `radius`
/// (m, > 0) centred at (∓radius, 0), touching at the origin, where the path
/// heads along +y. Each lap is the left circle counter-clockwise (a left
/// turn), then the right circle clockwise; the joints at the origin are G1
/// (the curvature flips sign there).
pub fn figure_eight(radius: Meter, laps: u32) -> Result<CompositePath, FormationError> {
    let radius = positive("radius", radius)?;
    let laps = count("laps", laps)?;
    let bad = FormationError::NotPositive {
        field: "radius",
        value: radius,
    };
    let left = Arc::new(Point2::new(-radius, 0.0), radius, 0.0, TAU).ok_or(bad.clone())?;
    let right = Arc::new(Point2::new(radius, 0.0), radius, PI, -TAU).ok_or(bad)?;
    let pieces = (0..laps)
        .flat_map(|_| [PathPiece::whole(left), PathPiece::whole(right)])
        .collect();
    Ok(CompositePath::new(pieces)?)
}

/// A serpentine: a straight lead-in of `lead_in` m (≥ 0; 0 for none) along
/// +x ending at the origin, then `arcs` (≥ 1) half circles of `radius`
/// (m, > 0) turning left, right, left, …, stacked along +y (arc k has its
/// centre at (0, (2k+1)·radius)). Every joint is G1.
pub fn serpentine(radius: Meter, arcs: u32, lead_in: Meter) -> Result<CompositePath, FormationError> {
    let radius = positive("radius", radius)?;
    let arcs = count("arcs", arcs)?;
    let lead_in = non_negative("lead_in", lead_in)?;
    let mut pieces = Vec::with_capacity(arcs as usize + 1);
    if let Some(line) = Line::from_direction(Point2::new(-lead_in, 0.0), Vector2::x(), lead_in) {
        pieces.push(PathPiece::whole(line));
    }
    for k in 0..arcs {
        let sweep = if k % 2 == 0 { PI } else { -PI };
        let centre = Point2::new(0.0, f64::from(2 * k + 1) * radius);
        let arc = Arc::new(centre, radius, -FRAC_PI_2, sweep).ok_or(FormationError::NotPositive {
            field: "radius",
            value: radius,
        })?;
        pieces.push(PathPiece::whole(arc));
    }
    Ok(CompositePath::new(pieces)?)
}

/// The double spiral of question 4: coil in on the Archimedean spiral of
/// `pitch` (m, > 0), turn on an S-curve of two arcs (radius ratio `ratio`
/// = R₁/R₂, > 0) inside the turnaround circle of `circle_radius` (m, > 0),
/// coil out on the centrally reflected spiral; s = 0 at the S-curve's
/// entry. Built by [`SCurve::design`] (joints checked to 1e-12).
pub fn double_spiral(pitch: Meter, circle_radius: Meter, ratio: f64) -> Result<CompositePath, FormationError> {
    let spec = TurnaroundSpec {
        pitch: positive("pitch", pitch)?,
        circle_radius: positive("circle_radius", circle_radius)?,
        ratio: positive("ratio", ratio)?,
        entry_radius: None,
    };
    Ok(SCurve::design(spec)?.path()?)
}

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

/// A circular arc given by its start point A, unit start tangent T, signed
/// curvature κ (1/m, > 0 turning left; 0 for a straight line) and length ℓ
/// (m): P(s) = A + T·sin(κs)/κ + N·(1 − cos κs)/κ, N the left normal of T,
/// q = s ∈ [0, ℓ]. Unlike [`Arc`], it stays accurate as κ → 0, which a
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
    fn through(a: Point2<f64>, t: Vector2<f64>, b: Point2<f64>) -> Option<Option<Self>> {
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

/// The default head start (arc length, m, at t = 0) on a formation `path`
/// for a dragon of handle `spacings` (m, head board first): a point with
/// enough path behind it for the whole dragon, its tail near the path's
/// start. On a path unbounded behind (the [`double_spiral`]) it is the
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
