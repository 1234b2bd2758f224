//! `benchdragon.Scene`: a scene file loaded and checked as the command line
//! loads it, its fields readable, and changeable the way `--set` changes
//! them: the configuration is changed ([`apply_overrides`]) and checked
//! again ([`check_scene`]), so a value the command line refuses is refused
//! with the same `SceneError`.

use crate::error::scene_error;
use crate::interrupt::{no_panic, run_interruptible};
use crate::json::to_python;
use crate::result::PyRunResult;
use benchdragon::run::{run_analytic_cancellable, run_engine_with_progress};
use benchdragon::scene::{
    apply_overrides, check_scene, locate_field, parse_config, read_scene_file, Scene, SceneConfig,
    SceneError as RustSceneError, MAX_SWEEP_VALUES,
};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// A checked scene. Make one with `benchdragon.load(path)` or
/// `benchdragon.loads(text)`; change a number with `scene.set(field, value)`
/// (`--set` of the command line); run it with `scene.run(model)`.
#[pyclass(name = "Scene", module = "benchdragon")]
pub struct PyScene {
    /// The file named in errors.
    pub(crate) file: String,
    /// The scene's text, to name lines in errors.
    pub(crate) source: String,
    /// The configuration with every `set` applied.
    pub(crate) config: SceneConfig,
    /// The `set` calls so far, in order (a field set twice once, at its
    /// first place, with its last value).
    pub(crate) sets: Vec<(String, f64)>,
    /// The checked scene of `config`.
    pub(crate) scene: Arc<Scene>,
}

impl PyScene {
    /// Parses and checks `source`, naming `file` in errors.
    fn parse(py: Python<'_>, source: String, file: String) -> PyResult<Self> {
        let (config, scene) = no_panic(|| {
            let config = parse_config(&source, &file).map_err(|e| scene_error(py, e))?;
            let scene = check_scene(config.clone(), &source, &file).map_err(|e| scene_error(py, e))?;
            Ok((config, scene))
        })?;
        Ok(Self {
            file,
            source,
            config,
            sets: Vec::new(),
            scene: Arc::new(scene),
        })
    }

    /// An error about `field`, with its line in the scene's text.
    pub(crate) fn field_error(&self, py: Python<'_>, field: &str, message: String) -> PyErr {
        scene_error(
            py,
            RustSceneError::Invalid {
                file: self.file.clone(),
                line: locate_field(&self.source, field),
                field: field.to_string(),
                message,
            },
        )
    }
}

/// Reads and checks the scene file at `path` (RON), as `benchdragon run` does.
///
/// Raises `SceneError` (with `file`, `line`, `field`) for a file that cannot
/// be read, is not a scene, or holds a value the models cannot use.
#[pyfunction]
pub fn load(py: Python<'_>, path: PathBuf) -> PyResult<PyScene> {
    let source = read_scene_file(&path).map_err(|e| scene_error(py, e))?;
    PyScene::parse(py, source, path.display().to_string())
}

/// Parses and checks scene text (RON); `file` names it in errors and its
/// stem names the output folder (default `scene.ron`, so `scene`).
#[pyfunction]
#[pyo3(signature = (text, file = "scene.ron"))]
pub fn loads(py: Python<'_>, text: &str, file: &str) -> PyResult<PyScene> {
    // The same cap on the text as on a file.
    if text.len() as u64 > benchdragon::scene::MAX_SCENE_BYTES {
        return Err(scene_error(
            py,
            RustSceneError::Invalid {
                file: file.to_string(),
                line: None,
                field: "scene".into(),
                message: format!(
                    "the scene text has {} bytes; at most {}",
                    text.len(),
                    benchdragon::scene::MAX_SCENE_BYTES
                ),
            },
        ));
    }
    PyScene::parse(py, text.to_string(), file.to_string())
}

/// The node at `field` (dotted) of a scene's JSON configuration, looking
/// through enum variants as `--set` does (`path.pitch` is the pitch of
/// `Spiral(pitch: ..)`).
fn node_at<'a>(mut node: &'a serde_json::Value, field: &str) -> Option<&'a serde_json::Value> {
    for key in field.split('.') {
        let obj = node.as_object()?;
        node = match obj.get(key) {
            Some(child) => child,
            // An enum variant: the one entry's value holds the fields.
            None if obj.len() == 1 => obj.values().next()?.get(key)?,
            None => return None,
        };
    }
    Some(node)
}

#[pymethods]
impl PyScene {
    /// Sets the number at `field` (dotted, e.g. `"path.pitch"`,
    /// `"head.speed"`, `"dragon.body_count"`) to `value`, exactly as
    /// `--set field=value` does, and checks the scene again. On error
    /// (`SceneError` naming the field and its line) the scene is unchanged.
    fn set(&mut self, py: Python<'_>, field: &str, value: f64) -> PyResult<()> {
        if !value.is_finite() {
            return Err(self.field_error(py, field, format!("`{value}` is not finite")));
        }
        let config = apply_overrides(&self.config, &[(field.to_string(), value)])
            .map_err(|(f, m)| self.field_error(py, &f, m))?;
        let scene = check_scene(config.clone(), &self.source, &self.file).map_err(|e| scene_error(py, e))?;
        self.config = config;
        self.scene = Arc::new(scene);
        match self.sets.iter_mut().find(|(f, _)| f == field) {
            Some(slot) => slot.1 = value,
            None => self.sets.push((field.to_string(), value)),
        }
        Ok(())
    }

