//! The checks run after every step: every handle joint closed, every handle
//! on the path, every body finite. Each failure names the time, the board
//! and the figure. The same pass records each handle's nearest path
//! parameter, which the next step's prediction starts from.

use super::convert::point_from_rapier;
use super::projection::{project, OnPath};
use super::world::ChainWorld;
use super::{EngineError, EngineSettings};
use crate::path::Path;
use crate::units::{Meter, Second};
use nalgebra::Point2;

/// Largest figures seen by one check (m).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct HealthFigures {
    /// Largest joint separation (m).
    pub max_joint_gap: Meter,
    /// Largest distance of a handle from the path (m).
    pub max_path_distance: Meter,
}

/// Checks the world at time `t` (s) and updates `now` (each handle's
/// nearest path parameter and sample), searching from `hint`.
pub(crate) fn check(
    cw: &ChainWorld,
    path: &dyn Path,
    settings: &EngineSettings,
    t: Second,
    hint: &OnPath,
    now: &mut OnPath,
) -> Result<HealthFigures, EngineError> {
    let mut figures = HealthFigures::default();
    for (k, &h) in cw.boards.iter().enumerate() {
        let body = &cw.world.bodies[h];
        let p = body.translation();
        if !(p.x.is_finite() && p.y.is_finite()) {
            return Err(EngineError::NonFinite {
                t,
                board: k,
                figure: "position",
            });
        }
        // The rotation's cosine and sine, not its angle: an `atan2` per
        // board was 1 % of a step, and a NaN in either shows here too.
        let rotation = body.rotation();
        if !(rotation.re.is_finite() && rotation.im.is_finite()) {
            return Err(EngineError::NonFinite {
                t,
                board: k,
                figure: "angle",
            });
        }
        let v = body.linvel();
        if !(v.x.is_finite() && v.y.is_finite() && body.angvel().is_finite()) {
            return Err(EngineError::NonFinite {
                t,
                board: k,
                figure: "velocity",
            });
        }
    }
    let n = cw.handle_count();
    for i in 0..n {
        let x = handle_position(cw, i);
        let (board, other) = match i {
            0 => (0, Some(cw.head_position())),
            _ if i + 1 < n => (i - 1, Some(cw.front_hole(i))),
            _ => (i - 1, None),
        };
        if let Some(o) = other {
            let gap = (x - o).norm();
            figures.max_joint_gap = figures.max_joint_gap.max(gap);
            if gap.is_nan() || gap > settings.joint_tolerance {
                return Err(EngineError::JointSeparation {
                    t,
                    board,
                    handle: i,
                    separation: gap,
                    tolerance: settings.joint_tolerance,
                });
            }
        }
        let off_path = |distance| EngineError::OffPath {
            t,
            board,
            handle: i,
            distance,
            tolerance: settings.path_tolerance,
        };
        let (qi, sample) = project(path, x, hint.q[i], &hint.at[i]).ok_or(off_path(f64::INFINITY))?;
        let distance = (sample.point - x).norm();
        figures.max_path_distance = figures.max_path_distance.max(distance);
        if distance.is_nan() || distance > settings.path_tolerance {
            return Err(off_path(distance));
        }
        now.q[i] = qi;
        now.at[i] = sample;
    }
    Ok(figures)
}

/// World position (m) of handle `i` as carried by its board: the position
/// half of `ChainWorld::handle_motion`, without the velocity it does not need.
fn handle_position(cw: &ChainWorld, i: usize) -> Point2<f64> {
    let (k, local) = cw.handle_anchor(i);
    point_from_rapier(cw.world.bodies[cw.boards[k]].position().transform_point(local))
}
