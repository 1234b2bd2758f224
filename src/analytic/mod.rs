//! The analytic model: the head moved along the path in time, the chain
//! placed behind it by root finding, speeds by projection, and exact
//! board-overlap tests with a time of first contact found by root finding.

mod broad_phase;
mod certify;
mod collision;
mod continuity;
mod frame;
mod model;
mod shift;

pub use self::collision::{first_contact, first_overlap, min_separation, Contact, ContactOptions, PairGap};
pub use self::continuity::{check_continuity, ContinuityOptions, Discontinuity};
// Head motion is shared with the engine model; re-exported here for convenience.
pub use self::model::{AnalyticModel, ModelError};
pub use crate::motion::{HeadError, HeadIntegrator, HeadMotion};
