//! A board's rectangle from its two handles, and the signed separating-axis
//! gap between two rectangles.
//!
//! The gap is the largest signed distance between the two rectangles'
//! projections over the four edge normals. By the separating axis theorem
//! it is positive exactly when the rectangles are apart, zero when they
//! touch and negative when they overlap; it is continuous in the poses, so
//! the moment of first contact is a root of it. When positive it is a lower
//! bound of the Euclidean distance.

use crate::units::Meter;
use nalgebra::{Point2, Vector2};

/// A board placed in the plane: centre, unit axis (rear → front), half
/// length and half width (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoardPose {
    /// Centre of the rectangle (m).
    pub centre: Point2<f64>,
    /// Unit vector from the rear handle to the front handle.
    pub axis: Vector2<f64>,
    /// Half of the board length (m).
    pub half_length: Meter,
    /// Half of the board width (m).
    pub half_width: Meter,
}

impl BoardPose {
    /// The board whose front hole is at `front` and rear hole at `rear`; the
    /// holes sit on the centre line, `hole_offset` from each end.
    pub fn from_handles(front: Point2<f64>, rear: Point2<f64>, length: Meter, width: Meter) -> Self {
        let d = front - rear;
        Self {
            centre: nalgebra::center(&front, &rear),
            axis: d / d.norm(),
            half_length: 0.5 * length,
            half_width: 0.5 * width,
        }
    }

    /// Radius of the circle around the centre that holds the board (m).
    pub fn bounding_radius(&self) -> Meter {
        (self.half_length * self.half_length + self.half_width * self.half_width).sqrt()
    }

    /// The four corners, counter-clockwise from front-left.
    pub fn corners(&self) -> [Point2<f64>; 4] {
        let u = self.axis * self.half_length;
        let n = Vector2::new(-self.axis.y, self.axis.x) * self.half_width;
        [
            self.centre + u + n,
            self.centre - u + n,
            self.centre - u - n,
            self.centre + u - n,
        ]
    }

    /// Half extent of the rectangle projected on the unit vector `dir` (m).
    fn radius_along(&self, dir: &Vector2<f64>) -> Meter {
        let along = self.axis.dot(dir).abs();
        let across = (self.axis.x * dir.y - self.axis.y * dir.x).abs();
        self.half_length * along + self.half_width * across
    }
}

