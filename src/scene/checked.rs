//! The checked, runnable [`Scene`], what it studies ([`Study`]) and why a
//! scene could not be loaded ([`SceneError`], naming the file, the line and
//! the field).

use crate::dragon::DragonSpec;
use crate::engine::EngineSettings;
use crate::motion::{HeadIntegrator, SpeedProfile};
use crate::output::OutputConfig;
use crate::path::Path;
use crate::path::{CompositePath, SCurve, SpiralDirection};
use crate::scene::config::PathConfig;
use crate::scene::locate_field;
use crate::studies::{MinPitchOptions, PassageOptions, ShorteningOptions, SpeedLimitOptions, TurnaroundDesignOptions};
use crate::units::{MeterPerSecond, Second};
use std::fmt;
use std::sync::Arc;

/// A scene that could not be loaded, with where in the file.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("{file}: cannot read the scene: {error}")]
    Io {
        /// The file.
        file: String,
        /// The reason (part of this message, so not a separate source).
        error: std::io::Error,
    },
    /// RON syntax, an unknown or missing field, or a value of the wrong type.
    #[error("{file}:{line}:{col}: {message}")]
    Syntax {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        col: usize,
        /// What the RON reader said.
        message: String,
    },
    /// A well-formed value the models cannot use.
    #[error("{}", invalid_text(file, *line, field, message))]
    Invalid {
        /// The file.
        file: String,
        /// 1-based line of the field, if found.
        line: Option<usize>,
        /// Dotted field path, e.g. `path.pitch`.
        field: String,
        /// What is wrong, in the user's terms.
        message: String,
    },
    /// The run was cancelled before it ended (a [`CancelToken`]).
    ///
    /// [`CancelToken`]: crate::cancel::CancelToken
    #[error("{file}: the run was cancelled at t = {t:.6} s")]
    Cancelled {
        /// The file.
        file: String,
        /// Simulated time (s) reached.
        t: Second,
    },
}

/// The study a scene asks for, checked.
#[derive(Clone, Debug, PartialEq)]
pub enum Study {
    /// Positions and speeds at every sample.
    Trajectory {
        /// Times (s) for the summary.
        report_times: Vec<Second>,
        /// Handles for the summary.
        report_handles: Vec<usize>,
        /// Whether boards may overlap at the start.
        allow_overlap: bool,
    },
    /// The first contact of two non-neighbour boards.
    FirstContact {
        /// Handles for the summary.
        report_handles: Vec<usize>,
    },
    /// Question 3's minimum pitch.
    MinPitch {
        /// Search settings.
        options: MinPitchOptions,
    },
    /// Question 4's turnaround.
    Turnaround {
        /// Times (s) for the summary.
        report_times: Vec<Second>,
        /// Handles for the summary.
        report_handles: Vec<usize>,
        /// The shortening study, if asked for.
        shortening: Option<ShorteningOptions>,
        /// Whether boards may overlap at the start.
        allow_overlap: bool,
    },
    /// Question 5's head-speed limit.
    MaxHeadSpeed {
        /// Search settings.
        options: SpeedLimitOptions,
        /// The turnaround it runs on: the scene's path, built and checked once.
        path: TurnaroundPath,
    },
    /// Issue 16's fastest passage on the scene's path.
    FastestPassage {
        /// Study settings (on a turnaround, `coil_in_end` is `Some(0.0)`).
        options: PassageOptions,
    },
    /// Issue 16's turnaround designer.
    TurnaroundDesign {
        /// Its settings (the family on the scene's pitch and circle).
        options: TurnaroundDesignOptions,
    },
}

/// A turnaround's composite path shared by the scene and its study (equal
/// when it is the same path).
#[derive(Clone, Debug)]
pub struct TurnaroundPath(pub Arc<CompositePath>);

impl PartialEq for TurnaroundPath {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Study {
    /// Whether the study refuses a start at which boards overlap
    /// (`Trajectory` and `Turnaround` unless `allow_overlap`; a
    /// `FirstContact` study reports such a start as its answer).
    pub fn refuses_start_overlap(&self) -> bool {
        match self {
            Study::Trajectory { allow_overlap, .. } | Study::Turnaround { allow_overlap, .. } => !allow_overlap,
            _ => false,
        }
    }

