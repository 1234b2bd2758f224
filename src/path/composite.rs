//! A path of pieces joined end to end on one arc-length coordinate.
//!
//! Each piece is any [`Path`] restricted to a native-parameter interval
//! `[q_lo, q_hi]` of its own. The first piece may be unbounded behind
//! (q_lo = −∞, e.g. a coil-in spiral coming from afar) and the last one
//! unbounded ahead (a coil-out spiral going away); every joint is at a
//! finite parameter.
//!
//! Coordinates:
//! - arc length s (m): s = 0 at the first joint (the end of piece 0; for a
//!   single piece, at its finite end), continuous across joints;
//! - native parameter Q: on piece j, Q = Q_j + c_j·(q − q_j), with the
//!   anchor q_j the joint end of the piece (its end for piece 0, its start
//!   for the others) and c_j = |dP/dq| at the anchor, so |dP/dQ| = 1 on
//!   the anchor side of every joint. For arcs and lines (q = s) the map is a
//!   shift; for a spiral it is θ scaled to metres at the joint. At a G1 joint
//!   whose left piece ends at unit speed in Q (a line, an arc, or piece 0)
//!   dP/dQ is then continuous, which keeps Newton's method in Q quadratic
//!   when a chord's ends lie on different pieces.
//!
//! [`CompositePath::new`] checks that every joint is G1: end points within
//! [`JointTolerance::position`] and unit tangents within
//! [`JointTolerance::tangent`] (rad).

use super::{Path, PathSample};
use crate::units::{Meter, PerMeter, Radian};
use std::sync::Arc as Shared;

/// One piece: a path and the interval of its native parameter used.
#[derive(Clone, Debug)]
pub struct PathPiece {
    path: Shared<dyn Path>,
    q_lo: f64,
    q_hi: f64,
}

impl PathPiece {
    /// `path` restricted to native parameters `[q_lo, q_hi]` (checked by
    /// [`CompositePath::new`]).
    pub fn new(path: impl Path + 'static, q_lo: f64, q_hi: f64) -> Self {
        Self {
            path: Shared::new(path),
            q_lo,
            q_hi,
        }
    }

    /// The whole of `path`.
    pub fn whole(path: impl Path + 'static) -> Self {
        let (q_lo, q_hi) = path.q_range();
        Self::new(path, q_lo, q_hi)
    }

    /// `path` restricted to its arc lengths `[s_lo, s_hi]` (m, in the
    /// piece's own arc-length coordinate; infinite ends allowed).
    pub fn from_s(path: impl Path + 'static, s_lo: Meter, s_hi: Meter) -> Self {
        let (d_lo, d_hi) = path.q_range();
        let q_lo = if s_lo == f64::NEG_INFINITY {
            d_lo
        } else {
            path.q_of_s(s_lo)
        };
        let q_hi = if s_hi == f64::INFINITY { d_hi } else { path.q_of_s(s_hi) };
        Self::new(path, q_lo, q_hi)
    }

    /// The underlying path.
    pub fn path(&self) -> &dyn Path {
        &*self.path
    }
    /// The native-parameter interval used, in the piece's own parameter.
    pub fn q_interval(&self) -> (f64, f64) {
        (self.q_lo, self.q_hi)
    }
}

/// Tolerances of the G1 check at each joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointTolerance {
    /// Largest distance (m) between the end of a piece and the start of the
    /// next (default: `1e-9`).
    pub position: Meter,
    /// Largest angle (rad) between their unit tangents (default: `1e-9`).
    pub tangent: Radian,
}

impl Default for JointTolerance {
    fn default() -> Self {
        Self {
            position: 1e-9,
            tangent: 1e-9,
        }
    }
}

