//! The dragon itself: its boards (plain data) and the rectangles they make.

mod board;
mod spec;

pub use self::board::{sat_gap, sat_gap_unless_above, BoardPose};
pub use self::spec::{BoardSpec, DragonSpec, DEFAULT_AREAL_DENSITY};
