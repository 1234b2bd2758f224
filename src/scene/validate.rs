//! From a parsed [`SceneConfig`] to a checked, runnable [`Scene`].
//!
//! Every rejection names the file, the line and the field.

use super::config::{
    DragonConfig, EngineConfig, EnginePreset, HeadStart, OutputConfig, PathConfig, SceneConfig, StudyConfig,
};
use super::limits::{self, Problem};
use super::locate_field;
use crate::dragon::{BoardSpec, DragonSpec};
use crate::engine::EngineSettings;
use crate::motion::HeadIntegrator;
use crate::path::{self as formations, Path, Spiral};
use crate::path::{SCurve, TurnaroundError, TurnaroundSpec, MAX_RADIUS_RATIO};
use crate::studies::{MinPitchOptions, ShorteningOptions, SpeedLimitOptions};
use crate::units::{MeterPerSecond, Second};
use std::fmt;
use std::path::Path as FsPath;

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

/// A scene that could not be loaded, with where in the file.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("{file}: cannot read the scene: {error}")]
    Io {
        /// The file.
        file: String,
        /// The reason (part of this message, so not a separate source).
        error: std::io::Error,
    },
    /// RON syntax, an unknown or missing field, or a value of the wrong type.
    #[error("{file}:{line}:{col}: {message}")]
    Syntax {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        col: usize,
        /// What the RON reader said.
        message: String,
    },
    /// A well-formed value the models cannot use.
    #[error("{file}:{}: field `{field}`: {message}", line.map_or("?".to_string(), |l| l.to_string()))]
    Invalid {
        /// The file.
        file: String,
        /// 1-based line of the field, if found.
        line: Option<usize>,
        /// Dotted field path, e.g. `path.pitch`.
        field: String,
        /// What is wrong, in the user's terms.
        message: String,
    },
}

/// The study a scene asks for, checked.
#[derive(Clone, Debug, PartialEq)]
pub enum Study {
    /// Positions and speeds at every sample.
    Trajectory {
        /// Times (s) for the summary.
        report_times: Vec<Second>,
        /// Handles for the summary.
        report_handles: Vec<usize>,
        /// Whether boards may overlap at the start.
        allow_overlap: bool,
    },
    /// The first contact of two non-neighbour boards.
    FirstContact {
        /// Handles for the summary.
        report_handles: Vec<usize>,
    },
    /// Question 3's minimum pitch.
    MinPitch {
        /// Search settings.
        options: MinPitchOptions,
    },
    /// Question 4's turnaround.
    Turnaround {
        /// Times (s) for the summary.
        report_times: Vec<Second>,
        /// Handles for the summary.
        report_handles: Vec<usize>,
        /// The shortening study, if asked for.
        shortening: Option<ShorteningOptions>,
        /// Whether boards may overlap at the start.
        allow_overlap: bool,
    },
    /// Question 5's head-speed limit.
    MaxHeadSpeed {
        /// Search settings.
        options: SpeedLimitOptions,
    },
}

impl Study {
    /// Whether the study refuses a start at which boards overlap
    /// (`Trajectory` and `Turnaround` unless `allow_overlap`; a
    /// `FirstContact` study reports such a start as its answer).
    pub fn refuses_start_overlap(&self) -> bool {
        match self {
            Study::Trajectory { allow_overlap, .. } | Study::Turnaround { allow_overlap, .. } => !allow_overlap,
            _ => false,
        }
    }

    /// Short name used in summaries: `trajectory`, `first_contact`.
    pub fn kind(&self) -> &'static str {
        match self {
            Study::Trajectory { .. } => "trajectory",
            Study::FirstContact { .. } => "first_contact",
            Study::MinPitch { .. } => "min_pitch",
            Study::Turnaround { .. } => "turnaround",
            Study::MaxHeadSpeed { .. } => "max_head_speed",
        }
    }
    /// Handles shown in summaries.
    pub fn report_handles(&self) -> &[usize] {
        match self {
            Study::Trajectory { report_handles, .. }
            | Study::FirstContact { report_handles }
            | Study::Turnaround { report_handles, .. } => report_handles,
            Study::MinPitch { .. } | Study::MaxHeadSpeed { .. } => &[],
        }
    }
}

