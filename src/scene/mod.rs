//! RON scene files: what a user writes (`config`), where a field stands in
//! the file (`locate`), and the checked, runnable [`Scene`] (`checked`), read by `load` and checked by
//! `validate`.

mod checked;
mod config;
mod head_profile;
mod limits;
mod load;
mod locate;
mod overrides;
mod source;
mod validate;

pub use self::checked::{Scene, SceneError, Study, TurnaroundPath};
pub use self::config::{
    DragonConfig, EngineConfig, EnginePreset, HeadConfig, HeadStart, PathConfig, SceneConfig, StudyConfig, TimeConfig,
};
pub use self::head_profile::{
    parse_profile_csv, read_profile_csv, ProfileConfig, ProfileCsvError, ProfileRows, MAX_PROFILE_BYTES,
};
pub use self::limits::{
    contact_intervals, engine_steps, EngineCost, MAX_CONTACT_WORK, MAX_ENGINE_BOARD_STEPS, MAX_ENGINE_STEPS,
    MAX_PATH_SCALE, MAX_RK4_STEPS, MAX_SCENE_BYTES, MAX_SCURVE_SIZE, MAX_SHORTENING_WORK, MAX_SWEEP_POINTS,
    MAX_XLSX_CELLS, MAX_XLSX_DECIMALS, MIN_ENTRY_RADIUS, XLSX_MAX_COLUMNS,
};
pub use self::load::{load_scene, parse_config, parse_scene};
pub use self::locate::locate_field;
pub use self::overrides::{apply_overrides, check_distinct_fields, parse_set, Override, MAX_SWEEP_VALUES};
pub use self::source::read_scene_file;
pub use self::validate::{check_scene, MAX_BOARDS, MAX_SIZE, MAX_TABLE_CELLS, MIN_SIZE};
/// The `outputs` section's types belong to the writers; re-exported here
/// for scene code that names them.
pub use crate::output::{Labels, OutputConfig};
