//! Runs one shard of a sweep, streaming each point to the shard's file as
//! it finishes, and resuming from the points already there.
//!
//! **What "already written" means.** Points run in parallel and finish in
//! any order, so the file is not a prefix of the grid: each line carries its
//! grid index, and the points done are the set of indices on complete
//! lines. `--resume` reads that set (one bit per point of the shard, so the
//! memory is bounded by the grid limit), cuts off a torn last line, and runs
//! only the points not in it, appending. Nothing is kept in memory per
//! finished point: a shard of any size within the limits runs in the
//! memory of the points running at once.
//!
//! Without `--resume` an existing shard file is started over (only if it
//! is one this tool wrote). With it, a shard file of another sweep (another
//! scene text, other `--set` values, another split) is refused: resuming it
//! would mix two sweeps.
//!
//! A running shard holds an advisory lock (`flock`) on its file, so that a
//! task started twice (a scheduler's requeue while the first still runs)
//! fails at once instead of writing the same points twice.

use super::shard_file::{io, point_line, read_header, read_shard, ShardFileError, ShardHeader};
use super::{grid_size, run_point, Shard, SweepError};
use crate::output::kind;
use crate::scene::{check_distinct_fields, parse_config, Override, SceneConfig};
use rayon::prelude::*;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// What a shard run did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShardDone {
    /// The shard file.
    pub path: PathBuf,
    /// Points in the shard.
    pub points: usize,
    /// Points found already written (with `--resume`).
    pub resumed: usize,
    /// Whether a torn last line was cut off.
    pub torn: bool,
}

/// Makes the sweep's folder `dir` if missing; an existing one must be a
/// real folder (not a link, not a file). Returns the folders it made,
/// innermost first.
fn sweep_folder(dir: &Path) -> Result<Vec<PathBuf>, ShardFileError> {
    match dir.symlink_metadata() {
        Ok(m) if m.is_dir() => Ok(Vec::new()),
        Ok(m) => Err(ShardFileError::NotOurs {
            path: dir.to_path_buf(),
            why: format!("is {}, not a sweep's output folder", kind(&m)),
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let made: Vec<PathBuf> = dir
                .ancestors()
                .take_while(|d| !d.as_os_str().is_empty() && d.symlink_metadata().is_err())
                .map(Path::to_path_buf)
                .collect();
            std::fs::create_dir_all(dir).map_err(io(dir))?;
            Ok(made)
        }
        Err(e) => Err(io(dir)(e)),
    }
}

/// Opens the shard file for reading and appending, never through a link
/// and never onto something that is not a regular file, and locks it.
fn open_shard(path: &Path) -> Result<std::fs::File, ShardFileError> {
    if let Ok(m) = path.symlink_metadata() {
        if !m.is_file() {
            return Err(ShardFileError::NotOurs {
                path: path.to_path_buf(),
                why: format!("is {}, not a shard file", kind(&m)),
            });
        }
    }
    let mut options = std::fs::OpenOptions::new();
    options.read(true).append(true).create(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        options.custom_flags(rustix::fs::OFlags::NOFOLLOW.bits() as i32);
    }
    let file = options.open(path).map_err(io(path))?;
    #[cfg(unix)]
    match rustix::fs::flock(&file, rustix::fs::FlockOperation::NonBlockingLockExclusive) {
        Ok(()) => {}
        Err(rustix::io::Errno::WOULDBLOCK) => {
            return Err(ShardFileError::Busy {
                path: path.to_path_buf(),
            })
        }
        Err(e) => return Err(io(path)(e.into())),
    }
    Ok(file)
}

/// A shard file of another sweep is refused before its points are read.
fn check_resume_header(path: &Path, header: &ShardHeader) -> Result<(), SweepError> {
    if let Some(h) = read_header(path)? {
        if let Some(why) = header
            .differs(&h)
            .or_else(|| (h.shard != header.shard).then(|| format!("shard {} (not {})", h.shard, header.shard)))
        {
            return Err(ShardFileError::NotOurs {
                path: path.to_path_buf(),
                why: format!("was written for another sweep: {why}; run without --resume to start this shard over"),
            }
            .into());
        }
    }
    Ok(())
}

/// What a shard file at `path` already holds: one bit per point of the
/// shard (on a complete line), the bytes to keep, the points found and
/// whether its last line was torn. Without `resume` the file starts over.
fn points_on_file(
    path: &Path,
    shard: Shard,
    grid: usize,
    resume: bool,
) -> Result<(Vec<bool>, u64, usize, bool), SweepError> {
    let mut done = vec![false; shard.len(grid)];
    let found = read_shard(path, &mut |index, _, _| {
        if resume {
            if !shard.holds(index) || index >= grid {
                return Err(format!(
                    "grid point {index} is not one of shard {} of {}",
                    shard.k, shard.n
                ));
            }
            let slot = &mut done[index / shard.n];
            if std::mem::replace(slot, true) {
                return Err(format!("grid point {index} is written twice"));
            }
        }
        Ok(())
    });
    let (keep, resumed, torn) = match found {
        Ok(read) if resume && read.header.is_some() => (read.whole_bytes, read.points, read.torn),
        Ok(read) if resume => (0, 0, read.torn),
        // Started over: the file is one this tool wrote (or empty).
        Ok(_) => (0, 0, false),
        // Damage is only fatal when resuming; a fresh start replaces it.
        Err(ShardFileError::Damaged { .. }) if !resume => (0, 0, false),
        Err(e) => return Err(e.into()),
    };
    Ok((done, keep, resumed, torn))
}

/// Runs the grid points `todo` on all cores, each written to `out` as one
/// line the moment it is done.
#[allow(
    clippy::too_many_arguments,
    reason = "the sweep's scene, overrides and file beside the points to run"
)]
fn stream_points(
    out: &std::fs::File,
    path: &Path,
    todo: Vec<usize>,
    base: &SceneConfig,
    source: &str,
    file: &str,
    overrides: &[Override],
    progress: &(dyn Fn(u64) + Sync),
) -> Result<(), SweepError> {
    let writer = std::sync::Mutex::new(out);
    todo.into_par_iter().try_for_each(|index| {
        let point = run_point(base, source, file, overrides, index)?;
        let line = point_line(index, &point);
        // One write per line, so a kill tears at most the last.
        let mut w = writer.lock().unwrap_or_else(|e| e.into_inner());
        w.write_all(line.as_bytes()).map_err(io(path))?;
        drop(w);
        progress(1);
        Ok::<(), SweepError>(())
    })
}

