//! The head's front handle moved along the path at constant speed: the
//! input both models share (the analytic and engine models never import
//! each other).
//!
//! Two methods give its native parameter q(t):
//! - closed form: s(t) = s₀ + v·t, then q = q(s) by the path's inverse arc
//!   length (for a spiral, Newton on the closed-form S(θ));
//! - RK4, as the seed paper does, on dq/dt = v / |dP/dq| (for the coil-in
//!   spiral q = −θ, this is dθ/dt = −v / (b·√(1+θ²))), with a fixed step
//!   from t = 0 in both directions, and one partial RK4 step from the
//!   nearest grid point to any other time.

//!
//! The head's speed is constant or, given a [`SpeedProfile`] (`profile.rs`),
//! varies over its arc length or over time; then s(t) comes from the
//! profile's closed-form primitive and RK4 integrates
//! dq/dt = v(t, q) / |dP/dq| with v from the profile.

mod profile;

pub use self::profile::{Interpolation, ProfileAxis, ProfileError, SpeedProfile, MAX_PROFILE_POINTS};

use crate::path::Path;
use crate::units::{Meter, MeterPerSecond, MeterPerSecondSquared, Second};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// How the head's position in time is computed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum HeadIntegrator {
    /// s(t) = s₀ + v·t, inverted in closed form (exact to round-off).
    ClosedForm,
    /// Classical fourth-order Runge–Kutta with the given step (s).
    Rk4 {
        /// Step (s), > 0.
        step: Second,
    },
}

/// Why the head cannot be placed at a time.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum HeadError {
    /// The head runs off the end of the path (a coil-in spiral's centre,
    /// a circle's last lap, an open spline's last point).
    #[error("the head reaches the end of the path (s = {s_end:.6} m) at t = {t_end:.6} s, before t = {t:.6} s")]
    LeavesPath {
        /// Requested time (s).
        t: Second,
        /// Time at which the head reaches the end of the path (s).
        t_end: Second,
        /// Arc length of the path end (m).
        s_end: Meter,
    },
}

/// What sets the head's motion: where it is at t = 0, how fast it goes,
/// how its position is computed, and the time span the RK4 grid covers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeadSpec {
    /// Native path parameter of the head at t = 0.
    pub q0: f64,
    /// Speed along the path (m/s).
    pub speed: MeterPerSecond,
    /// Closed form or RK4.
    pub integrator: HeadIntegrator,
    /// Earliest time (s) the RK4 grid covers.
    pub t_min: Second,
    /// Latest time (s) the RK4 grid covers.
    pub t_max: Second,
}

impl HeadSpec {
    /// The head at native parameter `q0` at t = 0 moving at `speed` (m/s),
    /// placed in closed form at any time (no RK4 grid, so no time span).
    pub fn closed_form(q0: f64, speed: MeterPerSecond) -> Self {
        Self {
            q0,
            speed,
            integrator: HeadIntegrator::ClosedForm,
            t_min: 0.0,
            t_max: 0.0,
        }
    }
}

/// Head motion: at t = 0 the head is at arc length `s0` (m) and it moves
/// forward at `speed` (m/s), or as its speed profile sets.
#[derive(Clone, Debug)]
pub struct HeadMotion {
    s0: Meter,

    speed: MeterPerSecond,
    /// The speed profile, when the speed is not constant.
    profile: Option<Arc<SpeedProfile>>,
    /// The profile's primitive where the head is at t = 0: P(s0) over arc
    /// length, P(0) over time.
    p0: f64,
    integrator: HeadIntegrator,
    /// RK4 grid: q at t = k·step for k ≥ 0 (`forward`) and k ≤ 0 (`backward`).
    forward: Vec<f64>,
    backward: Vec<f64>,
}

impl HeadMotion {
    /// Head motion on `path` as `spec` sets it: at native parameter
    /// `spec.q0` at t = 0; for RK4 the grid covers `[t_min, t_max]` (s).
    pub fn new(path: &dyn Path, spec: HeadSpec) -> Self {
        Self::with_profile(path, spec, None)
    }

    /// Like [`Self::new`], the head's speed set by `profile` when given
    /// (then `spec.speed` is not used): over arc length the head's speed at
    /// s is v(s); over time it is v(t).
    pub fn with_profile(path: &dyn Path, spec: HeadSpec, profile: Option<Arc<SpeedProfile>>) -> Self {
        let HeadSpec {
            q0,
            speed,
            integrator,
            t_min,
            t_max,
        } = spec;
        let s0 = path.s_of_q(q0);
        let p0 = match profile.as_deref() {
            Some(p) if p.axis() == ProfileAxis::ArcLength => p.primitive(s0),
            Some(p) => p.primitive(0.0),
            None => 0.0,
        };
        let mut head = Self {
            s0,

            speed,
            profile,
            p0,
            integrator,
            forward: vec![q0],
            backward: vec![q0],
        };
        if let HeadIntegrator::Rk4 { step } = integrator {
            let (lo, hi) = path.q_range();
            let n_fwd = (t_max.max(0.0) / step).ceil() as usize + 1;
            let n_bwd = ((-t_min).max(0.0) / step).ceil() as usize + 1;
            let (mut forward, mut backward) = (vec![q0], vec![q0]);
            for (grid, h, count) in [(&mut forward, step, n_fwd), (&mut backward, -step, n_bwd)] {
                let mut q = q0;
                for j in 0..count {
                    q = head.rk4_step(path, q, j as f64 * h, h).clamp(lo, hi);
                    grid.push(q);
                    if q == lo || q == hi {
                        break;
                    }
                }
            }
            (head.forward, head.backward) = (forward, backward);
        }
        head
    }

