//! The data of the studies' own pictures ([`StudyPlot`]), gathered from
//! their results: the dragon at question 3's critical contact, question 4's
//! S-curve and shortening candidates, and every handle's speed over
//! question 5's passage at the answer's head speed.

use super::errors::model_error;
use crate::analytic::{AnalyticModel, HeadMotion, HeadSpec};
use crate::output::{SCurveMarks, ShorteningPoint, SpeedRatios, StudyDragon, StudyPlot};
use crate::path::{CompositePath, Path as _, Spiral};
use crate::scene::{Scene, SceneError};
use crate::studies::turnaround::turnaround_model;
use crate::studies::{MinPitchOptions, MinPitchResult, ShorteningStudy, SpeedLimitOptions, SpeedLimitResult};
use crate::units::Second;
use std::sync::Arc;

/// Time between the samples of question 5's speed picture (s, at 1 m/s).
const SPEED_SAMPLE: Second = 0.5;
/// Half-width (s, at 1 m/s) of the finely sampled window around the peak.
const PEAK_WINDOW: Second = 2.0;
/// Step (s, at 1 m/s) of that window.
const PEAK_STEP: Second = 0.01;

/// Question 3: the scan and the dragon at the critical contact, on the
/// spiral of the minimum pitch.
pub(super) fn min_pitch_plot(
    scene: &Scene,
    options: &MinPitchOptions,
    r: &MinPitchResult,
) -> Result<StudyPlot, SceneError> {
    let spiral = Spiral::coil_in(r.min_pitch);
    let state = {
        let q0 = spiral.q_of_theta(options.start_theta);
        let head = HeadMotion::new(&spiral, HeadSpec::closed_form(q0, 1.0));
        let model = AnalyticModel::new(&spiral, &scene.dragon, head);
        model.state(r.critical.time).map_err(|e| model_error(scene, e))?
    };
    Ok(StudyPlot::MinPitch {
        scan: r.scan.iter().map(|c| (c.pitch, c.min_gap)).collect(),
        min_pitch: r.min_pitch,
        critical: StudyDragon {
            path: Arc::new(spiral),
            state,
            highlight: Some(r.critical.boards),
            title: format!("Question 3: the critical contact at pitch {:.9} m", r.min_pitch),
        },
    })
}

/// Question 4: the S-curve's geometry over the dragon at t = 0 (or the first
/// sample), and the shortening candidates.
pub(super) fn turnaround_plot(
    scene: &Scene,
    states: &[crate::chain::ChainState],
    study: Option<&ShorteningStudy>,
) -> Result<Option<StudyPlot>, SceneError> {
    let Some(sc) = &scene.scurve else {
        return Ok(None);
    };
    let path = sc.path().map_err(|e| scene.error("path", e))?;
    let state = match states.iter().find(|st| st.t == 0.0).or(states.first()) {
        Some(st) => st.clone(),
        None => return Ok(None),
    };
    let xy = |p: nalgebra::Point2<f64>| (p.x, p.y);
    let [c1, c2] = sc.centres();
    let [l1, l2] = sc.arc_lengths();
    let sample = |a: f64, b: f64| -> Vec<(f64, f64)> {
        (0..=200)
            .map(|i| xy(path.point(a + (b - a) * f64::from(i) / 200.0)))
            .collect()
    };
    let arcs = [sample(0.0, l1), sample(l1, l1 + l2)];
    let shortening = study
        .map(|s| {
            s.rows
                .iter()
                .map(|r| ShorteningPoint {
                    ratio: r.ratio,
                    entry_radius: r.entry_radius,
                    length: r.length,
                    feasible: r.fits_circle && r.collision_free == Some(true) && r.traversable != Some(false),
                })
                .collect()
        })
        .unwrap_or_default();
    Ok(Some(StudyPlot::Turnaround {
        scurve: SCurveMarks {
            circle_radius: sc.spec.circle_radius,
            centres: [xy(c1), xy(c2)],
            radii: sc.radii(),
            points: [xy(sc.entry), xy(sc.tangent_point), xy(sc.exit)],
            arcs,
        },
        dragon: StudyDragon {
            path: Arc::new(path),
            state,
            highlight: None,
            title: format!("Question 4: the S-curve, {:.6} m long", sc.length()),
        },
        shortening,
    }))
}

/// Question 5: every handle's speed over the passage at the largest head
/// speed, the binding handle's curve finely sampled around its peak, and
/// the dragon at the peak instant with the boards at the binding handle red.
pub(super) fn speed_limit_plot(
    scene: &Scene,
    path: &CompositePath,
    options: &SpeedLimitOptions,
    r: &SpeedLimitResult,
) -> Result<StudyPlot, SceneError> {
    let model = turnaround_model(path, &scene.dragon, 1.0);
    let v = r.max_head_speed;
    let grid = |a: Second, b: Second, step: Second| -> Vec<Second> {
        let n = ((b - a) / step).ceil().max(1.0) as usize;
        (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect()
    };
    let unit_times = grid(options.t_start, r.t_end, SPEED_SAMPLE);
    let states = model.trajectory(&unit_times).map_err(|e| model_error(scene, e))?;
    let fine_times = grid(
        (r.peak_time_unit_speed - PEAK_WINDOW).max(options.t_start),
        (r.peak_time_unit_speed + PEAK_WINDOW).min(r.t_end),
        PEAK_STEP,
    );
    let fine = model.trajectory(&fine_times).map_err(|e| model_error(scene, e))?;
    let h = r.peak_handle;
    let peak_curve = fine
        .iter()
        .filter_map(|st| st.speed.get(h).map(|&s| (st.t / v, s * v)))
        .collect();
    let mut peak_state = model.state(r.peak_time_unit_speed).map_err(|e| model_error(scene, e))?;
    peak_state.t = r.peak_time;
    for s in &mut peak_state.speed {
        *s *= v;
    }
    let boards = scene.dragon.board_count();
    Ok(StudyPlot::MaxHeadSpeed {
        speeds: SpeedRatios {
            times: states.iter().map(|st| st.t / v).collect(),
            speeds: states
                .iter()
                .map(|st| st.speed.iter().map(|s| s * v).collect())
                .collect(),
            peak_handle: h,
            peak_curve,
            peak: (r.peak_time, r.peak_ratio * v),
            limit: options.speed_limit,
            head_speed: v,
        },
        dragon: StudyDragon {
            path: Arc::new(path.clone()),
            state: peak_state,
            highlight: Some((
                h.saturating_sub(1).min(boards.saturating_sub(1)),
                h.min(boards.saturating_sub(1)),
            )),
            title: format!("Question 5: handle {h} at the limit"),
        },
    })
}
