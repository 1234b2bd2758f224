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
    if target.exists() {
        if let Some(why) = not_written_here(&target) {
            return Err(OutputError::NotOurs {
                path: path.to_path_buf(),
                why: format!("is a file this tool did not write, or one changed since it wrote it: it {why}"),
            });
        }
    }
    record_writable(path, &target)?;
    Ok(target)
}

/// Where the record of the file `target` is: `.<name>.sha256` beside it.
fn record_path(target: &Path) -> Option<PathBuf> {
    let mut name = std::ffi::OsString::from(".");
    name.push(target.file_name()?);
    name.push(".sha256");
    Some(parent(target).join(name))
}

/// Longest file name a record may have (bytes): the usual `NAME_MAX`.
const MAX_RECORD_NAME: usize = 255;

/// Longest record read (bytes): a SHA-256 in hex, a space, a byte count
/// and a newline.
const RECORD_BYTES: u64 = 128;

/// `digest` in lowercase hex.
fn hex(digest: impl AsRef<[u8]>) -> String {
    digest.as_ref().iter().map(|b| format!("{b:02x}")).collect()
}

/// The SHA-256 of `bytes`, in lowercase hex.
fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::Digest as _;
    hex(sha2::Sha256::digest(bytes))
}

/// The record of `bytes`: `<sha256 hex> <length>`.
fn record_line(bytes: &[u8]) -> String {
    format!("{} {}\n", sha256_hex(bytes), bytes.len())
}

/// Why the existing regular file `target` is not one this tool wrote as
/// written, or `None` if it is: its record must be a regular file of a
/// SHA-256 and a length, the length the file's, and the SHA-256 that of
/// its bytes. The file is hashed only when its length matches, streamed,
/// so the check's memory is constant and its time that of reading a file
/// the tool wrote.
fn not_written_here(target: &Path) -> Option<String> {
    let Some(record) = record_path(target) else {
        return Some("has no name a record can stand beside".into());
    };
    let shown = record
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let meta = match record.symlink_metadata() {
        Ok(m) => m,
        Err(_) => {
            return Some(format!(
                "has no record of the bytes this tool wrote ({shown} beside it)"
            ))
        }
    };
    if !meta.is_file() {
        return Some(format!(
            "has a record {shown} that is {}, not a regular file",
            kind(&meta)
        ));
    }
    if meta.len() > RECORD_BYTES {
        return Some(format!("has a record {shown} that is not one this tool writes"));
    }
    let text = std::fs::read_to_string(&record).unwrap_or_default();
    let parsed = text.trim_end().split_once(' ').and_then(|(hash, len)| {
        let ok = hash.len() == 64 && hash.bytes().all(|c| c.is_ascii_digit() || (b'a'..=b'f').contains(&c));
        ok.then_some(hash).zip(len.parse::<u64>().ok())
    });
    let Some((hash, len)) = parsed else {
        return Some(format!("has a record {shown} that is not one this tool writes"));
    };
    let changed = || {
        Some(format!(
            "was changed since this tool wrote it (its bytes differ from {shown})"
        ))
    };
    if std::fs::metadata(target).map(|m| m.len()).ok() != Some(len) {
        return changed();
    }
    let Ok(mut file) = std::fs::File::open(target) else {
        return changed();
    };
    use sha2::Digest as _;
    let mut hasher = sha2::Sha256::new();
    if std::io::copy(&mut file, &mut hasher).is_err() {
        return changed();
    }
    if hex(hasher.finalize()) != hash {
        return changed();
    }
    None
}

/// Refuses a record name that something other than a regular file holds:
/// the record could not be written, and the file would then be refused
/// next time.
fn record_writable(path: &Path, target: &Path) -> Result<(), OutputError> {
    let Some(record) = record_path(target) else {
        return Ok(());
    };
    if record.file_name().map_or(0, |n| n.len()) > MAX_RECORD_NAME {
        return Err(OutputError::NotOurs {
            path: path.to_path_buf(),
            why: format!(
                "has a name too long for its record beside it (.<name>.sha256 must fit in {MAX_RECORD_NAME} \
                 bytes); give a shorter name"
            ),
        });
    }
    match record.symlink_metadata() {
        Ok(m) if !m.is_file() => Err(OutputError::NotOurs {
            path: path.to_path_buf(),
            why: format!(
                "cannot have its record {} written beside it: that is {}, not a regular file",
                record.display(),
                kind(&m)
            ),
        }),
        _ => Ok(()),
    }
}

/// Writes the file the user named, as [`write_file_atomic`] does, and then
/// its record (see the module doc), so that the next command may replace
/// it. Call [`output_file_target`] before any work.
pub fn write_output_file(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let target = file_target(path)?;
    record_writable(path, &target)?;
    write_file_atomic(path, bytes)?;
    match record_path(&target) {
        Some(record) => write_file_atomic(&record, record_line(bytes).as_bytes()),
        None => Ok(()),
    }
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
        write_output_file(&other, b"old").unwrap();
        assert_eq!(output_file_target(&other, &[&scene]).unwrap(), other);
        assert_eq!(std::fs::read(&scene).unwrap(), b"Scene()");
    }

    /// Each reason a file is not the tool's, said as it is; and a record
    /// name held by something else is refused before the file is written.
    #[test]
    fn a_file_is_replaced_only_as_the_tool_wrote_it() {
        let dir = tempfile::tempdir().unwrap();
        let page = dir.path().join("p.html");
        let record = dir.path().join(".p.html.sha256");
        let refused = |why: &str| {
            let e = output_file_target(&page, &[]).unwrap_err().to_string();
            assert!(e.contains(why), "{e}");
        };
        std::fs::write(&page, b"mine").unwrap();
        refused("has no record");
        std::fs::write(&record, b"00").unwrap();
        refused("not one this tool writes");
        std::fs::remove_file(&page).unwrap();
        write_output_file(&page, b"written").unwrap();
        assert_eq!(
            std::fs::read_to_string(&record).unwrap(),
            format!("{} 7\n", sha256_hex(b"written"))
        );
        assert!(output_file_target(&page, &[]).is_ok());
        std::fs::write(&page, b"WRITTEN").unwrap();
        refused("was changed since");
        std::fs::write(&page, b"written, then more").unwrap();
        refused("was changed since");
        std::fs::remove_file(&record).unwrap();
        std::fs::create_dir(&record).unwrap();
        refused("is a folder, not a regular file");
        // A new file whose record name is taken is not written at all.
        let fresh = dir.path().join("q.html");
        std::fs::create_dir(dir.path().join(".q.html.sha256")).unwrap();
        let e = write_output_file(&fresh, b"x").unwrap_err().to_string();
        assert!(e.contains("cannot have its record"), "{e}");
        assert!(!fresh.exists());
    }
}
