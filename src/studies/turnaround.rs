//! Question 4: the S-curve turnaround, its trajectory table, and whether the
//! arcs can be changed, keeping every tangency, so that the S-curve gets
//! shorter.
//!
//! The head moves at constant speed along the [`SCurve::path`] composite
//! (coil-in spiral, arc 1, arc 2, coil-out spiral) with s = 0, the start of
//! the S-curve, at t = 0.
//!
//! Shortening: with the exit the central reflection of the entry, the sum
//! of the radii and the turning angle depend only on the entry point, so the
//! length does not depend on the ratio k (see [`crate::path::SCurve`]). The
//! study tabulates the length over k and over entry points on the coil-in
//! spiral inside the circle, and checks each candidate for collisions over
//! the whole passage by the smallest board gap ([`super::window_clearance`]).

use super::clearance::{window_clearance, ClearanceOptions};
use super::StudyError;
use crate::analytic::{AnalyticModel, HeadMotion, HeadSpec, ModelError};
use crate::cancel::CancelToken;
use crate::chain::ChainError;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::path::{CompositePath, Path};
use crate::path::{SCurve, TurnaroundSpec};
use crate::units::{Meter, MeterPerSecond, Second};
use rayon::prelude::*;

/// The analytic model on a turnaround path: head at s = 0 at t = 0, moving
/// at `speed` (m/s), closed-form head motion.
pub fn turnaround_model<'a>(
    path: &'a CompositePath,
    dragon: &'a DragonSpec,
    speed: MeterPerSecond,
) -> AnalyticModel<'a> {
    let q0 = path.q_of_s(0.0);
    let head = HeadMotion::new(path, HeadSpec::closed_form(q0, speed));
    AnalyticModel::new(path, dragon, head)
}

/// The question-4 trajectory: every handle at every instant of a time grid.
#[derive(Clone, Debug)]
pub struct TurnaroundTrajectory {
    /// The S-curve designed.
    pub scurve: SCurve,
    /// The full path (coil-in, arc 1, arc 2, coil-out), s = 0 at the entry.
    pub path: CompositePath,
    /// The states, one per time (s) from `t_min` to `t_max` by `dt`.
    pub states: Vec<ChainState>,
}

/// Designs the S-curve of `spec` and solves the dragon at times
/// `t_min, t_min + dt, …, t_max` (s) with the head at `speed` (m/s); the
/// contest asks for `(-100, 100, 1)` at 1 m/s.
pub fn q4_trajectory(
    dragon: &DragonSpec,
    spec: TurnaroundSpec,
    speed: MeterPerSecond,
    (t_min, t_max, dt): (Second, Second, Second),
) -> Result<TurnaroundTrajectory, StudyError> {
    let scurve = SCurve::design(spec)?;
    let path = scurve.path()?;
    let n = ((t_max - t_min) / dt).round() as usize;
    let times: Vec<Second> = (0..=n).map(|k| t_min + k as f64 * dt).collect();
    let states = turnaround_model(&path, dragon, speed).trajectory(&times)?;
    Ok(TurnaroundTrajectory { scurve, path, states })
}

/// Settings of the shortening study.
#[derive(Clone, Debug, PartialEq)]
pub struct ShorteningOptions {
    /// Coil-in pitch (m) (default: `1.7`).
    pub pitch: Meter,
    /// Turnaround circle radius (m) (default: `4.5`).
    pub circle_radius: Meter,
    /// Radius ratios k = R₁/R₂ tried (default: `[1, 1.5, 2, 3, 4]`).
    pub ratios: Vec<f64>,
    /// Entry radii (m) tried, on the coil-in spiral (default:
    /// `[4.5, 4.0, 3.5, 3.0, 2.5]`).
    pub entry_radii: Vec<Meter>,
    /// Whether to run the collision check for each candidate (default: `true`).
    pub check_collisions: bool,
    /// Time (s) before the head enters the S-curve at which the check
    /// starts (default: `10.0`).
    pub lead_time: Second,
    /// Arc length (m) past the end of the S-curve the tail must reach for
    /// the check to end (default: `5.0`).
    pub tail_clearance: Meter,
    /// Settings of the clearance scan (default: [`ClearanceOptions::default`]).
    pub clearance: ClearanceOptions,
}

impl Default for ShorteningOptions {
    fn default() -> Self {
        Self {
            pitch: 1.7,
            circle_radius: 4.5,
            ratios: vec![1.0, 1.5, 2.0, 3.0, 4.0],
            entry_radii: vec![4.5, 4.0, 3.5, 3.0, 2.5],
            check_collisions: true,
            lead_time: 10.0,
            tail_clearance: 5.0,
            clearance: ClearanceOptions::default(),
        }
    }
}

