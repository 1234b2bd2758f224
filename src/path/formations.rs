//! Formations beyond the contest's spiral: ready-made paths for a dragon to
//! dance along, each built from pieces with exact arc length and an exact
//! curvature bound (circular arcs, lines, the Archimedean spiral), as the
//! chain solver needs.
//!
//! | constructor | pieces | s = 0 at |
//! |---|---|---|
//! | [`circle`] | one arc of sweep 2π·laps | the end of the last lap |
//! | [`figure_eight`] | 2·laps full circles, left then right | the end of the first circle |
//! | [`serpentine`] | lead-in line, then half circles left, right, … | the end of the lead-in (or of the first arc) |
//! | [`double_spiral`] | coil-in spiral, S-curve of 2 arcs, coil-out spiral | the S-curve's entry |
//! | [`spline`] | optional lead-in line, then 2 [`Bend`]s per interval (a biarc) | the first joint |
//!
//! Every path ends where the formation ends; the dragon trails behind the
//! head, so the head must start far enough along: [`start_for`] gives an
//! arc length at which a dragon of given handle spacings fits behind it
//! (a chord is shorter than its arc, so a curved path needs more arc than
//! the sum of the spacings; see its docs for the bound).
//!
//! A chord of length L exists on a circle of radius r only when L ≤ 2r: the
//! radii here should exceed half the longest handle spacing of the dragon
//! (1.43 m for the contest's head), or the chain solver reports that it
//! found no root.

use super::{Arc, CompositeError, CompositePath, Line, PathPiece};
use super::{SCurve, TurnaroundError, TurnaroundSpec};
use crate::units::Meter;
use nalgebra::{Point2, Vector2};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Why a formation cannot be built or started.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FormationError {
    /// A size is not a finite number > 0.
    #[error("formation `{field}` must be a finite number > 0, got {value}")]
    NotPositive {
        /// Name of the parameter.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A length that may be zero is negative or not finite.
    #[error("formation `{field}` must be a finite number ≥ 0, got {value}")]
    Negative {
        /// Name of the parameter.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// A count is zero.
    #[error("formation `{field}` must be at least 1, got 0")]
    ZeroCount {
        /// Name of the parameter.
        field: &'static str,
    },
    /// A spline needs at least two points (three for a closed one).
    #[error("a {kind} spline needs at least {needed} distinct points, got {count}")]
    TooFewPoints {
        /// "open" or "closed".
        kind: &'static str,
        /// Points needed.
        needed: usize,
        /// Points given (after dropping a closing repeat of the first).
        count: usize,
    },
    /// A point has a coordinate that is not finite.
    #[error("spline point {index} ({x}, {y}) has a coordinate that is not a finite number")]
    NonFinitePoint {
        /// Index of the point (0-based).
        index: usize,
        /// Its x coordinate (m).
        x: f64,
        /// Its y coordinate (m).
        y: f64,
    },
    /// Two consecutive points coincide.
    #[error("spline points {index} and {next} coincide at ({x}, {y}); remove the repeat")]
    RepeatedPoint {
        /// Index of the first of the two (0-based).
        index: usize,
        /// Index of the second.
        next: usize,
        /// x coordinate (m).
        x: f64,
        /// y coordinate (m).
        y: f64,
    },
    /// The tangents at an interval's ends both point back along it, so no
    /// biarc joins them (a cusp in the given points).
    #[error("spline points {index} and {next}: the curve would have to reverse between them; add a point there")]
    NoBiarc {
        /// Index of the interval's first point (0-based).
        index: usize,
        /// Index of its last point.
        next: usize,
    },
    /// The path is too short for the dragon behind the head.
    #[error(
        "the formation has {available:.6} m of path, but the dragon needs {needed:.6} m of it behind the head; \
         add laps or a longer lead-in"
    )]
    TooShort {
        /// Arc length the dragon needs (m), more than the sum of its spacings where the path curves.
        needed: Meter,
        /// Arc length of the whole path (m).
        available: Meter,
    },
    /// The path curves too tightly for a board: no chord of its spacing may exist.
    #[error(
        "a handle spacing of {spacing} m needs a path radius of at least half of it, but the formation has a \
         radius of {radius:.6} m near s = {s:.6} m"
    )]
    TooCurved {
        /// Handle spacing of the board (m).
        spacing: Meter,
        /// Smallest radius of curvature there (m).
        radius: Meter,
        /// Arc length where the board would lie (m).
        s: Meter,
    },
    /// The S-curve of a double spiral cannot be designed.
    #[error("double spiral: {0}")]
    Turnaround(#[from] TurnaroundError),
    /// The pieces do not join (a numerical failure; should not happen).
    #[error("the formation's pieces do not join: {0}")]
    Joint(#[from] CompositeError),
}

impl FormationError {
    /// The formation's parameter to change (`radius`, `lead_in`, `points`,
    /// `pitch`, …), or `None` when no single parameter is to blame.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            FormationError::NotPositive { field, .. }
            | FormationError::Negative { field, .. }
            | FormationError::ZeroCount { field } => Some(field),
            FormationError::TooFewPoints { .. }
            | FormationError::NonFinitePoint { .. }
            | FormationError::RepeatedPoint { .. }
            | FormationError::NoBiarc { .. } => Some("points"),
            FormationError::Turnaround(t) => t.field(),
            FormationError::TooShort { .. } | FormationError::TooCurved { .. } | FormationError::Joint(_) => None,
        }
    }
}

