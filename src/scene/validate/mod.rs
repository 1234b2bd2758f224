//! From a parsed [`SceneConfig`] to a checked, runnable [`Scene`]: the
//! checker's core and the top-level fields here, one file per larger
//! section (`dragon`, `path` with the head's start, `engine`).
//!
//! Every rejection names the file, the line and the field.

mod dragon;
mod engine;
mod head;
mod path;
mod study;
mod turnaround_design;

use super::checked::{invalid, path_end, turn_field, Scene, SceneError};
use crate::dragon::DragonSpec;
use crate::motion::{HeadIntegrator, HeadMotion, HeadSpec};
use crate::output::OutputConfig;
use crate::path::{self as formations, Path};
use crate::path::{SCurve, TurnaroundError, TurnaroundSpec, MAX_RADIUS_RATIO};
use crate::scene::config::{PathConfig, SceneConfig, TimeConfig};
use crate::scene::limits::{self, Problem};
use std::fmt;
use std::path::Path as FsPath;
use std::sync::Arc;

/// Largest number of samples × handles a scene may ask for (each cell
/// holds about 50 bytes of state and 50 bytes of CSV).
pub const MAX_TABLE_CELLS: usize = 10_000_000;
/// Largest number of boards.
pub const MAX_BOARDS: usize = 100_000;

/// Smallest size (m) a scene may give a board, a pitch or a radius: the
/// accuracy to which the analytic model places handles. Below it (down to
/// subnormal numbers such as 5e-324, whose reciprocals overflow) the models
/// would divide by sizes they cannot resolve.
pub const MIN_SIZE: f64 = 1e-9;

/// Largest size (m) a scene may give a board, a pitch or a radius (a
/// million kilometres). Products of a few such sizes (a board's area, a
/// squared distance) stay far inside double precision's range; without a
/// bound, boards 1e155 m wide overflowed the overlap test to infinity and
/// were accepted.
pub const MAX_SIZE: f64 = 1e9;

/// Checks a configuration read from `source` (the text, for line numbers).
pub fn check_scene(config: SceneConfig, source: &str, file: &str) -> Result<Scene, SceneError> {
    Checker { file, source }.scene(config)
}

struct Checker<'a> {
    file: &'a str,
    source: &'a str,
}

