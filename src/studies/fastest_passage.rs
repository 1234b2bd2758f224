//! The fastest passage: the time-optimal head speed profile from arc
//! length `from` to `to` on any path that keeps every handle at or under a
//! speed limit, with optional limits on the head's own speed and
//! acceleration.
//!
//! Every handle speed is r_i(s) times the head's, where r_i depends only on
//! the head's arc length s (the projection rule is linear in the speeds),
//! so the fastest admissible head speed at s is the velocity limit curve
//! v_lim(s) = min(limit / max_i r_i(s), head speed limit) (handle 0 is the
//! head, r_0 = 1), found and cut at its kinks by `passage_limit.rs`.
//! Without an acceleration limit the profile is v_lim; with one it is the
//! forward–backward profile of [`super::passage_profile`]. The passage
//! time T = ∫ ds / v is integrated piece by piece between the kinks.
//!
//! Which handles count: every one. The chain must lie on the path behind
//! the head for the whole passage (a handle that would fall behind the
//! path's start is an error naming the instant), and it must move
//! continuously (checked on a 1 m table of the whole chain). On a
//! turnaround (`coil_in_end` given) the handles behind the first one on the
//! coil-in spiral are slower than it (see [`super::speed_limit`]) and are
//! not solved.

use super::passage_limit::{limit_pieces, ChainRatios, CutCounts, CutSettings};
use super::passage_profile::{time_optimal_profile, ProfileOptions, SegmentKind};
use super::speed_limit::check_passage;
use super::StudyError;
use crate::analytic::{AnalyticModel, HeadMotion, HeadSpec};
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::numeric::{try_brent_max, Tolerance};
use crate::path::Path;
use crate::units::{Meter, MeterPerSecond, Second};

pub use super::passage_limit::CutCounts as PassageCuts;
pub use super::passage_profile::Segment as PassageSegment;

/// Most grid samples of one study (the grid step is refused below
/// (to − from) / this).
pub const MAX_SAMPLES: usize = 1_000_000;

/// The smallest usable `head_accel_limit` (m/s²) for head speeds up to
/// `v_max` (m/s) and the time tolerance `time_tol` (s). A ramp's time is
/// (√u₁ − √u₀)/a with u = v² known to a rounding of about ε·v², so √u₁ −
/// √u₀ carries an error of about 2ε·v and the time one of 2ε·v/a seconds;
/// below this floor that error passes `time_tol`, the accuracy the curve's
/// quadrature is held to (at a = 1e-20 m/s² and 1 m/s, u₁ = u₀ exactly and
/// a 20 s ramp took 0 s).
pub fn min_head_accel_limit(v_max: MeterPerSecond, time_tol: Second) -> f64 {
    2.0 * f64::EPSILON * v_max / time_tol
}

/// Settings of [`fastest_passage`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PassageOptions {
    /// Head arc length at the start (m) (default: `-100.0`).
    pub from: Meter,
    /// Head arc length at the end (m), > `from` (default: `100.0`).
    pub to: Meter,
    /// Largest speed any handle may have (m/s) (default: `2.0`).
    pub speed_limit: MeterPerSecond,
    /// Largest speed of the head itself (m/s) (default: `None`: only the
    /// handle limit, which holds for the head too).
    pub head_speed_limit: Option<MeterPerSecond>,
    /// Largest acceleration and braking of the head along the path (m/s²)
    /// (default: `None`).
    pub head_accel_limit: Option<f64>,
    /// Head speed at `from` (m/s), with an acceleration limit (default:
    /// `None`: as fast as the limit curve allows).
    pub start_speed: Option<MeterPerSecond>,
    /// Head speed at `to` (m/s), with an acceleration limit (default:
    /// `None`: as fast as the limit curve allows).
    pub end_speed: Option<MeterPerSecond>,
    /// Step of the grid of head positions (m) (default: `0.25`).
    pub grid_step: Meter,
    /// End of the coil-in spiral (m) on a turnaround path (s = 0 where the
    /// S-curve starts): handles behind the first one on it are not solved
    /// (default: `None`: every handle is solved).
    pub coil_in_end: Option<Meter>,
    /// A handle is a candidate for binding in a grid interval when its ratio
    /// at either end is within this fraction of the largest (default: `1e-3`).
    pub refine_margin: f64,
    /// With an acceleration limit, the limit curve is sampled this many
    /// times per grid step for the forward–backward passes, which find
    /// where a ramp leaves the curve from these samples (default: `16`).
    pub accel_refine: usize,
    /// Accuracy of every switching point and kink (m) (default: `1e-12`).
    pub s_tol: Meter,
    /// Accuracy of the quadrature between two samples (s) (default: `1e-11`).
    pub time_tol: Second,
}

