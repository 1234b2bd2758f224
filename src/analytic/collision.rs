//! Exact board-overlap tests and the time of first contact.
//!
//! Only boards that are not neighbours can collide. For a pair (A, B) the
//! continuous separation is the signed separating-axis gap
//! g(t) = max_k g_k(t) ([`crate::dragon::sat_gap`]) over the four edge
//! normals n_k of A and B: g > 0 apart, g = 0 touching, g < 0 overlapping.
//! Each g_k, and the bounding-circle separation s(t) = |c_B − c_A| − ρ_A − ρ_B
//! (ρ a bounding radius), is a lower bound of the distance, so any of them
//! being positive proves the pair apart.
//!
//! The search certifies one time interval [t₀, t₁] (h = t₁ − t₀) at a time,
//! from the chain at both ends, by a Lipschitz argument: a function f with
//! |f'| ≤ L on the interval stays above (f(t₀) + f(t₁) − L·h) / 2 there, so
//! the pair cannot touch inside when f(t₀) + f(t₁) > L·h for one of its
//! functions. The rate bounds come from the boards' rigid motion (seen from
//! A, B moves with the velocity field w(p) and turns at Δω = ω_B − ω_A):
//! - circles: |s'| ≤ |v_B − v_A| + ½(|v_A||ω_A| + |v_B||ω_B|)·h (the centre
//!   velocities turn at most that fast), and never more than |v_A| + |v_B|;
//! - an axis n_k of A: |g_k'| ≤ |w(c_B)·n_k| + |w(c_B)|·|ω_A|·h + |Δω|·ρ_B
//!   (the middle term covers the turn of n_k over the interval); an axis of
//!   B likewise with the roles swapped;
//!
//! evaluated at both ends, and L = 1.25 × the larger: the safety factor
//! covers their change inside the interval, as the rates change smoothly.
//!
//! Pairs are visited through a two-level hierarchy of chain runs (segments
//! of [`SEGMENT`] boards, super-segments of [`SUPER`] segments): a run's
//! circle holds its boards' circles, and its boards move with its best-fit
//! rigid motion up to a spread, so two runs whose circles satisfy the same
//! Lipschitz test hold no pair that can touch. An interval with a pair not
//! shown apart is halved when that pair involves a late board; pairs of
//! early boards (b < n/4: the head's, which is where contact comes) are
//! instead resolved by bisecting the interval on chains solved only up to
//! those boards. So no contact window is skipped, however short, and no
//! fixed time grid is used. A pair that overlaps at the end of an interval on
//! which every other pair is apart has its root found by Brent's method to
//! `time_tol`.

use super::{AnalyticModel, ModelError};
use crate::chain::{board_twists, BoardTwist, ChainState};
use crate::dragon::{sat_gap, BoardPose};
use crate::numeric::{brent, Tolerance};
use crate::units::{Meter, Second};
use nalgebra::Vector2;
use rayon::prelude::*;

/// Settings of the contact search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactOptions {
    /// Start of the search (s).
    pub t_start: Second,
    /// End of the search (s).
    pub t_end: Second,
    /// Broad-phase margin (m) (default: `2.0`). No longer used by
    /// [`first_contact`], whose pair hierarchy needs no margin; kept so that
    /// existing option sets still build.
    pub broad_margin: Meter,
    /// Largest certified interval (s) (default: `2.0`).
    pub max_step: Second,
    /// Accuracy of the contact time (s) (default: `1e-11`).
    pub time_tol: Second,
    /// Cap on certified intervals (default: `1_000_000`).
    pub max_steps: usize,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            t_start: 0.0,
            t_end: f64::INFINITY,
            broad_margin: 2.0,
            max_step: 2.0,
            time_tol: 1e-11,
            max_steps: 1_000_000,
        }
    }
}

