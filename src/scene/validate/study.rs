//! The `study` section: which question a scene asks and its settings,
//! checked against the path and the dragon.

use super::Checker;
use super::MAX_SIZE;
use crate::dragon::DragonSpec;
use crate::path::{CompositePath, SCurve};
use crate::scene::checked::{SceneError, Study, TurnaroundPath};
use crate::scene::config::{HeadStart, PathConfig, SceneConfig, StudyConfig};
use crate::scene::limits::{MAX_PASSAGE_WORK, MAX_SHORTENING_WORK};
use crate::studies::{min_head_accel_limit, MinPitchOptions, PassageOptions, ShorteningOptions, SpeedLimitOptions};

/// Most grid samples of a `FastestPassage` study: each solves the chain, so
/// 100,000 (a 200 m passage at 2 mm) bounds its time to about a minute.
const FASTEST_PASSAGE_MAX_SAMPLES: usize = 100_000;
use std::sync::Arc;

/// The coarsest `FastestPassage` grid step (m) for `dragon`: a sixth of
/// its shortest handle spacing. The limit curve kinks about twice per
/// handle spacing of head travel (the binding handle steps back one handle,
/// and a handle crosses a joint of the path), and the cuts and the peak's
/// refinement find a kink or a maximum only between grid samples that see
/// its handle near the top: three samples per half spacing. This is a
/// necessary bound, measured rather than proven: on question 4's passage
/// (spacing 1.65 m, bound 0.275 m) every step from 0.1 to 0.40 m gives the
/// same answers to 1e-13 s, while 0.41, 0.55 and 0.8 m miss the peak or
/// kinks (peak ratio 1.5578 instead of 1.6048, time 103.123 s instead of
/// 103.129 s), and on a 20 m passage 10 m gave 10.0 s instead of 10.035 s.
pub(crate) fn max_passage_grid_step(dragon: &DragonSpec) -> f64 {
    dragon.spacings().iter().copied().fold(f64::INFINITY, f64::min) / 6.0
}

