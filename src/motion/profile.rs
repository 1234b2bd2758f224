//! A head speed given as a profile: points (x, v) over the head's arc
//! length s (m) or over time t (s), joined by straight lines or by a
//! monotone cubic, and the head's timing that follows from it.
//!
//! Symbols: x the profile's abscissa (s or t), v(x) > 0 the speed (m/s),
//! w(x) the integrand of the profile's primitive P(x) = ∫_{x₀}^{x} w:
//! - over time, w = v, so P(t) is the distance travelled since t₀ and the
//!   head's arc length is s(t) = s₀ + P(t) − P(0);
//! - over arc length, w = 1/v, so P(s) is the time taken since s₀ of the
//!   profile, and the head at s₀ at t = 0 reaches s at t(s) = P(s) − P(s₀);
//!   s(t) inverts it.
//!
//! Interpolation:
//! - `Linear`: v is linear on each piece. Over time P is a quadratic; over
//!   arc length ∫ ds / (v_a + k·(s − s_a)) = ln(1 + k·d/v_a) / k (`ln_1p`,
//!   so a flat piece is exact too), inverted in closed form as
//!   d = v_a·expm1(k·τ)/k.
//! - `Cubic`: the monotone piecewise cubic Hermite interpolant (PCHIP) of
//!   F. N. Fritsch and J. Butland, "A method for constructing local monotone
//!   piecewise cubic interpolants", SIAM J. Sci. Stat. Comput. 5 (1984),
//!   the derivatives as SciPy's `PchipInterpolator` sets them. On each piece
//!   v stays between its end values, so speeds > 0 at the points keep
//!   v > 0 everywhere. Over time P is the exact quartic; over arc length
//!   ∫ ds / v is adaptive 5-point Gauss–Legendre quadrature (relative
//!   accuracy 1e-15), inverted by safeguarded Newton
//!   ([`crate::numeric::newton_bracketed`]).
//!
//! Outside its points the profile holds its end values: v(x) = v(x₀) before
//! the first point and v(x_n) after the last, with zero slope.

use crate::numeric::{newton_bracketed, RootError, Tolerance};
use serde::{Deserialize, Serialize};

/// Most points a profile may have (a scene's list or a CSV file), checked
/// before any is used.
pub const MAX_PROFILE_POINTS: usize = 100_000;

/// What a profile's abscissa is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ProfileAxis {
    /// The head's arc length s (m) along the path.
    ArcLength,
    /// Time t (s).
    Time,
}

impl ProfileAxis {
    /// The CSV column that holds the abscissa: `s` or `t`.
    pub fn column(self) -> &'static str {
        match self {
            Self::ArcLength => "s",
            Self::Time => "t",
        }
    }
}

/// How the speed is joined between points.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interpolation {
    /// Straight lines (default).
    #[default]
    Linear,
    /// The monotone cubic (PCHIP, Fritsch–Butland): no overshoot, C¹.
    Cubic,
}

/// Why points do not make a profile. Indices are 0-based into the points.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// No points.
    #[error("a profile needs at least one point")]
    Empty,
    /// More than [`MAX_PROFILE_POINTS`].
    #[error("{count} points is more than the {MAX_PROFILE_POINTS} a profile may have")]
    TooMany {
        /// Points given.
        count: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("point {index}: {what} must be a finite number, got {value}")]
    NotFinite {
        /// Point index.
        index: usize,
        /// `x` or `speed`.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// The abscissas do not strictly increase.
    #[error("point {index}: x = {x} must be greater than the previous point's {previous}")]
    NotIncreasing {
        /// Point index.
        index: usize,
        /// Its abscissa.
        x: f64,
        /// The previous one.
        previous: f64,
    },
    /// A speed is not positive: the head would stop or reverse.
    #[error("point {index}: the speed must be > 0 m/s (the head must keep moving forward), got {v}")]
    NotPositive {
        /// Point index.
        index: usize,
        /// The speed (m/s).
        v: f64,
    },
}

impl ProfileError {
    /// The point the error is about, if one.
    pub fn index(&self) -> Option<usize> {
        match self {
            Self::Empty | Self::TooMany { .. } => None,
            Self::NotFinite { index, .. } | Self::NotIncreasing { index, .. } | Self::NotPositive { index, .. } => {
                Some(*index)
            }
        }
    }
}

/// A checked speed profile with its primitive at every point.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedProfile {
    axis: ProfileAxis,
    interpolation: Interpolation,
    /// Abscissas, strictly increasing.
    x: Vec<f64>,
    /// Speeds (m/s), > 0.
    v: Vec<f64>,
    /// dv/dx at each point (cubic) or of the piece starting there (linear).
    m: Vec<f64>,
    /// P(x_i): the primitive at each point (P(x₀) = 0).
    p: Vec<f64>,
}

