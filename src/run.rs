//! Runs a checked [`Scene`] with the analytic model and gathers a
//! [`Report`] for the writers. Errors that come from the scene's values
//! (a head that reaches the path's end, a start the dragon cannot trail
//! behind) are reported against the scene field that caused them.

use crate::analytic::{
    check_continuity, first_contact, first_overlap, AnalyticModel, ContactOptions, ContinuityOptions, Discontinuity,
    HeadError, HeadMotion, ModelError,
};
use crate::chain::{ChainError, ChainState};
use crate::engine::{EngineError, EngineModel};
use crate::output::{ContactReport, Report, ReportRow};
use crate::scene::{engine_steps, Scene, SceneError, Study};
use crate::studies::{max_head_speed, min_pitch, shortening_study, StudyError};
use serde_json::json;

mod loads;
mod pictures;

/// The scene's head motion over its time span (both models use it).
pub fn head_motion(scene: &Scene) -> HeadMotion {
    HeadMotion::new(
        scene.path.as_ref(),
        scene.head_q0,
        scene.head_speed,
        scene.integrator,
        scene.times[0],
        scene.t_end,
    )
}

/// Runs `scene` with the analytic model.
pub fn run_analytic(scene: &Scene) -> Result<Report, SceneError> {
    let (t_min, t_max) = (scene.times[0], scene.t_end);
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene));
    // The dragon must fit behind its start, clear of itself, before
    // anything else.
    let start = model.state(t_min).map_err(|e| model_error(scene, e))?;
    check_start_clear(scene, &model, &start)?;
    let mut report = Report::new(scene, "analytic");
    match &scene.study {
        Study::Trajectory { report_times, .. } => {
            report.states = model.trajectory(&scene.times).map_err(|e| model_error(scene, e))?;
            for &t in report_times {
                let st = model.state(t).map_err(|e| model_error(scene, e))?;
                report.rows.extend(rows_at(scene, &st));
            }
        }
        Study::Turnaround {
            report_times,
            shortening,
            ..
        } => {
            report.states = model.trajectory(&scene.times).map_err(|e| model_error(scene, e))?;
            for &t in report_times {
                let st = model.state(t).map_err(|e| model_error(scene, e))?;
                report.rows.extend(rows_at(scene, &st));
            }
            scurve_figures(scene, &mut report);
            let mut study_done = None;
            if let Some(opts) = shortening {
                let study = shortening_study(&scene.dragon, opts).map_err(|e| study_error(scene, e))?;
                let rows: Vec<_> = study
                    .rows
                    .iter()
                    .map(|r| {
                        json!({
                            "ratio": r.ratio,
                            "entry_radius": r.entry_radius,
                            "radii": r.radii,
                            "length": r.length,
                            "fits_circle": r.fits_circle,
                            "collision_free": r.collision_free,
                            "traversable": r.traversable,
                            "min_gap": r.min_gap.map(|g| g.0),
                        })
                    })
                    .collect();
                report.figures.push(("shortening".into(), json!(rows)));
                report
                    .figures
                    .push(("length_spread_over_ratio".into(), json!(study.length_spread_over_ratio)));
                report
                    .figures
                    .push(("shortening_conclusion".into(), json!(study.conclusion)));
                let mut md = study.markdown();
                md.push_str(&format!("\n{}\n", study.conclusion));
                report.extra_files.push(("shortening.md".into(), md.into_bytes()));
                study_done = Some(study);
            }
            report.study_plot = pictures::turnaround_plot(scene, &report.states, study_done.as_ref())?;
        }
        Study::MinPitch { options } => {
            let r = min_pitch(&scene.dragon, options).map_err(|e| study_error(scene, e))?;
            report.figures.push(("min_pitch".into(), json!(r.min_pitch)));
            report.figures.push(("monotone".into(), json!(r.monotone)));
            report.figures.push((
                "critical".into(),
                json!({
                    "pitch": r.critical.pitch,
                    "min_gap": r.critical.min_gap,
                    "time": r.critical.time,
                    "boards": [r.critical.boards.0 + 1, r.critical.boards.1 + 1],
                    "head_radius": r.critical.head_radius,
                }),
            ));
            report.figures.push((
                "scan_range".into(),
                json!([options.scan.0, options.scan.1, options.scan_step]),
            ));
            let mut csv = String::from("pitch,min_gap,time,board_a,board_b,head_radius,feasible\n");
            for c in &r.scan {
                csv.push_str(&format!(
                    "{},{:.12},{:.9},{},{},{:.9},{}\n",
                    c.pitch,
                    c.min_gap,
                    c.time,
                    c.boards.0 + 1,
                    c.boards.1 + 1,
                    c.head_radius,
                    c.feasible()
                ));
            }
            report.extra_files.push(("scan.csv".into(), csv.into_bytes()));
            report.study_plot = Some(pictures::min_pitch_plot(scene, options, &r)?);
        }
        Study::MaxHeadSpeed { options } => {
            let (path, r) = speed_limit_study(scene, options)?;
            scurve_figures(scene, &mut report);
            report.figures.push(("max_head_speed".into(), json!(r.max_head_speed)));
            report.figures.push(("peak_time".into(), json!(r.peak_time)));
            report.figures.push(("peak_handle".into(), json!(r.peak_handle)));
            report
                .figures
                .push(("peak_handles".into(), json!([r.peak_handles.0, r.peak_handles.1])));
            report.figures.push(("peak_speed_ratio".into(), json!(r.peak_ratio)));
            report
                .figures
                .push(("peak_time_at_unit_speed".into(), json!(r.peak_time_unit_speed)));
            report.figures.push((
                "grid_peak".into(),
                json!({"ratio": r.grid_peak.0, "time": r.grid_peak.1, "handle": r.grid_peak.2}),
            ));
            report.figures.push(("speed_limit".into(), json!(options.speed_limit)));
            report.study_plot = Some(pictures::speed_limit_plot(scene, &path, options, &r)?);
        }
        Study::FirstContact { .. } => {
            let opts = ContactOptions {
                t_start: t_min,
                t_end: t_max,
                ..ContactOptions::default()
            };
            let contact = first_contact(&model, opts).map_err(|e| model_error(scene, e))?;
            let t_stop = contact.as_ref().map_or(t_max, |c| c.time);
            let times: Vec<f64> = scene.times.iter().copied().filter(|&t| t < t_stop).collect();
            report.states = model.trajectory(&times).map_err(|e| model_error(scene, e))?;
            if let Some(c) = contact {
                report.rows.extend(rows_at(scene, &c.state));
                report.states.push(c.state.clone());
                report.contact = Some(ContactReport {
                    time: c.time,
                    boards: (c.boards.0 + 1, c.boards.1 + 1),
                    state: c.state,
                });
            }
        }
    }
    for st in report.states.iter().chain(report.contact.as_ref().map(|c| &c.state)) {
        check_chain(scene, st)?;
    }
    check_continuous(scene, &model, &report.states)?;
    if scene.outputs.loads {
        loads::analytic_loads(&model, &mut report);
    }
    Ok(report)
}

