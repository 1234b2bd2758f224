//! The S-curve turnaround: two circular arcs tangent to each other and to
//! the coil-in and coil-out spirals (contest question 4).
//!
//! The coil-out spiral is the coil-in spiral turned by π about the centre
//! and walked outward ([`Spiral::central_reflection_reversed`]). The head
//! leaves the coil-in spiral at the entry point P₁ (polar angle θ₁, radius
//! r₁ = b·θ₁; by default on the turnaround circle) and joins the coil-out
//! spiral at the exit P₂ = −P₁, where, by the central symmetry, the unit
//! tangent of travel T is the same as at P₁.
//!
//! Construction: let n be the unit normal to T at P₁ that points to the
//! side of the centre (n·P₁ < 0), D = P₁ − P₂ = 2P₁. Arc 1 (radius R₁ = k·R₂)
//! has its centre C₁ = P₁ + R₁·n and arc 2 (radius R₂) its centre
//! C₂ = P₂ − R₂·n, so each arc is tangent to its spiral. The arcs touch
//! externally (turning opposite ways, an S) when |C₁ − C₂| = R₁ + R₂, i.e.
//! |D + (R₁+R₂)·n|² = (R₁+R₂)², which gives R₁ + R₂ = −|D|²/(2·D·n): the sum
//! of the radii does not depend on k. The arcs meet at
//! P_t = C₁ + R₁·(C₂ − C₁)/|C₂ − C₁|. Both arcs turn through the same angle
//! (the tangent returns to T), so the S-curve length (R₁+R₂)·Δφ does not
//! depend on k either, for any fixed entry point.

use super::{Arc, CompositeError, CompositePath, JointTolerance, Path, PathPiece, Spiral};
use crate::units::{Meter, Radian};
use nalgebra::{Point2, Vector2};

/// What to build: the contest's turnaround by default.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnaroundSpec {
    /// Pitch of the coil-in spiral (m) (default: `1.7`).
    pub pitch: Meter,
    /// Radius of the turnaround circle (m) (default: `4.5`).
    pub circle_radius: Meter,
    /// Ratio k = R₁ / R₂ of the first arc's radius to the second's (default: `2.0`).
    pub ratio: f64,
    /// Distance (m) of the entry point from the centre, on the coil-in
    /// spiral; `None` for the circle radius (default: `None`).
    pub entry_radius: Option<Meter>,
}

impl Default for TurnaroundSpec {
    fn default() -> Self {
        Self {
            pitch: 1.7,
            circle_radius: 4.5,
            ratio: 2.0,
            entry_radius: None,
        }
    }
}

/// Why a turnaround cannot be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TurnaroundError {
    /// A parameter is not a finite positive number.
    #[error("turnaround `{field}` must be a finite number > 0, got {value}")]
    NotPositive {
        /// Name of the field.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// The entry point lies outside the turnaround circle.
    #[error(
        "turnaround `entry_radius` {entry_radius} m lies outside the turnaround circle of radius {circle_radius} m"
    )]
    EntryOutsideCircle {
        /// Requested entry radius (m).
        entry_radius: Meter,
        /// Circle radius (m).
        circle_radius: Meter,
    },
    /// The radius ratio is so extreme that the smaller arc's tangency to
    /// the larger is lost to rounding.
    #[error(
        "turnaround `ratio` {ratio} is out of range: it must lie in 1/{MAX_RADIUS_RATIO:e}..={MAX_RADIUS_RATIO:e}, \
         or the smaller arc is too small beside the larger for double precision to keep them tangent"
    )]
    RatioOutOfRange {
        /// The ratio asked for.
        ratio: f64,
    },
    /// An arc came out with a radius or sweep that is not a finite number
    /// > 0 (sizes beyond what double precision resolves).
    #[error(
        "turnaround arc {arc} comes out with radius {radius} m or no sweep; the sizes are beyond double precision"
    )]
    ArcVanishes {
        /// 1 or 2.
        arc: usize,
        /// Its radius (m).
        radius: Meter,
    },
    /// The pieces did not join (a numerical failure; should not happen).
    #[error("the turnaround pieces do not join: {0}")]
    Joint(#[from] CompositeError),
}

