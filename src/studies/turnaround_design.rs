//! The turnaround designer: over the S-curve family, the design with the
//! least passage time under a handle speed limit that is collision-free over
//! the whole passage and that the chain can follow (issue 16).
//!
//! **The family.** Every S-curve of [`SCurve::design`] keeps every tangency
//! (to the coil-in spiral at the entry P₁, between the arcs, to the coil-out
//! spiral at the exit P₂ = −P₁). Two numbers choose one: the entry radius
//! r = |P₁| (m, on the coil-in spiral, inside the turnaround circle) and the
//! radius ratio k = R₁/R₂. The S-curve's length L depends on r alone (see
//! [`crate::path::SCurve`]); k only shares R₁ + R₂ between the arcs. The
//! optimiser works in normalised coordinates u = (r − r_lo)/(r_hi − r_lo)
//! and w = ln(k/k_lo)/ln(k_hi/k_lo), both in [0, 1].
//!
//! **The passage of a design.** The head goes from arc length
//! s = −`lead` (m before the S-curve starts) to s = L + `trail` (m after it
//! ends), s = 0 at the S-curve's start; with the default 100 m each way the
//! head travels L + 200 m. The contest's question 5 scene (head from
//! −100 m to +100 m) is the contest design's passage with `trail` = 100 − L.
//!
//! **Feasible.** A design is feasible when (1) the S-curve stays inside the
//! turnaround circle, (2) the chain can follow it over the passage: every
//! handle can be placed at every instant and the 1 s table of the whole chain
//! passes [`check_continuity`] (no handle jumps, walks back, or has an
//! unbounded speed: an arc tighter than about half a handle spacing makes a
//! chord tangent to the path), and (3) no two boards touch over the passage:
//! the smallest gap of [`window_clearance`] is > 0.
//!
//! **The objective** is the least passage time under the limit, computed by
//! one function, [`passage_time`]: the time-optimal head speed profile of
//! [`fastest_passage()`] over the design's passage (the head as fast as
//! 2 m/s / max_i r_i(s) allows at each s, or the forward–backward profile
//! under an acceleration limit). The constant-speed time of the same
//! passage is reported beside it.
//!
//! **Method.** A coarse grid (`start_grid`) over (u, w) finds the best
//! feasible start; Nelder–Mead (the `argmin` crate) minimises the passage
//! time from there, an infeasible or out-of-bounds design costing
//! [`INFEASIBLE_COST`] (an extreme barrier: the simplex contracts away from
//! it); then Brent's method along each coordinate in turn
//! ([`crate::numeric::try_brent_min`]) polishes the answer on the barrier's
//! edge, where a simplex converges slowly. Guarantee: a local minimum of the
//! passage time over the feasible family to about `x_tol` in normalised
//! coordinates, at least as good as every grid point (the grid's best is the
//! start, and every step only accepts improvements). Not a certificate of
//! the global minimum: the test compares it with a finer grid.
//!
//! **The binding constraint** is found by probing the optimum `probe_step`
//! (normalised) either way along each coordinate: a probe outside the bounds
//! names the bound, an infeasible probe names what failed there; if every
//! probe is feasible and no cheaper, the passage time has an interior
//! minimum and nothing binds.
//!
//! **The front.** For `front_samples` entry radii across the bounds (so
//! S-curve lengths), the best ratio by Brent's method: S-curve length
//! against least passage time against the smallest clearance of that design.

use super::clearance::{window_clearance, ClearanceOptions};
use super::turnaround::turnaround_model;
use super::{fastest_passage, PassageOptions, StudyError};
use crate::analytic::{check_continuity, ContinuityOptions, ModelError};
use crate::dragon::DragonSpec;
use crate::numeric::{try_brent_min, Tolerance};
use crate::path::{SCurve, TurnaroundSpec};
use crate::units::{Meter, MeterPerSecond, Second};
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;
use std::cell::RefCell;

/// The cost (s) of an infeasible or out-of-bounds design to the optimiser:
/// far above any passage time the family can have.
pub const INFEASIBLE_COST: Second = 1e9;