/// Refuses a table in which a handle jumps along the path, moves backwards
/// or has a speed that is not finite ([`check_continuity`]), naming the
/// time, the handle and the scene field that sets how tightly the path
/// turns.
pub fn check_continuous(scene: &Scene, model: &AnalyticModel<'_>, states: &[ChainState]) -> Result<(), SceneError> {
    let found = check_continuity(model, states, &ContinuityOptions::default()).map_err(|e| match e {
        // Between two samples the first root vanished: the same fold.
        ModelError::Chain {
            t,
            source: ChainError::NoRoot { handle, .. },
        } => scene.error(
            scene.turn_field,
            format!(
                "at t = {t:.9} s, between two samples, handle {handle} ({}) has no place on the path at its \
                 board's spacing behind the handle ahead: the chord turns tangent to the path and the handle jumps. \
                 The path turns too tightly for the boards: change `{}` (a wider turn) or use shorter boards",
                scene.dragon.handle_name_en(handle),
                scene.turn_field
            ),
        ),
        e => model_error(scene, e),
    })?;
    match found {
        Some(d) => Err(continuity_error(scene, &d)),
        None => Ok(()),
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

/// Refuses a start at which two non-neighbour boards overlap, for studies
/// that do not allow it ([`Study::refuses_start_overlap`]): such a start
/// is almost always a path that crosses itself under the dragon, or a start
/// too deep in a tight spiral, and no board can be where the scene puts it.
pub fn check_start_clear(scene: &Scene, model: &AnalyticModel<'_>, start: &ChainState) -> Result<(), SceneError> {
    if !scene.study.refuses_start_overlap() {
        return Ok(());
    }
    let Some(g) = first_overlap(model, start) else {
        return Ok(());
    };
    let (a, b) = g.boards;
    let (pa, pb) = (start.board(&scene.dragon, a), start.board(&scene.dragon, b));
    let at = nalgebra::center(&pa.centre, &pb.centre);
    Err(scene.error(
        "head.start",
        format!(
            "at the start (t = {} s) boards {} and {} overlap by {:.4} m near ({:.3}, {:.3}) m: the path crosses \
             itself, or its turns lie too close, under the dragon. Start the head elsewhere or use fewer boards; \
             if the formation crosses itself on purpose, set `allow_overlap: true` in the study",
            start.t,
            a + 1,
            b + 1,
            -g.gap,
            at.x,
            at.y
        ),
    ))
}

/// Largest error of a chord against its board's handle spacing, per metre
/// of the larger of 1 m, the spacing and the handle's distance from the
/// origin.
pub const CHORD_TOLERANCE: f64 = 1e-9;

/// The backstop behind the scene checks: every handle of `st` is finite and
/// every board's chord equals its handle spacing to [`CHORD_TOLERANCE`].
/// A scene whose numbers defeat double precision fails here, in its terms,
/// rather than writing a wrong table.
pub fn check_chain(scene: &Scene, st: &ChainState) -> Result<(), SceneError> {
    let bad = |what: String| {
        scene.error(
            "path",
            format!(
                "at t = {} s the chain cannot be placed to {CHORD_TOLERANCE} m: {what}; the scene's numbers \
                 (pitch, start, board sizes) are beyond what double precision resolves",
                st.t
            ),
        )
    };
    for (h, p) in st.position.iter().enumerate() {
        if !(p.x.is_finite() && p.y.is_finite() && st.speed[h].is_finite()) {
            return Err(bad(format!(
                "handle {h} ({}) is at ({}, {}) with speed {}",
                scene.dragon.handle_name_en(h),
                p.x,
                p.y,
                st.speed[h]
            )));
        }
    }
    for (k, &l) in scene
        .dragon
        .spacings()
        .iter()
        .enumerate()
        .take(st.len().saturating_sub(1))
    {
        let chord = (st.position[k + 1] - st.position[k]).norm();
        let scale = 1f64.max(l).max(st.position[k].coords.norm());
        if (chord - l).abs() > CHORD_TOLERANCE * scale {
            return Err(bad(format!(
                "the handles of board {} are {chord} m apart, not {l} m",
                k + 1
            )));
        }
    }
    Ok(())
}

/// Margin (m of pitch) around the analytic minimum pitch at which the engine
/// checks question 3: about the engine's accuracy on the coil-in spiral
/// (`tests/engine_min_pitch.rs`).
const MIN_PITCH_MARGIN: f64 = 1e-5;
/// Time (s) before the head reaches the circle from which the engine
/// searches for contacts (the critical one comes 4.6 s before).
const MIN_PITCH_LEAD: f64 = 20.0;

/// The analytic speed-limit study of a `MaxHeadSpeed` scene (its S-curve path).
fn speed_limit_study(
    scene: &Scene,
    options: &crate::studies::SpeedLimitOptions,
) -> Result<(crate::path::CompositePath, crate::studies::SpeedLimitResult), SceneError> {
    let sc = scene
        .scurve
        .as_ref()
        .ok_or_else(|| scene.error("path", "the MaxHeadSpeed study needs a Turnaround path"))?;
    let path = sc.path().map_err(|e| scene.error("path", e))?;
    let r = max_head_speed(&path, sc.length(), &scene.dragon, options).map_err(|e| study_error(scene, e))?;
    Ok((path, r))
}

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
    pub sweeps: crate::engine::SweepStats,
}

/// Runs `scene` with the engine model on the scene's sample times (for a
/// contact study: the search, then the samples before the contact and the
/// state at it from a second run).
pub fn run_engine(scene: &Scene) -> Result<(Report, EngineFigures), SceneError> {
    run_engine_with_progress(scene, &|_| ())
}

/// Like [`run_engine`], calling `progress` with each sample time (s) as it
/// is reached (not during a contact search, which runs as one piece).
pub fn run_engine_with_progress(scene: &Scene, progress: &dyn Fn(f64)) -> Result<(Report, EngineFigures), SceneError> {
    let (t_min, t_max) = (scene.times[0], scene.t_end);
    check_engine_cost(scene)?;
    let head = || head_motion(scene);
    let new_engine = || {
        EngineModel::new(scene.path.as_ref(), &scene.dragon, head(), scene.engine, t_min)
            .map_err(|e| engine_error(scene, e))
    };
    let mut report = Report::new(scene, "engine");
    let mut figures = EngineFigures::default();
    let mut note = |m: &EngineModel<'_>| {
        figures.max_joint_error = figures.max_joint_error.max(m.max_joint_gap());
        figures.max_path_error = figures.max_path_error.max(m.max_path_distance());
        figures.steps += m.steps();
        let s = m.sweep_stats();
        figures.sweeps.raised_steps += s.raised_steps;
        figures.sweeps.raises += s.raises;
        figures.sweeps.max_used = figures.sweeps.max_used.max(s.max_used);
        figures.sweeps.total_sweeps += s.total_sweeps;
    };
    match &scene.study {
        Study::MinPitch { options } => {
            // The engine checks the analytic answer: no contact at p_min + margin,
            // a contact before the circle at p_min − margin.
            let r = min_pitch(&scene.dragon, options).map_err(|e| study_error(scene, e))?;
            let check = |pitch| {
                crate::engine::check_pitch(
                    &scene.dragon,
                    pitch,
                    options.start_theta,
                    options.circle_radius,
                    scene.head_speed,
                    scene.engine,
                    MIN_PITCH_LEAD,
                )
                .map_err(|e| engine_error(scene, e))
            };
            let above = check(r.min_pitch + MIN_PITCH_MARGIN)?;
            let below = check(r.min_pitch - MIN_PITCH_MARGIN)?;
            let verdict = |c: &crate::engine::PitchCheck| {
                json!({
                    "pitch": c.pitch,
                    "t_circle": c.t_circle,
                    "contact_time": c.contact.map(|k| k.time),
                    "contact_boards": c.contact.map(|k| [k.boards.0 + 1, k.boards.1 + 1]),
                })
            };
            report.figures.push(("min_pitch".into(), json!(r.min_pitch)));
            report.figures.push(("engine_margin".into(), json!(MIN_PITCH_MARGIN)));
            report.figures.push(("engine_above".into(), verdict(&above)));
            report.figures.push(("engine_below".into(), verdict(&below)));
            report.figures.push((
                "engine_confirms".into(),
                json!(above.contact.is_none() && below.contact.is_some_and(|c| c.time < below.t_circle)),
            ));
        }
        Study::MaxHeadSpeed { options } => {
            // The passage (until the tail clears the S-curve) and the analytic
            // figure beside the engine's; the engine runs at unit head speed.
            let (_, r) = speed_limit_study(scene, options)?;
            // The passage's cost, bounded as every engine run's is.
            engine_steps(
                scene.engine.step_hz,
                r.t_end - options.t_start,
                1,
                scene.dragon.board_count(),
            )
            .map_err(|(field, message)| scene.error(field, message))?;
            let head = HeadMotion::new(
                scene.path.as_ref(),
                scene.head_q0,
                1.0,
                scene.integrator,
                options.t_start,
                r.t_end,
            );
            let mut engine = EngineModel::new(scene.path.as_ref(), &scene.dragon, head, scene.engine, options.t_start)
                .map_err(|e| engine_error(scene, e))?;
            let peak = engine
                .speed_ratio_peak(r.t_end, options.speed_limit)
                .map_err(|e| engine_error(scene, e))?;
            note(&engine);
            report
                .figures
                .push(("max_head_speed".into(), json!(peak.max_head_speed)));
            report.figures.push(("peak_speed_ratio".into(), json!(peak.ratio)));
            report.figures.push(("peak_handle".into(), json!(peak.handle)));
            report
                .figures
                .push(("peak_time_at_unit_speed".into(), json!(peak.time)));
            report
                .figures
                .push(("analytic_max_head_speed".into(), json!(r.max_head_speed)));
            report.figures.push(("speed_limit".into(), json!(options.speed_limit)));
        }
        Study::Trajectory { report_times, .. } | Study::Turnaround { report_times, .. } => {
            let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head());
            if scene.study.refuses_start_overlap() {
                let start = model.state(t_min).map_err(|e| model_error(scene, e))?;
                check_start_clear(scene, &model, &start)?;
            }
            // A motion the chain cannot follow is refused in the scene's
            // terms before the engine stops on a joint gap.
            let table = model.trajectory(&scene.times).map_err(|e| model_error(scene, e))?;
            check_continuous(scene, &model, &table)?;
            let mut engine = new_engine()?;
            report.states = run_sampled(&mut engine, &scene.times, progress).map_err(|e| engine_error(scene, e))?;
            note(&engine);
            for &t in report_times {
                if let Some(st) = report.states.iter().find(|s| (s.t - t).abs() < 1e-9) {
                    report.rows.extend(rows_at(scene, st));
                } else {
                    let mut e2 = new_engine()?;
                    let st = e2.run(&[t]).map_err(|e| engine_error(scene, e))?;
                    report.rows.extend(rows_at(scene, &st[0]));
                }
            }
        }
        Study::FirstContact { .. } => {
            let mut search = new_engine()?;
            let contact = search.first_contact(t_max).map_err(|e| engine_error(scene, e))?;
            note(&search);
            let t_stop = contact.as_ref().map_or(t_max, |c| c.time);
            let mut times: Vec<f64> = scene.times.iter().copied().filter(|&t| t < t_stop).collect();
            if contact.is_some() {
                times.push(t_stop);
            }
            let mut sampler = new_engine()?;
            report.states = run_sampled(&mut sampler, &times, progress).map_err(|e| engine_error(scene, e))?;
            note(&sampler);
            if let (Some(c), Some(last)) = (contact, report.states.last()) {
                report.rows.extend(rows_at(scene, last));
                report.contact = Some(ContactReport {
                    time: c.time,
                    boards: (c.boards.0 + 1, c.boards.1 + 1),
                    state: last.clone(),
                });
            }
        }
    }
    if scene.outputs.loads && !report.states.is_empty() {
        loads::engine_loads(scene, &mut report)?;
    }
    report
        .figures
        .push(("max_joint_error".into(), serde_json::json!(figures.max_joint_error)));
    report
        .figures
        .push(("max_path_error".into(), serde_json::json!(figures.max_path_error)));
    report
        .figures
        .push(("engine_steps".into(), serde_json::json!(figures.steps)));
    report.figures.push((
        "engine_sweeps".into(),
        serde_json::json!({
            "raised_steps": figures.sweeps.raised_steps,
            "raises": figures.sweeps.raises,
            "max_per_substep": figures.sweeps.max_used,
            "mean_per_substep": figures.sweeps.total_sweeps as f64 / figures.steps.max(1) as f64,
        }),
    ));
    Ok((report, figures))
}

