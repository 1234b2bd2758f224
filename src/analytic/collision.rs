//! The time of first contact between two boards of the dragon.
//!
//! Only boards that are not neighbours can collide. The search walks the
//! time line in intervals, certifying each with [`super::certify`]: every
//! non-neighbour pair is shown apart throughout the interval, either
//! because the discs the boards stay in over the interval do not meet (the
//! broad phase, [`super::broad_phase`], linear in the number of boards) or
//! by a pair's own certificate. An interval with a pair not shown apart is
//! halved when that pair involves a late board; pairs of early boards
//! (b < n/4: the head's, which is where contact comes) are instead resolved
//! by bisecting the interval on chains solved only up to those boards. So
//! no contact window is skipped, however short, and no fixed time grid is
//! used. A pair that overlaps at the end of an interval on which every
//! other pair is apart has its root found by Brent's method to `time_tol`.
//!
//! Once every board has moved up to where the board ahead of it started,
//! only the pairs [`super::shift`] calls direct are certified: for the
//! contest's dragon, those of the head and of body 1.

use super::broad_phase::{Disc, DiscGrid};
use super::certify::{advances_bounded, certify, swept_disc, PairOutcome};
use super::frame::Frame;
use super::separation::smallest_gap;
use super::shift::{moving_forward, ShiftSymmetry};
use super::{AnalyticModel, ModelError};
use crate::chain::ChainState;
use crate::dragon::{sat_gap, BoardPose};
use crate::numeric::{try_brent, Tolerance};
use crate::units::{Meter, Second};
use rayon::prelude::*;

/// Settings of the contact search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactOptions {
    /// Start of the search (s).
    pub t_start: Second,
    /// End of the search (s).
    pub t_end: Second,
    /// Largest certified interval (s) (default: `2.0`).
    pub max_step: Second,
    /// Accuracy of the contact time (s) (default: `1e-11`).
    pub time_tol: Second,
    /// Cap on intervals tried, certified or shortened and tried again
    /// (default: `1_000_000`); reaching it is [`ModelError::SearchLimit`].
    /// Each try is one chain placement and the certification of the pairs
    /// near, so this bounds the search's work.
    pub max_steps: usize,
    /// Whether to certify only the pairs the chain's shift symmetry leaves,
    /// once it applies (default: `true`); see the `shift` module. Off, every
    /// pair is certified on every interval: the same answer, more slowly.
    pub shift_symmetry: bool,
}