/// Runs shard `shard` of the sweep of the scene text `source` (from `file`)
/// over `overrides`, streaming its points to `dir/shard-K-of-N.csv` (see
/// the module doc); with `resume`, only the points not already there.
/// `progress` is told how many points are done: first those found, then one
/// at a time.
pub fn run_shard(
    source: &str,
    file: &str,
    overrides: &[Override],
    shard: Shard,
    dir: &Path,
    resume: bool,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<ShardDone, SweepError> {
    let grid = grid_size(overrides)?;
    let shard = shard.check(grid)?;
    let base = parse_config(source, file)?;
    let fields: Vec<&str> = overrides.iter().map(|o| o.field.as_str()).collect();
    check_distinct_fields(&base, &fields).map_err(|(field, message)| SweepError::SetTwice { field, message })?;
    let header = ShardHeader::new(source, overrides, grid, shard);
    let made = sweep_folder(dir)?;
    let path = dir.join(shard.file_name());
    let existed = path.symlink_metadata().is_ok();
    let out = open_shard(&path)?;
    if resume {
        check_resume_header(&path, &header)?;
    }
    let (done, keep, resumed, torn) = points_on_file(&path, shard, grid, resume)?;
    out.set_len(keep).map_err(io(&path))?;
    if keep == 0 {
        (&out).write_all(header.lines().as_bytes()).map_err(io(&path))?;
    }
    progress(resumed as u64);
    let todo: Vec<usize> = shard
        .indices(grid)
        .zip(&done)
        .filter(|(_, &d)| !d)
        .map(|(i, _)| i)
        .collect();
    drop(done);
    let ran = stream_points(&out, &path, todo, &base, source, file, overrides, progress);
    if let Err(e) = ran {
        // A fresh run that fails (bad input at a grid point, not a kill)
        // leaves nothing: its file and the folders it made go. A resumed
        // run keeps the earlier work.
        if !resume || !existed {
            drop(out);
            let _ = std::fs::remove_file(&path);
            for d in &made {
                let _ = std::fs::remove_dir(d);
            }
        }
        return Err(e);
    }
    out.sync_all().map_err(io(&path))?;
    Ok(ShardDone {
        path,
        points: shard.len(grid),
        resumed,
        torn,
    })
}
