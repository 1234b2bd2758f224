//! The engine model: every board a rapier2d rigid body, neighbours pinned by
//! revolute joints at the handles, the head's front handle driven by a
//! kinematic body, and every trailing handle held on the path by a pin-slot
//! joint that rapier solves together with the rest.
//!
//! This module is the only place in the crate that names rapier2d or glam
//! types; `convert.rs` holds the one boundary between them and nalgebra.

mod adaptive;
mod chunks;
mod contacts;
mod convert;
mod drive;
mod error;
mod health;
mod loads;
mod min_pitch_check;
mod model;
mod projection;
mod settings;
mod speed_ratio;
mod world;

pub use self::adaptive::SweepStats;
pub use self::contacts::EngineContact;
pub use self::error::EngineError;
pub use self::loads::ringing_period;
pub use self::min_pitch_check::{check_pitch, check_pitch_cancellable, PitchCheck};
pub use self::model::EngineModel;
pub use self::settings::EngineSettings;
pub use self::speed_ratio::SpeedRatioPeak;