/// Settings of the designer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnaroundDesignOptions {
    /// Coil-in pitch (m) (default: `1.7`).
    pub pitch: Meter,
    /// Turnaround circle radius (m) (default: `4.5`).
    pub circle_radius: Meter,
    /// Bounds (m) of the entry radius (default: `(2.5, 4.5)`).
    pub entry_radius: (Meter, Meter),
    /// Bounds of the radius ratio k = R₁/R₂ (default: `(0.5, 4.0)`).
    pub ratio: (f64, f64),
    /// Largest speed of any handle (m/s) (default: `2.0`).
    pub speed_limit: MeterPerSecond,
    /// Largest head speed (m/s), if any (default: `None`).
    pub head_speed_limit: Option<MeterPerSecond>,
    /// Largest head acceleration (m/s²), if any (default: `None`).
    pub head_accel_limit: Option<f64>,
    /// Arc length (m) of the passage before the S-curve starts (default: `100.0`).
    pub lead: Meter,
    /// Arc length (m) of the passage after the S-curve ends (default: `100.0`).
    pub trail: Meter,
    /// Points of the starting grid along (entry radius, ratio) (default: `(4, 4)`).
    pub start_grid: (usize, usize),
    /// Accuracy of the optimum's polish in normalised coordinates (default:
    /// `2e-4`: 0.4 mm of entry radius and 0.04 % of ratio over the default
    /// bounds; the passage time has kinks where two handles' peaks cross,
    /// and its minimum can sit on one).
    pub x_tol: f64,
    /// Nelder–Mead stops when the simplex's passage times spread less than
    /// this (s) (default: `1e-5`; passage times are good to 1e-6 s).
    pub f_tol: Second,
    /// Largest number of Nelder–Mead iterations (default: `60`).
    pub max_iters: u64,
    /// Step (normalised) of the probes that name the binding constraint
    /// (default: `2e-3`).
    pub probe_step: f64,
    /// Entry radii sampled for the front (default: `7`; 0 for no front).
    pub front_samples: usize,
    /// Settings of each design's clearance scan (default: [`ClearanceOptions::default`]).
    pub clearance: ClearanceOptions,
}

impl Default for TurnaroundDesignOptions {
    fn default() -> Self {
        Self {
            pitch: 1.7,
            circle_radius: 4.5,
            entry_radius: (2.5, 4.5),
            ratio: (0.5, 4.0),
            speed_limit: 2.0,
            head_speed_limit: None,
            head_accel_limit: None,
            lead: 100.0,
            trail: 100.0,
            start_grid: (4, 4),
            x_tol: 2e-4,
            f_tol: 1e-5,
            max_iters: 60,
            probe_step: 2e-3,
            front_samples: 7,
            clearance: ClearanceOptions::default(),
        }
    }
}

impl TurnaroundDesignOptions {
    /// The design at normalised coordinates (u, w): (entry radius (m), ratio).
    pub fn design_at(&self, u: f64, w: f64) -> (Meter, f64) {
        let (r_lo, r_hi) = self.entry_radius;
        let (k_lo, k_hi) = self.ratio;
        (r_lo + u * (r_hi - r_lo), k_lo * (k_hi / k_lo).powf(w))
    }
    /// The normalised coordinates (u, w) of a design.
    pub fn coords_of(&self, entry_radius: Meter, ratio: f64) -> (f64, f64) {
        let (r_lo, r_hi) = self.entry_radius;
        let (k_lo, k_hi) = self.ratio;
        let u = if r_hi > r_lo {
            (entry_radius - r_lo) / (r_hi - r_lo)
        } else {
            0.0
        };
        let w = if k_hi > k_lo {
            (ratio / k_lo).ln() / (k_hi / k_lo).ln()
        } else {
            0.0
        };
        (u, w)
    }
}

/// What keeps a design out of the feasible set, or `Feasible`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DesignVerdict {
    /// Inside the circle, followable, collision-free.
    Feasible,
    /// The S-curve leaves the turnaround circle: its farthest point (m).
    OutsideCircle(Meter),
    /// The chain cannot follow: the time (s, head at 1 m/s, t = s) and
    /// handle where a handle jumps, walks back or cannot be placed.
    NotFollowable(Second, usize),
    /// Two boards touch: the smallest gap (m, ≤ 0).
    Collision(Meter),
}

impl DesignVerdict {
    /// A short word for tables: `feasible`, `outside_circle`,
    /// `not_followable`, `collision`.
    pub fn word(&self) -> &'static str {
        match self {
            DesignVerdict::Feasible => "feasible",
            DesignVerdict::OutsideCircle(_) => "outside_circle",
            DesignVerdict::NotFollowable(..) => "not_followable",
            DesignVerdict::Collision(_) => "collision",
        }
    }
}

