//! The rapier world of one dragon: a dynamic body with a cuboid collider per
//! board, revolute joints at the shared handles (no contacts between
//! neighbours; impulse joints, or multibody chunks, see `chunks.rs`), a kinematic body carrying the head's front handle, and a
//! fixed ground body that the path joints of `drive.rs` hang from.
//!
//! Board frame: the local x axis points from the rear hole to the front
//! hole, the origin is midway between them, so the front hole is at
//! (+L_k/2, 0) and the rear hole at (−L_k/2, 0), L_k the handle spacing.

use super::chunks::{join_boards, sync_link_velocities, BoardMotion};
use super::convert::{point_from_rapier, to_rapier, vec_from_rapier, vec_to_rapier};
use super::EngineSettings;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use nalgebra::{Point2, Vector2};
use rapier2d_f64::prelude::*;

/// The rapier state of the dragon and the handles of every part.
pub(crate) struct ChainWorld {
    /// All rapier sets and pipelines.
    pub world: PhysicsWorld,
    /// Fixed body at the origin with identity pose: path joints hang from it,
    /// so its local frame is the world frame.
    pub ground: RigidBodyHandle,
    /// Kinematic body carrying handle 0.
    pub head: RigidBodyHandle,
    /// One dynamic body per board, front to back.
    pub boards: Vec<RigidBodyHandle>,
    /// The collider of each board; its `user_data` is the board index.
    pub colliders: Vec<ColliderHandle>,
    /// Half the handle spacing L_k/2 of each board (m).
    pub half_spacing: Vec<f64>,
    /// The root board of every multibody chunk (empty without chunks).
    chunk_roots: Vec<RigidBodyHandle>,
}

/// Velocity (m/s) of a handle from its state: speed along the path tangent.
fn handle_velocity(state: &ChainState, i: usize) -> Vector2<f64> {
    state.tangent[i] * state.speed[i]
}

impl ChainWorld {
    /// Builds the world with every board placed from `state` (positions,
    /// tangents and speeds of all handles), time step `dt` (s) and
    /// `substeps` solver substeps.
    pub fn build(dragon: &DragonSpec, state: &ChainState, settings: &EngineSettings) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        let params = &mut world.integration_parameters;
        params.dt = settings.dt();
        params.num_solver_iterations = settings.substeps;
        params.num_internal_pgs_iterations = settings.pgs_iterations;
        params.warmstart_joints = settings.warmstart_joints;
        params.max_ccd_substeps = 0;

        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let head = world.insert_body(
            RigidBodyBuilder::kinematic_position_based()
                .translation(to_rapier(state.position[0]))
                .linvel(vec_to_rapier(handle_velocity(state, 0)))
                .can_sleep(false),
        );

        let n = dragon.board_count();
        let mut boards = Vec::with_capacity(n);
        let mut colliders = Vec::with_capacity(n);
        let mut half_spacing = Vec::with_capacity(n);
        let mut angle = Vec::with_capacity(n);
        let mut linvel = Vec::with_capacity(n);
        let mut angvel = Vec::with_capacity(n);
        for (k, spec) in dragon.boards().iter().enumerate() {
            let (front, rear) = (state.position[k], state.position[k + 1]);
            let (v_front, v_rear) = (handle_velocity(state, k), handle_velocity(state, k + 1));
            let d = front - rear;
            // A rigid board: the centre moves with the mean of its handles,
            // and ω = d × (v_front − v_rear) / |d|².
            let omega = d.perp(&(v_front - v_rear)) / d.norm_squared();
            // The dragon's mass model (`BoardSpec::mass`, `inertia`); until
            // the loads were read from the joints the engine used a fixed
            // 18 kg/m², which only the solver's conditioning felt.
            // Graded by `mass_grading` (1 = real): the conditioning only.
            let factor = settings.mass_factor(k);
            let (mass, inertia) = (spec.mass() * factor, spec.inertia() * factor);
            let body = RigidBodyBuilder::dynamic()
                // Mass set on the body, not from the collider, so that turning
                // collision detection on and off leaves the dynamics unchanged.
                .additional_mass_properties(MassProperties::new(Vector::ZERO, mass, inertia))
                .translation(to_rapier(nalgebra::center(&front, &rear)))
                .rotation(d.y.atan2(d.x))
                .linvel(vec_to_rapier((v_front + v_rear) * 0.5))
                .angvel(omega)
                .can_sleep(false);
            let collider = ColliderBuilder::cuboid(0.5 * spec.length, 0.5 * spec.width)
                .density(0.0)
                .friction(0.0)
                // Off until a contact search turns it on (see `set_collisions`).
                .enabled(false)
                .active_events(ActiveEvents::COLLISION_EVENTS)
                // Detected and reported, never pushed apart: the first contact
                // ends the motion the contest asks about.
                .solver_groups(InteractionGroups::none())
                .user_data(k as u128);
            let (b, c) = world.insert(body, collider);
            boards.push(b);
            colliders.push(c);
            half_spacing.push(0.5 * spec.spacing());
            angle.push(d.y.atan2(d.x));
            linvel.push(vec_to_rapier((v_front + v_rear) * 0.5));
            angvel.push(omega);
        }

