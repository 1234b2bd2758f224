//! Writes reports into `OUT/<name>/`, all or nothing, and touches nothing
//! outside those folders.
//!
//! - **Names first.** Every folder and file name is checked ([`check_name`])
//!   before any file operation: not empty, not `.` or `..`, no leading `.`
//!   (the tool's own temporary folders start with one), no `/`, `\` or NUL,
//!   at most [`MAX_NAME_BYTES`] bytes (so that the temporary names built
//!   from it fit the file system's 255).
//! - **One swap per folder.** A report is written into the temporary folder
//!   `OUT/.<name>.partial-XXXXXX`, which then trades places with the old
//!   `OUT/<name>/` in one step (`renameat2(RENAME_EXCHANGE)` on Linux). Where
//!   that is not available the old folder is first renamed aside to
//!   `OUT/.<name>.old-XXXXXX`, the new one renamed in, the old removed. A run
//!   killed at any moment leaves `OUT/<name>/` old and whole or new and
//!   whole; what it leaves behind are hidden `.<name>.partial-*` or
//!   `.<name>.old-*` folders, removed by the next run that writes `<name>`
//!   (if it finds the old folder renamed aside and none in place, it puts the
//!   old one back first).
//! - **Only what the tool wrote is replaced.** An existing `OUT/<name>` that
//!   is not a real folder of regular files (a symlink, a file, a folder with
//!   subfolders) is refused, not replaced, and so is one holding a file the
//!   tool did not write there: each file must be named in the record of
//!   the tool's last write into it, `OUT/.<name>.files`, or be one this run
//!   writes (`record.rs`).
//! - **Several reports together.** [`write_reports`] writes every folder's
//!   temporary copy first and swaps them in only when all are complete; a
//!   failure before that leaves every old folder as it was.
//! - **Runs take turns.** A run holds an advisory lock (`flock`) on
//!   `OUT/.benchdragon.lock` while it writes; another run into the same
//!   `OUT` waits for it (up to [`LOCK_WAIT`]), then says which folder is
//!   held. The lock file is left in place (removing it would race).
//!
//! Test hook: with the environment variable
//! `BENCHDRAGON_TEST_PAUSE_BEFORE_SWAP_MS` set to a number of milliseconds,
//! the writer sleeps that long once every temporary folder is complete and
//! again after each swap, before the old folder is removed, so that a test
//! can kill the process there (`tests/issue_010_files.rs`). It changes no
//! output.

mod lock;
mod names;
mod record;
mod swap;

use self::lock::lock;
pub(crate) use self::names::kind;
pub use self::names::{check_name, check_out_folder};
use self::record::{record, recorded};
use self::swap::{check_replaceable, recover, swap_in};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Longest output folder or file name (bytes): 255, the usual file-system
/// limit, less room for the temporary folder's `.` + `.partial-XXXXXX`.
pub const MAX_NAME_BYTES: usize = 200;

/// How long a run waits for another run writing into the same `OUT`.
pub const LOCK_WAIT: Duration = Duration::from_secs(60);

/// The lock file each run holds in `OUT` while it writes.
pub const LOCK_FILE: &str = ".benchdragon.lock";

/// Why the output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file-system operation failed.
    #[error("{}: {error}", path.display())]
    Io {
        /// The path involved.
        path: PathBuf,
        /// The reason (part of this message, so not a separate source).
        error: std::io::Error,
    },
    /// A folder or file name the tool will not create.
    #[error("output name {name:?}: {why}")]
    BadName {
        /// The name.
        name: String,
        /// What is wrong with it.
        why: String,
    },
    /// Something in the way that the tool did not write.
    #[error("{}: {why}; not replaced", path.display())]
    NotOurs {
        /// What is in the way.
        path: PathBuf,
        /// What it is.
        why: String,
    },
    /// The output folder is a file, or is missing where it must exist.
    #[error("{}: {why}", path.display())]
    NotAFolder {
        /// The path.
        path: PathBuf,
        /// What it is instead.
        why: String,
    },
    /// Another run holds the output folder.
    #[error(
        "{}: another benchdragon run is writing into this folder (it holds {LOCK_FILE}) and did not finish \
         within {} s; try again when it has finished",
        path.display(),
        LOCK_WAIT.as_secs()
    )]
    Locked {
        /// The output folder.
        path: PathBuf,
    },
    /// The CSV writer failed.
    #[error("trajectory.csv: {0}")]
    Csv(#[from] csv::Error),
    /// The workbook writer failed.
    #[error("workbook: {0}")]
    Xlsx(#[from] rust_xlsxwriter::XlsxError),
}

pub(in crate::output) fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |error| OutputError::Io {
        path: path.to_path_buf(),
        error,
    }
}