/// The passage time of a design, from [`passage_time`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PassageTime {
    /// The least passage time (s) under the limits.
    pub time: Second,
    /// The passage time (s) at the largest constant head speed.
    pub constant_speed_time: Second,
    /// The largest constant head speed (m/s).
    pub constant_head_speed: MeterPerSecond,
}

/// One design evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DesignPoint {
    /// Entry radius (m).
    pub entry_radius: Meter,
    /// Ratio k = R₁/R₂.
    pub ratio: f64,
    /// Arc radii (R₁, R₂) (m).
    pub radii: [Meter; 2],
    /// S-curve length L (m).
    pub length: Meter,
    /// The passage: head arc lengths (m) from and to (−lead, L + trail).
    pub passage: (Meter, Meter),
    /// Feasible, or why not.
    pub verdict: DesignVerdict,
    /// Smallest board gap over the passage (m, capped at the clearance
    /// scan's broad-phase margin), its time (s, head at 1 m/s) and boards
    /// (0-based); `None` when the chain cannot follow the design.
    pub min_gap: Option<(Meter, Second, (usize, usize))>,
    /// The passage time; `None` unless feasible.
    pub passage_time: Option<PassageTime>,
}

impl DesignPoint {
    /// What the optimiser minimises (s): the passage time, or
    /// [`INFEASIBLE_COST`].
    pub fn cost(&self) -> Second {
        self.passage_time.map_or(INFEASIBLE_COST, |p| p.time)
    }
    /// Whether the design is feasible.
    pub fn feasible(&self) -> bool {
        self.verdict == DesignVerdict::Feasible
    }
}

/// What binds the optimum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Binding {
    /// Nothing: the passage time has an interior minimum.
    Interior,
    /// A bound of the family: the field (`entry_radius` or `ratio`) and
    /// whether it is the upper one.
    FamilyBound(&'static str, bool),
    /// The turnaround circle: the entry point on it (the entry radius's
    /// upper bound is the circle's radius), or the S-curve would leave it.
    Circle,
    /// Past it the chain cannot follow (a handle would jump).
    Followability,
    /// Past it two boards would touch.
    Clearance,
}

impl Binding {
    /// The binding constraint in words.
    pub fn describe(&self) -> String {
        match self {
            Binding::Interior => "none: the passage time has an interior minimum".into(),
            Binding::FamilyBound(field, upper) => {
                format!(
                    "the family's {} bound of `{field}`",
                    if *upper { "upper" } else { "lower" }
                )
            }
            Binding::Circle => {
                "the turnaround circle (the entry on it; a larger entry radius or another ratio leaves it)".into()
            }
            Binding::Followability => "followability (past it a handle jumps: a chord tangent to an arc)".into(),
            Binding::Clearance => "clearance (past it two boards touch)".into(),
        }
    }
}

/// The designer's answer.
#[derive(Clone, Debug, PartialEq)]
pub struct TurnaroundDesign {
    /// The best design found.
    pub optimum: DesignPoint,
    /// What binds it.
    pub binding: Binding,
    /// The probes that named it: (coordinate 0 = entry radius, 1 = ratio;
    /// step sign; the probe), `None` for a probe outside the bounds.
    pub probes: Vec<(usize, f64, Option<DesignPoint>)>,
    /// The contest's design (entry on the circle, ratio 2) under the same passage definition.
    pub contest: DesignPoint,
    /// The starting grid, entry radius outer, ratio inner.
    pub grid: Vec<DesignPoint>,
    /// The front: per sampled entry radius, the best ratio found.
    pub front: Vec<DesignPoint>,
    /// Designs evaluated in all (grid, optimiser, probes, front, contest).
    pub evaluations: usize,
    /// Nelder–Mead iterations run.
    pub iterations: u64,
}

