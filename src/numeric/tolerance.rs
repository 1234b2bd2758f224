//! One place where the default accuracy of every iterative method is stated.

/// Stopping rule of an iterative method: stop when the change of the unknown
/// is below `abs + rel·|x|`, or fail after `max_iter` iterations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Absolute tolerance on the unknown, in its own unit (default: `1e-13`).
    pub abs: f64,
    /// Relative tolerance on the unknown (default: `1e-15`).
    pub rel: f64,
    /// Iteration cap; every loop in the crate is bounded (default: `200`).
    pub max_iter: usize,
}

impl Default for Tolerance {
    fn default() -> Self {
        Self {
            abs: 1e-13,
            rel: 1e-15,
            max_iter: 200,
        }
    }
}

impl Tolerance {
    /// A tolerance with the given absolute accuracy and the default rest.
    pub fn absolute(abs: f64) -> Self {
        Self { abs, ..Self::default() }
    }

    /// Width below which an interval around `x` counts as converged.
    pub fn width(&self, x: f64) -> f64 {
        self.abs + self.rel * x.abs()
    }
}