/// One candidate S-curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShorteningRow {
    /// Ratio k = R₁/R₂.
    pub ratio: f64,
    /// Entry radius (m).
    pub entry_radius: Meter,
    /// Arc radii (R₁, R₂) (m).
    pub radii: [Meter; 2],
    /// S-curve length (m).
    pub length: Meter,
    /// Whether the S-curve stays inside the turnaround circle.
    pub fits_circle: bool,
    /// Whether no boards touch over the passage (`None` when not checked).
    pub collision_free: Option<bool>,
    /// Whether the chain can follow the path continuously over the passage:
    /// every chord has a first root that moves continuously (`None` when not
    /// checked). An arc of radius below about half a handle spacing makes a
    /// chord tangent to the path, where the rear handle jumps.
    pub traversable: Option<bool>,
    /// Where the chain could not be placed: time (s) and handle.
    pub stuck: Option<(Second, usize)>,
    /// Largest handle advance per head advance between samples (see
    /// [`super::WindowClearance::max_advance_ratio`]).
    pub max_advance_ratio: Option<f64>,
    /// Largest jump (m) of a handle between samples (see
    /// [`super::WindowClearance::max_jump`]).
    pub max_jump: Option<Meter>,
    /// Smallest gap over the passage (m, capped at the broad-phase margin),
    /// its time (s, head at 1 m/s) and boards (0-based); `None` when not checked.
    pub min_gap: Option<(Meter, Second, (usize, usize))>,
}

/// The table of candidates and the conclusion drawn from it.
#[derive(Clone, Debug, PartialEq)]
pub struct ShorteningStudy {
    /// One row per (entry radius, ratio), entry radii in the given order.
    pub rows: Vec<ShorteningRow>,
    /// Largest minus smallest length (m) over the ratios at each entry radius
    /// (round-off if the length does not depend on k).
    pub length_spread_over_ratio: Meter,
    /// The conclusion, in words, for the README.
    pub conclusion: String,
}

impl ShorteningStudy {
    /// The table as Markdown.
    pub fn markdown(&self) -> String {
        let mut out = String::from(
            "| ratio k | entry radius (m) | R1 (m) | R2 (m) | S-curve length (m) | inside circle | collision-free |\n\
             |---|---|---|---|---|---|---|\n",
        );
        for r in &self.rows {
            let free = match (r.min_gap, r.stuck) {
                (_, Some((t, h))) => format!("no: the chain cannot follow (handle {h} at t = {t:.2} s)"),
                (Some(_), None) if r.traversable == Some(false) => format!(
                    "no: a handle jumps {:.2} m (tangent chord)",
                    r.max_jump.unwrap_or(f64::NAN)
                ),
                (None, None) => "not checked".to_string(),
                (Some((g, t, (a, b))), None) => format!(
                    "{} (min gap {g:.4} m, boards {} and {}, t = {t:.2} s; jump {:.1e} m)",
                    if g > 0.0 { "yes" } else { "no" },
                    a + 1,
                    b + 1,
                    r.max_jump.unwrap_or(f64::NAN)
                ),
            };
            out.push_str(&format!(
                "| {} | {:.3} | {:.6} | {:.6} | {:.6} | {} | {} |\n",
                r.ratio,
                r.entry_radius,
                r.radii[0],
                r.radii[1],
                r.length,
                if r.fits_circle { "yes" } else { "no" },
                free
            ));
        }
        out
    }
}

/// Time window (s) of a full passage on `path`: from `lead_time` before the
/// head enters the S-curve to when the tail is `tail_clearance` past its end.
pub fn passage_window(
    model: &AnalyticModel<'_>,
    scurve_length: Meter,
    lead_time: Second,
    tail_clearance: Meter,
) -> Result<(Second, Second), StudyError> {
    let v = model.head.speed();
    let total: Meter = model.dragon.spacings().iter().sum();
    // The tail is at least `total` of arc behind the head; step until it is past.
    let mut t = (scurve_length + total + tail_clearance) / v;
    let mut st = ChainState::default();
    for _ in 0..1000 {
        model.state_into(t, None, &mut st)?;
        let behind = scurve_length + tail_clearance - st.s[st.len() - 1];
        if behind <= 0.0 {
            break;
        }
        t += behind / v;
    }
    Ok((-lead_time, t))
}

/// Tabulates S-curve length over `opts.ratios` × `opts.entry_radii`, with a
/// collision check of each candidate, and draws the conclusion.
pub fn shortening_study(dragon: &DragonSpec, opts: &ShorteningOptions) -> Result<ShorteningStudy, StudyError> {
    shortening_study_cancellable(dragon, opts, &CancelToken::default())
}

