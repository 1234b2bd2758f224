//! A complete folder put in place of the old one in one step, and the
//! clean-up after a run killed midway.

use super::{io, kind, test_pause, OutputError};
use std::path::Path;

/// Puts the complete folder `tmp` at `dest`, in one step where the file
/// system can (and `try_exchange`: false only in tests of the fallback),
/// and removes what was there.
pub(super) fn swap_in(
    out: &Path,
    name: &str,
    tmp: tempfile::TempDir,
    dest: &Path,
    try_exchange: bool,
) -> Result<(), OutputError> {
    let exists = dest.symlink_metadata().is_ok();
    if exists && try_exchange && exchange(tmp.path(), dest).map_err(io(dest))? {
        test_pause();
        // `tmp` now holds the old folder; dropping it removes it.
        return tmp.close().map_err(io(dest));
    }
    let new = tmp.keep();
    let aside = if exists {
        // An empty folder of a fresh name to rename the old one over.
        let aside = tempfile::Builder::new()
            .prefix(&format!(".{name}.old-"))
            .tempdir_in(out)
            .map_err(io(out))?
            .keep();
        std::fs::rename(dest, &aside).map_err(io(dest))?;
        test_pause();
        Some(aside)
    } else {
        None
    };
    std::fs::rename(&new, dest).map_err(io(dest))?;
    if let Some(old) = aside {
        test_pause();
        std::fs::remove_dir_all(&old).map_err(io(&old))?;
    }
    Ok(())
}

/// Swaps `a` and `dest` in one step; `Ok(false)` where the system or the
/// file system cannot.
#[cfg(any(target_os = "linux", target_os = "android", target_os = "macos", target_os = "ios"))]
fn exchange(a: &Path, dest: &Path) -> std::io::Result<bool> {
    use rustix::fs::{renameat_with, RenameFlags, CWD};
    match renameat_with(CWD, a, CWD, dest, RenameFlags::EXCHANGE) {
        Ok(()) => Ok(true),
        Err(e)
            if [
                rustix::io::Errno::INVAL,
                rustix::io::Errno::NOSYS,
                rustix::io::Errno::NOTSUP,
            ]
            .contains(&e) =>
        {
            Ok(false)
        }
        Err(e) => Err(e.into()),
    }
}

/// Swaps `a` and `dest` in one step; `Ok(false)` where the system or the
/// file system cannot.
#[cfg(not(any(target_os = "linux", target_os = "android", target_os = "macos", target_os = "ios")))]
fn exchange(_a: &Path, _dest: &Path) -> std::io::Result<bool> {
    Ok(false)
}

/// An existing `dest` must be a real folder holding only regular files
/// that the tool wrote, as far as it can tell: each named by `ours`
/// (the record of the last write, or this run's files; see `record.rs`).
/// Anything else is refused, naming the first entry in the way.
pub(super) fn check_replaceable(dest: &Path, ours: &dyn Fn(&str) -> bool) -> Result<(), OutputError> {
    let meta = match dest.symlink_metadata() {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(io(dest)(e)),
    };
    let not_ours = |path: &Path, why: &str| OutputError::NotOurs {
        path: path.to_path_buf(),
        why: why.to_string(),
    };
    if !meta.is_dir() {
        return Err(not_ours(dest, &format!("is {}, not an output folder", kind(&meta))));
    }
    let mut entries = std::fs::read_dir(dest)
        .map_err(io(dest))?
        .map(|e| e.map(|e| e.path()).map_err(io(dest)))
        .collect::<Result<Vec<_>, _>>()?;
    // The same entry named whatever order the directory lists them in.
    entries.sort();
    for path in entries {
        let m = path.symlink_metadata().map_err(io(&path))?;
        if !m.is_file() {
            return Err(not_ours(
                &path,
                &format!(
                    "is {}; an output folder holds only regular files, so {} was not written by this tool",
                    kind(&m),
                    dest.display()
                ),
            ));
        }
        let file = path.file_name().and_then(|f| f.to_str()).unwrap_or("");
        if !ours(file) {
            return Err(not_ours(
                &path,
                &format!(
                    "is not a file this tool wrote into {} (nor one this run writes), so the folder would lose \
                     it; move it elsewhere, or remove the folder yourself",
                    dest.display()
                ),
            ));
        }
    }
    Ok(())
}

/// Cleans up after a killed run that wrote `<name>`: removes its
/// temporary folders `.<name>.partial-*` and record files
/// `.<name>.files-*`; an old folder renamed aside
/// (`.<name>.old-*`) is put back if `<name>` is missing, else removed.
/// Runs under the lock, so no live run owns them.
pub(super) fn recover(out: &Path, name: &str) -> Result<(), OutputError> {
    let mut partial = Vec::new();
    let mut old = Vec::new();
    for entry in std::fs::read_dir(out).map_err(io(out))? {
        let entry = entry.map_err(io(out))?;
        let file = entry.file_name();
        let Some(file) = file.to_str() else { continue };
        let Some(rest) = file.strip_prefix('.').and_then(|f| f.strip_prefix(name)) else {
            continue;
        };
        if rest.strip_prefix(".files-").is_some_and(is_suffix) {
            // A record never renamed into place; only a regular file.
            if entry.path().symlink_metadata().is_ok_and(|m| m.is_file()) {
                std::fs::remove_file(entry.path()).map_err(io(&entry.path()))?;
            }
            continue;
        }
        let list = if rest.strip_prefix(".partial-").is_some_and(is_suffix) {
            &mut partial
        } else if rest.strip_prefix(".old-").is_some_and(is_suffix) {
            &mut old
        } else {
            continue;
        };
        // Only real folders; never follow a link.
        if entry.path().symlink_metadata().is_ok_and(|m| m.is_dir()) {
            list.push(entry.path());
        }
    }
    let dest = out.join(name);
    for o in old {
        if dest.symlink_metadata().is_err() {
            std::fs::rename(&o, &dest).map_err(io(&o))?;
        } else {
            std::fs::remove_dir_all(&o).map_err(io(&o))?;
        }
    }
    for p in partial {
        std::fs::remove_dir_all(&p).map_err(io(&p))?;
    }
    Ok(())
}

/// The random part tempfile appends: 6 ASCII letters or digits.
fn is_suffix(s: &str) -> bool {
    s.len() == 6 && s.bytes().all(|b| b.is_ascii_alphanumeric())
}
