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
//! Rapier's impulses include its position correction (the bias that pulls
//! a drifting joint back), so the forces carry a part the analytic model
//! does not have; `tests/loads_engine.rs` measures the difference and how
//! it falls with the step.

use super::{EngineError, EngineModel};
use crate::chain::{CarrierLoads, ChainState, CurvatureSide};
use crate::units::Second;
use nalgebra::Vector2;

/// The reason [`EngineModel::run_with_loads`] gives for other substep counts.
const ONE_SUBSTEP: &str = "must be 1 to read the carriers' forces: rapier keeps only the last substep's joint \
                           impulses, which with more substeps are not the force the step applied";

impl EngineModel<'_> {
    /// The force every carrier applied to the dragon over the last step
    /// (N), read as the module doc says; `None` before the first step (no
    /// impulse has been solved) or with more than one substep. Without the
    /// path correction (no path joints) the rail forces are reported as
    /// zero and the drive force is the whole ΔP/Δt.
    pub fn carrier_loads(&self) -> Option<CarrierLoads> {
        let params = &self.cw.world.integration_parameters;
        if self.steps() == 0 || params.num_solver_iterations != 1 {
            return None;
        }
        let world = &self.cw.world;
        let dt = params.dt;
        let mut force = vec![Vector2::zeros(); self.cw.handle_count()];
        for (i, &handle) in self.driver.path_joints().iter().enumerate() {
            let Some(joint) = world.impulse_joints.get(handle) else {
                continue;
            };
            let frame = world.bodies[joint.body1()].position() * joint.data.local_frame1;
            let normal =
                super::convert::vec_from_rapier(frame.rotation.transform_vector(rapier2d_f64::math::Vector::Y));
            force[i + 1] = -normal * (joint.impulses.y / dt);
        }
        let rails: Vector2<f64> = force.iter().skip(1).sum();
        force[0] = (self.cw.momentum() - self.momentum_before) / dt - rails;
        Some(CarrierLoads {
            t: self.time(),
            side: CurvatureSide::At,
            force,
        })
    }

    /// Like [`Self::run`], with the carriers' forces at every sample: the
    /// mean of the forces of the steps within ±`window`/2 (s) of the sample
    /// (each half split into equal steps no longer than `1 / step_hz`), or,
    /// for `window` = 0, of the step that ends there. The mean damps the
    /// solver's ringing, whose part of the forces is larger than the
    /// motion's (measured in `tests/loads_engine.rs`); it differs from the
    /// force at the sample by about window²/24 × its second time derivative.
    /// A sample with no whole window since the start (the first) has no
    /// record, nor has one closer than `window` to the previous sample.
    /// Needs `substeps` = 1 (see the module doc).
    pub fn run_with_loads(
        &mut self,
        sample_times: &[Second],
        window: Second,
    ) -> Result<(Vec<ChainState>, Vec<CarrierLoads>), EngineError> {
        let substeps = self.settings().substeps;
        if substeps != 1 {
            return Err(EngineError::InvalidSetting {
                field: "substeps",
                value: substeps as f64,
                reason: ONE_SUBSTEP,
            });
        }
        let half = 0.5 * window.max(0.0);
        let pieces = (half * self.settings().step_hz).ceil().max(1.0) as usize;
        let mut states = Vec::with_capacity(sample_times.len());
        let mut loads = Vec::with_capacity(sample_times.len());
        for &t in sample_times {
            let whole = t - half > self.time() || (half == 0.0 && t > self.time());
            let mut sum: Option<CarrierLoads> = None;
            let add = |model: &Self, sum: &mut Option<CarrierLoads>| {
                if let Some(l) = model.carrier_loads() {
                    match sum {
                        Some(s) => s.force.iter_mut().zip(&l.force).for_each(|(a, b)| *a += b),
                        None => *sum = Some(l),
                    }
                }
            };
            if whole && half > 0.0 {
                self.advance_to(t - half)?;
                for j in 1..=pieces {
                    self.advance_to(t - half + half * j as f64 / pieces as f64)?;
                    add(self, &mut sum);
                }
            } else {
                self.advance_to(t)?;
                if whole {
                    add(self, &mut sum);
                }
            }
            states.push(self.state());
            if whole && half > 0.0 {
                for j in 1..=pieces {
                    self.advance_to(t + half * j as f64 / pieces as f64)?;
                    add(self, &mut sum);
                }
            }
            if let Some(mut mean) = sum.filter(|_| whole) {
                let count = if half > 0.0 { 2 * pieces } else { 1 };
                mean.force.iter_mut().for_each(|f| *f /= count as f64);
                mean.t = t;
                loads.push(mean);
            }
        }
        Ok((states, loads))
    }
}
