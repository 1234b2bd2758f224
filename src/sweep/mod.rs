//! Sweeps: one scene run over a grid of `--set` values, in parallel, with
//! the study's figures per grid point.
//!
//! The grid is never built: its size is checked against
//! [`MAX_SWEEP_POINTS`] before anything runs, and each point's values are
//! computed from its index. Each point's report is reduced to its
//! [`SweepPoint`] (a few numbers) as soon as it is done, so the memory of a
//! sweep is that of the points running at once plus a few numbers per point.
//! Errors caused by a `--set` value name that `--set` argument.
//!
//! Beyond one machine (see `docs/cluster.md`): [`run_shard`] runs the
//! `K`-th of `N` deterministic pieces of the grid ([`Shard`]), streaming
//! each point to `OUT/STEM-sweep/shard-K-of-N.csv` as it finishes
//! ([`shard_file`]) and resuming from the points already there;
//! [`sweep_merge`] checks the shards and writes `sweep.csv` and `sweep.svg`.
//! The unsharded sweep ([`sweep_to_folder`] without a shard) is shard 1 of 1
//! merged, so the merged bytes are the unsharded bytes.

mod merge;
mod shard;
pub mod shard_file;
mod shard_read;
mod stream;

pub use self::merge::{sweep_merge, Merged};
pub use self::shard::{parse_shard, Shard, ShardError, ShardSpec, KUBERNETES_VAR, SLURM_VAR};
pub use self::shard_file::{ShardFileError, ShardHeader};
pub use self::stream::{run_shard, ShardDone};

use crate::analytic::min_separation_of;
use crate::cancel::CancelToken;
use crate::numeric::readable;
use crate::output::{Report, TableContact};
use crate::run::run_analytic_cancellable;
use crate::scene::{apply_overrides, check_scene, parse_config, Override, SceneConfig, SceneError, MAX_SWEEP_POINTS};
use crate::units::{Meter, MeterPerSecond, Second};
use rayon::prelude::*;

/// The figures of one grid point.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    /// The values set, in the order of the overrides.
    pub values: Vec<(String, f64)>,
    /// First contact time (s): a contact study's, or for a `Trajectory` or
    /// `Turnaround` table the first contact its span's search found (`None`
    /// also where that search stopped early, at its work limit or stalled,
    /// see [`crate::output::TableContact::Unsettled`]).
    pub collision_time: Option<Second>,
    /// The touching boards (0-based; `sweep.csv` numbers them from 1), with
    /// `collision_time`.
    pub colliding_boards: Option<(usize, usize)>,
    /// Smallest separating-axis gap (m) between non-neighbour boards over the
    /// samples (0 at a contact).
    pub min_separation: Meter,
    /// Largest handle speed (m/s) over the samples.
    pub peak_speed: MeterPerSecond,
    /// Handle with the largest speed.
    pub peak_handle: usize,
    /// Sample time (s) of the largest speed.
    pub peak_time: Second,
}

