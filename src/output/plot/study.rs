//! What a study gives its pictures beyond the run's samples: plain data,
//! filled by the study's runner, drawn by [`study_pictures`].
//!
//! - question 3 (`MinPitch`): the clearance scan against pitch with its
//!   root, and the dragon at the critical contact;
//! - question 4 (`Turnaround`): the S-curve's arcs, centres and tangent
//!   points over the dragon, and the shortening study as a chart;
//! - question 5 (`MaxHeadSpeed`): every handle's speed over the passage at
//!   the answer's head speed, and the dragon at the peak instant;
//! - issue 16 (`FastestPassage`): the head speed profile over s with the
//!   limit curve and the binding handle.

use super::clearance::clearance_plot;
use super::dragon::{dragon_picture, DragonPicture, Mark};
use super::figure::{ImageFormat, PlotError, DEFAULT_PICTURE_SIZE};
use super::passage::{passage_plot, PassagePlot};
use super::ratio::{speed_ratio_plot, SpeedRatios};
use super::shortening::shortening_plot;
use crate::chain::ChainState;
use crate::dragon::DragonSpec;
use crate::path::Path;
use crate::units::Meter;
use std::sync::Arc;

/// The dragon at one instant of a study, on the path it then follows.
#[derive(Clone, Debug)]
pub struct StudyDragon {
    /// The path under the dragon (the study's, which need not be the scene's).
    pub path: Arc<dyn Path>,
    /// All handles at that instant.
    pub state: ChainState,
    /// Boards drawn red (0-based), if any.
    pub highlight: Option<(usize, usize)>,
    /// Title of the picture.
    pub title: String,
}

/// One candidate of the S-curve shortening study.
#[derive(Clone, Debug, PartialEq)]
pub struct ShorteningPoint {
    /// Radius ratio R₁ / R₂.
    pub ratio: f64,
    /// Distance of the S-curve's start from the centre (m).
    pub entry_radius: Meter,
    /// The S-curve's length (m).
    pub length: Meter,
    /// Whether the dragon can follow it without a collision.
    pub feasible: bool,
}

/// Geometry of a designed S-curve (m).
#[derive(Clone, Debug, PartialEq)]
pub struct SCurveMarks {
    /// Radius of the turnaround circle.
    pub circle_radius: Meter,
    /// Centres of arc 1 and arc 2.
    pub centres: [(f64, f64); 2],
    /// Radii of arc 1 and arc 2.
    pub radii: [Meter; 2],
    /// Entry point, the arcs' tangent point and the exit point.
    pub points: [(f64, f64); 3],
    /// Arc 1 and arc 2, sampled along the path.
    pub arcs: [Vec<(f64, f64)>; 2],
}

/// A study's picture data.
#[derive(Clone, Debug)]
pub enum StudyPlot {
    /// Question 3.
    MinPitch {
        /// (pitch (m), smallest gap (m)) of the scan.
        scan: Vec<(Meter, Meter)>,
        /// The root: the smallest collision-free pitch (m).
        min_pitch: Meter,
        /// The dragon at the critical contact.
        critical: StudyDragon,
    },
    /// Question 4.
    Turnaround {
        /// The S-curve's geometry.
        scurve: SCurveMarks,
        /// The dragon at the start of the S-curve (t = 0).
        dragon: StudyDragon,
        /// The shortening study's candidates, if it ran.
        shortening: Vec<ShorteningPoint>,
    },
    /// Question 5.
    MaxHeadSpeed {
        /// Every handle's speed over the passage and the binding peak.
        speeds: SpeedRatios,
        /// The dragon at the peak instant, the fastest board red.
        dragon: StudyDragon,
    },
    /// Issue 16's fastest passage.
    FastestPassage(PassagePlot),
    /// Issue 16's turnaround designer: the rows of `design_front.csv`.
    TurnaroundDesign {
        /// Grid, front, contest and optimum designs.
        rows: Vec<crate::output::DesignRow>,
    },
}

