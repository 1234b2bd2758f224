//! Accelerations by differentiating the rigid-board projection rule once more.
//!
//! Symbols: handle i at P_i moves along the path with speed ṡ_i and
//! tangential acceleration s̈_i; T_i is the unit tangent, N_i = T_i rotated
//! by +90° the left normal, κ_i the signed curvature at P_i (positive when
//! the path turns left). Board k joins handle k (front) and k+1 (rear);
//! d = P_k − P_{k+1}, |d| = L_k.
//!
//! A handle's velocity is v_i = ṡ_i T_i; since dT/ds = κ N, its acceleration
//! is a_i = s̈_i T_i + ṡ_i² κ_i N_i: the path's curvature enters through the
//! normal part ṡ²κ.
//!
//! The board is rigid: |d|² = L² for all t. Once differentiated,
//! d·(v_k − v_{k+1}) = 0, the projection rule of `velocity.rs`. Twice:
//! |v_k − v_{k+1}|² + d·(a_k − a_{k+1}) = 0, so with Δv = v_k − v_{k+1}
//!
//!   s̈_{k+1} (d·T_{k+1}) = d·a_k + |Δv|² − ṡ_{k+1}² κ_{k+1} (d·N_{k+1}),
//!
//! solved handle by handle down the chain from the head's s̈_0 (zero for a
//! head at constant speed). It divides by d·T_{k+1}, as the speed does: a
//! board perpendicular to the path at its rear handle has no finite answer.
//!
//! The board's centre (midpoint of its holes) accelerates at
//! A_k = (a_k + a_{k+1})/2, and since a_k − a_{k+1} = α d^⊥ − ω² d for a
//! rigid body, its angular acceleration is α_k = d × (a_k − a_{k+1}) / L²
//! (× the 2D cross product, counter-clockwise positive).
//!
//! Where the path's curvature jumps (a joint of a composite path: spiral to
//! arc, arc to arc) the normal part ṡ²κ of a handle standing on the joint
//! jumps, and with it s̈ of every handle behind and the accelerations of
//! their boards. [`handle_curvatures`] reads the curvature on either side of
//! each handle so that both one-sided answers can be computed.

use super::ChainState;
use crate::dragon::DragonSpec;
use crate::path::Path;
use crate::units::PerMeter;
use nalgebra::Vector2;

/// Which value of the path's curvature a handle sees.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum CurvatureSide {
    /// The curvature at the handle's own parameter (the path is smooth there).
    At,
    /// The limit from behind (smaller native parameter): where a handle
    /// moving forward comes from, so the instant just before.
    Before,
    /// The limit from ahead: the instant just after.
    After,
}

/// Relative offset of the native parameter at which a one-sided curvature is
/// read: δq = 1e-9·(1 + |q|). A smooth stretch changes κ over it by
/// |dκ/dq|·δq, far below [`JUMP_TOLERANCE`]; a joint nearer than δq to the
/// handle is crossed within δq/ṡ of the instant, and reported as a jump.
pub const SIDE_OFFSET: f64 = 1e-9;

/// Smallest change of curvature (1/m), relative to 1 + |κ|, read across
/// ±δq that counts as a jump.
pub const JUMP_TOLERANCE: f64 = 1e-6;

/// Signed curvature (1/m) at every handle of `state`, on the given side.
pub fn handle_curvatures(path: &dyn Path, state: &ChainState, side: CurvatureSide, out: &mut Vec<PerMeter>) {
    let (lo, hi) = path.q_range();
    out.clear();
    out.extend(state.q.iter().map(|&q| {
        let dq = SIDE_OFFSET * (1.0 + q.abs());
        let at = match side {
            CurvatureSide::At => q,
            CurvatureSide::Before => (q - dq).max(lo),
            CurvatureSide::After => (q + dq).min(hi),
        };
        path.sample(at).curvature()
    }));
}

/// Handles of `state` at which the path's curvature jumps (read ±δq either
/// side, see [`SIDE_OFFSET`] and [`JUMP_TOLERANCE`]), in order.
pub fn curvature_jumps(path: &dyn Path, state: &ChainState) -> Vec<usize> {
    let (mut before, mut after) = (Vec::new(), Vec::new());
    handle_curvatures(path, state, CurvatureSide::Before, &mut before);
    handle_curvatures(path, state, CurvatureSide::After, &mut after);
    (0..before.len())
        .filter(|&i| (before[i] - after[i]).abs() > JUMP_TOLERANCE * (1.0 + before[i].abs().max(after[i].abs())))
        .collect()
}

/// Acceleration (m/s²) of every handle of `state` (speeds filled), from the
/// head's tangential acceleration `head_accel` (m/s²) and the curvature
/// `curvature[i]` (1/m) at each handle, by the recursion in the module doc.
/// Also returns each handle's tangential acceleration s̈_i in `tangential`.
pub fn handle_accelerations(
    state: &ChainState,
    curvature: &[PerMeter],
    head_accel: f64,
    tangential: &mut Vec<f64>,
    out: &mut Vec<Vector2<f64>>,
) {
    let n = state.len();
    tangential.clear();
    out.clear();
    if n == 0 {
        return;
    }
    let accel = |i: usize, s_dd: f64| {
        let t = state.tangent[i];
        let normal = Vector2::new(-t.y, t.x);
        t * s_dd + normal * (state.speed[i] * state.speed[i] * curvature[i])
    };
    tangential.push(head_accel);
    out.push(accel(0, head_accel));
    for k in 0..n - 1 {
        let d = state.position[k] - state.position[k + 1];
        let dv = state.tangent[k] * state.speed[k] - state.tangent[k + 1] * state.speed[k + 1];
        let t_rear = state.tangent[k + 1];
        let n_rear = Vector2::new(-t_rear.y, t_rear.x);
        let v_rear = state.speed[k + 1];
        let s_dd =
            (d.dot(&out[k]) + dv.norm_squared() - v_rear * v_rear * curvature[k + 1] * d.dot(&n_rear)) / d.dot(&t_rear);
        tangential.push(s_dd);
        out.push(accel(k + 1, s_dd));
    }
}

/// Second-order motion of one board: centre acceleration and angular
/// acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoardAccel {
    /// Acceleration of the centre, the midpoint of the holes (m/s²).
    pub centre: Vector2<f64>,
    /// Angular acceleration (rad/s², counter-clockwise positive).
    pub alpha: f64,
}

/// Each board's [`BoardAccel`] from the handle accelerations `accel`.
pub fn board_accelerations(state: &ChainState, dragon: &DragonSpec, accel: &[Vector2<f64>], out: &mut Vec<BoardAccel>) {
    out.clear();
    for k in 0..dragon.board_count().min(state.len().saturating_sub(1)) {
        let d = state.position[k] - state.position[k + 1];
        let da = accel[k] - accel[k + 1];
        out.push(BoardAccel {
            centre: 0.5 * (accel[k] + accel[k + 1]),
            alpha: d.perp(&da) / d.norm_squared(),
        });
    }
}
