//! Question 5 against the independent reference (`tests/reference/`): the
//! largest ratio of any handle's speed to the head's over the turnaround
//! (the head from the S-curve's start at t = 0 until the tail is 5 m past
//! its end), its time and handle, and the head-speed limit 2 m/s / ratio.
//!
//! The reference solves all 224 handles on a 0.05 s grid (about 7,800
//! chains; speeds by the projection rule in its own code) and refines every
//! grid local maximum of the largest ratio within 1 % of the grid's largest
//! by golden section over its two neighbouring grid intervals. The peak is
//! narrow (a one-second grid misses it by 11 %), so the same is done on a
//! 0.1 s grid and the two must agree: a peak the finer grid saw and the
//! coarser missed, or the reverse, would show. Tolerances are a few times
//! the differences measured (in the comments).

#[path = "reference/mod.rs"]
mod reference;

use benchdragon::dragon::DragonSpec;
use benchdragon::path::{SCurve as CrateSCurve, TurnaroundSpec};
use benchdragon::studies::{max_head_speed, SpeedLimitOptions, SpeedLimitResult};
use reference::chain::{projection_speeds, Motion};
use reference::path::{RefPath, Turnaround};
use reference::scurve::SCurve;
use std::sync::OnceLock;

/// Arc length (m) past the S-curve's end the tail must reach.
const TAIL_CLEARANCE: f64 = 5.0;

/// The reference's peak: ratio, time (s, head at 1 m/s), first handle.
#[derive(Clone, Copy, Debug)]
struct Peak {
    ratio: f64,
    time: f64,
    handle: usize,
    last_handle: usize,
}

fn path() -> Turnaround {
    Turnaround {
        s_curve: SCurve::construct(
            reference::PITCH_Q4,
            0.5 * reference::CIRCLE_DIAMETER,
            reference::ARC_RATIO,
        ),
    }
}

/// All handle speeds at time t with the head at 1 m/s.
fn ratios(path: &Turnaround, t: f64) -> Vec<f64> {
    let motion = Motion::turnaround(path, 1.0);
    let chain = motion.chain(t, &reference::spacings());
    projection_speeds(path, &chain, 1.0)
}

fn largest(v: &[f64]) -> f64 {
    v.iter().copied().fold(0.0, f64::max)
}

/// The time (s) at which the tail is `TAIL_CLEARANCE` past the S-curve.
fn end_time(path: &Turnaround) -> f64 {
    let spacings = reference::spacings();
    let target = path.s_curve.length() + TAIL_CLEARANCE;
    let tail_s = |t: f64| {
        let motion = Motion::turnaround(path, 1.0);
        path.arc(*motion.chain(t, &spacings).w.last().unwrap())
    };
    let (mut lo, mut hi) = (0.0, 1000.0);
    assert!(tail_s(hi) > target);
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if tail_s(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// Golden-section maximum of the largest ratio on [a, b].
fn golden_max(path: &Turnaround, mut a: f64, mut b: f64) -> (f64, f64) {
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let m = |t: f64| largest(&ratios(path, t));
    let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
    let (mut f1, mut f2) = (m(x1), m(x2));
    while b - a > 1e-10 {
        if f1 > f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - r * (b - a);
            f1 = m(x1);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + r * (b - a);
            f2 = m(x2);
        }
    }
    if f1 > f2 {
        (x1, f1)
    } else {
        (x2, f2)
    }
}

/// The reference's peak on a grid of step `dt`, refined.
fn reference_peak(dt: f64) -> Peak {
    let path = path();
    let t_end = end_time(&path);
    let n = (t_end / dt).ceil() as usize;
    let grid: Vec<(f64, f64)> = (0..=n)
        .map(|k| {
            let t = (k as f64 * dt).min(t_end);
            (t, largest(&ratios(&path, t)))
        })
        .collect();
    let grid_max = grid.iter().map(|g| g.1).fold(0.0, f64::max);
    let mut best = (0.0, 0.0);
    for k in 0..grid.len() {
        let left = if k > 0 { grid[k - 1].1 } else { f64::NEG_INFINITY };
        let right = grid.get(k + 1).map_or(f64::NEG_INFINITY, |g| g.1);
        let g = grid[k].1;
        if g >= left && g >= right && g >= 0.99 * grid_max {
            let a = grid[k.saturating_sub(1)].0;
            let b = grid[(k + 1).min(grid.len() - 1)].0;
            let (t, v) = golden_max(&path, a, b);
            if v > best.1 {
                best = (t, v);
            }
        }
    }
    let v = ratios(&path, best.0);
    let handle = v.iter().position(|&x| x >= best.1 * (1.0 - 1e-9)).unwrap();
    let last_handle = v.iter().rposition(|&x| x >= best.1 * (1.0 - 1e-9)).unwrap();
    eprintln!(
        "reference on a {dt} s grid to {t_end:.3} s: grid max {grid_max:.9}, peak {:.10} at {:.7} s, handles {handle}..={last_handle}",
        best.1, best.0
    );
    Peak {
        ratio: best.1,
        time: best.0,
        handle,
        last_handle,
    }
}

fn crate_result() -> &'static SpeedLimitResult {
    static R: OnceLock<SpeedLimitResult> = OnceLock::new();
    R.get_or_init(|| {
        let sc = CrateSCurve::design(TurnaroundSpec::default()).unwrap();
        let path = sc.path().unwrap();
        max_head_speed(
            &path,
            sc.length(),
            &DragonSpec::contest(),
            &SpeedLimitOptions::default(),
        )
        .unwrap()
    })
}