        let motion = BoardMotion {
            angle: &angle,
            linvel: &linvel,
            angvel: &angvel,
        };
        let chunk_roots = join_boards(&mut world, head, &boards, &half_spacing, &motion, settings.chunk_boards);
        Self {
            world,
            ground,
            head,
            boards,
            colliders,
            half_spacing,
            chunk_roots,
        }
    }

    /// Brings the multibody links' body velocities up to the end of the
    /// step just taken (see `chunks.rs`); nothing without chunks.
    pub fn after_step(&mut self) {
        if !self.chunk_roots.is_empty() {
            sync_link_velocities(&mut self.world, &self.chunk_roots);
        }
    }

    /// Turns collision detection of every board on or off. Only the contact
    /// search needs it; elsewhere it would cost a broad and narrow phase per
    /// step for nothing, since contacts never act on the boards.
    pub fn set_collisions(&mut self, on: bool) {
        for &c in &self.colliders {
            if let Some(col) = self.world.colliders.get_mut(c) {
                col.set_enabled(on);
            }
        }
    }

    /// Number of handles (boards + 1).
    pub fn handle_count(&self) -> usize {
        self.boards.len() + 1
    }

    /// Board carrying handle `i` in a hole and its local anchor: the front
    /// hole of board 0 for handle 0, the rear hole of board i−1 otherwise.
    pub fn handle_anchor(&self, i: usize) -> (usize, Vector) {
        if i == 0 {
            (0, Vector::new(self.half_spacing[0], 0.0))
        } else {
            (i - 1, Vector::new(-self.half_spacing[i - 1], 0.0))
        }
    }

    /// World position (m) and velocity (m/s) of handle `i` as carried by its board.
    pub fn handle_motion(&self, i: usize) -> (Point2<f64>, Vector2<f64>) {
        let (k, local) = self.handle_anchor(i);
        let body = &self.world.bodies[self.boards[k]];
        let p = body.position().transform_point(local);
        (point_from_rapier(p), vec_from_rapier(body.velocity_at_point(p)))
    }

    /// World position (m) of the front hole of board `k`, the second body at
    /// handle `k` (for `1 <= k < boards`).
    pub fn front_hole(&self, k: usize) -> Point2<f64> {
        let body = &self.world.bodies[self.boards[k]];
        point_from_rapier(body.position().transform_point(Vector::new(self.half_spacing[k], 0.0)))
    }

    /// Total linear momentum of the boards (kg·m/s).
    pub fn momentum(&self) -> Vector2<f64> {
        self.boards.iter().fold(Vector2::zeros(), |p, &b| {
            let body = &self.world.bodies[b];
            p + vec_from_rapier(body.linvel()) * body.mass()
        })
    }

    /// World position (m) of the kinematic head body.
    pub fn head_position(&self) -> Point2<f64> {
        point_from_rapier(self.world.bodies[self.head].translation())
    }
}
