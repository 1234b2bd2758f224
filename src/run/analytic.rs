//! A scene run by the analytic model: one function per study, each filling
//! the report's samples, rows, typed figures and the study's own files and
//! pictures.

use super::checks::{check_chain, check_continuous, check_start_clear, table_contact};
use super::errors::{model_error, study_error};
use super::report::{new_report, rows_at};
use super::{head_motion, pictures, scurve_figures};
use crate::analytic::{first_contact, AnalyticModel, ContactOptions};
use crate::cancel::CancelToken;
use crate::output::{
    scan_csv, ClearanceFigures, ContactReport, GridPeak, MaxHeadSpeedFigures, MinPitchFigures, Report, ScanRow,
    ShorteningFigures, StudyFigures, TableContact, TurnaroundFigures,
};
use crate::path::CompositePath;
use crate::scene::{contact_intervals, Scene, SceneError, Study};
use crate::studies::{
    max_head_speed_cancellable, min_pitch_cancellable, shortening_study_cancellable, Clearance, MinPitchOptions,
    ShorteningOptions, SpeedLimitOptions, SpeedLimitResult,
};
use crate::units::Second;
use rayon::prelude::*;

/// Runs `scene` with the analytic model.
pub fn run_analytic(scene: &Scene) -> Result<Report, SceneError> {
    run_analytic_cancellable(scene, &CancelToken::default())
}

/// Like [`run_analytic`], but stopping early with
/// [`SceneError::Cancelled`] once `cancel` is cancelled: at the next chain
/// solve of the run's own model (every instant of a table, of the start
/// check, of the contact search and of the continuity check) and between
/// the study and the checks. The studies that build their own models
/// (minimum pitch, shortening, speed limit) pass the token to those models
/// and stop at their next chain solve too.
pub fn run_analytic_cancellable(scene: &Scene, cancel: &CancelToken) -> Result<Report, SceneError> {
    run_analytic_with(scene, cancel, true)
}

/// [`run_analytic_cancellable`] without the search for boards passing
/// through each other in a table of free motion (the report's
/// `table_contact` is `NotSearched`): what `serve` runs at every edit,
/// where that search would cost 6.6 ms of CPU on question 1 (its live
/// drawing shows the smallest clearance instead); its downloaded results
/// come from the full run.
pub fn run_analytic_unsearched(scene: &Scene, cancel: &CancelToken) -> Result<Report, SceneError> {
    run_analytic_with(scene, cancel, false)
}

/// The analytic run, with the table's contact search if `search`.
fn run_analytic_with(scene: &Scene, cancel: &CancelToken, search: bool) -> Result<Report, SceneError> {
    let model = AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene));
    let model = model.with_cancel(cancel.clone());
    // The dragon must fit behind its start, clear of itself, before
    // anything else.
    let start = model.state(scene.times[0]).map_err(|e| model_error(scene, e))?;
    check_start_clear(scene, &model, &start)?;
    let mut report = new_report(scene, "analytic");
    match &scene.study {
        Study::Trajectory { report_times, .. } => trajectory(scene, &model, report_times, &mut report)?,
        Study::Turnaround {
            report_times,
            shortening,
            ..
        } => {
            trajectory(scene, &model, report_times, &mut report)?;
            turnaround(scene, shortening.as_ref(), cancel, &mut report)?;
        }
        Study::MinPitch { options } => min_pitch_study(scene, options, cancel, &mut report)?,
        Study::MaxHeadSpeed { options, path } => speed_limit(scene, &path.0, options, cancel, &mut report)?,
        Study::FirstContact { .. } => contact(scene, &model, &mut report)?,
        Study::FastestPassage { options } => super::passage::fastest_passage_run(scene, options, &mut report)?,
        Study::TurnaroundDesign { options } => {
            super::turnaround_design::turnaround_design_study(scene, options, &mut report)?
        }
    }
    cancel_point(scene, cancel, &report)?;
    // The chords of every state and the table's continuity, side by side
    // (0.5 and 0.35 ms one after the other on question 1), each failure
    // reported as when they ran in turn: the first state's chords first;
    // then whether boards pass through each other in a table of free
    // motion, beside them.
    let ((chords, continuous), contact) = rayon::join(
        || {
            rayon::join(
                || {
                    report
                        .states
                        .par_iter()
                        .chain(report.contact.as_ref().map(|c| &c.state))
                        .map(|st| check_chain(scene, st))
                        .find_first(Result::is_err)
                        .unwrap_or(Ok(()))
                },
                || check_continuous(scene, &model, &report.states),
            )
        },
        || {
            if search {
                table_contact(scene, &model)
            } else {
                Ok(TableContact::NotSearched)
            }
        },
    );
    chords?;
    continuous?;
    report.table_contact = contact?;
    if scene.outputs.loads {
        super::loads::analytic_loads(&model, &mut report);
    }
    // A loop that treats a failed state as an answer must not pass a
    // cancelled run off as finished.
    cancel_point(scene, cancel, &report)?;
    Ok(report)
}

