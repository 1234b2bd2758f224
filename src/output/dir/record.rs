//! What the tool last wrote into each folder: `OUT/.<name>.files`, one file
//! name per line, written after the folder is swapped in. An existing
//! `OUT/<name>` is replaced only if every file in it is one the tool wrote
//! there (named in the record) or one this run writes; a scene, notes or
//! anything else a person put there makes the run refuse, naming the file.
//! A folder written before the record existed (no record) is replaced only
//! if it holds nothing but the files this run writes.
//!
//! The record lives beside the folder, not in it, so that a result folder
//! holds only its results. Its name starts with `.`, which no output name
//! may (see `names.rs`), like the tool's lock and temporary folders.

use super::{io, OutputError};
use std::path::{Path, PathBuf};

/// Longest record read (bytes): a folder of 10,000 names of 200 bytes.
const MAX_RECORD_BYTES: u64 = 2_000_000;

/// `OUT/.<name>.files`.
fn record_path(out: &Path, name: &str) -> PathBuf {
    out.join(format!(".{name}.files"))
}

/// The names the record of `OUT/<name>` lists; none if there is no record,
/// or if what is there is not a regular file of a sane size (it is then
/// not trusted, and not replaced either).
pub(super) fn recorded(out: &Path, name: &str) -> Vec<String> {
    let p = record_path(out, name);
    let Ok(meta) = p.symlink_metadata() else {
        return Vec::new();
    };
    if !meta.is_file() || meta.len() > MAX_RECORD_BYTES {
        return Vec::new();
    }
    std::fs::read_to_string(&p)
        .map(|text| text.lines().filter(|l| !l.is_empty()).map(str::to_string).collect())
        .unwrap_or_default()
}

/// Records `files` as what the tool wrote into `OUT/<name>`: written to a
/// temporary name and renamed over the old record, so a run killed midway
/// leaves the old record or the new one. Something at the record's name
/// that is not a regular file is left alone, and no record is written.
pub(super) fn record(out: &Path, name: &str, files: &[&str]) -> Result<(), OutputError> {
    let p = record_path(out, name);
    if p.symlink_metadata().is_ok_and(|m| !m.is_file()) {
        return Ok(());
    }
    let mut text = String::new();
    for f in files {
        text.push_str(f);
        text.push('\n');
    }
    let mut tmp = tempfile::Builder::new()
        .prefix(&format!(".{name}.files-"))
        .tempfile_in(out)
        .map_err(io(out))?;
    std::io::Write::write_all(&mut tmp, text.as_bytes()).map_err(io(tmp.path()))?;
    tmp.persist(&p).map_err(|e| io(&p)(e.error))?;
    Ok(())
}
