//! Limits a scene must keep so that the models and writers can honour it:
//! numbers in a range where double precision still places a handle to
//! 1e-9 m, S-curves that exist, workbooks that fit in a worksheet, and runs
//! whose cost is bounded. Each check returns the offending field and a
//! message in the user's terms; `validate` adds the file and the line.

use crate::dragon::DragonSpec;
use crate::numeric::readable;
use crate::path::Path;
use crate::units::{Meter, MeterPerSecond, Second};

/// A broken limit: the scene field to blame and what is wrong.
pub(crate) type Problem = (&'static str, String);

/// Columns of an xlsx worksheet; the first holds the row labels.
pub const XLSX_MAX_COLUMNS: usize = 16_384;

/// Most decimals a workbook may store (`outputs.xlsx_decimals`): as many as
/// `trajectory.csv` writes; beyond them a double no longer holds the digits
/// of coordinates of metres.
pub const MAX_XLSX_DECIMALS: u8 = 12;

/// Largest `|q|·|dP/dq| + |P|` (m) per metre of board spacing: above it the
/// rounding of a handle's path parameter and position (2.2e-16 relative)
/// moves the handle by more than 1e-10 m per metre of spacing, and chords
/// can no longer be held to 1e-9 m.
pub const MAX_PATH_SCALE: f64 = 4.5e5;

/// Largest ratio of the S-curve's radii sum to the turnaround circle's
/// radius: beyond it the spiral crosses the circle almost radially and the
/// arcs tangent to it grow without bound (and, at the limit, do not exist).
pub const MAX_SCURVE_SIZE: f64 = 1_000.0;

/// Smallest distance (m) of the S-curve's start from the centre.
pub const MIN_ENTRY_RADIUS: Meter = 1e-6;

/// Largest number of RK4 steps of the head's grid.
pub const MAX_RK4_STEPS: f64 = 1e7;

/// Largest number of engine steps one run may take (`engine.step_hz` ×
/// the time span, plus one per sample), whatever the dragon's size.
pub const MAX_ENGINE_STEPS: f64 = 1e7;

/// Largest engine work one run may take, in board-steps at the default
/// four substeps of one-board links: an engine step costs about 0.8 µs of
/// CPU per board (README, "Scaling"), so this bounds a run to a few
/// minutes (223 boards: 9e5 steps; question 1 at 120 Hz takes 36,000).
/// More substeps, and multibody chunks, count as more work: see
/// [`engine_steps`].
pub const MAX_ENGINE_BOARD_STEPS: f64 = 2e8;

/// Largest shortening study (question 4's `ratios` × `entry_radii`
/// candidates × handles²): each candidate's collision check over the passage
/// samples the whole dragon every 0.5 s while it passes, so its cost grows
/// with handles × samples, and the samples with the dragon's length: about
/// 1.5 µs × handles² of CPU (question 4's 25 candidates × 224² = 1.25e6
/// take 1.9 s). Measured at the limit (23 December 2026, idle 2-core
/// machine): 2 candidates of 2,216 handles, 9.8e6, took 15.0 s of wall
/// time and 29 s of CPU, peaking at 66 MB (the check holds a few chain
/// states, not one per sample: 2.1 GB before). So this bounds the study
/// to about 15 s.
pub const MAX_SHORTENING_WORK: f64 = 1e7;

/// Largest contact search (intervals tried × handles) of one run: a
/// `FirstContact` study's, or the one over a `Trajectory` or `Turnaround`
/// table's span. An interval tried costs about 0.17 µs per handle (one
/// chain placement and the certificates of the pairs near: question 2's
/// 206 intervals of 224 handles take 8.3 ms; 49,925 intervals of 2,003
/// handles on a clear circle, 16.4 s of CPU), so this bounds a search to
/// about 5 s: 133,900 intervals of question 1's dragon, which at the
/// longest interval, 2 s, is three days of motion. Every interval tried
/// counts, certified or shortened and tried again, so no motion can make
/// the search run much longer (a try's certificates are bounded by the
/// pairs near, found in linear time); see [`contact_intervals`].
pub const MAX_CONTACT_WORK: f64 = 3e7;

/// The most intervals a contact search of a dragon of `handles` handles
/// may try ([`MAX_CONTACT_WORK`] / handles, at least 100, at most
/// the search's own cap of a million).
pub fn contact_intervals(handles: usize) -> usize {
    ((MAX_CONTACT_WORK / handles.max(1) as f64) as usize).clamp(100, 1_000_000)
}

/// Largest turnaround design (its most evaluations, see
/// `validate/turnaround_design.rs`, × handles²): one design's passage time
/// and clearance scan cost about 3.8 µs × handles² (the default's 140 take
/// 27 s on the standard dragon; the square is the shortening's scaling,
/// not measured on the designer itself), so this bounds the designer to
/// about 6 min.
pub const MAX_DESIGN_WORK: f64 = 1e8;

/// Largest fastest passage (grid samples × handles): about 1.6 µs each
/// (question 5's passage, 800 × 224, takes 0.28 s; linear in both assumed,
/// not measured on bigger dragons), so about 30 s.
pub const MAX_PASSAGE_WORK: f64 = 2e7;

/// Largest scene file (bytes). A 100,000-board `Boards` list is about
/// 6 MB; anything larger is not a scene (`run /dev/zero` stops here).
pub const MAX_SCENE_BYTES: u64 = 16 * 1024 * 1024;

/// Largest number of grid points of one sweep (the product of every
/// `--set`'s value count), checked before any point is run.
pub const MAX_SWEEP_POINTS: usize = 100_000;

/// `x ≤ limit`, false for NaN (so a NaN breaks every limit).
fn at_most(x: f64, limit: f64) -> bool {
    x <= limit
}

/// Work of one engine step of multibody chunks of `chunk_boards` boards,
/// against one-board links, fitted to the measured costs (engine CPU of
/// question 1's first 30 s with the error control: 5× at 2 boards, 5.5× at
/// 4, 11.6× at 8, 16× at 16, README "The engine model"; one step of the
/// whole chain as one multibody, 223 boards, 680–1,570×): `2k + k²/32` for
/// k > 1, that is 4.1, 8.5, 18, 40 and 2,000, above every measured cost but
/// the one at k = 2 (4.1 against 5).
fn chunk_work(chunk_boards: usize) -> f64 {
    if chunk_boards <= 1 {
        1.0
    } else {
        let k = chunk_boards as f64;
        2.0 * k + k * k / 32.0
    }
}

/// What bounds an engine run's cost: the step rate, the substeps per step
/// and the boards of one multibody chunk (`engine.step_hz`,
/// `engine.substeps`, `engine.chunk_boards`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EngineCost {
    /// Steps per second of simulated time (Hz).
    pub step_hz: f64,
    /// Solver substeps per step.
    pub substeps: usize,
    /// Boards per multibody chunk (1: every board its own body).
    pub chunk_boards: usize,
}

