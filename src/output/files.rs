//! Every file of one scene's run, decided here and made at once: the data
//! files of [`report_files`] (the table, the workbook, the study's files,
//! the summary), the pictures and the animation page, on all cores.
//!
//! **The order of the jobs.** Each file (and each sheet of a trajectory
//! workbook) is one job; the jobs start in a fixed order, the longest chain
//! first, and a free core takes the next one:
//!
//! 1. the workbook's sheets: question 1's positions sheet and what follows
//!    it (the save, which writes both sheets' XML on two threads and then
//!    deflates them one after the other) are the longest chain of all;
//!    filling the speeds sheet beside the positions sheet takes it off that
//!    chain; whichever sheet is filled last saves the workbook;
//! 2. the pictures, then the animation page: long jobs that run on one core
//!    each;
//! 3. the table, last, because it is made in parallel runs and so fills
//!    whatever cores are left.
//!
//! **Making way for the save.** rust_xlsxwriter's save assembles each
//! sheet's XML on a thread of its own, outside this pool, and deflates only
//! when both are done. Under a real-time scheduler (`chrt -f`, how the
//! benches are timed on the shared machine) a thread keeps its core until
//! it blocks, so a pool thread that went from one job straight to the next
//! kept the speeds sheet's XML thread off the cores until the jobs ran out,
//! and the save waited for it. So while the workbook is being saved, a job
//! that finishes sleeps for [`MAKE_WAY`] before it takes the next one, which
//! hands its core to the waiting thread: question 1's `end_to_end` bench
//! 68.2–71.0 ms instead of 76.1–79.1 ms without the pause (three runs of
//! each in turns, real-time priority, load 3–5.5), the whole `run` 78–79 ms
//! instead of 85 ms (medians of 30). Under the ordinary scheduler the
//! threads share the cores anyway (the whole `run` 89.6 against 90.6 ms,
//! load 4) and the pause costs at most 0.2 ms per job, off the workbook's
//! chain.
//!
//! The bytes do not depend on the order or on the number of threads: every
//! job makes the same bytes wherever it runs, and the list is put together
//! in a fixed order at the end.

use super::xlsx::{sheets_workbook, trajectory_sheet, TrajectorySheet};
use super::{
    contact_workbook, report_animation, report_pictures, summary_json, trajectory_csv, AnimateError, ImageFormat,
    Labels, OutputConfig, OutputError, PlotError, Report,
};
use crate::path::Path;
use rust_xlsxwriter::{Workbook, Worksheet, XlsxError};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::Duration;

/// How long a job that finishes while the workbook is being saved blocks
/// before it takes the next one (see the module doc): long enough for the
/// scheduler to move a waiting thread onto the core, short beside any job.
const MAKE_WAY: Duration = Duration::from_micros(200);

/// Blocks for [`MAKE_WAY`] if the workbook is being saved.
fn make_way(saving: &AtomicBool) {
    if saving.load(Ordering::Relaxed) {
        std::thread::sleep(MAKE_WAY);
    }
}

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
/// of [`report_files`], then the pictures, then
/// `animation.html`. Pictures are drawn for a report with samples or study
/// pictures, the page only for one with samples; `path` is drawn behind the
/// dragon when given.
pub fn scene_files(
    report: &Report,
    path: Option<&dyn Path>,
    options: FileOptions,
) -> Result<Vec<(String, Vec<u8>)>, FilesError> {
    let made = make(report, path, options);
    let mut files = data_list(report, made.csv, made.workbook)?;
    if let Some(pictures) = made.pictures {
        files.extend(pictures?);
    }
    if let Some(html) = made.animation {
        files.push(("animation.html".to_string(), html?.into_bytes()));
    }
    Ok(files)
}

/// The files of a report as (name, bytes): `trajectory.csv`, the workbook,
/// the study's own files and `summary.json`, made as the jobs of the
/// module doc (the workbook's two sheets and the table side by side).
pub fn report_files(report: &Report, labels: Labels) -> Result<Vec<(String, Vec<u8>)>, OutputError> {
    let options = FileOptions {
        labels,
        pictures: None,
        animation: false,
    };
    let made = make(report, None, options);
    data_list(report, made.csv, made.workbook)
}

/// Files as (name, bytes).
type Named = Vec<(String, Vec<u8>)>;

/// What the jobs made; `None` for a file not asked for.
struct Made {
    csv: Option<Vec<u8>>,
    workbook: Option<Result<Vec<u8>, XlsxError>>,
    pictures: Option<Result<Named, PlotError>>,
    animation: Option<Result<String, AnimateError>>,
}

/// A job's result, set once by whichever thread ran it.
type Slot<T> = Mutex<Option<T>>;

fn put<T>(slot: &Slot<T>, value: T) {
    *slot.lock().unwrap_or_else(PoisonError::into_inner) = Some(value);
}

