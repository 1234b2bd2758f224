//! A scene run by both models on the same samples, and what `compare`
//! reports of it.

use super::{head_motion, run_analytic, run_engine_with_progress, EngineFigures};
use crate::analytic::{load_window_series, AnalyticModel};
use crate::cancel::CancelToken;
use crate::chain::{CarrierLoads, ChainState};
use crate::compare::{common_pairs, compare_loads, compare_pairs, locate, Comparison, ErrorSite};
use crate::engine::ringing_period;
use crate::output::{CompareSummary, CompareSweeps, Report, StudyFigures};
use crate::path::Path;
use crate::scene::{Scene, SceneError};

/// Both models' runs of a scene and how far apart they are.
#[derive(Clone, Debug)]
pub struct SceneComparison {
    /// The analytic run.
    pub analytic: Report,
    /// The engine run.
    pub engine: Report,
    /// The engine's health figures.
    pub engine_figures: EngineFigures,
    /// Every compared instant and handle.
    pub comparison: Comparison,
    /// The summary `compare` writes and prints.
    pub summary: CompareSummary,
}

/// Runs `scene` with both models (the engine reporting progress and
/// stopping when `cancel` is cancelled) and compares them at the instants
/// both runs hold.
pub fn compare_scene(
    scene: &Scene,
    progress: &dyn Fn(f64),
    cancel: &CancelToken,
) -> Result<SceneComparison, SceneError> {
    let analytic = run_analytic(scene)?;
    let (engine, figures) = run_engine_with_progress(scene, progress, cancel)?;
    Ok(compare_runs(scene, analytic, engine, figures))
}

/// The comparison of `scene`'s two runs, already made: the analytic one and
/// the engine one with its health figures.
pub fn compare_runs(scene: &Scene, analytic: Report, engine: Report, figures: EngineFigures) -> SceneComparison {
    let TrajectoryErrors {
        comparison: c,
        max_position_error_at,
        max_speed_error_at,
    } = trajectory_errors(scene.path.as_ref(), &analytic.states, &engine.states, true);
    let pitch_check = match &engine.figures {
        StudyFigures::EngineMinPitch(f) => Some(f),
        _ => None,
    };
    let engine_peak = match &engine.figures {
        StudyFigures::EngineMaxHeadSpeed(f) => Some(f),
        _ => None,
    };
    let compared = !c.per_time.is_empty();
    let summary = CompareSummary {
        scene: scene.stem.clone(),
        study: scene.study.kind(),
        samples: c.per_time.len(),
        max_position_error: compared.then_some(c.max_position_error),
        rms_position_error: compared.then_some(c.rms_position_error),
        max_speed_error: compared.then_some(c.max_speed_error),
        max_position_error_at,
        max_speed_error_at,
        engine_sweeps: CompareSweeps {
            raised_steps: figures.sweeps.raised_steps,
            raises: figures.sweeps.raises,
            max_per_substep: figures.sweeps.max_used,
        },
        max_joint_error: figures.max_joint_error,
        max_path_error: figures.max_path_error,
        engine_steps: figures.steps,
        engine_step_hz: scene.engine.step_hz,
        analytic_min_pitch: analytic.figures.min_pitch(),
        engine_min_pitch_check: pitch_check.into(),
        analytic_max_head_speed: analytic.figures.max_head_speed(),
        engine_max_head_speed: engine.figures.max_head_speed(),
        engine_peak_speed_ratio: engine_peak.map(|f| f.peak_speed_ratio),
        engine_peak_handle: engine_peak.map(|f| f.peak_handle),
        analytic_collision_time: analytic.contact.as_ref().map(|c| c.time),
        engine_collision_time: engine.contact.as_ref().map(|c| c.time),
        analytic_colliding_boards: analytic.contact.as_ref().map(|c| c.boards),
        engine_colliding_boards: engine.contact.as_ref().map(|c| c.boards),
        loads: (!analytic.loads.is_empty() && !engine.loads.is_empty())
            .then(|| compare_loads(&windowed_analytic_loads(scene, &analytic, &engine), &engine.loads)),
    };
    SceneComparison {
        analytic,
        engine,
        engine_figures: figures,
        comparison: c,
        summary,
    }
}

/// How far an engine run's states are from the analytic ones at the
/// instants both hold, and where the largest errors lie: what `compare`
/// reports, and what an engine run checks itself with
/// (`src/run/analytic_check.rs`).
pub(super) struct TrajectoryErrors {
    /// Every compared instant and handle.
    pub comparison: Comparison,
    /// Where the largest position error occurred.
    pub max_position_error_at: Option<ErrorSite>,
    /// Where the largest speed error occurred.
    pub max_speed_error_at: Option<ErrorSite>,
}

/// The errors of `engine` against `analytic` on `path`, at the instants
/// both hold ([`common_pairs`]), with every instant × handle's row only if
/// `keep_rows` (`comparison.csv` needs them; the engine's self-check does
/// not). The states are compared where they are, not copied.
pub(super) fn trajectory_errors(
    path: &dyn Path,
    analytic: &[ChainState],
    engine: &[ChainState],
    keep_rows: bool,
) -> TrajectoryErrors {
    let pairs = common_pairs(analytic, engine);
    let comparison = compare_pairs(pairs.iter().map(|&(i, j)| (&analytic[i], &engine[j])), keep_rows);
    TrajectoryErrors {
        max_position_error_at: comparison
            .worst_position
            .and_then(|r| locate(path, analytic, &r, r.position_error)),
        max_speed_error_at: comparison
            .worst_speed
            .and_then(|r| locate(path, analytic, &r, r.speed_error.abs())),
        comparison,
    }
}

/// The analytic forces at the engine's sample times, averaged over the
/// engine's window on the engine's own steps
/// (`src/analytic/load_window.rs`): the engine reports each force as a
/// window mean, so an instant's analytic force would set a mean against a
/// spike at every curvature jump. Falls back to the analytic forces at the
/// instant if the model cannot be evaluated across a window.
fn windowed_analytic_loads(scene: &Scene, analytic: &Report, engine: &Report) -> Vec<CarrierLoads> {
    let times: Vec<f64> = engine.states.iter().map(|s| s.t).collect();
    let half_width = ringing_period(scene.dragon.board_count(), scene.engine.step_hz);
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene));
    load_window_series(&model, &times, half_width, scene.engine.step_hz).unwrap_or_else(|_| analytic.loads.clone())
}