/// The engine run over `span` (s) at `cost`'s settings with `samples`
/// sample times and `boards` boards is bounded: at most
/// [`MAX_ENGINE_STEPS`] steps and [`MAX_ENGINE_BOARD_STEPS`] of work, the
/// steps × boards × (substeps / 4, at least 1) × the chunks' factor
/// (`chunk_work`). Costs nothing; checked before the engine is built.
pub fn engine_steps(cost: EngineCost, span: Second, samples: usize, boards: usize) -> Result<(), Problem> {
    // Each sample interval is a whole number of steps of at most 1/step_hz.
    let steps = span * cost.step_hz + samples as f64;
    let substep_work = (cost.substeps as f64 / 4.0).max(1.0);
    let chunk = chunk_work(cost.chunk_boards);
    let work = steps * boards as f64 * substep_work * chunk;
    if !(at_most(steps, MAX_ENGINE_STEPS) && at_most(work, MAX_ENGINE_BOARD_STEPS)) {
        // The setting to lower is the one that multiplied the work most.
        let field = if chunk >= substep_work && chunk > 1.0 {
            "engine.chunk_boards"
        } else if substep_work > 1.0 {
            "engine.substeps"
        } else {
            "engine.step_hz"
        };
        return Err((
            field,
            format!(
                "{} Hz over the {} s time span is {steps:.3e} engine steps of {boards} boards; with {} substeps \
                 (work ×{}) and chunks of {} boards (work ×{}) that is {work:.3e} board-steps of work, and a run \
                 may take at most {MAX_ENGINE_STEPS:e} steps and {MAX_ENGINE_BOARD_STEPS:e} board-steps (about \
                 0.8 µs of CPU each): lower engine.step_hz, engine.substeps or engine.chunk_boards, or shorten \
                 the time span",
                readable(cost.step_hz),
                readable(span),
                cost.substeps,
                readable(substep_work),
                cost.chunk_boards,
                readable(chunk),
            ),
        ));
    }
    Ok(())
}