impl Default for PassageOptions {
    fn default() -> Self {
        Self {
            from: -100.0,
            to: 100.0,
            speed_limit: 2.0,
            head_speed_limit: None,
            head_accel_limit: None,
            start_speed: None,
            end_speed: None,
            grid_step: 0.25,
            coil_in_end: None,
            refine_margin: 1e-3,
            accel_refine: 16,
            s_tol: 1e-12,
            time_tol: 1e-11,
        }
    }
}

/// What holds the head's speed down at a point of the profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// A handle reaches the speed limit (the binding handle).
    HandleSpeed,
    /// The head's own speed limit.
    HeadSpeed,
    /// The head accelerates at its limit.
    Accelerate,
    /// The head brakes at its limit.
    Brake,
}

impl Bound {
    /// Name used in `profile.csv`.
    pub fn name(self) -> &'static str {
        match self {
            Bound::HandleSpeed => "handle_speed",
            Bound::HeadSpeed => "head_speed",
            Bound::Accelerate => "accelerate",
            Bound::Brake => "brake",
        }
    }
}

/// One point of the optimal profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfilePoint {
    /// Head arc length (m).
    pub s: Meter,
    /// Time since the head was at `from` (s).
    pub t: Second,
    /// Head speed (m/s).
    pub head_speed: MeterPerSecond,
    /// The velocity limit curve there (m/s).
    pub v_lim: MeterPerSecond,
    /// The handle with the largest speed ratio there (0 = head's front
    /// handle), whether or not it is at the limit.
    pub binding_handle: usize,
    /// What holds the speed down from here to the next point.
    pub bound: Bound,
}

/// Result of [`fastest_passage`].
#[derive(Clone, Debug, PartialEq)]
pub struct PassageResult {
    /// The least time from `from` to `to` (s).
    pub min_passage_time: Second,
    /// The largest constant head speed keeping every handle at or under
    /// the limit over the passage (m/s).
    pub constant_speed: MeterPerSecond,
    /// (to − from) / constant_speed (s).
    pub constant_speed_time: Second,
    /// The profile: every grid sample, kink and switching point.
    pub profile: Vec<ProfilePoint>,
    /// Its segments (on the limit curve, accelerating, braking).
    pub segments: Vec<PassageSegment>,
    /// The largest speed ratio over the passage, refined by Brent's method.
    pub peak_ratio: f64,
    /// Head arc length at it (m).
    pub peak_s: Meter,
    /// The handle reaching it.
    pub peak_handle: usize,
    /// Every handle that binds somewhere, in order of first binding.
    pub binding_handles: Vec<usize>,
    /// The kinks cut.
    pub cuts: CutCounts,
    /// Grid samples.
    pub samples: usize,
    /// Evaluations of the limit curve after the grid (chain solves).
    pub evaluations: usize,
    /// The quadrature's estimated error, summed (s).
    pub time_error: Second,
    /// A profile to drive a run with: (s (m), head speed (m/s)) joined by
    /// straight lines, under the optimal one everywhere (see
    /// [`run_profile`]).
    pub run_profile: Vec<(Meter, MeterPerSecond)>,
    /// The passage time of `run_profile` (s), ≥ `min_passage_time`.
    pub run_profile_time: Second,
}

