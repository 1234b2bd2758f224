//! Writers: the tidy trajectory CSV, the contest workbooks, the JSON
//! summary and the human summary, each into bytes, a directory writer
//! that makes a scene's output folder appear whole or not at all, pictures
//! (SVG or PNG) and a self-contained HTML animation.

mod animate;
mod csv;
mod dir;
mod file;
mod files;
mod plot;
mod plot_clearance;
mod plot_dragon;
mod plot_heatmap;
mod plot_lines;
mod plot_ratio;
mod plot_report;
mod plot_shortening;
mod plot_sweep;
mod study_plot;
mod summary;
mod table;
mod xlsx;

pub use self::animate::{
    animation_html, page_data, report_animation, AnimateError, Animation, AnimationContact, AnimationModel,
    DEFAULT_MAX_FRAMES,
};
pub use self::csv::trajectory_csv;
pub use self::dir::{
    check_name, check_out_folder, report_files, write_report, write_reports, OutputError, ReportFolder, LOCK_FILE,
    LOCK_WAIT, MAX_NAME_BYTES,
};
pub use self::file::{file_target, write_file_atomic};
pub use self::files::{scene_files, FileOptions, FilesError};
pub use self::plot::{ImageFormat, PlotError, DEFAULT_PICTURE_SIZE};
pub use self::plot_clearance::clearance_plot;
pub use self::plot_dragon::{dragon_picture, DragonPicture, Mark, HIGHLIGHT_FILL};
pub use self::plot_heatmap::{speed_heatmap, LEVELS};
pub use self::plot_lines::{error_plot, trajectory_plot};
pub use self::plot_ratio::speed_ratio_plot;
pub use self::plot_report::{picture_handles, report_pictures};
pub use self::plot_shortening::shortening_plot;
pub use self::plot_sweep::{sweep_plot, SweepSeries};
pub use self::study_plot::{study_pictures, SCurveMarks, ShorteningPoint, StudyDragon, StudyPlot};
pub use self::summary::{human_summary, summary_json};
pub use self::table::{ContactReport, Report, ReportRow};
pub use self::xlsx::{contact_workbook, trajectory_workbook};
