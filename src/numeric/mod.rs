//! Numerical building blocks: tolerances and bracketed root finding.

mod root;
mod tolerance;

pub use self::root::{brent, newton_bracketed, RootError};
pub use self::tolerance::Tolerance;
