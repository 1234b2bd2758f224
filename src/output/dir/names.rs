//! Names and places checked before any file operation: a name that stays
//! in its folder, an `--out` that is or can be a folder.

use super::{io, OutputError, MAX_NAME_BYTES};
use std::path::Path;

/// Checks that `name` can be an output folder or file name of its own:
/// see the module doc. Costs nothing; call it before any work.
pub fn check_name(name: &str) -> Result<(), OutputError> {
    let why = if name.is_empty() {
        Some("is empty".to_string())
    } else if name == "." || name == ".." {
        Some("is `.` or `..`, which name the folder itself or its parent".to_string())
    } else if name.starts_with('.') {
        Some("starts with `.`: hidden names are kept for the tool's temporary folders".to_string())
    } else if name.contains(['/', '\\']) {
        Some("contains a path separator (`/` or `\\`)".to_string())
    } else if name.contains('\0') {
        Some("contains a NUL character".to_string())
    } else if name.len() > MAX_NAME_BYTES {
        Some(format!(
            "is {} bytes long; at most {MAX_NAME_BYTES} (file systems allow 255, and the temporary \
             folder adds to it)",
            name.len()
        ))
    } else {
        None
    };
    match why {
        Some(why) => Err(OutputError::BadName {
            name: name.to_string(),
            why,
        }),
        None => Ok(()),
    }
}

/// Checks that `out` is a folder or can be made one (it is not a file, and
/// nothing on the way to it is a file), and that making it makes no folder
/// outside it: a `..` after a folder that does not exist (`o3/../o4` with no
/// `o3`) is refused, since making the path would leave `o3` behind, empty.
/// Costs a few `stat`s; call it before any work.
pub fn check_out_folder(out: &Path) -> Result<(), OutputError> {
    check_no_missing_parent(out)?;
    let mut p = Some(out);
    while let Some(dir) = p {
        if dir.as_os_str().is_empty() {
            break;
        }
        match std::fs::metadata(dir) {
            Ok(m) if m.is_dir() => return Ok(()),
            Ok(_) => {
                return Err(OutputError::NotAFolder {
                    path: dir.to_path_buf(),
                    why: if dir == out {
                        "is a file, not a folder; give --out a folder (it is made if missing)".to_string()
                    } else {
                        format!("is a file, so the output folder {} cannot be made", out.display())
                    },
                })
            }
            Err(e)
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::NotFound | std::io::ErrorKind::NotADirectory
                ) =>
            {
                p = dir.parent()
            }
            Err(e) => return Err(io(dir)(e)),
        }
    }
    Ok(())
}

/// Refuses a `..` in `out` that follows a folder that does not exist (see
/// [`check_out_folder`]).
fn check_no_missing_parent(out: &Path) -> Result<(), OutputError> {
    use std::path::Component;
    let mut prefix = std::path::PathBuf::new();
    for c in out.components() {
        if c == Component::ParentDir && !prefix.as_os_str().is_empty() {
            match std::fs::metadata(&prefix) {
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                    return Err(OutputError::NotAFolder {
                        path: out.to_path_buf(),
                        why: format!(
                            "{} does not exist, and reaching `..` from it would make it only to leave it behind, \
                             empty; give the folder without `..`",
                            prefix.display()
                        ),
                    })
                }
                // A file on the way is the check below's to name; a folder is fine.
                _ => {}
            }
        }
        prefix.push(c);
    }
    Ok(())
}

/// What a non-regular file is, for messages.
pub(crate) fn kind(m: &std::fs::Metadata) -> &'static str {
    let t = m.file_type();
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_symlink() {
        "a symbolic link"
    } else if t.is_dir() {
        "a folder"
    } else if t.is_file() {
        "a regular file"
    } else {
        "not a regular file"
    }
}
