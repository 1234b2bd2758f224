//! Every file of one scene's run, decided here and made at once: the data files of
//! [`report_files`] (the table and the workbook side by side), the pictures
//! and the animation page, on all cores. Question 1's outputs took 280 ms
//! one after the other, 236 ms of them the workbook alone; made side by side
//! they take about as long as the slowest one.

use super::{
    contact_workbook, report_animation, report_pictures, summary_json, trajectory_csv, trajectory_workbook,
    AnimateError, ImageFormat, Labels, OutputConfig, OutputError, PlotError, Report,
};
use crate::path::Path;

/// Which files beyond the data files a run writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FileOptions {
    /// Label language of the workbook.
    pub labels: Labels,
    /// Pictures in this format, or none.
    pub pictures: Option<ImageFormat>,
    /// Whether to write `animation.html`.
    pub animation: bool,
}

impl FileOptions {
    /// The scene's `outputs`, with the command line's flags over them:
    /// `--labels` replaces the scene's labels, `--pictures` its pictures'
    /// format, and `--animate` adds the page.
    pub fn with_flags(
        outputs: &OutputConfig,
        labels: Option<Labels>,
        pictures: Option<ImageFormat>,
        animate: bool,
    ) -> Self {
        Self {
            labels: labels.unwrap_or(outputs.labels),
            pictures: pictures.or(outputs.pictures),
            animation: animate || outputs.animation,
        }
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
    files.push((
        "summary.json".to_string(),
        super::summary::json_file(&summary_json(report)),
    ));
    Ok(files)
}

/// Why a run's files could not be made.
#[derive(Debug, thiserror::Error)]
pub enum FilesError {
    /// The table, the workbook or the summary.
    #[error("preparing the output: {0}")]
    Output(#[from] OutputError),
    /// A picture.
    #[error("drawing the pictures: {0}")]
    Plot(#[from] PlotError),
    /// The animation page.
    #[error("making the animation: {0}")]
    Animate(#[from] AnimateError),
}

/// Every file of `report` as (name, bytes), in a fixed order: the data files
/// of [`report_files`], then the pictures, then `animation.html`. Pictures
/// are drawn for a report with samples or study pictures, the page only for
/// one with samples; `path` is drawn behind the dragon when given.
pub fn scene_files(
    report: &Report,
    path: Option<&dyn Path>,
    options: FileOptions,
) -> Result<Vec<(String, Vec<u8>)>, FilesError> {
    let drawable = !report.states.is_empty() || report.study_plot.is_some();
    let (data, (pictures, animation)) = rayon::join(
        || report_files(report, options.labels),
        || {
            rayon::join(
                || {
                    options
                        .pictures
                        .filter(|_| drawable)
                        .map(|f| report_pictures(report, path, f))
                },
                || (options.animation && !report.states.is_empty()).then(|| report_animation(report, path)),
            )
        },
    );
    let mut files = data?;
    if report.outputs.loads {
        files.push(("loads.csv".to_string(), super::loads_csv(report)));
    }
    if let Some(pictures) = pictures {
        files.extend(pictures?);
    }
    if let Some(html) = animation {
        files.push(("animation.html".to_string(), html?.into_bytes()));
    }
    Ok(files)
}