/// Refuses an engine run of `scene` past [`MAX_ENGINE_STEPS`] steps or
/// [`MAX_ENGINE_BOARD_STEPS`] steps × boards (`engine.step_hz` × the time
/// span). Costs nothing: the command line checks every scene with it before
/// running any.
///
/// [`MAX_ENGINE_STEPS`]: crate::scene::MAX_ENGINE_STEPS
/// [`MAX_ENGINE_BOARD_STEPS`]: crate::scene::MAX_ENGINE_BOARD_STEPS
pub fn check_engine_cost(scene: &Scene) -> Result<(), SceneError> {
    engine_steps(
        scene.engine.step_hz,
        scene.t_end - scene.times[0],
        scene.times.len(),
        scene.dragon.board_count(),
    )
    .map_err(|(field, message)| scene.error(field, message))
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

/// An engine failure in the scene's terms.
pub fn engine_error(scene: &Scene, e: EngineError) -> SceneError {
    match e {
        EngineError::Head(h) => model_error(scene, ModelError::Head(h)),
        EngineError::InitialChain { t, source } => model_error(scene, ModelError::Chain { t, source }),
        other => scene.error("engine", format!("the engine model stopped: {other}")),
    }
}

/// The S-curve's figures: length, radii, centres, tangent points.
fn scurve_figures(scene: &Scene, report: &mut Report) {
    if let Some(sc) = &scene.scurve {
        let pt = |p: nalgebra::Point2<f64>| json!([p.x, p.y]);
        let [c1, c2] = sc.centres();
        report.figures.push(("turnaround_length".into(), json!(sc.length())));
        report.figures.push(("arc_radii".into(), json!(sc.radii())));
        report.figures.push(("arc_lengths".into(), json!(sc.arc_lengths())));
        report.figures.push(("arc_centres".into(), json!([pt(c1), pt(c2)])));
        report.figures.push(("entry_point".into(), pt(sc.entry)));
        report.figures.push(("arcs_tangent_point".into(), pt(sc.tangent_point)));
        report.figures.push(("exit_point".into(), pt(sc.exit)));
    }
}

/// A study failure in the scene's terms.
pub fn study_error(scene: &Scene, e: StudyError) -> SceneError {
    match e {
        StudyError::Model(m) => model_error(scene, m),
        StudyError::Discontinuous(d) => continuity_error(scene, &d),
        other => scene.error("study", other),
    }
}

/// Summary rows of the scene's report handles at one state.
pub fn rows_at(scene: &Scene, st: &ChainState) -> Vec<ReportRow> {
    scene
        .study
        .report_handles()
        .iter()
        .map(|&h| ReportRow {
            t: st.t,
            handle: h,
            name: scene.dragon.handle_name_en(h),
            x: st.position[h].x,
            y: st.position[h].y,
            speed: st.speed[h],
        })
        .collect()
}

/// A model failure in the scene's terms.
pub fn model_error(scene: &Scene, e: ModelError) -> SceneError {
    match e {
        ModelError::Head(HeadError::LeavesPath { t, t_end, .. }) => scene.error(
            "time.end",
            format!(
                "the head reaches the end of the path (the spiral's centre) at t = {t_end:.6} s, \
                 but the scene needs it at t = {t:.6} s; end the time span earlier"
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
    }
}
