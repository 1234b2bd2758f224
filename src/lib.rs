//! # benchdragon
//!
//! Simulates the *bench dragon*: a chain of boards pinned together at
//! handles, every handle carried along a path (an Archimedean spiral,
//! turnarounds, formations). Two models of the same motion check each other:
//! an analytic model (root finding on the path) and a rapier2d engine model.
//!
//! ```
//! use benchdragon::analytic::{AnalyticModel, HeadIntegrator, HeadMotion, HeadSpec};
//! use benchdragon::dragon::DragonSpec;
//! use benchdragon::path::Spiral;
//!
//! let path = Spiral::coil_in(0.55);
//! let dragon = DragonSpec::contest();
//! let q0 = path.q_of_theta(32.0 * std::f64::consts::PI);
//! let spec = HeadSpec {
//!     q0,
//!     speed: 1.0,
//!     integrator: HeadIntegrator::ClosedForm,
//!     t_min: 0.0,
//!     t_max: 300.0,
//! };
//! let head = HeadMotion::new(&path, spec);
//! let model = AnalyticModel::new(&path, &dragon, head);
//! let state = model.state(60.0).unwrap();
//! assert!((state.position[0].x - 5.799209).abs() < 1e-6);
//! ```

pub mod analytic;
pub mod cancel;
pub mod chain;
pub mod cli;
pub mod compare;
pub mod dragon;
pub mod engine;
pub mod motion;
pub mod numeric;
pub mod output;
pub mod path;
pub mod run;
pub mod scene;
pub mod serve;
pub mod studies;
pub mod sweep;
pub mod units;