/// Writes `files` as the folder `out/<name>`, replacing an older one.
/// Returns the folder.
pub fn write_report(out: &Path, name: &str, files: &[(String, Vec<u8>)]) -> Result<PathBuf, OutputError> {
    let mut dirs = write_folders(out, &[(name, files)])?;
    Ok(dirs.remove(0))
}

/// One report folder: its name and its files as (name, bytes).
pub type ReportFolder = (String, Vec<(String, Vec<u8>)>);

/// Writes every report as the folder `out/<name>`, replacing older ones:
/// all temporary folders first, then the swaps (see the module doc).
/// Returns the folders in order.
pub fn write_reports(out: &Path, reports: &[ReportFolder]) -> Result<Vec<PathBuf>, OutputError> {
    let folders: Vec<Folder<'_>> = reports.iter().map(|(n, f)| (n.as_str(), f.as_slice())).collect();
    write_folders(out, &folders)
}

/// A report folder borrowed: its name and its files as (name, bytes).
type Folder<'a> = (&'a str, &'a [(String, Vec<u8>)]);

/// [`write_reports`] of borrowed folders.
fn write_folders(out: &Path, reports: &[Folder<'_>]) -> Result<Vec<PathBuf>, OutputError> {
    for (i, &(name, files)) in reports.iter().enumerate() {
        check_name(name)?;
        if reports[..i].iter().any(|&(n, _)| n == name) {
            return Err(OutputError::BadName {
                name: name.to_string(),
                why: "two reports would be written to the same folder".into(),
            });
        }
        for (i, (file, _)) in files.iter().enumerate() {
            check_name(file)?;
            if files[..i].iter().any(|(f, _)| f == file) {
                return Err(OutputError::BadName {
                    name: file.clone(),
                    why: format!("two files of {name} have this name"),
                });
            }
        }
    }
    check_out_folder(out)?;
    std::fs::create_dir_all(out).map_err(io(out))?;
    let _lock = lock(out, LOCK_WAIT)?;
    for (name, files) in reports {
        recover(out, name)?;
        let before = recorded(out, name);
        let ours = |f: &str| files.iter().any(|(n, _)| n == f) || before.iter().any(|n| n == f);
        check_replaceable(&out.join(name), &ours)?;
    }
    // Every temporary folder complete before any swap; a failure drops
    // (and so removes) them all.
    let mut partials = Vec::with_capacity(reports.len());
    for (name, files) in reports {
        let tmp = tempfile::Builder::new()
            .prefix(&format!(".{name}.partial-"))
            .tempdir_in(out)
            .map_err(io(out))?;
        // tempfile makes the folder private (0700); the result is an ordinary folder.
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt as _;
            std::fs::set_permissions(tmp.path(), std::fs::Permissions::from_mode(0o755)).map_err(io(tmp.path()))?;
        }
        write_files(tmp.path(), files)?;
        partials.push(tmp);
    }
    test_pause();
    let mut dirs = Vec::with_capacity(reports.len());
    for (&(name, files), tmp) in reports.iter().zip(partials) {
        let dest = out.join(name);
        swap_in(out, name, tmp, &dest, true)?;
        let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
        record(out, name, &names)?;
        dirs.push(dest);
    }
    Ok(dirs)
}

