//! Bracketed scalar root finding.
//!
//! Both methods require a sign change on the bracket `[lo, hi]` and keep it
//! for every iterate, so they never leave the bracket and never return a
//! root outside it. On failure they return the last bracket.

use super::Tolerance;

/// Why a root search failed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum RootError {
    /// `f(lo)` and `f(hi)` have the same sign (or one is not finite).
    #[error("no sign change on [{lo}, {hi}]: f(lo) = {f_lo}, f(hi) = {f_hi}")]
    NoBracket {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
        /// f at the lower end.
        f_lo: f64,
        /// f at the upper end.
        f_hi: f64,
    },
    /// The iteration cap was reached; `[lo, hi]` still holds the root.
    #[error("no convergence within the iteration cap; root in [{lo}, {hi}]")]
    NoConvergence {
        /// Lower end of the last bracket.
        lo: f64,
        /// Upper end of the last bracket.
        hi: f64,
    },
}

/// Newton's method safeguarded by bisection on `[lo, hi]`.
///
/// `f` returns the value and the derivative. A Newton step that would leave
/// the current bracket, or that does not halve it, is replaced by bisection,
/// so convergence is guaranteed and quadratic near a simple root.
pub fn newton_bracketed(
    mut f: impl FnMut(f64) -> (f64, f64),
    lo: f64,
    hi: f64,
    guess: f64,
    tol: Tolerance,
) -> Result<f64, RootError> {
    let (mut a, mut b) = (lo.min(hi), lo.max(hi));
    let (fa, _) = f(a);
    let (fb, _) = f(b);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if !(fa.is_finite() && fb.is_finite()) || fa.signum() == fb.signum() {
        return Err(RootError::NoBracket {
            lo: a,
            hi: b,
            f_lo: fa,
            f_hi: fb,
        });
    }
    let a_negative = fa < 0.0;
    let mut x = if guess > a && guess < b { guess } else { 0.5 * (a + b) };
    let mut last_width = b - a;
    for _ in 0..tol.max_iter {
        let (fx, dfx) = f(x);
        if fx == 0.0 {
            return Ok(x);
        }
        if (fx < 0.0) == a_negative {
            a = x;
        } else {
            b = x;
        }
        let newton = x - fx / dfx;
        let width = b - a;
        let next = if newton.is_finite() && newton > a && newton < b && width < 0.75 * last_width
            || newton.is_finite() && newton > a && newton < b && (newton - x).abs() < 0.25 * width
        {
            newton
        } else {
            0.5 * (a + b)
        };
        last_width = width;
        if (next - x).abs() <= tol.width(x) || width <= tol.width(x) {
            return Ok(next);
        }
        x = next;
    }
    Err(RootError::NoConvergence { lo: a, hi: b })
}

/// [`brent`] of a fallible `f` (a model that may fail to place the dragon):
/// the first error is returned as the outer `Err`, and `f` is not called
/// again after it.
pub fn try_brent<E>(
    f: impl FnMut(f64) -> Result<f64, E>,
    lo: f64,
    hi: f64,
    tol: Tolerance,
) -> Result<Result<f64, RootError>, E> {
    let mut failure = None;
    let root = brent(super::minimize::first_error(f, &mut failure), lo, hi, tol);
    failure.map_or(Ok(root), Err)
}

/// Brent's step from `b` by inverse quadratic interpolation (secant when
/// `a == c`) through the points `x = [a, b, c]` with values `f`, or `None`
/// when it would leave the bracket or shrink it too slowly (then Brent
/// bisects); `m` is half the bracket, `e` the step before last.
fn interpolation_step(x: [f64; 3], f: [f64; 3], m: f64, e: f64, tol1: f64) -> Option<f64> {
    let ([a, b, c], [fa, fb, fc]) = (x, f);
    let s = fb / fa;
    let (mut p, mut q);
    if a == c {
        p = 2.0 * m * s;
        q = 1.0 - s;
    } else {
        let qq = fa / fc;
        let r = fb / fc;
        p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
    }
    if p > 0.0 {
        q = -q;
    } else {
        p = -p;
    }
    (2.0 * p < (3.0 * m * q - (tol1 * q).abs()).min((e * q).abs())).then(|| p / q)
}

/// Brent's method (inverse quadratic interpolation, secant and bisection) on
/// `[lo, hi]`, for functions without a cheap derivative.
///
/// Method: R. P. Brent, *Algorithms for Minimization without Derivatives*,
/// 1973, ch. 4. Guarantee: the returned `x` lies in a bracket of width at most
/// `2·tol.width(x)` that holds a sign change of `f`.
pub fn brent(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64, tol: Tolerance) -> Result<f64, RootError> {
    let (mut a, mut b) = (lo, hi);
    let (mut fa, mut fb) = (f(a), f(b));
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if !(fa.is_finite() && fb.is_finite()) || fa.signum() == fb.signum() {
        return Err(RootError::NoBracket {
            lo,
            hi,
            f_lo: fa,
            f_hi: fb,
        });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..tol.max_iter {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = tol.width(b);
        let m = 0.5 * (c - b);
        if m.abs() <= tol1 || fb == 0.0 {
            return Ok(b);
        }
        let step = (e.abs() >= tol1 && fa.abs() > fb.abs())
            .then(|| interpolation_step([a, b, c], [fa, fb, fc], m, e, tol1))
            .flatten();
        match step {
            Some(step) => {
                e = d;
                d = step;
            }
            None => {
                d = m;
                e = m;
            }
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(m) };
        fb = f(b);
        if !fb.is_finite() {
            return Err(RootError::NoConvergence {
                lo: a.min(c),
                hi: a.max(c),
            });
        }
    }
    Err(RootError::NoConvergence {
        lo: b.min(c),
        hi: b.max(c),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_finds_the_cube_root_of_two() {
        let x = newton_bracketed(|x| (x * x * x - 2.0, 3.0 * x * x), 0.0, 2.0, 1.0, Tolerance::default()).unwrap();
        assert!((x - 2f64.cbrt()).abs() < 1e-14);
    }

    #[test]
    fn brent_finds_the_root_of_cosine() {
        let x = brent(f64::cos, 1.0, 2.0, Tolerance::default()).unwrap();
        assert!((x - std::f64::consts::FRAC_PI_2).abs() < 1e-13);
    }

    #[test]
    fn a_missing_sign_change_is_an_error() {
        assert!(matches!(
            brent(|x| x * x + 1.0, -1.0, 1.0, Tolerance::default()),
            Err(RootError::NoBracket { .. })
        ));
    }
}
