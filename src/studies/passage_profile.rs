//! The time-optimal speed along a path under a velocity limit curve
//! v_lim(s) and an acceleration limit a (m/s²), for any curve: the
//! forward–backward integration of time-optimal path parameterisation
//! (J. Bobrow, S. Dubowsky, J. Gibson, 1985; Q.-C. Pham, *TOPP-RA*, 2018),
//! here for a point that may accelerate and brake at `a`.
//!
//! With u = v² (m²/s²) the acceleration limit is |du/ds| ≤ 2a. The forward
//! pass is the largest u with u′ ≤ 2a under u_lim:
//! u_f(s) = 2a·s + min_{σ ≤ s} g(σ), g(σ) = u_lim(σ) − 2a·σ,
//! and the backward pass the largest with u′ ≥ −2a:
//! u_b(s) = −2a·s + min_{σ ≥ s} h(σ), h(σ) = u_lim(σ) + 2a·σ
//! (the backward pass is the forward pass of the mirrored curve). The
//! profile is u = min(u_f, u_b). Each pass follows the curve while g is
//! falling and leaves it at a local minimum σ* of g, found by Brent's
//! minimisation (a kink of v_lim at a piece boundary is found as an end of
//! the bracket), on the ramp u = g(σ*) + 2a·s, which meets the curve again
//! where g(s) = g(σ*) (Brent's root). Where a forward and a backward ramp
//! meet, the switch is at s = (h* − g*) / (4a), in closed form.
//!
//! The time is ∫ ds / v: on a ramp in closed form, (√u₁ − √u₀)/a; on the
//! curve by adaptive Gauss–Kronrod quadrature between consecutive samples
//! of one smooth piece.
//!
//! Precondition: v_lim is positive and analytic on each [`LimitPiece`] (the
//! caller breaks the curve at its kinks), and its samples are dense enough
//! that between two of them g has at most one local minimum and crosses a
//! level at most once.

use super::StudyError;
use crate::numeric::{try_brent, try_brent_min, try_gauss_kronrod, Tolerance};
use crate::units::{Meter, MeterPerSecond, Second};

/// A stretch `[s0, s1]` (m) of the limit curve on which it is analytic,
/// with samples of it, ends included, in increasing s.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitPiece {
    /// Samples (s (m), v_lim (m/s)), the first at the piece's start and the
    /// last at its end.
    pub samples: Vec<(Meter, MeterPerSecond)>,
}

impl LimitPiece {
    /// A known curve `v` (m/s) cut at `knots` (m, increasing) into pieces,
    /// each sampled evenly at most `step` (m) apart.
    pub fn pieces(v: impl Fn(Meter) -> MeterPerSecond, knots: &[Meter], step: Meter) -> Vec<Self> {
        knots
            .windows(2)
            .map(|w| {
                let n = ((w[1] - w[0]) / step).ceil().max(1.0) as usize;
                Self {
                    samples: (0..=n)
                        .map(|k| {
                            let s = w[0] + (w[1] - w[0]) * k as f64 / n as f64;
                            (s, v(s))
                        })
                        .collect(),
                }
            })
            .collect()
    }

    /// Start (m).
    pub fn s0(&self) -> Meter {
        self.samples[0].0
    }
    /// End (m).
    pub fn s1(&self) -> Meter {
        self.samples[self.samples.len() - 1].0
    }
}

/// What sets the speed on a segment of the profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SegmentKind {
    /// The limit curve itself: v = v_lim(s).
    Curve,
    /// Accelerating at the limit: v² = c + 2a·s (c in m²/s²).
    Accelerate {
        /// v² − 2a·s (m²/s²).
        c: f64,
    },
    /// Braking at the limit: v² = c − 2a·s (c in m²/s²).
    Brake {
        /// v² + 2a·s (m²/s²).
        c: f64,
    },
}

