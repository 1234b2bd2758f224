//! The chain of handles on a path: where each handle is, how fast it goes,
//! and how it accelerates.

mod acceleration;
mod loads;
mod solver;
mod state;
mod velocity;

pub use self::acceleration::{
    board_accelerations, curvature_jumps, handle_accelerations, handle_curvatures, BoardAccel, CurvatureSide,
    JUMP_TOLERANCE, SIDE_OFFSET,
};
pub use self::loads::{CarrierLoads, LoadPeaks};
pub use self::solver::{solve_chain, ChainError};
pub use self::state::ChainState;
pub use self::velocity::{board_twists, handle_speeds, BoardTwist};
