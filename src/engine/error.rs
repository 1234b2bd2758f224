//! `EngineError`: why the engine model stopped. Every variant names the
//! simulated time, the board (0-based) and the figure that failed.

use crate::chain::ChainError;
use crate::motion::HeadError;
use crate::units::{Meter, Second};

/// Why the engine model could not be built or advanced.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EngineError {
    /// A setting is out of range.
    #[error("engine setting `{field}` = {value} is invalid: {reason}")]
    InvalidSetting {
        /// Name of the field of `EngineSettings`.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What the field must satisfy.
        reason: &'static str,
    },
    /// The head cannot be placed at a time.
    #[error(transparent)]
    Head(#[from] HeadError),
    /// The initial chain could not be placed on the path.
    #[error("initial chain at t = {t} s: {source}")]
    InitialChain {
        /// Start time (s).
        t: Second,
        /// The chain solver's reason.
        source: ChainError,
    },
    /// The initial state does not hold one entry per handle.
    #[error("the initial state holds {found} handles, the dragon has {expected} (and at least one board)")]
    StateMismatch {
        /// Handles of the dragon.
        expected: usize,
        /// Entries found in the state (the shortest of its arrays).
        found: usize,
    },
    /// A requested time is NaN or infinite.
    #[error("requested time {requested} s is not finite")]
    NonFiniteTime {
        /// The time requested (s).
        requested: Second,
    },
    /// A requested sample time lies before the model's current time.
    #[error("sample time {requested} s lies before the engine's current time {now} s (times must not decrease)")]
    SampleInPast {
        /// Requested time (s).
        requested: Second,
        /// Current engine time (s).
        now: Second,
    },
    /// Two boards came apart at their shared handle.
    #[error(
        "at t = {t:.6} s the joint at handle {handle} ({hole}) is {separation:.3e} m apart, \
         above the tolerance {tolerance:.3e} m",
        hole = joint_hole(*.handle, *.board)
    )]
    JointSeparation {
        /// Time (s).
        t: Second,
        /// Board whose rear hole (or, for handle 0, front hole) is at the handle.
        board: usize,
        /// Handle index.
        handle: usize,
        /// Distance between the two bodies' anchor points (m).
        separation: Meter,
        /// Tolerance (m).
        tolerance: Meter,
    },
    /// A handle left the path.
    #[error(
        "at t = {t:.6} s handle {handle} (board {board}) is {distance:.3e} m off the path, \
         above the tolerance {tolerance:.3e} m"
    )]
    OffPath {
        /// Time (s).
        t: Second,
        /// Board carrying the handle.
        board: usize,
        /// Handle index.
        handle: usize,
        /// Distance from the path (m), infinite when no nearest point was found.
        distance: Meter,
        /// Tolerance (m).
        tolerance: Meter,
    },
    /// A handle's position predicted for the next step has no nearest
    /// point on the path near the handle's last place (it is not finite,
    /// or so far off that the projection finds none): the chain has
    /// diverged.
    #[error(
        "at t = {t:.6} s handle {handle} (board {board}) cannot be held on the path for the next step: its \
         predicted position {position} has no nearest point on the path near its last place; the engine \
         diverged (a higher \
         engine.step_hz, tighter tolerances or path_correction: true keep it on the path)"
    )]
    LostPath {
        /// Time (s).
        t: Second,
        /// Board carrying the handle.
        board: usize,
        /// Handle index.
        handle: usize,
        /// The predicted position (m), as text (`(x, y)`; NaN or infinite
        /// coordinates as printed).
        position: String,
    },
    /// A body's pose or velocity became NaN or infinite.
    #[error("at t = {t:.6} s board {board} has a non-finite {figure}")]
    NonFinite {
        /// Time (s).
        t: Second,
        /// Board index.
        board: usize,
        /// Which figure: "position", "angle", "velocity".
        figure: &'static str,
    },
    /// Question 3's engine check at a pitch whose coil-in starts with the
    /// head already inside the turnaround circle: there is nothing to check.
    #[error(
        "at pitch {pitch} m the head starts at radius {start_radius:.6} m, inside the turnaround circle \
         (radius {circle_radius} m): the engine has no coil-in to check; start the head further out"
    )]
    StartsInsideCircle {
        /// The pitch (m).
        pitch: Meter,
        /// The head's radius at the start (m).
        start_radius: Meter,
        /// The circle's radius (m).
        circle_radius: Meter,
    },
    /// The run's [`CancelToken`](crate::cancel::CancelToken) was cancelled.
    #[error("cancelled at t = {t:.6} s")]
    Cancelled {
        /// Time (s) reached.
        t: Second,
    },
}

/// Which hole a joint gap is measured at: handle 0 is board 0's front hole
/// on the head's carrier, handle `i > 0` the rear hole of board `i − 1`
/// against the front hole of board `i`.
fn joint_hole(handle: usize, board: usize) -> String {
    if handle == 0 {
        format!("front hole of board {board}, on the head's carrier")
    } else {
        format!("rear of board {board}")
    }
}

#[cfg(test)]
mod test {
    use super::EngineError;

    /// Handle 0 is board 0's front hole (`ChainWorld::handle_anchor`), not
    /// a rear one.
    #[test]
    fn a_gap_at_handle_0_names_the_front_hole() {
        let e = EngineError::JointSeparation {
            t: 1.0,
            board: 0,
            handle: 0,
            separation: 1e-3,
            tolerance: 1e-4,
        };
        let m = e.to_string();
        assert!(m.contains("front hole of board 0"), "{m}");
        assert!(!m.contains("rear"), "{m}");
        let e = EngineError::JointSeparation {
            t: 1.0,
            board: 2,
            handle: 3,
            separation: 1e-3,
            tolerance: 1e-4,
        };
        assert!(e.to_string().contains("handle 3 (rear of board 2)"), "{e}");
    }
}
