//! Speeds by the rigid-board projection rule.
//!
//! A board is rigid, so its two handles have equal velocity components along
//! the board's axis u: v_rear·(u·T_rear) = v_front·(u·T_front), T the unit
//! path tangents. Each handle moves along the path, so its velocity is
//! v·T; the head's speed is given.

use super::ChainState;
use crate::dragon::DragonSpec;
use crate::units::MeterPerSecond;
use nalgebra::{Point2, Vector2};

/// Fills `state.speed` from the head speed `head_speed` (m/s), handle by
/// handle down the chain. A board perpendicular to the path at its rear
/// handle gives an infinite speed, which is reported as such.
pub fn handle_speeds(state: &mut ChainState, head_speed: MeterPerSecond) {
    let n = state.len();
    if n == 0 {
        return;
    }
    state.speed[0] = head_speed;
    for i in 0..n - 1 {
        let u = state.position[i] - state.position[i + 1];
        let front = u.dot(&state.tangent[i]);
        let rear = u.dot(&state.tangent[i + 1]);
        state.speed[i + 1] = state.speed[i] * front / rear;
    }
}

/// Rigid motion of one board: centre velocity (m/s) and angular velocity
/// (rad/s, counter-clockwise positive).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoardTwist {
    /// Centre of the board (m).
    pub centre: Point2<f64>,
    /// Velocity of the centre (m/s).
    pub velocity: Vector2<f64>,
    /// Angular velocity (rad/s).
    pub omega: f64,
}

impl BoardTwist {
    /// Velocity (m/s) of the board's material point at `p`.
    pub fn velocity_at(&self, p: Point2<f64>) -> Vector2<f64> {
        let r = p - self.centre;
        self.velocity + Vector2::new(-r.y, r.x) * self.omega
    }
}

/// Twist of every board from the handle velocities (speeds must be filled).
/// A partial state (fewer handles than the dragon has) gives the twists of
/// the boards it holds.
pub fn board_twists(state: &ChainState, dragon: &DragonSpec, out: &mut Vec<BoardTwist>) {
    out.clear();
    for k in 0..dragon.board_count().min(state.len().saturating_sub(1)) {
        let vf = state.tangent[k] * state.speed[k];
        let vr = state.tangent[k + 1] * state.speed[k + 1];
        let d = state.position[k] - state.position[k + 1];
        let dv = vf - vr;
        out.push(BoardTwist {
            centre: nalgebra::center(&state.position[k], &state.position[k + 1]),
            velocity: 0.5 * (vf + vr),
            omega: (d.x * dv.y - d.y * dv.x) / d.norm_squared(),
        });
    }
}
