//! Board rectangles (length × width, centred on the handle line, the holes
//! `HOLE_OFFSET` from each end) and the separating-axis gap between two.
//!
//! For two convex polygons the largest separation of their projections over
//! the edge normals is positive exactly when they are apart (the separating
//! axis theorem), and each such projection separation is at most their
//! distance: so the gap is a lower bound of the Euclidean distance, and
//! ≤ 0 when they touch or overlap.

use super::{HOLE_OFFSET, WIDTH};
use nalgebra::{Point2, Vector2};

/// A board placed in the plane.
#[derive(Clone, Copy, Debug)]
pub struct Rect {
    pub corners: [Point2<f64>; 4],
    pub centre: Point2<f64>,
    /// Radius of the circle about the centre holding the board (m).
    pub radius: f64,
}

impl Rect {
    /// The board of `length` whose front hole is at `front` and rear hole at `rear`.
    pub fn new(front: Point2<f64>, rear: Point2<f64>, length: f64) -> Self {
        let spacing = (front - rear).norm();
        assert!(
            (spacing + 2.0 * HOLE_OFFSET - length).abs() < 1e-6,
            "holes {spacing} m apart on a {length} m board"
        );
        let u = (front - rear) / spacing;
        let n = Vector2::new(-u.y, u.x);
        let centre = nalgebra::center(&front, &rear);
        let (hl, hw) = (0.5 * length, 0.5 * WIDTH);
        Self {
            corners: [
                centre + hl * u + hw * n,
                centre - hl * u + hw * n,
                centre - hl * u - hw * n,
                centre + hl * u - hw * n,
            ],
            centre,
            radius: (hl * hl + hw * hw).sqrt(),
        }
    }

    /// The two edge normals.
    fn normals(&self) -> [Vector2<f64>; 2] {
        let e0 = (self.corners[0] - self.corners[1]).normalize();
        [e0, Vector2::new(-e0.y, e0.x)]
    }
}

/// Projection interval of the corners on `n`.
fn project(r: &Rect, n: &Vector2<f64>) -> (f64, f64) {
    r.corners
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), c| {
            let x = c.coords.dot(n);
            (lo.min(x), hi.max(x))
        })
}

/// Separating-axis gap (m): > 0 apart (and at most their distance),
/// ≤ 0 touching or overlapping.
pub fn gap(a: &Rect, b: &Rect) -> f64 {
    let [n0, n1] = a.normals();
    let [n2, n3] = b.normals();
    [n0, n1, n2, n3]
        .iter()
        .map(|n| {
            let (alo, ahi) = project(a, n);
            let (blo, bhi) = project(b, n);
            (blo - ahi).max(alo - bhi)
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// A lower bound of the distance between `a` and `b` (m), cheap when the
/// boards are far apart (their bounding circles), exact in sign otherwise.
pub fn gap_lower_bound(a: &Rect, b: &Rect) -> f64 {
    let circles = (a.centre - b.centre).norm() - a.radius - b.radius;
    if circles > 1.0 {
        circles
    } else {
        circles.max(gap(a, b))
    }
}
