//! `ChainState`: every handle at one instant, as struct-of-arrays by handle.

use crate::dragon::{BoardPose, DragonSpec};
use crate::units::{Meter, MeterPerSecond, Second};
use nalgebra::{Point2, Vector2};

/// Positions and speeds of all handles at time `t`, handle 0 first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ChainState {
    /// Time (s).
    pub t: Second,
    /// Native path parameter of each handle.
    pub q: Vec<f64>,
    /// Arc-length coordinate of each handle on the path (m).
    pub s: Vec<Meter>,
    /// Position of each handle (m).
    pub position: Vec<Point2<f64>>,
    /// Unit path tangent at each handle, in the direction of travel.
    pub tangent: Vec<Vector2<f64>>,
    /// Speed of each handle along the path (m/s).
    pub speed: Vec<MeterPerSecond>,
}

impl ChainState {
    /// Number of handles held.
    pub fn len(&self) -> usize {
        self.q.len()
    }
    /// Whether no handle is held.
    pub fn is_empty(&self) -> bool {
        self.q.is_empty()
    }

    /// Rectangle of board `k` (0-based), between handles `k` and `k+1`.
    pub fn board(&self, dragon: &DragonSpec, k: usize) -> BoardPose {
        let spec = dragon.boards()[k];
        BoardPose::from_handles(self.position[k], self.position[k + 1], spec.length, spec.width)
    }
}
