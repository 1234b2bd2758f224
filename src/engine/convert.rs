//! The single boundary between the crate's nalgebra types and rapier's glam
//! types. Everything else in `engine` calls these helpers instead of
//! converting inline, so a change of rapier's math types touches one file.

use nalgebra::{Point2, Vector2};
use rapier2d_f64::math::Vector;

/// A nalgebra point (m) as a rapier vector.
pub(crate) fn to_rapier(p: Point2<f64>) -> Vector {
    Vector::new(p.x, p.y)
}

/// A nalgebra vector as a rapier vector.
pub(crate) fn vec_to_rapier(v: Vector2<f64>) -> Vector {
    Vector::new(v.x, v.y)
}

/// A rapier vector as a nalgebra point (m).
pub(crate) fn point_from_rapier(v: Vector) -> Point2<f64> {
    Point2::new(v.x, v.y)
}

/// A rapier vector as a nalgebra vector.
pub(crate) fn vec_from_rapier(v: Vector) -> Vector2<f64> {
    Vector2::new(v.x, v.y)
}
