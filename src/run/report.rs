//! A report begun from its scene, and the summary rows of a state.

use crate::chain::ChainState;
use crate::output::{Report, ReportRow, StudyFigures};
use crate::scene::Scene;

/// An empty report of `scene` by `model` (`analytic` or `engine`).
pub fn new_report(scene: &Scene, model: &'static str) -> Report {
    Report {
        scene: scene.stem.clone(),
        name: scene.name.clone(),
        study: scene.study.kind(),
        model,
        dragon: scene.dragon.clone(),
        states: Vec::new(),
        rows: Vec::new(),
        contact: None,
        table_contact: crate::output::TableContact::NotSearched,
        figures: StudyFigures::None,
        engine: None,
        analytic_check: None,
        extra_files: Vec::new(),
        study_plot: None,
        outputs: scene.outputs.clone(),
        loads: Vec::new(),
        head_profile: scene.head_profile.as_deref().map(crate::output::HeadProfileSummary::of),
    }
}

/// Summary rows of the scene's report handles at one state.
pub fn rows_at(scene: &Scene, st: &ChainState) -> Vec<ReportRow> {
    scene
        .study
        .report_handles()
        .iter()
        .map(|&h| ReportRow {
            t: st.t,
            handle: h,
            name: scene.dragon.handle_name_en(h),
            x: st.position[h].x,
            y: st.position[h].y,
            speed: st.speed[h],
        })
        .collect()
}
