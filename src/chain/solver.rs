//! Places each handle at its chord distance behind the one ahead.
//!
//! Given handle i at parameter q_i (point P_i) and the board's spacing L,
//! handle i+1 is the first point behind, P(q) with q < q_i, at which the
//! chord d(σ) = |P(s_i − σ) − P_i| reaches L, σ being the arc length back
//! from handle i. Since a chord is never longer than its arc, d(σ) < L for
//! σ < L, so the root has σ ≥ L.
//!
//! Method: Newton's method on F(q) = |P(q) − P_i|² − L², started from the
//! previous instant's offset q_{i+1} − q_i (cold: from the offset of the
//! board ahead, scaled to this spacing; for the first board, from s_i − L),
//! then
//! *certified*: with |d''| ≤ 1/d + κ_max (κ_max a curvature bound over the
//! chord's arc), d' > 0 on all of [L, σ*] when
//! (σ* − L)·(1/(2L − σ*) + κ_max) ≤ d'(σ*), so d rises monotonically to L
//! and σ* is the first root. If Newton fails or the certificate does not
//! hold (near a spiral's centre, where a chord can span most of a turn),
//! a marching search takes over that moves back only by steps shown not to
//! skip a root, then brackets the root and solves it by safeguarded Newton.
//!
//! The last Newton step is a few 1e-9 of the parameter, so on an analytic
//! stretch of path ([`Path::analytic_on`]) the root's point and derivatives
//! come from the Taylor series about the last iterate, to round-off, which
//! spares one path sample (a sine and a cosine on a spiral) per handle.

use super::ChainState;
use crate::numeric::{newton_bracketed, Tolerance};
use crate::path::{Path, PathSample};
use crate::units::Meter;

/// Why the chain could not be placed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ChainError {
    /// The path ends before the handle's chord distance is reached.
    #[error(
        "handle {handle} cannot trail behind handle {ahead}: the path has only {available:.6} m of arc behind it, \
         and no point there is {spacing} m away"
    )]
    PathTooShort {
        /// Handle that could not be placed.
        handle: usize,
        /// The handle ahead of it.
        ahead: usize,
        /// Board spacing sought (m).
        spacing: Meter,
        /// Arc length available behind the handle ahead (m).
        available: Meter,
    },
    /// The search did not converge (a tangential chord, or a non-finite value).
    #[error("handle {handle}: no chord of {spacing} m found behind handle {ahead} (search did not converge)")]
    NoRoot {
        /// Handle that could not be placed.
        handle: usize,
        /// The handle ahead of it.
        ahead: usize,
        /// Board spacing sought (m).
        spacing: Meter,
    },
}

/// Solves the positions (not yet the speeds) of all handles with handle 0 at
/// native parameter `head_q`, `spacings[k]` being the spacing of board k.
/// `warm` is the state at a nearby instant, used only as a starting guess.
/// `tol` bounds the error of each handle's parameter.
pub fn solve_chain(
    path: &dyn Path,
    spacings: &[Meter],
    head_q: f64,
    warm: Option<&ChainState>,
    tol: Tolerance,
    out: &mut ChainState,
) -> Result<(), ChainError> {
    let n = spacings.len() + 1;
    out.q.resize(n, 0.0);
    out.s.resize(n, 0.0);
    out.position.resize(n, Default::default());
    out.tangent.resize(n, Default::default());
    out.speed.resize(n, 0.0);
    let head = path.sample(head_q);
    out.q[0] = head_q;
    out.s[0] = path.s_of_q(head_q);
    out.position[0] = head.point;
    out.tangent[0] = head.tangent();
    let warm = warm.filter(|w| w.len() == n);
    for (i, &spacing) in spacings.iter().enumerate() {
        let guess = match warm {
            Some(w) => out.q[i] + (w.q[i + 1] - w.q[i]),
            // Cold: the offset of the board ahead, scaled to this spacing
            // (the path bends little from one board to the next), which
            // spares the arc-length inverse.
            None if i > 0 => out.q[i] + (out.q[i] - out.q[i - 1]) * spacing / spacings[i - 1],
            None => path.q_of_s(out.s[i] - spacing),
        };
        let root = place_one(path, out, i, spacing, Some(guess), tol)?;
        out.q[i + 1] = root.q;
        out.s[i + 1] = root.s;
        out.position[i + 1] = root.sample.point;
        out.tangent[i + 1] = root.sample.tangent();
    }
    Ok(())
}