/// The first contact found.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// Time of first contact (s).
    pub time: Second,
    /// The touching boards, 0-based, front one first.
    pub boards: (usize, usize),
    /// Whether the boards already overlapped at the start of the search.
    pub at_start: bool,
    /// All handles at the contact time.
    pub state: ChainState,
    /// Number of certified intervals (steps) taken.
    pub steps: usize,
}

/// A gap between a pair of boards at an instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairGap {
    /// Time (s).
    pub t: Second,
    /// Signed separating-axis gap (m).
    pub gap: Meter,
    /// The pair, 0-based, front one first.
    pub boards: (usize, usize),
}

/// Safety factor on every rate bound.
const SAFETY: f64 = 1.25;
/// Share of the turn of the velocities over an interval added to the
/// relative speeds evaluated at its ends.
const TURN_ALLOWANCE: f64 = 0.5;
/// Growth of the step from one certified interval to the next.
const GROWTH: f64 = 2.0;

/// One board at one instant: its rectangle and rigid motion.
#[derive(Clone, Copy, Debug)]
struct Board {
    pose: BoardPose,
    twist: BoardTwist,
    radius: Meter,
}

/// Board poses of a state.
fn poses(model: &AnalyticModel<'_>, st: &ChainState, out: &mut Vec<BoardPose>) {
    out.clear();
    out.extend((0..st.len() - 1).map(|k| st.board(model.dragon, k)));
}

/// Non-neighbour pairs whose bounding circles come within `margin`, found
/// with a uniform grid of cells as wide as the largest reach (two bounding
/// radii plus the margin): every such pair lies in the same or adjacent
/// cells, so for any layout of bounded density (a spiral with many turns
/// included) the cost is O(n log n) for sorting the cells plus the pairs
/// found. Pairs come out with the front board first, front boards ascending.
fn sweep(boards: &[Board], margin: Meter, out: &mut Vec<(usize, usize)>) {
    out.clear();
    let n = boards.len();
    if n < 3 {
        return;
    }
    let r_max = boards.iter().map(|b| b.radius).fold(0.0, f64::max);
    let cell = 2.0 * r_max + margin;
    if !(cell.is_finite() && cell > 0.0) {
        return;
    }
    // Saturating float-to-int casts: non-finite or huge centres land in an
    // edge cell rather than panicking; the reach test below decides.
    let key = |k: usize| {
        let c = boards[k].pose.centre;
        ((c.x / cell).floor() as i64, (c.y / cell).floor() as i64)
    };
    // Cells sorted by (column, row): the three cells (cx + dx, cy − 1..=cy + 1)
    // of a column are contiguous, so each board scans three ranges.
    let mut cells: Vec<(i64, i64, usize)> = (0..n).map(|k| (key(k).0, key(k).1, k)).collect();
    cells.sort_unstable();
    for a in 0..n {
        let (cx, cy) = key(a);
        for dx in -1..=1i64 {
            let col = cx.saturating_add(dx);
            let lo = cells.partition_point(|&(x, y, _)| (x, y) < (col, cy.saturating_sub(1)));
            let hi = cells.partition_point(|&(x, y, _)| (x, y) <= (col, cy.saturating_add(1)));
            for &(_, _, b) in &cells[lo..hi] {
                if b < a + 2 {
                    continue;
                }
                let reach = boards[a].radius + boards[b].radius + margin;
                if (boards[a].pose.centre - boards[b].pose.centre).norm_squared() < reach * reach {
                    out.push((a, b));
                }
            }
        }
    }
}

/// Non-neighbour pairs whose bounding circles come within `margin`, sorted.
pub(crate) fn broad_phase(boards: &[BoardPose], margin: Meter, out: &mut Vec<(usize, usize)>) {
    let data: Vec<Board> = boards
        .iter()
        .map(|&pose| Board {
            pose,
            twist: BoardTwist {
                centre: pose.centre,
                velocity: Vector2::zeros(),
                omega: 0.0,
            },
            radius: pose.bounding_radius(),
        })
        .collect();
    sweep(&data, margin, out);
    out.sort_unstable();
}

