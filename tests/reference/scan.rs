//! A brute-force contact scan over every non-neighbour pair of boards,
//! certified where it can be, refined by golden section and bisection
//! where it cannot.
//!
//! The certificate: a point p of a rigid board whose handles move at most
//! at v has velocity v_F + ω × (p − F), with |ω| ≤ (|v_F| + |v_R|)/L (L the
//! handle spacing) and |p − F| ≤ ρ = √((L + hole offset)² + (w/2)²), so every
//! point moves at most at V = v·(1 + 2ρ/L). The distance between two boards
//! therefore changes at most at V_a + V_b, and on an interval of length h
//! whose ends show lower bounds g0, g1 of the distance,
//! (g0 + g1)/2 − (V_a + V_b)·h/2 > 0 proves the pair apart throughout. An
//! interval with a pair not so proven is halved (only the unproven pairs go
//! on, and the chain is solved only as far back as they need).
//!
//! This takes the handles to move continuously in time, as they do on the
//! coil-in spiral (each chord meets the spiral at an angle, so its first
//! root moves continuously). The speed bound v is the caller's: on the coil-in spiral no handle is
//! faster than the head (Vogt's theorem: along a chord of an arc whose
//! curvature falls from front to rear, the chord meets the rear tangent at
//! the smaller angle, so v_rear ≤ v_front); every evaluated state checks it.
//!
//! Where halving reaches `floor` (s) with a pair still unproven and not
//! overlapping, the pair is close to touching: its gap has been sampled at
//! every `floor` across that window, and each sampled local minimum is
//! refined by golden section over its two neighbouring samples. This part
//! assumes the gap has no second dip between samples `floor` apart (the
//! motion's own time scale, a board length over the head speed, is about a
//! second); with `floor` ≤ `time_tol` nothing is assumed. An overlap (a
//! separating-axis gap ≤ 0, which the theorem makes a true overlap) found
//! either way is a contact, its time the gap's zero found by bisection.

use super::board::{gap, gap_lower_bound, Rect};
use super::chain::Motion;
use super::path::RefPath;
use super::{HOLE_OFFSET, WIDTH};

/// The first contact found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Every pair is apart before `t_lo` (certified, or sampled and refined
    /// in a close window), and `boards` overlap at `t_hi`.
    pub t_lo: f64,
    pub t_hi: f64,
    /// The zero of the pair's gap in [t_lo, t_hi], by bisection to round-off.
    pub time: f64,
    pub boards: (usize, usize),
}

/// A window where a pair came too close to certify, and its refined
/// smallest gap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    pub t_lo: f64,
    pub t_hi: f64,
    pub boards: (usize, usize),
    /// The smallest gap found (m) and its time (s).
    pub min_gap: f64,
    pub t_min: f64,
}

/// The scan's result and its cost.
#[derive(Clone, Debug)]
pub struct Report {
    /// The first contact, if any.
    pub contact: Option<Contact>,
    /// Close windows before the contact (or over the span), in time order.
    pub windows: Vec<Window>,
    /// The smallest distance lower bound at an evaluated instant (m), its
    /// time and pair.
    pub closest: (f64, f64, (usize, usize)),
    /// Chain solves (instants evaluated).
    pub evaluations: usize,
}

impl Report {
    /// The smallest gap of the close windows (m), `closest` if none.
    pub fn min_gap(&self) -> f64 {
        self.windows.iter().map(|w| w.min_gap).fold(self.closest.0, f64::min)
    }
}

/// Settings of a scan of `motion` over boards with `lengths` and `spacings`.
pub struct Scan<'a, P: RefPath> {
    pub motion: Motion<'a, P>,
    /// Board lengths and handle spacings (m), front to back.
    pub lengths: Vec<f64>,
    pub spacings: Vec<f64>,
    /// Bound on every handle's speed over the span (m/s); checked at every
    /// evaluated instant.
    pub speed_bound: f64,
    /// Accuracy of the contact time (s).
    pub time_tol: f64,
    /// Shortest interval halving goes to before a close pair is sampled and
    /// refined instead (s); at most `time_tol` to certify everything.
    pub floor: f64,
    /// Longest interval (s).
    pub max_step: f64,
}

impl<'a, P: RefPath> Scan<'a, P> {
    /// The contest's dragon on `motion`, every handle at most as fast as
    /// the head, contact times to 1e-10 s, intervals of at most 0.5 s, and
    /// close windows sampled from `floor` (s) on.
    pub fn contest(motion: Motion<'a, P>, floor: f64) -> Self {
        Self {
            speed_bound: motion.speed,
            motion,
            lengths: super::board_lengths(),
            spacings: super::spacings(),
            time_tol: 1e-10,
            floor,
            max_step: 0.5,
        }
    }
}

/// The boards of one instant.
struct Snap {
    rects: Vec<Rect>,
}

/// A sample of a close pair: time, gap.
type Sample = (f64, f64);