impl Default for ContactOptions {
    fn default() -> Self {
        Self {
            t_start: 0.0,
            t_end: f64::INFINITY,
            max_step: 2.0,
            time_tol: 1e-11,
            max_steps: 1_000_000,
            shift_symmetry: true,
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

/// Growth of the step from one certified interval to the next.
const GROWTH: f64 = 2.0;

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
    /// The handles' motion at the interval's ends does not bound their
    /// motion inside ([`advances_bounded`], [`swept_disc`]): shrink, and give
    /// up at the time accuracy.
    Unbounded,
}

/// Pairs (a, b) with b below this share of the boards are resolved by
/// bisection in time on partial chains rather than by shrinking the step.
const CHEAP_SHARE: usize = 4;

/// Boards per parallel task of [`certify_all`].
const CHUNK: usize = 32;

/// Which pairs an interval must certify.
#[derive(Clone, Copy, Debug)]
enum PairSet<'s> {
    /// Every non-neighbour pair.
    All,
    /// Only the pairs the shift symmetry leaves ([`ShiftSymmetry`]).
    Direct(&'s ShiftSymmetry),
}

/// Direct pairs are enumerated one by one when there are at most this many
/// per board; beyond, the grid finds candidates and the others are skipped.
const DIRECT_PER_BOARD: usize = 8;

/// What the pairs of one interval (or part of it) came to.
#[derive(Debug)]
struct Tally {
    /// Pairs left to [`certify_pairs`].
    hard: Vec<(usize, usize)>,
    /// Shrink the interval to at most this (s), if finite.
    shrink: Second,
    /// Smallest predicted next step (s).
    next_step: Second,
}

impl Tally {
    fn new() -> Self {
        Self {
            hard: Vec::new(),
            shrink: f64::INFINITY,
            next_step: f64::INFINITY,
        }
    }

    fn merge(mut self, other: Tally) -> Tally {
        self.hard.extend(other.hard);
        self.shrink = self.shrink.min(other.shrink);
        self.next_step = self.next_step.min(other.next_step);
        self
    }

    /// Certifies pair (a, b) over [f0.t, f1.t] and records the outcome;
    /// pairs of early boards (b < `cheap`) that fail are left to bisection.
    fn pair(&mut self, f0: &Frame, f1: &Frame, a: usize, b: usize, cheap: usize) {
        let h = f1.t - f0.t;
        match certify(f0, f1, a, b) {
            PairOutcome::Certified { next } => {
                if b >= cheap {
                    self.next_step = self.next_step.min(next);
                }
            }
            PairOutcome::Overlaps => self.hard.push((a, b)),
            PairOutcome::Uncertain { .. } if b < cheap => self.hard.push((a, b)),
            PairOutcome::Uncertain { gap, rate } => {
                // Interval on which 2·gap > rate·h would hold.
                self.shrink = self.shrink.min((1.8 * gap / rate).clamp(0.125 * h, 0.5 * h));
            }
        }
    }
}

/// Certifies the non-neighbour pairs of `set` over [f0.t, f1.t]: those
/// whose swept discs meet, each by its own certificate; the rest are apart
/// because their discs are. `grid` is scratch space.
fn certify_all(f0: &Frame, f1: &Frame, set: PairSet<'_>, grid: &mut DiscGrid) -> Interval {
    let n = f0.boards.len();
    let cheap = n / CHEAP_SHARE;
    if !advances_bounded(f0, f1) {
        return Interval::Unbounded;
    }
    let Some(discs) = (0..n).map(|k| swept_disc(f0, f1, k)).collect::<Option<Vec<Disc>>>() else {
        return Interval::Unbounded;
    };
    let tally = match set {
        PairSet::Direct(sym) if sym.direct_count() <= DIRECT_PER_BOARD * n => {
            let mut tally = Tally::new();
            for b in 2..n {
                sym.direct_fronts(b, |a| {
                    if discs[a].meets(&discs[b]) {
                        tally.pair(f0, f1, a, b, cheap);
                    }
                });
            }
            tally
        }
        _ => {
            grid.rebuild(discs.iter().copied(), 0.0);
            let grid = &*grid;
            // Boards a in one chunk against their partners.
            let chunk = |c: usize| {
                let mut tally = Tally::new();
                for a in c * CHUNK..((c + 1) * CHUNK).min(n) {
                    grid.for_each_partner(a, 2, |b| {
                        if let PairSet::Direct(sym) = set {
                            if !sym.is_direct(a, b) {
                                return;
                            }
                        }
                        tally.pair(f0, f1, a, b, cheap);
                    });
                }
                tally
            };
            (0..n.div_ceil(CHUNK))
                .into_par_iter()
                .map(chunk)
                .reduce(Tally::new, Tally::merge)
        }
    };
    if tally.shrink.is_finite() {
        return Interval::Shrink(tally.shrink);
    }
    let mut hard = tally.hard;
    // The same order for any number of threads.
    hard.sort_unstable();
    Interval::Certified {
        next_step: tally.next_step,
        hard,
    }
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
    let mut mid = Frame::default();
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
        // Already touching at the start of the bracket (a pair accepted
        // while grazing, to the time accuracy): the contact is there.
        if pair_gap_at(model, t_lo, a, b, warm, &mut scratch)? <= 0.0 {
            if best.is_none_or(|(bt, _)| t_lo < bt) {
                best = Some((t_lo, (a, b)));
            }
            continue;
        }
        let root = try_brent(
            |t| pair_gap_at(model, t, a, b, warm, &mut scratch),
            t_lo,
            t_hi,
            Tolerance::absolute(tol),
        )?;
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
    let mut search = Search {
        model,
        opts,
        cur: Frame::default(),
        next: Frame::default(),
        grid: DiscGrid::default(),
        prev_state: ChainState::default(),
        guess: ChainState::default(),
        have_prev: false,
        symmetry: ShiftSymmetry::new(model.dragon),
        // Shift symmetry: usable while every handle moves forward, from the
        // moment every board has reached where the board ahead of it started.
        forward: opts.shift_symmetry && model.head.constant_speed().is_some_and(|v| v > 0.0),
        window_passed: false,
        steps: 0,
        tries: 0,
    };
    search.cur.build(model, opts.t_start, None)?;
    if let Some(c) = search.contact_at_start() {
        return Ok(Some(c));
    }
    let start_state = search.cur.state.clone();
    let mut t = opts.t_start;
    let mut h = opts.max_step;
    loop {
        if t >= opts.t_end {
            return Ok(None);
        }
        h = h.min(opts.t_end - t).min(opts.max_step);
        let next_step = match search.step(t, &mut h)? {
            Some(StepOutcome::Apart(next_step)) => next_step,
            Some(StepOutcome::Contact(c)) => return Ok(Some(c)),
            // 200 tries did not certify the interval: the motion is too
            // irregular here, whatever the work left.
            None => return Err(ModelError::SearchStalled { t, steps: search.steps }),
        };
        let h_next = (GROWTH * h).min(next_step);
        std::mem::swap(&mut search.cur, &mut search.next);
        std::mem::swap(&mut search.prev_state, &mut search.next.state);
        search.have_prev = true;
        t = search.cur.t;
        h = h_next;
        search.window_passed = search.window_passed || search.symmetry.window_passed(&start_state, &search.cur.state);
        search.steps += 1;
    }
}

/// What one step of the search found.
enum StepOutcome {
    /// Every pair stays apart over the step; the next step may be this
    /// long (s).
    Apart(Second),
    /// Two boards touch within it.
    Contact(Contact),
}

/// The contact search between two frames: the frame it stands at, the one
/// it tries, and what it reuses from step to step.
struct Search<'m, 'a> {
    model: &'m AnalyticModel<'a>,
    opts: ContactOptions,
    cur: Frame,
    next: Frame,
    grid: DiscGrid,
    prev_state: ChainState,
    guess: ChainState,
    have_prev: bool,
    symmetry: ShiftSymmetry,
    forward: bool,
    window_passed: bool,
    /// Intervals certified.
    steps: usize,
    /// Intervals tried (each a chain placement at its end and the
    /// certification of the pairs near): the work [`ContactOptions::max_steps`]
    /// bounds.
    tries: usize,
}

impl Search<'_, '_> {
    /// A contact already at the start (a margin of a micrometre keeps
    /// circles that just touch).
    fn contact_at_start(&mut self) -> Option<Contact> {
        let start_poses: Vec<BoardPose> = self.cur.boards.iter().map(|b| b.pose).collect();
        let (_, boards) = smallest_gap(&start_poses, 1e-6, &mut self.grid).filter(|m| m.0 <= 0.0)?;
        Some(Contact {
            time: self.cur.t,
            boards,
            at_start: true,
            state: self.cur.state.clone(),
            steps: 0,
        })
    }

    /// One step from `t` (s) of at most `h` (s), shortened until it is
    /// certified (`h` is left at the length taken); `None` when 200
    /// shortenings did not get there.
    fn step(&mut self, t: Second, h: &mut Second) -> Result<Option<StepOutcome>, ModelError> {
        let (model, opts) = (self.model, self.opts);
        for _ in 0..200 {
            if self.tries >= opts.max_steps {
                return Err(ModelError::SearchLimit { t, steps: self.steps });
            }
            self.tries += 1;
            let t_new = t + *h;
            let warm = if self.have_prev {
                super::model::extrapolate(&self.prev_state, &self.cur.state, t_new, &mut self.guess);
                &self.guess
            } else {
                &self.cur.state
            };
            self.next.build(model, t_new, Some(warm))?;
            self.forward = self.forward && moving_forward(&self.cur.state, &self.next.state);
            let set = if self.forward && self.window_passed {
                PairSet::Direct(&self.symmetry)
            } else {
                PairSet::All
            };
            match certify_all(&self.cur, &self.next, set, &mut self.grid) {
                Interval::Certified { next_step, hard } => {
                    if hard.is_empty() {
                        return Ok(Some(StepOutcome::Apart(next_step)));
                    }
                    match certify_pairs(model, &self.cur, &self.next, &hard, opts.time_tol)? {
                        PairsResult::Apart => return Ok(Some(StepOutcome::Apart(next_step))),
                        PairsResult::Contact(time, boards) => {
                            let mut state = ChainState::default();
                            model.state_into(time, Some(&self.cur.state), &mut state)?;
                            return Ok(Some(StepOutcome::Contact(Contact {
                                time,
                                boards,
                                at_start: false,
                                state,
                                steps: self.steps,
                            })));
                        }
                        PairsResult::Unresolved => *h *= 0.5,
                    }
                }
                Interval::Unbounded => {
                    if *h <= opts.time_tol {
                        return Err(ModelError::SearchStalled { t, steps: self.steps });
                    }
                    *h = (0.5 * *h).max(0.5 * opts.time_tol);
                }
                Interval::Shrink(to) => {
                    if *h <= opts.time_tol {
                        // Down to the time accuracy: accept.
                        return Ok(Some(StepOutcome::Apart(opts.time_tol)));
                    }
                    *h = to.min(0.5 * *h).max(0.5 * opts.time_tol);
                }
            }
        }
        Ok(None)
    }
}
