//! Writers: the tidy trajectory CSV, the contest workbooks, the JSON
//! summary and the human summary, each into bytes, a directory writer
//! that makes a scene's output folder appear whole or not at all, pictures
//! (SVG or PNG) and a self-contained HTML animation.

mod animate;
mod comparison;
mod config;
mod csv;
mod design_front;
mod dir;
mod figures;
mod file;
mod files;
mod head_profile;
mod loads;
mod plot;
mod profile;
mod scan;
mod summary;
mod table;
mod xlsx;

pub use self::animate::{
    animation_html, page_data, report_animation, AnimateError, Animation, AnimationContact, AnimationModel,
    DEFAULT_MAX_FRAMES,
};
pub use self::comparison::{
    comparison_files, contact_disagreement, human_comparison, ComparePitchCheck, CompareSummary, CompareSweeps,
};
pub use self::config::{Labels, OutputConfig};
pub use self::csv::trajectory_csv;
pub use self::design_front::{design_front_csv, DesignRow, DESIGN_FRONT_HEADER};
pub(crate) use self::dir::kind;
pub use self::dir::{
    check_name, check_out_folder, with_out_lock, write_report, write_reports, OutputError, ReportFolder, LOCK_FILE,
    LOCK_WAIT, MAX_NAME_BYTES,
};
pub use self::figures::{
    AnalyticCheck, ClearanceFigures, DesignFigures, EngineMaxHeadSpeedFigures, EngineMinPitchFigures,
    EnginePitchVerdict, EngineRunFigures, FastestPassageFigures, GridPeak, MaxHeadSpeedFigures, MinPitchFigures,
    SCurveFigures, ScanRow, ShorteningFigures, StudyFigures, SweepFigures, TurnaroundDesignFigures, TurnaroundFigures,
};
pub use self::file::{file_target, output_file_target, write_file_atomic, write_output_file};
pub use self::files::{report_files, scene_files, FileOptions, FilesError};
pub use self::head_profile::HeadProfileSummary;
pub use self::loads::{loads_csv, loads_summary, loads_text, side_name};
pub use self::plot::{
    clearance_plot, design_front_plot, dragon_picture, error_plot, force_heatmap, force_picture, passage_plot,
    picture_handles, report_pictures, shortening_plot, speed_heatmap, speed_ratio_plot, study_pictures, sweep_plot,
    trajectory_plot, DragonPicture, ImageFormat, Mark, PassagePlot, PlotError, SCurveMarks, ShorteningPoint,
    SpeedRatios, StudyDragon, StudyPlot, SweepSeries, DEFAULT_PICTURE_SIZE, HIGHLIGHT_FILL, LEVELS,
};
pub use self::profile::{profile_csv, ProfileRow};
pub use self::scan::scan_csv;
pub use self::summary::{analytic_check_warning, human_summary, json_value, summary_json, table_contact_warning};
pub use self::table::{ContactReport, Report, ReportRow, SearchStop, TableContact};
pub use self::xlsx::{contact_workbook, trajectory_workbook};
// For `serve`'s drawings: the same path samples and frame choice as the animation page.
pub(crate) use self::animate::subsample;
pub(crate) use self::plot::path_around;