/// Like [`shortening_study`], but stopping with [`ModelError::Cancelled`]
/// (as [`StudyError::Model`]) once `cancel` is cancelled: before each
/// candidate's design and at every chain solve of its collision check.
pub fn shortening_study_cancellable(
    dragon: &DragonSpec,
    opts: &ShorteningOptions,
    cancel: &CancelToken,
) -> Result<ShorteningStudy, StudyError> {
    let cases: Vec<(Meter, f64)> = opts
        .entry_radii
        .iter()
        .flat_map(|&r| opts.ratios.iter().map(move |&k| (r, k)))
        .collect();
    let rows: Vec<ShorteningRow> = cases
        .par_iter()
        .map(|&(entry_radius, ratio)| -> Result<ShorteningRow, StudyError> {
            if cancel.is_cancelled() {
                return Err(ModelError::Cancelled { t: 0.0 }.into());
            }
            let spec = TurnaroundSpec {
                pitch: opts.pitch,
                circle_radius: opts.circle_radius,
                ratio,
                entry_radius: Some(entry_radius),
            };
            let sc = SCurve::design(spec)?;
            let mut row = ShorteningRow {
                ratio,
                entry_radius,
                radii: sc.radii(),
                length: sc.length(),
                fits_circle: sc.max_distance_from_centre() <= opts.circle_radius * (1.0 + 1e-12),
                collision_free: None,
                traversable: None,
                stuck: None,
                max_advance_ratio: None,
                max_jump: None,
                min_gap: None,
            };
            if opts.check_collisions {
                let path = sc.path()?;
                let model = turnaround_model(&path, dragon, 1.0).with_cancel(cancel.clone());
                let (t_start, t_end) = passage_window(&model, sc.length(), opts.lead_time, opts.tail_clearance)?;
                match window_clearance(&model, (t_start, t_end), dragon.board_count(), &opts.clearance) {
                    Ok(c) => {
                        let continuous = c.min_advance_ratio >= 0.0 && c.max_jump <= MAX_JUMP;
                        row.traversable = Some(continuous);
                        row.max_advance_ratio = Some(c.max_advance_ratio);
                        row.max_jump = Some(c.max_jump);
                        row.collision_free = Some(continuous && c.min_gap > 0.0);
                        row.min_gap = Some((c.min_gap, c.time, c.boards));
                    }
                    Err(ModelError::Chain { t, source }) => {
                        row.traversable = Some(false);
                        row.collision_free = Some(false);
                        row.stuck = Some((t, chain_error_handle(&source)));
                    }
                    Err(e) => return Err(e.into()),
                }
            }
            Ok(row)
        })
        .collect::<Result<_, _>>()?;
    let mut spread: Meter = 0.0;
    for r in &opts.entry_radii {
        let lens = rows.iter().filter(|x| x.entry_radius == *r).map(|x| x.length);
        let (lo, hi) = lens.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), l| (lo.min(l), hi.max(l)));
        spread = spread.max(hi - lo);
    }
    let conclusion = conclude(&rows, opts, spread);
    Ok(ShorteningStudy {
        rows,
        length_spread_over_ratio: spread,
        conclusion,
    })
}

/// A handle whose advance over a sample interval differs from the
/// trapezoid rule on its speeds by more than this (m) has jumped: a chord
/// became tangent to the path and the first root moved discontinuously.
const MAX_JUMP: Meter = 0.5;

fn chain_error_handle(e: &ChainError) -> usize {
    match e {
        ChainError::PathTooShort { handle, .. } | ChainError::NoRoot { handle, .. } => *handle,
    }
}

fn conclude(rows: &[ShorteningRow], opts: &ShorteningOptions, spread: Meter) -> String {
    let on_circle: Vec<&ShorteningRow> = rows
        .iter()
        .filter(|r| (r.entry_radius - opts.circle_radius).abs() < 1e-12)
        .collect();
    let mut text = String::new();
    if let Some(first) = on_circle.first() {
        text.push_str(&format!(
            "With the entry on the circle (r = {} m) the S-curve is {:.6} m long for every ratio k tried \
             (spread {:.1e} m): R1 + R2 = {:.6} m and the turning angle depend only on the entry point, so \
             changing the radii while keeping every tangency cannot shorten it. ",
            opts.circle_radius,
            first.length,
            spread,
            first.radii[0] + first.radii[1]
        ));
    }
    let ok: Vec<&ShorteningRow> = rows
        .iter()
        .filter(|r| r.fits_circle && r.collision_free != Some(false))
        .collect();
    if let Some(best) = ok.iter().min_by(|a, b| a.length.total_cmp(&b.length)) {
        let checked = if best.collision_free == Some(true) {
            "collision-free over the whole passage"
        } else {
            "not checked for collisions"
        };
        text.push_str(&format!(
            "Only moving the entry point inward (and the exit with it) shortens the S-curve: the shortest \
             candidate kept is entry radius {:.3} m, k = {}, length {:.6} m ({checked}).",
            best.entry_radius, best.ratio, best.length
        ));
    }
    let stuck = rows.iter().filter(|r| r.traversable == Some(false)).count();
    let hit = rows
        .iter()
        .filter(|r| r.traversable == Some(true) && r.collision_free == Some(false))
        .count();
    if stuck + hit > 0 {
        text.push_str(&format!(
            " Of the {} candidates, {stuck} cannot be followed by the chain (an arc too tight for a board: a \
             chord becomes tangent to the path and a handle jumps) and {hit} have a collision.",
            rows.len()
        ));
    }
    text
}
