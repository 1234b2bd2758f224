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
    /// Largest position error (m).
    pub max_position_error: Meter,
    /// Root mean square position error (m).
    pub rms_position_error: Meter,
    /// Largest |speed error| (m/s).
    pub max_speed_error: MeterPerSecond,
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

/// The comparison in one line for people.
pub fn human_comparison(s: &CompareSummary) -> String {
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
         max speed error {:.3e} m/s, max joint error {:.3e} m{loads}",
        s.scene, s.samples, s.max_position_error, s.rms_position_error, s.max_speed_error, s.max_joint_error,
    )
}
