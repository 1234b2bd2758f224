//! Runs a checked [`Scene`] and gathers a [`Report`] for the writers: the
//! analytic model (`analytic.rs`), the engine model (`engine.rs`), the
//! checks every run makes (`checks.rs`), and failures told in the scene's
//! terms, against the field that caused them (`errors.rs`).
//!
//! [`Report`]: crate::output::Report

use crate::analytic::{HeadMotion, HeadSpec};
use crate::output::SCurveFigures;
use crate::scene::Scene;

mod analytic;
mod analytic_check;
mod checks;
mod compare;
mod engine;
mod errors;
mod loads;
mod passage;
mod pictures;
mod report;
mod turnaround_design;

pub use self::analytic::{run_analytic, run_analytic_cancellable, run_analytic_unsearched};
pub use self::analytic_check::{ANALYTIC_CHECK_POSITION, ANALYTIC_CHECK_SPEED};
pub use self::checks::{check_chain, check_continuous, check_start_clear, CHORD_TOLERANCE};
pub use self::compare::{compare_runs, compare_scene, SceneComparison};
pub use self::engine::{check_engine_cost, run_engine, run_engine_with_progress, EngineFigures};
pub use self::errors::{continuity_error, engine_error, model_error, study_error};
pub use self::report::{new_report, rows_at};

/// The scene's head motion over its time span (both models use it).
pub fn head_motion(scene: &Scene) -> HeadMotion {
    HeadMotion::with_profile(
        scene.path.as_ref(),
        HeadSpec {
            q0: scene.head_q0,
            speed: scene.head_speed,
            integrator: scene.integrator,
            t_min: scene.times[0],
            t_max: scene.t_end,
        },
        scene.head_profile.clone(),
    )
}

/// The state of every handle of `scene` at time `t` (s), by the analytic
/// model, after the checks `run` makes on the way there: the scene's
/// samples up to `t`, and `t` itself, must be free of jumps and backward
/// motion ([`check_continuous`]), and the start clear of itself where the
/// study asks it ([`check_start_clear`]). So no picture shows a motion
/// that `run` refuses.
pub fn state_at(scene: &Scene, t: crate::units::Second) -> Result<crate::chain::ChainState, crate::scene::SceneError> {
    let model = crate::analytic::AnalyticModel::new(scene.path.as_ref(), &scene.dragon, head_motion(scene));
    let mut times: Vec<f64> = scene.times.iter().copied().filter(|&s| s < t).collect();
    times.push(t);
    let mut states = model.trajectory(&times).map_err(|e| model_error(scene, e))?;
    if let Some(start) = states.first() {
        check_start_clear(scene, &model, start)?;
    }
    check_continuous(scene, &model, &states)?;
    states
        .pop()
        .ok_or_else(|| scene.error("time", "the scene has no samples"))
}

/// The S-curve's figures (length, radii, centres, tangent points), for a
/// scene on a turnaround.
fn scurve_figures(scene: &Scene) -> Option<SCurveFigures> {
    let sc = scene.scurve.as_ref()?;
    let pt = |p: nalgebra::Point2<f64>| [p.x, p.y];
    let [c1, c2] = sc.centres();
    Some(SCurveFigures {
        turnaround_length: sc.length(),
        arc_radii: sc.radii(),
        arc_lengths: sc.arc_lengths(),
        arc_centres: [pt(c1), pt(c2)],
        entry_point: pt(sc.entry),
        arcs_tangent_point: pt(sc.tangent_point),
        exit_point: pt(sc.exit),
    })
}
