//! What `compare` writes: `comparison.csv`, `error.svg` and `summary.json`
//! of a scene run by both models, and the line it prints.

use super::figures::{maybe_boards_from_one, EngineMinPitchFigures};
use super::{error_plot, FilesError, ImageFormat, OutputError};
use crate::compare::{comparison_csv, Comparison, ErrorSite, LoadComparison};
use crate::units::{Meter, MeterPerSecond, Second};
use serde::Serialize;

/// The engine's sweeps as `compare` reports them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct CompareSweeps {
    /// Steps solved with more than the fewest sweeps.
    pub raised_steps: u64,
    /// Times the count was doubled.
    pub raises: u64,
    /// Largest sweep count used.
    pub max_per_substep: usize,
}

/// Question 3's engine check as `compare` reports it (every entry `null`
/// for other studies).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ComparePitchCheck {
    /// Whether the engine confirms the analytic minimum pitch.
    pub confirms: Option<bool>,
    /// The margin (m).
    pub margin: Option<Meter>,
    /// At the minimum pitch plus the margin.
    pub above: Option<super::EnginePitchVerdict>,
    /// At the minimum pitch minus the margin.
    pub below: Option<super::EnginePitchVerdict>,
}

impl From<Option<&EngineMinPitchFigures>> for ComparePitchCheck {
    fn from(f: Option<&EngineMinPitchFigures>) -> Self {
        Self {
            confirms: f.map(|f| f.confirms),
            margin: f.map(|f| f.margin),
            above: f.map(|f| f.above),
            below: f.map(|f| f.below),
        }
    }
}

/// The summary of a comparison (`summary.json` of `OUT/STEM-compare/`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CompareSummary {
    /// Scene file stem.
    pub scene: String,
    /// Study kind.
    pub study: &'static str,
    /// Instants compared.
    pub samples: usize,
    /// Largest position error (m); `null` when no instant was compared
    /// (questions 3 and 5 sample no trajectory).
    pub max_position_error: Option<Meter>,
    /// Root mean square position error (m); `null` as above.
    pub rms_position_error: Option<Meter>,
    /// Largest |speed error| (m/s); `null` as above.
    pub max_speed_error: Option<MeterPerSecond>,
    /// Where the largest position error occurred.
    pub max_position_error_at: Option<ErrorSite>,
    /// Where the largest speed error occurred.
    pub max_speed_error_at: Option<ErrorSite>,
    /// The engine's sweeps.
    pub engine_sweeps: CompareSweeps,
    /// Largest joint gap (m).
    pub max_joint_error: Meter,
    /// Largest distance of a handle from the path (m).
    pub max_path_error: Meter,
    /// Engine steps.
    pub engine_steps: u64,
    /// Engine step rate (Hz).
    pub engine_step_hz: f64,
    /// Question 3, analytic (m).
    pub analytic_min_pitch: Option<Meter>,
    /// Question 3, the engine's check.
    pub engine_min_pitch_check: ComparePitchCheck,
    /// Question 5, analytic (m/s).
    pub analytic_max_head_speed: Option<MeterPerSecond>,
    /// Question 5, engine (m/s).
    pub engine_max_head_speed: Option<MeterPerSecond>,
    /// Question 5, the engine's peak ratio.
    pub engine_peak_speed_ratio: Option<f64>,
    /// Question 5, the engine's peak handle.
    pub engine_peak_handle: Option<usize>,
    /// Question 2, analytic (s).
    pub analytic_collision_time: Option<Second>,
    /// Question 2, engine (s).
    pub engine_collision_time: Option<Second>,
    /// Question 2, analytic pair (0-based; written from 1).
    #[serde(serialize_with = "maybe_boards_from_one")]
    pub analytic_colliding_boards: Option<(usize, usize)>,
    /// Question 2, engine pair (0-based; written from 1).
    #[serde(serialize_with = "maybe_boards_from_one")]
    pub engine_colliding_boards: Option<(usize, usize)>,
    /// The carriers' forces compared, when the scene asks for loads.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub loads: Option<LoadComparison>,
}

/// The files of a comparison: `comparison.csv`, `error.svg` (when the models
/// differ at all) and `summary.json`.
pub fn comparison_files(summary: &CompareSummary, c: &Comparison) -> Result<Vec<(String, Vec<u8>)>, FilesError> {
    let mut files = vec![(
        "comparison.csv".to_string(),
        comparison_csv(c).map_err(OutputError::from)?,
    )];
    let pos: Vec<(f64, f64)> = c.per_time.iter().map(|&(t, p, _)| (t, p)).collect();
    let speed: Vec<(f64, f64)> = c.per_time.iter().map(|&(t, _, v)| (t, v)).collect();
    if pos.iter().any(|p| p.1 > 0.0) {
        files.push((
            "error.svg".to_string(),
            error_plot(&pos, &speed, ImageFormat::Svg, (1000, 600))?,
        ));
    }
    if let Some(loads) = &summary.loads {
        files.push(("loads_compare.csv".to_string(), loads.csv().into_bytes()));
    }
    files.push(("summary.json".to_string(), super::summary::json_file(summary)));
    Ok(files)
}