struct Run<'s, 'a, P: RefPath> {
    scan: &'s Scan<'a, P>,
    rate: Vec<f64>,
    report: Report,
    /// Samples of close pairs at the floor, in time order.
    close: Vec<((usize, usize), Sample, Sample)>,
}

impl<P: RefPath> Run<'_, '_, P> {
    fn snap(&mut self, t: f64, boards: usize) -> Snap {
        let spacings = &self.scan.spacings[..boards];
        let (chain, v) = self.scan.motion.state(t, spacings);
        let vmax = v.iter().copied().fold(0.0, f64::max);
        assert!(
            vmax <= self.scan.speed_bound * (1.0 + 1e-12),
            "t = {t}: a handle at {vmax} m/s breaks the scan's speed bound {}",
            self.scan.speed_bound
        );
        self.report.evaluations += 1;
        let rects = (0..boards)
            .map(|k| Rect::new(chain.points[k], chain.points[k + 1], self.scan.lengths[k]))
            .collect();
        Snap { rects }
    }

    fn gap(&mut self, s: &Snap, t: f64, (a, b): (usize, usize)) -> f64 {
        let g = gap_lower_bound(&s.rects[a], &s.rects[b]);
        if g < self.report.closest.0 {
            self.report.closest = (g, t, (a, b));
        }
        g
    }

    /// The separating-axis gap of one pair at time t.
    fn pair_gap(&mut self, t: f64, (a, b): (usize, usize)) -> f64 {
        let s = self.snap(t, b + 1);
        gap(&s.rects[a], &s.rects[b])
    }

    /// Searches [t0, t1] for the first overlap among `pairs`; returns the
    /// bracket (t0, t1, pair) of the first one found.
    fn search(
        &mut self,
        t0: f64,
        s0: &Snap,
        t1: f64,
        s1: &Snap,
        pairs: &[(usize, usize)],
    ) -> Option<(f64, f64, (usize, usize))> {
        let h = t1 - t0;
        let mut open = Vec::new();
        for &(a, b) in pairs {
            let g0 = self.gap(s0, t0, (a, b));
            if g0 <= 0.0 {
                return Some((t0, t0, (a, b)));
            }
            let g1 = self.gap(s1, t1, (a, b));
            if 0.5 * (g0 + g1) - 0.5 * (self.rate[a] + self.rate[b]) * h <= 0.0 {
                open.push(((a, b), g0, g1));
            }
        }
        if open.is_empty() {
            return None;
        }
        if h <= self.scan.floor.max(self.scan.time_tol) {
            if let Some(&(pair, _, _)) = open.iter().find(|o| o.2 <= 0.0) {
                return Some((t0, t1, pair));
            }
            for (pair, g0, g1) in open {
                self.close.push((pair, (t0, g0), (t1, g1)));
            }
            return None;
        }
        let boards = open.iter().map(|&((_, b), _, _)| b + 1).max().unwrap();
        let pairs: Vec<_> = open.iter().map(|o| o.0).collect();
        let tm = 0.5 * (t0 + t1);
        let sm = self.snap(tm, boards);
        self.search(t0, s0, tm, &sm, &pairs)
            .or_else(|| self.search(tm, &sm, t1, s1, &pairs))
    }

    /// Golden-section minimum of a pair's gap on [a, b].
    fn golden(&mut self, pair: (usize, usize), mut a: f64, mut b: f64) -> Sample {
        let r = 0.5 * (5f64.sqrt() - 1.0);
        let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
        let (mut f1, mut f2) = (self.pair_gap(x1, pair), self.pair_gap(x2, pair));
        while b - a > self.scan.time_tol {
            if f1 < f2 {
                (b, x2, f2) = (x2, x1, f1);
                x1 = b - r * (b - a);
                f1 = self.pair_gap(x1, pair);
            } else {
                (a, x1, f1) = (x1, x2, f2);
                x2 = a + r * (b - a);
                f2 = self.pair_gap(x2, pair);
            }
        }
        if f1 < f2 {
            (x1, f1)
        } else {
            (x2, f2)
        }
    }