/// The objective: the least time (s) for the head to go from `passage.0` to
/// `passage.1` (m) on the S-curve `sc`'s path with every handle at or under
/// `opts.speed_limit` (and the head under its own speed and acceleration
/// limits, if any): the [`fastest_passage()`] study, its grid and tolerances
/// at their defaults.
pub fn passage_time(
    dragon: &DragonSpec,
    sc: &SCurve,
    passage: (Meter, Meter),
    opts: &TurnaroundDesignOptions,
) -> Result<PassageTime, StudyError> {
    let path = sc.path()?;
    let r = fastest_passage(
        dragon,
        &path,
        &PassageOptions {
            from: passage.0,
            to: passage.1,
            speed_limit: opts.speed_limit,
            head_speed_limit: opts.head_speed_limit,
            head_accel_limit: opts.head_accel_limit,
            // A turnaround: handles behind the first on the coil-in spiral are slower than it.
            coil_in_end: Some(0.0),
            ..PassageOptions::default()
        },
    )?;
    Ok(PassageTime {
        time: r.min_passage_time,
        constant_speed_time: r.constant_speed_time,
        constant_head_speed: r.constant_speed,
    })
}

/// Evaluates the design (entry radius (m), ratio) against `opts`: its
/// S-curve, feasibility (see the module docs) and, if feasible, its passage
/// time. An S-curve that cannot be built (a bad bound) is an error; a chain
/// that cannot be placed is a verdict.
pub fn evaluate_design(
    dragon: &DragonSpec,
    opts: &TurnaroundDesignOptions,
    entry_radius: Meter,
    ratio: f64,
) -> Result<DesignPoint, StudyError> {
    let sc = SCurve::design(TurnaroundSpec {
        pitch: opts.pitch,
        circle_radius: opts.circle_radius,
        ratio,
        entry_radius: Some(entry_radius),
    })?;
    let length = sc.length();
    let passage = (-opts.lead, length + opts.trail);
    let mut point = DesignPoint {
        entry_radius,
        ratio,
        radii: sc.radii(),
        length,
        passage,
        verdict: DesignVerdict::Feasible,
        min_gap: None,
        passage_time: None,
    };
    let far = sc.max_distance_from_centre();
    if far > opts.circle_radius * (1.0 + 1e-12) {
        point.verdict = DesignVerdict::OutsideCircle(far);
        return Ok(point);
    }
    let path = sc.path()?;
    // Head at 1 m/s with s = 0 at t = 0: time (s) and head arc length (m) agree.
    let model = turnaround_model(&path, dragon, 1.0);
    if let Some(stuck) = not_followable(&model, passage)? {
        point.verdict = DesignVerdict::NotFollowable(stuck.0, stuck.1);
        return Ok(point);
    }
    let c = window_clearance(&model, passage, dragon.board_count(), &opts.clearance)?;
    point.min_gap = Some((c.min_gap, c.time, c.boards));
    if c.min_gap <= 0.0 {
        point.verdict = DesignVerdict::Collision(c.min_gap);
        return Ok(point);
    }
    match passage_time(dragon, &sc, passage, opts) {
        Ok(p) => point.passage_time = Some(p),
        // The passage study checks the chain's continuity too (its own table).
        Err(StudyError::Discontinuous(d)) => point.verdict = DesignVerdict::NotFollowable(d.time(), d.handle()),
        Err(StudyError::Model(ModelError::Chain { t, source })) => {
            point.verdict = DesignVerdict::NotFollowable(t, chain_handle(&source))
        }
        Err(e) => return Err(e),
    }
    Ok(point)
}

/// Where the chain cannot follow the path over `passage` (head arc lengths,
/// m, = times, s, at 1 m/s): the first time and handle of a jump, a handle
/// walking back, or a chain that cannot be placed; `None` if it can follow.
fn not_followable(
    model: &crate::analytic::AnalyticModel<'_>,
    (t_lo, t_hi): (Second, Second),
) -> Result<Option<(Second, usize)>, StudyError> {
    let m = ((t_hi - t_lo).ceil().max(1.0)) as usize;
    let times: Vec<Second> = (0..=m).map(|k| t_lo + (t_hi - t_lo) * k as f64 / m as f64).collect();
    let table = match model.trajectory(&times) {
        Ok(table) => table,
        Err(ModelError::Chain { t, source }) => return Ok(Some((t, chain_handle(&source)))),
        Err(e) => return Err(e.into()),
    };
    match check_continuity(model, &table, &ContinuityOptions::default()) {
        Ok(found) => Ok(found.map(|d| (d.time(), d.handle()))),
        Err(ModelError::Chain { t, source }) => Ok(Some((t, chain_handle(&source)))),
        Err(e) => Err(e.into()),
    }
}

fn chain_handle(e: &crate::chain::ChainError) -> usize {
    match e {
        crate::chain::ChainError::PathTooShort { handle, .. } | crate::chain::ChainError::NoRoot { handle, .. } => {
            *handle
        }
    }
}