/// Stops a cancelled run between its phases, at the last time it reached.
fn cancel_point(scene: &Scene, cancel: &CancelToken, report: &Report) -> Result<(), SceneError> {
    if !cancel.is_cancelled() {
        return Ok(());
    }
    Err(SceneError::Cancelled {
        file: scene.file.clone(),
        t: report.states.last().map_or(scene.times[0], |s| s.t),
    })
}

/// Every sample, and the rows at the report times.
fn trajectory(
    scene: &Scene,
    model: &AnalyticModel<'_>,
    report_times: &[Second],
    report: &mut Report,
) -> Result<(), SceneError> {
    // The report times' states are solved cold (a warm start from the table
    // would move their last bits), beside the table rather than after it.
    let (states, at_report_times) = rayon::join(
        || model.trajectory(&scene.times),
        || report_times.par_iter().map(|&t| model.state(t)).collect::<Vec<_>>(),
    );
    report.states = states.map_err(|e| model_error(scene, e))?;
    for st in at_report_times {
        let st = st.map_err(|e| model_error(scene, e))?;
        report.rows.extend(rows_at(scene, &st));
    }
    Ok(())
}

/// Question 4: the S-curve's figures and, when asked, the shortening study.
fn turnaround(
    scene: &Scene,
    shortening: Option<&ShorteningOptions>,
    cancel: &CancelToken,
    report: &mut Report,
) -> Result<(), SceneError> {
    let mut figures = TurnaroundFigures {
        scurve: scurve_figures(scene),
        shortening: None,
        length_spread_over_ratio: None,
        conclusion: None,
    };
    let mut study_done = None;
    if let Some(opts) = shortening {
        let study = shortening_study_cancellable(&scene.dragon, opts, cancel).map_err(|e| study_error(scene, e))?;
        figures.shortening = Some(
            study
                .rows
                .iter()
                .map(|r| ShorteningFigures {
                    ratio: r.ratio,
                    entry_radius: r.entry_radius,
                    radii: r.radii,
                    length: r.length,
                    fits_circle: r.fits_circle,
                    collision_free: r.collision_free,
                    traversable: r.traversable,
                    min_gap: r.min_gap.map(|g| g.0),
                })
                .collect(),
        );
        figures.length_spread_over_ratio = Some(study.length_spread_over_ratio);
        figures.conclusion = Some(study.conclusion.clone());
        let mut md = study.markdown();
        md.push_str(&format!("\n{}\n", study.conclusion));
        report.extra_files.push(("shortening.md".into(), md.into_bytes()));
        study_done = Some(study);
    }
    report.figures = StudyFigures::Turnaround(figures);
    report.study_plot = pictures::turnaround_plot(scene, &report.states, study_done.as_ref())?;
    Ok(())
}

