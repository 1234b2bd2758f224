//! A scene run by the rapier engine model: the same studies as the analytic
//! run where the engine can answer them (questions 1–5), its health figures
//! (joint and path gaps, steps, sweeps) beside them, cancellable at every
//! step.

use super::analytic::speed_limit_result;
use super::analytic_check::analytic_check;
use super::checks::{check_continuous, check_start_clear, table_contact};
use super::errors::{engine_error, model_error, study_error};
use super::head_motion;
use super::loads::{check_engine_loads, engine_loads};
use super::report::{new_report, rows_at};
use crate::analytic::{AnalyticModel, HeadMotion, HeadSpec};
use crate::cancel::CancelToken;
use crate::chain::ChainState;
use crate::engine::{check_pitch_cancellable, EngineError, EngineModel, PitchCheck, SweepStats};
use crate::output::{
    ContactReport, EngineMaxHeadSpeedFigures, EngineMinPitchFigures, EnginePitchVerdict, EngineRunFigures, Report,
    StudyFigures, SweepFigures,
};
use crate::path::CompositePath;
use crate::scene::{engine_steps, EngineCost, Scene, SceneError, Study};
use crate::studies::{min_pitch_cancellable, MinPitchOptions, SpeedLimitOptions};
use crate::units::Second;

/// Margin (m of pitch) around the analytic minimum pitch at which the engine
/// checks question 3: about the engine's accuracy on the coil-in spiral
/// (`tests/engine_min_pitch.rs`).
const MIN_PITCH_MARGIN: f64 = 1e-5;
/// Time (s) before the head reaches the circle from which the engine
/// searches for contacts (the critical one comes 4.6 s before).
const MIN_PITCH_LEAD: f64 = 20.0;

/// Figures of an engine run beyond its states.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EngineFigures {
    /// Largest gap seen at any handle joint (m).
    pub max_joint_error: f64,
    /// Largest distance of any handle from the path (m).
    pub max_path_error: f64,
    /// Engine steps taken.
    pub steps: u64,
    /// How the engine's error control used rapier's Gauss–Seidel sweeps.
    pub sweeps: SweepStats,
}

impl EngineFigures {
    /// Adds what `m` has done so far.
    fn note(&mut self, m: &EngineModel<'_>) {
        self.add(m.max_joint_gap(), m.max_path_distance(), m.steps(), m.sweep_stats());
    }

    /// Adds what a question-3 check's engine did (before, its two searches
    /// were left out and the figures read 0).
    fn note_check(&mut self, c: &PitchCheck) {
        self.add(c.max_joint_gap, c.max_path_distance, c.steps, c.sweeps);
    }

    /// Adds one run's largest gaps (m), steps and sweeps.
    fn add(&mut self, joint_gap: f64, path_distance: f64, steps: u64, s: SweepStats) {
        self.max_joint_error = self.max_joint_error.max(joint_gap);
        self.max_path_error = self.max_path_error.max(path_distance);
        self.steps += steps;
        self.sweeps.raised_steps += s.raised_steps;
        self.sweeps.raises += s.raises;
        self.sweeps.max_used = self.sweeps.max_used.max(s.max_used);
        self.sweeps.total_sweeps += s.total_sweeps;
    }

    /// As the writers show them.
    pub fn as_written(&self) -> EngineRunFigures {
        EngineRunFigures {
            max_joint_error: self.max_joint_error,
            max_path_error: self.max_path_error,
            engine_steps: self.steps,
            engine_sweeps: SweepFigures {
                raised_steps: self.sweeps.raised_steps,
                raises: self.sweeps.raises,
                max_per_substep: self.sweeps.max_used,
                mean_per_substep: self.sweeps.total_sweeps as f64 / self.steps.max(1) as f64,
            },
        }
    }
}

/// What every engine study needs: the scene, the token, the figures so far.
struct EngineRun<'s> {
    scene: &'s Scene,
    cancel: &'s CancelToken,
    figures: EngineFigures,
}

impl<'s> EngineRun<'s> {
    /// A fresh engine at the scene's start.
    fn new_engine(&self) -> Result<EngineModel<'s>, SceneError> {
        let s: &'s Scene = self.scene;
        EngineModel::new(s.path.as_ref(), &s.dragon, head_motion(s), s.engine, s.times[0])
            .map(|m| m.with_cancel(self.cancel.clone()))
            .map_err(|e| engine_error(s, e))
    }
}

/// Runs `scene` with the engine model on the scene's sample times (for a
/// contact study: the search, then the samples before the contact and the
/// state at it from a second run).
pub fn run_engine(scene: &Scene) -> Result<(Report, EngineFigures), SceneError> {
    run_engine_with_progress(scene, &|_| (), &CancelToken::default())
}

