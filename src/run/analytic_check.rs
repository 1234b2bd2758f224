//! An engine run checks itself against the analytic model: at the engine's
//! own sample times the analytic model (milliseconds of work) gives the
//! positions and speeds the engine should have, and the largest deviations
//! go into `summary.json` as `analytic_check`, with where they occurred,
//! as `compare` reports them (the same [`trajectory_errors`]). `run` warns
//! on stderr when one passes its threshold
//! ([`analytic_check_warning`](crate::output::analytic_check_warning)), so
//! that a user who runs the engine alone is told when its table is off.

use super::compare::trajectory_errors;
use crate::chain::ChainState;
use crate::output::AnalyticCheck;
use crate::scene::Scene;

/// Position error (m) above which an engine run warns: twice the largest
/// `compare` measures at the shipped settings on the shipped scenes the
/// engine follows, 9.71e-3 m (question 4 sampled every 0.1 s, the tail at
/// t = 12.9 s; 2.97e-3 m on its 1 s samples, 9.67e-3 m on `loads_q4`'s
/// 0.1 s at 480 Hz). Wrong tables measure 3.5e-2 m and more: 4.89e-2 m at
/// `engine.step_hz: 4` on question 1, 4.88e-2 m with the head braking from
/// 1 to 0.1 m/s within 0.05 s, 3.52e-2 m on `fastest_passage_run` (which
/// warns: the engine is off the analytic model there, README, "The
/// fastest passage"). All figures: README, "The engine model and the
/// comparison".
pub const ANALYTIC_CHECK_POSITION: f64 = 2e-2;

/// Speed error (m/s) above which an engine run warns: about twice the
/// largest `compare` measures on the shipped scenes the engine follows,
/// 0.137 m/s (question 4, the tail at t = 13 s). Wrong tables measure
/// 0.57 m/s (`fastest_passage_run`, the tail at t = 56.6 s, 29 % fast)
/// and 0.62 m/s (the braking head); a table at `engine.step_hz: 4` is off
/// by only 1.9e-2 m/s, and warns on its position.
pub const ANALYTIC_CHECK_SPEED: f64 = 0.3;

/// The check of `engine`'s states against `analytic`'s at the instants both
/// hold, or, when the analytic model could not run the samples (`Err`
/// with the reason), figures of `null` and the reason.
pub(super) fn analytic_check(
    scene: &Scene,
    analytic: Result<&[ChainState], &String>,
    engine: &[ChainState],
) -> AnalyticCheck {
    let unchecked = AnalyticCheck {
        position_threshold: ANALYTIC_CHECK_POSITION,
        speed_threshold: ANALYTIC_CHECK_SPEED,
        ..AnalyticCheck::default()
    };
    let analytic = match analytic {
        Ok(a) => a,
        Err(reason) => {
            return AnalyticCheck {
                reason: Some(reason.clone()),
                ..unchecked
            }
        }
    };
    let errors = trajectory_errors(scene.path.as_ref(), analytic, engine, false);
    let c = &errors.comparison;
    if c.per_time.is_empty() {
        return AnalyticCheck {
            reason: Some("no instant of the engine's samples is one of the analytic model's".into()),
            ..unchecked
        };
    }
    AnalyticCheck {
        samples: c.per_time.len(),
        max_position_error: Some(c.max_position_error),
        rms_position_error: Some(c.rms_position_error),
        max_speed_error: Some(c.max_speed_error),
        max_position_error_at: errors.max_position_error_at,
        max_speed_error_at: errors.max_speed_error_at,
        ..unchecked
    }
}