/// Relative accuracy of the quadrature of 1/v on a cubic piece.
const QUADRATURE_REL: f64 = 1e-15;

impl SpeedProfile {
    /// The profile through `points` (x, v) over `axis`, checked: at most
    /// [`MAX_PROFILE_POINTS`], all finite, x strictly increasing, v > 0.
    pub fn new(axis: ProfileAxis, interpolation: Interpolation, points: &[(f64, f64)]) -> Result<Self, ProfileError> {
        check_points(points)?;
        let x: Vec<f64> = points.iter().map(|p| p.0).collect();
        let v: Vec<f64> = points.iter().map(|p| p.1).collect();
        let m = match interpolation {
            Interpolation::Linear => {
                let mut m: Vec<f64> = x
                    .windows(2)
                    .zip(v.windows(2))
                    .map(|(x, v)| (v[1] - v[0]) / (x[1] - x[0]))
                    .collect();
                m.push(0.0);
                m
            }
            Interpolation::Cubic => pchip_slopes(&x, &v),
        };
        let mut profile = Self {
            axis,
            interpolation,
            x,
            v,
            m,
            p: vec![0.0],
        };
        for i in 0..profile.x.len() - 1 {
            let h = profile.x[i + 1] - profile.x[i];
            let next = profile.p[i] + profile.piece_primitive(i, h);
            profile.p.push(next);
        }
        Ok(profile)
    }

    /// A profile of one constant speed `v` (m/s) over `axis`.
    pub fn constant(axis: ProfileAxis, v: f64) -> Result<Self, ProfileError> {
        Self::new(axis, Interpolation::Linear, &[(0.0, v)])
    }

    /// What the abscissa is.
    pub fn axis(&self) -> ProfileAxis {
        self.axis
    }
    /// How the points are joined.
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }
    /// The points (x, v).
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.x.iter().copied().zip(self.v.iter().copied())
    }

    /// The piece holding `x`: i with x_i ≤ x < x_{i+1}, `None` outside.
    fn piece(&self, x: f64) -> Option<usize> {
        let n = self.x.len();
        if n < 2 || !(x >= self.x[0] && x <= self.x[n - 1]) {
            return None;
        }
        Some(self.x.partition_point(|&xi| xi <= x).clamp(1, n - 1) - 1)
    }

    /// Speed (m/s) and its slope dv/dx on piece `i` at offset `d` from x_i.
    fn piece_speed(&self, i: usize, d: f64) -> (f64, f64) {
        match self.interpolation {
            Interpolation::Linear => (self.v[i] + self.m[i] * d, self.m[i]),
            Interpolation::Cubic => {
                let [c0, c1, c2, c3] = self.cubic(i);
                (c0 + d * (c1 + d * (c2 + d * c3)), c1 + d * (2.0 * c2 + d * 3.0 * c3))
            }
        }
    }

    /// The cubic of piece `i` in powers of d = x − x_i.
    fn cubic(&self, i: usize) -> [f64; 4] {
        let h = self.x[i + 1] - self.x[i];
        let delta = (self.v[i + 1] - self.v[i]) / h;
        let (ma, mb) = (self.m[i], self.m[i + 1]);
        [
            self.v[i],
            ma,
            (3.0 * delta - 2.0 * ma - mb) / h,
            (ma + mb - 2.0 * delta) / (h * h),
        ]
    }

    /// ∫ w over piece `i` from x_i to x_i + d.
    fn piece_primitive(&self, i: usize, d: f64) -> f64 {
        match (self.axis, self.interpolation) {
            (ProfileAxis::Time, Interpolation::Linear) => d * (self.v[i] + 0.5 * self.m[i] * d),
            (ProfileAxis::Time, Interpolation::Cubic) => {
                let [c0, c1, c2, c3] = self.cubic(i);
                d * (c0 + d * (c1 / 2.0 + d * (c2 / 3.0 + d * c3 / 4.0)))
            }
            (ProfileAxis::ArcLength, Interpolation::Linear) => {
                let y = self.m[i] * d / self.v[i];
                if y == 0.0 {
                    d / self.v[i]
                } else {
                    d / self.v[i] * (y.ln_1p() / y)
                }
            }
            (ProfileAxis::ArcLength, Interpolation::Cubic) => {
                let f = |d: f64| 1.0 / self.piece_speed(i, d).0;
                adaptive_gauss_legendre(&f, 0.0, d, 40)
            }
        }
    }

    /// v(x) (m/s), the end values held outside the points.
    pub fn speed(&self, x: f64) -> f64 {
        self.speed_and_slope(x).0
    }

    /// v(x) (m/s) and dv/dx (m/s per unit of x; 0 outside the points).
    /// At a point the slope is that of the piece starting there.
    pub fn speed_and_slope(&self, x: f64) -> (f64, f64) {
        match self.piece(x) {
            Some(i) => self.piece_speed(i, x - self.x[i]),
            None if x < self.x[0] => (self.v[0], 0.0),
            None => (self.v[self.v.len() - 1], 0.0),
        }
    }

    /// The primitive P(x) = ∫_{x₀}^{x} w (see the module doc): metres for a
    /// profile over time, seconds for one over arc length.
    pub fn primitive(&self, x: f64) -> f64 {
        let n = self.x.len();
        match self.piece(x) {
            Some(i) => self.p[i] + self.piece_primitive(i, x - self.x[i]),
            None if x < self.x[0] => (x - self.x[0]) * self.weight(self.v[0]),
            None => self.p[n - 1] + (x - self.x[n - 1]) * self.weight(self.v[n - 1]),
        }
    }

    /// w for speed `v`: v over time, 1/v over arc length.
    fn weight(&self, v: f64) -> f64 {
        match self.axis {
            ProfileAxis::Time => v,
            ProfileAxis::ArcLength => 1.0 / v,
        }
    }

    /// The x at which the primitive is `target`: P is strictly increasing,
    /// so there is exactly one. Closed form outside the points and on
    /// linear pieces over arc length; elsewhere Newton safeguarded by
    /// bisection on the piece, to `Tolerance::default()` in x.
    pub fn inverse_primitive(&self, target: f64) -> f64 {
        let n = self.x.len();
        if target < 0.0 {
            return self.x[0] + target / self.weight(self.v[0]);
        }
        if target >= self.p[n - 1] {
            return self.x[n - 1] + (target - self.p[n - 1]) / self.weight(self.v[n - 1]);
        }
        let i = self.p.partition_point(|&pi| pi <= target).clamp(1, n - 1) - 1;
        let h = self.x[i + 1] - self.x[i];
        let tau = target - self.p[i];
        if let (ProfileAxis::ArcLength, Interpolation::Linear) = (self.axis, self.interpolation) {
            let z = self.m[i] * tau;
            let d = if z == 0.0 {
                self.v[i] * tau
            } else {
                self.v[i] * tau * (z.exp_m1() / z)
            };
            return self.x[i] + d.clamp(0.0, h);
        }
        let f = |d: f64| (self.piece_primitive(i, d) - tau, self.weight(self.piece_speed(i, d).0));
        let d = newton_bracketed(f, 0.0, h, tau / self.weight(self.v[i]), Tolerance::default())
            .unwrap_or_else(closest_in_bracket);
        self.x[i] + d
    }
}