    /// Zero of a pair's gap on [a, b], gap(a) > 0 ≥ gap(b), by bisection.
    fn zero(&mut self, pair: (usize, usize), mut a: f64, mut b: f64) -> f64 {
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            if self.pair_gap(m, pair) > 0.0 {
                a = m;
            } else {
                b = m;
            }
        }
        b
    }

    /// Merges the close samples into windows per pair, refines each
    /// sampled local minimum, and returns the first overlap found.
    fn refine_close(&mut self) -> Option<Contact> {
        let mut close = std::mem::take(&mut self.close);
        close.sort_by(|x, y| x.0.cmp(&y.0).then(x.1 .0.total_cmp(&y.1 .0)));
        let mut first: Option<Contact> = None;
        let mut i = 0;
        while i < close.len() {
            let pair = close[i].0;
            let mut samples = vec![close[i].1, close[i].2];
            let mut j = i + 1;
            while j < close.len() && close[j].0 == pair && close[j].1 .0 == samples.last().unwrap().0 {
                samples.push(close[j].2);
                j += 1;
            }
            i = j;
            let mut best = (f64::INFINITY, 0.0);
            for k in 0..samples.len() {
                let g = samples[k].1;
                let left = if k > 0 { samples[k - 1].1 } else { f64::INFINITY };
                let right = samples.get(k + 1).map_or(f64::INFINITY, |s| s.1);
                if g <= left && g <= right {
                    let lo = samples[k.saturating_sub(1)].0;
                    let hi = samples[(k + 1).min(samples.len() - 1)].0;
                    let (t, m) = self.golden(pair, lo, hi);
                    let (t, m) = if g < m { (samples[k].0, g) } else { (t, m) };
                    if m < best.0 {
                        best = (m, t);
                    }
                    if m <= 0.0 {
                        let a = samples[k.saturating_sub(1)].0;
                        let time = self.zero(pair, a, t);
                        if first.is_none_or(|c| time < c.time) {
                            first = Some(Contact {
                                t_lo: samples[0].0,
                                t_hi: t,
                                time,
                                boards: pair,
                            });
                        }
                        break;
                    }
                }
            }
            self.report.windows.push(Window {
                t_lo: samples[0].0,
                t_hi: samples.last().unwrap().0,
                boards: pair,
                min_gap: best.0,
                t_min: best.1,
            });
        }
        self.report.windows.sort_by(|x, y| x.t_lo.total_cmp(&y.t_lo));
        first
    }
}

impl<P: RefPath> Scan<'_, P> {
    /// Scans [t_start, t_end] over every non-neighbour pair of the first
    /// `boards` boards.
    pub fn run(&self, t_start: f64, t_end: f64, boards: usize) -> Report {
        let rate: Vec<f64> = (0..boards)
            .map(|k| {
                let l = self.spacings[k];
                let rho = ((l + HOLE_OFFSET).powi(2) + (0.5 * WIDTH).powi(2)).sqrt();
                self.speed_bound * (1.0 + 2.0 * rho / l)
            })
            .collect();
        let v_max = 2.0 * rate.iter().copied().fold(0.0, f64::max);
        let mut run = Run {
            scan: self,
            rate,
            report: Report {
                contact: None,
                windows: Vec::new(),
                closest: (f64::INFINITY, t_start, (0, 0)),
                evaluations: 0,
            },
            close: Vec::new(),
        };
        let pairs: Vec<(usize, usize)> = (0..boards).flat_map(|a| (a + 2..boards).map(move |b| (a, b))).collect();
        // A pair whose distance is at least g at time t stays apart until
        // t + g/(V_a + V_b): only pairs not so covered go into each interval.
        let mut safe_until = vec![t_start; pairs.len()];
        let mut t0 = t_start;
        let mut s0 = run.snap(t0, boards);
        let mut found = None;
        while t0 < t_end && found.is_none() {
            let mut g_min = f64::INFINITY;
            for (k, &(a, b)) in pairs.iter().enumerate() {
                if safe_until[k] <= t0 {
                    let g = gap_lower_bound(&s0.rects[a], &s0.rects[b]);
                    safe_until[k] = t0 + g / (run.rate[a] + run.rate[b]);
                    if 2 * b >= boards {
                        g_min = g_min.min(g);
                    }
                }
            }
            // A step that the smallest gap of the pairs reaching into the
            // rear half could certify on its own (any step is correct; this
            // one leaves the front pairs to halving on short chains).
            let h = (1.8 * g_min / v_max).clamp(1e-3, self.max_step);
            let t1 = if t0 + 1.5 * h >= t_end { t_end } else { t0 + h };
            let active: Vec<(usize, usize)> = pairs
                .iter()
                .zip(&safe_until)
                .filter(|&(_, &s)| s < t1)
                .map(|(&p, _)| p)
                .collect();
            let s1 = run.snap(t1, boards);
            found = run.search(t0, &s0, t1, &s1, &active);
            (t0, s0) = (t1, s1);
        }
        // Close windows before the bracket (or anywhere, with no bracket).
        let refined = run.refine_close();
        let bracketed = found.map(|(lo, hi, pair)| {
            let time = if lo < hi { run.zero(pair, lo, hi) } else { lo };
            Contact {
                t_lo: lo,
                t_hi: hi,
                time,
                boards: pair,
            }
        });
        run.report.contact = match (refined, bracketed) {
            (Some(a), Some(b)) => Some(if a.time <= b.time { a } else { b }),
            (a, b) => a.or(b),
        };
        if let Some(c) = run.report.contact {
            run.report.windows.retain(|w| w.t_lo <= c.time);
            // A contact right after close samples: its bracket opens where
            // certification stopped.
            if let Some(w) = run
                .report
                .windows
                .iter()
                .find(|w| w.boards == c.boards && w.t_hi >= c.t_lo - 2.0 * self.floor.max(self.time_tol))
            {
                let t_lo = w.t_lo;
                run.report.contact = Some(Contact {
                    t_lo: t_lo.min(c.t_lo),
                    ..c
                });
            }
        }
        run.report
    }
}
