//! `benchdragon.compare(scene)` and `benchdragon.sweep(scene, grid)`: the
//! command line's `compare` and `sweep`, returning arrays and dicts.

use crate::error::{scene_error, sweep_error};
use crate::interrupt::run_interruptible;
use crate::result::PyRunResult;
use crate::scene::{check_values, PyScene};
use benchdragon::run::{compare_runs, run_analytic_cancellable, run_engine_with_progress};
use benchdragon::scene::Override;
use benchdragon::sweep::{sweep_cancellable, SweepError, SweepPoint};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;
use std::time::Instant;

/// Runs `scene` with both models on its samples and measures the engine
/// against the analytic model at the instants both hold, as `benchdragon
/// compare` does. Returns a dict: `analytic` and `engine` (the two
/// `Result`s), `t` (N,), `position_error` (N, H, m) and `speed_error`
/// (N, H, engine − analytic, m/s), `max_position_error`,
/// `rms_position_error`, `max_speed_error`, `max_position_error_at` and
/// `max_speed_error_at` (where on the path: t, handle, s, curvature), and
/// the engine's `max_joint_error`, `max_path_error`, `engine_steps`.
/// Ctrl-C stops either run (`KeyboardInterrupt`): the analytic one at its
/// next chain solve, the engine's at its next step.
#[pyfunction]
pub fn compare<'py>(py: Python<'py>, scene: &PyScene) -> PyResult<Bound<'py, PyDict>> {
    let checked = Arc::clone(&scene.scene);
    let (runs, seconds) = run_interruptible(py, |cancel| {
        let start = Instant::now();
        let runs = run_analytic_cancellable(&checked, cancel).and_then(|a| {
            let a_seconds = start.elapsed().as_secs_f64();
            run_engine_with_progress(&checked, &|_| (), cancel).map(|(e, figures)| (a, a_seconds, e, figures))
        });
        (runs, start.elapsed().as_secs_f64())
    })?;
    let (analytic, analytic_seconds, engine, figures) = runs.map_err(|e| scene_error(py, e))?;
    let compared = compare_runs(&checked, analytic, engine, figures);
    let c = &compared.comparison;
    let summary = serde_json::to_value(&compared.summary).unwrap_or(serde_json::Value::Null);
    let n = c.per_time.len();
    let handles = c.rows.len().checked_div(n).unwrap_or(0);
    let t: Vec<f64> = c.per_time.iter().map(|p| p.0).collect();
    let position: Vec<f64> = c.rows.iter().map(|r| r.position_error).collect();
    let speed: Vec<f64> = c.rows.iter().map(|r| r.speed_error).collect();
    let out = PyDict::new(py);
    out.set_item("t", PyArray1::from_vec(py, t))?;
    out.set_item(
        "position_error",
        PyArray1::from_vec(py, position).reshape([n, handles])?,
    )?;
    out.set_item("speed_error", PyArray1::from_vec(py, speed).reshape([n, handles])?)?;
    out.set_item("max_position_error", c.max_position_error)?;
    out.set_item("rms_position_error", c.rms_position_error)?;
    out.set_item("max_speed_error", c.max_speed_error)?;
    out.set_item(
        "max_position_error_at",
        crate::json::to_python(py, &summary["max_position_error_at"])?,
    )?;
    out.set_item(
        "max_speed_error_at",
        crate::json::to_python(py, &summary["max_speed_error_at"])?,
    )?;
    out.set_item("max_joint_error", compared.engine_figures.max_joint_error)?;
    out.set_item("max_path_error", compared.engine_figures.max_path_error)?;
    out.set_item("engine_steps", compared.engine_figures.steps)?;
    // The summary `benchdragon compare` writes as summary.json.
    out.set_item("summary", crate::json::to_python(py, &summary)?)?;
    out.set_item(
        "analytic",
        PyRunResult::new(py, compared.analytic, Arc::clone(&checked), analytic_seconds)?,
    )?;
    out.set_item(
        "engine",
        PyRunResult::new(py, compared.engine, Arc::clone(&checked), seconds - analytic_seconds)?,
    )?;
    Ok(out)
}

