//! What a study found, typed: one value per run that `summary.json`, the
//! human summary and `compare` all read. Board and handle indices are
//! 0-based here as everywhere in the library; only the serialisers below
//! number boards from 1 for people (`summary.json` says "boards 1 and 9").
//!
//! Every figure serialises under the key `summary.json` has always used,
//! and the whole run's figures flatten into that file's top level.

use crate::compare::ErrorSite;
use crate::units::{Meter, MeterPerSecond, Second};
use serde::{Serialize, Serializer};

/// A board pair, written 1-based (head board = 1).
fn boards_from_one<S: Serializer>(b: &(usize, usize), s: S) -> Result<S::Ok, S::Error> {
    [b.0 + 1, b.1 + 1].serialize(s)
}

/// An optional board pair, written 1-based (`null` when absent).
pub(super) fn maybe_boards_from_one<S: Serializer>(b: &Option<(usize, usize)>, s: S) -> Result<S::Ok, S::Error> {
    b.map(|b| [b.0 + 1, b.1 + 1]).serialize(s)
}

/// The figures of the study a run made, by study.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(untagged)]
pub enum StudyFigures {
    /// Positions and speeds only (the samples and the report rows say it all),
    /// and first-contact runs (their contact is [`super::Report::contact`]).
    #[default]
    None,
    /// Question 3, analytic.
    MinPitch(MinPitchFigures),
    /// Question 3, the engine's check at the analytic answer ± a margin.
    EngineMinPitch(EngineMinPitchFigures),
    /// Question 4: the S-curve, and the shortening study when asked.
    Turnaround(TurnaroundFigures),
    /// Question 5, analytic.
    MaxHeadSpeed(MaxHeadSpeedFigures),
    /// Question 5 from the engine's body velocities.
    EngineMaxHeadSpeed(EngineMaxHeadSpeedFigures),
    /// Issue 16's fastest passage, analytic.
    FastestPassage(FastestPassageFigures),
    /// Issue 16: the turnaround designer.
    TurnaroundDesign(TurnaroundDesignFigures),
}

/// A clearance of the coil-in spiral at one pitch (question 3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ClearanceFigures {
    /// Pitch (m).
    pub pitch: Meter,
    /// Smallest gap (m) before the head reaches the circle.
    pub min_gap: Meter,
    /// When (s, head at 1 m/s).
    pub time: Second,
    /// The pair closest then (0-based; written from 1).
    #[serde(serialize_with = "boards_from_one")]
    pub boards: (usize, usize),
    /// Radius (m) of the head then.
    pub head_radius: Meter,
}

/// Question 3: the smallest pitch at which the dragon reaches the circle
/// without two boards touching.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MinPitchFigures {
    /// The minimum pitch (m).
    pub min_pitch: Meter,
    /// Whether feasibility rose monotonically over the scan.
    pub monotone: bool,
    /// The clearance at the minimum pitch.
    pub critical: ClearanceFigures,
    /// The scan: first pitch, last pitch, step (m).
    pub scan_range: [Meter; 3],
    /// Every scanned pitch (`scan.csv`, not the summary).
    #[serde(skip)]
    pub scan: Vec<ScanRow>,
}

/// One pitch of question 3's scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanRow {
    /// The clearance there.
    pub clearance: ClearanceFigures,
    /// Whether the gap is positive.
    pub feasible: bool,
}

/// What the engine found at one pitch.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EnginePitchVerdict {
    /// Pitch (m).
    pub pitch: Meter,
    /// When the head reaches the circle (s).
    pub t_circle: Second,
    /// First contact (s), if any.
    pub contact_time: Option<Second>,
    /// The pair (0-based; written from 1), if any.
    #[serde(serialize_with = "maybe_boards_from_one")]
    pub contact_boards: Option<(usize, usize)>,
}

/// Question 3 in the engine: no contact at `min_pitch + margin`, a contact
/// before the circle at `min_pitch − margin`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EngineMinPitchFigures {
    /// The analytic minimum pitch (m).
    pub min_pitch: Meter,
    /// The margin (m).
    #[serde(rename = "engine_margin")]
    pub margin: Meter,
    /// At `min_pitch + margin`.
    #[serde(rename = "engine_above")]
    pub above: EnginePitchVerdict,
    /// At `min_pitch − margin`.
    #[serde(rename = "engine_below")]
    pub below: EnginePitchVerdict,
    /// Both as the analytic answer says.
    #[serde(rename = "engine_confirms")]
    pub confirms: bool,
}

/// The S-curve of a turnaround: its length, arcs and points.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SCurveFigures {
    /// Length of the S-curve (m).
    pub turnaround_length: Meter,
    /// Radii of its two arcs (m).
    pub arc_radii: [Meter; 2],
    /// Lengths of its two arcs (m).
    pub arc_lengths: [Meter; 2],
    /// Centres of its two arcs (m).
    pub arc_centres: [[Meter; 2]; 2],
    /// Where it leaves the coil-in spiral (m).
    pub entry_point: [Meter; 2],
    /// Where its arcs meet (m).
    pub arcs_tangent_point: [Meter; 2],
    /// Where it joins the coil-out spiral (m).
    pub exit_point: [Meter; 2],
}

