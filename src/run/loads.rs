//! The carriers' forces of a run (`outputs: (loads: true)`): the analytic
//! model's by inverse dynamics at every sample, the engine's from a second
//! engine run that reads rapier's impulses.

use super::{engine_error, head_motion};
use crate::analytic::{load_series, AnalyticModel};
use crate::cancel::CancelToken;
use crate::engine::EngineModel;
use crate::output::Report;
use crate::scene::{Scene, SceneError};

/// Fills `report.loads` from the analytic model at every state of the report.
pub(super) fn analytic_loads(model: &AnalyticModel<'_>, report: &mut Report) {
    let mut states: Vec<_> = report.states.clone();
    if let Some(c) = &report.contact {
        if states.last().is_none_or(|s| s.t != c.state.t) {
            states.push(c.state.clone());
        }
    }
    report.loads = load_series(model, &states);
}

/// Refuses, before any engine work, the carriers' forces with more than one
/// substep (named at `engine.substeps`).
pub(super) fn check_engine_loads(scene: &Scene) -> Result<(), SceneError> {
    if scene.outputs.loads && scene.engine.substeps != 1 {
        return Err(scene.error(
            "engine.substeps",
            format!(
                "is {}; the carriers' forces (`outputs: (loads: true)`) need 1: rapier keeps only the last \
                 substep's joint impulses, which with more substeps are not the force the step applied",
                scene.engine.substeps
            ),
        ));
    }
    Ok(())
}

/// Fills `report.loads` from a fresh engine run over the report's sample
/// times (one substep: [`check_engine_loads`]), each force the mean over a
/// triangular window of half-width [`EngineModel::ringing_period`] (4·N
/// steps), stopping when `cancel` is cancelled.
pub(super) fn engine_loads(scene: &Scene, cancel: &CancelToken, report: &mut Report) -> Result<(), SceneError> {
    let times: Vec<f64> = report.states.iter().map(|s| s.t).collect();
    let t0 = times.first().copied().unwrap_or(scene.times[0]);
    let mut engine = EngineModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene), scene.engine, t0)
        .map_err(|e| engine_error(scene, e))?
        .with_cancel(cancel.clone());
    // Through the window that cancels the solver's ringing (`src/engine/loads.rs`).
    let half_width = engine.ringing_period();
    let (_, loads) = engine
        .run_with_loads(&times, half_width)
        .map_err(|e| engine_error(scene, e))?;
    report.loads = loads;
    Ok(())
}
