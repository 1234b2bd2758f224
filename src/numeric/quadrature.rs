//! Adaptive Gauss–Kronrod quadrature (7-point Gauss embedded in the
//! 15-point Kronrod rule), for integrands that are smooth on the interval
//! given (break the interval at every kink first: the rule's error estimate
//! assumes smoothness, and bisection only slowly recovers from a kink).
//!
//! Method: R. Piessens et al., *QUADPACK*, 1983, routine QK15 with the
//! bisection strategy of QAG. Guarantee: the estimated error (|K15 − G7|
//! summed over the final subintervals) is at most `abs_tol`, or
//! [`Quadrature::converged`] is `false` after `max_intervals` intervals.

/// Result of [`try_gauss_kronrod`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quadrature {
    /// The integral.
    pub value: f64,
    /// Estimated absolute error (|K15 − G7| summed over the subintervals).
    pub error: f64,
    /// Integrand evaluations.
    pub evaluations: usize,
    /// Whether the estimate met the tolerance within the interval cap.
    pub converged: bool,
}

/// Kronrod abscissae on [−1, 1] (non-negative half, descending), QUADPACK's.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights for [`XGK`].
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights of the 7-point rule, at `XGK[1]`, `XGK[3]`, `XGK[5]`, `XGK[7]`.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One K15 / G7 pair on `[a, b]`: (K15 value, |K15 − G7|).
fn qk15<E>(f: &mut impl FnMut(f64) -> Result<f64, E>, a: f64, b: f64) -> Result<(f64, f64), E> {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let fc = f(c)?;
    let mut k = WGK[7] * fc;
    let mut g = WG[3] * fc;
    for j in 0..7 {
        let x = h * XGK[j];
        let pair = f(c - x)? + f(c + x)?;
        k += WGK[j] * pair;
        if j % 2 == 1 {
            g += WG[j / 2] * pair;
        }
    }
    Ok((k * h, ((k - g) * h).abs()))
}

/// ∫ₐᵇ f by adaptive bisection of the interval with the largest error
/// estimate, until the summed estimate is at most `abs_tol` (in the
/// integral's unit) or `max_intervals` intervals are held. `f` may fail (a
/// model that cannot place the dragon): the first error is returned.
pub fn try_gauss_kronrod<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    abs_tol: f64,
    max_intervals: usize,
) -> Result<Quadrature, E> {
    if a == b {
        return Ok(Quadrature {
            value: 0.0,
            error: 0.0,
            evaluations: 0,
            converged: true,
        });
    }
    let (v, e) = qk15(&mut f, a, b)?;
    let mut parts = vec![(a, b, v, e)];
    let mut evaluations = 15;
    loop {
        let error: f64 = parts.iter().map(|p| p.3).sum();
        if error <= abs_tol || parts.len() >= max_intervals.max(1) {
            return Ok(Quadrature {
                value: parts.iter().map(|p| p.2).sum(),
                error,
                evaluations,
                converged: error <= abs_tol,
            });
        }
        let worst = (0..parts.len())
            .max_by(|&i, &j| parts[i].3.total_cmp(&parts[j].3))
            .expect("at least one interval");
        let (lo, hi, _, _) = parts.swap_remove(worst);
        let mid = 0.5 * (lo + hi);
        let (v1, e1) = qk15(&mut f, lo, mid)?;
        let (v2, e2) = qk15(&mut f, mid, hi)?;
        evaluations += 30;
        parts.push((lo, mid, v1, e1));
        parts.push((mid, hi, v2, e2));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::convert::Infallible;

    fn ok(f: impl Fn(f64) -> f64) -> impl FnMut(f64) -> Result<f64, Infallible> {
        move |x| Ok(f(x))
    }

    #[test]
    fn a_polynomial_of_degree_22_is_integrated_exactly_by_one_rule() {
        // K15 is exact for degree ≤ 22; take 22.
        let q = try_gauss_kronrod(ok(|x: f64| 23.0 * x.powi(22)), 0.0, 1.0, 1e-12, 1).unwrap();
        assert!((q.value - 1.0).abs() < 1e-14, "{q:?}");
        assert_eq!(q.evaluations, 15);
    }

    #[test]
    fn a_smooth_integrand_meets_its_tolerance_against_the_closed_form() {
        let q = try_gauss_kronrod(ok(|x: f64| 1.0 / (1.0 + 25.0 * x * x)), -1.0, 1.0, 1e-12, 100).unwrap();
        let exact = 2.0 * 5.0_f64.atan() / 5.0;
        assert!(q.converged);
        assert!((q.value - exact).abs() < 1e-12, "{} vs {exact}", q.value);
    }

    #[test]
    fn a_kinked_integrand_converges_by_bisection() {
        let q = try_gauss_kronrod(ok(|x: f64| (x - 0.3).abs()), 0.0, 1.0, 1e-10, 200).unwrap();
        let exact = 0.5 * (0.3f64.powi(2) + 0.7f64.powi(2));
        assert!(q.converged);
        assert!((q.value - exact).abs() < 1e-10);
    }

    #[test]
    fn the_first_error_of_the_integrand_is_returned() {
        let r = try_gauss_kronrod(|x| if x > 0.5 { Err("off") } else { Ok(x) }, 0.0, 1.0, 1e-9, 10);
        assert_eq!(r, Err("off"));
    }
}
