//! `benchdragon.Result`: one run's table as numpy arrays (each one buffer
//! moved from Rust, no element objects), its summary as the dict equal to
//! `summary.json`, and `write(out_dir)`, which writes the folder
//! `benchdragon run` writes.

use crate::json::to_python;
use benchdragon::output::{
    check_name, check_out_folder, scene_files, summary_json, write_reports, FileOptions, FilesError, ImageFormat,
    OutputError, Report,
};
use benchdragon::scene::{Labels, Scene};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Arc;

/// The table of a report in rows of handles: times (T), and x, y, speed
/// (T × H, row-major), each filled in one pass.
pub struct Table {
    /// Sample times (s).
    pub t: Vec<f64>,
    /// Handle x (m).
    pub x: Vec<f64>,
    /// Handle y (m).
    pub y: Vec<f64>,
    /// Handle speed (m/s).
    pub speed: Vec<f64>,
    /// Handles per sample.
    pub handles: usize,
}

impl Table {
    /// The table of `report`'s samples (those of `trajectory.csv`).
    pub fn of(report: &Report) -> Self {
        let handles = report.dragon.handle_count();
        let cells = report.states.len() * handles;
        let mut table = Self {
            t: Vec::with_capacity(report.states.len()),
            x: Vec::with_capacity(cells),
            y: Vec::with_capacity(cells),
            speed: Vec::with_capacity(cells),
            handles,
        };
        for st in &report.states {
            table.t.push(st.t);
            table.x.extend(st.position.iter().map(|p| p.x));
            table.y.extend(st.position.iter().map(|p| p.y));
            table.speed.extend_from_slice(&st.speed);
        }
        table
    }
}

/// The result of `Scene.run`: `t` (T,), `x`, `y`, `speed` (T, H) as numpy
/// float64 arrays, the rows of `trajectory.csv`; `summary`, the dict equal
/// to `summary.json`; `write(out_dir)`.
#[pyclass(name = "Result", module = "benchdragon", frozen)]
pub struct PyRunResult {
    report: Report,
    scene: Arc<Scene>,
    t: Py<PyArray1<f64>>,
    x: Py<PyArray2<f64>>,
    y: Py<PyArray2<f64>>,
    speed: Py<PyArray2<f64>>,
    summary: Py<PyAny>,
    rust_seconds: f64,
}

/// A (T × H) array owning `cells` without copying it.
fn matrix(py: Python<'_>, cells: Vec<f64>, rows: usize, handles: usize) -> PyResult<Py<PyArray2<f64>>> {
    Ok(PyArray1::from_vec(py, cells).reshape([rows, handles])?.unbind())
}

impl PyRunResult {
    /// Wraps `report` (of `scene`), which took `rust_seconds` in Rust.
    pub fn new(py: Python<'_>, report: Report, scene: Arc<Scene>, rust_seconds: f64) -> PyResult<Self> {
        let table = Table::of(&report);
        let rows = table.t.len();
        Ok(Self {
            x: matrix(py, table.x, rows, table.handles)?,
            y: matrix(py, table.y, rows, table.handles)?,
            speed: matrix(py, table.speed, rows, table.handles)?,
            t: PyArray1::from_vec(py, table.t).unbind(),
            summary: to_python(py, &summary_json(&report))?.unbind(),
            report,
            scene,
            rust_seconds,
        })
    }

    /// The report (for `compare`).
    pub fn report(&self) -> &Report {
        &self.report
    }
}

/// `labels` as the command line's `--labels` takes it.
fn labels(name: &str) -> PyResult<Labels> {
    match name.to_ascii_lowercase().as_str() {
        "en" => Ok(Labels::En),
        "zh" => Ok(Labels::Zh),
        _ => Err(PyValueError::new_err(format!(
            "labels {name:?}: expected \"en\" or \"zh\""
        ))),
    }
}

/// `pictures` as the command line's `--pictures` takes it.
fn image_format(name: &str) -> PyResult<ImageFormat> {
    match name.to_ascii_lowercase().as_str() {
        "svg" => Ok(ImageFormat::Svg),
        "png" => Ok(ImageFormat::Png),
        _ => Err(PyValueError::new_err(format!(
            "pictures {name:?}: expected \"svg\" or \"png\""
        ))),
    }
}