/// A trajectory workbook has a column per sample.
pub(crate) fn xlsx_columns(samples: usize) -> Result<(), Problem> {
    if samples + 1 > XLSX_MAX_COLUMNS {
        return Err((
            "outputs.xlsx",
            format!(
                "{samples} samples need {} worksheet columns, but a worksheet has {XLSX_MAX_COLUMNS}; \
                 use a larger time.step or a shorter span, or drop the workbook and keep trajectory.csv",
                samples + 1
            ),
        ));
    }
    Ok(())
}

/// Most cells of a trajectory workbook (3 rows per handle, a column per
/// sample): ten times question 1's 202,272. The writer holds every cell
/// until it saves, about 200 bytes each (597 bodies × 16,383 samples,
/// 29 million cells, peaked at 6 GB); at this cap a run peaked at 472 MB.
pub const MAX_XLSX_CELLS: usize = 2_000_000;

/// A trajectory workbook holds at most [`MAX_XLSX_CELLS`] cells.
pub(crate) fn xlsx_cells(samples: usize, handles: usize) -> Result<(), Problem> {
    let cells = 3 * handles as u128 * samples as u128;
    if cells > MAX_XLSX_CELLS as u128 {
        return Err((
            "outputs.xlsx",
            format!(
                "{samples} samples × {handles} handles need {cells} workbook cells (3 rows per handle), above \
                 the limit of {MAX_XLSX_CELLS} (about 200 bytes of memory each while it is written); use a larger \
                 time.step, a shorter span or a smaller dragon, or drop the workbook and keep trajectory.csv"
            ),
        ));
    }
    Ok(())
}

/// Most report times × handles of a study: the samples' cap,
/// [`MAX_TABLE_CELLS`](super::validate::MAX_TABLE_CELLS) (200,000 report
/// times of 224 handles took 3.0 GB; 44,642 at the cap, 677 MB).
pub(crate) fn report_times(times: usize, handles: usize) -> Result<(), Problem> {
    let cap = super::validate::MAX_TABLE_CELLS;
    if times as u128 * handles as u128 > cap as u128 {
        return Err((
            "study.report_times",
            format!(
                "{times} report times × {handles} handles exceeds the limit of {cap} table cells \
                 (at most {} report times with this dragon)",
                cap / handles.max(1)
            ),
        ));
    }
    Ok(())
}

/// The S-curve of a turnaround path exists and is of the circle's size.
///
/// At the entry point (radius r, polar angle θ = 2π·r/p on the coil-in
/// spiral) the spiral makes the angle ψ = atan θ with the radius, and the
/// two arcs' radii sum to r/sin ψ = r·√(1+θ²)/θ.
pub(crate) fn scurve(pitch: Meter, circle_radius: Meter, entry_radius: Option<Meter>) -> Result<(), Problem> {
    let r = entry_radius.unwrap_or(circle_radius);
    if !(r > 0.0 && r <= circle_radius && pitch > 0.0) {
        // `SCurve::design` explains these.
        return Ok(());
    }
    if r < MIN_ENTRY_RADIUS {
        return Err((
            if entry_radius.is_some() {
                "path.entry_radius"
            } else {
                "path.circle_radius"
            },
            format!(
                "the S-curve would start {r} m from the centre; it must start at least {MIN_ENTRY_RADIUS} m \
                 (1 µm) out, or its arcs vanish below double precision"
            ),
        ));
    }
    let theta = r * 2.0 * std::f64::consts::PI / pitch;
    let radii_sum = r * (1.0 + theta * theta).sqrt() / theta;
    if !at_most(radii_sum, MAX_SCURVE_SIZE * circle_radius) {
        return Err((
            "path.pitch",
            format!(
                "a pitch of {pitch} m is too large for a turnaround circle of radius {circle_radius} m: the spiral \
                 enters it only θ = {theta:.3e} rad from its centre, almost radially, and the S-curve's arcs \
                 would need radii summing to {radii_sum:.3e} m (at most {MAX_SCURVE_SIZE} × the circle's radius)"
            ),
        ));
    }
    if !at_most(theta * r, MAX_PATH_SCALE * circle_radius.max(1.0)) {
        return Err((
            "path.pitch",
            format!(
                "a pitch of {pitch} m is too small for a turnaround circle of radius {circle_radius} m: the circle \
                 spans θ = {theta:.3e} rad of the spiral, beyond what double precision resolves"
            ),
        ));
    }
    Ok(())
}