/// A placed handle: its parameter, arc length and path sample.
struct Placed {
    q: f64,
    s: Meter,
    sample: PathSample,
}

/// Largest Newton step Δ, relative to the path's bending (|Δ|·|P''| ≤ this
/// × |P'|), across which the root's sample is expanded in a Taylor series
/// from the last iterate's instead of evaluated: the point's error is then
/// of order |P'''|·Δ³ and the tangent's of order |P'''|·Δ², below round-off
/// (the steps accepted near the root are 1e-8 and less).
const TAYLOR_STEP: f64 = 1e-8;

impl Placed {
    fn at(path: &dyn Path, q: f64) -> Self {
        Self {
            q,
            s: path.s_of_q(q),
            sample: path.sample(q),
        }
    }

    /// The placed handle at `q` = the sample's parameter + `delta`, from
    /// the second-order expansion of `from` (the path must be analytic
    /// between them).
    fn taylor(path: &dyn Path, q: f64, from: &PathSample, delta: f64) -> Self {
        Self {
            q,
            s: path.s_of_q(q),
            sample: PathSample {
                point: from.point + from.dp * delta + from.ddp * (0.5 * delta * delta),
                dp: from.dp + from.ddp * delta,
                ddp: from.ddp,
            },
        }
    }
}

/// Places handle i+1 behind handle i.
///
/// Newton's stopping rule: near a simple root the error after a step Δ is
/// about C·Δ², C = F''/(2F'); the iterate is accepted once C·Δ² is below a
/// tenth of the tolerance (or Δ itself is below it), which saves the
/// confirming evaluation a plain |Δ| ≤ tol rule spends.
fn place_one(
    path: &dyn Path,
    st: &ChainState,
    i: usize,
    spacing: Meter,
    guess: Option<f64>,
    tol: Tolerance,
) -> Result<Placed, ChainError> {
    let (q_min, _) = path.q_range();
    let qi = st.q[i];
    let si = st.s[i];
    let pi = st.position[i];
    let l2 = spacing * spacing;
    // Fast path: Newton from the warm guess, then the certificate.
    if let Some(mut q) = guess.filter(|g| g.is_finite() && *g < qi && *g >= q_min) {
        for _ in 0..12 {
            let smp = path.sample(q);
            let r = smp.point - pi;
            let f = r.norm_squared() - l2;
            let df = 2.0 * r.dot(&smp.dp);
            if df == 0.0 || !f.is_finite() {
                break;
            }
            let step = f / df;
            let next = q - step;
            if !(next < qi && next >= q_min) {
                break;
            }
            let ddf = 2.0 * (smp.dp.norm_squared() + r.dot(&smp.ddp));
            let c = (0.5 * ddf / df).abs();
            if step.abs() <= tol.width(q) || c * step * step <= 0.1 * tol.width(next) {
                let root = if step.abs() * smp.ddp.norm() <= TAYLOR_STEP * smp.dp.norm() && path.analytic_on(next, q) {
                    Placed::taylor(path, next, &smp, -step)
                } else {
                    Placed::at(path, next)
                };
                if certified_first(path, qi, si, spacing, &root, pi) {
                    return Ok(root);
                }
                break;
            }
            q = next;
        }
    }
    march(path, st, i, spacing, tol).map(|q| Placed::at(path, q))
}

