//! `EngineSettings`: the knobs of the engine model as a plain `Default`
//! struct, deserialisable from a scene file (unknown fields are rejected).
//!
//! Step rate and substeps were chosen from measurements on question 1 (223
//! boards, head at 1 m/s, one Gauss–Seidel sweep, error = largest handle
//! distance from the analytic model over every whole second):
//!
//! | step (Hz) | substeps | span (s) | max position error (m) | CPU (s) |
//! |---|---|---|---|---|
//! | 60  | 4 | 300 | 2.3e-5 | 3.6 |
//! | 120 | 4 | 300 | 4.3e-6 | 6.1 (4.96 with the joint warm start off, the default now) |
//! | 240 | 4 | 300 | 1.9e-6 | 14.1 |
//! | 480 | 4 | 300 | 5.7e-7 | 26.3 |
//! | 120 | 1 / 2 / 8 | 20 | 5.5e-4 / 1.2e-4 / 2.4e-5 | |
//! | 240 | 1 | 20 | 1.5e-4 | |
//!
//! Four substeps is the sweet spot on the smooth spiral, where more solver
//! work (substeps or sweeps) was measured worse. Off it the error follows the
//! sweeps, not the step: question 4 from −5 to 20 s at 120 Hz × 4 substeps
//! (wall time on the loaded machine) and the serpentine's first 30 s:
//!
//! | scene | step (Hz) | sweeps per substep | max position error (m) | wall (s) |
//! |---|---|---|---|---|
//! | question 4 | 120 | 1 / 8 / 32 / 128 | 1.44e-1 / 3.64e-2 / 2.71e-3 / 7.05e-4 | 0.57 / 1.08 / 1.82 / 6.13 |
//! | question 4 | 240 | 16 | 4.61e-3 | 3.21 |
//! | question 4 | 120 | error control (1–32) | 2.71e-3 (−3 to 16 s) | 2.9 |
//! | serpentine | 120 | 1 / 8 | 1.43e-2 / 6.8e-4 | 1.3 / 2.2 |
//! | serpentine | 120 | error control (1–32) | 2.5e-4 | 2.7 (CPU) |
//!
//! Hence the sweeps come from an error control (`adaptive.rs`), with its
//! residual target of 1e-6 m: at 1e-5 m question 1 is the same, but the
//! figure of eight's first 30 s gave 3.2e-4 m (1.6e-4 m at 1e-6 m), the
//! spline's 5.6e-4 m (1.4e-4 m) and the serpentine's 1.6e-3 m (2.5e-4 m).

use crate::units::Meter;
use serde::Deserialize;

/// Settings of the engine model.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EngineSettings {
    /// Physics steps per simulated second (Hz) (default: `120.0`). Sample
    /// intervals are split into a whole number of equal steps no longer than
    /// `1 / step_hz`.
    pub step_hz: f64,
    /// Solver substeps per step (rapier's `num_solver_iterations`) (default: `4`).
    pub substeps: usize,
    /// Whether every trailing handle is held on the path by a pin-slot joint
    /// (default: `true`). Off, only the head is driven and the chain drifts.
    pub path_correction: bool,
    /// Whether rapier warm-starts joint impulses from the previous step
    /// (default: `false`). In rapier 0.36 it changes nothing but the cost:
    /// each joint's warm impulse is applied right before that joint is
    /// solved, which undoes it (see `adaptive.rs`); on, question 1 gave the
    /// same errors to every printed digit and took 16 % more CPU
    /// (`tests/engine_warm_start.rs` checks that it still changes nothing).
    /// Made to act (rapier patched to apply every warm impulse before the
    /// first sweep), it is unstable at coefficients of 0.7 and more (the
    /// stored impulses carry the last position correction; `adaptive.rs`).
    pub warmstart_joints: bool,
    /// Fewest Gauss–Seidel sweeps per substep (rapier's
    /// `num_internal_pgs_iterations`), where every step starts (default: `1`).
    pub pgs_iterations: usize,
    /// Most Gauss–Seidel sweeps per substep the error control may use
    /// (default: `32`; equal to `pgs_iterations` turns the control off).
    pub max_pgs_iterations: usize,
    /// Residual the error control holds each step to (m) (default: `1e-6`):
    /// the largest joint gap or handle distance from the path after a step.
    /// Above it the next step gets twice the sweeps, below an eighth of it
    /// half as many (see `adaptive.rs`).
    pub residual_target: Meter,
    /// Largest allowed gap between the two bodies at any handle joint (m)
    /// (default: `1e-3`).
    pub joint_tolerance: Meter,
    /// Largest allowed distance of any handle from the path (m) (default: `1e-3`).
    pub path_tolerance: Meter,
    /// Boards per multibody chunk (default: `1`, every hinge an impulse
    /// joint). Above 1, the hinges inside each run of `chunk_boards` boards
    /// are rapier multibody joints (reduced coordinates, exact by
    /// construction) and only the hinges between chunks and at the head are
    /// impulse joints (see `chunks.rs`).
    pub chunk_boards: usize,
    /// Per-board mass ratio r of the solver's board masses (default: `1`,
    /// the boards' real masses): board k gets its real mass and inertia
    /// times r^(−k), so each board is r times heavier than the one behind
    /// it. The chain has no degree of freedom left, so this changes only
    /// the solver's conditioning, not the motion (see `adaptive.rs`); the
    /// loads studies refuse r ≠ 1 (their forces come from joint impulses,
    /// which depend on the masses).
    pub mass_grading: f64,
}

