//! Reads a scene file's text, bounded: at most [`MAX_SCENE_BYTES`] are read
//! (so `run /dev/zero` stops at once, naming the file and the cap), and
//! the text must be UTF-8. A leading byte-order mark is left for the
//! parser, which skips it.

use super::limits::MAX_SCENE_BYTES;
use super::SceneError;
use std::io::Read as _;
use std::path::Path;

/// The text of the scene file `file`.
pub fn read_scene_file(file: &Path) -> Result<String, SceneError> {
    let name = file.display().to_string();
    let fail = |error: std::io::Error| SceneError::Io {
        file: name.clone(),
        error,
    };
    let f = std::fs::File::open(file).map_err(fail)?;
    if f.metadata().is_ok_and(|m| m.is_dir()) {
        return Err(fail(std::io::Error::other("it is a folder, not a scene file")));
    }
    let mut bytes = Vec::new();
    f.take(MAX_SCENE_BYTES + 1).read_to_end(&mut bytes).map_err(fail)?;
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
