//! Pictures of a run, as SVG or PNG bytes, one figure per file: what every
//! figure shares (`figure`: format, errors, font, the one place a figure
//! meets a plotters backend), the dragon at one instant (`dragon`), lines
//! and error curves (`lines`), the speed heat map (`heatmap`), the sweep
//! panels (`sweep`), the studies' own figures (`clearance`, `shortening`,
//! `ratio`, `passage`, gathered by `study`) and the standard set a run writes
//! (`report`).

mod clearance;
mod clip;
mod design_front;
mod dragon;
mod figure;
mod forces;
mod heatmap;
mod lines;
mod passage;
mod ratio;
mod report;
mod shortening;
mod study;
mod sweep;

pub use self::clearance::clearance_plot;
pub use self::design_front::design_front_plot;
pub(crate) use self::dragon::path_around;
pub use self::dragon::{dragon_picture, DragonPicture, Mark, HIGHLIGHT_FILL};
#[cfg(test)]
pub(crate) use self::figure::test_support;
pub use self::figure::{ImageFormat, PlotError, DEFAULT_PICTURE_SIZE};
pub use self::forces::force_picture;
pub use self::heatmap::{force_heatmap, speed_heatmap, LEVELS};
pub use self::lines::{error_plot, trajectory_plot};
pub use self::passage::{passage_plot, PassagePlot};
pub use self::ratio::{speed_ratio_plot, SpeedRatios};
pub use self::report::{picture_handles, report_pictures};
pub use self::shortening::shortening_plot;
pub use self::study::{study_pictures, SCurveMarks, ShorteningPoint, StudyDragon, StudyPlot};
pub use self::sweep::{sweep_plot, SweepSeries};