/// The best estimate a failed root search leaves: the bracket end nearer
/// the root (no sign change: the target sits at an end to round-off) or the
/// bracket's middle (the iteration cap).
fn closest_in_bracket(e: RootError) -> f64 {
    match e {
        RootError::NoBracket { lo, hi, f_lo, f_hi } => {
            if f_lo.abs() <= f_hi.abs() {
                lo
            } else {
                hi
            }
        }
        RootError::NoConvergence { lo, hi } => 0.5 * (lo + hi),
    }
}

/// The points are few enough, finite, strictly increasing, with speeds > 0.
fn check_points(points: &[(f64, f64)]) -> Result<(), ProfileError> {
    if points.is_empty() {
        return Err(ProfileError::Empty);
    }
    if points.len() > MAX_PROFILE_POINTS {
        return Err(ProfileError::TooMany { count: points.len() });
    }
    for (index, &(x, v)) in points.iter().enumerate() {
        for (what, value) in [("x", x), ("speed", v)] {
            if !value.is_finite() {
                return Err(ProfileError::NotFinite { index, what, value });
            }
        }
        if v <= 0.0 {
            return Err(ProfileError::NotPositive { index, v });
        }
        if index > 0 && x <= points[index - 1].0 {
            return Err(ProfileError::NotIncreasing {
                index,
                x,
                previous: points[index - 1].0,
            });
        }
    }
    Ok(())
}

