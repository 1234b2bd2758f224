//! Certificates that a pair of boards stays apart over a time interval.
//!
//! For a pair (A, B) the continuous separation is the signed
//! separating-axis gap g(t) = max_k g_k(t) ([`crate::dragon::sat_gap`]) over
//! the four edge normals n_k of A and B: g > 0 apart, g = 0 touching, g < 0
//! overlapping. Each g_k, and the bounding-circle separation
//! s(t) = |c_B − c_A| − ρ_A − ρ_B (ρ a bounding radius), is a lower bound of
//! the distance, so any of them being positive proves the pair apart.
//!
//! An interval [t₀, t₁] (h = t₁ − t₀) is certified from the chain at both
//! ends by a Lipschitz argument: a function f with |f'| ≤ L on the interval
//! stays above (f(t₀) + f(t₁) − L·h) / 2 there, so the pair cannot touch
//! inside when f(t₀) + f(t₁) > L·h for one of its functions. The rate bounds
//! come from the boards' rigid motion (seen from A, B moves with the
//! velocity field w(p) and turns at Δω = ω_B − ω_A):
//! - circles: |s'| ≤ |v_B − v_A| + ½(|v_A||ω_A| + |v_B||ω_B|)·h (the centre
//!   velocities turn at most that fast), and never more than |v_A| + |v_B|;
//! - an axis n_k of A: |g_k'| ≤ |w(c_B)·n_k| + |w(c_B)|·|ω_A|·h + |Δω|·ρ_B
//!   (the middle term covers the turn of n_k over the interval); an axis of
//!   B likewise with the roles swapped;
//!
//! evaluated at both ends, and L = [`SAFETY`] × the larger: the safety
//! factor covers their change inside the interval, as the rates change
//! smoothly. The same factor bounds a board's centre speed inside the
//! interval, which gives the disc a board stays in ([`swept_disc`]).

use super::broad_phase::Disc;
use super::frame::{Board, Frame};
use crate::dragon::BoardPose;
use crate::units::{Meter, Second};
use nalgebra::Vector2;

/// Safety factor on every rate bound.
pub(super) const SAFETY: f64 = 1.25;
/// Share of the turn of the velocities over an interval added to the
/// relative speeds evaluated at its ends.
const TURN_ALLOWANCE: f64 = 0.5;
/// Share of the largest step a certificate allows that is predicted for the
/// next interval (the rest is margin for the rates' change).
const PREDICT: f64 = 0.9;

/// Slack (m) on a board's travel against its speed bound, for round-off in
/// positions solved to about 1e-12 m.
const TRAVEL_SLACK: Meter = 1e-9;

/// The disc that holds board `k` throughout [f0.t, f1.t]: centred midway
/// between its centres at the ends, with its bounding radius plus half the
/// distance its centre can travel. Every point c(t) with |c'| ≤ V satisfies
/// |c(t) − c₀| + |c(t) − c₁| ≤ V·h, an ellipse whose points lie within V·h/2
/// of its centre; V is [`SAFETY`] × the larger end speed.
///
/// `None` when the ends show that the bound does not hold: a speed that is
/// not finite, or a centre that moved farther between the ends than V·h (a
/// handle that jumped, or a speed that peaks inside the interval). The
/// interval must then shrink; the pair tests are not to be trusted on it.
pub(super) fn swept_disc(f0: &Frame, f1: &Frame, k: usize) -> Option<Disc> {
    let (b0, b1) = (&f0.boards[k], &f1.boards[k]);
    let h = f1.t - f0.t;
    let (c0, c1) = (b0.pose.centre, b1.pose.centre);
    let reach = SAFETY * b0.speed.max(b1.speed) * h + TRAVEL_SLACK;
    let bounded = b0.speed.is_finite() && b1.speed.is_finite() && (c1 - c0).norm() <= reach;
    let disc = Disc {
        x: 0.5 * (c0.x + c1.x),
        y: 0.5 * (c0.y + c1.y),
        r: b0.radius.max(b1.radius) + 0.5 * reach,
    };
    (bounded && disc.x.is_finite() && disc.y.is_finite() && disc.r.is_finite()).then_some(disc)
}

