//! The standard pictures of a run: what `run` writes next to its tables
//! when asked for pictures, named so they sort together.

use super::dragon::{dragon_picture, DragonPicture};
use super::figure::{ImageFormat, PlotError, DEFAULT_PICTURE_SIZE};
use super::heatmap::speed_heatmap;
use super::lines::trajectory_plot;
use super::study::study_pictures;
use crate::chain::ChainState;
use crate::output::Report;
use crate::path::Path;

/// Size (px) of the speed heat map: wider than tall, time runs across.
const HEATMAP_SIZE: (u32, u32) = (1200, 800);

/// The handles whose trajectories a report's pictures show: those of its
/// summary rows in order of first appearance, else the head and the tail's
/// rear handle.
pub fn picture_handles(report: &Report) -> Vec<usize> {
    let mut handles: Vec<usize> = Vec::new();
    for r in &report.rows {
        if !handles.contains(&r.handle) {
            handles.push(r.handle);
        }
    }
    if handles.is_empty() {
        handles.push(0);
        let last = report.dragon.handle_count().saturating_sub(1);
        if last > 0 {
            handles.push(last);
        }
    }
    handles
}

/// The pictures of a report as (file name, bytes), in `format`:
///
/// - `dragon_start.<ext>`: the dragon at the first sample;
/// - `dragon_contact.<ext>`: at the first contact, the touching pair red
///   (contact studies that found one), else `dragon_end.<ext>` at the last
///   sample;
/// - `trajectories.<ext>`: the handles of [`picture_handles`];
/// - `speeds.<ext>`: every handle's speed against time;
/// - with loads, `forces.<ext>` (every carrier's force against time) and
///   `forces_peak.<ext>` (the dragon at the largest force, with arrows).
///
/// then the study's own pictures ([`study_pictures`]) for studies that have
/// them. `path` is drawn behind the dragon when given.
pub fn report_pictures(
    report: &Report,
    path: Option<&dyn Path>,
    format: ImageFormat,
) -> Result<Vec<(String, Vec<u8>)>, PlotError> {
    let mut files = match (report.states.first(), report.states.last()) {
        (Some(first), Some(last)) => sample_pictures(report, first, last, path, format)?,
        _ if report.study_plot.is_some() => Vec::new(),
        _ => return Err(PlotError::Empty("a report without samples")),
    };
    if let Some(plot) = &report.study_plot {
        files.extend(study_pictures(plot, &report.dragon, format)?);
    }
    Ok(files)
}

/// The pictures of a report's samples, from its `first` to its `last`.
fn sample_pictures(
    report: &Report,
    first: &ChainState,
    last: &ChainState,
    path: Option<&dyn Path>,
    format: ImageFormat,
) -> Result<Vec<(String, Vec<u8>)>, PlotError> {
    let ext = format.extension();
    let title = report.name.as_str();
    let mut files = Vec::with_capacity(4);
    let start = DragonPicture {
        path,
        title: Some(title),
        ..DragonPicture::new(&report.dragon, first)
    };
    files.push((
        format!("dragon_start.{ext}"),
        dragon_picture(&start, format, DEFAULT_PICTURE_SIZE)?,
    ));
    let end = match &report.contact {
        Some(c) => (
            "dragon_contact",
            DragonPicture {
                path,
                title: Some(title),
                // The report numbers boards from 1.
                highlight: Some(c.boards),
                ..DragonPicture::new(&report.dragon, &c.state)
            },
        ),
        None => (
            "dragon_end",
            DragonPicture {
                path,
                title: Some(title),
                ..DragonPicture::new(&report.dragon, last)
            },
        ),
    };
    files.push((
        format!("{}.{ext}", end.0),
        dragon_picture(&end.1, format, DEFAULT_PICTURE_SIZE)?,
    ));
    let handles = picture_handles(report);
    files.push((
        format!("trajectories.{ext}"),
        trajectory_plot(report, &handles, format, DEFAULT_PICTURE_SIZE)?,
    ));
    files.push((format!("speeds.{ext}"), speed_heatmap(report, format, HEATMAP_SIZE)?));
    if !report.loads.is_empty() {
        files.push((
            format!("forces.{ext}"),
            super::force_heatmap(report, format, HEATMAP_SIZE)?,
        ));
        files.push((
            format!("forces_peak.{ext}"),
            super::force_picture(report, path, format, DEFAULT_PICTURE_SIZE)?,
        ));
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::super::figure::test_support::{png_size, polygons, straight_report};
    use super::*;
    use crate::output::ContactReport;

    #[test]
    fn a_trajectory_report_gets_four_pictures() {
        let report = straight_report(6, 10);
        let files = report_pictures(&report, None, ImageFormat::Png).unwrap();
        let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            ["dragon_start.png", "dragon_end.png", "trajectories.png", "speeds.png"]
        );
        assert_eq!(png_size(&files[3].1), Some(HEATMAP_SIZE));
        assert_eq!(picture_handles(&report), vec![0, 6]);
    }

    #[test]
    fn a_contact_report_shows_the_pair_in_red() {
        let mut report = straight_report(12, 3);
        let state = report.states[2].clone();
        report.contact = Some(ContactReport {
            time: state.t,
            boards: (0, 8),
            state,
        });
        let files = report_pictures(&report, None, ImageFormat::Svg).unwrap();
        assert_eq!(files[1].0, "dragon_contact.svg");
        let svg = String::from_utf8(files[1].1.clone()).unwrap();
        let red = polygons(&svg).iter().filter(|p| p.contains("fill=\"#FF0000\"")).count();
        assert_eq!(red, 2);
    }
}