/// The sweep of `overrides` (the scene's own `set`s first, one value each),
/// every point's run stopping at its next chain solve once `cancel` is
/// cancelled; the points in the order of the whole grid.
fn cancellable_sweep(
    source: &str,
    file: &str,
    fixed: &[Override],
    swept: &[Override],
    cancel: &benchdragon::cancel::CancelToken,
) -> Result<Vec<SweepPoint>, SweepError> {
    let all: Vec<Override> = fixed.iter().chain(swept).cloned().collect();
    sweep_cancellable(source, file, &all, &|| (), cancel)
}

/// Runs `scene` (with its `set`s) with the analytic model at every point
/// of the grid `{field: values}` (the last field varies fastest), on all
/// cores, as `benchdragon sweep --set field=a,b,c ...` does. Returns a dict
/// of arrays, one entry per grid point: `values` (a dict: field → (N,)),
/// `collision_time` (s, NaN where no contact), `colliding_boards` (N, 2,
/// from 1; 0 where no contact), `min_separation` (m), `peak_speed` (m/s),
/// `peak_handle`, `peak_time` (s). A value the scene cannot take raises
/// `SceneError` naming its field. Ctrl-C stops every point's run at its
/// next chain solve (`KeyboardInterrupt`).
#[pyfunction]
pub fn sweep<'py>(py: Python<'py>, scene: &PyScene, grid: &Bound<'py, PyDict>) -> PyResult<Bound<'py, PyDict>> {
    let grid: Vec<(String, Vec<f64>)> = grid
        .iter()
        .map(|(field, values)| Ok((field.extract()?, values.extract()?)))
        .collect::<PyResult<_>>()?;
    if grid.is_empty() {
        return Err(pyo3::exceptions::PyValueError::new_err(
            "sweep: the grid is empty; give {field: [values, ...]}",
        ));
    }
    for (field, values) in &grid {
        check_values(scene, py, field, values)?;
    }
    let fixed: Vec<Override> = scene
        .sets
        .iter()
        .map(|(field, v)| Override {
            field: field.clone(),
            values: vec![*v],
        })
        .collect();
    let swept: Vec<Override> = grid
        .iter()
        .map(|(field, values)| Override {
            field: field.clone(),
            values: values.clone(),
        })
        .collect();
    let (source, file) = (&scene.source, &scene.file);
    let points = run_interruptible(py, |cancel| cancellable_sweep(source, file, &fixed, &swept, cancel))?
        .map_err(|e| sweep_error(py, e, file, source))?;
    let column = |f: &dyn Fn(&SweepPoint) -> f64| PyArray1::from_vec(py, points.iter().map(f).collect());
    let values = PyDict::new(py);
    for (k, (field, _)) in grid.iter().enumerate() {
        let at = fixed.len() + k;
        values.set_item(field, column(&|p| p.values.get(at).map_or(f64::NAN, |v| v.1)))?;
    }
    let boards: Vec<i64> = points
        .iter()
        .flat_map(|p| {
            // Numbered from 1 as in sweep.csv; 0 where there is no contact.
            let (a, b) = p.colliding_boards.map_or((0, 0), |(a, b)| (a + 1, b + 1));
            [a as i64, b as i64]
        })
        .collect();
    let out = PyDict::new(py);
    out.set_item("values", values)?;
    out.set_item("collision_time", column(&|p| p.collision_time.unwrap_or(f64::NAN)))?;
    out.set_item(
        "colliding_boards",
        PyArray1::from_vec(py, boards).reshape([points.len(), 2])?,
    )?;
    out.set_item("min_separation", column(&|p| p.min_separation))?;
    out.set_item("peak_speed", column(&|p| p.peak_speed))?;
    out.set_item(
        "peak_handle",
        PyArray1::from_vec(py, points.iter().map(|p| p.peak_handle as i64).collect()),
    )?;
    out.set_item("peak_time", column(&|p| p.peak_time))?;
    Ok(out)
}