impl PassageResult {
    /// The time the profile saves over the constant speed (s).
    pub fn time_saved(&self) -> Second {
        self.constant_speed_time - self.min_passage_time
    }
}

/// Checks `opts` is usable: finite, ordered, positive where it must be.
fn check_options(opts: &PassageOptions, path: &dyn Path) -> Result<(), StudyError> {
    let bad = |field: &'static str, reason: String| Err(StudyError::BadOption { field, reason });
    let positive = |x: f64| x.is_finite() && x > 0.0;
    if !opts.from.is_finite() || !opts.to.is_finite() || opts.to <= opts.from {
        return bad(
            "to",
            format!(
                "the passage [{}, {}] m must be finite with to > from",
                opts.from, opts.to
            ),
        );
    }
    let (lo, hi) = path.s_range();
    if opts.from < lo || opts.to > hi {
        return bad(
            if opts.from < lo { "from" } else { "to" },
            format!(
                "the passage [{}, {}] m leaves the path's arc length range [{lo}, {hi}] m",
                opts.from, opts.to
            ),
        );
    }
    if !positive(opts.speed_limit) {
        return bad("speed_limit", format!("{} must be > 0 m/s", opts.speed_limit));
    }
    for (field, x) in [
        ("head_speed_limit", opts.head_speed_limit),
        ("head_accel_limit", opts.head_accel_limit),
    ] {
        if let Some(x) = x {
            if !positive(x) {
                return bad(field, format!("{x} must be > 0"));
            }
        }
    }
    if let (Some(a), true) = (opts.head_accel_limit, positive(opts.time_tol)) {
        // Every head speed is at most the handle limit (the head is handle 0).
        let v_max = opts
            .head_speed_limit
            .map_or(opts.speed_limit, |h| h.min(opts.speed_limit));
        let floor = min_head_accel_limit(v_max, opts.time_tol);
        if a < floor {
            return bad(
                "head_accel_limit",
                format!(
                    "{a} m/s² is below {floor:.3e} m/s², where a ramp's time at {v_max} m/s loses more than \
                     the time tolerance {} s to rounding",
                    opts.time_tol
                ),
            );
        }
    }
    for (field, x) in [("start_speed", opts.start_speed), ("end_speed", opts.end_speed)] {
        if let Some(x) = x {
            if !(x.is_finite() && x >= 0.0) {
                return bad(field, format!("{x} must be ≥ 0 m/s"));
            }
        }
    }
    if !positive(opts.grid_step) || (opts.to - opts.from) / opts.grid_step > MAX_SAMPLES as f64 {
        return bad(
            "grid_step",
            format!(
                "{} m must be > 0 and give at most {MAX_SAMPLES} samples",
                opts.grid_step
            ),
        );
    }
    if opts.accel_refine == 0 || opts.accel_refine > 1000 {
        return bad("accel_refine", format!("{} must be in 1..=1000", opts.accel_refine));
    }
    for (field, x) in [
        ("refine_margin", opts.refine_margin),
        ("s_tol", opts.s_tol),
        ("time_tol", opts.time_tol),
    ] {
        if !positive(x) {
            return bad(field, format!("{x} must be > 0"));
        }
    }
    Ok(())
}