/// A clearance as the writers show it.
fn clearance_figures(c: &Clearance) -> ClearanceFigures {
    ClearanceFigures {
        pitch: c.pitch,
        min_gap: c.min_gap,
        time: c.time,
        boards: c.boards,
        head_radius: c.head_radius,
    }
}

/// Question 3: the minimum pitch, its scan (`scan.csv`) and pictures.
fn min_pitch_study(
    scene: &Scene,
    options: &MinPitchOptions,
    cancel: &CancelToken,
    report: &mut Report,
) -> Result<(), SceneError> {
    let r = min_pitch_cancellable(&scene.dragon, options, cancel).map_err(|e| study_error(scene, e))?;
    let scan: Vec<ScanRow> = r
        .scan
        .iter()
        .map(|c| ScanRow {
            clearance: clearance_figures(c),
            feasible: c.feasible(),
        })
        .collect();
    report
        .extra_files
        .push(("scan.csv".into(), scan_csv(&scan).into_bytes()));
    report.figures = StudyFigures::MinPitch(MinPitchFigures {
        min_pitch: r.min_pitch,
        monotone: r.monotone,
        critical: clearance_figures(&r.critical),
        scan_range: [options.scan.0, options.scan.1, options.scan_step],
        scan,
    });
    report.study_plot = Some(pictures::min_pitch_plot(scene, options, &r)?);
    Ok(())
}

/// The analytic speed-limit study of a `MaxHeadSpeed` scene on its S-curve path.
pub(super) fn speed_limit_result(
    scene: &Scene,
    path: &CompositePath,
    options: &SpeedLimitOptions,
    cancel: &CancelToken,
) -> Result<SpeedLimitResult, SceneError> {
    let length = scene.scurve.as_ref().map_or(0.0, |sc| sc.length());
    max_head_speed_cancellable(path, length, &scene.dragon, options, cancel).map_err(|e| study_error(scene, e))
}

/// Question 5: the largest constant head speed and its picture.
fn speed_limit(
    scene: &Scene,
    path: &CompositePath,
    options: &SpeedLimitOptions,
    cancel: &CancelToken,
    report: &mut Report,
) -> Result<(), SceneError> {
    let r = speed_limit_result(scene, path, options, cancel)?;
    report.figures = StudyFigures::MaxHeadSpeed(MaxHeadSpeedFigures {
        scurve: scurve_figures(scene),
        max_head_speed: r.max_head_speed,
        peak_time: r.peak_time,
        peak_handle: r.peak_handle,
        peak_handles: r.peak_handles,
        peak_speed_ratio: r.peak_ratio,
        peak_time_at_unit_speed: r.peak_time_unit_speed,
        grid_peak: GridPeak {
            ratio: r.grid_peak.0,
            time: r.grid_peak.1,
            handle: r.grid_peak.2,
        },
        speed_limit: options.speed_limit,
    });
    report.study_plot = Some(pictures::speed_limit_plot(scene, path, options, &r)?);
    Ok(())
}

/// Question 2: the first contact, the samples before it and the state at it.
fn contact(scene: &Scene, model: &AnalyticModel<'_>, report: &mut Report) -> Result<(), SceneError> {
    let t_max = scene.t_end;
    let opts = ContactOptions {
        t_start: scene.times[0],
        t_end: t_max,
        max_steps: contact_intervals(scene.dragon.handle_count()),
        ..ContactOptions::default()
    };
    let contact = first_contact(model, opts).map_err(|e| model_error(scene, e))?;
    let t_stop = contact.as_ref().map_or(t_max, |c| c.time);
    let times: Vec<f64> = scene.times.iter().copied().filter(|&t| t < t_stop).collect();
    report.states = model.trajectory(&times).map_err(|e| model_error(scene, e))?;
    if let Some(c) = contact {
        report.rows.extend(rows_at(scene, &c.state));
        report.states.push(c.state.clone());
        report.contact = Some(ContactReport {
            time: c.time,
            boards: c.boards,
            state: c.state,
        });
    }
    Ok(())
}