impl Checker<'_> {
    /// The study of `c`, on its S-curve (`scurve`, `turnaround`) when the
    /// path is a turnaround; `span` is the checked time span (s).
    pub(super) fn study(
        &self,
        c: &SceneConfig,
        dragon: &DragonSpec,
        scurve: Option<&SCurve>,
        turnaround: Option<&Arc<CompositePath>>,
        span: (f64, f64),
    ) -> Result<Study, SceneError> {
        Ok(match &c.study {
            StudyConfig::Trajectory {
                report_times,
                report_handles,
                allow_overlap,
            } => Study::Trajectory {
                report_times: self.report_times(report_times, span.0, span.1, dragon.handle_count())?,
                report_handles: self.handles(dragon, report_handles)?,
                allow_overlap: *allow_overlap,
            },
            StudyConfig::FirstContact { report_handles } => Study::FirstContact {
                report_handles: self.handles(dragon, report_handles)?,
            },
            StudyConfig::MinPitch {
                circle_radius,
                scan,
                scan_step,
                tolerance,
            } => self.min_pitch(&c.path, c.head.start, *circle_radius, *scan, *scan_step, *tolerance)?,
            StudyConfig::Turnaround {
                report_times,
                report_handles,
                ratios,
                entry_radii,
                allow_overlap,
            } => {
                let Some(sc) = scurve else {
                    return Err(self.err("study", "the Turnaround study needs a Turnaround path"));
                };
                self.turnaround_study(
                    dragon,
                    sc,
                    report_times,
                    report_handles,
                    ratios,
                    entry_radii,
                    *allow_overlap,
                    span,
                )?
            }
            StudyConfig::MaxHeadSpeed { speed_limit } => {
                let Some(turnaround) = turnaround else {
                    return Err(self.err("study", "the MaxHeadSpeed study needs a Turnaround path"));
                };
                let limit = self.num("study.speed_limit", *speed_limit, *speed_limit > 0.0, "must be > 0 m/s")?;
                Study::MaxHeadSpeed {
                    options: SpeedLimitOptions {
                        speed_limit: limit,
                        ..SpeedLimitOptions::default()
                    },
                    path: TurnaroundPath(turnaround.clone()),
                }
            }
            StudyConfig::FastestPassage {
                from,
                to,
                speed_limit,
                head_speed_limit,
                head_accel_limit,
                start_speed,
                end_speed,
                grid_step,
            } => self.fastest_passage(
                (dragon, turnaround.is_some()),
                (*from, *to),
                *speed_limit,
                (*head_speed_limit, *head_accel_limit),
                (*start_speed, *end_speed),
                *grid_step,
            )?,
            StudyConfig::TurnaroundDesign { .. } => self.turnaround_design(&c.study, scurve, dragon)?,
        })
    }

    /// Issue 16's fastest passage: every setting finite and in range; the
    /// passage's place on the path is checked by the study itself (its
    /// error names `study.from` or `study.to`).
    fn fastest_passage(
        &self,
        (dragon, on_turnaround): (&DragonSpec, bool),
        (from, to): (f64, f64),
        speed_limit: f64,
        (head_speed_limit, head_accel_limit): (Option<f64>, Option<f64>),
        (start_speed, end_speed): (Option<f64>, Option<f64>),
        grid_step: f64,
    ) -> Result<Study, SceneError> {
        let from = self.num(
            "study.from",
            from,
            from.abs() <= MAX_SIZE,
            "must be a path arc length (m)",
        )?;
        let to = self.num("study.to", to, to > from, "must be after study.from (m)")?;
        self.num("study.to", to, to.abs() <= MAX_SIZE, "must be a path arc length (m)")?;
        let limit = self.num("study.speed_limit", speed_limit, speed_limit > 0.0, "must be > 0 m/s")?;
        let positive = |field: &str, x: Option<f64>, unit: &str| -> Result<Option<f64>, SceneError> {
            x.map(|x| self.num(field, x, x > 0.0, &format!("must be > 0 {unit}")))
                .transpose()
        };
        let head_speed_limit = positive("study.head_speed_limit", head_speed_limit, "m/s")?;
        let head_accel_limit = positive("study.head_accel_limit", head_accel_limit, "m/s²")?;
        if let Some(a) = head_accel_limit {
            let v_max = head_speed_limit.map_or(limit, |h| h.min(limit));
            let time_tol = PassageOptions::default().time_tol;
            let floor = min_head_accel_limit(v_max, time_tol);
            self.num(
                "study.head_accel_limit",
                a,
                a >= floor,
                &format!(
                    "must be ≥ {floor:.3e} m/s²: below, a ramp's time (√u₁ − √u₀)/a at up to {v_max} m/s \
                     loses more than the time tolerance {time_tol:e} s to rounding"
                ),
            )?;
        }
        let speed = |field: &str, x: Option<f64>| -> Result<Option<f64>, SceneError> {
            if x.is_some() && head_accel_limit.is_none() {
                return Err(self.err(field, "a start or end speed needs study.head_accel_limit"));
            }
            x.map(|x| self.num(field, x, x >= 0.0, "must be ≥ 0 m/s")).transpose()
        };
        let start_speed = speed("study.start_speed", start_speed)?;
        let end_speed = speed("study.end_speed", end_speed)?;
        let step = self.num("study.grid_step", grid_step, grid_step > 0.0, "must be > 0 m")?;
        let max_step = max_passage_grid_step(dragon);
        self.num(
            "study.grid_step",
            step,
            step <= max_step,
            &format!(
                "must be ≤ {max_step:.4} m, a sixth of this dragon's shortest handle spacing: the limit curve \
                 kinks about twice per handle spacing (the binding handle steps back, a handle crosses a joint) \
                 and the kinks and the peak are found only where three grid samples see each"
            ),
        )?;
        if (to - from) / step > FASTEST_PASSAGE_MAX_SAMPLES as f64 {
            return Err(self.err(
                "study.grid_step",
                format!("more than {FASTEST_PASSAGE_MAX_SAMPLES} grid samples over the passage; take a larger step"),
            ));
        }
        self.work(
            "study.grid_step",
            &format!("{:.0} grid samples", ((to - from) / step).ceil()),
            ((to - from) / step).ceil() * dragon.handle_count() as f64,
            MAX_PASSAGE_WORK,
            "grid samples × handles",
        )?;
        Ok(Study::FastestPassage {
            options: PassageOptions {
                from,
                to,
                speed_limit: limit,
                head_speed_limit,
                head_accel_limit,
                start_speed,
                end_speed,
                grid_step: step,
                coil_in_end: on_turnaround.then_some(0.0),
                ..PassageOptions::default()
            },
        })
    }

    /// Refuses a study whose `work` (in `unit`s) passes `limit`, before
    /// any of it is done: `what` with this dragon is too much.
    pub(super) fn work(&self, field: &str, what: &str, work: f64, limit: f64, unit: &str) -> Result<(), SceneError> {
        if work > limit {
            return Err(self.err(
                field,
                format!(
                    "{what} with this dragon come to {work:e} {unit}, above the limit {limit:.0e}; \
                     ask for less work or use a smaller dragon"
                ),
            ));
        }
        Ok(())
    }

    /// The report handles, or the contest's (head, bodies 1, 51, 101, 151,
    /// 201 and the tail's rear handle) when none are given.
    fn handles(&self, dragon: &DragonSpec, given: &Option<Vec<usize>>) -> Result<Vec<usize>, SceneError> {
        let n = dragon.handle_count();
        let list = given.clone().unwrap_or_else(|| {
            let mut v: Vec<usize> = [0, 1, 51, 101, 151, 201].into_iter().filter(|&h| h < n - 1).collect();
            v.push(n - 1);
            v
        });
        if let Some(&bad) = list.iter().find(|&&h| h >= n) {
            return Err(self.err(
                "study.report_handles",
                format!("handle {bad} does not exist: the dragon has handles 0..={}", n - 1),
            ));
        }
        // Each handle at most once, so the list is at most the dragon's
        // handle count long (1,000,000 repeats took 3.9 GB and wrote a 332 MB
        // summary.json).
        let mut seen = vec![false; n];
        for &h in &list {
            if std::mem::replace(&mut seen[h], true) {
                return Err(self.err(
                    "study.report_handles",
                    format!("handle {h} is listed twice: each handle at most once (at most {n} handles)"),
                ));
            }
        }
        Ok(list)
    }

    /// Question 3's search on a spiral started at a turn or an angle.
    fn min_pitch(
        &self,
        path: &PathConfig,
        head_start: HeadStart,
        circle_radius: f64,
        scan: (f64, f64),
        scan_step: f64,
        tolerance: f64,
    ) -> Result<Study, SceneError> {
        let PathConfig::Spiral { .. } = path else {
            return Err(self.err("study", "MinPitch searches the pitch of a Spiral path"));
        };
        let r = self.size("study.circle_radius", circle_radius, false, "the circle radius")?;
        self.size("study.scan", scan.0, false, "the scan's start")?;
        self.size("study.scan", scan.1, false, "the scan's end")?;
        let lo = self.num("study.scan", scan.0, scan.0 > 0.0, "the scan must start above 0 m")?;
        let hi = self.num("study.scan", scan.1, scan.1 > lo, "the scan must end above its start")?;
        let step = self.num("study.scan_step", scan_step, scan_step > 0.0, "must be > 0 m")?;
        if (hi - lo) / step > 10_000.0 {
            return Err(self.err("study.scan_step", "more than 10,000 scan points; take a larger step"));
        }
        let tol = self.num("study.tolerance", tolerance, tolerance > 0.0, "must be > 0 m")?;
        let start_theta = match head_start {
            HeadStart::Turn(n) => 2.0 * std::f64::consts::PI * n,
            HeadStart::Theta(th) => th,
            _ => return Err(self.err("head.start", "MinPitch needs the start as Turn(n) or Theta(θ)")),
        };
        Ok(Study::MinPitch {
            options: MinPitchOptions {
                circle_radius: r,
                start_theta,
                scan: (lo, hi),
                scan_step: step,
                pitch_tol: tol,
                ..MinPitchOptions::default()
            },
        })
    }

    /// Question 4's turnaround and its shortening study.
    #[allow(
        clippy::too_many_arguments,
        reason = "the study section's five fields beside the S-curve and span"
    )]
    fn turnaround_study(
        &self,
        dragon: &DragonSpec,
        sc: &SCurve,
        report_times: &[f64],
        report_handles: &Option<Vec<usize>>,
        ratios: &[f64],
        entry_radii: &[f64],
        allow_overlap: bool,
        span: (f64, f64),
    ) -> Result<Study, SceneError> {
        let report_times = self.report_times(report_times, span.0, span.1, dragon.handle_count())?;
        for &k in ratios {
            self.ratio("study.ratios", k)?;
        }
        for &r in entry_radii {
            self.size("study.entry_radii", r, false, "an entry radius")?;
        }
        let candidates = ratios.len() * entry_radii.len().max(1);
        self.work(
            "study.ratios",
            &format!(
                "{candidates} shortening candidate{}",
                if candidates == 1 { "" } else { "s" }
            ),
            candidates as f64 * (dragon.handle_count() as f64).powi(2),
            MAX_SHORTENING_WORK,
            "candidates × handles²",
        )?;
        let shortening = (!ratios.is_empty()).then(|| ShorteningOptions {
            pitch: sc.spec.pitch,
            circle_radius: sc.spec.circle_radius,
            ratios: ratios.to_vec(),
            entry_radii: if entry_radii.is_empty() {
                vec![sc.spec.circle_radius]
            } else {
                entry_radii.to_vec()
            },
            ..ShorteningOptions::default()
        });
        Ok(Study::Turnaround {
            report_times,
            report_handles: self.handles(dragon, report_handles)?,
            shortening,
            allow_overlap,
        })
    }
}
