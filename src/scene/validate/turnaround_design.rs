//! The `TurnaroundDesign` study's settings, checked against the scene's
//! turnaround (its pitch and circle): bounds the S-curve family can be built
//! on, and work bounded before it starts (grid, front, iterations, passage).

use super::Checker;
use crate::dragon::DragonSpec;
use crate::path::SCurve;
use crate::scene::checked::{SceneError, Study};
use crate::scene::config::StudyConfig;
use crate::scene::limits::MAX_DESIGN_WORK;
use crate::studies::TurnaroundDesignOptions;

/// Largest number of starting-grid points along either axis.
const MAX_GRID: usize = 20;
/// Largest number of front samples.
const MAX_FRONT: usize = 50;
/// Largest number of Nelder–Mead iterations.
const MAX_ITERATIONS: u64 = 1000;
/// Longest lead or trail (m): the passage's clearance and continuity tables
/// grow with it.
const MAX_PASSAGE_ARM: f64 = 1000.0;

impl Checker<'_> {
    /// The designer's options on the scene's S-curve `sc` (its pitch and circle).
    pub(super) fn turnaround_design(
        &self,
        study: &StudyConfig,
        sc: Option<&SCurve>,
        dragon: &DragonSpec,
    ) -> Result<Study, SceneError> {
        let StudyConfig::TurnaroundDesign {
            entry_radius,
            ratio,
            speed_limit,
            head_speed_limit,
            head_accel_limit,
            lead,
            trail,
            start_grid,
            tolerance,
            time_tolerance,
            max_iterations,
            front_samples,
        } = study
        else {
            unreachable!("called for a TurnaroundDesign study only")
        };
        let Some(sc) = sc else {
            return Err(self.err("study", "the TurnaroundDesign study needs a Turnaround path"));
        };
        let circle = sc.spec.circle_radius;
        let r_lo = self.size("study.entry_radius", entry_radius.0, false, "the lower entry radius")?;
        let r_hi = self.size("study.entry_radius", entry_radius.1, false, "the upper entry radius")?;
        self.num(
            "study.entry_radius",
            r_hi,
            r_hi >= r_lo,
            &format!("the upper entry radius must be ≥ the lower, {r_lo} m"),
        )?;
        self.num(
            "study.entry_radius",
            r_hi,
            r_hi <= circle,
            &format!("the entry must lie inside the turnaround circle, radius {circle} m"),
        )?;
        let k_lo = self.ratio("study.ratio", ratio.0)?;
        let k_hi = self.ratio("study.ratio", ratio.1)?;
        self.num(
            "study.ratio",
            k_hi,
            k_hi >= k_lo,
            &format!("the upper ratio must be ≥ the lower, {k_lo}"),
        )?;
        let limit = self.num("study.speed_limit", *speed_limit, *speed_limit > 0.0, "must be > 0 m/s")?;
        if let Some(v) = head_speed_limit {
            self.num("study.head_speed_limit", *v, *v > 0.0, "must be > 0 m/s")?;
        }
        if let Some(a) = head_accel_limit {
            self.num("study.head_accel_limit", *a, *a > 0.0, "must be > 0 m/s²")?;
        }
        let within = |x: f64| (0.0..=MAX_PASSAGE_ARM).contains(&x);
        let lead = self.num(
            "study.lead",
            *lead,
            within(*lead),
            &format!("must lie in 0..={MAX_PASSAGE_ARM} m"),
        )?;
        let trail = self.num(
            "study.trail",
            *trail,
            within(*trail),
            &format!("must lie in 0..={MAX_PASSAGE_ARM} m"),
        )?;
        for n in [start_grid.0, start_grid.1] {
            if !(1..=MAX_GRID).contains(&n) {
                return Err(self.err(
                    "study.start_grid",
                    format!("each count must lie in 1..={MAX_GRID}, got {n}"),
                ));
            }
        }
        if *front_samples > MAX_FRONT {
            return Err(self.err(
                "study.front_samples",
                format!("at most {MAX_FRONT}, got {front_samples}"),
            ));
        }
        if !(1..=MAX_ITERATIONS).contains(max_iterations) {
            return Err(self.err(
                "study.max_iterations",
                format!("must lie in 1..={MAX_ITERATIONS}, got {max_iterations}"),
            ));
        }
        let x_tol = self.num(
            "study.tolerance",
            *tolerance,
            *tolerance > 1e-12 && *tolerance <= 0.1,
            "must lie in (1e-12, 0.1] (normalised coordinates)",
        )?;
        let f_tol = self.num(
            "study.time_tolerance",
            *time_tolerance,
            *time_tolerance > 0.0,
            "must be > 0 s",
        )?;
        // The most designs the search can evaluate: the starting grid, two per
        // Nelder–Mead iteration, a line search of about 30 per front sample,
        // and about 40 for the polish and the probes.
        let evaluations =
            (start_grid.0 * start_grid.1) as f64 + 2.0 * *max_iterations as f64 + 30.0 * *front_samples as f64 + 40.0;
        self.work(
            "study.max_iterations",
            &format!("up to {evaluations:.0} design evaluations"),
            evaluations * (dragon.handle_count() as f64).powi(2),
            MAX_DESIGN_WORK,
            "evaluations × handles²",
        )?;
        Ok(Study::TurnaroundDesign {
            options: TurnaroundDesignOptions {
                pitch: sc.spec.pitch,
                circle_radius: circle,
                entry_radius: (r_lo, r_hi),
                ratio: (k_lo, k_hi),
                speed_limit: limit,
                head_speed_limit: *head_speed_limit,
                head_accel_limit: *head_accel_limit,
                lead,
                trail,
                start_grid: *start_grid,
                x_tol,
                f_tol,
                max_iters: *max_iterations,
                front_samples: *front_samples,
                ..TurnaroundDesignOptions::default()
            },
        })
    }
}