    /// Short name used in summaries: `trajectory`, `first_contact`.
    pub fn kind(&self) -> &'static str {
        match self {
            Study::Trajectory { .. } => "trajectory",
            Study::FirstContact { .. } => "first_contact",
            Study::MinPitch { .. } => "min_pitch",
            Study::Turnaround { .. } => "turnaround",
            Study::MaxHeadSpeed { .. } => "max_head_speed",
            Study::FastestPassage { .. } => "fastest_passage",
            Study::TurnaroundDesign { .. } => "turnaround_design",
        }
    }
    /// Handles shown in summaries.
    pub fn report_handles(&self) -> &[usize] {
        match self {
            Study::Trajectory { report_handles, .. }
            | Study::FirstContact { report_handles }
            | Study::Turnaround { report_handles, .. } => report_handles,
            Study::MinPitch { .. }
            | Study::MaxHeadSpeed { .. }
            | Study::FastestPassage { .. }
            | Study::TurnaroundDesign { .. } => &[],
        }
    }
}

/// A loaded and checked scene.
#[derive(Debug)]
pub struct Scene {
    /// The file it came from (as given).
    pub file: String,
    /// The file stem, used for the output folder.
    pub stem: String,
    /// The scene's text, kept to name lines in later errors.
    pub source: String,
    /// Title.
    pub name: String,
    /// The boards.
    pub dragon: DragonSpec,
    /// The path.
    pub path: Arc<dyn Path>,
    /// Native path parameter of the head at t = 0.
    pub head_q0: f64,
    /// Head speed (m/s).
    pub head_speed: MeterPerSecond,
    /// Head integrator.
    pub integrator: HeadIntegrator,
    /// The head's speed profile (`head.profile`), or `None` for the
    /// constant `head_speed`.
    pub head_profile: Option<Arc<SpeedProfile>>,
    /// Sample times (s), ascending.
    pub times: Vec<Second>,
    /// End of the time span (s).
    pub t_end: Second,
    /// The study.
    pub study: Study,
    /// What to write.
    pub outputs: OutputConfig,
    /// Engine settings, checked.
    pub engine: EngineSettings,
    /// The designed S-curve, for a `Turnaround` path.
    pub scurve: Option<SCurve>,
    /// The field that sets how tightly the path turns (`path.radius`,
    /// `path.pitch`, `path.entry_radius`, …): the one to change when the
    /// dragon cannot follow the path.
    pub turn_field: &'static str,
    /// Where the path ends, in words ("the spiral's centre", "the end of
    /// the circle's last lap", …), for a head that runs off it.
    pub path_end: &'static str,
}

impl Scene {
    /// An error about `field` of this scene, with its line.
    pub fn error(&self, field: &str, message: impl fmt::Display) -> SceneError {
        invalid(&self.file, &self.source, field, message)
    }
}

/// `file:line: field `f`: message`, or, for a field not written in the
/// file, `file: field `f` (not in the file, its default applies): message`
/// (before, `file:?:`).
fn invalid_text(file: &str, line: Option<usize>, field: &str, message: &str) -> String {
    match line {
        Some(l) => format!("{file}:{l}: field `{field}`: {message}"),
        None => format!("{file}: field `{field}` (not in the file, its default applies): {message}"),
    }
}

/// Where `path` ends, in the words of an error about a head that runs off it.
pub(super) fn path_end(path: &PathConfig) -> &'static str {
    match path {
        PathConfig::Spiral {
            direction: SpiralDirection::Inward,
            ..
        } => "the spiral's centre",
        PathConfig::Spiral { .. } => "the spiral's outer end",
        PathConfig::Turnaround { .. } | PathConfig::DoubleSpiral { .. } => "the end of the coil-out spiral",
        PathConfig::Circle { .. } => "the end of the circle's last lap",
        PathConfig::FigureEight { .. } => "the end of the figure of eight's last lap",
        PathConfig::Serpentine { .. } => "the end of the last half circle",
        PathConfig::Spline { closed: true, .. } => "the end of the spline's last lap",
        PathConfig::Spline { .. } => "the spline's last point",
    }
}

/// The field of `path` that sets how tightly it turns.
pub(super) fn turn_field(path: &PathConfig) -> &'static str {
    match path {
        PathConfig::Spiral { .. } => "path.pitch",
        PathConfig::Turnaround {
            entry_radius: Some(_), ..
        } => "path.entry_radius",
        PathConfig::Turnaround { .. } | PathConfig::DoubleSpiral { .. } => "path.circle_radius",
        PathConfig::Circle { .. } | PathConfig::FigureEight { .. } | PathConfig::Serpentine { .. } => "path.radius",
        PathConfig::Spline { .. } => "path.points",
    }
}

pub(super) fn invalid(file: &str, source: &str, field: &str, message: impl fmt::Display) -> SceneError {
    SceneError::Invalid {
        file: file.to_string(),
        line: locate_field(source, field),
        field: field.to_string(),
        message: message.to_string(),
    }
}