/// Why pieces cannot be joined into a [`CompositePath`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CompositeError {
    /// No pieces were given.
    #[error("a composite path needs at least one piece")]
    Empty,
    /// A piece's interval is empty, not a number, or outside its domain.
    #[error(
        "piece {piece}: the parameter interval [{q_lo}, {q_hi}] is empty or leaves the piece's domain [{dom_lo}, {dom_hi}]"
    )]
    BadInterval {
        /// Piece index (0-based).
        piece: usize,
        /// Requested interval.
        q_lo: f64,
        /// Requested interval.
        q_hi: f64,
        /// The piece's own domain.
        dom_lo: f64,
        /// The piece's own domain.
        dom_hi: f64,
    },
    /// A piece is unbounded at an end where it is joined to another piece
    /// (only the very first start and the very last end may be infinite).
    #[error("piece {piece} is unbounded at its {end} end, where it must join piece {other}")]
    Unbounded {
        /// Piece index (0-based).
        piece: usize,
        /// "start" or "end".
        end: &'static str,
        /// The piece it should join.
        other: usize,
    },
    /// The end of a piece and the start of the next are too far apart.
    #[error(
        "joint {joint} (end of piece {joint} → start of piece {next}): the end points are {gap:.3e} m apart \
         (tolerance {tol:.1e} m)",
        next = joint + 1
    )]
    PositionGap {
        /// Joint index: between pieces `joint` and `joint + 1`.
        joint: usize,
        /// Distance between the end points (m).
        gap: Meter,
        /// Tolerance (m).
        tol: Meter,
    },
    /// The unit tangents at a joint differ.
    #[error(
        "joint {joint} (end of piece {joint} → start of piece {next}): the tangents differ by {angle:.3e} rad \
         (tolerance {tol:.1e} rad); the joint is not G1",
        next = joint + 1
    )]
    TangentKink {
        /// Joint index: between pieces `joint` and `joint + 1`.
        joint: usize,
        /// Angle between the unit tangents (rad).
        angle: Radian,
        /// Tolerance (rad).
        tol: Radian,
    },
}

/// A piece placed on the composite coordinates.
#[derive(Clone, Debug)]
struct Placed {
    piece: PathPiece,
    /// Local anchor parameter q_j and its local arc length.
    anchor_q: f64,
    anchor_local_s: Meter,
    /// Composite Q and s at the anchor.
    anchor_big_q: f64,
    anchor_s: Meter,
    /// c_j = dQ/dq.
    scale: f64,
    /// Composite interval of the piece.
    big_q: (f64, f64),
    s: (Meter, Meter),
}

impl Placed {
    fn local_q(&self, big_q: f64) -> f64 {
        (self.anchor_q + (big_q - self.anchor_big_q) / self.scale).clamp(self.piece.q_lo, self.piece.q_hi)
    }
    fn big_q(&self, q: f64) -> f64 {
        self.anchor_big_q + self.scale * (q - self.anchor_q)
    }
}

/// Pieces joined end to end (G1-checked) on one arc-length coordinate with
/// s = 0 at the first joint; see the module docs for the coordinates.
#[derive(Clone, Debug)]
pub struct CompositePath {
    pieces: Vec<Placed>,
}

/// Every piece's interval lies in its path's domain, and only the first
/// piece's start and the last piece's end may be infinite.
fn check_intervals(pieces: &[PathPiece]) -> Result<(), CompositeError> {
    let n = pieces.len();
    for (j, p) in pieces.iter().enumerate() {
        let (dom_lo, dom_hi) = p.path.q_range();
        if !(p.q_lo < p.q_hi && p.q_lo >= dom_lo && p.q_hi <= dom_hi) {
            return Err(CompositeError::BadInterval {
                piece: j,
                q_lo: p.q_lo,
                q_hi: p.q_hi,
                dom_lo,
                dom_hi,
            });
        }
        if j > 0 && !p.q_lo.is_finite() {
            return Err(CompositeError::Unbounded {
                piece: j,
                end: "start",
                other: j - 1,
            });
        }
        if j + 1 < n && !p.q_hi.is_finite() {
            return Err(CompositeError::Unbounded {
                piece: j,
                end: "end",
                other: j + 1,
            });
        }
    }
    Ok(())
}

/// Each piece ends where the next starts, in position and tangent, to `tol`.
fn check_joints(pieces: &[PathPiece], tol: JointTolerance) -> Result<(), CompositeError> {
    for j in 0..pieces.len() - 1 {
        let a = pieces[j].path.sample(pieces[j].q_hi);
        let b = pieces[j + 1].path.sample(pieces[j + 1].q_lo);
        let gap = (a.point - b.point).norm();
        if gap.is_nan() || gap > tol.position {
            return Err(CompositeError::PositionGap {
                joint: j,
                gap,
                tol: tol.position,
            });
        }
        let (ta, tb) = (a.tangent(), b.tangent());
        let angle = (ta.x * tb.y - ta.y * tb.x).atan2(ta.dot(&tb)).abs();
        if angle.is_nan() || angle > tol.tangent {
            return Err(CompositeError::TangentKink {
                joint: j,
                angle,
                tol: tol.tangent,
            });
        }
    }
    Ok(())
}

