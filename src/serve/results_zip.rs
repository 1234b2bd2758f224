//! "Download results": the files `run` writes for a scene
//! ([`scene_files`], the scene's own outputs settings), packed as a zip
//! under one folder named after the scene, as `run` would lay them out in
//! `OUT/STEM/`. Made in memory; the server writes no file.

use super::api_error::ApiError;
use crate::output::{scene_files, FileOptions, Report};
use crate::scene::Scene;
use axum::http::StatusCode;
use std::io::Write as _;

/// The zip of `report`'s files (a run of `scene`).
pub fn results_zip(scene: &Scene, report: &Report) -> Result<Vec<u8>, ApiError> {
    let options = FileOptions {
        labels: report.outputs.labels,
        pictures: report.outputs.pictures,
        animation: report.outputs.animation,
    };
    let files = scene_files(report, Some(scene.path.as_ref()), options).map_err(|e| {
        ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            format!("writing the output of {}: {e}", scene.file),
        )
    })?;
    let fail = |e: &dyn std::fmt::Display| {
        ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            format!("packing the results of {}: {e}", scene.file),
        )
    };
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in &files {
        zip.start_file(format!("{}/{name}", scene.stem), opts)
            .map_err(|e| fail(&e))?;
        zip.write_all(bytes).map_err(|e| fail(&e))?;
    }
    Ok(zip.finish().map_err(|e| fail(&e))?.into_inner())
}
