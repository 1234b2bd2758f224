//! `sweep-merge`: checks a sweep folder's shards and writes `sweep.csv`
//! and `sweep.svg` from them, the bytes the unsharded sweep writes.
//!
//! The shards are the folder's files named `shard-K-of-N.csv`. Merging
//! refuses, naming each file, when
//!
//! - a file that looks like a shard is not one (not named `shard-K-of-N.csv`,
//!   not a shard header, a name that disagrees with its header);
//! - a shard is **foreign**: of another scene text, other `--set` values,
//!   another tool version or another split `N` than the others (the
//!   reference is the sweep most shards share);
//! - a shard is **duplicated** (`shard-2-of-3.csv` and `shard-02-of-3.csv`);
//! - a shard is **missing**, or **incomplete** (killed and not resumed:
//!   the message says how many points it has and to rerun it with
//!   `--resume`);
//! - a point is on a line twice, or in the wrong shard.
//!
//! The merged points are put in grid order and written with the same
//! [`sweep_csv`] and [`sweep_figure`] as the unsharded sweep (which is
//! itself shard 1 of 1, merged), so the bytes are the same. The two files
//! are each written all or nothing ([`write_file_atomic`]) while the run
//! holds the output folder's lock; `sweep.svg` first, so a `sweep.csv`
//! never stands beside the figure of another sweep. The memory is that of
//! the points (a few numbers each, at most [`MAX_SWEEP_POINTS`]).
//!
//! [`MAX_SWEEP_POINTS`]: crate::scene::MAX_SWEEP_POINTS

use super::shard_file::{io, read_header, read_shard, ShardFileError, ShardHeader};
use super::{sweep_csv, sweep_figure, Shard, SweepError, SweepPoint};
use crate::output::{kind, with_out_lock, write_file_atomic, OutputError};
use crate::scene::MAX_SWEEP_POINTS;
use std::path::{Path, PathBuf};

/// What a merge wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct Merged {
    /// The bytes of `sweep.csv`.
    pub csv: Vec<u8>,
    /// Number of grid points.
    pub points: usize,
    /// Number of shards merged.
    pub shards: usize,
}

/// Checks the shards in the sweep folder `dir` and writes `sweep.csv` and
/// `sweep.svg` there (see the module doc).
pub fn sweep_merge(dir: &Path) -> Result<Merged, SweepError> {
    let (reference, files) = check_shards(dir)?;
    let points = read_points(dir, &reference, &files)?;
    let csv = write_sweep(dir, &points)?;
    Ok(Merged {
        csv,
        points: points.len(),
        shards: files.len(),
    })
}

/// A merge refused: every problem found, each naming its file.
fn refuse(dir: &Path, problems: Vec<String>) -> SweepError {
    SweepError::Merge {
        dir: dir.to_path_buf(),
        problems,
    }
}

/// The header of the sweep the shards in `dir` are of, and its shard files
/// in order; every problem that stops a merge, else.
fn check_shards(dir: &Path) -> Result<(ShardHeader, Vec<PathBuf>), SweepError> {
    let meta = dir.metadata().map_err(io(dir))?;
    if !meta.is_dir() {
        return Err(ShardFileError::NotOurs {
            path: dir.to_path_buf(),
            why: "is not a folder; give sweep-merge the sweep's folder, OUT/STEM-sweep".into(),
        }
        .into());
    }
    let mut problems = Vec::new();
    let mut shards: Vec<(String, Shard, ShardHeader)> = Vec::new();
    let mut names: Vec<String> = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(io(dir))? {
        let entry = entry.map_err(io(dir))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with("shard-") && name.ends_with(".csv") {
            names.push(name);
        }
    }
    names.sort();
    for name in names {
        let path = dir.join(&name);
        let Some(by_name) = Shard::from_file_name(&name) else {
            problems.push(format!(
                "{name}: not named shard-K-of-N.csv, so not a shard this tool wrote"
            ));
            continue;
        };
        match path.metadata() {
            Ok(m) if m.is_file() => {}
            Ok(m) => {
                problems.push(format!("{name}: is {}, not a shard file", kind(&m)));
                continue;
            }
            Err(e) => {
                problems.push(format!("{name}: {e}"));
                continue;
            }
        }
        match read_header(&path) {
            Ok(Some(h)) if (h.shard, h.shards) == (by_name.k, by_name.n) => shards.push((name, by_name, h)),
            Ok(Some(h)) => problems.push(format!(
                "{name}: its header says shard {} of {}, not {} of {} (a renamed file?)",
                h.shard, h.shards, by_name.k, by_name.n
            )),
            Ok(None) => problems.push(format!(
                "{name}: killed before its first point; rerun shard {} of {} with --resume",
                by_name.k, by_name.n
            )),
            Err(e) => problems.push(e.to_string()),
        }
    }
    if shards.is_empty() && problems.is_empty() {
        problems.push(format!(
            "no shard files (shard-K-of-N.csv) in {}; run `benchdragon sweep … --shard K/N` first",
            dir.display()
        ));
    }
    let Some(reference) = majority(&shards) else {
        return Err(refuse(dir, problems));
    };
    // Foreign shards.
    let mut mine: Vec<(String, Shard)> = Vec::new();
    for (name, s, h) in &shards {
        match reference.differs(h) {
            Some(why) => problems.push(format!("{name}: a foreign shard, of {why}")),
            None => mine.push((name.clone(), *s)),
        }
    }
    // Duplicated and missing shards.
    let n = reference.shards;
    let mut by_k: Vec<Vec<&str>> = vec![Vec::new(); n];
    for (name, s) in &mine {
        by_k[s.k - 1].push(name);
    }
    let mut missing = Vec::new();
    let mut files = Vec::with_capacity(n);
    for (k0, names) in by_k.iter().enumerate() {
        match names.as_slice() {
            [] => missing.push(Shard { k: k0 + 1, n }.file_name()),
            [one] => files.push(dir.join(one)),
            many => problems.push(format!("shard {} of {n} is duplicated: {}", k0 + 1, many.join(", "))),
        }
    }
    if !missing.is_empty() {
        problems.push(format!(
            "missing {} of {n} shards: {}",
            missing.len(),
            missing.join(", ")
        ));
    }
    if problems.is_empty() {
        Ok((reference, files))
    } else {
        Err(refuse(dir, problems))
    }
}