    /// The constant head speed (m/s); with a speed profile, the speed at
    /// t = 0 (use [`Self::speed_at`] for a head that may have a profile).
    pub fn speed(&self) -> MeterPerSecond {
        match self.profile {
            None => self.speed,
            Some(_) => self.speed_at(0.0),
        }
    }
    /// The speed (m/s) if it is constant, `None` with a speed profile.
    pub fn constant_speed(&self) -> Option<MeterPerSecond> {
        self.profile.is_none().then_some(self.speed)
    }
    /// The speed profile, if the speed is not constant.
    pub fn profile(&self) -> Option<&SpeedProfile> {
        self.profile.as_deref()
    }

    /// Arc length (m) of the head at time `t` (s), in closed form (off
    /// the path's ends too: [`Self::q_at`] checks them).
    pub fn s_at(&self, t: Second) -> Meter {
        match self.profile.as_deref() {
            None => self.s0 + self.speed * t,
            Some(p) => match p.axis() {
                ProfileAxis::ArcLength => p.inverse_primitive(self.p0 + t),
                ProfileAxis::Time => self.s0 + (p.primitive(t) - self.p0),
            },
        }
    }

    /// Time (s) at which the head is at arc length `s` (m).
    pub fn t_of_s(&self, s: Meter) -> Second {
        match self.profile.as_deref() {
            None => (s - self.s0) / self.speed,
            Some(p) => match p.axis() {
                ProfileAxis::ArcLength => p.primitive(s) - self.p0,
                ProfileAxis::Time => p.inverse_primitive(s - self.s0 + self.p0),
            },
        }
    }

    /// Head speed (m/s) along the path at time `t` (s).
    pub fn speed_at(&self, t: Second) -> MeterPerSecond {
        match self.profile.as_deref() {
            None => self.speed,
            Some(p) => match p.axis() {
                ProfileAxis::ArcLength => p.speed(self.s_at(t)),
                ProfileAxis::Time => p.speed(t),
            },
        }
    }

    /// Head's tangential acceleration dv/dt (m/s²) at time `t` (s): zero at
    /// constant speed; v'(s)·v(s) over arc length, v'(t) over time. At a
    /// profile point where the slope jumps, the slope ahead.
    pub fn accel_at(&self, t: Second) -> MeterPerSecondSquared {
        match self.profile.as_deref() {
            None => 0.0,
            Some(p) => match p.axis() {
                ProfileAxis::ArcLength => {
                    let (v, dv_ds) = p.speed_and_slope(self.s_at(t));
                    dv_ds * v
                }
                ProfileAxis::Time => p.speed_and_slope(t).1,
            },
        }
    }

    /// The head's speed (m/s) for the RK4 stage at time `t` (s) and path
    /// parameter `q`.
    fn stage_speed(&self, path: &dyn Path, t: Second, q: f64) -> MeterPerSecond {
        match self.profile.as_deref() {
            None => self.speed,
            Some(p) => match p.axis() {
                ProfileAxis::ArcLength => p.speed(path.s_of_q(q)),
                ProfileAxis::Time => p.speed(t),
            },
        }
    }

    /// One RK4 step of dq/dt = v(t, q) / |dP/dq| from q at time t over h.
    fn rk4_step(&self, path: &dyn Path, q: f64, t: Second, h: Second) -> f64 {
        rk4_step(path, q, t, h, |t, q| self.stage_speed(path, t, q))
    }
    /// The integrator in use.
    pub fn integrator(&self) -> HeadIntegrator {
        self.integrator
    }
    /// Arc length of the head at t = 0 (m).
    pub fn s0(&self) -> Meter {
        self.s0
    }

    /// Native parameter of the head at time `t` (s).
    pub fn q_at(&self, path: &dyn Path, t: Second) -> Result<f64, HeadError> {
        let (s_lo, s_hi) = path.s_range();
        let s = self.s_at(t);
        if s > s_hi || s < s_lo {
            let s_end = if s > s_hi { s_hi } else { s_lo };
            return Err(HeadError::LeavesPath {
                t,
                t_end: self.t_of_s(s_end),
                s_end,
            });
        }
        match self.integrator {
            HeadIntegrator::ClosedForm => Ok(path.q_of_s(s)),
            HeadIntegrator::Rk4 { step } => {
                let k = (t / step).round();
                let grid = if k >= 0.0 { &self.forward } else { &self.backward };
                let idx = k.abs() as usize;
                let Some(&q_grid) = grid.get(idx) else {
                    return Ok(path.q_of_s(s));
                };
                let rest = t - k * step;
                Ok(if rest == 0.0 {
                    q_grid
                } else {
                    let (lo, hi) = path.q_range();
                    self.rk4_step(path, q_grid, k * step, rest).clamp(lo, hi)
                })
            }
        }
    }
}

/// One RK4 step of dq/dt = v(t, q) / |dP/dq| from q at time t over time
/// h, with the head speed `v` (m/s) at a stage's time and parameter. For a
/// constant `v` the stages are exactly `v / |dP/dq|`.
fn rk4_step(path: &dyn Path, q: f64, t: Second, h: Second, v: impl Fn(Second, f64) -> MeterPerSecond) -> f64 {
    let f = |t: Second, q: f64| v(t, q) / speed_scale(path, q);
    let k1 = f(t, q);
    let k2 = f(t + 0.5 * h, q + 0.5 * h * k1);
    let k3 = f(t + 0.5 * h, q + 0.5 * h * k2);
    let k4 = f(t + h, q + h * k3);
    q + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
}

/// |dP/dq| (m per unit of q): the path's speed per unit of its native
/// parameter, the denominator of every RK4 stage.
fn speed_scale(path: &dyn Path, q: f64) -> f64 {
    path.speed(q)
}