/// Boards per chain segment, the coarse level of the pair hierarchy.
const SEGMENT: usize = 2;

/// A run of [`SEGMENT`] consecutive boards: a circle holding all their
/// bounding circles, their mean centre velocity, and bounds of the centre
/// speeds: absolute, and about the run's best-fit rigid motion (mean
/// velocity plus a turn about the circle's centre, which leaves the circle
/// in place).
#[derive(Clone, Copy, Debug)]
struct Segment {
    centre: nalgebra::Point2<f64>,
    radius: Meter,
    velocity: Vector2<f64>,
    speed: f64,
    spread: f64,
    /// Largest |v|·|ω| of its boards (m/s²): how fast velocities turn.
    turn: f64,
}

impl Segment {
    fn of(run: &[Board]) -> Self {
        let m = run.len() as f64;
        let centre = nalgebra::Point2::from(run.iter().map(|b| b.pose.centre.coords).sum::<Vector2<f64>>() / m);
        let velocity = run.iter().map(|b| b.twist.velocity).sum::<Vector2<f64>>() / m;
        // Least-squares turn rate of the run about its centre.
        let (mut num, mut den) = (0.0, 0.0);
        for b in run {
            let (r, dv) = (b.pose.centre - centre, b.twist.velocity - velocity);
            num += r.x * dv.y - r.y * dv.x;
            den += r.norm_squared();
        }
        let omega = if den > 0.0 { num / den } else { 0.0 };
        let fold = |f: &dyn Fn(&Board) -> f64| run.iter().map(f).fold(0.0, f64::max);
        Segment {
            centre,
            radius: fold(&|b| (b.pose.centre - centre).norm() + b.radius),
            velocity,
            speed: fold(&|b| b.twist.velocity.norm()),
            spread: fold(&|b| {
                let r = b.pose.centre - centre;
                (b.twist.velocity - velocity - Vector2::new(-r.y, r.x) * omega).norm()
            }),
            turn: fold(&|b| b.twist.velocity.norm() * b.twist.omega.abs()),
        }
    }
}

/// Segments per super-segment, the top level of the pair hierarchy.
const SUPER: usize = 4;

/// The chain and its boards at one instant.
struct Frame {
    t: Second,
    state: ChainState,
    boards: Vec<Board>,
    twists: Vec<BoardTwist>,
    segments: Vec<Segment>,
    /// Each board's bounding circle and centre velocity, packed:
    /// x, y, radius, vx, vy, |v|·|ω| (the rate at which the centre's
    /// velocity turns).
    discs: Vec<[f64; 6]>,
    /// Runs of [`SUPER`] segments, the top level.
    supers: Vec<Segment>,
}

impl Frame {
    fn new() -> Self {
        Self {
            t: 0.0,
            state: ChainState::default(),
            boards: Vec::new(),
            twists: Vec::new(),
            segments: Vec::new(),
            discs: Vec::new(),
            supers: Vec::new(),
        }
    }

    /// Solves the chain at `t`, its boards and its segments.
    fn build(&mut self, model: &AnalyticModel<'_>, t: Second, warm: Option<&ChainState>) -> Result<(), ModelError> {
        model.state_into(t, warm, &mut self.state)?;
        self.t = t;
        let count = self.state.len() - 1;
        self.fill_boards(model, count);
        self.segments.clear();
        self.segments.extend(self.boards.chunks(SEGMENT).map(Segment::of));
        self.supers.clear();
        self.supers.extend(self.boards.chunks(SEGMENT * SUPER).map(Segment::of));
        Ok(())
    }

