//! `Report`: what a scene run produced, shared by every writer.

use super::{AnalyticCheck, EngineRunFigures, OutputConfig, StudyFigures};
use crate::chain::{CarrierLoads, ChainState};
use crate::dragon::DragonSpec;
use crate::units::{Meter, MeterPerSecond, Second};
use serde::Serialize;

/// One summary row: a handle at a time.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReportRow {
    /// Time (s).
    pub t: Second,
    /// Handle index (0 = head front).
    pub handle: usize,
    /// Handle name ("head", "body 1", …, "tail (rear)").
    pub name: String,
    /// x (m).
    pub x: Meter,
    /// y (m).
    pub y: Meter,
    /// Speed (m/s).
    pub speed: MeterPerSecond,
}

/// The first contact of a contact study.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactReport {
    /// Time (s).
    pub time: Second,
    /// The touching boards, 0-based (head board = 0; the writers number
    /// them from 1).
    pub boards: (usize, usize),
    /// All handles at that time.
    pub state: ChainState,
}

/// What the contact search over a table's span found, for the studies
/// whose table shows the dragon moving freely (`Trajectory`, `Turnaround`):
/// their tables are written even where boards pass through each other, and
/// this says so (`summary.json`'s `first_contact`, a warning on stderr).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum TableContact {
    /// Not searched: the study is not a table of free motion.
    #[default]
    NotSearched,
    /// No two non-neighbour boards touch over the table's span.
    Clear,
    /// Two non-neighbour boards first touch at `time` (s), to 1e-11 s.
    Found {
        /// Time of first contact (s).
        time: Second,
        /// The touching boards, 0-based, front one first (the writers
        /// number them from 1).
        boards: (usize, usize),
        /// Whether they already overlapped at the table's first time (a
        /// start that `allow_overlap: true` let through).
        at_start: bool,
    },
    /// The search stopped before the span's end, at `searched_to` (s),
    /// with no contact before it: the table after it is not checked.
    Unsettled {
        /// Time (s) up to which no two boards touch.
        searched_to: Second,
        /// Certified intervals taken.
        intervals: usize,
        /// Why it stopped.
        reason: SearchStop,
    },
}

/// Why a table's contact search stopped before the span's end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SearchStop {
    /// It took the most intervals the work limit allows for the dragon.
    WorkLimit,
    /// It could not certify the next interval even at its time accuracy
    /// (the motion is too irregular there: a chord near tangency, a jump).
    Stalled,
}

impl SearchStop {
    /// The reason as `summary.json` writes it.
    pub fn as_str(self) -> &'static str {
        match self {
            SearchStop::WorkLimit => "work_limit",
            SearchStop::Stalled => "stalled",
        }
    }
}

/// The results of one scene.
#[derive(Clone, Debug)]
pub struct Report {
    /// Scene file stem (the output folder's name).
    pub scene: String,
    /// Scene title.
    pub name: String,
    /// Study kind.
    pub study: &'static str,
    /// Model that produced it: `analytic` or `engine`.
    pub model: &'static str,
    /// The boards (for handle names).
    pub dragon: DragonSpec,
    /// All handles at every sample.
    pub states: Vec<ChainState>,
    /// Summary rows.
    pub rows: Vec<ReportRow>,
    /// First contact, for contact studies.
    pub contact: Option<ContactReport>,
    /// First contact over the table's span, for tables of free motion.
    pub table_contact: TableContact,
    /// What the study found beyond the rows, typed.
    pub figures: StudyFigures,
    /// The engine's health figures, for engine runs.
    pub engine: Option<EngineRunFigures>,
    /// An engine run's samples against the analytic model at the same
    /// times, for the studies that sample a trajectory.
    pub analytic_check: Option<AnalyticCheck>,
    /// Further files of the study (name, bytes), e.g. `scan.csv`.
    pub extra_files: Vec<(String, Vec<u8>)>,
    /// What the study's own pictures show, for studies that have them.
    pub study_plot: Option<super::StudyPlot>,
    /// What to write.
    pub outputs: OutputConfig,
    /// The carriers' forces at every sample (both sides at a curvature
    /// jump), when `outputs.loads` asked for them.
    pub loads: Vec<CarrierLoads>,
    /// The head's speed profile, when it moved with one (`None`: constant speed).
    pub head_profile: Option<super::HeadProfileSummary>,
}