/// Like [`run_engine`], calling `progress` with each sample time (s) as it
/// is reached (not during a contact search, which runs as one piece), and
/// stopping with [`SceneError::Cancelled`] at the first engine step after
/// `cancel` is cancelled.
pub fn run_engine_with_progress(
    scene: &Scene,
    progress: &dyn Fn(f64),
    cancel: &CancelToken,
) -> Result<(Report, EngineFigures), SceneError> {
    check_engine_cost(scene)?;
    check_engine_loads(scene)?;
    let mut run = EngineRun {
        scene,
        cancel,
        figures: EngineFigures::default(),
    };
    let mut report = new_report(scene, "engine");
    match &scene.study {
        Study::MinPitch { options } => report.figures = min_pitch_check(&mut run, options)?,
        Study::MaxHeadSpeed { options, path } => report.figures = speed_limit(&mut run, &path.0, options)?,
        Study::Trajectory { report_times, .. } | Study::Turnaround { report_times, .. } => {
            let table = trajectory(&mut run, report_times, progress, &mut report)?;
            report.analytic_check = Some(analytic_check(scene, Ok(&table), &report.states));
        }
        Study::FirstContact { .. } => {
            contact(&mut run, progress, &mut report)?;
            // The analytic model at the engine's samples, the state at its
            // contact included; a model that cannot place the chain there
            // leaves the engine's answer standing, said in the summary.
            let times: Vec<f64> = report.states.iter().map(|s| s.t).collect();
            let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene));
            let table = model.trajectory(&times).map_err(|e| {
                format!(
                    "the analytic model cannot run the engine's samples: {}",
                    model_error(scene, e)
                )
            });
            report.analytic_check = Some(analytic_check(scene, table.as_deref(), &report.states));
        }
        Study::FastestPassage { .. } => {
            return Err(scene.error(
                "study",
                "the FastestPassage study runs in the analytic model only (`--model analytic`): the engine \
                 cannot yet drive the head by a speed profile; run its profile.csv as a head speed profile \
                 of a Trajectory scene instead",
            ))
        }
        Study::TurnaroundDesign { .. } => {
            return Err(scene.error("study", "the TurnaroundDesign study runs in the analytic model only"))
        }
    }
    if scene.outputs.loads && !report.states.is_empty() {
        engine_loads(scene, cancel, &mut report)?;
    }
    report.engine = Some(run.figures.as_written());
    Ok((report, run.figures))
}

/// Question 3: the engine checks the analytic answer: no contact at
/// p_min + margin, a contact before the circle at p_min − margin.
fn min_pitch_check(run: &mut EngineRun<'_>, options: &MinPitchOptions) -> Result<StudyFigures, SceneError> {
    let scene = run.scene;
    let r = min_pitch_cancellable(&scene.dragon, options, run.cancel).map_err(|e| study_error(scene, e))?;
    let check = |pitch| {
        check_pitch_cancellable(
            &scene.dragon,
            pitch,
            options.start_theta,
            options.circle_radius,
            scene.head_speed,
            scene.engine,
            MIN_PITCH_LEAD,
            run.cancel,
        )
        .map_err(|e| engine_error(scene, e))
    };
    let above = check(r.min_pitch + MIN_PITCH_MARGIN)?;
    let below = check(r.min_pitch - MIN_PITCH_MARGIN)?;
    run.figures.note_check(&above);
    run.figures.note_check(&below);
    let verdict = |c: &PitchCheck| EnginePitchVerdict {
        pitch: c.pitch,
        t_circle: c.t_circle,
        contact_time: c.contact.map(|k| k.time),
        contact_boards: c.contact.map(|k| k.boards),
    };
    Ok(StudyFigures::EngineMinPitch(EngineMinPitchFigures {
        min_pitch: r.min_pitch,
        margin: MIN_PITCH_MARGIN,
        above: verdict(&above),
        below: verdict(&below),
        confirms: above.contact.is_none() && below.contact.is_some_and(|c| c.time < below.t_circle),
    }))
}

/// Question 5 from the engine's body velocities: the passage (until the tail
/// clears the S-curve) at unit head speed, beside the analytic figure.
fn speed_limit(
    run: &mut EngineRun<'_>,
    path: &CompositePath,
    options: &SpeedLimitOptions,
) -> Result<StudyFigures, SceneError> {
    let scene = run.scene;
    let r = speed_limit_result(scene, path, options, run.cancel)?;
    // The passage's cost, bounded as every engine run's is.
    engine_steps(
        engine_cost(scene),
        r.t_end - options.t_start,
        1,
        scene.dragon.board_count(),
    )
    .map_err(|(field, message)| scene.error(field, message))?;
    let head = HeadMotion::new(
        scene.path.as_ref(),
        HeadSpec {
            q0: scene.head_q0,
            speed: 1.0,
            integrator: scene.integrator,
            t_min: options.t_start,
            t_max: r.t_end,
        },
    );
    let mut engine = EngineModel::new(scene.path.as_ref(), &scene.dragon, head, scene.engine, options.t_start)
        .map_err(|e| engine_error(scene, e))?
        .with_cancel(run.cancel.clone());
    let peak = engine
        .speed_ratio_peak(r.t_end, options.speed_limit)
        .map_err(|e| engine_error(scene, e))?;
    run.figures.note(&engine);
    Ok(StudyFigures::EngineMaxHeadSpeed(EngineMaxHeadSpeedFigures {
        max_head_speed: peak.max_head_speed,
        peak_speed_ratio: peak.ratio,
        peak_handle: peak.handle,
        peak_time_at_unit_speed: peak.time,
        analytic_max_head_speed: r.max_head_speed,
        speed_limit: options.speed_limit,
    }))
}