/// Largest ratio of the S-curve's arc radii, either way round: at 1e6 the
/// joint of the two arcs is already 4e-11 rad off tangent (tolerance
/// 1e-12 rad), at 1e4 it is within it.
pub const MAX_RADIUS_RATIO: f64 = 1e4;

impl TurnaroundError {
    /// The field of a turnaround's specification (`pitch`, `circle_radius`,
    /// `ratio`, `entry_radius`) to change, or `None` when no single field is
    /// to blame.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            TurnaroundError::NotPositive { field, .. } => Some(field),
            TurnaroundError::EntryOutsideCircle { .. } => Some("entry_radius"),
            TurnaroundError::RatioOutOfRange { .. } => Some("ratio"),
            TurnaroundError::ArcVanishes { .. } | TurnaroundError::Joint(_) => None,
        }
    }
}

/// A designed S-curve and the spirals it joins.
#[derive(Clone, Debug, PartialEq)]
pub struct SCurve {
    /// The specification it was built from.
    pub spec: TurnaroundSpec,
    /// The coil-in spiral (inward, clockwise).
    pub coil_in: Spiral,
    /// The coil-out spiral (the coil-in's central reflection, outward).
    pub coil_out: Spiral,
    /// Polar angle θ₁ (rad) of the entry point on the coil-in spiral, and of
    /// the exit point on the coil-out spiral.
    pub entry_theta: Radian,
    /// Entry point P₁ (m): end of the coil-in spiral, start of arc 1.
    pub entry: Point2<f64>,
    /// Exit point P₂ = −P₁ (m): end of arc 2, start of the coil-out spiral.
    pub exit: Point2<f64>,
    /// Unit tangent of travel at both P₁ and P₂.
    pub tangent: Vector2<f64>,
    /// Point (m) where arc 1 meets arc 2.
    pub tangent_point: Point2<f64>,
    /// Arc 1 (radius R₁) and arc 2 (radius R₂), in the order travelled.
    pub arcs: [Arc; 2],
}

