//! Writes one file the user named (`render -o`, `animate -o`), all or
//! nothing and never over something that is not a regular file: the bytes
//! go into a temporary file beside the target, which is then renamed over
//! it.
//!
//! - A symbolic link is written *through*: the file it points to is
//!   replaced, the link stays. A link to nothing is refused.
//! - A folder, device, FIFO or socket is refused: renaming over it would
//!   replace it (as root, `/dev/null` would become a regular file).
//! - An existing file keeps its permissions; a new one gets 0644.
//! - A file the command reads (the scene) is refused ([`output_file_target`]):
//!   compared as canonical paths, so `./s.html`, `dir/../s.html` and a link
//!   to the scene are all the scene.
//! - An existing file is replaced only if this tool wrote it and it has not
//!   changed since: [`write_output_file`] keeps, beside each file it writes,
//!   a hidden record `.<name>.sha256` of the bytes written, and
//!   [`output_file_target`] refuses a file whose bytes do not match its
//!   record (a person's own `index.html`, a page edited by hand, a file
//!   from before the records).

use super::dir::{io, kind, OutputError};
use std::path::{Path, PathBuf};

/// The regular file that writing `path` replaces or creates: `path`
/// itself, or the file a symbolic link at `path` points to. Refuses
/// anything else, and a missing folder. Costs a few `stat`s; call it before
/// any work.
pub fn file_target(path: &Path) -> Result<PathBuf, OutputError> {
    let not_ours = |p: &Path, why: String| OutputError::NotOurs {
        path: p.to_path_buf(),
        why,
    };
    let target = match path.symlink_metadata() {
        Ok(m) if m.file_type().is_symlink() => match std::fs::canonicalize(path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(not_ours(
                    path,
                    "is a symbolic link to nothing; point it at a file or remove it".into(),
                ))
            }
            Err(e) => return Err(io(path)(e)),
        },
        Ok(_) => path.to_path_buf(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => path.to_path_buf(),
        Err(e) => return Err(io(path)(e)),
    };
    match target.metadata() {
        Ok(m) if m.is_file() => {}
        Ok(m) => {
            let why = if target == path {
                format!("is {}, not a regular file", kind(&m))
            } else {
                format!(
                    "links to {}, which is {}, not a regular file",
                    target.display(),
                    kind(&m)
                )
            };
            return Err(not_ours(path, why));
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let dir = parent(&target);
            if !dir.is_dir() {
                return Err(OutputError::NotAFolder {
                    path: dir.to_path_buf(),
                    why: format!("no such folder, so {} cannot be written", path.display()),
                });
            }
        }
        Err(e) => return Err(io(&target)(e)),
    }
    Ok(target)
}

/// [`file_target`], and not one of `inputs` (the files the command reads:
/// the scene): the target and each input are compared as canonical paths,
/// so a name that reaches the scene by `..`, `.` or a symbolic link is the
/// scene. An input that cannot be resolved (missing) is no file to protect;
/// a target that does not exist yet is none of them. An existing target
/// must be one [`write_output_file`] wrote, unchanged since.
pub fn output_file_target(path: &Path, inputs: &[&Path]) -> Result<PathBuf, OutputError> {
    let target = file_target(path)?;
    let Ok(written) = std::fs::canonicalize(&target) else {
        return Ok(target);
    };
    for input in inputs {
        if std::fs::canonicalize(input).is_ok_and(|i| i == written) {
            return Err(OutputError::NotOurs {
                path: path.to_path_buf(),
                why: format!("is the file {} that this command reads", input.display()),
            });
        }
    }
    if !written_here(&target) {
        return Err(OutputError::NotOurs {
            path: path.to_path_buf(),
            why: "is a file this tool did not write, or one changed since it wrote it (no record of its bytes \
                  beside it)"
                .into(),
        });
    }
    Ok(target)
}

/// Where the record of the file `target` is: `.<name>.sha256` beside it.
fn record_path(target: &Path) -> Option<PathBuf> {
    let name = target.file_name()?.to_str()?;
    Some(parent(target).join(format!(".{name}.sha256")))
}

/// Longest record read (bytes): a SHA-256 in hex and a newline.
const RECORD_BYTES: u64 = 65;

/// The SHA-256 of `bytes`, in lowercase hex.
fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::Digest as _;
    sha2::Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// Whether the existing regular file `target` is one this tool wrote, as
