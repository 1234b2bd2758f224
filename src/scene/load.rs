//! Reading a scene: the file (through [`super::read_scene_file`]'s cap), the
//! RON text (a byte-order mark skipped, bare optional values allowed) and
//! the check ([`super::check_scene`]).

use super::checked::{Scene, SceneError};
use super::config::SceneConfig;
use super::validate::check_scene;
use std::path::Path as FsPath;

/// Reads and checks the scene file at `file`.
pub fn load_scene(file: &FsPath) -> Result<Scene, SceneError> {
    let source = super::read_scene_file(file)?;
    parse_scene(&source, &file.display().to_string())
}

/// Parses and checks scene text; `file` names it in errors. Optional
/// fields may be written bare (`xlsx: "result1"`) or as `Some(..)`.
pub fn parse_scene(source: &str, file: &str) -> Result<Scene, SceneError> {
    check_scene(parse_config(source, file)?, source, file)
}

/// Parses scene text into its unchecked configuration.
pub fn parse_config(source: &str, file: &str) -> Result<SceneConfig, SceneError> {
    let options = ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
    // Windows editors save UTF-8 with a byte-order mark; it is not RON.
    options
        .from_str(source.strip_prefix('\u{feff}').unwrap_or(source))
        .map_err(|e| SceneError::Syntax {
            file: file.to_string(),
            line: e.span.start.line,
            col: e.span.start.col,
            message: e.code.to_string(),
        })
}
