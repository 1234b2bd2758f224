//! RON scene files: what a user writes (`config`), where a field stands in
//! the file (`locate`), and the checked, runnable [`Scene`] (`validate`).

mod config;
mod locate;
mod validate;

pub use self::config::{
    DragonConfig, HeadConfig, HeadStart, Labels, OutputConfig, PathConfig, SceneConfig, StudyConfig, TimeConfig,
};
pub use self::locate::locate_field;
pub use self::validate::{load_scene, parse_scene, Scene, SceneError, Study};