/// written: its record names the SHA-256 of its present bytes. Reads the
/// file (an output of a few megabytes).
fn written_here(target: &Path) -> bool {
    let Some(record) = record_path(target) else {
        return false;
    };
    let Ok(meta) = record.symlink_metadata() else {
        return false;
    };
    if !meta.is_file() || meta.len() > RECORD_BYTES {
        return false;
    }
    let (Ok(hash), Ok(bytes)) = (std::fs::read_to_string(&record), std::fs::read(target)) else {
        return false;
    };
    hash.trim() == sha256_hex(&bytes)
}

/// Writes the file the user named, as [`write_file_atomic`] does, and then
/// its record (see the module doc), so that the next command may replace
/// it. Call [`output_file_target`] before any work.
pub fn write_output_file(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    write_file_atomic(path, bytes)?;
    let target = file_target(path)?;
    let Some(record) = record_path(&target) else {
        return Ok(());
    };
    // Something at the record's name that is not a regular file is left
    // alone; the file is then not replaced next time.
    if record.symlink_metadata().is_ok_and(|m| !m.is_file()) {
        return Ok(());
    }
    let mut hash = sha256_hex(bytes);
    hash.push('\n');
    write_file_atomic(&record, hash.as_bytes())
}

/// The folder `path` is in (`.` for a bare name).
fn parent(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Writes one file all or nothing, through a symbolic link, never over a
/// non-regular file (see the module doc).
pub fn write_file_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    use std::io::Write as _;
    let target = file_target(path)?;
    let old_permissions = target.metadata().ok().map(|m| m.permissions());
    let mut tmp = tempfile::Builder::new()
        .prefix(".benchdragon-partial-")
        .tempfile_in(parent(&target))
        .map_err(io(parent(&target)))?;
    tmp.write_all(bytes).map_err(io(tmp.path()))?;
    // A temporary file is private (0600); the result is an ordinary file.
    let permissions = match old_permissions {
        Some(p) => p,
        #[cfg(unix)]
        None => {
            use std::os::unix::fs::PermissionsExt as _;
            std::fs::Permissions::from_mode(0o644)
        }
        #[cfg(not(unix))]
        None => tmp.as_file().metadata().map_err(io(tmp.path()))?.permissions(),
    };
    tmp.as_file().set_permissions(permissions).map_err(io(tmp.path()))?;
    tmp.persist(&target).map_err(|e| io(&target)(e.error))?;
    Ok(())
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;

    #[test]
    fn a_link_is_written_through_and_stays_a_link() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.svg");
        std::fs::write(&real, b"old").unwrap();
        let link = dir.path().join("link.svg");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_file_atomic(&link, b"new").unwrap();
        assert!(link.symlink_metadata().unwrap().file_type().is_symlink());
        assert_eq!(std::fs::read(&real).unwrap(), b"new");
    }

    #[test]
    fn folders_fifos_and_dangling_links_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let e = write_file_atomic(dir.path(), b"x").unwrap_err();
        assert!(e.to_string().contains("is a folder, not a regular file"), "{e}");
        let dangling = dir.path().join("dangling.svg");
        std::os::unix::fs::symlink(dir.path().join("nothing"), &dangling).unwrap();
        let e = write_file_atomic(&dangling, b"x").unwrap_err();
        assert!(e.to_string().contains("symbolic link to nothing"), "{e}");
        let e = write_file_atomic(Path::new("/dev/null"), b"x").unwrap_err();
        assert!(e.to_string().contains("is a device"), "{e}");
        let e = write_file_atomic(&dir.path().join("no/such/x.svg"), b"x").unwrap_err();
        assert!(e.to_string().contains("no such folder"), "{e}");
    }

    #[test]
    fn an_input_is_refused_however_it_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let scene = dir.path().join("s.html");
        std::fs::write(&scene, b"Scene()").unwrap();
        std::fs::create_dir(dir.path().join("sub")).unwrap();
        let link = dir.path().join("link.html");
        std::os::unix::fs::symlink(&scene, &link).unwrap();
        for name in [
            scene.clone(),
            dir.path().join("sub/../s.html"),
            dir.path().join("./s.html"),
            link,
        ] {
            let e = output_file_target(&name, &[&scene]).unwrap_err();
            assert!(e.to_string().contains("that this command reads; not replaced"), "{e}");
        }
        let other = dir.path().join("page.html");
        assert_eq!(output_file_target(&other, &[&scene]).unwrap(), other);
        std::fs::write(&other, b"old").unwrap();
        assert_eq!(output_file_target(&other, &[&scene]).unwrap(), other);
        assert_eq!(std::fs::read(&scene).unwrap(), b"Scene()");
    }
}