/// Questions 1 and 4: every sample, the rows at the report times; returns
/// the analytic model's table at the same samples, which the run checks
/// the engine's against.
fn trajectory(
    run: &mut EngineRun<'_>,
    report_times: &[Second],
    progress: &dyn Fn(f64),
    report: &mut Report,
) -> Result<Vec<ChainState>, SceneError> {
    let scene = run.scene;
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene));
    if scene.study.refuses_start_overlap() {
        let start = model.state(scene.times[0]).map_err(|e| model_error(scene, e))?;
        check_start_clear(scene, &model, &start)?;
    }
    // A motion the chain cannot follow is refused in the scene's terms
    // before the engine stops on a joint gap.
    let table = model.trajectory(&scene.times).map_err(|e| model_error(scene, e))?;
    check_continuous(scene, &model, &table)?;
    // Whether boards pass through each other, from the analytic model of
    // the same motion (the engine follows it to 4.3e-6 m on question 1).
    report.table_contact = table_contact(scene, &model)?;
    let mut engine = run.new_engine()?;
    report.states = run_sampled(&mut engine, &scene.times, progress).map_err(|e| engine_error(scene, e))?;
    run.figures.note(&engine);
    for &t in report_times {
        if let Some(st) = report.states.iter().find(|s| (s.t - t).abs() < 1e-9) {
            report.rows.extend(rows_at(scene, st));
        } else {
            let mut e2 = run.new_engine()?;
            let st = e2.run(&[t]).map_err(|e| engine_error(scene, e))?;
            report.rows.extend(rows_at(scene, &st[0]));
        }
    }
    Ok(table)
}

/// Question 2: the search, then the samples before the contact and the
/// state at it from a second run.
fn contact(run: &mut EngineRun<'_>, progress: &dyn Fn(f64), report: &mut Report) -> Result<(), SceneError> {
    let scene = run.scene;
    let mut search = run.new_engine()?;
    let contact = search.first_contact(scene.t_end).map_err(|e| engine_error(scene, e))?;
    run.figures.note(&search);
    let t_stop = contact.as_ref().map_or(scene.t_end, |c| c.time);
    let mut times: Vec<f64> = scene.times.iter().copied().filter(|&t| t < t_stop).collect();
    if contact.is_some() {
        times.push(t_stop);
    }
    let mut sampler = run.new_engine()?;
    report.states = run_sampled(&mut sampler, &times, progress).map_err(|e| engine_error(scene, e))?;
    run.figures.note(&sampler);
    if let (Some(c), Some(last)) = (contact, report.states.last()) {
        report.rows.extend(rows_at(scene, last));
        report.contact = Some(ContactReport {
            time: c.time,
            boards: c.boards,
            state: last.clone(),
        });
    }
    Ok(())
}

/// Refuses an engine run of `scene` past [`MAX_ENGINE_STEPS`] steps or
/// [`MAX_ENGINE_BOARD_STEPS`] of work (`engine.step_hz` × the time span ×
/// the boards, more with more substeps or multibody chunks: see
/// [`engine_steps`]). A question-3 check runs two coil-ins of
/// `MIN_PITCH_LEAD` seconds whatever the scene's time span. Costs nothing:
/// the command line checks every scene with it before running any.
///
/// [`MAX_ENGINE_STEPS`]: crate::scene::MAX_ENGINE_STEPS
/// [`MAX_ENGINE_BOARD_STEPS`]: crate::scene::MAX_ENGINE_BOARD_STEPS
pub fn check_engine_cost(scene: &Scene) -> Result<(), SceneError> {
    let span = match &scene.study {
        Study::MinPitch { .. } => 2.0 * MIN_PITCH_LEAD,
        // The carriers' forces come from a second run over the samples.
        _ if scene.outputs.loads => 2.0 * (scene.t_end - scene.times[0]),
        _ => scene.t_end - scene.times[0],
    };
    engine_steps(engine_cost(scene), span, scene.times.len(), scene.dragon.board_count())
        .map_err(|(field, message)| scene.error(field, message))
}

/// What bounds the cost of `scene`'s engine runs.
fn engine_cost(scene: &Scene) -> EngineCost {
    EngineCost {
        step_hz: scene.engine.step_hz,
        substeps: scene.engine.substeps,
        chunk_boards: scene.engine.chunk_boards,
    }
}

/// The engine's states at `times`, reporting each time to `progress`.
fn run_sampled(
    engine: &mut EngineModel<'_>,
    times: &[f64],
    progress: &dyn Fn(f64),
) -> Result<Vec<ChainState>, EngineError> {
    let mut out = Vec::with_capacity(times.len());
    for &t in times {
        out.extend(engine.run(&[t])?);
        progress(t);
    }
    Ok(out)
}