/// The designs evaluated so far, and the first error (which stops the search).
struct Evaluator<'a> {
    dragon: &'a DragonSpec,
    opts: &'a TurnaroundDesignOptions,
    seen: RefCell<Vec<DesignPoint>>,
    error: RefCell<Option<StudyError>>,
}

impl Evaluator<'_> {
    /// The design at (u, w), or `None` outside [0, 1]² (or after an error).
    fn at(&self, u: f64, w: f64) -> Option<DesignPoint> {
        if !((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&w)) || self.error.borrow().is_some() {
            return None;
        }
        let (r, k) = self.opts.design_at(u, w);
        if let Some(p) = self.seen.borrow().iter().find(|p| p.entry_radius == r && p.ratio == k) {
            return Some(*p);
        }
        match evaluate_design(self.dragon, self.opts, r, k) {
            Ok(p) => {
                self.seen.borrow_mut().push(p);
                Some(p)
            }
            Err(e) => {
                *self.error.borrow_mut() = Some(e);
                None
            }
        }
    }
    fn cost(&self, u: f64, w: f64) -> Second {
        self.at(u, w).map_or(INFEASIBLE_COST, |p| p.cost())
    }
}

/// The evaluator as `argmin` sees it: cost of the point (u, w).
struct Cost<'e, 'a>(&'e Evaluator<'a>);

impl CostFunction for Cost<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Self::Param) -> Result<f64, argmin::core::Error> {
        Ok(self.0.cost(x[0], x[1]))
    }
}

/// Runs the designer; see the module docs. Errors: bounds for which an
/// S-curve cannot be built, or a model failure other than a chain that
/// cannot follow.
pub fn turnaround_design(dragon: &DragonSpec, opts: &TurnaroundDesignOptions) -> Result<TurnaroundDesign, StudyError> {
    let (nu, nw) = (opts.start_grid.0.max(1), opts.start_grid.1.max(1));
    let node = |i: usize, n: usize| if n == 1 { 0.5 } else { i as f64 / (n - 1) as f64 };
    let cells: Vec<(f64, f64)> = (0..nu)
        .flat_map(|i| (0..nw).map(move |j| (node(i, nu), node(j, nw))))
        .collect();
    let grid: Vec<DesignPoint> = cells
        .par_iter()
        .map(|&(u, w)| {
            let (r, k) = opts.design_at(u, w);
            evaluate_design(dragon, opts, r, k)
        })
        .collect::<Result<_, _>>()?;
    let contest = evaluate_design(dragon, opts, opts.circle_radius, 2.0)?;
    let front_runs: Vec<(Option<DesignPoint>, usize)> = (0..opts.front_samples)
        .into_par_iter()
        .map(|i| front_point(dragon, opts, node(i, opts.front_samples)))
        .collect::<Result<_, _>>()?;
    let front_evaluations: usize = front_runs.iter().map(|r| r.1).sum();
    let front: Vec<DesignPoint> = front_runs.into_iter().filter_map(|r| r.0).collect();
    let ev = Evaluator {
        dragon,
        opts,
        seen: RefCell::new(Vec::new()),
        error: RefCell::new(None),
    };
    // The start: the best feasible grid point (or front point).
    let best = *grid
        .iter()
        .chain(front.iter())
        .min_by(|a, b| a.cost().total_cmp(&b.cost()))
        .expect("the grid has a point");
    if !best.feasible() {
        return Err(StudyError::NoFeasibleDesign {
            tried: grid.len() + front.len(),
        });
    }
    let x0 = opts.coords_of(best.entry_radius, best.ratio);
    let h = (0.5 / (nu.max(nw) as f64 - 1.0).max(1.0)).min(0.25);
    let step = |x: f64| if x + h <= 1.0 { x + h } else { x - h };
    let simplex = vec![vec![x0.0, x0.1], vec![step(x0.0), x0.1], vec![x0.0, step(x0.1)]];
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(opts.f_tol)
        .map_err(|_| StudyError::Optimiser("bad Nelder–Mead tolerance"))?;
    let res = Executor::new(Cost(&ev), solver)
        .configure(|state| state.max_iters(opts.max_iters))
        .run();
    if let Some(e) = ev.error.borrow_mut().take() {
        return Err(e);
    }
    let res = res.map_err(|_| StudyError::Optimiser("Nelder–Mead failed"))?;
    let iterations = res.state().get_iter();
    let mut x = res.state().get_best_param().map_or(x0, |p| (p[0], p[1]));
    let mut fx = ev.cost(x.0, x.1);
    if best.cost() < fx {
        x = x0;
        fx = best.cost();
    }
    // Polish along each coordinate on the barrier's edge.
    let span = (2.0 * h).min(0.5);
    {
        for axis in 0..2 {
            let c = if axis == 0 { x.0 } else { x.1 };
            let (lo, hi) = ((c - span).max(0.0), (c + span).min(1.0));
            let m = try_brent_min(
                |t| -> Result<f64, ()> {
                    let (u, w) = if axis == 0 { (t, x.1) } else { (x.0, t) };
                    Ok(ev.cost(u, w))
                },
                lo,
                hi,
                Tolerance::absolute(opts.x_tol),
            )
            .expect("the cost never fails");
            if m.value < fx {
                fx = m.value;
                if axis == 0 {
                    x.0 = m.x
                } else {
                    x.1 = m.x
                }
            }
        }
    }
    if let Some(e) = ev.error.borrow_mut().take() {
        return Err(e);
    }
    let optimum = ev.at(x.0, x.1).expect("the optimum is inside the bounds");
    let mut probes = Vec::new();
    for axis in 0..2 {
        for sign in [-1.0, 1.0] {
            let (u, w) = if axis == 0 {
                (x.0 + sign * opts.probe_step, x.1)
            } else {
                (x.0, x.1 + sign * opts.probe_step)
            };
            probes.push((axis, sign, ev.at(u, w)));
        }
    }
    if let Some(e) = ev.error.borrow_mut().take() {
        return Err(e);
    }
    let binding = binding_of(opts, &probes);
    let evaluations = grid.len() + 1 + front_evaluations + ev.seen.borrow().len();
    Ok(TurnaroundDesign {
        optimum,
        binding,
        probes,
        contest,
        grid,
        front,
        evaluations,
        iterations,
    })
}

