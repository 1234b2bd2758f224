//! The scene's head speed profile (`head.profile`): points written in the
//! scene, or a CSV file beside it, read here with its limits checked first.
//!
//! A CSV profile has a header row; the abscissa is the column `s` (arc
//! length, m) or `t` (time, s) as `over` says, the speed the column
//! `head_speed` (m/s); other columns (the `binding_handle` of a
//! `FastestPassage` study's `profile.csv`) are ignored. At most
//! [`MAX_PROFILE_BYTES`] are read and at most [`MAX_PROFILE_POINTS`] rows
//! kept, both checked while reading, before any point is used.

use crate::motion::{Interpolation, ProfileAxis, MAX_PROFILE_POINTS};
use serde::{Deserialize, Serialize};
use std::io::Read as _;
use std::path::Path;

/// Largest profile CSV file (bytes): 100,000 rows of four numbers with
/// full precision are about 8 MB.
pub const MAX_PROFILE_BYTES: u64 = 16 * 1024 * 1024;

/// The head's speed as a profile, as a scene writes it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum ProfileConfig {
    /// Points (x, v): x the arc length (m) or the time (s) as `over`
    /// says, v the speed (m/s).
    Points {
        /// What x is.
        over: ProfileAxis,
        /// The points, x strictly increasing, v > 0.
        points: Vec<(f64, f64)>,
        /// How the points are joined (default: `Linear`).
        #[serde(default)]
        interpolation: Interpolation,
    },
    /// Points read from a CSV file (path relative to the scene file).
    Csv {
        /// The file.
        file: String,
        /// What its abscissa is: column `s` or `t`.
        over: ProfileAxis,
        /// How the points are joined (default: `Linear`).
        #[serde(default)]
        interpolation: Interpolation,
    },
}

/// Why a profile CSV file cannot be used. `line` is 1-based in the CSV.
#[derive(Debug, thiserror::Error)]
pub enum ProfileCsvError {
    /// The file cannot be opened or read, or is too large.
    #[error("cannot read the speed profile: {0}")]
    Io(std::io::Error),
    /// A malformed row or header, a missing column, or a cell that is not a number.
    #[error("{message}")]
    At {
        /// 1-based line in the CSV file.
        line: u64,
        /// What is wrong.
        message: String,
    },
}

/// The rows of a profile CSV file.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ProfileRows {
    /// The points (x, v).
    pub points: Vec<(f64, f64)>,
    /// The 1-based line of each point in the file.
    pub lines: Vec<u64>,
}

/// The points of a profile CSV file, with the line of each.
pub fn read_profile_csv(file: &Path, axis: ProfileAxis) -> Result<ProfileRows, ProfileCsvError> {
    let f = super::source::open_for_reading(file).map_err(ProfileCsvError::Io)?;
    if f.metadata().is_ok_and(|m| !m.is_file()) {
        return Err(ProfileCsvError::Io(std::io::Error::other("it is not a regular file")));
    }
    let mut bytes = Vec::new();
    f.take(MAX_PROFILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(ProfileCsvError::Io)?;
    if bytes.len() as u64 > MAX_PROFILE_BYTES {
        return Err(ProfileCsvError::Io(std::io::Error::other(format!(
            "it is larger than {} MiB (MAX_PROFILE_BYTES), too large for a speed profile",
            MAX_PROFILE_BYTES / (1024 * 1024)
        ))));
    }
    parse_profile_csv(&bytes, axis)
}

/// [`read_profile_csv`] on the file's bytes.
pub fn parse_profile_csv(bytes: &[u8], axis: ProfileAxis) -> Result<ProfileRows, ProfileCsvError> {
    let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(bytes);
    let at = |line: u64, message: String| ProfileCsvError::At { line, message };
    let headers = reader
        .headers()
        .map_err(|e| at(csv_line(&e).unwrap_or(1), format!("the header row cannot be read: {e}")))?
        .clone();
    let column = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            at(
                1,
                format!(
                    "no column `{name}` in the header row (found: {}); a profile over {axis:?} needs the columns \
                     `{}` and `head_speed`",
                    headers.iter().map(|h| format!("`{h}`")).collect::<Vec<_>>().join(", "),
                    axis.column()
                ),
            )
        })
    };
    let (ix, iv) = (column(axis.column())?, column("head_speed")?);
    let (mut points, mut lines) = (Vec::new(), Vec::new());
    for record in reader.records() {
        let record = record.map_err(|e| {
            let line = csv_line(&e).unwrap_or(0);
            at(line, format!("malformed row: {e}"))
        })?;
        let line = record.position().map_or(0, |p| p.line());
        if points.len() == MAX_PROFILE_POINTS {
            return Err(at(
                line,
                format!("more than {MAX_PROFILE_POINTS} rows (MAX_PROFILE_POINTS), too many for a speed profile"),
            ));
        }
        let cell = |i: usize, name: &str| -> Result<f64, ProfileCsvError> {
            let text = record.get(i).unwrap_or("");
            text.parse::<f64>()
                .map_err(|_| at(line, format!("column `{name}`: `{text}` is not a number")))
        };
        points.push((cell(ix, axis.column())?, cell(iv, "head_speed")?));
        lines.push(line);
    }
    Ok(ProfileRows { points, lines })
}

/// The 1-based line a csv error is on, if it says.
fn csv_line(e: &csv::Error) -> Option<u64> {
    e.position().map(|p| p.line())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_found_by_name_and_extra_ones_ignored() {
        let text = b"s,t,head_speed,binding_handle\n0,0,1.5,3\n10,6,2.0,4\n";
        let rows = parse_profile_csv(text, ProfileAxis::ArcLength).unwrap();
        assert_eq!(rows.points, vec![(0.0, 1.5), (10.0, 2.0)]);
        assert_eq!(rows.lines, vec![2, 3]);
        let rows = parse_profile_csv(text, ProfileAxis::Time).unwrap();
        assert_eq!(rows.points, vec![(0.0, 1.5), (6.0, 2.0)]);
    }

    #[test]
    fn a_bad_cell_names_its_line_and_column() {
        let e = parse_profile_csv(b"s,head_speed\n0,1\n1,fast\n", ProfileAxis::ArcLength).unwrap_err();
        match e {
            ProfileCsvError::At { line, message } => {
                assert_eq!(line, 3);
                assert!(message.contains("head_speed"), "{message}");
            }
            other => panic!("{other}"),
        }
    }
}
