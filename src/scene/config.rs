//! The scene file's schema, as serde reads it (unknown fields are errors).
//!
//! Every number is SI: metres, seconds, metres per second, radians.

use crate::dragon::BoardSpec;
use crate::motion::HeadIntegrator;
use crate::output::OutputConfig;
use crate::path::SpiralDirection;
use serde::{Deserialize, Serialize};

/// A whole scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "Scene")]
pub struct SceneConfig {
    /// Free-text title shown in summaries (default: the file stem).
    #[serde(default)]
    pub name: Option<String>,
    /// The boards (default: the contest's dragon).
    #[serde(default)]
    pub dragon: DragonConfig,
    /// The path every handle walks.
    pub path: PathConfig,
    /// The head's motion.
    pub head: HeadConfig,
    /// Time span and sample step.
    pub time: TimeConfig,
    /// What to compute.
    pub study: StudyConfig,
    /// What to write.
    #[serde(default)]
    pub outputs: OutputConfig,
    /// Settings of the engine model (used with `--model engine` and by
    /// `compare`; default: the `Accurate` preset).
    #[serde(default)]
    pub engine: EngineConfig,
}

/// A named set of engine settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum EnginePreset {
    /// 120 Hz, 4 substeps: within 1e-5 m of the analytic model on question 1 (default).
    #[default]
    Accurate,
    /// 60 Hz, 4 substeps: 1.3e-4 m on question 1's first 30 s, 2.2e-4 m
    /// over 300 s; the sweep error control then runs 32 sweeps on almost
    /// every step, so it costs about twice `Accurate` (README, engine).
    Fast,
}

/// Engine settings in a scene: a preset, with any field overridden.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineConfig {
    /// The preset the other fields start from (default: `Accurate`).
    #[serde(default)]
    pub preset: EnginePreset,
    /// Physics steps per simulated second (Hz).
    #[serde(default)]
    pub step_hz: Option<f64>,
    /// Solver substeps per step.
    #[serde(default)]
    pub substeps: Option<usize>,
    /// Hold every trailing handle on the path by a joint (default: `true`).
    #[serde(default)]
    pub path_correction: Option<bool>,
    /// Largest allowed gap at a handle joint before the run stops (m).
    #[serde(default)]
    pub joint_tolerance: Option<f64>,
    /// Largest allowed distance of a handle from the path before the run stops (m).
    #[serde(default)]
    pub path_tolerance: Option<f64>,
    /// Boards per rapier multibody chunk (1 = every hinge an impulse joint).
    #[serde(default)]
    pub chunk_boards: Option<usize>,
    /// Per-board solver mass ratio r (1 = real masses; board k weighs r^(−k)
    /// of its real mass).
    #[serde(default)]
    pub mass_grading: Option<f64>,
}

/// The dragon's boards.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum DragonConfig {
    /// A head board, `body_count` body boards and a tail board, all of one
    /// width and hole offset.
    Standard {
        /// Head board length (m) (default: `3.41`).
        #[serde(default = "default_head_length")]
        head_length: f64,
        /// Body board length (m) (default: `2.20`).
        #[serde(default = "default_body_length")]
        body_length: f64,
        /// Tail board length (m) (default: `2.20`).
        #[serde(default = "default_body_length")]
        tail_length: f64,
        /// Number of body boards (default: `221`).
        #[serde(default = "default_body_count")]
        body_count: usize,
        /// Width of every board (m) (default: `0.30`).
        #[serde(default = "default_width")]
        width: f64,
        /// Distance from each board end to its hole centre (m) (default: `0.275`).
        #[serde(default = "default_hole_offset")]
        hole_offset: f64,
        /// Mass per unit area of every board (kg/m²) (default: `15.0`); the
        /// loads scale with it, the motion does not depend on it.
        #[serde(default = "default_areal_density")]
        areal_density: f64,
    },
    /// An explicit list of boards, front to back.
    Boards(Vec<BoardSpec>),
}

fn default_head_length() -> f64 {
    3.41
}
fn default_body_length() -> f64 {
    2.20
}
fn default_body_count() -> usize {
    221
}
fn default_width() -> f64 {
    0.30
}
fn default_hole_offset() -> f64 {
    0.275
}
fn default_areal_density() -> f64 {
    crate::dragon::DEFAULT_AREAL_DENSITY
}