pub(super) fn positive(field: &'static str, value: f64) -> Result<f64, FormationError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(FormationError::NotPositive { field, value })
    }
}

pub(super) fn non_negative(field: &'static str, value: f64) -> Result<f64, FormationError> {
    if value >= 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(FormationError::Negative { field, value })
    }
}

pub(super) fn count(field: &'static str, value: u32) -> Result<u32, FormationError> {
    if value == 0 {
        Err(FormationError::ZeroCount { field })
    } else {
        Ok(value)
    }
}

/// A circle of `radius` (m, > 0) about the origin walked counter-clockwise
/// `laps` (≥ 1) times: one [`Arc`] of sweep 2π·laps starting at (radius, 0),
/// so q and s run on continuously across laps, s ∈ [−2π·radius·laps, 0].
pub fn circle(radius: Meter, laps: u32) -> Result<CompositePath, FormationError> {
    let radius = positive("radius", radius)?;
    let laps = count("laps", laps)?;
    let arc = Arc::new(Point2::origin(), radius, 0.0, TAU * f64::from(laps)).ok_or(FormationError::NotPositive {
        field: "radius",
        value: radius,
    })?;
    Ok(CompositePath::new(vec![PathPiece::whole(arc)])?)
}

/// A figure of eight walked `laps` (≥ 1) times: two circles of `radius`
/// (m, > 0) centred at (∓radius, 0), touching at the origin, where the path
/// heads along +y. Each lap is the left circle counter-clockwise (a left
/// turn), then the right circle clockwise; the joints at the origin are G1
/// (the curvature flips sign there).
pub fn figure_eight(radius: Meter, laps: u32) -> Result<CompositePath, FormationError> {
    let radius = positive("radius", radius)?;
    let laps = count("laps", laps)?;
    let bad = FormationError::NotPositive {
        field: "radius",
        value: radius,
    };
    let left = Arc::new(Point2::new(-radius, 0.0), radius, 0.0, TAU).ok_or(bad.clone())?;
    let right = Arc::new(Point2::new(radius, 0.0), radius, PI, -TAU).ok_or(bad)?;
    let pieces = (0..laps)
        .flat_map(|_| [PathPiece::whole(left), PathPiece::whole(right)])
        .collect();
    Ok(CompositePath::new(pieces)?)
}

/// A serpentine: a straight lead-in of `lead_in` m (≥ 0; 0 for none) along
/// +x ending at the origin, then `arcs` (≥ 1) half circles of `radius`
/// (m, > 0) turning left, right, left, …, stacked along +y (arc k has its
/// centre at (0, (2k+1)·radius)). Every joint is G1.
pub fn serpentine(radius: Meter, arcs: u32, lead_in: Meter) -> Result<CompositePath, FormationError> {
    let radius = positive("radius", radius)?;
    let arcs = count("arcs", arcs)?;
    let lead_in = non_negative("lead_in", lead_in)?;
    let mut pieces = Vec::with_capacity(arcs as usize + 1);
    if let Some(line) = Line::from_direction(Point2::new(-lead_in, 0.0), Vector2::x(), lead_in) {
        pieces.push(PathPiece::whole(line));
    }
    for k in 0..arcs {
        let sweep = if k % 2 == 0 { PI } else { -PI };
        let centre = Point2::new(0.0, f64::from(2 * k + 1) * radius);
        let arc = Arc::new(centre, radius, -FRAC_PI_2, sweep).ok_or(FormationError::NotPositive {
            field: "radius",
            value: radius,
        })?;
        pieces.push(PathPiece::whole(arc));
    }
    Ok(CompositePath::new(pieces)?)
}

/// The double spiral of question 4: coil in on the Archimedean spiral of
/// `pitch` (m, > 0), turn on an S-curve of two arcs (radius ratio `ratio`
/// = R₁/R₂, > 0) inside the turnaround circle of `circle_radius` (m, > 0),
/// coil out on the centrally reflected spiral; s = 0 at the S-curve's
/// entry. Built by [`SCurve::design`] (joints checked to 1e-12).
pub fn double_spiral(pitch: Meter, circle_radius: Meter, ratio: f64) -> Result<CompositePath, FormationError> {
    let spec = TurnaroundSpec {
        pitch: positive("pitch", pitch)?,
        circle_radius: positive("circle_radius", circle_radius)?,
        ratio: positive("ratio", ratio)?,
        entry_radius: None,
    };
    Ok(SCurve::design(spec)?.path()?)
}