    /// Boards 0..count from the state: poses, twists, bounding discs.
    fn fill_boards(&mut self, model: &AnalyticModel<'_>, count: usize) {
        board_twists(&self.state, model.dragon, &mut self.twists);
        self.boards.clear();
        let st = &self.state;
        self.boards.extend((0..count).zip(&self.twists).map(|(k, tw)| {
            let pose = st.board(model.dragon, k);
            Board {
                pose,
                twist: *tw,
                radius: pose.bounding_radius(),
            }
        }));
        self.fill_discs();
    }

    /// The first `boards` boards only, at `t`, warm-started from the
    /// midpoint of `f0` and `f1` (no segments).
    fn build_partial(
        &mut self,
        model: &AnalyticModel<'_>,
        t: Second,
        boards: usize,
        f0: &Frame,
        f1: &Frame,
        guess: &mut ChainState,
    ) -> Result<(), ModelError> {
        guess.q.clear();
        guess.q.extend(
            f0.state.q[..=boards]
                .iter()
                .zip(&f1.state.q)
                .map(|(a, b)| 0.5 * (a + b)),
        );
        model.partial_state_into(t, boards, Some(guess), &mut self.state)?;
        self.t = t;
        self.fill_boards(model, boards);
        self.segments.clear();
        self.supers.clear();
        Ok(())
    }

    fn fill_discs(&mut self) {
        self.discs.clear();
        self.discs.extend(self.boards.iter().map(|b| {
            let (c, v) = (b.pose.centre, b.twist.velocity);
            [c.x, c.y, b.radius, v.x, v.y, v.norm() * b.twist.omega.abs()]
        }));
    }

    /// Smallest SAT gap over all non-neighbour pairs (brute force).
    fn min_gap(&self) -> Option<(Meter, (usize, usize))> {
        let n = self.boards.len();
        let mut best: Option<(Meter, (usize, usize))> = None;
        for a in 0..n {
            for b in a + 2..n {
                let (ba, bb) = (&self.boards[a], &self.boards[b]);
                let sep = (bb.pose.centre - ba.pose.centre).norm() - ba.radius - bb.radius;
                let g = if sep > 0.0 { sep } else { sat_gap(&ba.pose, &bb.pose) };
                if best.is_none_or(|(bg, _)| g < bg) {
                    best = Some((g, (a, b)));
                }
            }
        }
        best
    }
}

/// Whether runs `x` and `y` (segments or super-segments, as found in the
/// two frames) are apart throughout [t₀, t₁]: every board pair between them
/// has circle separation bounded below by the runs' at both ends, and closes
/// no faster than the runs' speed bound.
fn runs_apart(h: Second, x0: &Segment, y0: &Segment, x1: &Segment, y1: &Segment) -> bool {
    let sep = |x: &Segment, y: &Segment| {
        let gap = (y.centre - x.centre).norm() - x.radius - y.radius;
        // The mean velocities turn by at most `turn`·h over the interval.
        let relative = (y.velocity - x.velocity).norm() + x.spread + y.spread + TURN_ALLOWANCE * (x.turn + y.turn) * h;
        let rate = (x.speed + y.speed).min(relative);
        (gap, rate)
    };
    let (g0, r0) = sep(x0, y0);
    let (g1, r1) = sep(x1, y1);
    g0 > 0.0 && g1 > 0.0 && g0 + g1 > SAFETY * r0.max(r1) * h
}

/// Circle separation of boards a and b (m) and the relative centre speed.
fn circle(f: &Frame, a: usize, b: usize, h: Second) -> (Meter, f64) {
    let (p, q) = (&f.discs[a], &f.discs[b]);
    let sep = (q[0] - p[0]).hypot_fast(q[1] - p[1]) - p[2] - q[2];
    let relative = (q[3] - p[3]).hypot_fast(q[4] - p[4]) + TURN_ALLOWANCE * (p[5] + q[5]) * h;
    let sum = p[3].hypot_fast(p[4]) + q[3].hypot_fast(q[4]);
    (sep, relative.min(sum))
}