impl Checker<'_> {
    fn err(&self, field: &str, message: impl fmt::Display) -> SceneError {
        invalid(self.file, self.source, field, message)
    }

    /// A broken [`limits`] check as an error at its field.
    fn limit(&self, check: Result<(), Problem>) -> Result<(), SceneError> {
        check.map_err(|(field, message)| self.err(field, message))
    }

    /// `value` must be finite and satisfy `ok`, else `what` is the complaint.
    fn num(&self, field: &str, value: f64, ok: bool, what: &str) -> Result<f64, SceneError> {
        if !value.is_finite() {
            return Err(self.err(field, format!("must be a finite number, got {value}")));
        }
        if !ok {
            return Err(self.err(field, format!("{what}, got {value}")));
        }
        Ok(value)
    }

    fn scene(&self, c: SceneConfig) -> Result<Scene, SceneError> {
        let stem = FsPath::new(self.file)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scene".into());
        let name = self.name(c.name.as_deref(), &stem)?;
        let dragon = self.dragon(&c.dragon)?;
        let scurve = self.scurve(&c.path)?;
        let turnaround = match &scurve {
            Some(sc) => Some(Arc::new(sc.path().map_err(|e| self.turnaround_err(&e))?)),
            None => None,
        };
        let path: Arc<dyn Path> = match &turnaround {
            Some(p) => p.clone(),
            None => Arc::from(self.path(&c.path)?),
        };
        let speed = self.num("head.speed", c.head.speed, c.head.speed > 0.0, "must be > 0 m/s")?;
        let head_q0 = self.head_start(&c.path, path.as_ref(), &dragon, c.head.start)?;
        let times = self.times(&c.time, &dragon)?;
        let (start, end) = (c.time.start, c.time.end);
        if let HeadIntegrator::Rk4 { step: h } = c.head.integrator {
            self.num("head.integrator", h, h > 0.0, "the RK4 step must be > 0 s")?;
            self.limit(limits::rk4_steps(h, start, end))?;
        }
        let head_profile = self.head_profile(&c.head)?;
        match &head_profile {
            None => self.limit(limits::precision(path.as_ref(), &dragon, head_q0, speed, start, end))?,
            Some(profile) => {
                let head = HeadMotion::with_profile(
                    path.as_ref(),
                    HeadSpec::closed_form(head_q0, speed),
                    Some(profile.clone()),
                );
                let heads = [head.s_at(start), head.s_at(end)];
                self.limit(limits::precision_at(path.as_ref(), &dragon, heads))?;
            }
        }
        let study = self.study(&c, &dragon, scurve.as_ref(), turnaround.as_ref(), (start, end))?;
        if head_profile.is_some() {
            self.profile_study(&study)?;
        }
        self.outputs(&c.outputs, times.len(), dragon.handle_count())?;
        let engine = self.engine(&c.engine, dragon.board_count())?;
        Ok(Scene {
            file: self.file.to_string(),
            name,
            stem,
            source: self.source.to_string(),
            dragon,
            path,
            head_q0,
            head_speed: speed,
            integrator: c.head.integrator,
            head_profile,
            times,
            t_end: end,
            study,
            outputs: c.outputs.clone(),
            engine,
            scurve,
            turn_field: turn_field(&c.path),
            path_end: path_end(&c.path),
        })
    }

    /// The scene's title, `name` or else the file's `stem`: one line of
    /// text with no control character (U+0000–U+001F, tab and newline
    /// included, U+007F–U+009F), no line or paragraph separator (U+2028,
    /// U+2029), and neither U+FFFE nor U+FFFF. The title
    /// goes into the pictures' SVG, the animation page and the summaries,
    /// and XML cannot hold most of these at all (an SVG with U+0001 in its
    /// title is not XML); a terminal acts on the rest.
    fn name(&self, name: Option<&str>, stem: &str) -> Result<String, SceneError> {
        let text = name.unwrap_or(stem);
        if let Some((i, c)) = text
            .chars()
            .enumerate()
            .find(|&(_, c)| c.is_control() || matches!(c, '\u{2028}' | '\u{2029}' | '\u{fffe}' | '\u{ffff}'))
        {
            let what = match name {
                Some(_) => "the name".to_string(),
                None => format!("the default name, the file's stem {stem:?},"),
            };
            let fix = match name {
                Some(_) => "write it without (a name is one line of text; SVG and XML cannot hold such characters)",
                None => "give the scene a `name`, or rename the file (SVG and XML cannot hold such characters)",
            };
            return Err(self.err(
                "name",
                format!(
                    "{what} holds U+{:04X}, {}, at character {}; {fix}",
                    c as u32,
                    if c.is_control() {
                        "a control character"
                    } else if matches!(c, '\u{2028}' | '\u{2029}') {
                        "a line or paragraph separator"
                    } else {
                        "a noncharacter"
                    },
                    i + 1
                ),
            ));
        }
        Ok(text.to_string())
    }

    /// The sample times of the time span: `start`, every `step`, and `end`;
    /// at most [`MAX_TABLE_CELLS`] samples × handles.
    fn times(&self, t: &TimeConfig, dragon: &DragonSpec) -> Result<Vec<f64>, SceneError> {
        let start = self.num("time.start", t.start, true, "")?;
        let end = self.num("time.end", t.end, t.end >= t.start, "must not be before time.start")?;
        let step = self.num("time.step", t.step, t.step > 0.0, "must be > 0 s")?;
        self.limit(limits::time_step(step, start, end))?;
        let count = ((end - start) / step + 1e-9).floor() + 1.0;
        if count * dragon.handle_count() as f64 > MAX_TABLE_CELLS as f64 {
            return Err(self.err(
                "time.step",
                format!(
                    "{count} samples × {} handles exceeds the limit of {MAX_TABLE_CELLS} table cells",
                    dragon.handle_count()
                ),
            ));
        }
        let mut times: Vec<f64> = (0..count as usize).map(|k| start + k as f64 * step).collect();
        if times.last().is_some_and(|&l| end - l > 1e-9 * step) {
            times.push(end);
        }
        Ok(times)
    }

    /// The `outputs` section: a plain workbook stem, within the workbook's
    /// columns for `samples` samples, and decimals a double holds.
    fn outputs(&self, o: &OutputConfig, samples: usize, handles: usize) -> Result<(), SceneError> {
        if let Some(x) = &o.xlsx {
            if x.is_empty() || x.contains(['/', '\\']) || x.starts_with('.') {
                return Err(self.err(
                    "outputs.xlsx",
                    format!("must be a plain file stem such as \"result1\", got {x:?}"),
                ));
            }
            self.limit(limits::xlsx_columns(samples))?;
            self.limit(limits::xlsx_cells(samples, handles))?;
        }
        if let Some(d) = o.xlsx_decimals {
            if d > limits::MAX_XLSX_DECIMALS {
                return Err(self.err(
                    "outputs.xlsx_decimals",
                    format!(
                        "{d} decimals is more than a double holds for metres (at most {}); \
                         use None for full precision",
                        limits::MAX_XLSX_DECIMALS
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The S-curve of a `Turnaround` path (checked), or `None`.
    fn scurve(&self, p: &PathConfig) -> Result<Option<SCurve>, SceneError> {
        let PathConfig::Turnaround {
            pitch,
            circle_radius,
            ratio,
            entry_radius,
        } = p
        else {
            return Ok(None);
        };
        self.size("path.pitch", *pitch, false, "the pitch")?;
        self.size("path.circle_radius", *circle_radius, false, "the circle radius")?;
        self.ratio("path.ratio", *ratio)?;
        if let Some(r) = entry_radius {
            self.size("path.entry_radius", *r, false, "the entry radius")?;
        }
        self.limit(limits::scurve(*pitch, *circle_radius, *entry_radius))?;
        let spec = TurnaroundSpec {
            pitch: *pitch,
            circle_radius: *circle_radius,
            ratio: *ratio,
            entry_radius: *entry_radius,
        };
        SCurve::design(spec).map(Some).map_err(|e| self.turnaround_err(&e))
    }

    /// A formation that cannot be built, blamed on the field to change.
    fn formation_err(&self, e: &formations::FormationError) -> SceneError {
        let field = e.field().map_or("path".to_string(), |f| format!("path.{f}"));
        self.err(&field, e)
    }

    /// A turnaround that cannot be built, blamed on the field to change.
    fn turnaround_err(&self, e: &TurnaroundError) -> SceneError {
        let field = e.field().map_or("path".to_string(), |f| format!("path.{f}"));
        self.err(&field, e)
    }

    /// Every report time lies in the time span; returned sorted, each
    /// once (times within 1e-9 s of each other are one). Times between
    /// samples are kept: the models place the chain at any time.
    fn report_times(&self, times: &[f64], start: f64, end: f64, handles: usize) -> Result<Vec<f64>, SceneError> {
        self.limit(limits::report_times(times.len(), handles))?;
        for &rt in times {
            self.num(
                "study.report_times",
                rt,
                rt >= start && rt <= end,
                &format!("report times must lie in time.start..=time.end = {start}..={end}"),
            )?;
        }
        let mut sorted = times.to_vec();
        sorted.sort_by(f64::total_cmp);
        sorted.dedup_by(|b, a| *b - *a <= 1e-9);
        Ok(sorted)
    }

    /// A size (m): finite and within [`MIN_SIZE`]..=[`MAX_SIZE`] (or
    /// 0..=[`MAX_SIZE`] when `zero_ok`); `what` names it in the message.
    fn size(&self, field: &str, value: f64, zero_ok: bool, what: &str) -> Result<f64, SceneError> {
        let (lo, sign) = if zero_ok { (0.0, "≥ 0") } else { (MIN_SIZE, "> 0") };
        if !(value >= 0.0 && (zero_ok || value > 0.0)) {
            return self.num(field, value, false, &format!("{what} must be {sign} m"));
        }
        self.num(
            field,
            value,
            (lo..=MAX_SIZE).contains(&value),
            &format!(
                "{what} must lie in {lo:e}..={MAX_SIZE:e} m (the model places handles to 1e-9 m and cannot \
                 resolve less; a million kilometres is beyond any dance and keeps products of sizes far from \
                 overflowing)"
            ),
        )
    }

    /// An S-curve's radius ratio: finite and within
    /// 1/[`MAX_RADIUS_RATIO`]..=[`MAX_RADIUS_RATIO`].
    fn ratio(&self, field: &str, k: f64) -> Result<f64, SceneError> {
        self.num(
            field,
            k,
            (1.0 / MAX_RADIUS_RATIO..=MAX_RADIUS_RATIO).contains(&k),
            "the radius ratio must lie in 1e-4..=1e4 (beyond it the smaller arc is too small beside the larger \
             for double precision to keep them tangent)",
        )
    }

    /// A whole number of at most `max`.
    fn count(&self, field: &str, n: u32, max: u32) -> Result<(), SceneError> {
        if n > max {
            return Err(self.err(field, format!("at most {max}, got {n}")));
        }
        Ok(())
    }
}