impl Default for EngineSettings {
    fn default() -> Self {
        Self::accurate()
    }
}

impl EngineSettings {
    /// The default: 120 Hz, 4 substeps, 1 to 32 sweeps by the error control;
    /// 4.3e-6 m against the analytic model over the 300 s of question 1
    /// (one sweep throughout), about 2.1 M instructions and 150 µs of CPU
    /// per step there (4.96 s of CPU for the 300 s).
    pub fn accurate() -> Self {
        Self {
            step_hz: 120.0,
            substeps: 4,
            path_correction: true,
            warmstart_joints: false,
            pgs_iterations: 1,
            max_pgs_iterations: 32,
            residual_target: 1e-6,
            joint_tolerance: 1e-3,
            path_tolerance: 1e-3,
            chunk_boards: 1,
            mass_grading: 1.0,
        }
    }

    /// 60 Hz, 4 substeps: 1.3e-4 m on question 1's first 30 s and 2.2e-4 m
    /// over 300 s (measured in session 8). Not cheaper than
    /// [`Self::accurate`]: at 60 Hz the sweep error control raises every
    /// step to 32 sweeps, about twice the CPU (13.7 s against 6.8 s over
    /// question 1's 300 s). The 2.3e-5 m once written here was measured
    /// with one fixed sweep, before the error control existed.
    pub fn fast() -> Self {
        Self {
            step_hz: 60.0,
            ..Self::accurate()
        }
    }

    /// Step length (s) for these settings.
    pub fn dt(&self) -> f64 {
        1.0 / self.step_hz
    }

    /// Checks every field's range.
    pub fn validate(&self) -> Result<(), super::EngineError> {
        let bad = |field, value, reason| Err(super::EngineError::InvalidSetting { field, value, reason });
        if !(self.step_hz.is_finite() && self.step_hz > 0.0) {
            return bad("step_hz", self.step_hz, "must be finite and > 0");
        }
        if self.substeps == 0 || self.substeps > 1000 {
            return bad("substeps", self.substeps as f64, "must be in 1..=1000");
        }
        if self.pgs_iterations == 0 || self.pgs_iterations > 1000 {
            return bad("pgs_iterations", self.pgs_iterations as f64, "must be in 1..=1000");
        }
        if self.max_pgs_iterations < self.pgs_iterations || self.max_pgs_iterations > 1000 {
            return bad(
                "max_pgs_iterations",
                self.max_pgs_iterations as f64,
                "must be in pgs_iterations..=1000",
            );
        }
        if !(self.residual_target.is_finite() && self.residual_target > 0.0) {
            return bad("residual_target", self.residual_target, "must be finite and > 0");
        }
        if self.joint_tolerance.is_nan() || self.joint_tolerance <= 0.0 {
            return bad("joint_tolerance", self.joint_tolerance, "must be > 0 (may be infinite)");
        }
        if self.path_tolerance.is_nan() || self.path_tolerance <= 0.0 {
            return bad("path_tolerance", self.path_tolerance, "must be > 0 (may be infinite)");
        }
        if self.chunk_boards == 0 || self.chunk_boards > MAX_CHUNK_BOARDS {
            return bad(
                "chunk_boards",
                self.chunk_boards as f64,
                "must be in 1..=1000 (boards per multibody chunk)",
            );
        }
        if !(self.mass_grading.is_finite() && self.mass_grading >= 1.0) {
            return bad(
                "mass_grading",
                self.mass_grading,
                "must be finite and >= 1 (per-board mass ratio)",
            );
        }
        Ok(())
    }

    /// Checks that the graded masses of `boards` boards stay normal f64
    /// numbers: the tail board's factor r^(−(boards − 1)) must be at least
    /// 1e-100 (`MIN_MASS_FACTOR`).
    pub fn validate_for_boards(&self, boards: usize) -> Result<(), super::EngineError> {
        self.validate()?;
        let exponent = boards.saturating_sub(1) as f64;
        if exponent * self.mass_grading.ln() > -MIN_MASS_FACTOR.ln() {
            return Err(super::EngineError::InvalidSetting {
                field: "mass_grading",
                value: self.mass_grading,
                reason: "is too large for this dragon: the tail board's mass factor r^-(boards-1) would fall \
                         below 1e-100",
            });
        }
        Ok(())
    }

    /// Solver mass factor r^(−k) of board `k` (1 for board 0).
    pub fn mass_factor(&self, k: usize) -> f64 {
        if self.mass_grading == 1.0 {
            1.0
        } else {
            self.mass_grading.powf(-(k as f64))
        }
    }
}

/// Smallest solver mass factor [`EngineSettings::validate_for_boards`]
/// allows: well inside f64's normal range (1e-308), so that inverse masses
/// (up to 1e100 × the real one) and their products and squares in the
/// solver stay finite (r = 2 on 223 boards gives 1.5e-67).
const MIN_MASS_FACTOR: f64 = 1e-100;

/// Most boards per multibody chunk: each chunk's mass matrix is dense, of
/// size (k + 2)², factorised every substep, so a chunk of 1000 boards would
/// cost seconds per step.
const MAX_CHUNK_BOARDS: usize = 1000;