impl SCurve {
    /// Designs the S-curve for `spec`; see the module docs for the method.
    pub fn design(spec: TurnaroundSpec) -> Result<Self, TurnaroundError> {
        let entry_radius = spec.entry_radius.unwrap_or(spec.circle_radius);
        for (field, value) in [
            ("pitch", spec.pitch),
            ("circle_radius", spec.circle_radius),
            ("ratio", spec.ratio),
            ("entry_radius", entry_radius),
        ] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(TurnaroundError::NotPositive { field, value });
            }
        }
        if !(spec.ratio <= MAX_RADIUS_RATIO && spec.ratio >= 1.0 / MAX_RADIUS_RATIO) {
            return Err(TurnaroundError::RatioOutOfRange { ratio: spec.ratio });
        }
        if entry_radius > spec.circle_radius {
            return Err(TurnaroundError::EntryOutsideCircle {
                entry_radius,
                circle_radius: spec.circle_radius,
            });
        }
        let coil_in = Spiral::coil_in(spec.pitch);
        let coil_out = coil_in.central_reflection_reversed();
        let entry_theta = entry_radius / coil_in.b();
        let smp = coil_in.sample(coil_in.q_of_theta(entry_theta));
        let entry = smp.point;
        let exit = Point2::from(-entry.coords);
        let tangent = smp.tangent();
        let d = entry - exit;
        let left = Vector2::new(-tangent.y, tangent.x);
        // n points to the centre's side; arc 1 turns that way, arc 2 back.
        let (n, turn1) = if d.dot(&left) < 0.0 { (left, 1.0) } else { (-left, -1.0) };
        let sum = -d.norm_squared() / (2.0 * d.dot(&n));
        let r2 = sum / (spec.ratio + 1.0);
        let r1 = spec.ratio * r2;
        let c1 = entry + n * r1;
        let c2 = exit - n * r2;
        let tangent_point = c1 + (c2 - c1) * (r1 / (r1 + r2));
        let arc1 = arc_between(c1, r1, entry, tangent_point, turn1)
            .ok_or(TurnaroundError::ArcVanishes { arc: 1, radius: r1 })?;
        let arc2 = arc_between(c2, r2, tangent_point, exit, -turn1)
            .ok_or(TurnaroundError::ArcVanishes { arc: 2, radius: r2 })?;
        Ok(Self {
            spec,
            coil_in,
            coil_out,
            entry_theta,
            entry,
            exit,
            tangent,
            tangent_point,
            arcs: [arc1, arc2],
        })
    }

    /// Radii (R₁, R₂) of the arcs (m).
    pub fn radii(&self) -> [Meter; 2] {
        [self.arcs[0].radius(), self.arcs[1].radius()]
    }
    /// Centres (C₁, C₂) of the arcs (m).
    pub fn centres(&self) -> [Point2<f64>; 2] {
        [self.arcs[0].centre(), self.arcs[1].centre()]
    }
    /// Lengths of the two arcs (m).
    pub fn arc_lengths(&self) -> [Meter; 2] {
        [self.arcs[0].length(), self.arcs[1].length()]
    }
    /// Length of the whole S-curve (m).
    pub fn length(&self) -> Meter {
        self.arcs[0].length() + self.arcs[1].length()
    }
    /// Distance of the entry point from the centre (m).
    pub fn entry_radius(&self) -> Meter {
        self.entry.coords.norm()
    }
    /// Largest distance (m) of any S-curve point from the centre (it must
    /// not exceed the circle radius for the S-curve to fit).
    pub fn max_distance_from_centre(&self) -> Meter {
        self.arcs.iter().map(arc_max_distance).fold(0.0, f64::max)
    }

    /// The full path: coil-in spiral (from infinitely far out to P₁), arc 1,
    /// arc 2, coil-out spiral (from P₂ outward), with arc length s = 0 at P₁,
    /// G1 joints checked to 1e-12 m and 1e-12 rad.
    pub fn path(&self) -> Result<CompositePath, TurnaroundError> {
        let q1 = self.coil_in.q_of_theta(self.entry_theta);
        let q2 = self.coil_out.q_of_theta(self.entry_theta);
        let tol = JointTolerance {
            position: 1e-12,
            tangent: 1e-12,
        };
        Ok(CompositePath::with_tolerance(
            vec![
                PathPiece::new(self.coil_in.clone(), f64::NEG_INFINITY, q1),
                PathPiece::whole(self.arcs[0]),
                PathPiece::whole(self.arcs[1]),
                PathPiece::new(self.coil_out.clone(), q2, f64::INFINITY),
            ],
            tol,
        )?)
    }
}

/// The arc of centre `c` and radius `r` from `a` to `b`, turning left
/// (`turn` = 1) or right (`turn` = −1), sweep in (0, 2π) in magnitude;
/// `None` when the radius or the sweep is not a finite number > 0.
fn arc_between(c: Point2<f64>, r: Meter, a: Point2<f64>, b: Point2<f64>, turn: f64) -> Option<Arc> {
    let (u, v) = (a - c, b - c);
    let mut sweep = (u.x * v.y - u.y * v.x).atan2(u.dot(&v));
    let two_pi = 2.0 * std::f64::consts::PI;
    if turn > 0.0 && sweep <= 0.0 {
        sweep += two_pi;
    } else if turn < 0.0 && sweep >= 0.0 {
        sweep -= two_pi;
    }
    Arc::new(c, r, u.y.atan2(u.x), sweep)
}

/// Largest distance from the origin of a point of `arc`.
fn arc_max_distance(arc: &Arc) -> Meter {
    let c = arc.centre().coords;
    let ends = arc.start().coords.norm().max(arc.end().coords.norm());
    if c.norm() == 0.0 {
        return arc.radius();
    }
    // The farthest point of the full circle is at angle atan2(c); is it on the arc?
    let far = c.y.atan2(c.x);
    let two_pi = 2.0 * std::f64::consts::PI;
    let rel = ((far - arc.start_angle()) * arc.sweep().signum()).rem_euclid(two_pi);
    if rel <= arc.sweep().abs() {
        c.norm() + arc.radius()
    } else {
        ends
    }
}