/// One candidate of the shortening study.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ShorteningFigures {
    /// Ratio of the arcs' radii.
    pub ratio: f64,
    /// Entry radius (m).
    pub entry_radius: Meter,
    /// Arc radii (m).
    pub radii: [Meter; 2],
    /// S-curve length (m).
    pub length: Meter,
    /// Whether it stays inside the circle.
    pub fits_circle: bool,
    /// Whether no boards touch over the passage (`null`: not checked).
    pub collision_free: Option<bool>,
    /// Whether the chain can follow it (`null`: not checked).
    pub traversable: Option<bool>,
    /// Smallest gap over the passage (m; `null`: not checked).
    pub min_gap: Option<Meter>,
}

/// Question 4: the S-curve, and the shortening study when the scene asks.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TurnaroundFigures {
    /// The S-curve.
    #[serde(flatten)]
    pub scurve: Option<SCurveFigures>,
    /// The shortening candidates.
    #[serde(rename = "shortening", skip_serializing_if = "Option::is_none")]
    pub shortening: Option<Vec<ShorteningFigures>>,
    /// Largest minus smallest length over the ratios at one entry radius (m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_spread_over_ratio: Option<Meter>,
    /// The shortening study's conclusion, in words.
    #[serde(rename = "shortening_conclusion", skip_serializing_if = "Option::is_none")]
    pub conclusion: Option<String>,
}

/// The largest ratio on the sampling grid alone.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GridPeak {
    /// Handle speed over head speed.
    pub ratio: f64,
    /// When (s, head at 1 m/s).
    pub time: Second,
    /// Which handle (0 = head).
    pub handle: usize,
}

/// Question 5, analytic: the largest constant head speed keeping every
/// handle at or under the limit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MaxHeadSpeedFigures {
    /// The S-curve.
    #[serde(flatten)]
    pub scurve: Option<SCurveFigures>,
    /// The answer (m/s).
    pub max_head_speed: MeterPerSecond,
    /// When the peak handle reaches the limit at that speed (s).
    pub peak_time: Second,
    /// The first handle at the peak (0 = head).
    pub peak_handle: usize,
    /// First and last handle sharing the peak.
    pub peak_handles: (usize, usize),
    /// Handle speed over head speed at the peak.
    pub peak_speed_ratio: f64,
    /// When the peak comes with the head at 1 m/s (s).
    pub peak_time_at_unit_speed: Second,
    /// The largest ratio on the grid alone.
    pub grid_peak: GridPeak,
    /// The limit (m/s).
    pub speed_limit: MeterPerSecond,
}

/// Question 5 from the engine's body velocities, beside the analytic answer.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct EngineMaxHeadSpeedFigures {
    /// The engine's answer (m/s).
    pub max_head_speed: MeterPerSecond,
    /// Its peak ratio.
    pub peak_speed_ratio: f64,
    /// Its peak handle (0 = head).
    pub peak_handle: usize,
    /// When (s, head at 1 m/s).
    pub peak_time_at_unit_speed: Second,
    /// The analytic answer (m/s).
    pub analytic_max_head_speed: MeterPerSecond,
    /// The limit (m/s).
    pub speed_limit: MeterPerSecond,
}

/// Issue 16: the time-optimal head speed profile over a passage, keeping
/// every handle at or under the limit (the profile itself is
/// `profile.csv`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FastestPassageFigures {
    /// The least passage time (s).
    pub min_passage_time: Second,
    /// The largest constant head speed over the same passage (m/s).
    pub constant_speed: MeterPerSecond,
    /// The passage time at that constant speed (s).
    pub constant_speed_time: Second,
    /// constant_speed_time − min_passage_time (s).
    pub time_saved: Second,
    /// The passage time of `run_profile.csv` (s): the optimal profile's
    /// points joined by straight lines lowered to stay under it.
    pub run_profile_time: Second,
    /// Head arc length at the start (m).
    pub from: Meter,
    /// Head arc length at the end (m).
    pub to: Meter,
    /// The handle speed limit (m/s).
    pub speed_limit: MeterPerSecond,
    /// The head's own speed limit (m/s), if any.
    pub head_speed_limit: Option<MeterPerSecond>,
    /// The head's acceleration limit (m/s²), if any.
    pub head_accel_limit: Option<f64>,
    /// The largest handle speed over head speed over the passage.
    pub peak_speed_ratio: f64,
    /// Head arc length at that peak (m).
    pub peak_head_s: Meter,
    /// The handle at that peak (0 = head).
    pub peak_handle: usize,
    /// Every handle that binds somewhere, in order of first binding (0 = head).
    pub binding_handles: Vec<usize>,
    /// Kinks of the limit curve cut: binding handle changes.
    pub binding_switches: usize,
    /// Kinks cut where a handle that matters crosses a path joint.
    pub joint_crossings: usize,
    /// Kinks cut where the head speed limit starts or stops binding.
    pub head_limit_crossings: usize,
    /// Segments of the profile (on the limit curve, accelerating, braking).
    pub segments: usize,
    /// Grid samples of the limit curve.
    pub grid_samples: usize,
    /// Chain solves after the grid (cuts, switching points, quadrature).
    pub evaluations: usize,
    /// The quadrature's estimated error, summed (s).
    pub time_error_estimate: Second,
}

