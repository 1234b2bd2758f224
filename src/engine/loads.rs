//! The carriers' forces as rapier's own answer: the impulses its solver
//! applied to the boards over the last step, divided by the step.
//!
//! What rapier stores (rapier2d-f64 0.36.1, `ImpulseJoint::impulses`, a
//! `DVec3` in 2D: x, y linear, z angular): the accumulated impulse λ of each
//! locked degree of freedom over the *last substep* of the step. Each
//! substep rebuilds the joint rows (`JointConstraintBuilder::update`, rows
//! from zero or from the warm seed), the biased and the unbiased
//! (stabilisation) passes add to the same row impulse
//! (`staged_island_solver/solve.rs`), and `writeback_impulses` copies it
//! into the joint after the last substep. The impulse of a locked linear
//! axis i acts along column i of the joint's world frame on body 1,
//! R(body1)·R(local_frame1), with a plus sign on body 1 and a minus sign on
//! body 2 (`JointConstraint::solve_generic`).
//!
//! Measured (a 22-board dragon on a 12 m circle, and question 1; the
//! boards' momentum P read before and after one step):
//! - with one substep, ΔP/Δt equals the sum of the forces read from the
//!   joints to 1e-11 N in y, but not in x: the head's revolute joint's
//!   stored x impulse is 0.1–0.4 N (a third of the force) away from what
//!   the bodies received, at 120 and 480 Hz alike, while the path joints
//!   agree with the analytic rail forces to 1e-3;
//! - with four substeps (the default) the stored impulses are not the
//!   substep's force at all (their sum was −0.09 × ΔP/Δt on the circle).
//!
//! So the engine's loads need `substeps: 1` ([`EngineModel::run_with_loads`]
//! refuses others), and are read as:
//! - rail force of handle i ≥ 1: −λ_y e_y / Δt of its pin-slot joint
//!   (ground = body 1, board = body 2; only the axis y, normal to the slot,
//!   is locked), the force on the board;
//! - drive force: what the rest of the boards' momentum change needs,
//!   ΔP/Δt − Σ rail forces: the impulse rapier's solver put through the
//!   head joint (the hinges between boards cancel in P), since the head
//!   joint's own stored x impulse is not it.
//!
//! # Why a step's force rings, and the window that reads through it
//!
//! Measured on question 1 (t = 0..30 s, one substep; the engine's force of
//! every step against the analytic force at the step's midpoint, the
//! December 2026 runs in `tests/loads_engine.rs`):
//! - the difference is not step-to-step noise (its lag-one
//!   autocorrelation is 0.999–1.000 at 240–1920 Hz) and not the position
//!   correction's share of the impulses: it is a standing wave of the whole
//!   chain, in phase with a swing of the handles' positions of a few
//!   microns about the analytic ones. With one Gauss–Seidel sweep per step
//!   a change of force travels about one hinge per step (see `adaptive.rs`),
//!   so the chain's slowest mode has the quarter-wave period of a chain of
//!   N boards fixed at the head and free at the tail, 4·N steps: measured
//!   about 4, 2, 1 and 0.5 s at 240, 480, 960 and 1920 Hz (4·223 steps is
//!   3.7, 1.9, 0.93 and 0.46 s). Its amplitude is the same at every rate
//!   (about 0.26 N in the drive force, 0.06 N in a rail force; the force of
//!   a spring whose stiffness grows as 1/Δt², whose swing shrinks as Δt²),
//!   and nothing damps it, so a step's force differs from the analytic one
//!   by that amplitude at any step: the plateau of the first measurements
//!   (0.088 / 0.17 / 0.26 N at 240 / 480 / 960 Hz, where the error control
//!   used 4 / 2 / 1 sweeps, and more sweeps made the wave faster, not
//!   smaller);
//! - rapier's impulses are the whole of what moved the boards: the biased
//!   pass, the position integration and the unbiased (stabilisation) pass
//!   of a substep add to the same row impulse, and with one substep the
//!   stored impulse of a slot is exactly the step's impulse (the sum of the
//!   y impulses equals ΔP to 1e-11 N·s). Reading the velocity pass alone
//!   would not remove the wave, which is in the bodies' motion.
//!
//! So [`EngineModel::run_with_loads`] reads the force through a triangular
//! window of half-width [`EngineModel::ringing_period`] (4·N steps) centred
//! on each sample: the triangle's response vanishes at the period 4·N
//! steps and its harmonics and falls as 1/f² between them, and it leaves a
//! smooth force changed by only h²/12 times its second time derivative
//! (h the half-width). Each handle's force is averaged in the frame of the
//! board that carries it and turned back with that board at the sample:
//! averaged in the world frame, a force that turns with its handle along
//! the spiral comes out short by h²ω²/12 of itself (measured 3.5e-2 N on a
//! rail force at 240 Hz, against 1.2e-2 N in the board frames). Through it
//! the difference falls with the step, about as Δt (question 1, the
//! samples of t = 0..30 s whose window lies inside the run, drive /
//! largest rail force difference): 4.6e-2 / 1.2e-2 N at 240 Hz, 2.9e-2 /
//! 7.5e-3 N at 480 Hz, 1.2e-2 / 3.1e-3 N at 960 Hz (`tests/loads_engine.rs`),
//! and 5.8e-3 / 1.5e-3 N at 1920 Hz with the same filter applied offline. The price is time resolution: a
//! force that changes within the window (the turnaround's near-divergence
//! at t = 12.86 s) is averaged over it.
//!
//! One more thing the first step cannot give: rapier computes the bodies'
//! masses inside its first step, so the momentum before it reads zero;
//! the force of the first step is never reported.

