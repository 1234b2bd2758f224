//! Model, engine and study failures told in the scene's terms: the field
//! to edit, what happened, where and when.

use crate::analytic::{Discontinuity, HeadError, ModelError};
use crate::chain::ChainError;
use crate::engine::EngineError;
use crate::scene::{Scene, SceneError};
use crate::studies::StudyError;

/// A model failure in the scene's terms.
pub fn model_error(scene: &Scene, e: ModelError) -> SceneError {
    match e {
        ModelError::Head(HeadError::LeavesPath { t, t_end, .. }) => scene.error(
            "time.end",
            format!(
                "the head reaches the end of the path ({}) at t = {t_end:.6} s, \
                 but the scene needs it at t = {t:.6} s; end the time span earlier",
                scene.path_end
            ),
        ),
        ModelError::Chain {
            t,
            source: ChainError::PathTooShort { handle, .. },
        } => scene.error(
            "head.start",
            format!(
                "the dragon cannot trail behind the head at t = {t} s: handle {handle} ({}) falls off the start \
                 of the path; start the head farther along",
                scene.dragon.handle_name_en(handle)
            ),
        ),
        ModelError::Chain { t, source } => scene.error(
            scene.turn_field,
            format!(
                "at t = {t} s the chain cannot be placed: {source}; the path turns too tightly for the boards \
                 there: change `{}` (a wider turn) or use shorter boards",
                scene.turn_field
            ),
        ),

        e @ ModelError::SearchStalled { .. } => scene.error("path", e),
        e @ ModelError::SearchLimit { .. } => scene.error("time.end", e),
        ModelError::Cancelled { t } => SceneError::Cancelled {
            file: scene.file.clone(),
            t,
        },
    }
}

/// A [`Discontinuity`] in the scene's terms: the time, the handle and the
/// field that sets how tightly the path turns.
pub fn continuity_error(scene: &Scene, d: &Discontinuity) -> SceneError {
    let h = d.handle();
    let name = scene.dragon.handle_name_en(h);
    let what = match d {
        Discontinuity::BadSpeed { t, speed, .. } if speed.is_finite() => format!(
            "at t = {t} s handle {h} ({name}) would move backwards along the path, at {speed:.6} m/s: the board \
             ahead of it turns back towards it"
        ),
        Discontinuity::BadSpeed { t, speed, .. } => format!("at t = {t} s handle {h} ({name}) has speed {speed}"),
        Discontinuity::Singular { t0, t1, s0, v0, v1, .. } => {
            let p = scene.path.point(*s0);
            format!(
                "between t = {t0:.9} s and t = {t1:.9} s the speed of handle {h} ({name}) near ({:.3}, {:.3}) m \
                 changes from {v0:.3} to {v1:.3} m/s: the chord of the board ahead turns tangent to the path and \
                 the handle jumps",
                p.x, p.y
            )
        }
        Discontinuity::Jump {
            t0,
            t1,
            s0,
            advance,
            expected,
            ..
        } => {
            let p = scene.path.point(*s0);
            format!(
                "between t = {t0:.9} s and t = {t1:.9} s handle {h} ({name}) jumps {advance:.6} m along the path \
                 from ({:.3}, {:.3}) m, where its speeds allow {expected:.3e} m: the chord of the board ahead \
                 turns tangent to the path",
                p.x, p.y
            )
        }
    };
    scene.error(
        scene.turn_field,
        format!(
            "{what}, so no motion keeps every handle on the path there. The path turns too tightly for the \
             boards: change `{}` (a wider turn) or use shorter boards",
            scene.turn_field
        ),
    )
}

/// An engine failure in the scene's terms.
pub fn engine_error(scene: &Scene, e: EngineError) -> SceneError {
    match e {
        EngineError::Head(h) => model_error(scene, ModelError::Head(h)),
        EngineError::InitialChain { t, source } => model_error(scene, ModelError::Chain { t, source }),
        EngineError::Cancelled { t } => SceneError::Cancelled {
            file: scene.file.clone(),
            t,
        },
        e @ EngineError::StartsInsideCircle { .. } => scene.error("study.circle_radius", e),
        other => scene.error("engine", format!("the engine model stopped: {other}")),
    }
}

/// A study failure in the scene's terms.
pub fn study_error(scene: &Scene, e: StudyError) -> SceneError {
    match e {
        StudyError::Model(m) => model_error(scene, m),
        StudyError::Discontinuous(d) => continuity_error(scene, &d),
        StudyError::BadOption { field, ref reason } => scene.error(&format!("study.{field}"), reason),
        other => scene.error("study", other),
    }
}