impl Placed {
    /// Piece `j` placed after `prev` (the piece before it, if any).
    fn new(j: usize, piece: PathPiece, prev: Option<&Placed>) -> Self {
        // Piece 0 anchors at its end (the first joint), or at its start
        // when its end is infinite, or at q = 0 when both are.
        let anchor_q = if j > 0 || piece.q_hi.is_finite() {
            piece.q_hi
        } else if piece.q_lo.is_finite() {
            piece.q_lo
        } else {
            0.0
        };
        let anchor_q = if j > 0 { piece.q_lo } else { anchor_q };
        // c_j = |dP/dq| at the anchor, so that |dP/dQ| = 1 there.
        let scale = piece.path.sample(anchor_q).dp.norm();
        let anchor_local_s = piece.path.s_of_q(anchor_q);
        let (anchor_big_q, anchor_s) = match prev {
            Some(prev) => (prev.big_q.1, prev.s.1),
            None => (0.0, 0.0),
        };
        let mut p = Placed {
            anchor_q,
            anchor_local_s,
            anchor_big_q,
            anchor_s,
            scale,
            big_q: (0.0, 0.0),
            s: (0.0, 0.0),
            piece,
        };
        let (q_lo, q_hi) = (p.piece.q_lo, p.piece.q_hi);
        p.big_q = (p.big_q(q_lo), p.big_q(q_hi));
        let s_at = |q: f64, p: &Placed| -> Meter {
            if q.is_infinite() {
                q
            } else {
                p.anchor_s + (p.piece.path.s_of_q(q) - p.anchor_local_s)
            }
        };
        p.s = (s_at(q_lo, &p), s_at(q_hi, &p));
        p
    }
}

impl CompositePath {
    /// Joins `pieces` in order with the default [`JointTolerance`].
    pub fn new(pieces: Vec<PathPiece>) -> Result<Self, CompositeError> {
        Self::with_tolerance(pieces, JointTolerance::default())
    }

    /// Joins `pieces` in order, checking each joint against `tol`.
    pub fn with_tolerance(pieces: Vec<PathPiece>, tol: JointTolerance) -> Result<Self, CompositeError> {
        if pieces.is_empty() {
            return Err(CompositeError::Empty);
        }
        check_intervals(&pieces)?;
        check_joints(&pieces, tol)?;
        let mut placed: Vec<Placed> = Vec::with_capacity(pieces.len());
        for (j, piece) in pieces.into_iter().enumerate() {
            let p = Placed::new(j, piece, placed.last());
            placed.push(p);
        }
        Ok(Self { pieces: placed })
    }

    /// Number of pieces.
    pub fn piece_count(&self) -> usize {
        self.pieces.len()
    }
    /// Piece `j` (0-based).
    pub fn piece(&self, j: usize) -> &PathPiece {
        &self.pieces[j].piece
    }
    /// Arc-length interval (m) of piece `j` on the composite coordinate.
    pub fn piece_s_range(&self, j: usize) -> (Meter, Meter) {
        self.pieces[j].s
    }
    /// Native-parameter interval of piece `j` on the composite coordinate.
    pub fn piece_q_range(&self, j: usize) -> (f64, f64) {
        self.pieces[j].big_q
    }
    /// Arc length (m) of each joint; joint j is between pieces j and j+1.
    pub fn joint_s(&self) -> Vec<Meter> {
        self.pieces[..self.pieces.len() - 1].iter().map(|p| p.s.1).collect()
    }
    /// The piece holding arc length `s` (a joint belongs to the piece before it).
    pub fn piece_at_s(&self, s: Meter) -> usize {
        let last = self.pieces.len() - 1;
        self.pieces[..last].iter().position(|p| s <= p.s.1).unwrap_or(last)
    }
    /// The piece holding native parameter `q` (a joint belongs to the piece before it).
    pub fn piece_at_q(&self, q: f64) -> usize {
        let last = self.pieces.len() - 1;
        self.pieces[..last].iter().position(|p| q <= p.big_q.1).unwrap_or(last)
    }
}

impl Path for CompositePath {
    fn q_range(&self) -> (f64, f64) {
        (self.pieces[0].big_q.0, self.pieces[self.pieces.len() - 1].big_q.1)
    }

    fn s_of_q(&self, q: f64) -> Meter {
        let p = &self.pieces[self.piece_at_q(q)];
        p.anchor_s + (p.piece.path.s_of_q(p.local_q(q)) - p.anchor_local_s)
    }

    fn q_of_s(&self, s: Meter) -> f64 {
        let p = &self.pieces[self.piece_at_s(s)];
        let local = p.piece.path.q_of_s(s - p.anchor_s + p.anchor_local_s);
        p.big_q(local.clamp(p.piece.q_lo, p.piece.q_hi))
    }