    /// The value at `field` (dotted, as for `set`): a number, a string, a
    /// list or a dict. Raises `SceneError` naming the field if there is none.
    fn get<'py>(&self, py: Python<'py>, field: &str) -> PyResult<Bound<'py, PyAny>> {
        let v = serde_json::to_value(&self.config).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let node = node_at(&v, field)
            .ok_or_else(|| self.field_error(py, field, format!("the scene has no field `{field}`")))?;
        to_python(py, node)
    }

    /// The whole configuration as a dict (every default filled in), with
    /// every `set` applied; enum values are one-entry dicts, e.g.
    /// `{"Spiral": {"pitch": 0.55, ...}}`.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = serde_json::to_value(&self.config).map_err(|e| PyValueError::new_err(e.to_string()))?;
        to_python(py, &v)
    }

    /// The `set` calls so far as (field, value), in order.
    #[getter]
    fn sets(&self) -> Vec<(String, f64)> {
        self.sets.clone()
    }

    /// The file named in errors, as given.
    #[getter]
    fn file(&self) -> &str {
        &self.file
    }

    /// The file stem: the name of the output folder.
    #[getter]
    fn stem(&self) -> &str {
        &self.scene.stem
    }

    /// The scene's title.
    #[getter]
    fn name(&self) -> &str {
        &self.scene.name
    }

    /// The scene's text as read.
    #[getter]
    fn source(&self) -> &str {
        &self.source
    }

    /// The study: `trajectory`, `first_contact`, `min_pitch`, `turnaround`
    /// or `max_head_speed`.
    #[getter]
    fn study(&self) -> &'static str {
        self.scene.study.kind()
    }

    /// Sample times (s), ascending, shape (T,).
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.scene.times)
    }

    /// End of the time span (s).
    #[getter]
    fn t_end(&self) -> f64 {
        self.scene.t_end
    }

    /// Head speed (m/s).
    #[getter]
    fn head_speed(&self) -> f64 {
        self.scene.head_speed
    }

    /// Number of handles (224 for the contest's dragon).
    #[getter]
    fn handle_count(&self) -> usize {
        self.scene.dragon.handle_count()
    }

    /// Number of boards (223 for the contest's dragon).
    #[getter]
    fn board_count(&self) -> usize {
        self.scene.dragon.board_count()
    }

    /// Runs the scene's study with `model` (`"analytic"` or `"engine"`),
    /// as `benchdragon run --model MODEL` does, with the GIL released.
    /// Ctrl-C stops an engine run at its next step, and an analytic run
    /// (studies included) at its next chain solve, and raises
    /// `KeyboardInterrupt`. Raises `SceneError` for a scene the model
    /// cannot run (a start the dragon cannot trail behind, an engine run
    /// past its step limit).
    #[pyo3(signature = (model = "analytic"))]
    fn run(&self, py: Python<'_>, model: &str) -> PyResult<PyRunResult> {
        let engine = match model {
            "analytic" => false,
            "engine" => true,
            other => {
                return Err(PyValueError::new_err(format!(
                    "model {other:?}: expected \"analytic\" or \"engine\""
                )))
            }
        };
        let scene = Arc::clone(&self.scene);
        let (report, seconds) = run_interruptible(py, |cancel| {
            let start = Instant::now();
            let report = if engine {
                run_engine_with_progress(&scene, &|_| (), cancel).map(|(report, _)| report)
            } else {
                run_analytic_cancellable(&scene, cancel)
            };
            (report, start.elapsed().as_secs_f64())
        })?;
        let report = report.map_err(|e| scene_error(py, e))?;
        no_panic(|| PyRunResult::new(py, report, Arc::clone(&self.scene), seconds))
    }

    fn __repr__(&self) -> String {
        format!(
            "<benchdragon.Scene {:?} ({}, {} samples, {} handles{})>",
            self.scene.stem,
            self.scene.study.kind(),
            self.scene.times.len(),
            self.scene.dragon.handle_count(),
            if self.sets.is_empty() {
                String::new()
            } else {
                let sets: Vec<String> = self.sets.iter().map(|(f, v)| format!("{f}={v}")).collect();
                format!(", set {}", sets.join(", "))
            }
        )
    }
}

/// Checks a list of values for one swept field, as `--set` checks its values.
pub(crate) fn check_values(scene: &PyScene, py: Python<'_>, field: &str, values: &[f64]) -> PyResult<()> {
    if values.is_empty() {
        return Err(scene.field_error(py, field, "no values to sweep".into()));
    }
    if values.len() > MAX_SWEEP_VALUES {
        return Err(scene.field_error(
            py,
            field,
            format!("{} values; at most {MAX_SWEEP_VALUES}", values.len()),
        ));
    }
    if let Some(v) = values.iter().find(|v| !v.is_finite()) {
        return Err(scene.field_error(py, field, format!("`{v}` is not finite")));
    }
    Ok(())
}
