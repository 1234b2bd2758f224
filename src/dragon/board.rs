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
    let axes = [
        a.axis,
        Vector2::new(-a.axis.y, a.axis.x),
        b.axis,
        Vector2::new(-b.axis.y, b.axis.x),
    ];
    axes.iter()
        .map(|n| d.dot(n).abs() - a.radius_along(n) - b.radius_along(n))
        .fold(f64::NEG_INFINITY, f64::max)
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

    #[test]
    fn gap_agrees_with_parry_distance_when_corner_faces_edge() {
        use parry2d_f64::math::Pose;
        use parry2d_f64::shape::Cuboid;
        let a = board(0.0, 0.0, 0.0);
        let b = board(0.3, 1.4, 0.7);
        let g = sat_gap(&a, &b);
        let iso = |p: &BoardPose| {
            Pose::new(
                parry2d_f64::math::Vector::new(p.centre.x, p.centre.y),
                p.axis.y.atan2(p.axis.x),
            )
        };
        let cub = Cuboid::new(parry2d_f64::math::Vector::new(1.0, 0.15));
        let dist = parry2d_f64::query::distance(&iso(&a), &cub, &iso(&b), &cub)
            .unwrap()
            .distance;
        assert!(g <= dist + 1e-12, "SAT gap {g} must bound distance {dist}");
        assert!(g > 0.0 && dist > 0.0);
    }
}
