//! Reads a scene file's text, bounded: at most [`MAX_SCENE_BYTES`] are read
//! (so `run /dev/zero` stops at once, naming the file and the cap), and
//! the text must be UTF-8. A leading byte-order mark is left for the
//! parser, which skips it. Files are opened without waiting: a FIFO with
//! no writer reads as empty at once instead of blocking the open forever
//! (a pipe that has a writer, `run <(sed … q1.ron)`, is read as ever).

use super::limits::MAX_SCENE_BYTES;
use super::SceneError;
use std::io::Read as _;
use std::path::Path;

/// Opens `file` for reading without blocking on a FIFO that has no
/// writer (POSIX `open` would wait for one). Reads from the file block as
/// usual: the non-blocking flag is cleared once it is open.
pub(crate) fn open_for_reading(file: &Path) -> std::io::Result<std::fs::File> {
    #[cfg(unix)]
    {
        use rustix::fs::{fcntl_getfl, fcntl_setfl, OFlags};
        use std::os::unix::fs::OpenOptionsExt as _;
        let f = std::fs::OpenOptions::new()
            .read(true)
            .custom_flags(OFlags::NONBLOCK.bits() as i32)
            .open(file)?;
        let flags = fcntl_getfl(&f)?;
        fcntl_setfl(&f, flags - OFlags::NONBLOCK)?;
        Ok(f)
    }
    #[cfg(not(unix))]
    {
        std::fs::File::open(file)
    }
}

/// Whether `file` is a FIFO (named pipe).
#[cfg(unix)]
fn f_is_fifo(file: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt as _;
    std::fs::metadata(file).is_ok_and(|m| m.file_type().is_fifo())
}

/// The text of the scene file `file`.
pub fn read_scene_file(file: &Path) -> Result<String, SceneError> {
    let name = file.display().to_string();
    let fail = |error: std::io::Error| SceneError::Io {
        file: name.clone(),
        error,
    };
    let f = open_for_reading(file).map_err(fail)?;
    if f.metadata().is_ok_and(|m| m.is_dir()) {
        return Err(fail(std::io::Error::other("it is a folder, not a scene file")));
    }
    let mut bytes = Vec::new();
    f.take(MAX_SCENE_BYTES + 1).read_to_end(&mut bytes).map_err(fail)?;
    #[cfg(unix)]
    if bytes.is_empty() && f_is_fifo(file) {
        return Err(fail(std::io::Error::other(
            "it is a FIFO (named pipe), and no scene text came through it",
        )));
    }
    if bytes.len() as u64 > MAX_SCENE_BYTES {
        return Err(fail(std::io::Error::other(format!(
            "it is larger than {} MiB (MAX_SCENE_BYTES), too large for a scene",
            MAX_SCENE_BYTES / (1024 * 1024)
        ))));
    }
    String::from_utf8(bytes).map_err(|e| {
        fail(std::io::Error::other(format!(
            "it is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )))
    })
}
