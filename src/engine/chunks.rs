//! The hinges between the boards, in one of two layouts: every hinge a
//! rapier impulse joint (`chunk_boards` = 1, the default), or the chain cut
//! into runs of `chunk_boards` boards, each run one rapier multibody whose
//! internal hinges are multibody revolute joints (reduced coordinates: the
//! run's boards are placed from their hinge angles, so those hinges cannot
//! open), the runs joined to each other and to the head by impulse revolute
//! joints. The path joints of `drive.rs` stay impulse joints in both
//! layouts; rapier solves them against the multibody links through its
//! generic joint constraints.
//!
//! Why chunks: rapier's projected Gauss–Seidel carries a change of force
//! about one impulse hinge per sweep, so the chain's lengthwise mode needs
//! O(N²) sweeps over N impulse hinges (`adaptive.rs`); with chunks of k
//! boards only about N/k of them are left, while each multibody's dense
//! mass matrix stays (k + 2)² small. Measured in `adaptive.rs`.
//!
//! What rapier 0.36.1 does that the layout has to undo:
//! - a multibody places every non-root link from its joint coordinate,
//!   which starts at zero, so each internal joint's frame on the parent is
//!   turned by the boards' initial relative angle (the coordinate then
//!   measures the hinge angle from the initial pose);
//! - a dynamic root's free joint in 2D keeps its angle in a coordinate that
//!   rapier never sets from the root body's pose (`set_free_pos` sets the
//!   rotation but not the coordinate, and the next `integrate` rebuilds the
//!   rotation from the coordinate), so a root placed at angle θ snaps to 0
//!   in the first step (measured: a two-link multibody at 1 rad ends at
//!   0 rad after one step); the root's angle coordinate is displaced by θ
//!   once at the start (`Multibody::apply_displacements`), after which
//!   rapier integrates it with the body;
//! - a new multibody joint gets a default damping of 0.1 N·m·s on its
//!   angular degree of freedom (`MultibodyJoint::default_damping`), a
//!   torque the impulse chain does not have: it is set to zero;
//! - the multibody's generalized velocities start at zero and overwrite the
//!   link bodies' velocities, so they are set from the initial state;
//! - after the last substep rapier writes a multibody's final generalized
//!   velocities into the multibody but not into its link bodies (the
//!   staged solver's body writeback skips multibody links), so
//!   [`sync_link_velocities`] copies them (J·v of each link) into the
//!   bodies after every step, where the engine reads every board.

use rapier2d_f64::prelude::*;

/// The boards' initial motion that the multibodies must start from.
pub(crate) struct BoardMotion<'a> {
    /// Each board's angle (rad).
    pub angle: &'a [f64],
    /// Each board's centre velocity (m/s).
    pub linvel: &'a [Vector],
    /// Each board's angular velocity (rad/s).
    pub angvel: &'a [f64],
}

/// Inserts the hinge at the front of every board (the head's for board 0)
/// for chunks of `chunk_boards` boards, and returns the root board of every
/// multibody (empty for `chunk_boards` = 1). `half_spacing[k]` is half the
/// handle spacing of board k (m); the front hole of board k is at
/// (+half_spacing[k], 0) in its frame, the rear hole at (−half_spacing[k], 0).
pub(crate) fn join_boards(
    world: &mut PhysicsWorld,
    head: RigidBodyHandle,
    boards: &[RigidBodyHandle],
    half_spacing: &[f64],
    motion: &BoardMotion<'_>,
    chunk_boards: usize,
) -> Vec<RigidBodyHandle> {
    let chunk = chunk_boards.max(1);
    let mut roots = Vec::new();
    for k in 0..boards.len() {
        let front = Vector::new(half_spacing[k], 0.0);
        let (parent, anchor1) = if k == 0 {
            (head, Vector::ZERO)
        } else {
            (boards[k - 1], Vector::new(-half_spacing[k - 1], 0.0))
        };
        let hinge = RevoluteJointBuilder::new()
            .local_anchor1(anchor1)
            .local_anchor2(front)
            .contacts_enabled(false);
        if k % chunk == 0 {
            world.impulse_joints.insert(parent, boards[k], hinge, true);
            continue;
        }
        let mut data: GenericJoint = hinge.into();
        data.set_local_frame1(Pose::new(anchor1, motion.angle[k] - motion.angle[k - 1]));
        let inserted = world.multibody_joints.insert(parent, boards[k], data, true);
        debug_assert!(inserted.is_some(), "board {k} joins its chunk's multibody once");
        if k % chunk == 1 {
            roots.push(boards[k - 1]);
        }
    }
    for &root in &roots {
        start_multibody(world, root, boards, motion);
    }
    roots
}

