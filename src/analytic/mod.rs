//! The analytic model: the head moved along the path in time, the chain
//! placed behind it by root finding, speeds by projection, and exact
//! board-overlap tests with a time of first contact found by root finding.

mod broad_phase;
mod certify;
mod collision;
mod continuity;
mod frame;
mod load_window;
mod loads;
mod model;
mod separation;
mod separation_over;
mod shift;

pub use self::collision::{first_contact, Contact, ContactOptions};
pub use self::continuity::{check_continuity, ContinuityOptions, Discontinuity};
pub use self::load_window::load_window_series;
pub use self::loads::{carrier_loads, load_series, loads_at, newton_euler};
pub use self::separation::{first_overlap, min_separation, min_separation_of, PairGap};
pub use self::separation_over::min_separation_over;
// Head motion is shared with the engine model; re-exported here for convenience.
pub use self::model::{AnalyticModel, ModelError};
pub use crate::motion::{HeadError, HeadIntegrator, HeadMotion, HeadSpec};