/// √(x² + y²) without `hypot`'s care for overflow (values here are metres
/// and metres per second).
trait HypotFast {
    fn hypot_fast(self, y: f64) -> f64;
}

impl HypotFast for f64 {
    fn hypot_fast(self, y: f64) -> f64 {
        (self * self + y * y).sqrt()
    }
}

/// The relative motion of boards a and b at one instant, from which the
/// gap along each axis and its rate bound follow.
struct PairMotion<'f> {
    pa: &'f BoardPose,
    pb: &'f BoardPose,
    ra: Meter,
    rb: Meter,
    d: Vector2<f64>,
    /// Velocity of B's centre seen from A, and of A's centre seen from B.
    w_b: Vector2<f64>,
    w_a: Vector2<f64>,
    omega_a: f64,
    omega_b: f64,
    d_omega: f64,
}

impl<'f> PairMotion<'f> {
    fn new(f: &'f Frame, a: usize, b: usize) -> Self {
        let (ba, bb) = (&f.boards[a], &f.boards[b]);
        let (ta, tb) = (&ba.twist, &bb.twist);
        Self {
            pa: &ba.pose,
            pb: &bb.pose,
            ra: ba.radius,
            rb: bb.radius,
            d: bb.pose.centre - ba.pose.centre,
            w_b: tb.velocity - ta.velocity_at(bb.pose.centre),
            w_a: ta.velocity - tb.velocity_at(ba.pose.centre),
            omega_a: ta.omega.abs(),
            omega_b: tb.omega.abs(),
            d_omega: (tb.omega - ta.omega).abs(),
        }
    }

    /// Gap g_k (m) along axis k (0, 1: A's axis and normal; 2, 3: B's) and
    /// its rate bound (m/s) for an interval of length `h`.
    fn axis(&self, k: usize, h: Second) -> (Meter, f64) {
        let perp = |v: Vector2<f64>| Vector2::new(-v.y, v.x);
        let n = match k {
            0 => self.pa.axis,
            1 => perp(self.pa.axis),
            2 => self.pb.axis,
            _ => perp(self.pb.axis),
        };
        let radius_along = |p: &BoardPose| {
            p.half_length * p.axis.dot(&n).abs() + p.half_width * (p.axis.x * n.y - p.axis.y * n.x).abs()
        };
        let gap = self.d.dot(&n).abs() - radius_along(self.pa) - radius_along(self.pb);
        let rate = if k < 2 {
            self.w_b.dot(&n).abs() + self.w_b.norm() * self.omega_a * h + self.d_omega * self.rb
        } else {
            self.w_a.dot(&n).abs() + self.w_a.norm() * self.omega_b * h + self.d_omega * self.ra
        };
        (gap, rate)
    }
}

/// What one pair does over an interval.
#[derive(Clone, Copy, Debug, PartialEq)]
enum PairOutcome {
    /// Apart throughout; carries a predicted next step (s).
    Certified { next: Second },
    /// Overlapping at the end of the interval.
    Overlaps,
    /// Not shown apart: the interval must shrink. Carries the largest gap
    /// at the end and the rate bound of the best function, to predict a
    /// step that would do.
    Uncertain { gap: Meter, rate: f64 },
}