impl Default for DragonConfig {
    fn default() -> Self {
        Self::Standard {
            head_length: default_head_length(),
            body_length: default_body_length(),
            tail_length: default_body_length(),
            body_count: default_body_count(),
            width: default_width(),
            hole_offset: default_hole_offset(),
            areal_density: default_areal_density(),
        }
    }
}

/// The path.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum PathConfig {
    /// Archimedean spiral r = b·θ, b = pitch/(2π).
    Spiral {
        /// Distance between turns (m), > 0.
        pitch: f64,
        /// Direction of travel (default: `Inward`, clockwise).
        #[serde(default = "default_direction")]
        direction: SpiralDirection,
        /// Rotation about the centre (rad) (default: `0.0`).
        #[serde(default)]
        rotation: f64,
        /// Mirror in the x axis before rotating (default: `false`).
        #[serde(default)]
        mirrored: bool,
    },
    /// Question 4's path: the coil-in spiral, an S-curve of two circular arcs
    /// inside the turnaround circle, and the coil-out spiral (the coil-in's
    /// central reflection walked outward). s = 0 where the S-curve starts.
    Turnaround {
        /// Pitch of both spirals (m), > 0.
        pitch: f64,
        /// Radius of the turnaround circle (m) (default: `4.5`).
        #[serde(default = "default_circle_radius")]
        circle_radius: f64,
        /// Ratio of the first arc's radius to the second's (default: `2.0`).
        #[serde(default = "default_ratio")]
        ratio: f64,
        /// Distance of the S-curve's start from the centre (m), on the coil-in
        /// spiral (default: the circle radius).
        #[serde(default)]
        entry_radius: Option<f64>,
    },
    /// A circle of `radius` (m), walked counter-clockwise `laps` times.
    Circle {
        /// Radius (m).
        radius: f64,
        /// Laps (default: `2`).
        #[serde(default = "default_laps")]
        laps: u32,
    },
    /// Two tangent circles of `radius` (m) walked as an 8, `laps` times.
    FigureEight {
        /// Radius of each circle (m).
        radius: f64,
        /// Laps (default: `2`).
        #[serde(default = "default_laps")]
        laps: u32,
    },
    /// A snake of `arcs` alternating half circles of `radius` (m) after a
    /// straight lead-in of `lead_in` (m).
    Serpentine {
        /// Radius of each half circle (m).
        radius: f64,
        /// Number of half circles.
        arcs: u32,
        /// Straight lead-in (m) (default: `0.0`).
        #[serde(default)]
        lead_in: f64,
    },
    /// Coil in, S-turn, coil out: question 4's path with any pitch, circle
    /// and ratio (the entry on the circle).
    DoubleSpiral {
        /// Pitch of both spirals (m).
        pitch: f64,
        /// Radius of the turnaround circle (m) (default: `4.5`).
        #[serde(default = "default_circle_radius")]
        circle_radius: f64,
        /// Ratio of the arcs' radii (default: `2.0`).
        #[serde(default = "default_ratio")]
        ratio: f64,
    },
    /// A smooth curve (biarcs with Bessel tangents: circular arcs, exact
    /// arc length and curvature) through the points (x, y) (m).
    Spline {
        /// The points, in order of travel.
        points: Vec<(f64, f64)>,
        /// Return to the first point and go round again (default: `false`).
        #[serde(default)]
        closed: bool,
        /// Laps of a closed curve (default: `1`).
        #[serde(default = "default_one")]
        laps: u32,
        /// Straight lead-in before the first point (m) (default: `0.0`).
        #[serde(default)]
        lead_in: f64,
    },
}

fn default_laps() -> u32 {
    2
}
fn default_one() -> u32 {
    1
}

fn default_circle_radius() -> f64 {
    4.5
}
fn default_ratio() -> f64 {
    2.0
}

fn default_direction() -> SpiralDirection {
    SpiralDirection::Inward
}

/// Where the head's front handle is at t = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum HeadStart {
    /// On turn `n` of a spiral: θ = 2π·n (the contest's start is `Turn(16.0)`).
    Turn(f64),
    /// At polar angle θ (rad) of a spiral.
    Theta(f64),
    /// At arc-length coordinate s (m) of the path.
    ArcLength(f64),
    /// At the path point (x, y) (m); must lie on the path within 1e-6 m.
    Point(f64, f64),
    /// As early on the path as lets the whole dragon fit behind the head.
    Fit,
}

