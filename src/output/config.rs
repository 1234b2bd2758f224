//! What a run writes, as a scene's `outputs` section gives it: which files,
//! the workbook's labels and decimals, the pictures' format.

use super::ImageFormat;
use serde::{Deserialize, Serialize};

/// Language of the contest tables' labels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub enum Labels {
    /// "head x (m)", "body 1 x (m)", … (default).
    #[default]
    #[serde(alias = "en")]
    En,
    /// The contest's own: "龙头x (m)", "第1节龙身x (m)", …
    #[serde(alias = "zh")]
    Zh,
}

/// What to write.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputConfig {
    /// Write `trajectory.csv` (default: `true`).
    #[serde(default = "default_true")]
    pub trajectory_csv: bool,
    /// File stem of the contest workbook, e.g. `"result1"` (default: none).
    #[serde(default)]
    pub xlsx: Option<String>,
    /// Label language of the workbook (default: `En`; `--labels` overrides).
    #[serde(default)]
    pub labels: Labels,
    /// Decimals of the numbers stored in the workbook (default: `Some(6)`,
    /// the contest template's, a micrometre; `None` stores full double
    /// precision, as `trajectory.csv` has it to 12 decimals). Values are
    /// rounded to this many decimals and shown with six.
    #[serde(default = "default_xlsx_decimals")]
    pub xlsx_decimals: Option<u8>,
    /// Draw pictures in this format, `Svg` or `Png`: the dragon at the start
    /// and at the end or first contact, trajectories and speeds (default: none).
    #[serde(default)]
    pub pictures: Option<ImageFormat>,
    /// Write `animation.html`, a self-contained page that plays the run
    /// (default: `false`).
    #[serde(default)]
    pub animation: bool,
    /// Compute the force every carrier applies to the dragon and write
    /// `loads.csv`, its peaks in the summary and, with `pictures`, a force
    /// heat map (default: `false`). The engine needs `engine.substeps: 1`.
    #[serde(default)]
    pub loads: bool,
}

fn default_true() -> bool {
    true
}

fn default_xlsx_decimals() -> Option<u8> {
    Some(6)
}

impl Default for OutputConfig {
    fn default() -> Self {
        Self {
            trajectory_csv: true,
            xlsx: None,
            labels: Labels::En,
            xlsx_decimals: default_xlsx_decimals(),
            pictures: None,
            animation: false,
            loads: false,
        }
    }
}
