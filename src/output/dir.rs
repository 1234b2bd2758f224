//! Writes a report's files into `OUT/<scene stem>/`, all or nothing: the
//! files are written into a temporary folder inside `OUT`, which is renamed
//! into place only when every file is complete.

use super::{contact_workbook, summary_json, trajectory_csv, trajectory_workbook, Report};
use crate::scene::Labels;
use std::path::{Path, PathBuf};

/// Why the output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file-system operation failed.
    #[error("{path}: {source}")]
    Io {
        /// The path involved.
        path: PathBuf,
        /// The reason.
        source: std::io::Error,
    },
    /// The CSV writer failed.
    #[error("trajectory.csv: {0}")]
    Csv(#[from] csv::Error),
    /// The workbook writer failed.
    #[error("workbook: {0}")]
    Xlsx(#[from] rust_xlsxwriter::XlsxError),
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// The files of a report as (name, bytes): `trajectory.csv`, the workbook,
/// the study's own files and `summary.json`. The table and the workbook,
/// the two large ones, are made at the same time on two cores.
pub fn report_files(report: &Report, labels: Labels) -> Result<Vec<(String, Vec<u8>)>, OutputError> {
    let (csv, workbook) = rayon::join(
        || report.outputs.trajectory_csv.then(|| trajectory_csv(report)),
        || {
            report.outputs.xlsx.as_ref().map(|stem| {
                let bytes = match &report.contact {
                    Some(c) => contact_workbook(&report.dragon, &c.state, labels, report.outputs.xlsx_decimals),
                    None => trajectory_workbook(report, labels),
                };
                bytes.map(|b| (format!("{stem}.xlsx"), b))
            })
        },
    );
    let mut files = Vec::new();
    if let Some(csv) = csv {
        files.push(("trajectory.csv".to_string(), csv));
    }
    if let Some(workbook) = workbook {
        files.push(workbook?);
    }
    files.extend(report.extra_files.iter().cloned());
    let mut json = serde_json::to_vec_pretty(&summary_json(report)).expect("JSON values always serialise");
    json.push(b'\n');
    files.push(("summary.json".to_string(), json));
    Ok(files)
}

/// Writes one file all or nothing: into a temporary file beside it, then
/// renamed over `path`.
pub fn write_file_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    use std::io::Write as _;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".benchdragon-partial-")
        .tempfile_in(dir)
        .map_err(io(path))?;
    tmp.write_all(bytes).map_err(io(path))?;
    // A temporary file is private (0600); the result is an ordinary file.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        tmp.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))
            .map_err(io(path))?;
    }
    tmp.persist(path).map_err(|e| OutputError::Io {
        path: path.to_path_buf(),
        source: e.error,
    })?;
    Ok(())
}

/// Writes `files` as the folder `out/<name>`, replacing an older one.
/// Returns the folder.
pub fn write_report(out: &Path, name: &str, files: &[(String, Vec<u8>)]) -> Result<PathBuf, OutputError> {
    std::fs::create_dir_all(out).map_err(io(out))?;
    let tmp = tempfile::Builder::new()
        .prefix(&format!(".{name}.partial-"))
        .tempdir_in(out)
        .map_err(io(out))?;
    for (file, bytes) in files {
        let p = tmp.path().join(file);
        std::fs::write(&p, bytes).map_err(io(&p))?;
    }
    let dest = out.join(name);
    if dest.exists() {
        std::fs::remove_dir_all(&dest).map_err(io(&dest))?;
    }
    let kept = tmp.keep();
    std::fs::rename(&kept, &dest).map_err(|source| {
        let _ = std::fs::remove_dir_all(&kept);
        OutputError::Io {
            path: dest.clone(),
            source,
        }
    })?;
    Ok(dest)
}
