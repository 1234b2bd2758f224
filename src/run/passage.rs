//! Issue 16's fastest passage in a run: the study on the scene's path, its
//! typed figures (`summary.json`, `run --json`), `profile.csv`, its
//! picture, and `run_profile.csv`: a piecewise-linear profile under the
//! optimal one that a scene's `head.profile` can drive a run with.

use super::errors::study_error;
use crate::output::{profile_csv, FastestPassageFigures, PassagePlot, ProfileRow, Report, StudyFigures, StudyPlot};
use crate::scene::{Scene, SceneError};
use crate::studies::{fastest_passage, Bound, PassageOptions, PassageResult};

/// The analytic fastest passage of `scene` with `options`, into `report`.
pub(super) fn fastest_passage_run(
    scene: &Scene,
    options: &PassageOptions,
    report: &mut Report,
) -> Result<(), SceneError> {
    let r = fastest_passage(&scene.dragon, scene.path.as_ref(), options).map_err(|e| study_error(scene, e))?;
    report.figures = StudyFigures::FastestPassage(figures(&r, options));
    let rows: Vec<ProfileRow> = r
        .profile
        .iter()
        .map(|p| ProfileRow {
            s: p.s,
            t: p.t,
            head_speed: p.head_speed,
            v_lim: p.v_lim,
            binding_handle: p.binding_handle,
            bound: p.bound.name(),
        })
        .collect();
    report
        .extra_files
        .push(("profile.csv".into(), profile_csv(&rows).into_bytes()));
    let mut run_csv = String::from("s,head_speed\n");
    for (s, v) in &r.run_profile {
        run_csv.push_str(&format!("{s:.12},{v:.15}\n"));
    }
    report
        .extra_files
        .push(("run_profile.csv".into(), run_csv.into_bytes()));
    report.study_plot = Some(StudyPlot::FastestPassage(PassagePlot {
        points: r
            .profile
            .iter()
            .map(|p| {
                let ramp = matches!(p.bound, Bound::Accelerate | Bound::Brake);
                (p.s, p.head_speed, p.v_lim, p.binding_handle, ramp)
            })
            .collect(),
        constant_speed: r.constant_speed,
        times: (r.min_passage_time, r.constant_speed_time),
    }));
    Ok(())
}

/// The result's figures as the writers show them.
fn figures(r: &PassageResult, o: &PassageOptions) -> FastestPassageFigures {
    FastestPassageFigures {
        min_passage_time: r.min_passage_time,
        constant_speed: r.constant_speed,
        constant_speed_time: r.constant_speed_time,
        time_saved: r.time_saved(),
        run_profile_time: r.run_profile_time,
        from: o.from,
        to: o.to,
        speed_limit: o.speed_limit,
        head_speed_limit: o.head_speed_limit,
        head_accel_limit: o.head_accel_limit,
        peak_speed_ratio: r.peak_ratio,
        peak_head_s: r.peak_s,
        peak_handle: r.peak_handle,
        binding_handles: r.binding_handles.clone(),
        binding_switches: r.cuts.binding_switches,
        joint_crossings: r.cuts.joint_crossings,
        head_limit_crossings: r.cuts.head_limit_crossings,
        segments: r.segments.len(),
        grid_samples: r.samples,
        evaluations: r.evaluations,
        time_error_estimate: r.time_error,
    }
}