/// An output error as `ValueError` (a name the tool refuses) or `OSError`.
fn output_error(what: &str, e: OutputError) -> PyErr {
    match e {
        OutputError::BadName { .. } => PyValueError::new_err(format!("{what}: {e}")),
        _ => PyOSError::new_err(format!("{what}: {e}")),
    }
}

#[pymethods]
impl PyRunResult {
    /// Sample times (s), shape (T,).
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.t.bind(py).clone()
    }

    /// Handle x (m), shape (T, H): row k is time `t[k]`, column h handle h
    /// (0 = the head's front handle).
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.x.bind(py).clone()
    }

    /// Handle y (m), shape (T, H).
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.y.bind(py).clone()
    }

    /// Handle speed along the path (m/s), shape (T, H).
    #[getter]
    fn speed<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.speed.bind(py).clone()
    }

    /// The summary: the dict equal to the run's `summary.json` (rows of the
    /// report times and handles, and the study's figures).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.summary.bind(py).clone()
    }

    /// The model that ran: `analytic` or `engine`.
    #[getter]
    fn model(&self) -> &'static str {
        self.report.model
    }

    /// The study: `trajectory`, `first_contact`, ….
    #[getter]
    fn study(&self) -> &'static str {
        self.report.study
    }

    /// Wall-clock seconds the run took in Rust (the model alone, without
    /// making the arrays and the dict): `Scene.run`'s own cost is the
    /// difference to its total time.
    #[getter]
    fn rust_seconds(&self) -> f64 {
        self.rust_seconds
    }

    /// Writes the folder `out_dir/STEM/` exactly as `benchdragon run
    /// SCENE --out out_dir` writes it (same files, same bytes), replacing an
    /// older one the tool wrote; `labels` (`"en"`, `"zh"`), `pictures`
    /// (`"svg"`, `"png"`) and `animation` override the scene's outputs as
    /// `--labels`, `--pictures` and `--animate` do. Returns the folder.
    #[pyo3(signature = (out_dir, labels = None, pictures = None, animation = None))]
    fn write(
        &self,
        py: Python<'_>,
        out_dir: PathBuf,
        labels: Option<&str>,
        pictures: Option<&str>,
        animation: Option<bool>,
    ) -> PyResult<PathBuf> {
        let report = &self.report;
        let options = FileOptions {
            labels: labels.map(self::labels).transpose()?.unwrap_or(report.outputs.labels),
            pictures: pictures.map(image_format).transpose()?.or(report.outputs.pictures),
            animation: animation.unwrap_or(report.outputs.animation),
        };
        // The command line's checks, before any work.
        check_out_folder(&out_dir).map_err(|e| output_error("out_dir", e))?;
        check_name(&report.scene).map_err(|e| output_error(&format!("{}: its output folder", self.scene.file), e))?;
        if let Some(x) = &report.outputs.xlsx {
            check_name(&format!("{x}.xlsx"))
                .map_err(|e| output_error(&format!("{}: outputs.xlsx", self.scene.file), e))?;
        }
        let scene = &self.scene;
        let written = py.detach(|| {
            crate::interrupt::no_panic(|| {
                let files = scene_files(report, Some(scene.path.as_ref()), options).map_err(|e| match e {
                    FilesError::Output(e) => output_error(&format!("writing the output of {}", scene.file), e),
                    other => PyRuntimeError::new_err(format!("writing the output of {}: {other}", scene.file)),
                })?;
                let mut dirs = write_reports(&out_dir, &[(report.scene.clone(), files)])
                    .map_err(|e| output_error("writing the output", e))?;
                Ok(dirs.remove(0))
            })
        })?;
        Ok(written)
    }

    fn __repr__(&self) -> String {
        format!(
            "<benchdragon.Result {} of {:?} by the {} model: {} samples × {} handles>",
            self.report.study,
            self.report.scene,
            self.report.model,
            self.report.states.len(),
            self.report.dragon.handle_count()
        )
    }
}