/// Certifies pair (a, b) over [f0.t, f1.t]: by the circles, else by the
/// first axis (normals first) whose gap certifies it.
fn certify(f0: &Frame, f1: &Frame, a: usize, b: usize) -> PairOutcome {
    let h = f1.t - f0.t;
    let (s0, v0) = circle(f0, a, b, h);
    let (s1, v1) = circle(f1, a, b, h);
    let circle_next = if s1 > 0.0 { 1.8 * s1 / (SAFETY * v1) } else { 0.0 };
    let circle_ok = s0 > 0.0 && s1 > 0.0 && s0 + s1 > SAFETY * v0.max(v1) * h;
    if circle_ok && circle_next >= h {
        return PairOutcome::Certified { next: circle_next };
    }
    let (m0, m1) = (PairMotion::new(f0, a, b), PairMotion::new(f1, a, b));
    let mut gap1 = f64::NEG_INFINITY;
    let mut best = (f64::NEG_INFINITY, f64::INFINITY);
    let mut certified = circle_ok;
    let mut next = circle_next;
    for k in [1, 3, 0, 2] {
        let (g0, r0) = m0.axis(k, h);
        let (g1, r1) = m1.axis(k, h);
        gap1 = gap1.max(g1);
        let l = SAFETY * r0.max(r1);
        if g0 > 0.0 && g1 > 0.0 && g0 + g1 > l * h {
            certified = true;
        }
        if g1 > 0.0 {
            next = next.max(1.8 * g1 / (SAFETY * r1));
            if g1 * best.1 > best.0 * l {
                best = (g1, l);
            }
        }
        // Stop at the first axis that certifies and predicts a full step.
        if certified && next >= h {
            break;
        }
    }
    if certified {
        PairOutcome::Certified { next }
    } else if gap1 <= 0.0 {
        PairOutcome::Overlaps
    } else {
        PairOutcome::Uncertain {
            gap: best.0,
            rate: best.1,
        }
    }
}

/// Result of trying one interval.
enum Interval {
    /// Every pair apart throughout, or left to [`certify_pairs`] (the
    /// `hard` ones, listed, which fail or overlap but involve only early
    /// boards); the smallest predicted next step (s) of the others.
    Certified {
        next_step: Second,
        hard: Vec<(usize, usize)>,
    },
    /// Shrink the interval to at most this (s).
    Shrink(Second),
}

/// Pairs (a, b) with b below this share of the boards are resolved by
/// bisection in time on partial chains rather than by shrinking the step.
const CHEAP_SHARE: usize = 4;

/// Certifies all non-neighbour pairs over [f0.t, f1.t]: segment pairs
/// first, then the board pairs of the segment pairs not shown apart.
fn certify_all(f0: &Frame, f1: &Frame) -> Interval {
    let n = f0.boards.len();
    let cheap = n / CHEAP_SHARE;
    let h = f1.t - f0.t;
    let ns = f0.segments.len();
    let nu = f0.supers.len();
    // One row of super-segment pairs (p, p..nu): its hard pairs, shrink and
    // next step.
    let row = |p: usize| {
        let mut hard = Vec::new();
        let mut shrink = f64::INFINITY;
        let mut next_step = f64::INFINITY;
        for q in p..nu {
            if q > p + 1 && runs_apart(h, &f0.supers[p], &f0.supers[q], &f1.supers[p], &f1.supers[q]) {
                continue;
            }
            for s in p * SUPER..((p + 1) * SUPER).min(ns) {
                for u in (q * SUPER).max(s)..((q + 1) * SUPER).min(ns) {
                    if u > s + 1 && runs_apart(h, &f0.segments[s], &f0.segments[u], &f1.segments[s], &f1.segments[u]) {
                        continue;
                    }
                    for a in s * SEGMENT..((s + 1) * SEGMENT).min(n) {
                        for b in (u * SEGMENT).max(a + 2)..((u + 1) * SEGMENT).min(n) {
                            match certify(f0, f1, a, b) {
                                PairOutcome::Certified { next } => {
                                    if b >= cheap {
                                        next_step = next_step.min(next);
                                    }
                                }
                                PairOutcome::Overlaps => hard.push((a, b)),
                                PairOutcome::Uncertain { .. } if b < cheap => hard.push((a, b)),
                                PairOutcome::Uncertain { gap, rate } => {
                                    // Interval on which 2·gap > rate·h would hold.
                                    shrink = shrink.min((1.8 * gap / rate).clamp(0.125 * h, 0.5 * h));
                                }
                            }
                        }
                    }
                }
            }
        }
        (hard, shrink, next_step)
    };
    let (hard, shrink, next_step) = (0..nu).into_par_iter().map(row).reduce(
        || (Vec::new(), f64::INFINITY, f64::INFINITY),
        |mut x, y| {
            x.0.extend(y.0);
            (x.0, x.1.min(y.1), x.2.min(y.2))
        },
    );
    if shrink.is_finite() {
        return Interval::Shrink(shrink);
    }
    Interval::Certified { next_step, hard }
}