/// Why a sweep failed.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The scene itself (or a field no `--set` touched) is at fault.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// A value given by `--set` is at fault.
    #[error("--set {field}={}: {message}", readable(*value))]
    Set {
        /// The field set.
        field: String,
        /// The value at the failing grid point.
        value: f64,
        /// What is wrong, naming the field the models blame.
        message: String,
    },
    /// Two `--set`s of one field.
    #[error("--set {field}: {message}")]
    SetTwice {
        /// The later `--set`'s field, as given.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// `--shard` cannot be used.
    #[error(transparent)]
    Shard(#[from] ShardError),
    /// A shard file cannot be used.
    #[error(transparent)]
    ShardFile(#[from] ShardFileError),
    /// The output cannot be written.
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
    /// `sweep.csv` or `sweep.svg` cannot be made.
    #[error("{0}")]
    Write(String),
    /// The shards in a folder cannot be merged.
    #[error("{}: cannot merge: {}", dir.display(), problems.join("; "))]
    Merge {
        /// The sweep folder.
        dir: std::path::PathBuf,
        /// Every problem found, each naming its shard file.
        problems: Vec<String>,
    },
    /// The grid has too many points.
    #[error("--set: the grid has {points:.3e} points ({counts}); at most {MAX_SWEEP_POINTS}")]
    TooLarge {
        /// Its number of points.
        points: f64,
        /// Each `--set`'s value count, as `a × b`.
        counts: String,
    },
}

/// Number of grid points, refused past [`MAX_SWEEP_POINTS`] (computed
/// without building the grid, and without overflow).
pub fn grid_size(overrides: &[Override]) -> Result<usize, SweepError> {
    let points: f64 = overrides.iter().map(|o| o.values.len() as f64).product();
    if points > MAX_SWEEP_POINTS as f64 {
        let counts: Vec<String> = overrides.iter().map(|o| o.values.len().to_string()).collect();
        return Err(SweepError::TooLarge {
            points,
            counts: counts.join(" × "),
        });
    }
    Ok(points as usize)
}

/// The values of grid point `index` (the last override varies fastest).
pub fn grid_point(overrides: &[Override], mut index: usize) -> Vec<(String, f64)> {
    let mut values = vec![(String::new(), 0.0); overrides.len()];
    for (slot, o) in values.iter_mut().zip(overrides).rev() {
        let n = o.values.len().max(1);
        *slot = (o.field.clone(), o.values.get(index % n).copied().unwrap_or(f64::NAN));
        index /= n;
    }
    values
}

/// Runs the scene text `source` (from `file`) at every grid point, in
/// parallel; `on_point` is called as each point finishes (for progress).
pub fn sweep(
    source: &str,
    file: &str,
    overrides: &[Override],
    on_point: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>, SweepError> {
    sweep_cancellable(source, file, overrides, on_point, &CancelToken::default())
}

/// Like [`sweep`], but every point's run stops at its next chain solve once
/// `cancel` is cancelled (the points not started fail at once), the sweep
/// failing with [`SceneError::Cancelled`].
pub fn sweep_cancellable(
    source: &str,
    file: &str,
    overrides: &[Override],
    on_point: &(dyn Fn() + Sync),
    cancel: &CancelToken,
) -> Result<Vec<SweepPoint>, SweepError> {
    let n = grid_size(overrides)?;
    let base = parse_config(source, file)?;
    (0..n)
        .into_par_iter()
        .map(|k| {
            let point = run_point_cancellable(&base, source, file, overrides, k, cancel)?;
            on_point();
            Ok(point)
        })
        .collect()
}

/// Runs grid point `index` of the scene `base` (parsed from `source`, from
/// `file`).
fn run_point(
    base: &SceneConfig,
    source: &str,
    file: &str,
    overrides: &[Override],
    index: usize,
) -> Result<SweepPoint, SweepError> {
    run_point_cancellable(base, source, file, overrides, index, &CancelToken::default())
}

/// [`run_point`], its run stopping once `cancel` is cancelled.
fn run_point_cancellable(
    base: &SceneConfig,
    source: &str,
    file: &str,
    overrides: &[Override],
    index: usize,
    cancel: &CancelToken,
) -> Result<SweepPoint, SweepError> {
    let values = grid_point(overrides, index);
    let config = apply_overrides(base, &values).map_err(|(field, message)| SweepError::Set {
        value: values.iter().find(|v| v.0 == field).map_or(f64::NAN, |v| v.1),
        field,
        message,
    })?;
    let scene = check_scene(config, source, file).map_err(|e| at_point(e, &values))?;
    let report = run_analytic_cancellable(&scene, cancel).map_err(|e| at_point(e, &values))?;
    Ok(figures(&report, values))
}

/// What [`sweep_to_folder`] did.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepDone {
    /// One shard ran; its file is complete.
    Shard(ShardDone),
    /// The whole grid ran and `sweep.csv` (and `sweep.svg`) were written.
    Whole {
        /// The shard-1-of-1 run.
        run: ShardDone,
        /// The bytes of `sweep.csv`.
        csv: Vec<u8>,
    },
}

/// The `sweep` command: runs `shard` of the grid (or, with `None`, the whole
/// grid as shard 1 of 1 and then writes `sweep.csv` and `sweep.svg`) into the
/// sweep folder `dir` (`OUT/STEM-sweep`), streaming, with `resume`
/// continuing from the points already written.
pub fn sweep_to_folder(
    source: &str,
    file: &str,
    overrides: &[Override],
    dir: &std::path::Path,
    shard: Option<Shard>,
    resume: bool,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<SweepDone, SweepError> {
    let run = run_shard(
        source,
        file,
        overrides,
        shard.unwrap_or(Shard::WHOLE),
        dir,
        resume,
        progress,
    )?;
    if shard.is_some() {
        return Ok(SweepDone::Shard(run));
    }
    let header = ShardHeader::new(source, overrides, grid_size(overrides)?, Shard::WHOLE);
    let points = merge::read_points(dir, &header, std::slice::from_ref(&run.path))?;
    let csv = merge::write_sweep(dir, &points)?;
    Ok(SweepDone::Whole { run, csv })
}

/// An error at a grid point: blamed on the `--set` whose field it names
/// (or one inside it: `path` for `path.pitch`), else the scene's error with
/// the grid point added to its message.
fn at_point(e: SceneError, values: &[(String, f64)]) -> SweepError {
    let SceneError::Invalid {
        file,
        line,
        field,
        message,
    } = e
    else {
        return e.into();
    };
    let within =
        |set: &str| set == field || set.starts_with(&format!("{field}.")) || field.starts_with(&format!("{set}."));
    if let Some((set, value)) = values.iter().find(|(set, _)| within(set)) {
        return SweepError::Set {
            field: set.clone(),
            value: *value,
            message: format!("field `{field}`: {message}"),
        };
    }
    let at: Vec<String> = values.iter().map(|(f, v)| format!("{f}={}", readable(*v))).collect();
    SweepError::Scene(SceneError::Invalid {
        file,
        line,
        field,
        message: format!("{message} (at {})", at.join(", ")),
    })
}

/// The figures of one report.
pub fn figures(report: &Report, values: Vec<(String, f64)>) -> SweepPoint {
    let (mut peak_speed, mut peak_handle, mut peak_time) = (f64::NEG_INFINITY, 0, 0.0);
    for st in &report.states {
        for (h, &v) in st.speed.iter().enumerate() {
            if v > peak_speed {
                (peak_speed, peak_handle, peak_time) = (v, h, st.t);
            }
        }
    }
    // A table of free motion has its span searched for the first contact
    // (`Report::table_contact`): it is the point's contact as a contact
    // study's is.
    let contact = report
        .contact
        .as_ref()
        .map(|c| (c.time, c.boards))
        .or(match report.table_contact {
            TableContact::Found { time, boards, .. } => Some((time, boards)),
            _ => None,
        });
    let min_separation = if contact.is_some() {
        0.0
    } else {
        report
            .states
            .iter()
            .map(|st| sampled_min_gap(report, st))
            .fold(f64::INFINITY, f64::min)
    };
    SweepPoint {
        values,
        collision_time: contact.map(|c| c.0),
        colliding_boards: contact.map(|c| c.1),
        min_separation,
        peak_speed,
        peak_handle,
        peak_time,
    }
}

/// Smallest gap between non-neighbour boards at one state (pairs whose
/// bounding circles are more than 1 m apart are skipped: their gap is larger).
fn sampled_min_gap(report: &Report, st: &crate::chain::ChainState) -> Meter {
    min_separation_of(&report.dragon, st, 1.0).map_or(f64::INFINITY, |g| g.gap)
}

/// The figure of a sweep over its first swept field: first contact time
/// (contact studies), smallest separation and peak speed against the value.
pub fn sweep_figure(points: &[SweepPoint]) -> Result<Vec<u8>, crate::output::PlotError> {
    use crate::output::{sweep_plot, ImageFormat, SweepSeries};
    let x = |p: &SweepPoint| p.values.first().map_or(f64::NAN, |v| v.1);
    let label = points
        .first()
        .and_then(|p| p.values.first())
        .map_or("value".to_string(), |v| v.0.clone());
    let mut series = Vec::new();
    if points.iter().any(|p| p.collision_time.is_some()) {
        series.push(SweepSeries {
            label: "first contact (s)".into(),
            points: points
                .iter()
                .map(|p| (x(p), p.collision_time.unwrap_or(f64::NAN)))
                .collect(),
        });
    }
    series.push(SweepSeries {
        label: "smallest gap (m)".into(),
        points: points.iter().map(|p| (x(p), p.min_separation)).collect(),
    });
    series.push(SweepSeries {
        label: "peak handle speed (m/s)".into(),
        points: points.iter().map(|p| (x(p), p.peak_speed)).collect(),
    });
    sweep_plot(&label, &series, ImageFormat::Svg, (900, 300 * series.len() as u32))
}

/// The sweep as CSV: one column per swept field, then the figures.
pub fn sweep_csv(points: &[SweepPoint]) -> Result<Vec<u8>, csv::Error> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = points
        .first()
        .map(|p| p.values.iter().map(|(f, _)| f.clone()).collect())
        .unwrap_or_default();
    header.extend(shard_file::FIGURE_COLUMNS.map(String::from));
    w.write_record(&header)?;
    let opt = |x: Option<String>| x.unwrap_or_default();
    for p in points {
        let mut row: Vec<String> = p.values.iter().map(|(_, v)| format!("{v}")).collect();
        row.push(opt(p.collision_time.map(|t| format!("{t:.9}"))));
        row.push(opt(p.colliding_boards.map(|b| (b.0 + 1).to_string())));
        row.push(opt(p.colliding_boards.map(|b| (b.1 + 1).to_string())));
        row.push(format!("{:.12}", p.min_separation));
        row.push(format!("{:.12}", p.peak_speed));
        row.push(p.peak_handle.to_string());
        row.push(format!("{}", p.peak_time));
        w.write_record(&row)?;
    }
    w.into_inner().map_err(|e| e.into_error().into())
}