    fn sample(&self, q: f64) -> PathSample {
        let p = &self.pieces[self.piece_at_q(q)];
        let smp = p.piece.path.sample(p.local_q(q));
        let c = p.scale;
        PathSample {
            point: smp.point,
            dp: smp.dp / c,
            ddp: smp.ddp / (c * c),
        }
    }

    fn speed(&self, q: f64) -> f64 {
        let p = &self.pieces[self.piece_at_q(q)];
        p.piece.path.speed(p.local_q(q)) / p.scale
    }

    fn analytic_on(&self, q_lo: f64, q_hi: f64) -> bool {
        let (lo, hi) = (q_lo.min(q_hi), q_lo.max(q_hi));
        let j = self.piece_at_q(lo);
        let p = &self.pieces[j];
        j == self.piece_at_q(hi) && lo > p.big_q.0 && p.piece.path.analytic_on(p.local_q(lo), p.local_q(hi))
    }

    fn curvature_bound(&self, q_lo: f64, q_hi: f64) -> PerMeter {
        let (lo, hi) = (q_lo.min(q_hi), q_lo.max(q_hi));
        self.pieces
            .iter()
            .filter(|p| p.big_q.0 <= hi && p.big_q.1 >= lo)
            .map(|p| p.piece.path.curvature_bound(p.local_q(lo), p.local_q(hi)))
            .fold(0.0, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::{Arc, Line};
    use nalgebra::{Point2, Vector2};

    fn line_arc_line() -> CompositePath {
        let l1 = Line::from_direction(Point2::new(-3.0, -1.0), Vector2::new(1.0, 0.0), 3.0).unwrap();
        let arc = Arc::new(
            Point2::new(0.0, 0.0),
            1.0,
            -std::f64::consts::FRAC_PI_2,
            std::f64::consts::PI,
        )
        .unwrap();
        let l2 = Line::from_direction(Point2::new(0.0, 1.0), Vector2::new(-1.0, 0.0), 4.0).unwrap();
        CompositePath::new(vec![PathPiece::whole(l1), PathPiece::whole(arc), PathPiece::whole(l2)]).unwrap()
    }

    #[test]
    fn arc_length_is_zero_at_the_first_joint_and_continuous() {
        let c = line_arc_line();
        assert_eq!(c.s_range(), (-3.0, std::f64::consts::PI + 4.0));
        let js = c.joint_s();
        assert!((js[1] - std::f64::consts::PI).abs() < 1e-15);
        for s in [-2.0, -1e-9, 0.0, 1e-9, 1.0, js[1], js[1] + 0.5] {
            assert!((c.s_of_q(c.q_of_s(s)) - s).abs() < 1e-14);
        }
    }

    #[test]
    fn the_curvature_bound_covers_every_piece_crossed() {
        let c = line_arc_line();
        assert_eq!(c.curvature_bound(-2.0, -1.0), 0.0);
        assert_eq!(c.curvature_bound(-1.0, 0.5), 1.0);
        assert_eq!(c.curvature_bound(-1.0, 10.0), 1.0);
    }

    #[test]
    fn the_path_is_analytic_inside_a_piece_and_not_across_a_joint() {
        let c = line_arc_line();
        let (j0, j1) = (c.piece_q_range(1).0, c.piece_q_range(1).1);
        assert!(c.analytic_on(j0 - 2.0, j0 - 1.0));
        assert!(c.analytic_on(j0 + 0.1, j1 - 0.1));
        assert!(!c.analytic_on(j0 - 1e-9, j0 + 1e-9));
        assert!(!c.analytic_on(j1 + 1e-9, j1 - 1e-9));
        // A joint belongs to the piece before it: an interval starting on it
        // spans two pieces' formulas.
        assert!(!c.analytic_on(j0, j0 + 0.5));
    }

    #[test]
    fn a_kinked_joint_is_named_in_the_error() {
        let l1 = Line::new(Point2::new(0.0, 0.0), Point2::new(1.0, 0.0)).unwrap();
        let l2 = Line::new(Point2::new(1.0, 0.0), Point2::new(1.0, 1.0)).unwrap();
        let err = CompositePath::new(vec![PathPiece::whole(l1), PathPiece::whole(l2)]).unwrap_err();
        assert!(matches!(err, CompositeError::TangentKink { joint: 0, .. }));
        assert!(err.to_string().contains("joint 0"), "{err}");
        let l3 = Line::new(Point2::new(1.0, 0.1), Point2::new(2.0, 0.1)).unwrap();
        let err = CompositePath::new(vec![PathPiece::whole(l1), PathPiece::whole(l3)]).unwrap_err();
        assert!(matches!(err, CompositeError::PositionGap { joint: 0, .. }), "{err}");
    }
}
