//! Writers: the tidy trajectory CSV, the contest workbooks, the JSON
//! summary and the human summary, each into bytes, and a directory writer
//! that makes a scene's output folder appear whole or not at all.

mod csv;
mod dir;
mod summary;
mod table;
mod xlsx;

pub use self::csv::trajectory_csv;
pub use self::dir::{report_files, write_report, OutputError};
pub use self::summary::{human_summary, summary_json};
pub use self::table::{ContactReport, Report, ReportRow};
pub use self::xlsx::{contact_workbook, trajectory_workbook};