/// One S-curve design of the turnaround designer (issue 16).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DesignFigures {
    /// Entry radius (m).
    pub entry_radius: Meter,
    /// Ratio R1/R2.
    pub ratio: f64,
    /// Arc radii R1, R2 (m).
    pub radii: [Meter; 2],
    /// S-curve length (m).
    pub length: Meter,
    /// The passage: head arc lengths (m) from and to, s = 0 at the S-curve's start.
    pub passage: [Meter; 2],
    /// Least passage time (s) under the limit (`null` unless feasible).
    pub passage_time: Option<Second>,
    /// Passage time (s) at the largest constant head speed (`null` unless feasible).
    pub constant_speed_time: Option<Second>,
    /// Smallest board gap over the passage (m; `null` if the chain cannot follow).
    pub min_gap: Option<Meter>,
    /// The closest pair then (0-based; written from 1).
    #[serde(serialize_with = "maybe_boards_from_one")]
    pub min_gap_boards: Option<(usize, usize)>,
    /// `feasible`, `outside_circle`, `not_followable` or `collision`.
    pub verdict: &'static str,
}

/// Issue 16: the S-curve of least passage time, what binds it, and the
/// contest's design beside it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TurnaroundDesignFigures {
    /// The best design found.
    pub optimum: DesignFigures,
    /// What binds it, in words.
    pub binding: String,
    /// The contest's design (entry on the circle, ratio 2) on the same passage definition.
    pub contest: DesignFigures,
    /// What the passage time is: `min_passage_time` or, as a stand-in,
    /// `constant_speed_time`.
    pub objective: &'static str,
    /// Designs evaluated.
    pub evaluations: usize,
    /// Nelder–Mead iterations.
    pub iterations: u64,
    /// Points on the front (`design_front.csv` has them with the grid).
    pub front_points: usize,
}

/// How the engine's error control used rapier's Gauss–Seidel sweeps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SweepFigures {
    /// Steps solved with more than the fewest sweeps.
    pub raised_steps: u64,
    /// Times the count was doubled.
    pub raises: u64,
    /// Largest sweep count used.
    pub max_per_substep: usize,
    /// Mean sweeps per substep.
    pub mean_per_substep: f64,
}

/// The health of an engine run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct EngineRunFigures {
    /// Largest gap seen at any handle joint (m).
    pub max_joint_error: Meter,
    /// Largest distance of any handle from the path (m).
    pub max_path_error: Meter,
    /// Engine steps taken.
    pub engine_steps: u64,
    /// The sweeps.
    pub engine_sweeps: SweepFigures,
}

/// An engine run's table checked against the analytic model at the same
/// sample times (`summary.json`'s `analytic_check`): the figures carry the
/// names `compare`'s summary gives them (handles 0-based, as there).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct AnalyticCheck {
    /// Instants compared.
    pub samples: usize,
    /// Largest distance of an engine handle from the analytic one (m);
    /// `null` when nothing was compared (see `reason`).
    pub max_position_error: Option<Meter>,
    /// Root mean square of the position errors (m); `null` as above.
    pub rms_position_error: Option<Meter>,
    /// Largest |engine speed − analytic speed| (m/s); `null` as above.
    pub max_speed_error: Option<MeterPerSecond>,
    /// Where the largest position error occurred.
    pub max_position_error_at: Option<ErrorSite>,
    /// Where the largest speed error occurred.
    pub max_speed_error_at: Option<ErrorSite>,
    /// The position error (m) above which `run` warns.
    pub position_threshold: Meter,
    /// The speed error (m/s) above which `run` warns.
    pub speed_threshold: MeterPerSecond,
    /// Why nothing was compared (the analytic model could not run the
    /// scene's samples), or `null`.
    pub reason: Option<String>,
}

impl AnalyticCheck {
    /// Whether the position error passes its threshold.
    pub fn position_off(&self) -> bool {
        self.max_position_error
            .is_some_and(|e| e > self.position_threshold || e.is_nan())
    }

    /// Whether the speed error passes its threshold.
    pub fn speed_off(&self) -> bool {
        self.max_speed_error
            .is_some_and(|e| e > self.speed_threshold || e.is_nan())
    }
}

impl StudyFigures {
    /// The analytic minimum pitch (m), for runs that found one.
    pub fn min_pitch(&self) -> Option<Meter> {
        match self {
            Self::MinPitch(f) => Some(f.min_pitch),
            Self::EngineMinPitch(f) => Some(f.min_pitch),
            _ => None,
        }
    }
    /// The largest constant head speed (m/s), for runs that found one.
    pub fn max_head_speed(&self) -> Option<MeterPerSecond> {
        match self {
            Self::MaxHeadSpeed(f) => Some(f.max_head_speed),
            Self::EngineMaxHeadSpeed(f) => Some(f.max_head_speed),
            _ => None,
        }
    }
}