/// The fastest passage of `dragon` on `path` (module docs).
pub fn fastest_passage(
    dragon: &DragonSpec,
    path: &dyn Path,
    opts: &PassageOptions,
) -> Result<PassageResult, StudyError> {
    check_options(opts, path)?;
    let head = HeadMotion::new(path, HeadSpec::closed_form(path.q_of_s(opts.from), 1.0));
    let chain = ChainRatios {
        model: AnalyticModel::new(path, dragon, head),
        from: opts.from,
        coil_in_end: opts.coil_in_end,
    };
    // The whole chain must be on the path and move continuously.
    check_passage(&chain.model, 0.0, opts.to - opts.from)?;
    let n = ((opts.to - opts.from) / opts.grid_step).ceil().max(1.0) as usize;
    let grid: Vec<Meter> = (0..=n)
        .map(|k| opts.from + (opts.to - opts.from) * k as f64 / n as f64)
        .collect();
    let samples = chain.sample(&grid)?;
    let settings = CutSettings {
        speed_limit: opts.speed_limit,
        head_speed_limit: opts.head_speed_limit,
        refine_margin: opts.refine_margin,
        s_tol: opts.s_tol,
    };
    let (pieces, cuts) = limit_pieces(&chain, &samples, &settings)?;
    let bindings: Vec<(Meter, Meter, usize)> = pieces.iter().map(|p| (p.piece.s0(), p.piece.s1(), p.binding)).collect();
    let binding_at = |s: Meter| {
        let k = bindings.partition_point(|b| b.1 <= s).min(bindings.len() - 1);
        bindings[k].2
    };
    let cap = opts.head_speed_limit.unwrap_or(f64::INFINITY);
    let mut st = ChainState::default();
    let limit_pieces: Vec<_> = pieces.iter().map(|p| p.piece.clone()).collect();
    let v = |s: Meter| -> Result<MeterPerSecond, StudyError> {
        Ok((opts.speed_limit / chain.ratio(s, binding_at(s), &mut st)?).min(cap))
    };
    let profile = time_optimal_profile(
        &limit_pieces,
        v,
        &ProfileOptions {
            accel_limit: opts.head_accel_limit,
            start_speed: opts.start_speed,
            end_speed: opts.end_speed,
            pass_refine: opts.accel_refine,
            s_tol: opts.s_tol,
            time_tol: opts.time_tol,
        },
    )?;
    let (peak_ratio, peak_s, peak_handle) = peak(&chain, &samples, &binding_at, opts)?;
    let mut st = ChainState::default();
    let v_lim = |s: Meter| -> Result<MeterPerSecond, StudyError> {
        Ok((opts.speed_limit / chain.ratio(s, binding_at(s), &mut st)?).min(cap))
    };
    let (run_profile, run_profile_time) = run_profile(&profile.points, v_lim, opts.s_tol)?;
    let constant_speed = (opts.speed_limit / peak_ratio).min(cap);
    let points: Vec<ProfilePoint> = profile
        .points
        .iter()
        .map(|p| ProfilePoint {
            s: p.s,
            t: p.t,
            head_speed: p.v,
            v_lim: p.v_lim,
            binding_handle: binding_at(p.s),
            bound: match p.kind {
                SegmentKind::Accelerate { .. } => Bound::Accelerate,
                SegmentKind::Brake { .. } => Bound::Brake,
                SegmentKind::Curve if p.v_lim >= cap => Bound::HeadSpeed,
                SegmentKind::Curve => Bound::HandleSpeed,
            },
        })
        .collect();
    let mut binding_handles = Vec::new();
    for p in &pieces {
        if !binding_handles.contains(&p.binding) {
            binding_handles.push(p.binding);
        }
    }
    Ok(PassageResult {
        min_passage_time: profile.time,
        constant_speed,
        constant_speed_time: (opts.to - opts.from) / constant_speed,
        profile: points,
        segments: profile.segments,
        peak_ratio,
        peak_s,
        peak_handle,
        binding_handles,
        cuts,
        samples: samples.len(),
        evaluations: profile.evaluations,
        time_error: profile.time_error,
        run_profile,
        run_profile_time,
    })
}