/// Whether every handle's advance along the path from `f0` to `f1` is what
/// speeds within [`SAFETY`] of those at the ends allow: at most
/// SAFETY·max|v|·h, and at least min(v)·h/SAFETY when both are positive. A
/// handle that jumps (its chord became tangent to the path and the first
/// root behind moved away), or a speed that peaks inside the interval,
/// fails; the interval must then shrink, and a jump that remains at the
/// time accuracy stops the search.
pub(super) fn advances_bounded(f0: &Frame, f1: &Frame) -> bool {
    let (s0, s1) = (&f0.state, &f1.state);
    let h = f1.t - f0.t;
    (0..s0.len().min(s1.len())).all(|i| {
        let (v0, v1) = (s0.speed[i], s1.speed[i]);
        let advance = s1.s[i] - s0.s[i];
        let most = SAFETY * v0.abs().max(v1.abs()) * h + TRAVEL_SLACK;
        let least = if v0 > 0.0 && v1 > 0.0 {
            v0.min(v1) * h / SAFETY - TRAVEL_SLACK
        } else {
            -most
        };
        advance.abs() <= most && advance >= least
    })
}

/// Circle separation of boards a and b (m) and the bound of its rate (m/s).
fn circle(ba: &Board, bb: &Board, h: Second) -> (Meter, f64) {
    let d = bb.pose.centre - ba.pose.centre;
    let sep = d.x.hypot_fast(d.y) - ba.radius - bb.radius;
    let dv = bb.twist.velocity - ba.twist.velocity;
    let relative = dv.x.hypot_fast(dv.y) + TURN_ALLOWANCE * (ba.turn + bb.turn) * h;
    (sep, relative.min(ba.speed + bb.speed))
}

/// √(x² + y²) without `hypot`'s care for overflow (values here are metres
/// and metres per second).
trait HypotFast {
    fn hypot_fast(self, y: f64) -> f64;
}

impl HypotFast for f64 {
    fn hypot_fast(self, y: f64) -> f64 {
        (self * self + y * y).sqrt()
    }
}

/// The relative motion of boards a and b at one instant, from which the
/// gap along each axis and its rate bound follow.
struct PairMotion<'f> {
    pa: &'f BoardPose,
    pb: &'f BoardPose,
    ra: Meter,
    rb: Meter,
    d: Vector2<f64>,
    /// Velocity of B's centre seen from A, and of A's centre seen from B.
    w_b: Vector2<f64>,
    w_a: Vector2<f64>,
    omega_a: f64,
    omega_b: f64,
    d_omega: f64,
}

impl<'f> PairMotion<'f> {
    fn new(ba: &'f Board, bb: &'f Board) -> Self {
        let (ta, tb) = (&ba.twist, &bb.twist);
        Self {
            pa: &ba.pose,
            pb: &bb.pose,
            ra: ba.radius,
            rb: bb.radius,
            d: bb.pose.centre - ba.pose.centre,
            w_b: tb.velocity - ta.velocity_at(bb.pose.centre),
            w_a: ta.velocity - tb.velocity_at(ba.pose.centre),
            omega_a: ta.omega.abs(),
            omega_b: tb.omega.abs(),
            d_omega: (tb.omega - ta.omega).abs(),
        }
    }

    /// Gap g_k (m) along axis k (0, 1: A's axis and normal; 2, 3: B's) and
    /// its rate bound (m/s) for an interval of length `h`.
    fn axis(&self, k: usize, h: Second) -> (Meter, f64) {
        let perp = |v: Vector2<f64>| Vector2::new(-v.y, v.x);
        let n = match k {
            0 => self.pa.axis,
            1 => perp(self.pa.axis),
            2 => self.pb.axis,
            _ => perp(self.pb.axis),
        };
        let radius_along = |p: &BoardPose| {
            p.half_length * p.axis.dot(&n).abs() + p.half_width * (p.axis.x * n.y - p.axis.y * n.x).abs()
        };
        let gap = self.d.dot(&n).abs() - radius_along(self.pa) - radius_along(self.pb);
        let rate = if k < 2 {
            self.w_b.dot(&n).abs() + self.w_b.norm() * self.omega_a * h + self.d_omega * self.rb
        } else {
            self.w_a.dot(&n).abs() + self.w_a.norm() * self.omega_b * h + self.d_omega * self.ra
        };
        (gap, rate)
    }
}

/// What one pair does over an interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum PairOutcome {
    /// Apart throughout; carries a predicted next step (s).
    Certified { next: Second },
    /// Overlapping at the end of the interval.
    Overlaps,
    /// Not shown apart: the interval must shrink. Carries the largest gap
    /// at the end and the rate bound of the best function, to predict a
    /// step that would do.
    Uncertain { gap: Meter, rate: f64 },
}

