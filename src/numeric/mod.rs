//! Numerical building blocks: tolerances, bracketed root finding and
//! minimisation, adaptive quadrature, and numbers printed readably in messages.

mod display;
mod minimize;
mod quadrature;
mod root;
mod tolerance;

pub use self::display::{readable, readable_numbers};
pub use self::minimize::{brent_max, brent_min, try_brent_max, try_brent_min, Extremum};
pub use self::quadrature::{try_gauss_kronrod, Quadrature};
pub use self::root::{brent, newton_bracketed, try_brent, RootError};
pub use self::tolerance::Tolerance;