/// One segment `[s0, s1]` (m) of the profile and its time (s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Start (m).
    pub s0: Meter,
    /// End (m).
    pub s1: Meter,
    /// What sets the speed.
    pub kind: SegmentKind,
}

/// Settings of [`time_optimal_profile`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileOptions {
    /// The acceleration (and braking) limit (m/s²), or none (default: `None`:
    /// the profile is the limit curve).
    pub accel_limit: Option<f64>,
    /// Speed at the start (m/s), or the curve's (default: `None`).
    pub start_speed: Option<MeterPerSecond>,
    /// Speed at the end (m/s), or the curve's (default: `None`).
    pub end_speed: Option<MeterPerSecond>,
    /// The passes see each interval between two samples cut into this many
    /// (evaluating the curve there): they find where a ramp leaves the
    /// curve from the samples, so a narrow dip needs them dense (default:
    /// `1`).
    pub pass_refine: usize,
    /// Accuracy of every switching point (m) (default: `1e-12`).
    pub s_tol: Meter,
    /// Accuracy of the quadrature of each interval between two samples (s)
    /// (default: `1e-11`).
    pub time_tol: Second,
}

impl Default for ProfileOptions {
    fn default() -> Self {
        Self {
            accel_limit: None,
            start_speed: None,
            end_speed: None,
            pass_refine: 1,
            s_tol: 1e-12,
            time_tol: 1e-11,
        }
    }
}

/// A point of the profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedPoint {
    /// Arc length (m).
    pub s: Meter,
    /// Time since the start (s).
    pub t: Second,
    /// Speed (m/s).
    pub v: MeterPerSecond,
    /// The limit curve there (m/s).
    pub v_lim: MeterPerSecond,
    /// What sets the speed from here to the next point.
    pub kind: SegmentKind,
}

/// The time-optimal profile.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedProfile {
    /// Its segments, in order, covering the pieces.
    pub segments: Vec<Segment>,
    /// Every sample of the pieces and every segment end, with the time.
    pub points: Vec<SpeedPoint>,
    /// The passage time (s).
    pub time: Second,
    /// The quadrature's estimated error, summed (s).
    pub time_error: Second,
    /// Evaluations of the limit curve (besides the samples).
    pub evaluations: usize,
}

/// The profile of the module docs over `pieces` (contiguous, in order) with
/// the limit curve `v` (m/s, analytic on each piece; called only inside
/// them).
pub fn time_optimal_profile(
    pieces: &[LimitPiece],
    mut v: impl FnMut(Meter) -> Result<MeterPerSecond, StudyError>,
    opts: &ProfileOptions,
) -> Result<SpeedProfile, StudyError> {
    let mut evaluations = 0;
    let segments = match opts.accel_limit {
        None => vec![Segment {
            s0: pieces[0].s0(),
            s1: pieces[pieces.len() - 1].s1(),
            kind: SegmentKind::Curve,
        }],
        Some(a) => {
            let mut count = |s: Meter| {
                evaluations += 1;
                v(s)
            };
            let dense = densify(pieces, opts.pass_refine.max(1), &mut count)?;
            let forward = forward_pass(&dense, &mut count, a, opts.start_speed, opts)?;
            let mirrored: Vec<LimitPiece> = dense
                .iter()
                .rev()
                .map(|p| LimitPiece {
                    samples: p.samples.iter().rev().map(|&(s, v)| (-s, v)).collect(),
                })
                .collect();
            let backward: Vec<Segment> = forward_pass(&mirrored, &mut |s| count(-s), a, opts.end_speed, opts)?
                .into_iter()
                .rev()
                .map(|sg| Segment {
                    s0: -sg.s1,
                    s1: -sg.s0,
                    kind: match sg.kind {
                        SegmentKind::Accelerate { c } => SegmentKind::Brake { c },
                        k => k,
                    },
                })
                .collect();
            combine(&forward, &backward, a)
        }
    };
    let (points, time_error) = timed_points(
        pieces,
        &segments,
        &mut v,
        opts.accel_limit.unwrap_or(0.0),
        opts,
        &mut evaluations,
    )?;
    Ok(SpeedProfile {
        time: points.last().map_or(0.0, |p| p.t),
        segments,
        points,
        time_error,
        evaluations,
    })
}

