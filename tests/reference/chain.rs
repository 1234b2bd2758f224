//! The chain: the head's front handle moves along the path at constant
//! speed; each following handle is the first point behind the one ahead at
//! straight-line distance equal to its board's handle spacing.
//!
//! First point behind: the march starts at a σ where the arc behind is at
//! most the spacing (so the chord is shorter, [`RefPath::chord_start`]),
//! steps back by [`RefPath::march_step`] until the chord reaches the
//! spacing, and narrows the last step by a bracketing method (Illinois),
//! which keeps the sign change inside it. Speeds come from the projection rule
//! v_rear·|cos β| = v_front·|cos α| and, independently, from central
//! differences of the handles' arc lengths in time.

use super::path::RefPath;
use nalgebra::Point2;

/// The w of the first point behind `w_front` at chord `len` from its point.
pub fn next_w(path: &impl RefPath, w_front: f64, len: f64) -> f64 {
    let p = path.point(w_front);
    let f = |w: f64| (path.point(w) - p).norm() - len;
    let mut hi = w_front - path.chord_start(w_front, len);
    let mut lo = hi;
    let mut steps = 0;
    while f(hi) < 0.0 {
        lo = hi;
        hi -= path.march_step(hi);
        steps += 1;
        assert!(steps < 1_000_000, "no chord of {len} m behind w = {w_front}");
    }
    // f(lo) < 0 ≤ f(hi), hi < lo: shrink the bracket by the Illinois
    // method (false position that halves the weight of a side kept twice),
    // which never leaves it, until the chord is the spacing to 1e-13 m.
    let (mut f_lo, mut f_hi) = (f(lo), f(hi));
    let mut best = (hi, f_hi.abs());
    let mut side = 0;
    for _ in 0..200 {
        if best.1 < 1e-13 || (lo - hi).abs() <= f64::EPSILON * lo.abs() {
            break;
        }
        let x = (hi * f_lo - lo * f_hi) / (f_lo - f_hi);
        let x = if x < lo && x > hi { x } else { 0.5 * (lo + hi) };
        let fx = f(x);
        if fx.abs() < best.1 {
            best = (x, fx.abs());
        }
        if fx < 0.0 {
            (lo, f_lo) = (x, fx);
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        } else {
            (hi, f_hi) = (x, fx);
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        }
    }
    best.0
}

/// Handle parameters and points, front to back.
#[derive(Clone, Debug)]
pub struct Chain {
    pub w: Vec<f64>,
    pub points: Vec<Point2<f64>>,
}

/// The chain with its head at `w_head` and the first `spacings.len()` boards.
pub fn solve(path: &impl RefPath, w_head: f64, spacings: &[f64]) -> Chain {
    let mut w = Vec::with_capacity(spacings.len() + 1);
    w.push(w_head);
    for &l in spacings {
        let last = *w.last().unwrap();
        w.push(next_w(path, last, l));
    }
    let points = w.iter().map(|&x| path.point(x)).collect();
    Chain { w, points }
}

/// Handle speeds (m/s) by the projection rule, the head at `head_speed`.
pub fn projection_speeds(path: &impl RefPath, chain: &Chain, head_speed: f64) -> Vec<f64> {
    let mut v = vec![head_speed];
    for k in 0..chain.w.len() - 1 {
        let u = (chain.points[k] - chain.points[k + 1]).normalize();
        let front = u.dot(&path.direction(chain.w[k])).abs();
        let rear = u.dot(&path.direction(chain.w[k + 1])).abs();
        v.push(v[k] * front / rear);
    }
    v
}

/// The head moving at constant speed along a path.
#[derive(Clone, Copy, Debug)]
pub struct Motion<'a, P: RefPath> {
    pub path: &'a P,
    /// Arc length coordinate of the head at t = 0 (m).
    pub s0: f64,
    /// Head speed (m/s).
    pub speed: f64,
}

impl<'a> Motion<'a, super::path::CoilIn> {
    /// Questions 1–3: the head at θ = 32π at t = 0, at the contest's speed.
    pub fn contest_coil_in(path: &'a super::path::CoilIn) -> Self {
        Self {
            path,
            s0: path.arc(path.w_of_theta(super::START_THETA)),
            speed: super::HEAD_SPEED,
        }
    }
}

impl<'a> Motion<'a, super::path::Turnaround> {
    /// Questions 4 and 5: the head at the S-curve's start at t = 0.
    pub fn turnaround(path: &'a super::path::Turnaround, speed: f64) -> Self {
        Self { path, s0: 0.0, speed }
    }
}

impl<P: RefPath> Motion<'_, P> {
    /// The head's w at time t (s).
    pub fn head_w(&self, t: f64) -> f64 {
        self.path.w_of_arc(self.s0 + self.speed * t)
    }
    /// The chain at time t with the first `spacings.len()` boards.
    pub fn chain(&self, t: f64, spacings: &[f64]) -> Chain {
        solve(self.path, self.head_w(t), spacings)
    }
    /// The chain and its projection-rule speeds at time t.
    pub fn state(&self, t: f64, spacings: &[f64]) -> (Chain, Vec<f64>) {
        let c = self.chain(t, spacings);
        let v = projection_speeds(self.path, &c, self.speed);
        (c, v)
    }
    /// Speeds at t by central differences of arc length, step h (s).
    pub fn fd_speeds(&self, t: f64, h: f64, spacings: &[f64]) -> Vec<f64> {
        let a = self.chain(t - h, spacings);
        let b = self.chain(t + h, spacings);
        a.w.iter()
            .zip(&b.w)
            .map(|(&wa, &wb)| (self.path.arc(wb) - self.path.arc(wa)) / (2.0 * h))
            .collect()
    }
}