/// Signed separating-axis gap between two rectangles (m): > 0 apart,
/// 0 touching, < 0 overlapping.
pub fn sat_gap(a: &BoardPose, b: &BoardPose) -> Meter {
    let d = b.centre - a.centre;
    sat_axes(a, b)
        .iter()
        .map(|n| axis_gap(a, b, &d, n))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// [`sat_gap`], or `None` as soon as one axis shows it is above `bound`
/// (m): the gap is the largest of the four axes' gaps, so one of them
/// above `bound` puts it above. When it returns a value, that value is
/// [`sat_gap`]'s to the last bit (the same axes, the same arithmetic, the
/// same order). For searches of the smallest gap that skip pairs that
/// cannot beat the best so far.
pub fn sat_gap_unless_above(a: &BoardPose, b: &BoardPose, bound: Meter) -> Option<Meter> {
    let d = b.centre - a.centre;
    let mut gap = f64::NEG_INFINITY;
    for n in &sat_axes(a, b) {
        let g = axis_gap(a, b, &d, n);
        if g > bound {
            return None;
        }
        gap = gap.max(g);
    }
    Some(gap)
}

/// The four edge normals the gap is measured along.
fn sat_axes(a: &BoardPose, b: &BoardPose) -> [Vector2<f64>; 4] {
    [
        a.axis,
        Vector2::new(-a.axis.y, a.axis.x),
        b.axis,
        Vector2::new(-b.axis.y, b.axis.x),
    ]
}

/// The gap (m) between the projections of `a` and `b` (centres `d` apart)
/// on the unit vector `n`.
fn axis_gap(a: &BoardPose, b: &BoardPose, d: &Vector2<f64>, n: &Vector2<f64>) -> Meter {
    d.dot(n).abs() - a.radius_along(n) - b.radius_along(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn board(cx: f64, cy: f64, angle: f64) -> BoardPose {
        BoardPose {
            centre: Point2::new(cx, cy),
            axis: Vector2::new(angle.cos(), angle.sin()),
            half_length: 1.0,
            half_width: 0.15,
        }
    }

    #[test]
    fn parallel_boards_have_their_edge_gap() {
        let g = sat_gap(&board(0.0, 0.0, 0.0), &board(0.0, 0.5, 0.0));
        assert!((g - 0.2).abs() < 1e-15);
    }

    #[test]
    fn crossing_boards_overlap() {
        assert!(sat_gap(&board(0.0, 0.0, 0.0), &board(0.0, 0.0, 1.0)) < 0.0);
    }

    /// parry's pose and cuboid of a board.
    fn parry(p: &BoardPose) -> (parry2d_f64::math::Pose, parry2d_f64::shape::Cuboid) {
        use parry2d_f64::math::{Pose, Vector};
        (
            Pose::new(Vector::new(p.centre.x, p.centre.y), p.axis.y.atan2(p.axis.x)),
            parry2d_f64::shape::Cuboid::new(Vector::new(p.half_length, p.half_width)),
        )
    }

    /// parry's Euclidean distance (GJK; 0 when they overlap).
    fn parry_distance(a: &BoardPose, b: &BoardPose) -> f64 {
        let ((pa, ca), (pb, cb)) = (parry(a), parry(b));
        parry2d_f64::query::distance(&pa, &ca, &pb, &cb).unwrap().distance
    }

    /// parry's signed contact distance (negative: penetration depth).
    fn parry_contact(a: &BoardPose, b: &BoardPose) -> f64 {
        let ((pa, ca), (pb, cb)) = (parry(a), parry(b));
        parry2d_f64::query::contact(&pa, &ca, &pb, &cb, 10.0)
            .unwrap()
            .unwrap()
            .dist
    }

    /// Board `b` at `angle`, moved so that its lowest corner is at (x, y).
    fn lowest_corner_at(angle: f64, x: f64, y: f64) -> BoardPose {
        let b = board(0.0, 0.0, angle);
        let low = b.corners().into_iter().min_by(|p, q| p.y.total_cmp(&q.y)).unwrap();
        board(x - low.x, y - low.y, angle)
    }

    #[test]
    fn gap_equals_parry_distance_when_a_corner_faces_an_edge() {
        // A corner of b above the top edge of a (y = 0.15), its foot on the
        // edge: the distance is the corner's height above it, and the
        // separating axis is a's normal.
        let a = board(0.0, 0.0, 0.0);
        for (angle, x, d) in [(0.7, 0.3, 0.2), (1.2, -0.8, 1e-3), (2.5, 0.95, 0.05), (0.3, 0.0, 1e-7)] {
            let b = lowest_corner_at(angle, x, 0.15 + d);
            let (g, dist) = (sat_gap(&a, &b), parry_distance(&a, &b));
            assert!((g - d).abs() < 1e-14, "angle {angle}: gap {g} vs {d}");
            // Measured: 2.8e-17 m.
            assert!((g - dist).abs() < 1e-15, "angle {angle}: gap {g} vs parry {dist}");
        }
    }

    #[test]
    fn gap_equals_parry_distance_edge_to_edge_and_end_to_end() {
        let a = board(0.0, 0.0, 0.0);
        for (b, d) in [
            (board(0.7, 0.5, 0.0), 0.2), // side by side, offset along the axis
            (board(2.3, 0.1, 0.0), 0.3), // end to end, nearly in line
            (board(0.0, -0.300_001, 0.0), 1e-6),
        ] {
            let (g, dist) = (sat_gap(&a, &b), parry_distance(&a, &b));
            assert!((g - d).abs() < 1e-14, "gap {g} vs {d}");
            // Measured: 0.
            assert!((g - dist).abs() < 1e-15, "gap {g} vs parry {dist}");
        }
    }

    #[test]
    fn gap_is_below_parry_distance_corner_to_corner() {
        // Corners (1, 0.15) and (1 + d, 0.15 + d) closest: the distance is
        // d√2, the best axis shows d.
        let a = board(0.0, 0.0, 0.0);
        for d in [0.1, 1e-3] {
            let b = board(2.0 + d, 0.3 + d, 0.0);
            let (g, dist) = (sat_gap(&a, &b), parry_distance(&a, &b));
            assert!((g - d).abs() < 1e-14, "gap {g} vs {d}");
            assert!((dist - d * 2f64.sqrt()).abs() < 1e-15, "parry {dist}");
        }
    }

    #[test]
    fn overlap_depth_equals_parrys_penetration() {
        let a = board(0.0, 0.0, 0.0);
        for (b, depth) in [
            (board(0.4, 0.25, 0.0), 0.05),                   // side by side, overlapping
            (lowest_corner_at(0.9, 0.2, 0.15 - 0.02), 0.02), // a corner pushed in
        ] {
            let (g, c) = (sat_gap(&a, &b), parry_contact(&a, &b));
            assert!((g + depth).abs() < 1e-14, "gap {g} vs -{depth}");
            // Measured: 2.8e-17 m at most.
            assert!((g - c).abs() < 1e-15, "gap {g} vs parry {c}");
            assert_eq!(parry_distance(&a, &b), 0.0);
        }
    }
}
