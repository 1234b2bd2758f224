//! The chain of handles on a path: where each handle is, and how fast it goes.

mod solver;
mod state;
mod velocity;

pub use self::solver::{solve_chain, ChainError};
pub use self::state::ChainState;
pub use self::velocity::{board_twists, handle_speeds, BoardTwist};