/// The optimal profile's points joined by straight lines, each node lowered
/// so that no line rises above the optimal profile: between two points on
/// the limit curve the line's largest excess over v_lim is found by
/// Brent's maximisation (to `s_tol`, m) and both ends of that line are
/// lowered by it; on a ramp (v = √(c ± 2a·s), concave) a chord lies below
/// already. Returns the points and their passage time (s), in closed form
/// per line: ∫ ds / (v₀ + k·x) = ln(1 + k·d/v₀) / k.
pub fn run_profile(
    points: &[super::passage_profile::SpeedPoint],
    mut v_lim: impl FnMut(Meter) -> Result<MeterPerSecond, StudyError>,
    s_tol: Meter,
) -> Result<(Vec<(Meter, MeterPerSecond)>, Second), StudyError> {
    let n = points.len();
    let mut excess = vec![0.0; n.saturating_sub(1)];
    for k in 0..n.saturating_sub(1) {
        let (a, b) = (&points[k], &points[k + 1]);
        if a.kind != SegmentKind::Curve || b.s <= a.s {
            continue;
        }
        let line = |s: Meter| a.v + (b.v - a.v) * (s - a.s) / (b.s - a.s);
        let m = try_brent_max(
            |s| v_lim(s).map(|v| line(s) - v),
            a.s,
            b.s,
            Tolerance {
                max_iter: 300,
                ..Tolerance::absolute(s_tol.max(1e-10 * (b.s - a.s)))
            },
        )?;
        // The excess is at least 0 at the ends; a margin of 1e-13 m/s covers
        // the maximiser's abscissa error.
        excess[k] = m.value.max(0.0) + if m.value > 0.0 { 1e-13 } else { 0.0 };
    }
    let nodes: Vec<(Meter, MeterPerSecond)> = (0..n)
        .map(|k| {
            let left = if k > 0 { excess[k - 1] } else { 0.0 };
            let right = excess.get(k).copied().unwrap_or(0.0);
            (points[k].s, points[k].v - left.max(right))
        })
        .collect();
    let time = nodes
        .windows(2)
        .map(|w| {
            let (d, v0) = (w[1].0 - w[0].0, w[0].1);
            let k = (w[1].1 - w[0].1) / d;
            if (k * d / v0).abs() < 1e-12 {
                d / v0
            } else {
                (k * d / v0).ln_1p() / k
            }
        })
        .sum();
    Ok((nodes, time))
}

/// The largest ratio over the passage: the grid's largest, refined by
/// Brent's maximisation over its two neighbouring intervals with the
/// binding handle there (and every other local maximum of the sampled
/// peak within `refine_margin` of it): (ratio, head s (m), handle).
fn peak(
    chain: &ChainRatios<'_>,
    samples: &[super::passage_limit::RatioSample],
    binding_at: &impl Fn(Meter) -> usize,
    opts: &PassageOptions,
) -> Result<(f64, Meter, usize), StudyError> {
    let tops: Vec<(f64, usize)> = samples.iter().map(|x| x.peak()).collect();
    let grid_max = tops.iter().map(|t| t.0).fold(f64::NEG_INFINITY, f64::max);
    let mut best = (f64::NEG_INFINITY, opts.from, 0);
    let mut st = ChainState::default();
    for k in 0..tops.len() {
        let r = tops[k].0;
        let left = if k == 0 { f64::NEG_INFINITY } else { tops[k - 1].0 };
        let right = tops.get(k + 1).map_or(f64::NEG_INFINITY, |t| t.0);
        if r < left || r < right || r < grid_max * (1.0 - opts.refine_margin) {
            continue;
        }
        if r > best.0 {
            best = (r, samples[k].s, tops[k].1);
        }
        let lo = samples[k.saturating_sub(1)].s;
        let hi = samples[(k + 1).min(samples.len() - 1)].s;
        // The binding handle can change inside the bracket: maximise each
        // one that binds at its ends or its middle.
        let mut handles = vec![binding_at(lo), binding_at(samples[k].s), binding_at(hi), tops[k].1];
        handles.sort_unstable();
        handles.dedup();
        for i in handles {
            let m = try_brent_max(
                |s| chain.ratio(s, i, &mut st),
                lo,
                hi,
                Tolerance {
                    max_iter: 300,
                    ..Tolerance::absolute(1e-9)
                },
            )?;
            if m.value > best.0 {
                best = (m.value, m.x, i);
            }
        }
    }
    Ok(best)
}