/// The forward pass of the module docs: segments on the curve and ramps
/// (`Accelerate`) from `pieces[0]`'s start to the last piece's end, starting
/// at `start_speed` (m/s) if given and below the curve.
fn forward_pass(
    pieces: &[LimitPiece],
    v: &mut impl FnMut(Meter) -> Result<MeterPerSecond, StudyError>,
    a: f64,
    start_speed: Option<MeterPerSecond>,
    opts: &ProfileOptions,
) -> Result<Vec<Segment>, StudyError> {
    let g_of = |s: Meter, vs: MeterPerSecond| vs * vs - 2.0 * a * s;
    let tol = Tolerance {
        max_iter: 400,
        ..Tolerance::absolute(opts.s_tol)
    };
    let from = pieces[0].s0();
    let mut segments = Vec::new();
    let mut start = from;
    // The ramp's level g* while on a ramp.
    let mut ramp: Option<f64> = None;
    if let Some(vs) = start_speed {
        let v0 = pieces[0].samples[0].1;
        if vs < v0 {
            ramp = Some(g_of(from, vs));
        }
    }
    for piece in pieces {
        let smp = &piece.samples;
        let g: Vec<f64> = smp.iter().map(|&(s, vs)| g_of(s, vs)).collect();
        // Position `cur` and the start of the bracket for a minimum.
        let mut cur = smp[0].0;
        let mut g_cur = g[0];
        let mut lo = cur;
        let mut k = 0;
        while k + 1 < smp.len() {
            let (s_next, g_next) = (smp[k + 1].0, g[k + 1]);
            match ramp {
                None if g_next < g_cur => {
                    lo = cur;
                    cur = s_next;
                    g_cur = g_next;
                    k += 1;
                }
                None => {
                    // g rises by s_next: it has a minimum in [lo, s_next].
                    let mut m = try_brent_min(|s| v(s).map(|vs| g_of(s, vs)), lo, s_next, tol)?;
                    if g_cur < m.value {
                        m = crate::numeric::Extremum { x: cur, value: g_cur };
                    }
                    if m.x > start {
                        segments.push(Segment {
                            s0: start,
                            s1: m.x,
                            kind: SegmentKind::Curve,
                        });
                    }
                    start = m.x;
                    ramp = Some(m.value);
                    cur = m.x;
                    while k > 0 && smp[k].0 > cur {
                        k -= 1;
                    }
                    while k + 1 < smp.len() && smp[k + 1].0 <= cur {
                        k += 1;
                    }
                }
                Some(level) if g_next < level => {
                    // The ramp meets the curve again in [cur, s_next].
                    let root = try_brent(|s| v(s).map(|vs| g_of(s, vs) - level), cur, s_next, tol)?.map_err(|_| {
                        StudyError::NoBracket {
                            what: "where an acceleration ramp meets the speed limit curve",
                            lo: cur,
                            hi: s_next,
                        }
                    })?;
                    segments.push(Segment {
                        s0: start,
                        s1: root,
                        kind: SegmentKind::Accelerate { c: level },
                    });
                    start = root;
                    ramp = None;
                    lo = root;
                    cur = root;
                    g_cur = level;
                }
                Some(_) => {
                    cur = s_next;
                    k += 1;
                }
            }
        }
    }
    let end = pieces[pieces.len() - 1].s1();
    if end > start || segments.is_empty() {
        segments.push(Segment {
            s0: start,
            s1: end,
            kind: ramp.map_or(SegmentKind::Curve, |c| SegmentKind::Accelerate { c }),
        });
    }
    Ok(segments)
}

