//! Bracketed one-dimensional minimisation without derivatives.
//!
//! Method: R. P. Brent, *Algorithms for Minimization without Derivatives*,
//! 1973, ch. 5 (golden-section search accelerated by parabolic steps).
//! Precondition: f is unimodal on the bracket (a kink at the extremum, as
//! where a handle crosses a joint, is fine; the golden steps take over).
//! Guarantee: the returned abscissa lies within `tol.width(x)` of a local
//! minimiser in the bracket, or at an end of it; at most `tol.max_iter`
//! evaluations besides the two ends.
//!
//! The `try_` variants take a fallible `f` (a model that may fail to place
//! the dragon): the first error stops further evaluations and is returned.

use super::Tolerance;

/// An extremum found: abscissa and value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extremum {
    /// Abscissa.
    pub x: f64,
    /// Value there.
    pub value: f64,
}

/// Minimum of `f` on `[lo, hi]` to abscissa tolerance `tol` (Brent's
/// method). The ends are evaluated too, so a minimum at an end of the
/// bracket is found.
pub fn brent_min(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64, tol: Tolerance) -> Extremum {
    const CGOLD: f64 = 0.381_966_011_250_105_1;
    let (mut a, mut b) = (lo.min(hi), lo.max(hi));
    let (f_lo, f_hi) = (f(a), f(b));
    let mut x = a + CGOLD * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..tol.max_iter {
        let xm = 0.5 * (a + b);
        let tol1 = tol.width(x);
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let e_old = e;
            if p.abs() < (0.5 * q * e_old).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 { x + d } else { x + tol1.copysign(d) };
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv) = (w, fw);
            (w, fw) = (x, fx);
            (x, fx) = (u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv) = (w, fw);
                (w, fw) = (u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    let mut best = Extremum { x, value: fx };
    for (xe, fe) in [(lo.min(hi), f_lo), (lo.max(hi), f_hi)] {
        if fe < best.value {
            best = Extremum { x: xe, value: fe };
        }
    }
    best
}

/// Maximum of `f` on `[lo, hi]`: [`brent_min`] of −f.
pub fn brent_max(mut f: impl FnMut(f64) -> f64, lo: f64, hi: f64, tol: Tolerance) -> Extremum {
    let m = brent_min(|x| -f(x), lo, hi, tol);
    Extremum {
        x: m.x,
        value: -m.value,
    }
}

/// [`brent_min`] of a fallible `f`: the first error is returned (and `f` is
/// not called again after it).
pub fn try_brent_min<E>(f: impl FnMut(f64) -> Result<f64, E>, lo: f64, hi: f64, tol: Tolerance) -> Result<Extremum, E> {
    let mut failure = None;
    let m = brent_min(first_error(f, &mut failure), lo, hi, tol);
    failure.map_or(Ok(m), Err)
}

/// [`brent_max`] of a fallible `f`: the first error is returned.
pub fn try_brent_max<E>(f: impl FnMut(f64) -> Result<f64, E>, lo: f64, hi: f64, tol: Tolerance) -> Result<Extremum, E> {
    let mut failure = None;
    let m = brent_max(first_error(f, &mut failure), lo, hi, tol);
    failure.map_or(Ok(m), Err)
}

/// `f` made infallible for a method that only compares values: the first
/// error is kept in `failure` and every value from then on is NaN, without
/// calling `f` again. The caller returns `failure` when it is set.
pub(crate) fn first_error<'a, E>(
    mut f: impl FnMut(f64) -> Result<f64, E> + 'a,
    failure: &'a mut Option<E>,
) -> impl FnMut(f64) -> f64 + 'a {
    move |x| {
        if failure.is_some() {
            return f64::NAN;
        }
        match f(x) {
            Ok(v) => v,
            Err(e) => {
                *failure = Some(e);
                f64::NAN
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_a_smooth_minimum_and_a_kinked_maximum() {
        let m = brent_min(|x| (x - 0.3).powi(2) + 1.0, 0.0, 1.0, Tolerance::absolute(1e-10));
        assert!((m.x - 0.3).abs() < 1e-8 && (m.value - 1.0).abs() < 1e-15);
        let k = brent_max(
            |x| 2.0 - (x - 0.71).abs() * if x < 0.71 { 3.0 } else { 0.5 },
            0.0,
            1.0,
            Tolerance {
                max_iter: 300,
                ..Tolerance::absolute(1e-12)
            },
        );
        assert!((k.x - 0.71).abs() < 1e-10, "{k:?}");
    }

    #[test]
    fn the_first_error_of_a_fallible_function_is_returned_and_stops_it() {
        let mut calls = 0;
        let r = try_brent_min(
            |x| {
                calls += 1;
                if x > 0.5 {
                    Err(calls)
                } else {
                    Ok(x * x)
                }
            },
            0.0,
            1.0,
            Tolerance::absolute(1e-10),
        );
        // The ends are evaluated first: f(1) fails at the second call.
        assert_eq!(r, Err(2));
        assert_eq!(calls, 2, "no call after the error");
        let ok: Result<Extremum, ()> =
            try_brent_max(|x| Ok(1.0 - (x - 0.25).powi(2)), 0.0, 1.0, Tolerance::absolute(1e-10));
        assert!((ok.unwrap().x - 0.25).abs() < 1e-8);
    }

    #[test]
    fn a_minimum_at_the_end_of_the_bracket_is_found() {
        let m = brent_min(|x| x, 0.0, 1.0, Tolerance::absolute(1e-10));
        assert_eq!(m.x, 0.0);
    }
}