/// Zeroes the damping of the multibody rooted at board `root` and sets its
/// generalized velocities from `motion`: the root's free joint takes the
/// root board's centre velocity and angular velocity (world frame), each
/// revolute joint the difference of its two boards' angular velocities.
fn start_multibody(
    world: &mut PhysicsWorld,
    root: RigidBodyHandle,
    boards: &[RigidBodyHandle],
    motion: &BoardMotion<'_>,
) {
    let Some(link) = world.multibody_joints.rigid_body_link(root).copied() else {
        return;
    };
    let Some(mb) = world.multibody_joints.get_multibody_mut(link.multibody) else {
        return;
    };
    let board_of = |h: RigidBodyHandle| boards.iter().position(|&b| b == h);
    mb.damping_mut().fill(0.0);
    let layout: Vec<(usize, usize, Option<usize>)> = mb
        .links()
        .filter_map(|l| {
            let k = board_of(l.rigid_body_handle())?;
            let parent = l
                .parent_id()
                .and_then(|p| mb.link(p))
                .and_then(|p| board_of(p.rigid_body_handle()));
            Some((l.assembly_id(), k, parent))
        })
        .collect();
    let mut turn = vec![0.0; mb.ndofs()];
    let mut v = mb.generalized_velocity_mut();
    for &(at, k, parent) in &layout {
        match parent {
            None => {
                v[at] = motion.linvel[k].x;
                v[at + 1] = motion.linvel[k].y;
                v[at + 2] = motion.angvel[k];
                turn[at + 2] = motion.angle[k];
            }
            Some(p) => v[at] = motion.angvel[k] - motion.angvel[p],
        }
    }
    mb.apply_displacements(&turn);
}

/// Writes each multibody link's velocity at the end of the step, J·v (its
/// body Jacobian, at the final pose, times the final generalized
/// velocities), into its rigid body (see the module doc).
pub(crate) fn sync_link_velocities(world: &mut PhysicsWorld, roots: &[RigidBodyHandle]) {
    for &root in roots {
        let Some(link) = world.multibody_joints.rigid_body_link(root).copied() else {
            continue;
        };
        let Some(mb) = world.multibody_joints.get_multibody(link.multibody) else {
            continue;
        };
        let v = mb.generalized_velocity();
        for l in mb.links() {
            let jv = mb.body_jacobian(l.link_id()) * v;
            if let Some(body) = world.bodies.get_mut(l.rigid_body_handle()) {
                body.set_linvel(Vector::new(jv[0], jv[1]), false);
                body.set_angvel(jv[2], false);
            }
        }
    }
}

#[cfg(test)]
mod test {
    use crate::engine::{EngineModel, EngineSettings};
    use crate::scene::load_scene;

    /// The health checks measure every hinge from the two bodies it joins;
    /// inside a chunk the multibody places the boards from their hinge
    /// angles, so those gaps are rounding, while the impulse hinges between
    /// chunks open by the solver's residual.
    #[test]
    fn hinges_inside_a_chunk_stay_closed_to_rounding_and_the_ones_between_chunks_are_measured() {
        let file = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/formation_serpentine.ron");
        let scene = load_scene(std::path::Path::new(file)).expect("scene");
        let k = 4;
        let settings = EngineSettings {
            chunk_boards: k,
            ..scene.engine
        };
        let head = crate::run::head_motion(&scene);
        let t0 = scene.times[0];
        let mut model = EngineModel::new(scene.path.as_ref(), &scene.dragon, head, settings, t0).expect("engine");
        model.advance_to(t0 + 2.0).expect("runs");
        let cw = &model.cw;
        let (mut inside, mut between) = (0.0_f64, 0.0_f64);
        for i in 1..cw.handle_count() - 1 {
            let gap = (cw.handle_motion(i).0 - cw.front_hole(i)).norm();
            if i % k == 0 {
                between = between.max(gap);
            } else {
                inside = inside.max(gap);
            }
        }
        assert!(inside < 1e-12, "a hinge inside a chunk opened by {inside:e} m");
        assert!(
            between > 1e3 * inside,
            "the impulse hinges show no residual: {between:e} m"
        );
        assert!(model.max_joint_gap() >= between, "the health check missed a hinge");
    }
}