/// `pieces` with every interval between two samples cut into `parts`,
/// the new samples evaluated by `v` (m/s).
fn densify(
    pieces: &[LimitPiece],
    parts: usize,
    v: &mut impl FnMut(Meter) -> Result<MeterPerSecond, StudyError>,
) -> Result<Vec<LimitPiece>, StudyError> {
    pieces
        .iter()
        .map(|p| {
            let mut samples = Vec::with_capacity(p.samples.len());
            for w in p.samples.windows(2) {
                samples.push(w[0]);
                for j in 1..parts {
                    let s = w[0].0 + (w[1].0 - w[0].0) * j as f64 / parts as f64;
                    samples.push((s, v(s)?));
                }
            }
            samples.push(p.samples[p.samples.len() - 1]);
            Ok(LimitPiece { samples })
        })
        .collect()
}

/// v² (m²/s²) of a segment kind at `s` for the acceleration limit `a`
/// (`None` on the curve).
fn ramp_u(kind: SegmentKind, a: f64, s: Meter) -> Option<f64> {
    match kind {
        SegmentKind::Curve => None,
        SegmentKind::Accelerate { c } => Some((c + 2.0 * a * s).max(0.0)),
        SegmentKind::Brake { c } => Some((c - 2.0 * a * s).max(0.0)),
    }
}

/// min(u_f, u_b) of two passes over the same span, as segments (see the
/// module docs): a ramp is below the curve wherever it holds, and a forward
/// ramp meets a backward one at (c_b − c_f)/(4a).
fn combine(forward: &[Segment], backward: &[Segment], a: f64) -> Vec<Segment> {
    let mut cuts: Vec<Meter> = forward.iter().chain(backward).flat_map(|sg| [sg.s0, sg.s1]).collect();
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let kind_at = |segs: &[Segment], s: Meter| {
        segs.iter()
            .find(|sg| sg.s0 <= s && s <= sg.s1)
            .map_or(SegmentKind::Curve, |sg| sg.kind)
    };
    let mut out: Vec<Segment> = Vec::new();
    let mut push = |s0: Meter, s1: Meter, kind: SegmentKind| {
        if s1 <= s0 {
            return;
        }
        match out.last_mut() {
            Some(last) if last.kind == kind && last.s1 == s0 => last.s1 = s1,
            _ => out.push(Segment { s0, s1, kind }),
        }
    };
    for w in cuts.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let mid = 0.5 * (x0 + x1);
        match (kind_at(forward, mid), kind_at(backward, mid)) {
            (SegmentKind::Curve, b) => push(x0, x1, b),
            (f, SegmentKind::Curve) => push(x0, x1, f),
            (f @ SegmentKind::Accelerate { c: cf }, b @ SegmentKind::Brake { c: cb }) => {
                let sx = (cb - cf) / (4.0 * a);
                if sx <= x0 {
                    push(x0, x1, b);
                } else if sx >= x1 {
                    push(x0, x1, f);
                } else {
                    push(x0, sx, f);
                    push(sx, x1, b);
                }
            }
            (f, _) => push(x0, x1, f),
        }
    }
    out
}