/// A loaded and checked scene.
#[derive(Debug)]
pub struct Scene {
    /// The file it came from (as given).
    pub file: String,
    /// The file stem, used for the output folder.
    pub stem: String,
    /// The scene's text, kept to name lines in later errors.
    pub source: String,
    /// Title.
    pub name: String,
    /// The boards.
    pub dragon: DragonSpec,
    /// The path.
    pub path: Box<dyn Path>,
    /// Native path parameter of the head at t = 0.
    pub head_q0: f64,
    /// Head speed (m/s).
    pub head_speed: MeterPerSecond,
    /// Head integrator.
    pub integrator: HeadIntegrator,
    /// Sample times (s), ascending.
    pub times: Vec<Second>,
    /// End of the time span (s).
    pub t_end: Second,
    /// The study.
    pub study: Study,
    /// What to write.
    pub outputs: OutputConfig,
    /// Engine settings, checked.
    pub engine: EngineSettings,
    /// The designed S-curve, for a `Turnaround` path.
    pub scurve: Option<SCurve>,
    /// The field that sets how tightly the path turns (`path.radius`,
    /// `path.pitch`, `path.entry_radius`, …): the one to change when the
    /// dragon cannot follow the path.
    pub turn_field: &'static str,
}

impl Scene {
    /// An error about `field` of this scene, with its line.
    pub fn error(&self, field: &str, message: impl fmt::Display) -> SceneError {
        invalid(&self.file, &self.source, field, message)
    }
}

/// The field of `path` that sets how tightly it turns.
fn turn_field(path: &PathConfig) -> &'static str {
    match path {
        PathConfig::Spiral { .. } => "path.pitch",
        PathConfig::Turnaround {
            entry_radius: Some(_), ..
        } => "path.entry_radius",
        PathConfig::Turnaround { .. } | PathConfig::DoubleSpiral { .. } => "path.circle_radius",
        PathConfig::Circle { .. } | PathConfig::FigureEight { .. } | PathConfig::Serpentine { .. } => "path.radius",
        PathConfig::Spline { .. } => "path.points",
    }
}

fn invalid(file: &str, source: &str, field: &str, message: impl fmt::Display) -> SceneError {
    SceneError::Invalid {
        file: file.to_string(),
        line: locate_field(source, field),
        field: field.to_string(),
        message: message.to_string(),
    }
}

/// Reads and checks the scene file at `file`.
pub fn load_scene(file: &FsPath) -> Result<Scene, SceneError> {
    let source = super::read_scene_file(file)?;
    parse_scene(&source, &file.display().to_string())
}

/// Parses and checks scene text; `file` names it in errors. Optional
/// fields may be written bare (`xlsx: "result1"`) or as `Some(..)`.
pub fn parse_scene(source: &str, file: &str) -> Result<Scene, SceneError> {
    check_scene(parse_config(source, file)?, source, file)
}