fn dragon_file(
    name: &str,
    dragon: &DragonSpec,
    d: &StudyDragon,
    marks: &[Mark],
    view: Option<((f64, f64), (f64, f64))>,
    format: ImageFormat,
) -> Result<(String, Vec<u8>), PlotError> {
    let picture = DragonPicture {
        path: Some(d.path.as_ref()),
        highlight: d.highlight,
        title: Some(d.title.as_str()),
        marks,
        view,
        ..DragonPicture::new(dragon, &d.state)
    };
    Ok((
        format!("{name}.{}", format.extension()),
        dragon_picture(&picture, format, DEFAULT_PICTURE_SIZE)?,
    ))
}

/// Question 4's marks: the turnaround circle, both arcs with their centres,
/// and the entry, tangent and exit points.
fn scurve_marks(scurve: &SCurveMarks) -> Vec<Mark> {
    let r = scurve.circle_radius;
    let mut marks = vec![Mark::Circle {
        centre: (0.0, 0.0),
        radius: r,
        label: format!("turnaround circle, r = {r} m"),
    }];
    for (i, ((c, radius), arc)) in scurve.centres.iter().zip(scurve.radii).zip(&scurve.arcs).enumerate() {
        marks.push(Mark::Curve {
            points: arc.clone(),
            label: format!("arc {}, R{} = {radius:.6} m", i + 1, i + 1),
        });
        marks.push(Mark::Point {
            at: *c,
            label: format!("C{}", i + 1),
        });
    }
    for (p, label) in scurve.points.iter().zip(["entry", "tangent point", "exit"]) {
        marks.push(Mark::Point {
            at: *p,
            label: label.to_string(),
        });
    }
    marks
}

/// The study's own pictures as (file name, bytes), in `format`:
/// `clearance` and `dragon_critical` (question 3); `scurve` and
/// `shortening` (question 4); `speed_ratios` and `dragon_peak` (question 5).
pub fn study_pictures(
    plot: &StudyPlot,
    dragon: &DragonSpec,
    format: ImageFormat,
) -> Result<Vec<(String, Vec<u8>)>, PlotError> {
    let ext = format.extension();
    let mut files = Vec::new();
    match plot {
        StudyPlot::MinPitch {
            scan,
            min_pitch,
            critical,
        } => {
            files.push((
                format!("clearance.{ext}"),
                clearance_plot(scan, *min_pitch, format, (1000, 700))?,
            ));
            files.push(dragon_file("dragon_critical", dragon, critical, &[], None, format)?);
        }
        StudyPlot::Turnaround {
            scurve,
            dragon: d,
            shortening,
        } => {
            let r = scurve.circle_radius;
            let marks = scurve_marks(scurve);
            let m = 1.15 * r;
            files.push(dragon_file(
                "scurve",
                dragon,
                d,
                &marks,
                Some(((-m, m), (-m, m))),
                format,
            )?);
            if !shortening.is_empty() {
                files.push((
                    format!("shortening.{ext}"),
                    shortening_plot(shortening, format, (1000, 700))?,
                ));
            }
        }
        StudyPlot::TurnaroundDesign { rows } => {
            files.push((
                format!("design_front.{ext}"),
                super::design_front::design_front_plot(rows, format, (1200, 800))?,
            ));
        }
        StudyPlot::MaxHeadSpeed { speeds, dragon: d } => {
            files.push((
                format!("speed_ratios.{ext}"),
                speed_ratio_plot(speeds, format, (1200, 800))?,
            ));
            // The turnaround where the peak happens, and the dragon around it.
            let m = 6.5;
            files.push(dragon_file(
                "dragon_peak",
                dragon,
                d,
                &[],
                Some(((-m, m), (-m, m))),
                format,
            )?);
        }
        StudyPlot::FastestPassage(data) => {
            files.push((format!("profile.{ext}"), passage_plot(data, format, (1200, 800))?));
        }
    }
    Ok(files)
}
