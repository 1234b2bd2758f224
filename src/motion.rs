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

use crate::path::Path;
use crate::units::{Meter, MeterPerSecond, Second};
use serde::{Deserialize, Serialize};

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
    /// The head runs off the end of the path (a spiral's centre).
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
/// forward at `speed` (m/s).
#[derive(Clone, Debug)]
pub struct HeadMotion {
    s0: Meter,

    speed: MeterPerSecond,
    integrator: HeadIntegrator,
    /// RK4 grid: q at t = k·step for k ≥ 0 (`forward`) and k ≤ 0 (`backward`).
    forward: Vec<f64>,
    backward: Vec<f64>,
}

impl HeadMotion {
    /// Head motion on `path` as `spec` sets it: at native parameter
    /// `spec.q0` at t = 0; for RK4 the grid covers `[t_min, t_max]` (s).
    pub fn new(path: &dyn Path, spec: HeadSpec) -> Self {
        let HeadSpec {
            q0,
            speed,
            integrator,
            t_min,
            t_max,
        } = spec;
        let mut head = Self {
            s0: path.s_of_q(q0),

            speed,
            integrator,
            forward: vec![q0],
            backward: vec![q0],
        };
        if let HeadIntegrator::Rk4 { step } = integrator {
            let (lo, hi) = path.q_range();
            let n_fwd = (t_max.max(0.0) / step).ceil() as usize + 1;
            let n_bwd = ((-t_min).max(0.0) / step).ceil() as usize + 1;
            for (grid, h, count) in [(&mut head.forward, step, n_fwd), (&mut head.backward, -step, n_bwd)] {
                let mut q = q0;
                for _ in 0..count {
                    q = rk4_step(path, q, h, speed).clamp(lo, hi);
                    grid.push(q);
                    if q == lo || q == hi {
                        break;
                    }
                }
            }
        }
        head
    }

    /// Head speed (m/s).
    pub fn speed(&self) -> MeterPerSecond {
        self.speed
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
        let s = self.s0 + self.speed * t;
        if s > s_hi || s < s_lo {
            let s_end = if s > s_hi { s_hi } else { s_lo };
            return Err(HeadError::LeavesPath {
                t,
                t_end: (s_end - self.s0) / self.speed,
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
                    rk4_step(path, q_grid, rest, self.speed).clamp(lo, hi)
                })
            }
        }
    }
}

/// One RK4 step of dq/dt = v / |dP/dq| from q over time h.
fn rk4_step(path: &dyn Path, q: f64, h: Second, v: MeterPerSecond) -> f64 {
    let f = |q: f64| v / path.speed(q);
    let k1 = f(q);
    let k2 = f(q + 0.5 * h * k1);
    let k3 = f(q + 0.5 * h * k2);
    let k4 = f(q + h * k3);
    q + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
}