/// The comparison for people: one line of trajectory errors ("no
/// trajectory compared" when no instant was), then question 5's two speed
/// limits when the study has them.
pub fn human_comparison(s: &CompareSummary) -> String {
    let speeds = match (s.engine_max_head_speed, s.analytic_max_head_speed) {
        (None, None) => String::new(),
        (e, a) => format!(
            "\n  maximum head speed: engine {} m/s, analytic {} m/s",
            e.map_or("none".to_string(), |v| format!("{v:.6}")),
            a.map_or("none".to_string(), |v| format!("{v:.6}")),
        ),
    };
    let (Some(max_p), Some(rms_p), Some(max_v)) = (s.max_position_error, s.rms_position_error, s.max_speed_error)
    else {
        return format!(
            "{}: engine vs analytic: no trajectory compared (the {} study samples none), \
             max joint error {:.3e} m{speeds}",
            s.scene, s.study, s.max_joint_error,
        );
    };
    let at = s.max_position_error_at.map_or(String::new(), |w| {
        format!(
            " at t = {} s, handle {}, s = {:.3} m (curvature {:.4} 1/m{})",
            w.t,
            w.handle,
            w.s,
            w.curvature,
            if w.curvature_jump_nearby > 1e-3 {
                format!(", a jump of {:.4} 1/m within 1.65 m", w.curvature_jump_nearby)
            } else {
                String::new()
            }
        )
    });
    let loads = s.loads.as_ref().map_or(String::new(), |l| format!("\n{}", l.summary()));
    format!(
        "{}: engine vs analytic over {} samples: max position error {:.3e} m{at} (rms {:.3e} m), \
         max speed error {:.3e} m/s, max joint error {:.3e} m{speeds}{loads}",
        s.scene, s.samples, max_p, rms_p, max_v, s.max_joint_error,
    )
}

/// A warning when the two models' first contacts differ: one finds a
/// contact and the other none, the boards differ, or the times are more
/// than one engine step (`1 / engine_step_hz` s) apart; `None` when they
/// agree or the study seeks no contact.
pub fn contact_disagreement(s: &CompareSummary) -> Option<String> {
    let answer = |t: Option<Second>, b: Option<(usize, usize)>| match (t, b) {
        (Some(t), Some((a, b))) => format!("t = {t:.9} s between boards {} and {}", a + 1, b + 1),
        _ => "no contact".to_string(),
    };
    let (ta, te) = (s.analytic_collision_time, s.engine_collision_time);
    let (ba, be) = (s.analytic_colliding_boards, s.engine_colliding_boards);
    let step = 1.0 / s.engine_step_hz;
    let differ = match (ta, te) {
        (None, None) => return None,
        (Some(ta), Some(te)) => ba != be || (ta - te).abs().is_nan() || (ta - te).abs() > step,
        _ => true,
    };
    differ.then(|| {
        format!(
            "warning: {}: the models' first contacts differ: analytic {}, engine {} (one engine step is {step:.3e} s)",
            s.scene,
            answer(ta, ba),
            answer(te, be),
        )
    })
}

#[cfg(test)]
mod test {
    use super::{contact_disagreement, ComparePitchCheck, CompareSummary, CompareSweeps};

    fn summary(analytic: Option<(f64, (usize, usize))>, engine: Option<(f64, (usize, usize))>) -> CompareSummary {
        CompareSummary {
            scene: "s".into(),
            study: "first_contact",
            samples: 1,
            max_position_error: Some(0.0),
            rms_position_error: Some(0.0),
            max_speed_error: Some(0.0),
            max_position_error_at: None,
            max_speed_error_at: None,
            engine_sweeps: CompareSweeps::default(),
            max_joint_error: 0.0,
            max_path_error: 0.0,
            engine_steps: 1,
            engine_step_hz: 100.0,
            analytic_min_pitch: None,
            engine_min_pitch_check: ComparePitchCheck::default(),
            analytic_max_head_speed: None,
            engine_max_head_speed: None,
            engine_peak_speed_ratio: None,
            engine_peak_handle: None,
            analytic_collision_time: analytic.map(|c| c.0),
            engine_collision_time: engine.map(|c| c.0),
            analytic_colliding_boards: analytic.map(|c| c.1),
            engine_colliding_boards: engine.map(|c| c.1),
            loads: None,
        }
    }

    /// At 100 Hz one step is 0.01 s: the answers agree within it on the
    /// same boards, and differ past it, on other boards, or with one
    /// contact missing (session 8: t = 0 on boards 1 and 9 against 2.565 s
    /// on boards 1 and 11 was said only in summary.json).
    #[test]
    fn contacts_differ_past_one_step_or_on_other_boards() {
        assert_eq!(contact_disagreement(&summary(None, None)), None);
        assert_eq!(
            contact_disagreement(&summary(Some((1.0, (0, 8))), Some((1.009, (0, 8))))),
            None
        );
        let far = contact_disagreement(&summary(Some((0.0, (0, 8))), Some((2.565, (0, 10))))).unwrap();
        assert!(
            far.contains(
                "analytic t = 0.000000000 s between boards 1 and 9, engine t = 2.565000000 s between boards 1 and 11"
            ),
            "{far}"
        );
        assert!(contact_disagreement(&summary(Some((1.0, (0, 8))), Some((1.011, (0, 8))))).is_some());
        assert!(contact_disagreement(&summary(Some((1.0, (0, 8))), Some((1.0, (0, 9))))).is_some());
        let none = contact_disagreement(&summary(Some((0.0, (0, 10))), None)).unwrap();
        assert!(none.contains("engine no contact"), "{none}");
    }
}