/// What [`certify_pairs`] found.
enum PairsResult {
    /// Apart throughout.
    Apart,
    /// The earliest contact among the pairs: time (s) and pair.
    Contact(Second, (usize, usize)),
    /// Gave up (a root search failed): shrink the step.
    Unresolved,
}

/// Certifies `pairs` over [f0.t, f1.t], bisecting the interval where they
/// are not shown apart, on chains solved only as far as the pairs need.
/// Pairs overlapping at the end while the rest are apart are solved for the
/// root of their gap by Brent's method.
fn certify_pairs(
    model: &AnalyticModel<'_>,
    f0: &Frame,
    f1: &Frame,
    pairs: &[(usize, usize)],
    tol: Second,
) -> Result<PairsResult, ModelError> {
    let mut hard = Vec::new();
    let mut overlapping = Vec::new();
    for &(a, b) in pairs {
        match certify(f0, f1, a, b) {
            PairOutcome::Certified { .. } => {}
            PairOutcome::Overlaps => overlapping.push((a, b)),
            PairOutcome::Uncertain { .. } => hard.push((a, b)),
        }
    }
    let h = f1.t - f0.t;
    if hard.is_empty() || h <= tol {
        if overlapping.is_empty() {
            // Apart, or touching without overlap within the time accuracy.
            return Ok(PairsResult::Apart);
        }
        return Ok(match earliest_root(model, &overlapping, f0.t, f1.t, &f0.state, tol)? {
            Some((t, pair)) => PairsResult::Contact(t, pair),
            None => PairsResult::Unresolved,
        });
    }
    hard.extend_from_slice(&overlapping);
    let boards = hard.iter().map(|p| p.1).max().unwrap_or(0) + 1;
    let mut mid = Frame::new();
    let mut guess = ChainState::default();
    mid.build_partial(model, f0.t + 0.5 * h, boards, f0, f1, &mut guess)?;
    match certify_pairs(model, f0, &mid, &hard, tol)? {
        PairsResult::Apart => certify_pairs(model, &mid, f1, &hard, tol),
        other => Ok(other),
    }
}

/// Gap of boards (a, b) at time t (only the handles up to b+1 are solved).
fn pair_gap_at(
    model: &AnalyticModel<'_>,
    t: Second,
    a: usize,
    b: usize,
    warm: &ChainState,
    scratch: &mut ChainState,
) -> Result<Meter, ModelError> {
    let warm_part = ChainState {
        q: warm.q[..b + 2].to_vec(),
        ..ChainState::default()
    };
    model.partial_state_into(t, b + 1, Some(&warm_part), scratch)?;
    Ok(sat_gap(
        &scratch.board(model.dragon, a),
        &scratch.board(model.dragon, b),
    ))
}

/// A contact time (s) and its pair of boards.
type Root = (Second, (usize, usize));

/// Earliest zero of the gap of each listed pair within `[t_lo, t_hi]`, where
/// each pair is apart at `t_lo` and overlapping at `t_hi`.
fn earliest_root(
    model: &AnalyticModel<'_>,
    pairs: &[(usize, usize)],
    t_lo: Second,
    t_hi: Second,
    warm: &ChainState,
    tol: Second,
) -> Result<Option<Root>, ModelError> {
    let mut best: Option<Root> = None;
    let mut scratch = ChainState::default();
    for &(a, b) in pairs {
        let mut err = None;
        let root = brent(
            |t| match pair_gap_at(model, t, a, b, warm, &mut scratch) {
                Ok(g) => g,
                Err(e) => {
                    err = Some(e);
                    f64::NAN
                }
            },
            t_lo,
            t_hi,
            Tolerance::absolute(tol),
        );
        if let Some(e) = err {
            return Err(e);
        }
        if let Ok(t) = root {
            if best.is_none_or(|(bt, _)| t < bt) {
                best = Some((t, (a, b)));
            }
        }
    }
    Ok(best)
}