use super::{EngineError, EngineModel};
use crate::chain::{CarrierLoads, ChainState, CurvatureSide};
use crate::units::Second;
use nalgebra::{Rotation2, Vector2};
use std::collections::VecDeque;

/// The reason [`EngineModel::run_with_loads`] gives for other substep counts.
const ONE_SUBSTEP: &str = "must be 1 to read the carriers' forces: rapier keeps only the last substep's joint \
                           impulses, which with more substeps are not the force the step applied";

/// The reason [`EngineModel::run_with_loads`] gives for multibody chunks.
const ONE_BOARD_CHUNKS: &str = "must be 1 to read the carriers' forces: the force reading and its ringing window \
                                were measured on the all-impulse chain only (the window's period counts impulse \
                                hinges, see `chunks.rs`)";

/// The reason [`EngineModel::run_with_loads`] gives for graded masses.
const REAL_MASSES: &str = "must be 1 to read the carriers' forces: the joint impulses the forces are read from \
                           depend on the board masses, so they are the real forces only with the real masses";

impl EngineModel<'_> {
    /// The force on the board at handle `i` ≥ 1 from its pin-slot joint
    /// over the last step (N): −λ_y e_y / Δt, with λ_y rapier's stored
    /// impulse of the locked axis (normal to the slot) and e_y that axis in
    /// the world (ground = body 1, board = body 2). The one place the joint
    /// impulses are read; zero where the path correction is off.
    fn rail_force(&self, i: usize) -> Vector2<f64> {
        let world = &self.cw.world;
        let Some(joint) = self
            .driver
            .path_joints()
            .get(i - 1)
            .and_then(|&handle| world.impulse_joints.get(handle))
        else {
            return Vector2::zeros();
        };
        let frame = world.bodies[joint.body1()].position() * joint.data.local_frame1;
        let normal = super::convert::vec_from_rapier(frame.rotation.transform_vector(rapier2d_f64::math::Vector::Y));
        -normal * (joint.impulses.y / world.integration_parameters.dt)
    }

    /// The force every carrier applied to the dragon over the last step
    /// (N), read as the module doc says, stamped with the step's end;
    /// `None` before the second step (the first step's momentum change is
    /// unreadable, see the module doc) or with more than one substep.
    /// Without the path correction (no path joints) the rail forces are
    /// reported as zero and the drive force is the whole ΔP/Δt.
    pub fn carrier_loads(&self) -> Option<CarrierLoads> {
        let params = &self.cw.world.integration_parameters;
        if self.steps() < 2 || params.num_solver_iterations != 1 {
            return None;
        }
        let mut force: Vec<Vector2<f64>> = (0..self.cw.handle_count())
            .map(|i| if i == 0 { Vector2::zeros() } else { self.rail_force(i) })
            .collect();
        let rails: Vector2<f64> = force.iter().skip(1).sum();
        force[0] = (self.cw.momentum() - self.momentum_before) / params.dt - rails;
        Some(CarrierLoads {
            t: self.time(),
            side: CurvatureSide::At,
            force,
        })
    }

    /// The angle (rad) of the board that carries each handle (board 0 for
    /// handle 0, board i − 1 for handle i), turned back by half a step of
    /// its angular velocity when `mid_step`: the frames the window
    /// averages the forces in.
    fn carrier_board_angles(&self, mid_step: bool) -> Vec<f64> {
        let back = if mid_step {
            0.5 * self.cw.world.integration_parameters.dt
        } else {
            0.0
        };
        (0..self.cw.handle_count())
            .map(|i| {
                let body = &self.cw.world.bodies[self.cw.boards[self.cw.handle_anchor(i).0]];
                body.rotation().angle() - back * body.angvel()
            })
            .collect()
    }

    /// The period (s) of the chain's slowest solver mode at one sweep per
    /// step, 4·N steps for N boards (measured, see the module doc): the
    /// half-width of the window [`Self::run_with_loads`] should be given.
    pub fn ringing_period(&self) -> Second {
        ringing_period(self.cw.handle_count() - 1, self.settings().step_hz)
    }

    /// Like [`Self::run`], with the carriers' forces at every sample.
    ///
    /// With `half_width` h > 0 (s), the force at a sample t is the mean of
    /// the steps' forces weighted by the triangle 1 − |τ − t|/h, τ each
    /// step's midpoint, over the steps within h of t; give it
    /// [`Self::ringing_period`] to read through the solver's ringing (module
    /// doc). The run steps no further than the last sample, so within h of
    /// the run's ends the window is cut (its weights renormalised, so the
    /// force there is the mean of one side, late by up to h/3 at the
    /// start and early by as much at the end); a sample without any step
    /// in its window has no record.
    /// With h = 0 the force is that of the step ending at the sample (none
    /// where no step ends there). Needs `substeps` = 1 (see the module doc).
    /// It keeps at most 2h × `step_hz` steps' forces of every handle.
    pub fn run_with_loads(
        &mut self,
        sample_times: &[Second],
        half_width: Second,
    ) -> Result<(Vec<ChainState>, Vec<CarrierLoads>), EngineError> {
        // Every setting these readings need, with the value it must have (1).
        let s = self.settings();
        let required = [
            ("substeps", s.substeps as f64, ONE_SUBSTEP),
            ("chunk_boards", s.chunk_boards as f64, ONE_BOARD_CHUNKS),
            ("mass_grading", s.mass_grading, REAL_MASSES),
        ];
        if let Some(&(field, value, reason)) = required.iter().find(|(_, value, _)| *value != 1.0) {
            return Err(EngineError::InvalidSetting { field, value, reason });
        }
        let h = if half_width.is_finite() {
            half_width.max(0.0)
        } else {
            0.0
        };
        let mut states = Vec::with_capacity(sample_times.len());
        let mut loads = Vec::with_capacity(sample_times.len());
        if h == 0.0 {
            for &t in sample_times {
                let stepped = t > self.time();
                self.advance_to(t)?;
                states.push(self.state());
                if let Some(mut l) = self.carrier_loads().filter(|_| stepped) {
                    l.t = t;
                    loads.push(l);
                }
            }
            return Ok((states, loads));
        }
        let mut window = Window::new(h);
        for (k, &t) in sample_times.iter().enumerate() {
            let t0 = self.time();
            if !(t - t0).is_finite() || t < t0 - 1e-12 * (1.0 + t0.abs()) {
                // advance_to names the error.
                self.advance_to(t)?;
            }
            let n = ((t - t0) * self.settings().step_hz - 1e-9).ceil().max(0.0) as usize;
            for j in 1..=n {
                let t_end = if j == n { t } else { t0 + (t - t0) * j as f64 / n as f64 };
                let t_before = self.time();
                self.advance_to(t_end)?;
                if let Some(l) = self.carrier_loads() {
                    window.push(0.5 * (t_before + t_end), l.force, &self.carrier_board_angles(true));
                }
                window.finish_until(self.time(), &mut loads);
                window.forget_before(t);
            }
            states.push(self.state());
            window.waiting.push_back((t, self.carrier_board_angles(false)));
            window.forget_before(sample_times.get(k + 1).copied().unwrap_or(t));
        }
        window.finish_until(f64::INFINITY, &mut loads);
        Ok((states, loads))
    }
}