/// Whether the root `root` is certainly the first one behind handle i.
fn certified_first(
    path: &dyn Path,
    qi: f64,
    si: Meter,
    spacing: Meter,
    root: &Placed,
    pi: nalgebra::Point2<f64>,
) -> bool {
    let sigma = si - root.s;
    if sigma < spacing * (1.0 - 1e-12) {
        return false;
    }
    let excess = (sigma - spacing).max(0.0);
    let d_lo = 2.0 * spacing - sigma;
    if d_lo <= 0.0 {
        return false;
    }
    let smp = &root.sample;
    let u = (smp.point - pi) / spacing;
    // d'(σ) = u·(−T): moving back along the path lengthens the chord.
    let d_prime = -u.dot(&smp.dp) / smp.dp.norm();
    let kappa = path.curvature_bound(root.q, qi);
    excess * (1.0 / d_lo + kappa) <= d_prime
}

/// The careful search: march back from σ = L by steps that cannot skip a
/// root, bracket the first root and solve it.
fn march(path: &dyn Path, st: &ChainState, i: usize, spacing: Meter, tol: Tolerance) -> Result<f64, ChainError> {
    let (s_min, _) = path.s_range();
    let qi = st.q[i];
    let si = st.s[i];
    let pi = st.position[i];
    let too_short = || ChainError::PathTooShort {
        handle: i + 1,
        ahead: i,
        spacing,
        available: si - s_min,
    };
    // Chord length and its slope in σ at arc distance σ behind handle i.
    let chord = |sigma: Meter| {
        let q = path.q_of_s(si - sigma);
        let smp = path.sample(q);
        let r = smp.point - pi;
        let d = r.norm();
        let d_prime = if d > 0.0 { -r.dot(&smp.tangent()) / d } else { 1.0 };
        (q, d, d_prime)
    };
    let mut sigma = spacing;
    if si - sigma < s_min {
        return Err(too_short());
    }
    let (mut q, mut d, mut dp) = chord(sigma);
    for _ in 0..100_000 {
        let deficit = spacing - d;
        if deficit <= 0.0 {
            return Ok(q);
        }
        // Largest step with a proof of no root: |d'| ≤ 1 gives `deficit`;
        // with d' > 0 and |d''| ≤ M = 1/d + κ, d stays below
        // d + d'·h + M·h²/2 along the way.
        let mut step = deficit;
        let q_far = path.q_of_s((si - sigma - 2.0 * spacing).max(s_min));
        let m = 1.0 / d.max(1e-12) + path.curvature_bound(q_far, q);
        if dp > 0.0 {
            let h = (-dp + (dp * dp + 2.0 * m * deficit).sqrt()) / m;
            step = step.max(h.min(dp / m));
        }
        // Try a Newton step; accept a bracket if the chord passes L there
        // and d' stays positive over the step.
        if dp > 0.0 {
            let h_newton = deficit / dp;
            if 1.5 * h_newton + tol.abs <= dp / m && si - sigma - 1.5 * h_newton - tol.abs >= s_min {
                let far = sigma + 1.5 * h_newton + tol.abs;
                let (q_far_b, d_far, _) = chord(far);
                if d_far >= spacing {
                    let l2 = spacing * spacing;
                    let f = |qq: f64| {
                        let smp = path.sample(qq);
                        let r = smp.point - pi;
                        (r.norm_squared() - l2, 2.0 * r.dot(&smp.dp))
                    };
                    let root = newton_bracketed(f, q_far_b, q, q_far_b.max(q - (q - q_far_b) / 1.5), tol);
                    return root.map_err(|_| ChainError::NoRoot {
                        handle: i + 1,
                        ahead: i,
                        spacing,
                    });
                }
            }
        }
        sigma += step;
        if si - sigma < s_min {
            return Err(too_short());
        }
        (q, d, dp) = chord(sigma);
        if !d.is_finite() || q >= qi {
            break;
        }
    }
    Err(ChainError::NoRoot {
        handle: i + 1,
        ahead: i,
        spacing,
    })
}