/// Writes `files` into `folder`, on all cores: copying a question's 9 MB
/// into the page cache takes about 9 ms on one. The first failure in the
/// files' order is the one reported, however the writes were spread.
fn write_files(folder: &Path, files: &[(String, Vec<u8>)]) -> Result<(), OutputError> {
    use rayon::prelude::*;
    let written: Vec<Result<(), OutputError>> = files
        .par_iter()
        .with_max_len(1)
        .map(|(file, bytes)| {
            let p = folder.join(file);
            std::fs::write(&p, bytes).map_err(io(&p))
        })
        .collect();
    written.into_iter().collect()
}

/// Runs `write` holding the lock on `out` (see the module doc), for
/// writers that put single files into a folder of `out` with
/// [`write_file_atomic`](super::write_file_atomic) (the sweep merge).
pub fn with_out_lock<T, E: From<OutputError>>(out: &Path, write: impl FnOnce() -> Result<T, E>) -> Result<T, E> {
    let _lock = lock(out, LOCK_WAIT)?;
    write()
}

/// Sleeps for `BENCHDRAGON_TEST_PAUSE_BEFORE_SWAP_MS` (the module doc's
/// test hook), if set.
pub(super) fn test_pause() {
    if let Some(ms) = std::env::var("BENCHDRAGON_TEST_PAUSE_BEFORE_SWAP_MS")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
    {
        std::thread::sleep(Duration::from_millis(ms.min(60_000)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    fn files(tag: &str) -> Vec<(String, Vec<u8>)> {
        vec![
            ("a.txt".into(), tag.as_bytes().to_vec()),
            ("b.txt".into(), b"b".to_vec()),
        ]
    }

    #[test]
    fn names_that_leave_the_folder_are_refused() {
        for bad in [
            "",
            ".",
            "..",
            ".hidden",
            "a/b",
            "a\\b",
            "a\0b",
            &"x".repeat(MAX_NAME_BYTES + 1),
        ] {
            assert!(check_name(bad).is_err(), "{bad:?} accepted");
        }
        for good in ["q1_coil_in", "result1.xlsx", "a..b", &"x".repeat(MAX_NAME_BYTES)] {
            check_name(good).unwrap();
        }
    }

    #[test]
    fn a_folder_is_replaced_whole_and_stale_partials_are_removed() {
        let out = tempfile::tempdir().unwrap();
        write_report(out.path(), "s", &files("old")).unwrap();
        std::fs::create_dir(out.path().join(".s.partial-AbC123")).unwrap();
        std::fs::create_dir(out.path().join(".t.partial-AbC123")).unwrap();
        write_report(out.path(), "s", &files("new")).unwrap();
        assert_eq!(std::fs::read(out.path().join("s/a.txt")).unwrap(), b"new");
        let mut left: Vec<_> = std::fs::read_dir(out.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        left.sort();
        assert_eq!(left, [".benchdragon.lock", ".s.files", ".t.partial-AbC123", "s"]);
        assert_eq!(
            std::fs::read_to_string(out.path().join(".s.files")).unwrap(),
            "a.txt\nb.txt\n"
        );
    }

    #[cfg(unix)]
    #[test]
    fn a_held_lock_makes_the_next_writer_wait_then_say_who_holds_the_folder() {
        let out = tempfile::tempdir().unwrap();
        let held = lock(out.path(), LOCK_WAIT).unwrap();
        let e = lock(out.path(), Duration::from_millis(50)).unwrap_err();
        assert!(
            e.to_string()
                .contains("another benchdragon run is writing into this folder"),
            "{e}"
        );
        drop(held);
        lock(out.path(), Duration::from_millis(50)).unwrap();
    }

    #[test]
    fn an_old_folder_renamed_aside_by_a_killed_run_is_put_back() {
        let out = tempfile::tempdir().unwrap();
        write_report(out.path(), "s", &files("old")).unwrap();
        std::fs::rename(out.path().join("s"), out.path().join(".s.old-xyz789")).unwrap();
        recover(out.path(), "s").unwrap();
        assert_eq!(std::fs::read(out.path().join("s/a.txt")).unwrap(), b"old");
    }

    #[test]
    fn the_fallback_swap_replaces_a_folder() {
        let out = tempfile::tempdir().unwrap();
        write_report(out.path(), "s", &files("old")).unwrap();
        let tmp = tempfile::Builder::new()
            .prefix(".s.partial-")
            .tempdir_in(out.path())
            .unwrap();
        std::fs::write(tmp.path().join("a.txt"), b"new").unwrap();
        swap_in(out.path(), "s", tmp, &out.path().join("s"), false).unwrap();
        assert_eq!(std::fs::read(out.path().join("s/a.txt")).unwrap(), b"new");
        // The lock, the record of the first write, the folder.
        let left: Vec<_> = std::fs::read_dir(out.path()).unwrap().collect();
        assert_eq!(left.len(), 3, "{left:?}");
    }

    #[test]
    fn a_folder_holding_what_the_tool_never_writes_is_not_replaced() {
        let out = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(out.path().join("s/sub")).unwrap();
        let e = write_report(out.path(), "s", &files("new")).unwrap_err();
        assert!(e.to_string().contains("is a folder"), "{e}");
        assert!(out.path().join("s/sub").is_dir());
        std::fs::write(out.path().join("f"), b"keep").unwrap();
        let e = write_report(out.path(), "f", &files("new")).unwrap_err();
        assert!(e.to_string().contains("is a regular file, not an output folder"), "{e}");
        assert_eq!(std::fs::read(out.path().join("f")).unwrap(), b"keep");
    }

    #[test]
    fn a_folder_holding_a_file_the_tool_did_not_write_is_not_replaced() {
        let out = tempfile::tempdir().unwrap();
        // A person's folder that happens to have the report's name: a scene
        // and notes in it, beside a file this run writes.
        std::fs::create_dir(out.path().join("s")).unwrap();
        std::fs::write(out.path().join("s/a.txt"), b"mine").unwrap();
        std::fs::write(out.path().join("s/s.ron"), b"Scene()").unwrap();
        let e = write_report(out.path(), "s", &files("new")).unwrap_err();
        assert!(e.to_string().contains("s.ron: is not a file this tool wrote"), "{e}");
        assert_eq!(std::fs::read(out.path().join("s/s.ron")).unwrap(), b"Scene()");
        assert_eq!(std::fs::read(out.path().join("s/a.txt")).unwrap(), b"mine");
        // Without the stranger, a folder of this run's own names is taken
        // as an earlier run's (written before the record existed).
        std::fs::remove_file(out.path().join("s/s.ron")).unwrap();
        write_report(out.path(), "s", &files("new")).unwrap();
        assert_eq!(std::fs::read(out.path().join("s/a.txt")).unwrap(), b"new");
    }

    #[test]
    fn files_of_the_last_write_are_replaced_even_when_this_run_writes_fewer() {
        let out = tempfile::tempdir().unwrap();
        write_report(out.path(), "s", &files("old")).unwrap();
        // Fewer outputs this time: b.txt is the tool's, by its record.
        let fewer = vec![("a.txt".to_string(), b"new".to_vec())];
        write_report(out.path(), "s", &fewer).unwrap();
        assert!(!out.path().join("s/b.txt").exists());
        assert_eq!(std::fs::read_to_string(out.path().join(".s.files")).unwrap(), "a.txt\n");
        // A file put there afterwards is not.
        std::fs::write(out.path().join("s/b.txt"), b"mine").unwrap();
        let e = write_report(out.path(), "s", &fewer).unwrap_err();
        assert!(e.to_string().contains("b.txt: is not a file this tool wrote"), "{e}");
        assert_eq!(std::fs::read(out.path().join("s/b.txt")).unwrap(), b"mine");
        // A stale record left by a killed run is removed.
        std::fs::write(out.path().join(".s.files-Ab12Cd"), b"x").unwrap();
        std::fs::remove_file(out.path().join("s/b.txt")).unwrap();
        write_report(out.path(), "s", &fewer).unwrap();
        assert!(!out.path().join(".s.files-Ab12Cd").exists());
    }
}