/// The constraint the probes around the optimum meet: the first probe
/// outside the bounds or infeasible; else `Interior`.
fn binding_of(opts: &TurnaroundDesignOptions, probes: &[(usize, f64, Option<DesignPoint>)]) -> Binding {
    let field = |axis: usize| if axis == 0 { "entry_radius" } else { "ratio" };
    for (axis, sign, p) in probes {
        match p {
            // The entry radius's upper bound at the circle: past it the entry leaves the circle.
            None if *axis == 0 && *sign > 0.0 && opts.entry_radius.1 >= opts.circle_radius => return Binding::Circle,
            None => return Binding::FamilyBound(field(*axis), *sign > 0.0),
            Some(p) => match p.verdict {
                DesignVerdict::Feasible => {}
                DesignVerdict::OutsideCircle(_) => return Binding::Circle,
                DesignVerdict::NotFollowable(..) => return Binding::Followability,
                DesignVerdict::Collision(_) => return Binding::Clearance,
            },
        }
    }
    Binding::Interior
}

/// Largest number of Brent iterations of one front point's line search.
const FRONT_MAX_ITER: usize = 12;

/// Accuracy (normalised ratio coordinate w) of a front point's line search.
const FRONT_W_TOL: f64 = 1e-2;

/// The front's point at normalised entry radius `u`: the best ratio by
/// Brent's method over w ∈ [0, 1], to [`FRONT_W_TOL`] (`None` if none is feasible),
/// and the number of designs evaluated.
fn front_point(
    dragon: &DragonSpec,
    opts: &TurnaroundDesignOptions,
    u: f64,
) -> Result<(Option<DesignPoint>, usize), StudyError> {
    let ev = Evaluator {
        dragon,
        opts,
        seen: RefCell::new(Vec::new()),
        error: RefCell::new(None),
    };
    try_brent_min(
        |w| -> Result<f64, ()> { Ok(ev.cost(u, w)) },
        0.0,
        1.0,
        Tolerance {
            max_iter: FRONT_MAX_ITER,
            ..Tolerance::absolute(FRONT_W_TOL)
        },
    )
    .expect("the cost never fails");
    if let Some(e) = ev.error.borrow_mut().take() {
        return Err(e);
    }
    let seen = ev.seen.borrow();
    let best = seen.iter().copied().min_by(|a, b| a.cost().total_cmp(&b.cost()));
    Ok((best.filter(DesignPoint::feasible), seen.len()))
}