/// The first instant in `[opts.t_start, opts.t_end]` at which two
/// non-neighbouring boards touch, or `None` if they never do.
pub fn first_contact(model: &AnalyticModel<'_>, opts: ContactOptions) -> Result<Option<Contact>, ModelError> {
    let mut cur = Frame::new();
    let mut next = Frame::new();
    let mut prev_state = ChainState::default();
    let mut guess = ChainState::default();
    let mut t = opts.t_start;
    cur.build(model, t, None)?;
    if let Some((_, boards)) = cur.min_gap().filter(|m| m.0 <= 0.0) {
        return Ok(Some(Contact {
            time: t,
            boards,
            at_start: true,
            state: cur.state.clone(),
            steps: 0,
        }));
    }
    let mut h = opts.max_step;
    let mut have_prev = false;
    for steps in 0..opts.max_steps {
        if t >= opts.t_end {
            return Ok(None);
        }
        h = h.min(opts.t_end - t).min(opts.max_step);
        let mut certified = None;
        for _ in 0..200 {
            let t_new = t + h;
            let warm = if have_prev {
                super::model::extrapolate(&prev_state, &cur.state, t_new, &mut guess);
                &guess
            } else {
                &cur.state
            };
            next.build(model, t_new, Some(warm))?;
            match certify_all(&cur, &next) {
                Interval::Certified { next_step, hard } => {
                    if hard.is_empty() {
                        certified = Some(next_step);
                        break;
                    }
                    match certify_pairs(model, &cur, &next, &hard, opts.time_tol)? {
                        PairsResult::Apart => {
                            certified = Some(next_step);
                            break;
                        }
                        PairsResult::Contact(time, boards) => {
                            let mut state = ChainState::default();
                            model.state_into(time, Some(&cur.state), &mut state)?;
                            return Ok(Some(Contact {
                                time,
                                boards,
                                at_start: false,
                                state,
                                steps,
                            }));
                        }
                        PairsResult::Unresolved => h *= 0.5,
                    }
                }
                Interval::Shrink(to) => {
                    if h <= opts.time_tol {
                        // Down to the time accuracy: accept.
                        certified = Some(opts.time_tol);
                        break;
                    }
                    h = to.min(0.5 * h).max(0.5 * opts.time_tol);
                }
            }
        }
        let Some(next_step) = certified else {
            break;
        };
        let h_next = (GROWTH * h).min(next_step);
        std::mem::swap(&mut cur, &mut next);
        std::mem::swap(&mut prev_state, &mut next.state);
        have_prev = true;
        t = cur.t;
        h = h_next;
    }
    Err(ModelError::Chain {
        t,
        source: crate::chain::ChainError::NoRoot {
            handle: 0,
            ahead: 0,
            spacing: 0.0,
        },
    })
}

/// Smallest gap (m) over all non-neighbour pairs at the states given.
pub fn min_separation(model: &AnalyticModel<'_>, st: &ChainState, margin: Meter) -> Option<PairGap> {
    let mut ps = Vec::new();
    poses(model, st, &mut ps);
    let mut pairs = Vec::new();
    broad_phase(&ps, margin, &mut pairs);
    pairs
        .iter()
        .map(|&(a, b)| PairGap {
            t: st.t,
            gap: sat_gap(&ps[a], &ps[b]),
            boards: (a, b),
        })
        .min_by(|x, y| x.gap.total_cmp(&y.gap))
}