/// The PCHIP derivatives at the points (Fritsch–Butland weighted harmonic
/// mean inside, the shape-preserving three-point formula at the ends).
fn pchip_slopes(x: &[f64], v: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let delta: Vec<f64> = (0..n - 1).map(|i| (v[i + 1] - v[i]) / h[i]).collect();
    if n == 2 {
        return vec![delta[0]; 2];
    }
    let mut m = vec![0.0; n];
    for k in 1..n - 1 {
        let (d0, d1) = (delta[k - 1], delta[k]);
        if d0 * d1 > 0.0 {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            m[k] = (w1 + w2) / (w1 / d0 + w2 / d1);
        }
    }
    m[0] = pchip_end(h[0], h[1], delta[0], delta[1]);
    m[n - 1] = pchip_end(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    m
}

/// The one-sided three-point end derivative, kept shape-preserving.
fn pchip_end(h0: f64, h1: f64, d0: f64, d1: f64) -> f64 {
    let m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if m.signum() != d0.signum() || d0 == 0.0 {
        0.0
    } else if d0.signum() != d1.signum() && m.abs() > 3.0 * d0.abs() {
        3.0 * d0
    } else {
        m
    }
}

/// 5-point Gauss–Legendre rule on [a, b].
fn gauss_legendre5(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    const NODES: [f64; 5] = [
        0.0,
        -0.538_469_310_105_683_1,
        0.538_469_310_105_683_1,
        -0.906_179_845_938_664,
        0.906_179_845_938_664,
    ];
    const WEIGHTS: [f64; 5] = [
        0.568_888_888_888_888_9,
        0.478_628_670_499_366_5,
        0.478_628_670_499_366_5,
        0.236_926_885_056_189_1,
        0.236_926_885_056_189_1,
    ];
    let (c, r) = (0.5 * (a + b), 0.5 * (b - a));
    r * NODES.iter().zip(WEIGHTS).map(|(&x, w)| w * f(c + r * x)).sum::<f64>()
}

/// ∫_a^b f by 5-point Gauss–Legendre, halving each interval until its two
/// halves agree with it to [`QUADRATURE_REL`] (at most `depth` halvings).
fn adaptive_gauss_legendre(f: &dyn Fn(f64) -> f64, a: f64, b: f64, depth: u32) -> f64 {
    let whole = gauss_legendre5(f, a, b);
    adaptive_step(f, a, b, whole, depth)
}

fn adaptive_step(f: &dyn Fn(f64) -> f64, a: f64, b: f64, whole: f64, depth: u32) -> f64 {
    let mid = 0.5 * (a + b);
    let (left, right) = (gauss_legendre5(f, a, mid), gauss_legendre5(f, mid, b));
    let halves = left + right;
    if depth == 0 || (halves - whole).abs() <= QUADRATURE_REL * halves.abs() {
        return halves;
    }
    adaptive_step(f, a, mid, left, depth - 1) + adaptive_step(f, mid, b, right, depth - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_speed_interpolates_and_holds_its_end_values() {
        let p = SpeedProfile::new(ProfileAxis::Time, Interpolation::Linear, &[(0.0, 1.0), (10.0, 2.0)]).unwrap();
        assert_eq!(p.speed(5.0), 1.5);
        assert_eq!(p.speed(-1.0), 1.0);
        assert_eq!(p.speed(11.0), 2.0);
        assert_eq!(p.primitive(10.0), 15.0);
        assert_eq!(p.primitive(12.0), 19.0);
    }

    #[test]
    fn cubic_stays_between_the_end_values_of_each_piece() {
        let pts = [(0.0, 1.0), (1.0, 3.0), (2.0, 3.1), (5.0, 0.2), (6.0, 4.0)];
        let p = SpeedProfile::new(ProfileAxis::ArcLength, Interpolation::Cubic, &pts).unwrap();
        for w in pts.windows(2) {
            let (lo, hi) = (w[0].1.min(w[1].1), w[0].1.max(w[1].1));
            for k in 0..=100 {
                let x = w[0].0 + (w[1].0 - w[0].0) * k as f64 / 100.0;
                let v = p.speed(x);
                assert!(v >= lo - 1e-12 && v <= hi + 1e-12, "v({x}) = {v} outside [{lo}, {hi}]");
            }
        }
    }

    #[test]
    fn the_inverse_primitive_undoes_the_primitive() {
        let pts = [(0.0, 1.0), (1.0, 3.0), (2.0, 3.1), (5.0, 0.2), (6.0, 4.0)];
        for axis in [ProfileAxis::ArcLength, ProfileAxis::Time] {
            for interp in [Interpolation::Linear, Interpolation::Cubic] {
                let p = SpeedProfile::new(axis, interp, &pts).unwrap();
                for k in -10..=80 {
                    let x = 0.1 * k as f64;
                    let back = p.inverse_primitive(p.primitive(x));
                    assert!((back - x).abs() < 1e-11, "{axis:?} {interp:?}: x = {x}, back = {back}");
                }
            }
        }
    }

    #[test]
    fn bad_points_are_refused_with_their_index() {
        let e = |pts: &[(f64, f64)]| SpeedProfile::new(ProfileAxis::Time, Interpolation::Linear, pts).unwrap_err();
        assert_eq!(e(&[]), ProfileError::Empty);
        assert_eq!(e(&[(0.0, 1.0), (1.0, 0.0)]).index(), Some(1));
        assert_eq!(e(&[(0.0, 1.0), (0.0, 2.0)]).index(), Some(1));
        assert_eq!(e(&[(f64::NAN, 1.0)]).index(), Some(0));
    }
}