/// Parses scene text into its unchecked configuration.
pub fn parse_config(source: &str, file: &str) -> Result<SceneConfig, SceneError> {
    let options = ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
    // Windows editors save UTF-8 with a byte-order mark; it is not RON.
    options
        .from_str(source.strip_prefix('\u{feff}').unwrap_or(source))
        .map_err(|e| SceneError::Syntax {
            file: file.to_string(),
            line: e.span.start.line,
            col: e.span.start.col,
            message: e.code.to_string(),
        })
}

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
        let dragon = self.dragon(&c.dragon)?;
        let scurve = self.scurve(&c.path)?;
        let path: Box<dyn Path> = match &scurve {
            Some(sc) => Box::new(sc.path().map_err(|e| self.turnaround_err(&e))?),
            None => self.path(&c.path)?,
        };
        let speed = self.num("head.speed", c.head.speed, c.head.speed > 0.0, "must be > 0 m/s")?;
        let head_q0 = self.head_start(&c.path, path.as_ref(), &dragon, c.head.start)?;
        let t = &c.time;
        let start = self.num("time.start", t.start, true, "")?;
        let end = self.num("time.end", t.end, t.end >= t.start, "must not be before time.start")?;
        let step = self.num("time.step", t.step, t.step > 0.0, "must be > 0 s")?;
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
        if let HeadIntegrator::Rk4 { step: h } = c.head.integrator {
            self.num("head.integrator", h, h > 0.0, "the RK4 step must be > 0 s")?;
            self.limit(limits::rk4_steps(h, start, end))?;
        }
        self.limit(limits::precision(path.as_ref(), &dragon, head_q0, speed, start, end))?;
        let handles = |given: &Option<Vec<usize>>, field: &str| -> Result<Vec<usize>, SceneError> {
            let n = dragon.handle_count();
            let list = given.clone().unwrap_or_else(|| {
                let mut v: Vec<usize> = [0, 1, 51, 101, 151, 201].into_iter().filter(|&h| h < n - 1).collect();
                v.push(n - 1);
                v
            });
            if let Some(&bad) = list.iter().find(|&&h| h >= n) {
                return Err(self.err(
                    field,
                    format!("handle {bad} does not exist: the dragon has handles 0..={}", n - 1),
                ));
            }
            Ok(list)
        };
        let study = match &c.study {
            StudyConfig::Trajectory {
                report_times,
                report_handles,
                allow_overlap,
            } => Study::Trajectory {
                report_times: self.report_times(report_times, start, end)?,
                report_handles: handles(report_handles, "study.report_handles")?,
                allow_overlap: *allow_overlap,
            },
            StudyConfig::FirstContact { report_handles } => Study::FirstContact {
                report_handles: handles(report_handles, "study.report_handles")?,
            },
            StudyConfig::MinPitch {
                circle_radius,
                scan,
                scan_step,
                tolerance,
            } => {
                let PathConfig::Spiral { .. } = c.path else {
                    return Err(self.err("study", "MinPitch searches the pitch of a Spiral path"));
                };
                let r = self.size("study.circle_radius", *circle_radius, false, "the circle radius")?;
                self.size("study.scan", scan.0, false, "the scan's start")?;
                self.size("study.scan", scan.1, false, "the scan's end")?;
                let lo = self.num("study.scan", scan.0, scan.0 > 0.0, "the scan must start above 0 m")?;
                let hi = self.num("study.scan", scan.1, scan.1 > lo, "the scan must end above its start")?;
                let step = self.num("study.scan_step", *scan_step, *scan_step > 0.0, "must be > 0 m")?;
                if (hi - lo) / step > 10_000.0 {
                    return Err(self.err("study.scan_step", "more than 10,000 scan points; take a larger step"));
                }
                let tol = self.num("study.tolerance", *tolerance, *tolerance > 0.0, "must be > 0 m")?;
                let start_theta = match c.head.start {
                    HeadStart::Turn(n) => 2.0 * std::f64::consts::PI * n,
                    HeadStart::Theta(th) => th,
                    _ => return Err(self.err("head.start", "MinPitch needs the start as Turn(n) or Theta(θ)")),
                };
                Study::MinPitch {
                    options: MinPitchOptions {
                        circle_radius: r,
                        start_theta,
                        scan: (lo, hi),
                        scan_step: step,
                        pitch_tol: tol,
                        ..MinPitchOptions::default()
                    },
                }
            }
            StudyConfig::Turnaround {
                report_times,
                report_handles,
                ratios,
                entry_radii,
                allow_overlap,
            } => {
                let Some(sc) = &scurve else {
                    return Err(self.err("study", "the Turnaround study needs a Turnaround path"));
                };
                let report_times = self.report_times(report_times, start, end)?;
                for &k in ratios {
                    self.ratio("study.ratios", k)?;
                }
                for &r in entry_radii {
                    self.size("study.entry_radii", r, false, "an entry radius")?;
                }
                let shortening = (!ratios.is_empty()).then(|| ShorteningOptions {
                    pitch: sc.spec.pitch,
                    circle_radius: sc.spec.circle_radius,
                    ratios: ratios.clone(),
                    entry_radii: if entry_radii.is_empty() {
                        vec![sc.spec.circle_radius]
                    } else {
                        entry_radii.clone()
                    },
                    ..ShorteningOptions::default()
                });
                Study::Turnaround {
                    report_times,
                    report_handles: handles(report_handles, "study.report_handles")?,
                    shortening,
                    allow_overlap: *allow_overlap,
                }
            }
            StudyConfig::MaxHeadSpeed { speed_limit } => {
                if scurve.is_none() {
                    return Err(self.err("study", "the MaxHeadSpeed study needs a Turnaround path"));
                }
                let limit = self.num("study.speed_limit", *speed_limit, *speed_limit > 0.0, "must be > 0 m/s")?;
                Study::MaxHeadSpeed {
                    options: SpeedLimitOptions {
                        speed_limit: limit,
                        ..SpeedLimitOptions::default()
                    },
                }
            }
        };
        if let Some(x) = &c.outputs.xlsx {
            if x.is_empty() || x.contains(['/', '\\']) || x.starts_with('.') {
                return Err(self.err(
                    "outputs.xlsx",
                    format!("must be a plain file stem such as \"result1\", got {x:?}"),
                ));
            }
            self.limit(limits::xlsx_columns(times.len()))?;
        }
        if let Some(d) = c.outputs.xlsx_decimals {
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
        let stem = FsPath::new(self.file)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scene".into());
        Ok(Scene {
            file: self.file.to_string(),
            name: c.name.clone().unwrap_or_else(|| stem.clone()),
            stem,
            source: self.source.to_string(),
            dragon,
            path,
            head_q0,
            head_speed: speed,
            integrator: c.head.integrator,
            times,
            t_end: end,
            study,
            outputs: c.outputs.clone(),
            engine: self.engine(&c.engine)?,
            scurve,
            turn_field: turn_field(&c.path),
        })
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
    fn report_times(&self, times: &[f64], start: f64, end: f64) -> Result<Vec<f64>, SceneError> {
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

    fn engine(&self, e: &EngineConfig) -> Result<EngineSettings, SceneError> {
        let mut s = match e.preset {
            EnginePreset::Accurate => EngineSettings::accurate(),
            EnginePreset::Fast => EngineSettings::fast(),
        };
        if let Some(v) = e.step_hz {
            s.step_hz = v;
        }
        if let Some(v) = e.substeps {
            s.substeps = v;
        }
        if let Some(v) = e.path_correction {
            s.path_correction = v;
        }
        if let Some(v) = e.joint_tolerance {
            s.joint_tolerance = v;
        }
        if let Some(v) = e.path_tolerance {
            s.path_tolerance = v;
        }
        s.validate().map_err(|err| match &err {
            crate::engine::EngineError::InvalidSetting { field, .. } => self.err(&format!("engine.{field}"), &err),
            _ => self.err("engine", &err),
        })?;
        Ok(s)
    }

    fn dragon(&self, d: &DragonConfig) -> Result<DragonSpec, SceneError> {
        let boards: Vec<BoardSpec> = match d {
            DragonConfig::Standard {
                head_length,
                body_length,
                tail_length,
                body_count,
                width,
                hole_offset,
            } => {
                if *body_count > MAX_BOARDS - 2 {
                    return Err(self.err(
                        "dragon.body_count",
                        format!("{body_count} boards; at most {}", MAX_BOARDS - 2),
                    ));
                }
                let w = self.size("dragon.width", *width, false, "the width")?;
                let h = self.size("dragon.hole_offset", *hole_offset, true, "the hole offset")?;
                for (field, len) in [
                    ("dragon.head_length", head_length),
                    ("dragon.body_length", body_length),
                    ("dragon.tail_length", tail_length),
                ] {
                    self.size(field, *len, false, "a board length")?;
                    self.num(
                        field,
                        *len,
                        *len > 2.0 * h,
                        &format!(
                            "must exceed twice the hole offset ({} m), so that the handle spacing is > 0",
                            2.0 * h
                        ),
                    )?;
                }
                return Ok(DragonSpec::standard(
                    *head_length,
                    *body_length,
                    *tail_length,
                    *body_count,
                    w,
                    h,
                ));
            }
            DragonConfig::Boards(list) => list.clone(),
        };
        if boards.is_empty() || boards.len() > MAX_BOARDS {
            return Err(self.err("dragon", format!("needs 1..={MAX_BOARDS} boards, got {}", boards.len())));
        }
        for (k, b) in boards.iter().enumerate() {
            let f = |name: &str| format!("dragon.{name}");
            let ctx = format!("board {} ", k + 1);
            self.size(&f("width"), b.width, false, &format!("{ctx}width"))?;
            self.size(&f("hole_offset"), b.hole_offset, true, &format!("{ctx}hole offset"))?;
            self.size(&f("length"), b.length, false, &format!("{ctx}length"))?;
            self.num(
                &f("width"),
                b.width,
                b.width > 0.0,
                &format!("{ctx}width must be > 0 m"),
            )?;
            self.num(
                &f("hole_offset"),
                b.hole_offset,
                b.hole_offset >= 0.0,
                &format!("{ctx}hole offset must be ≥ 0 m"),
            )?;
            self.num(
                &f("length"),
                b.length,
                b.spacing() > 0.0,
                &format!("{ctx}length must exceed twice its hole offset, so that the handle spacing is > 0"),
            )?;
        }
        Ok(DragonSpec::new(boards))
    }

    fn path(&self, p: &PathConfig) -> Result<Box<dyn Path>, SceneError> {
        match p {
            PathConfig::Spiral {
                pitch,
                direction,
                rotation,
                mirrored,
            } => {
                self.size("path.pitch", *pitch, false, "the pitch")?;
                self.num("path.rotation", *rotation, true, "")?;
                Ok(Box::new(Spiral::new(*pitch, *direction, *rotation, *mirrored)))
            }
            PathConfig::Turnaround { .. } => Err(self.err("path", "a Turnaround path is built from its S-curve")),
            PathConfig::Circle { radius, laps } => {
                self.count("path.laps", *laps, 1000)?;
                self.size("path.radius", *radius, false, "the radius")?;
                Ok(Box::new(
                    formations::circle(*radius, *laps).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::FigureEight { radius, laps } => {
                self.count("path.laps", *laps, 1000)?;
                self.size("path.radius", *radius, false, "the radius")?;
                Ok(Box::new(
                    formations::figure_eight(*radius, *laps).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::Serpentine { radius, arcs, lead_in } => {
                self.count("path.arcs", *arcs, 10_000)?;
                self.size("path.radius", *radius, false, "the radius")?;
                self.size("path.lead_in", *lead_in, true, "the lead-in")?;
                Ok(Box::new(
                    formations::serpentine(*radius, *arcs, *lead_in).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::DoubleSpiral {
                pitch,
                circle_radius,
                ratio,
            } => {
                self.size("path.pitch", *pitch, false, "the pitch")?;
                self.size("path.circle_radius", *circle_radius, false, "the circle radius")?;
                self.ratio("path.ratio", *ratio)?;
                self.limit(limits::scurve(*pitch, *circle_radius, None))?;
                Ok(Box::new(
                    formations::double_spiral(*pitch, *circle_radius, *ratio).map_err(|e| self.formation_err(&e))?,
                ))
            }
            PathConfig::Spline {
                points,
                closed,
                laps,
                lead_in,
            } => {
                if points.len() > 10_000 {
                    return Err(self.err("path.points", "at most 10,000 points"));
                }
                self.count("path.laps", *laps, 1000)?;
                for &(x, y) in points {
                    self.num(
                        "path.points",
                        x,
                        x.abs() <= MAX_SIZE,
                        "coordinates must lie in -1e9..=1e9 m",
                    )?;
                    self.num(
                        "path.points",
                        y,
                        y.abs() <= MAX_SIZE,
                        "coordinates must lie in -1e9..=1e9 m",
                    )?;
                }
                self.size("path.lead_in", *lead_in, true, "the lead-in")?;
                let pts: Vec<nalgebra::Point2<f64>> =
                    points.iter().map(|&(x, y)| nalgebra::Point2::new(x, y)).collect();
                let opts = formations::SplineOptions {
                    closed: *closed,
                    laps: *laps,
                    lead_in: *lead_in,
                };
                Ok(Box::new(
                    formations::spline(&pts, opts).map_err(|e| self.formation_err(&e))?,
                ))
            }
        }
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

    fn head_start(
        &self,
        cfg: &PathConfig,
        path: &dyn Path,
        dragon: &DragonSpec,
        start: HeadStart,
    ) -> Result<f64, SceneError> {
        let field = "head.start";
        let spiral = match cfg {
            PathConfig::Spiral {
                pitch,
                direction,
                rotation,
                mirrored,
            } => Some(Spiral::new(*pitch, *direction, *rotation, *mirrored)),
            _ => None,
        };
        let theta = |th: f64| -> Result<f64, SceneError> {
            let sp = spiral
                .as_ref()
                .ok_or_else(|| self.err(field, "Turn and Theta need a spiral path; use ArcLength or Point"))?;
            self.num(field, th, th >= 0.0, "the polar angle must be ≥ 0 rad")?;
            Ok(sp.q_of_theta(th))
        };
        match start {
            HeadStart::Turn(n) => {
                self.num(field, n, n >= 0.0, "the turn number must be ≥ 0")?;
                theta(2.0 * std::f64::consts::PI * n)
            }
            HeadStart::Theta(th) => theta(th),
            HeadStart::ArcLength(s) => {
                let (lo, hi) = path.s_range();
                self.num(
                    field,
                    s,
                    s >= lo && s <= hi,
                    &format!("the arc length must lie on the path, {lo}..={hi} m"),
                )?;
                Ok(path.q_of_s(s))
            }
            HeadStart::Fit => {
                let s = formations::start_for(path, dragon.spacings()).map_err(|e| match e {
                    // No start helps a path tighter than a board: its size is to change.
                    formations::FormationError::TooCurved { .. } => self.err(turn_field(cfg), e),
                    _ => self.err(field, e),
                })?;
                Ok(path.q_of_s(s))
            }
            HeadStart::Point(x, y) => {
                self.num(field, x, true, "")?;
                self.num(field, y, true, "")?;
                let p = nalgebra::Point2::new(x, y);
                let q = match &spiral {
                    Some(sp) => sp.theta_of_point(p, 1e-6).map(|th| sp.q_of_theta(th)),
                    None => path.nearest_q(p, path.q_of_s(0.0)),
                };
                match q {
                    Some(q) if (path.sample(q).point - p).norm() <= 1e-6 => Ok(q),
                    _ => Err(self.err(
                        field,
                        format!("the point ({x}, {y}) is not on the path (within 1e-6 m)"),
                    )),
                }
            }
        }
    }
}
