//! What the carriers feel: the force at every handle by inverse dynamics
//! from the chain's exact kinematics.
//!
//! Model. Each board is a uniform rectangle of mass m_k and moment of
//! inertia I_k about its centre, the midpoint of its holes (the mass model
//! of [`crate::dragon::BoardSpec::mass`]); pins are massless; nothing else
//! (gravity is normal to the plane, friction is absent) acts in the plane.
//! Carrier 0 moves the head's front handle as the head motion prescribes,
//! with whatever force C_0 that takes. Carriers 1.. keep their handle on the
//! path and never push along it: C_i = R_i N_i, N_i the path normal (a
//! frictionless rail, what the engine's pin-slot joints do).
//!
//! Unknowns. G_k is the force on board k at its front pin, from the pin at
//! handle k. A massless pin is in equilibrium, so the force on board k−1 at
//! its rear pin is C_k − G_k, and G_0 = C_0. The tail's rear handle has no
//! board behind it: G_n = 0 (n boards). Three unknowns per board, G_k (two
//! components) and R_{k+1}; three equations per board, Newton–Euler:
//!
//!   G_k + R N − G_{k+1} = m A,
//!   (d/2) × G_k − (d/2) × (R N − G_{k+1}) = I α,
//!
//! (d = P_k − P_{k+1}, A and α from [`crate::chain::board_accelerations`],
//! N = N_{k+1}, × the 2D cross product). Eliminating G_k gives
//!
//!   R = [ (d/2) × (m A) − I α + d × G_{k+1} ] / (d · T_{k+1}),
//!   G_k = m A − R N + G_{k+1},
//!
//! solved from the tail forward. d × N = d · T: the same divisor as the
//! speeds, which fail together with it for a board perpendicular to the
//! path at its rear handle.
//!
//! Jumps. Where a handle stands on a curvature jump of the path, the
//! accelerations of its board and of every board behind jump, and so do the
//! forces: [`loads_at`] then returns both one-sided answers (the instant
//! just before, [`CurvatureSide::Before`], and just after,
//! [`CurvatureSide::After`]); elsewhere one, [`CurvatureSide::At`].
//!
//! Checks (in `tests/loads.rs`): Σ C_i = Σ m_k A_k and the torque balance
//! at every sample; C_0 · v_0 = d/dt kinetic energy (rails do no work);
//! forces from finite-difference accelerations; zero on a straight line
//! at constant speed; the closed form on a circle.

use super::AnalyticModel;
use crate::chain::{
    board_accelerations, curvature_jumps, handle_accelerations, handle_curvatures, BoardAccel, CarrierLoads,
    ChainState, CurvatureSide,
};
use crate::dragon::DragonSpec;
use crate::path::Path;
use crate::units::MeterPerSecondSquared;
use nalgebra::Vector2;
use rayon::prelude::*;

/// The carriers' forces at one instant from the boards' accelerations
/// `accel` (Newton–Euler from the tail, see the module doc). `state` must
/// hold positions and tangents of every handle.
pub fn newton_euler(
    state: &ChainState,
    dragon: &DragonSpec,
    accel: &[BoardAccel],
    side: CurvatureSide,
) -> CarrierLoads {
    let n = accel.len();
    let mut force = vec![Vector2::zeros(); n + 1];
    let mut g_behind = Vector2::zeros();
    for k in (0..n).rev() {
        let spec = &dragon.boards()[k];
        let (m, inertia) = (spec.mass(), spec.inertia());
        let d = state.position[k] - state.position[k + 1];
        let t_rear = state.tangent[k + 1];
        let n_rear = Vector2::new(-t_rear.y, t_rear.x);
        let ma = accel[k].centre * m;
        let r = (0.5 * d.perp(&ma) - inertia * accel[k].alpha + d.perp(&g_behind)) / d.dot(&t_rear);
        force[k + 1] = n_rear * r;
        g_behind = ma - n_rear * r + g_behind;
    }
    force[0] = g_behind;
    CarrierLoads {
        t: state.t,
        side,
        force,
    }
}

/// The carriers' forces at `state` (positions, tangents, speeds) on `path`,
/// with the head accelerating at `head_accel` (m/s²) along the path and the
/// curvature read on `side` of each handle.
pub fn carrier_loads(
    path: &dyn Path,
    dragon: &DragonSpec,
    state: &ChainState,
    head_accel: MeterPerSecondSquared,
    side: CurvatureSide,
) -> CarrierLoads {
    let (mut kappa, mut s_dd, mut a, mut boards) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    handle_curvatures(path, state, side, &mut kappa);
    handle_accelerations(state, &kappa, head_accel, &mut s_dd, &mut a);
    board_accelerations(state, dragon, &a, &mut boards);
    newton_euler(state, dragon, &boards, side)
}

/// The carriers' forces at `state` of `model` (the head accelerating as
/// its motion sets at `state.t`, zero at constant speed): one record where
/// the path is smooth under every handle, two (before, after) where a
/// handle stands on a curvature jump.
pub fn loads_at(model: &AnalyticModel<'_>, state: &ChainState) -> Vec<CarrierLoads> {
    let head_accel = model.head.accel_at(state.t);
    if curvature_jumps(model.path, state).is_empty() {
        vec![carrier_loads(
            model.path,
            model.dragon,
            state,
            head_accel,
            CurvatureSide::At,
        )]
    } else {
        [CurvatureSide::Before, CurvatureSide::After]
            .into_iter()
            .map(|side| carrier_loads(model.path, model.dragon, state, head_accel, side))
            .collect()
    }
}

/// [`loads_at`] for every state of `states` (in parallel), in order.
pub fn load_series(model: &AnalyticModel<'_>, states: &[ChainState]) -> Vec<CarrierLoads> {
    states.par_iter().flat_map_iter(|st| loads_at(model, st)).collect()
}
