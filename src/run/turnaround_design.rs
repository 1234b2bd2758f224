//! The turnaround designer run for a scene: the study's answer as typed
//! figures, `design_front.csv` and the `design_front` picture's rows.

use super::errors::study_error;
use crate::output::{DesignFigures, DesignRow, Report, StudyFigures, StudyPlot, TurnaroundDesignFigures};
use crate::scene::{Scene, SceneError};
use crate::studies::{turnaround_design, DesignPoint, TurnaroundDesignOptions};

/// What `summary.json` calls the passage time the designer minimised: the
/// `FastestPassage` study's.
const OBJECTIVE: &str = "min_passage_time";

/// A design as the writers show it.
fn design_figures(p: &DesignPoint) -> DesignFigures {
    DesignFigures {
        entry_radius: p.entry_radius,
        ratio: p.ratio,
        radii: p.radii,
        length: p.length,
        passage: [p.passage.0, p.passage.1],
        passage_time: p.passage_time.map(|t| t.time),
        constant_speed_time: p.passage_time.map(|t| t.constant_speed_time),
        min_gap: p.min_gap.map(|g| g.0),
        min_gap_boards: p.min_gap.map(|g| g.2),
        verdict: p.verdict.word(),
    }
}

/// Issue 16: the designer's optimum, its binding constraint, the contest's
/// design beside it, `design_front.csv` and the front's picture.
pub(super) fn turnaround_design_study(
    scene: &Scene,
    options: &TurnaroundDesignOptions,
    report: &mut Report,
) -> Result<(), SceneError> {
    let d = turnaround_design(&scene.dragon, options).map_err(|e| study_error(scene, e))?;
    let mut rows: Vec<DesignRow> = Vec::with_capacity(d.grid.len() + d.front.len() + 2);
    let tagged = |kind: &'static str, points: &[DesignPoint]| {
        points
            .iter()
            .map(|p| DesignRow {
                kind,
                design: design_figures(p),
            })
            .collect::<Vec<_>>()
    };
    rows.extend(tagged("grid", &d.grid));
    rows.extend(tagged("front", &d.front));
    rows.extend(tagged("contest", std::slice::from_ref(&d.contest)));
    rows.extend(tagged("optimum", std::slice::from_ref(&d.optimum)));
    report.extra_files.push((
        "design_front.csv".into(),
        crate::output::design_front_csv(&rows).into_bytes(),
    ));
    report.figures = StudyFigures::TurnaroundDesign(TurnaroundDesignFigures {
        optimum: design_figures(&d.optimum),
        binding: d.binding.describe(),
        contest: design_figures(&d.contest),
        objective: OBJECTIVE,
        evaluations: d.evaluations,
        iterations: d.iterations,
        front_points: d.front.len(),
    });
    report.study_plot = Some(StudyPlot::TurnaroundDesign { rows });
    Ok(())
}
