//! The crate's side of the `independent_*` tests: its contest model, built
//! once here. (The reference, `tests/reference/`, must not name the crate.)
//! Test files include it with
//! `#[path = "independent_crate/mod.rs"] mod independent_crate;`.

use benchdragon::analytic::{AnalyticModel, HeadIntegrator, HeadMotion, HeadSpec};
use benchdragon::dragon::DragonSpec;
use benchdragon::path::Spiral;

/// Calls `f` with the crate's model of the contest's dragon coiling in on a
/// spiral of `pitch` (m), the head at polar angle `theta0` at t = 0 moving
/// at 1 m/s (closed form), valid until `t_end` (s).
pub fn with_coil_in<R>(pitch: f64, theta0: f64, t_end: f64, f: impl FnOnce(&AnalyticModel<'_>) -> R) -> R {
    let path = Spiral::coil_in(pitch);
    let dragon = DragonSpec::contest();
    let head = HeadMotion::new(
        &path,
        HeadSpec {
            q0: path.q_of_theta(theta0),
            speed: 1.0,
            integrator: HeadIntegrator::ClosedForm,
            t_min: 0.0,
            t_max: t_end,
        },
    );
    f(&AnalyticModel::new(&path, &dragon, head))
}