/// Smallest `time.step` relative to the largest |time| of the span. A
/// double resolves times near t to 2.2e-16·|t|: at a step below it the
/// sample times collapse (1e16 + 1 is 1e16), and just above it they are
/// unevenly spaced. At 1e-12·|t| every sample time is placed to 2e-4 of the
/// step or better, and no scene of seconds to days comes near it (a year,
/// 3.2e7 s, allows steps of 32 µs).
pub const TIME_RESOLUTION: f64 = 1e-12;

/// The sample times of a span from `t_start` to `t_end` every `step` are
/// distinct and placed well: `step` is at least [`TIME_RESOLUTION`] × the
/// largest |time| (only a span of one sample, `t_end` = `t_start`, has no
/// step to resolve).
pub(crate) fn time_step(step: Second, t_start: Second, t_end: Second) -> Result<(), Problem> {
    let t = t_start.abs().max(t_end.abs());
    let least = TIME_RESOLUTION * t;
    if t_end > t_start && (step < least || t_start + step == t_start) {
        return Err((
            "time.step",
            format!(
                "a step of {} s is below the resolution of times up to |t| = {} s: at least {TIME_RESOLUTION:e} \
                 × |t| = {least:e} s, else double precision places the samples unevenly or as one time \
                 (time.start + step = {} s)",
                readable(step),
                readable(t),
                readable(t_start + step)
            ),
        ));
    }
    Ok(())
}

/// The head's RK4 grid is bounded.
pub(crate) fn rk4_steps(step: Second, t_start: Second, t_end: Second) -> Result<(), Problem> {
    let n = t_end.abs().max(t_start.abs()) / step;
    if !at_most(n, MAX_RK4_STEPS) {
        return Err((
            "head.integrator",
            format!("the RK4 step {step} s needs {n:.3e} steps to cover the time span; at most {MAX_RK4_STEPS:e}"),
        ));
    }
    Ok(())
}

/// Handles stay where double precision places them to 1e-9 m: checked at
/// the head's first and last positions and at an estimate of the tail's
/// farthest (the dragon's total spacing behind the head; the arc is no
/// shorter than the chords, so the tail is at least that far back).
pub(crate) fn precision(
    path: &dyn Path,
    dragon: &DragonSpec,
    head_q0: f64,
    speed: MeterPerSecond,
    t_start: Second,
    t_end: Second,
) -> Result<(), Problem> {
    let s0 = path.s_of_q(head_q0);
    precision_at(path, dragon, [s0 + speed * t_start, s0 + speed * t_end])
}

/// [`precision`] for a head at arc lengths `heads` (m) at the start and
/// the end of the time span (a head with a speed profile).
pub(crate) fn precision_at(path: &dyn Path, dragon: &DragonSpec, heads: [Meter; 2]) -> Result<(), Problem> {
    let (s_lo, s_hi) = path.s_range();
    let total: Meter = dragon.spacings().iter().sum();
    let l_min = dragon.spacings().iter().copied().fold(f64::INFINITY, f64::min);
    let limit = MAX_PATH_SCALE * l_min.max(1.0);
    let mut probes = heads.to_vec();
    probes.push(heads[0].min(heads[1]) - total);
    for s in probes {
        if !s.is_finite() {
            return Err((
                "path",
                format!("the dragon reaches arc length {s} m on the path, beyond double precision"),
            ));
        }
        let s = s.clamp(s_lo, s_hi);
        let q = path.q_of_s(s);
        let smp = path.sample(q);
        let scale = q.abs() * smp.dp.norm() + smp.point.coords.norm();
        if !at_most(scale, limit) {
            return Err((
                "path",
                format!(
                    "at arc length {s:.6e} m the path is {:.3e} m from its centre, where double precision cannot \
                     place handles {l_min} m apart to 1e-9 m (path scale {scale:.3e} m, at most {limit:.3e} m): \
                     the pitch, the start or the dragon's length is out of range",
                    smp.point.coords.norm()
                ),
            ));
        }
    }
    Ok(())
}
