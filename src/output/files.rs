//! Every file of one scene's run, made at once: the data files of
//! [`report_files`] (the table and the workbook side by side), the pictures
//! and the animation page, on all cores. Question 1's outputs took 280 ms
//! one after the other, 236 ms of them the workbook alone; made side by side
//! they take about as long as the slowest one.

use super::{
    report_animation, report_files, report_pictures, AnimateError, ImageFormat, OutputError, PlotError, Report,
};
use crate::path::Path;
use crate::scene::Labels;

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