fn take<T>(slot: Slot<T>) -> Option<T> {
    slot.into_inner().unwrap_or_else(PoisonError::into_inner)
}

/// Runs the jobs of `report`'s files in the order of the module doc.
fn make(report: &Report, path: Option<&dyn Path>, options: FileOptions) -> Made {
    let csv = Slot::default();
    let workbook = Slot::default();
    let pictures = Slot::default();
    let animation = Slot::default();
    // The saved trajectory workbook, still holding its cells.
    let spent: Slot<Workbook> = Slot::default();
    // The trajectory workbook's two filled sheets, until both are there.
    let sheets: Mutex<[Option<Result<Worksheet, XlsxError>>; 2]> = Mutex::new([None, None]);
    let drawable = !report.states.is_empty() || report.study_plot.is_some();
    // Set while the trajectory workbook is saved.
    let saving = AtomicBool::new(false);
    let saving = &saving;
    rayon::scope_fifo(|s| {
        if report.outputs.xlsx.is_some() {
            match &report.contact {
                Some(c) => s.spawn_fifo(|_| {
                    let bytes =
                        contact_workbook(&report.dragon, &c.state, options.labels, report.outputs.xlsx_decimals);
                    put(&workbook, bytes);
                }),
                None => {
                    for (i, which) in [TrajectorySheet::Positions, TrajectorySheet::Speeds]
                        .into_iter()
                        .enumerate()
                    {
                        let (sheets, workbook, spent) = (&sheets, &workbook, &spent);
                        s.spawn_fifo(move |_| {
                            let sheet = trajectory_sheet(report, options.labels, which);
                            let both = {
                                let mut slots = sheets.lock().unwrap_or_else(PoisonError::into_inner);
                                slots[i] = Some(sheet);
                                match &mut *slots {
                                    [Some(_), Some(_)] => Some([slots[0].take(), slots[1].take()]),
                                    _ => None,
                                }
                            };
                            // The sheet filled last saves the workbook.
                            if let Some([Some(positions), Some(speeds)]) = both {
                                saving.store(true, Ordering::Relaxed);
                                let saved = positions.and_then(|p| sheets_workbook(report, p, speeds?));
                                saving.store(false, Ordering::Relaxed);
                                match saved {
                                    Ok((bytes, cells)) => {
                                        put(workbook, Ok(bytes));
                                        put(spent, cells);
                                    }
                                    Err(e) => put(workbook, Err(e)),
                                }
                            }
                        });
                    }
                }
            }
        }
        if let Some(format) = options.pictures.filter(|_| drawable) {
            let pictures = &pictures;
            s.spawn_fifo(move |_| {
                put(pictures, report_pictures(report, path, format));
                make_way(saving);
            });
        }
        if options.animation && !report.states.is_empty() {
            s.spawn_fifo(|_| {
                put(&animation, report_animation(report, path));
                make_way(saving);
            });
        }
        if report.outputs.trajectory_csv {
            s.spawn_fifo(|_| put(&csv, trajectory_csv(report)));
        }
    });
    if let Some(cells) = take(spent) {
        free_aside(cells);
    }
    Made {
        csv: take(csv),
        workbook: take(workbook),
        pictures: take(pictures),
        animation: take(animation),
    }
}

/// Frees `garbage` on a thread of its own, so that nothing waits for it:
/// the saved workbook's 200,000 cells take about 3 ms to free, which
/// would otherwise come between the last job and writing the folder. If
/// no thread can be started, `garbage` is freed here.
fn free_aside<T: Send + 'static>(garbage: T) {
    // A failed spawn drops the closure, and with it `garbage`, at once.
    let _ = std::thread::Builder::new()
        .name("benchdragon-free".into())
        .spawn(move || drop(garbage));
}

/// The data files in their fixed order: `trajectory.csv`, the workbook, the
/// study's own files, `summary.json`.
fn data_list(
    report: &Report,
    csv: Option<Vec<u8>>,
    workbook: Option<Result<Vec<u8>, XlsxError>>,
) -> Result<Vec<(String, Vec<u8>)>, OutputError> {
    let mut files = Vec::with_capacity(4 + report.extra_files.len());
    if let Some(csv) = csv {
        files.push(("trajectory.csv".to_string(), csv));
    }
    if let (Some(stem), Some(bytes)) = (&report.outputs.xlsx, workbook) {
        files.push((format!("{stem}.xlsx"), bytes?));
    }
    files.extend(report.extra_files.iter().cloned());
    if report.outputs.loads {
        files.push(("loads.csv".to_string(), super::loads_csv(report)));
    }
    files.push((
        "summary.json".to_string(),
        super::summary::json_file(&summary_json(report)),
    ));
    Ok(files)
}