fn fine_peak() -> Peak {
    static P: OnceLock<Peak> = OnceLock::new();
    *P.get_or_init(|| reference_peak(0.05))
}

#[test]
fn the_peak_ratio_its_time_and_handle_agree_with_the_reference() {
    let ours = fine_peak();
    let theirs = crate_result();
    eprintln!(
        "crate: peak {:.10} at {:.7} s, handles {:?}; differences {:.2e}, {:.2e} s",
        theirs.peak_ratio,
        theirs.peak_time_unit_speed,
        theirs.peak_handles,
        theirs.peak_ratio - ours.ratio,
        theirs.peak_time_unit_speed - ours.time
    );
    // Measured: 3.9e-14 and 1.0e-8 s.
    assert!((theirs.peak_ratio - ours.ratio).abs() < 2e-13);
    assert!((theirs.peak_time_unit_speed - ours.time).abs() < 1e-7);
    assert_eq!(theirs.peak_handle, ours.handle);
    assert_eq!(theirs.peak_handles, (ours.handle, ours.last_handle));
}

#[test]
fn the_head_speed_limit_agrees_with_the_reference() {
    let ours = reference::SPEED_LIMIT / fine_peak().ratio;
    let theirs = crate_result();
    eprintln!(
        "limit: crate {:.10} m/s, reference {ours:.10} m/s: {:.2e} m/s",
        theirs.max_head_speed,
        theirs.max_head_speed - ours
    );
    // Measured: 3.0e-14 m/s.
    assert!((theirs.max_head_speed - ours).abs() < 2e-13);
    // The README's figure, to its printed digits.
    assert!((ours - 1.246_266_4).abs() < 5e-8, "{ours}");
    // At the limit the peak comes sooner, in proportion.
    assert!((theirs.peak_time - fine_peak().time / ours).abs() < 1e-7);
}

#[test]
fn a_coarser_reference_grid_finds_the_same_peak() {
    let coarse = reference_peak(0.1);
    let fine = fine_peak();
    eprintln!(
        "0.1 s grid vs 0.05 s grid: {:.2e}, {:.2e} s",
        coarse.ratio - fine.ratio,
        coarse.time - fine.time
    );
    // Measured: 2.2e-16 and 1.9e-8 s (the peak is flat in time to
    // round-off over about 1e-8 s).
    assert!((coarse.ratio - fine.ratio).abs() < 1e-14, "{coarse:?} vs {fine:?}");
    assert!((coarse.time - fine.time).abs() < 1e-7, "{coarse:?} vs {fine:?}");
}