/// Half-width of the force window in steps per board: the period of the
/// chain's slowest solver mode (module doc).
const RINGING_STEPS_PER_BOARD: f64 = 4.0;

/// The period (s) of the slowest solver mode of a chain of `boards` boards
/// stepped at `step_hz` (Hz): 4·N steps, the half-width of the engine's
/// force window ([`EngineModel::ringing_period`] of a built model).
pub fn ringing_period(boards: usize, step_hz: f64) -> Second {
    RINGING_STEPS_PER_BOARD * boards as f64 / step_hz
}

/// The steps' forces a triangular window needs, and the samples waiting
/// for their window to pass.
struct Window {
    /// Half-width (s).
    h: Second,
    /// Each kept step's midpoint (s) and forces (N), each in the frame of
    /// the board carrying its handle at that midpoint, in time order.
    steps: VecDeque<(Second, Vec<Vector2<f64>>)>,
    /// Samples whose window has not passed yet, in time order, with the
    /// angles (rad) of the boards carrying the handles there.
    waiting: VecDeque<(Second, Vec<f64>)>,
}

impl Window {
    fn new(h: Second) -> Self {
        Self {
            h,
            steps: VecDeque::new(),
            waiting: VecDeque::new(),
        }
    }

    /// Keeps a step's forces (N, world frame), turned into the frames of
    /// the boards at `angles` (rad).
    fn push(&mut self, mid: Second, mut force: Vec<Vector2<f64>>, angles: &[f64]) {
        force
            .iter_mut()
            .zip(angles)
            .for_each(|(f, &a)| *f = Rotation2::new(-a) * *f);
        self.steps.push_back((mid, force));
    }

