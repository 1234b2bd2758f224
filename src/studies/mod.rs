//! The contest's questions 3–5 as library functions, each returning a
//! result struct with its figures:
//! - [`min_pitch()`] (question 3): the smallest pitch that lets the head coil
//!   in to the turnaround circle without a collision;
//! - [`turnaround`] (question 4): the S-curve, its trajectory table, and
//!   whether another S-curve is shorter;
//! - [`speed_limit`] (question 5): the largest head speed that keeps every
//!   handle at or below a speed limit;
//! - [`fastest_passage()`] (issue 16): the time-optimal head speed profile
//!   over a passage on any path under that limit, with
//!   [`passage_profile`], its forward–backward core for any limit curve;
//! - [`turnaround_design()`] (issue 16): the S-curve of least passage time
//!   under the speed limit, collision-free and followable.

mod clearance;
pub mod fastest_passage;
pub mod min_pitch;
mod passage_limit;
pub mod passage_profile;
pub mod speed_limit;
pub mod turnaround;
pub mod turnaround_design;

pub use self::clearance::{window_clearance, ClearanceOptions, WindowClearance};
pub use self::fastest_passage::{
    fastest_passage, min_head_accel_limit, Bound, PassageCuts, PassageOptions, PassageResult, PassageSegment,
    ProfilePoint,
};
pub use self::min_pitch::{
    coil_in_clearance, coil_in_clearance_cancellable, min_pitch, min_pitch_cancellable, Clearance, MinPitchOptions,
    MinPitchResult,
};
pub use self::speed_limit::{max_head_speed, max_head_speed_cancellable, SpeedLimitOptions, SpeedLimitResult};
pub use self::turnaround::{
    q4_trajectory, shortening_study, shortening_study_cancellable, ShorteningOptions, ShorteningRow, ShorteningStudy,
    TurnaroundTrajectory,
};
pub use self::turnaround_design::{
    evaluate_design, passage_time, turnaround_design, Binding, DesignPoint, DesignVerdict, PassageTime,
    TurnaroundDesign, TurnaroundDesignOptions,
};

use crate::analytic::{Discontinuity, ModelError};
use crate::path::TurnaroundError;

/// Why a study could not be completed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StudyError {
    /// The model could not place the dragon.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The turnaround could not be built.
    #[error(transparent)]
    Turnaround(#[from] TurnaroundError),
    /// The dragon does not move continuously over the passage studied (a
    /// handle jumps, walks backwards, or its speed is unbounded), so no
    /// figure of its speeds means anything.
    #[error("the dragon cannot follow the path: {0}")]
    Discontinuous(Discontinuity),
    /// The turnaround designer found no feasible design to start from.
    #[error("no design of the family is feasible: all {tried} designs of the starting grid and the front collide, leave the circle or cannot be followed")]
    NoFeasibleDesign {
        /// Designs tried.
        tried: usize,
    },
    /// The optimiser itself failed (a numerical failure; should not happen).
    #[error("the optimiser failed: {0}")]
    Optimiser(&'static str),
    /// A study setting is unusable (not finite, out of order, out of range).
    #[error("{field}: {reason}")]
    BadOption {
        /// The setting's name, as the scene spells it.
        field: &'static str,
        /// What is wrong.
        reason: String,
    },
    /// A search found no sign change where one was needed.
    #[error("{what}: no sign change on [{lo}, {hi}]")]
    NoBracket {
        /// What was searched.
        what: &'static str,
        /// Lower end searched.
        lo: f64,
        /// Upper end searched.
        hi: f64,
    },
}