/// The header most shards share (the first such in name order on a tie).
fn majority(shards: &[(String, Shard, ShardHeader)]) -> Option<ShardHeader> {
    let count = |h: &ShardHeader| shards.iter().filter(|(_, _, o)| h.differs(o).is_none()).count();
    let mut best: Option<(&ShardHeader, usize)> = None;
    for (_, _, h) in shards {
        let c = count(h);
        if best.is_none_or(|(_, b)| c > b) {
            best = Some((h, c));
        }
    }
    best.map(|(h, _)| h.clone())
}

/// Reads every point of the sweep `reference` from `files` (its shards, or
/// the one file of an unsharded sweep), in grid order.
pub(super) fn read_points(
    dir: &Path,
    reference: &ShardHeader,
    files: &[PathBuf],
) -> Result<Vec<SweepPoint>, SweepError> {
    let grid = reference.points;
    if grid > MAX_SWEEP_POINTS {
        return Err(refuse(
            dir,
            vec![format!(
                "the shards' header says {grid} grid points; at most {MAX_SWEEP_POINTS}"
            )],
        ));
    }
    let mut points: Vec<Option<SweepPoint>> = vec![None; grid];
    let mut problems = Vec::new();
    for path in files {
        let name = path
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let shard = Shard::from_file_name(&name).unwrap_or(Shard::WHOLE);
        let read = read_shard(path, &mut |index, point, _| {
            if index >= grid || !shard.holds(index) {
                return Err(format!(
                    "grid point {index} is not one of shard {} of {}",
                    shard.k, shard.n
                ));
            }
            let slot = &mut points[index];
            if slot.is_some() {
                return Err(format!("grid point {index} is written twice"));
            }
            *slot = Some(point);
            Ok(())
        })?;
        if read.header.as_ref().is_none_or(|h| reference.differs(h).is_some()) {
            problems.push(format!("{name}: changed while it was read"));
        } else if read.points < shard.len(grid) {
            problems.push(format!(
                "{name}: holds {} of its {} points{}: the run did not finish; rerun shard {} of {} with --resume",
                read.points,
                shard.len(grid),
                if read.torn { " and a torn last line" } else { "" },
                shard.k,
                shard.n
            ));
        }
    }
    if !problems.is_empty() {
        return Err(refuse(dir, problems));
    }
    Ok(points.into_iter().flatten().collect())
}

/// Writes `sweep.svg` (for more than one point) and `sweep.csv` into
/// `dir` under its output folder's lock; returns the CSV's bytes.
pub(super) fn write_sweep(dir: &Path, points: &[SweepPoint]) -> Result<Vec<u8>, SweepError> {
    let csv = sweep_csv(points).map_err(|e| SweepError::Write(format!("sweep.csv: {e}")))?;
    let svg = if points.len() > 1 {
        Some(sweep_figure(points).map_err(|e| SweepError::Write(format!("sweep.svg: {e}")))?)
    } else {
        None
    };
    let (csv_path, svg_path) = (dir.join("sweep.csv"), dir.join("sweep.svg"));
    // Only regular files are replaced: never written through a link out of the folder.
    for p in [&csv_path, &svg_path] {
        if let Ok(m) = p.symlink_metadata() {
            if !m.is_file() {
                return Err(OutputError::NotOurs {
                    path: p.clone(),
                    why: format!("is {}, not a file this tool wrote", kind(&m)),
                }
                .into());
            }
        }
    }
    let out = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    with_out_lock(out, || {
        match &svg {
            Some(svg) => write_file_atomic(&svg_path, svg)?,
            // A one-point sweep has no figure: one left by an earlier sweep goes.
            None if svg_path.symlink_metadata().is_ok() => {
                std::fs::remove_file(&svg_path).map_err(|e| ShardFileError::Io {
                    path: svg_path.clone(),
                    error: e,
                })?
            }
            None => {}
        }
        write_file_atomic(&csv_path, &csv)?;
        Ok::<(), SweepError>(())
    })?;
    Ok(csv)
}