/// The head's motion.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeadConfig {
    /// Constant speed of the head's front handle along the path (m/s) (default: `1.0`).
    #[serde(default = "default_speed")]
    pub speed: f64,
    /// Position at t = 0.
    pub start: HeadStart,
    /// How the head's position in time is computed (default: `ClosedForm`).
    #[serde(default = "default_integrator")]
    pub integrator: HeadIntegrator,
    /// The head's speed as a profile over arc length or time (default:
    /// `None`, the constant `speed`). With a profile, `speed` must be left
    /// out (README, "Variable head speed").
    #[serde(default)]
    pub profile: Option<super::head_profile::ProfileConfig>,
}

fn default_speed() -> f64 {
    1.0
}
fn default_integrator() -> HeadIntegrator {
    HeadIntegrator::ClosedForm
}

/// Time span (s) and sample step (s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeConfig {
    /// First sample (s).
    pub start: f64,
    /// Last sample (s); for a contact study, the end of the search.
    pub end: f64,
    /// Sample step (s) (default: `1.0`).
    #[serde(default = "default_step")]
    pub step: f64,
}

fn default_step() -> f64 {
    1.0
}

/// What to compute.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum StudyConfig {
    /// Positions and speeds of all handles at every sample.
    Trajectory {
        /// Times (s) shown in the summary (default: none).
        #[serde(default)]
        report_times: Vec<f64>,
        /// Handles shown in the summary (default: head, body 1, 51, 101,
        /// 151, 201 and the tail's rear handle).
        #[serde(default)]
        report_handles: Option<Vec<usize>>,
        /// Whether boards may overlap at the start, as where a formation
        /// crosses itself under the dragon on purpose (default: `false`:
        /// such a start is refused, naming the boards).
        #[serde(default)]
        allow_overlap: bool,
    },
    /// Coil until two boards first touch; report the instant and the pair.
    FirstContact {
        /// Handles shown in the summary (default as for `Trajectory`).
        #[serde(default)]
        report_handles: Option<Vec<usize>>,
    },
    /// Question 3: the smallest pitch of the path's spiral for which the head
    /// coils in from its start to the turnaround circle with no contact.
    MinPitch {
        /// Radius of the turnaround circle (m) (default: `4.5`).
        #[serde(default = "default_circle_radius")]
        circle_radius: f64,
        /// Pitches scanned for feasibility (m) (default: `(0.30, 0.55)`).
        #[serde(default = "default_scan")]
        scan: (f64, f64),
        /// Step of the scan (m) (default: `0.01`).
        #[serde(default = "default_scan_step")]
        scan_step: f64,
        /// Accuracy of the pitch (m) (default: `1e-9`).
        #[serde(default = "default_pitch_tol")]
        tolerance: f64,
    },
    /// Question 4 on a `Turnaround` path: the S-curve's figures, the
    /// trajectory over the time span, and optionally the study of other
    /// S-curves (radius ratios × entry radii), each checked for collisions.
    Turnaround {
        /// Times (s) shown in the summary (default: none).
        #[serde(default)]
        report_times: Vec<f64>,
        /// Handles shown in the summary (default as for `Trajectory`).
        #[serde(default)]
        report_handles: Option<Vec<usize>>,
        /// Radius ratios of the shortening study (default: none, no study).
        #[serde(default)]
        ratios: Vec<f64>,
        /// Entry radii (m) of the shortening study (default: the circle's).
        #[serde(default)]
        entry_radii: Vec<f64>,
        /// Whether boards may overlap at the start, as where a formation
        /// crosses itself under the dragon on purpose (default: `false`:
        /// such a start is refused, naming the boards).
        #[serde(default)]
        allow_overlap: bool,
    },
    /// Question 5 on a `Turnaround` path: the largest constant head speed for
    /// which no handle exceeds `speed_limit` over the whole passage.
    MaxHeadSpeed {
        /// The speed no handle may exceed (m/s) (default: `2.0`).
        #[serde(default = "default_speed_limit")]
        speed_limit: f64,
    },
    /// Issue 16 on any path: the time-optimal head speed profile taking the
    /// head from arc length `from` to `to` with no handle over
    /// `speed_limit` (on a `Turnaround` path s = 0 where the S-curve starts).
    FastestPassage {
        /// Head arc length at the start (m).
        from: f64,
        /// Head arc length at the end (m), > `from`.
        to: f64,
        /// The speed no handle may exceed (m/s) (default: `2.0`).
        #[serde(default = "default_speed_limit")]
        speed_limit: f64,
        /// The head's own speed limit (m/s) (default: none).
        #[serde(default)]
        head_speed_limit: Option<f64>,
        /// The head's acceleration and braking limit (m/s²) (default: none).
        #[serde(default)]
        head_accel_limit: Option<f64>,
        /// Head speed at `from` (m/s), with an acceleration limit (default:
        /// as fast as the limit allows).
        #[serde(default)]
        start_speed: Option<f64>,
        /// Head speed at `to` (m/s), with an acceleration limit (default:
        /// as fast as the limit allows).
        #[serde(default)]
        end_speed: Option<f64>,
        /// Step of the grid of head positions (m) (default: `0.25`).
        #[serde(default = "default_passage_step")]
        grid_step: f64,
    },
    /// Issue 16 on a `Turnaround` path (its pitch and circle): the S-curve
    /// of least passage time under the speed limit that is collision-free
    /// and that the chain can follow, found by Nelder–Mead over entry radius
    /// × ratio, and the front of length against passage time against
    /// clearance (`design_front.csv`). The passage of a design: the head from
    /// `lead` m before the S-curve to `trail` m after its end.
    TurnaroundDesign {
        /// Bounds (m) of the entry radius, the upper at most the circle's (default: `(2.5, 4.5)`).
        #[serde(default = "default_design_entry_radius")]
        entry_radius: (f64, f64),
        /// Bounds of the ratio R1/R2 (default: `(0.5, 4.0)`).
        #[serde(default = "default_design_ratio")]
        ratio: (f64, f64),
        /// The speed no handle may exceed (m/s) (default: `2.0`).
        #[serde(default = "default_speed_limit")]
        speed_limit: f64,
        /// Largest head speed (m/s) (default: none).
        #[serde(default)]
        head_speed_limit: Option<f64>,
        /// Largest head acceleration (m/s²) (default: none).
        #[serde(default)]
        head_accel_limit: Option<f64>,
        /// Arc length (m) of the passage before the S-curve (default: `100.0`).
        #[serde(default = "default_design_lead")]
        lead: f64,
        /// Arc length (m) of the passage after the S-curve's end (default: `100.0`).
        #[serde(default = "default_design_lead")]
        trail: f64,
        /// Points of the starting grid along (entry radius, ratio) (default: `(4, 4)`).
        #[serde(default = "default_design_grid")]
        start_grid: (usize, usize),
        /// Accuracy of the optimum in normalised coordinates (default: `2e-4`).
        #[serde(default = "default_design_tolerance")]
        tolerance: f64,
        /// Nelder–Mead stops when its simplex's passage times spread less (s) (default: `1e-5`).
        #[serde(default = "default_design_time_tolerance")]
        time_tolerance: f64,
        /// Largest number of Nelder–Mead iterations (default: `60`).
        #[serde(default = "default_design_iterations")]
        max_iterations: u64,
        /// Entry radii sampled for the front (default: `7`).
        #[serde(default = "default_design_front")]
        front_samples: usize,
    },
}

fn default_scan() -> (f64, f64) {
    (0.30, 0.55)
}
fn default_scan_step() -> f64 {
    0.01
}
fn default_pitch_tol() -> f64 {
    1e-9
}
fn default_speed_limit() -> f64 {
    2.0
}
fn default_design_entry_radius() -> (f64, f64) {
    (2.5, 4.5)
}
fn default_design_ratio() -> (f64, f64) {
    (0.5, 4.0)
}
fn default_design_lead() -> f64 {
    100.0
}
fn default_design_grid() -> (usize, usize) {
    (4, 4)
}
fn default_design_tolerance() -> f64 {
    2e-4
}
fn default_design_time_tolerance() -> f64 {
    1e-5
}
fn default_design_iterations() -> u64 {
    60
}
fn default_design_front() -> usize {
    7
}
fn default_passage_step() -> f64 {
    0.25
}
