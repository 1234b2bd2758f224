//! JSON values into Python objects through the standard `json` module, so a
//! summary read back from `summary.json` with `json.load` compares equal to
//! the one a run returns (the same text, parsed by the same parser).

use pyo3::prelude::*;

/// `value` as Python objects (dicts, lists, floats, ints, str, None).
pub fn to_python<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (value.to_string(),))
}
