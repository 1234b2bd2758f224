//! `benchdragon.SceneError`: a scene that could not be loaded, changed or
//! run, with the same text as the command line's error and its parts as
//! attributes (`message`, `file`, `line`, `field`, `col`; `None` where the
//! error has none).

use benchdragon::scene::{locate_field, SceneError as RustSceneError};
use benchdragon::sweep::SweepError;
use pyo3::exceptions::{PyException, PyKeyboardInterrupt, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    benchdragon,
    SceneError,
    PyException,
    "A scene that could not be loaded, changed or run. `str(e)` is the command line's message \
     (`FILE:LINE: field `FIELD`: MESSAGE`); `e.message`, `e.file`, `e.line` (1-based), `e.col` \
     and `e.field` (dotted, e.g. `path.pitch`) are its parts, `None` where absent."
);

/// The parts of a `SceneError`.
#[derive(Debug, Default)]
pub struct Parts {
    /// The whole text, as the command line prints it after `Error: `.
    pub text: String,
    /// What is wrong, without the place.
    pub message: String,
    /// The scene file, as given.
    pub file: Option<String>,
    /// 1-based line.
    pub line: Option<usize>,
    /// 1-based column (syntax errors).
    pub col: Option<usize>,
    /// Dotted field path.
    pub field: Option<String>,
}

impl Parts {
    /// The Python exception.
    pub fn into_err(self, py: Python<'_>) -> PyErr {
        let err = SceneError::new_err(self.text.clone());
        let value = err.value(py);
        // Setting attributes on a fresh exception object cannot fail short of
        // memory exhaustion; if it does, that error is the one raised.
        let set = || -> PyResult<()> {
            value.setattr("message", &self.message)?;
            value.setattr("file", &self.file)?;
            value.setattr("line", self.line)?;
            value.setattr("col", self.col)?;
            value.setattr("field", &self.field)?;
            Ok(())
        };
        match set() {
            Ok(()) => err,
            Err(e) => e,
        }
    }
}

/// A library scene error as a Python exception. A cancelled run becomes
/// `KeyboardInterrupt` (only Ctrl-C cancels a run started from Python).
pub fn scene_error(py: Python<'_>, e: RustSceneError) -> PyErr {
    let text = e.to_string();
    let parts = match e {
        RustSceneError::Io { file, error } => Parts {
            text,
            message: format!("cannot read the scene: {error}"),
            file: Some(file),
            ..Parts::default()
        },
        RustSceneError::Syntax {
            file,
            line,
            col,
            message,
        } => Parts {
            text,
            message,
            file: Some(file),
            line: Some(line),
            col: Some(col),
            field: None,
        },
        RustSceneError::Invalid {
            file,
            line,
            field,
            message,
        } => Parts {
            text,
            message,
            file: Some(file),
            line,
            col: None,
            field: Some(field),
        },
        RustSceneError::Cancelled { .. } => return PyKeyboardInterrupt::new_err(text),
    };
    parts.into_err(py)
}

/// A sweep error: a bad value names its field (and the field's line in
/// `source`); a grid too large is a `ValueError`.
pub fn sweep_error(py: Python<'_>, e: SweepError, file: &str, source: &str) -> PyErr {
    let text = e.to_string();
    match e {
        SweepError::Scene(e) => scene_error(py, e),
        SweepError::Set { field, message, .. } => Parts {
            text,
            message,
            file: Some(file.to_string()),
            line: locate_field(source, &field),
            col: None,
            field: Some(field),
        }
        .into_err(py),
        SweepError::TooLarge { .. } => PyValueError::new_err(text),
        // Shards, resume and files belong to the command line's sweeps into
        // a folder; the Python sweep returns its points in memory.
        _ => pyo3::exceptions::PyRuntimeError::new_err(text),
    }
}