/// Certifies pair (a, b) over [f0.t, f1.t]: by the circles, else by the
/// first axis (normals first) whose gap certifies it.
pub(super) fn certify(f0: &Frame, f1: &Frame, a: usize, b: usize) -> PairOutcome {
    let h = f1.t - f0.t;
    let (a0, b0, a1, b1) = (&f0.boards[a], &f0.boards[b], &f1.boards[a], &f1.boards[b]);
    let (s0, v0) = circle(a0, b0, h);
    let (s1, v1) = circle(a1, b1, h);
    // Predicted step: the one over which 2·gap > SAFETY·rate·h would hold.
    let predict = |gap: Meter, rate: f64| 2.0 * PREDICT * gap / (SAFETY * rate);
    let circle_next = if s1 > 0.0 { predict(s1, v1) } else { 0.0 };
    let circle_ok = s0 > 0.0 && s1 > 0.0 && s0 + s1 > SAFETY * v0.max(v1) * h;
    if circle_ok && circle_next >= h {
        return PairOutcome::Certified { next: circle_next };
    }
    let (m0, m1) = (PairMotion::new(a0, b0), PairMotion::new(a1, b1));
    let mut gap1 = f64::NEG_INFINITY;
    let mut best = (f64::NEG_INFINITY, f64::INFINITY);
    let mut certified = circle_ok;
    let mut next = circle_next;
    for k in [1, 3, 0, 2] {
        let (g0, r0) = m0.axis(k, h);
        let (g1, r1) = m1.axis(k, h);
        gap1 = gap1.max(g1);
        let l = SAFETY * r0.max(r1);
        if g0 > 0.0 && g1 > 0.0 && g0 + g1 > l * h {
            certified = true;
        }
        if g1 > 0.0 {
            next = next.max(predict(g1, r1));
            if g1 * best.1 > best.0 * l {
                best = (g1, l);
            }
        }
        // Stop at the first axis that certifies and predicts a full step.
        if certified && next >= h {
            break;
        }
    }
    if certified {
        PairOutcome::Certified { next }
    } else if gap1 <= 0.0 {
        PairOutcome::Overlaps
    } else {
        PairOutcome::Uncertain {
            gap: best.0,
            rate: best.1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::BoardTwist;
    use nalgebra::Point2;

    /// A frame at `t` holding one board centred at (x, 0), moving at `speed`.
    fn frame(t: f64, x: f64, speed: f64) -> Frame {
        let pose = BoardPose {
            centre: Point2::new(x, 0.0),
            axis: Vector2::new(1.0, 0.0),
            half_length: 1.1,
            half_width: 0.15,
        };
        let mut f = Frame::default();
        f.t = t;
        f.boards.push(Board {
            pose,
            twist: BoardTwist {
                centre: pose.centre,
                velocity: Vector2::new(speed, 0.0),
                omega: 0.0,
            },
            radius: pose.bounding_radius(),
            speed: speed.abs(),
            turn: 0.0,
        });
        f
    }

    #[test]
    fn the_swept_disc_holds_the_board_at_both_ends() {
        let (f0, f1) = (frame(0.0, 0.0, 1.0), frame(2.0, 2.0, 1.0));
        let d = swept_disc(&f0, &f1, 0).expect("bounded");
        for f in [&f0, &f1] {
            let c = f.boards[0].pose.centre;
            assert!((c.x - d.x).hypot(c.y - d.y) + f.boards[0].radius <= d.r);
        }
    }

    #[test]
    fn a_speed_that_is_not_finite_or_a_jump_leaves_the_interval_unbounded() {
        let f0 = frame(0.0, 0.0, 1.0);
        assert!(swept_disc(&f0, &frame(2.0, 2.0, f64::INFINITY), 0).is_none());
        assert!(swept_disc(&f0, &frame(2.0, 2.0, f64::NAN), 0).is_none());
        // 3 m in 2 s at 1 m/s: more than 1.25 × 1 m/s × 2 s.
        assert!(swept_disc(&f0, &frame(2.0, 3.0, 1.0), 0).is_none());
    }

    #[test]
    fn an_advance_beyond_what_the_speeds_allow_is_refused() {
        let state = |t: f64, s: f64, v: f64| crate::chain::ChainState {
            t,
            q: vec![s],
            s: vec![s],
            position: vec![Point2::new(s, 0.0)],
            tangent: vec![Vector2::new(1.0, 0.0)],
            speed: vec![v],
        };
        let with = |t: f64, s: f64, v: f64| {
            let mut f = Frame::default();
            f.t = t;
            f.state = state(t, s, v);
            f
        };
        let f0 = with(0.0, 0.0, 1.0);
        assert!(advances_bounded(&f0, &with(2.0, 2.0, 1.0)));
        assert!(!advances_bounded(&f0, &with(2.0, 2.6, 1.0)), "too far");
        assert!(!advances_bounded(&f0, &with(2.0, 1.5, 1.0)), "too short");
        assert!(advances_bounded(&f0, &with(2.0, 1.0, -1.0)), "turning back is allowed");
    }
}