/// Every sample of `pieces` and every segment end, with the time from the
/// start, and the quadrature's summed error estimate (s).
fn timed_points(
    pieces: &[LimitPiece],
    segments: &[Segment],
    v: &mut impl FnMut(Meter) -> Result<MeterPerSecond, StudyError>,
    a: f64,
    opts: &ProfileOptions,
    evaluations: &mut usize,
) -> Result<(Vec<SpeedPoint>, Second), StudyError> {
    // (s, v_lim, piece index) of every sample and segment end.
    let mut marks: Vec<(Meter, Option<MeterPerSecond>, usize)> = Vec::new();
    for (j, p) in pieces.iter().enumerate() {
        marks.extend(p.samples.iter().map(|&(s, vs)| (s, Some(vs), j)));
    }
    for sg in segments {
        for s in [sg.s0, sg.s1] {
            let j = pieces
                .iter()
                .position(|p| p.s0() <= s && s <= p.s1())
                .unwrap_or(pieces.len() - 1);
            marks.push((s, None, j));
        }
    }
    marks.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.2.cmp(&y.2)));
    marks.dedup_by(|later, earlier| {
        if later.0 == earlier.0 {
            earlier.1 = earlier.1.or(later.1);
            true
        } else {
            false
        }
    });
    let kind_at = |s: Meter| {
        segments
            .iter()
            .find(|sg| sg.s0 <= s && s < sg.s1)
            .or(segments.last())
            .map_or(SegmentKind::Curve, |sg| sg.kind)
    };
    let mut points = Vec::with_capacity(marks.len());
    let mut t = 0.0;
    let mut error = 0.0;
    for (n, &(s, v_lim, _)) in marks.iter().enumerate() {
        let v_lim = match v_lim {
            Some(x) => x,
            None => {
                *evaluations += 1;
                v(s)?
            }
        };
        let kind = kind_at(s);
        if n > 0 {
            let s_prev = marks[n - 1].0;
            let prev_kind = points.last().map_or(SegmentKind::Curve, |p: &SpeedPoint| p.kind);
            let dt = match (prev_kind, ramp_u(prev_kind, a, s_prev), ramp_u(prev_kind, a, s)) {
                (SegmentKind::Accelerate { .. }, Some(u0), Some(u1)) => (u1.sqrt() - u0.sqrt()) / a,
                (SegmentKind::Brake { .. }, Some(u0), Some(u1)) => (u0.sqrt() - u1.sqrt()) / a,
                _ => {
                    // On the curve: s_prev and s lie in one piece (every
                    // piece end is a sample).
                    let q = try_gauss_kronrod(|x| v(x).map(|vs| 1.0 / vs), s_prev, s, opts.time_tol, 64)?;
                    *evaluations += q.evaluations;
                    error += q.error;
                    q.value
                }
            };
            t += dt;
        }
        let speed = ramp_u(kind, a, s).map_or(v_lim, f64::sqrt).min(v_lim);
        points.push(SpeedPoint {
            s,
            t,
            v: speed,
            v_lim,
            kind,
        });
    }
    Ok((points, error))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn without_an_acceleration_limit_the_time_is_the_integral_of_the_curve() {
        let v = |s: f64| 1.0 + 0.5 * (s * 0.3).sin().powi(2);
        let p = LimitPiece::pieces(v, &[0.0, 10.0], 0.5);
        let r = time_optimal_profile(&p, |s| Ok(v(s)), &ProfileOptions::default()).unwrap();
        // ∫ ds / (1 + sin²(0.3 s)/2): closed form via tan substitution is
        // awkward; compare against a fine composite Simpson rule instead.
        let n = 200_000;
        let h = 10.0 / n as f64;
        let simpson: f64 = (0..=n)
            .map(|k| {
                let w = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w / v(k as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0;
        assert!((r.time - simpson).abs() < 1e-10, "{} vs {simpson}", r.time);
    }

    #[test]
    fn a_constant_curve_with_a_standing_start_accelerates_in_closed_form() {
        // v_lim = 2 m/s, a = 0.5 m/s², start from 0.1 m/s: the ramp reaches
        // 2 m/s after (4 − 0.01)/(2·0.5) = 3.99 m.
        let p = LimitPiece::pieces(|_| 2.0, &[0.0, 10.0], 0.5);
        let opts = ProfileOptions {
            accel_limit: Some(0.5),
            start_speed: Some(0.1),
            ..ProfileOptions::default()
        };
        let r = time_optimal_profile(&p, |_| Ok(2.0), &opts).unwrap();
        let exact = (2.0 - 0.1) / 0.5 + (10.0 - 3.99) / 2.0;
        assert!((r.segments[0].s1 - 3.99).abs() < 1e-9, "{:?}", r.segments);
        assert!((r.time - exact).abs() < 1e-9, "{} vs {exact}", r.time);
    }
}
