//! What moves the chain: the kinematic head, and the path joints that hold
//! every trailing handle on the path.
//!
//! Before each step of length Δt:
//! - the head body gets its next position P(q_head(t + Δt)) by
//!   `set_next_kinematic_translation` (rapier derives its velocity);
//! - each trailing handle i, now at x_i with velocity v_i and acceleration
//!   a_i ≈ (v_i − v_i⁻)/Δt⁻, is predicted at x̂_i = x_i + v_i·Δt + a_i·Δt²/2;
//!   its pin-slot joint against the ground is re-anchored at P(q̂_i), the path
//!   point nearest x̂_i, with the slot axis along the secant
//!   P(q̂_i) − P(q_i) over the step. The slot is the path's chord through
//!   where the handle is and where it will be, so the error left is second
//!   order in the prediction error; rapier then solves every joint row
//!   (hinges, head, slots) together. No pose is ever written by hand.
//!
//! # Cost
//!
//! The new frames are written in one pass over the ground body's joints
//! (`ImpulseJointSet::map_attached_joints_mut`), which are exactly the path
//! joints. `ImpulseJointSet::get_mut` per joint, as before, did the same
//! writes but also queued each joint as "modified", and rapier 0.36 turns
//! every queued joint into an island link event that its island manager
//! replays in the next step (a hash lookup per joint: about 2 % of a step
//! on question 1). Either way rapier rebuilds its joint assembly (colouring,
//! SIMD chunks, builders) in every step, since a joint's frames are baked
//! into its builder; that rebuild, about 10 % of a step, is the price of
//! moving the slots, and no rapier 0.36 API changes a frame without it.

use super::convert::to_rapier;
use super::projection::{project, OnPath};
use super::world::ChainWorld;
use super::EngineError;
use crate::chain::ChainState;
use crate::path::Path;
use crate::units::Second;
use nalgebra::{Point2, Vector2};
use rapier2d_f64::prelude::*;

/// The path joints and the history the prediction needs.
pub(crate) struct Driver {
    /// Pin-slot joint of handle i at index i − 1; empty when the path
    /// correction is off.
    joints: Vec<ImpulseJointHandle>,
    /// Velocity (m/s) of each handle at the previous step.
    v_prev: Vec<Vector2<f64>>,
    /// Length of the previous step (s); 0 before the first.
    dt_prev: Second,
    /// Slot anchor (m) and unit axis of handle i at index i − 1, computed
    /// while the world is borrowed immutably, then written into the joints.
    slots: Vec<(Point2<f64>, Vector2<f64>)>,
    /// Predicted path parameter of each handle at the end of the step, and
    /// the path sample there: the warm start of the next health check.
    pub predicted: OnPath,
}

impl Driver {
    /// The pin-slot joint of handle i at index i − 1 (empty when the path
    /// correction is off): the rail forces are read from their impulses.
    pub fn path_joints(&self) -> &[ImpulseJointHandle] {
        &self.joints
    }

    /// Creates the path joints (when `correction`) anchored at the initial
    /// handle positions of `state`.
    pub fn new(cw: &mut ChainWorld, state: &ChainState, correction: bool) -> Self {
        let n = cw.handle_count();
        let mut joints = Vec::new();
        if correction {
            for i in 1..n {
                let (k, local) = cw.handle_anchor(i);
                let mut slot: GenericJoint = PinSlotJointBuilder::new(to_rapier_dir(state.tangent[i]))
                    .local_anchor1(to_rapier(state.position[i]))
                    .local_anchor2(local)
                    .contacts_enabled(false)
                    .into();
                // Which slot this joint is, for the one-pass re-anchoring.
                slot.user_data = SLOT_TAG | (i - 1) as u128;
                joints.push(cw.world.impulse_joints.insert(cw.ground, cw.boards[k], slot, true));
            }
        }
        let v_prev = (0..n).map(|i| state.tangent[i] * state.speed[i]).collect();
        Self {
            slots: vec![(Point2::origin(), Vector2::x()); joints.len()],
            joints,
            v_prev,
            dt_prev: 0.0,
            predicted: OnPath::default(),
        }
    }

    /// Sets the head's next position P(`q_head_next`) and re-anchors every
    /// path joint for a step of `dt` (s). `now` holds each handle's current
    /// nearest path parameter and sample (from the last health check).
    pub fn prepare(
        &mut self,
        cw: &mut ChainWorld,
        path: &dyn Path,
        now: &OnPath,
        q_head_next: f64,
        t: Second,
        dt: Second,
    ) -> Result<(), EngineError> {
        let head_next = path.sample(q_head_next);
        if let Some(head) = cw.world.bodies.get_mut(cw.head) {
            head.set_next_kinematic_translation(to_rapier(head_next.point));
        }
        if self.predicted.q.len() != now.q.len() {
            self.predicted = now.clone();
        }
        self.predicted.q[0] = q_head_next;
        self.predicted.at[0] = head_next;
        let inv_dt_prev = if self.dt_prev > 0.0 { 1.0 / self.dt_prev } else { 0.0 };
        let correcting = !self.joints.is_empty();
        for i in 1..cw.handle_count() {
            let (x, v) = cw.handle_motion(i);
            let a = (v - self.v_prev[i]) * inv_dt_prev;
            self.v_prev[i] = v;
            let here = &now.at[i];
            let predicted = x + v * dt + a * (0.5 * dt * dt);
            // Warm start: the current parameter moved on by the tangential speed.
            let hint = now.q[i] + v.dot(&here.dp) / here.dp.norm_squared() * dt;
            let (q_pred, target) =
                project(path, predicted, hint, &path.sample(hint)).ok_or_else(|| EngineError::LostPath {
                    t,
                    board: i - 1,
                    handle: i,
                    position: format!("({:.6e}, {:.6e}) m", predicted.x, predicted.y),
                })?;
            self.predicted.q[i] = q_pred;
            self.predicted.at[i] = target;
            if correcting {
                let secant = target.point - here.point;
                let len = secant.norm();
                let axis = if len > 1e-9 { secant / len } else { target.tangent() };
                self.slots[i - 1] = (target.point, axis);
            }
        }
        if correcting {
            // One pass over the ground's joints (the path joints) rather
            // than a `get_mut` per joint: see the module doc.
            let slots = &self.slots;
            cw.world
                .impulse_joints
                .map_attached_joints_mut(cw.ground, |_, _, _, joint| {
                    if let Some(&(anchor, axis)) = slot_index(joint.data.user_data).and_then(|k| slots.get(k)) {
                        joint
                            .data
                            .set_local_anchor1(to_rapier(anchor))
                            .set_local_axis1(to_rapier_dir(axis));
                    }
                });
        }
        self.dt_prev = dt;
        Ok(())
    }
}

/// Marks a joint's `user_data` as a path joint; the low bits hold its slot
/// index (handle i − 1).
const SLOT_TAG: u128 = 1 << 64;

/// The slot index of a joint from its `user_data`, if it is a path joint.
fn slot_index(user_data: u128) -> Option<usize> {
    (user_data & SLOT_TAG != 0).then(|| (user_data & u128::from(u64::MAX)) as usize)
}

/// A unit direction as a rapier vector.
fn to_rapier_dir(v: Vector2<f64>) -> Vector {
    super::convert::vec_to_rapier(v)
}
