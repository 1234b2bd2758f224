//! Numerical building blocks: tolerances, bracketed root finding and
//! numbers printed readably in messages.

mod display;
mod root;
mod tolerance;

pub use self::display::{readable, readable_numbers};
pub use self::root::{brent, newton_bracketed, RootError};
pub use self::tolerance::Tolerance;
