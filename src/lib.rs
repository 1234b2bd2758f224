//! # benchdragon
//!
//! Simulates the *bench dragon*: a chain of boards pinned together at
//! handles, every handle carried along a path (an Archimedean spiral,
//! turnarounds, formations). Two models of the same motion check each other:
//! an analytic model (root finding on the path) and a rapier2d engine model.
//!
//! ```
//! use benchdragon::run::run_analytic;
//! use benchdragon::scene::load_scene;
//!
//! // Question 1: the dragon coiling in, every second for 300 s.
//! let scene = load_scene(std::path::Path::new("scenes/q1_coil_in.ron")).unwrap();
//! let report = run_analytic(&scene).unwrap();
//! let head_at_60_s = report.states[60].position[0];
//! assert!((head_at_60_s.x - 5.799209).abs() < 1e-6);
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