    /// Forgets the steps that neither a waiting sample nor one at `next`
    /// (s) or later needs, so that memory stays within the window.
    fn forget_before(&mut self, next: Second) {
        let earliest = self.waiting.front().map_or(next, |w| w.0).min(next);
        while self.steps.front().is_some_and(|(mid, _)| *mid <= earliest - self.h) {
            self.steps.pop_front();
        }
    }

    /// Records the waiting samples whose window ends by `now` (s).
    fn finish_until(&mut self, now: Second, out: &mut Vec<CarrierLoads>) {
        while let Some((t, _)) = self.waiting.front() {
            if t + self.h > now + 1e-12 * (1.0 + now.abs()) {
                break;
            }
            let Some((t, angles)) = self.waiting.pop_front() else {
                break;
            };
            let mut weight = 0.0;
            let mut force: Vec<Vector2<f64>> = Vec::new();
            for (mid, f) in &self.steps {
                let w = 1.0 - (mid - t).abs() / self.h;
                if w <= 0.0 {
                    continue;
                }
                if force.is_empty() {
                    force = vec![Vector2::zeros(); f.len()];
                }
                force.iter_mut().zip(f).for_each(|(a, b)| *a += b * w);
                weight += w;
            }
            if weight > 0.0 {
                force
                    .iter_mut()
                    .zip(&angles)
                    .for_each(|(f, &a)| *f = Rotation2::new(a) * (*f / weight));
                out.push(CarrierLoads {
                    t,
                    side: CurvatureSide::At,
                    force,
                });
            }
        }
    }
}
