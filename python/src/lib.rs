//! `benchdragon._benchdragon`: the Python extension module of benchdragon
//! (PyO3). It exposes the library, not the command line: scenes loaded and
//! changed the way `--set` changes them ([`scene`]), runs whose tables come
//! back as numpy arrays and whose files are written as `run` writes them
//! ([`result`]), `compare` and `sweep` ([`studies`]), scene errors as
//! `benchdragon.SceneError` ([`error`]), and every run with the GIL
//! released and Ctrl-C honoured ([`interrupt`]).
//!
//! The pure-Python package `python/benchdragon/` re-exports this module and
//! carries the type stubs.

use pyo3::prelude::*;

pub mod error;
pub mod interrupt;
pub mod json;
pub mod result;
pub mod scene;
pub mod studies;

/// The extension module.
#[pymodule]
fn _benchdragon(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("SceneError", py.get_type::<error::SceneError>())?;
    m.add_class::<scene::PyScene>()?;
    m.add_class::<result::PyRunResult>()?;
    m.add_function(wrap_pyfunction!(scene::load, m)?)?;
    m.add_function(wrap_pyfunction!(scene::loads, m)?)?;
    m.add_function(wrap_pyfunction!(studies::compare, m)?)?;
    m.add_function(wrap_pyfunction!(studies::sweep, m)?)?;
    m.add(
        "HANDLES_CONTEST",
        benchdragon::dragon::DragonSpec::contest().handle_count(),
    )?;
    Ok(())
}
