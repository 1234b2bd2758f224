//! A shard's file, `shard-K-of-N.csv`: what it records and how it is read
//! back.
//!
//! ```text
//! #benchdragon-sweep-shard {"format":1,"tool":"benchdragon 0.1.0","scene_sha256":"…","sets":[…],…}
//! index,path.pitch,collision_time,colliding_board_a,colliding_board_b,min_separation,peak_speed,peak_handle,peak_time
//! 4,0.44,350.12…,1,9,0,1.0012…,1,350.12…
//! ```
//!
//! - **Line 1, the header**: the format version ([`SHARD_FORMAT`]), the
//!   tool and its version, the SHA-256 of the scene text (what `sha256sum`
//!   prints for the scene file), each `--set` (field, value count, first and
//!   last value), the SHA-256 of every `--set` value ([`ShardHeader::new`]),
//!   the grid size, `K` and `N`. Two shards are of the same sweep when
//!   their headers agree except for `K`.
//! - **Line 2, the columns**: `index` (the grid point, from 0), then the
//!   columns of `sweep.csv`.
//! - **Then one line per finished point**, in the order they finished (not
//!   the grid's: points run in parallel). Every number is written in Rust's
//!   shortest form that reads back to the same `f64`, so the points read
//!   back are bit for bit those computed and `sweep.csv` and `sweep.svg`
//!   made from them are the unsharded sweep's bytes.
//!
//! A point's line is written with one `write` call, so a killed run leaves
//! at most its last line torn (no newline): reading discards it. A
//! complete line that does not read back is damage, named by file and line.

use super::SweepPoint;
use crate::scene::Override;
use sha2::{Digest, Sha256};
use std::io::BufRead as _;
use std::path::{Path, PathBuf};

/// Version of the shard file format; shards of another version are foreign.
pub const SHARD_FORMAT: u32 = 1;

/// What the header line starts with.
pub const HEADER_MAGIC: &str = "#benchdragon-sweep-shard ";

/// Longest header or column line read (bytes): a header lists each
/// `--set`'s field and four numbers, far below this.
pub const MAX_HEADER_BYTES: usize = 1 << 20;

/// Longest point line read (bytes): a few numbers per `--set` and 7 more.
const MAX_LINE_BYTES: usize = 1 << 16;

/// The columns after the swept fields, as in `sweep.csv`.
pub const FIGURE_COLUMNS: [&str; 7] = [
    "collision_time",
    "colliding_board_a",
    "colliding_board_b",
    "min_separation",
    "peak_speed",
    "peak_handle",
    "peak_time",
];

/// One `--set` as the header records it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SetSummary {
    /// The field set.
    pub field: String,
    /// How many values.
    pub count: usize,
    /// The first value.
    pub first: f64,
    /// The last value.
    pub last: f64,
}

/// A shard file's first line (see the module doc).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShardHeader {
    /// [`SHARD_FORMAT`].
    pub format: u32,
    /// `benchdragon` and its version.
    pub tool: String,
    /// SHA-256 of the scene text, in hex.
    pub scene_sha256: String,
    /// The `--set`s, in order.
    pub sets: Vec<SetSummary>,
    /// SHA-256 of every `--set`'s field and values (as bits), in hex.
    pub sets_sha256: String,
    /// Number of grid points.
    pub points: usize,
    /// Which shard (from 1).
    pub shard: usize,
    /// How many shards.
    pub shards: usize,
}

/// Hex of a SHA-256.
fn hex(digest: impl AsRef<[u8]>) -> String {
    digest.as_ref().iter().map(|b| format!("{b:02x}")).collect()
}

impl ShardHeader {
    /// The header of shard `shard` of `shards` of the sweep of the scene
    /// text `source` over `overrides` (a grid of `points`).
    pub fn new(source: &str, overrides: &[Override], points: usize, shard: super::Shard) -> ShardHeader {
        let mut sets = Sha256::new();
        for o in overrides {
            sets.update((o.field.len() as u64).to_le_bytes());
            sets.update(o.field.as_bytes());
            sets.update((o.values.len() as u64).to_le_bytes());
            for v in &o.values {
                sets.update(v.to_bits().to_le_bytes());
            }
        }
        ShardHeader {
            format: SHARD_FORMAT,
            tool: format!("benchdragon {}", env!("CARGO_PKG_VERSION")),
            scene_sha256: hex(Sha256::digest(source.as_bytes())),
            sets: overrides
                .iter()
                .map(|o| SetSummary {
                    field: o.field.clone(),
                    count: o.values.len(),
                    first: o.values.first().copied().unwrap_or(0.0),
                    last: o.values.last().copied().unwrap_or(0.0),
                })
                .collect(),
            sets_sha256: hex(sets.finalize()),
            points,
            shard: shard.k,
            shards: shard.n,
        }
    }

    /// The swept fields, in order.
    pub fn fields(&self) -> Vec<String> {
        self.sets.iter().map(|s| s.field.clone()).collect()
    }

    /// How `other` differs from this header as a sweep (`K` aside), in
    /// words; `None` when both are of the same sweep.
    pub fn differs(&self, other: &ShardHeader) -> Option<String> {
        let short = |s: &str| s.chars().take(12).collect::<String>();
        if self.format != other.format {
            return Some(format!("shard format {} (not {})", other.format, self.format));
        }
        if self.tool != other.tool {
            return Some(format!("written by {} (not {})", other.tool, self.tool));
        }
        if self.scene_sha256 != other.scene_sha256 {
            return Some(format!(
                "another scene (sha256 {}…, not {}…)",
                short(&other.scene_sha256),
                short(&self.scene_sha256)
            ));
        }
        if self.sets != other.sets || self.sets_sha256 != other.sets_sha256 || self.points != other.points {
            let sets = |h: &ShardHeader| {
                h.sets
                    .iter()
                    .map(|s| format!("{} ({} values)", s.field, s.count))
                    .collect::<Vec<_>>()
                    .join(" × ")
            };
            return Some(format!("other --set values ({}, not {})", sets(other), sets(self)));
        }
        if self.shards != other.shards {
            return Some(format!("a split into {} shards (not {})", other.shards, self.shards));
        }
        None
    }

    /// The header and column lines, each ending in a newline.
    pub fn lines(&self) -> String {
        let json = serde_json::to_string(self).expect("a header always serialises");
        format!("{HEADER_MAGIC}{json}\n{}\n", column_line(&self.fields()))
    }
}

/// The column line (without its newline), through the CSV writer so that
/// any field name is quoted as CSV needs.
fn column_line(fields: &[String]) -> String {
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    let mut row = vec!["index".to_string()];
    row.extend(fields.iter().cloned());
    row.extend(FIGURE_COLUMNS.map(String::from));
    w.write_record(&row).expect("writing into memory cannot fail");
    let mut bytes = w.into_inner().expect("writing into memory cannot fail");
    bytes.pop();
    String::from_utf8(bytes).expect("the fields are text")
}

/// One point's line, ending in a newline.
pub fn point_line(index: usize, p: &SweepPoint) -> String {
    use std::fmt::Write as _;
    let mut s = index.to_string();
    for (_, v) in &p.values {
        let _ = write!(s, ",{v}");
    }
    let _ = match p.collision_time {
        Some(t) => write!(s, ",{t}"),
        None => write!(s, ","),
    };
    let _ = match p.colliding_boards {
        // Numbered from 1, as in sweep.csv.
        Some((a, b)) => write!(s, ",{},{}", a + 1, b + 1),
        None => write!(s, ",,"),
    };
    let _ = writeln!(
        s,
        ",{},{},{},{}",
        p.min_separation, p.peak_speed, p.peak_handle, p.peak_time
    );
    s
}

/// Reads a point's line (without its newline) back.
fn parse_point(line: &str, fields: &[String]) -> Result<(usize, SweepPoint), String> {
    let cells: Vec<&str> = line.split(',').collect();
    let want = 1 + fields.len() + FIGURE_COLUMNS.len();
    if cells.len() != want {
        return Err(format!("{} cells, not {want}", cells.len()));
    }
    let column = |i: usize| -> String {
        if i == 0 {
            "index".into()
        } else if i <= fields.len() {
            fields[i - 1].clone()
        } else {
            FIGURE_COLUMNS[i - 1 - fields.len()].into()
        }
    };
    let real = |i: usize| -> Result<f64, String> {
        cells[i]
            .parse::<f64>()
            .map_err(|_| format!("column {}: `{}` is not a number", column(i), cells[i]))
    };
    let whole = |i: usize| -> Result<usize, String> {
        cells[i]
            .parse::<usize>()
            .map_err(|_| format!("column {}: `{}` is not a whole number", column(i), cells[i]))
    };
    let index = whole(0)?;
    let mut values = Vec::with_capacity(fields.len());
    for (i, f) in fields.iter().enumerate() {
        values.push((f.clone(), real(1 + i)?));
    }
    let c = 1 + fields.len();
    let collision_time = if cells[c].is_empty() { None } else { Some(real(c)?) };
    let colliding_boards = match (cells[c + 1].is_empty(), cells[c + 2].is_empty()) {
        (true, true) => None,
        (false, false) => {
            let board = |i: usize| -> Result<usize, String> {
                whole(i)?
                    .checked_sub(1)
                    .ok_or_else(|| format!("column {}: boards are numbered from 1", column(i)))
            };
            Some((board(c + 1)?, board(c + 2)?))
        }
        _ => return Err("colliding_board_a and colliding_board_b: one is empty, not both".into()),
    };
    Ok((
        index,
        SweepPoint {
            values,
            collision_time,
            colliding_boards,
            min_separation: real(c + 3)?,
            peak_speed: real(c + 4)?,
            peak_handle: whole(c + 5)?,
            peak_time: real(c + 6)?,
        },
    ))
}

/// Why a shard file could not be used.
#[derive(Debug, thiserror::Error)]
pub enum ShardFileError {
    /// A file-system operation failed.
    #[error("{}: {error}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The reason.
        error: std::io::Error,
    },
    /// Something in the way that this tool did not write.
    #[error("{}: {why}; not replaced", path.display())]
    NotOurs {
        /// The path.
        path: PathBuf,
        /// What it is.
        why: String,
    },
    /// A complete line that does not read back.
    #[error("{}:{line}: {why}", path.display())]
    Damaged {
        /// The file.
        path: PathBuf,
        /// The line (from 1).
        line: usize,
        /// What is wrong.
        why: String,
    },
    /// Another run holds the shard.
    #[error("{}: another benchdragon run is writing this shard (it holds a lock on the file)", path.display())]
    Busy {
        /// The file.
        path: PathBuf,
    },
}

/// An I/O error on `path`.
pub(super) fn io(path: &Path) -> impl FnOnce(std::io::Error) -> ShardFileError + '_ {
    move |error| ShardFileError::Io {
        path: path.to_path_buf(),
        error,
    }
}

/// What reading a shard file found.
#[derive(Debug)]
pub struct ShardRead {
    /// Its header; `None` when the file is empty or was killed while its
    /// first two lines were written.
    pub header: Option<ShardHeader>,
    /// Number of complete points.
    pub points: usize,
    /// Bytes up to the end of the last complete line.
    pub whole_bytes: u64,
    /// Whether a torn last line was discarded.
    pub torn: bool,
}

/// Reads one line (with its newline, if any) of at most `max` bytes.
fn read_line<R: std::io::BufRead>(r: &mut R, buf: &mut Vec<u8>, max: usize) -> std::io::Result<usize> {
    buf.clear();
    let n = std::io::Read::take(r, max as u64 + 1).read_until(b'\n', buf)?;
    Ok(n)
}

/// Reads the shard file at `path`, calling `on_point` with each complete
/// point (its index and figures) in file order. A first line that is not a
/// shard header is refused as not ours.
pub fn read_shard(
    path: &Path,
    on_point: &mut dyn FnMut(usize, SweepPoint, usize) -> Result<(), String>,
) -> Result<ShardRead, ShardFileError> {
    let file = std::fs::File::open(path).map_err(io(path))?;
    let mut r = std::io::BufReader::new(file);
    let mut buf = Vec::new();
    let damaged = |line: usize, why: String| ShardFileError::Damaged {
        path: path.to_path_buf(),
        line,
        why,
    };
    let empty = ShardRead {
        header: None,
        points: 0,
        whole_bytes: 0,
        torn: false,
    };
    let n = read_line(&mut r, &mut buf, MAX_HEADER_BYTES).map_err(io(path))?;
    if n == 0 {
        return Ok(empty);
    }
    let complete = buf.ends_with(b"\n");
    if !HEADER_MAGIC
        .as_bytes()
        .starts_with(&buf[..buf.len().min(HEADER_MAGIC.len())])
    {
        return Err(ShardFileError::NotOurs {
            path: path.to_path_buf(),
            why: format!(
                "does not start with `{}`, so it is not a sweep shard this tool wrote",
                HEADER_MAGIC.trim()
            ),
        });
    }
    if !complete {
        if n > MAX_HEADER_BYTES {
            return Err(damaged(
                1,
                format!("the header is longer than {MAX_HEADER_BYTES} bytes"),
            ));
        }
        // Killed while the header was written.
        return Ok(ShardRead { torn: true, ..empty });
    }
    let text = std::str::from_utf8(&buf[HEADER_MAGIC.len().min(buf.len())..buf.len() - 1])
        .map_err(|_| damaged(1, "the header is not UTF-8".into()))?;
    let header: ShardHeader =
        serde_json::from_str(text).map_err(|e| damaged(1, format!("the header does not read: {e}")))?;
    let mut whole_bytes = n as u64;
    let n = read_line(&mut r, &mut buf, MAX_HEADER_BYTES).map_err(io(path))?;
    if n == 0 || !buf.ends_with(b"\n") {
        return Ok(ShardRead { torn: n > 0, ..empty });
    }
    let fields = header.fields();
    if buf[..n - 1] != *column_line(&fields).as_bytes() {
        return Err(damaged(2, format!("the column line is not `{}`", column_line(&fields))));
    }
    whole_bytes += n as u64;
    let (mut points, mut line, mut torn) = (0, 2, false);
    loop {
        let n = read_line(&mut r, &mut buf, MAX_LINE_BYTES).map_err(io(path))?;
        if n == 0 {
            break;
        }
        line += 1;
        if !buf.ends_with(b"\n") {
            if n > MAX_LINE_BYTES {
                return Err(damaged(line, format!("longer than {MAX_LINE_BYTES} bytes")));
            }
            // The last line, torn when the run was killed: discarded.
            torn = true;
            break;
        }
        let text = std::str::from_utf8(&buf[..n - 1]).map_err(|_| damaged(line, "not UTF-8".into()))?;
        let (index, point) = parse_point(text, &fields).map_err(|why| damaged(line, why))?;
        on_point(index, point, line).map_err(|why| damaged(line, why))?;
        points += 1;
        whole_bytes += n as u64;
    }
    Ok(ShardRead {
        header: Some(header),
        points,
        whole_bytes,
        torn,
    })
}

/// A shard file's header alone (`None` for an empty file or a torn header).
pub fn read_header(path: &Path) -> Result<Option<ShardHeader>, ShardFileError> {
    use std::io::BufRead as _;
    let file = std::fs::File::open(path).map_err(io(path))?;
    let mut r = std::io::BufReader::new(file);
    let mut first = Vec::new();
    std::io::Read::take(&mut r, MAX_HEADER_BYTES as u64 + 1)
        .read_until(b'\n', &mut first)
        .map_err(io(path))?;
    if first.is_empty() {
        return Ok(None);
    }
    let magic = HEADER_MAGIC.as_bytes();
    if !first.starts_with(magic) && !magic.starts_with(&first) {
        return Err(ShardFileError::NotOurs {
            path: path.to_path_buf(),
            why: "does not start with a shard header, so it is not a shard this tool wrote".into(),
        });
    }
    if !first.ends_with(b"\n") {
        return Ok(None);
    }
    let text = String::from_utf8_lossy(&first[magic.len()..first.len() - 1]).into_owned();
    serde_json::from_str(&text)
        .map(Some)
        .map_err(|e| ShardFileError::Damaged {
            path: path.to_path_buf(),
            line: 1,
            why: format!("the header does not read: {e}"),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_lines_read_back_bit_for_bit() {
        let fields = vec!["path.pitch".to_string(), "head.speed".to_string()];
        for (t, boards, gap) in [
            (Some(412.473_838_123_456_8), Some((1, 9)), 0.0),
            (None, None, 1.0 / 3.0),
            (None, None, f64::INFINITY),
        ] {
            let p = SweepPoint {
                values: vec![(fields[0].clone(), 0.1 + 0.2), (fields[1].clone(), 1e-300)],
                collision_time: t,
                colliding_boards: boards,
                min_separation: gap,
                peak_speed: std::f64::consts::PI,
                peak_handle: 223,
                peak_time: 5e20,
            };
            let line = point_line(17, &p);
            let (i, q) = parse_point(line.trim_end(), &fields).unwrap();
            assert_eq!((i, q), (17, p));
        }
    }

    #[test]
    fn field_names_are_quoted_in_the_column_line() {
        assert_eq!(
            column_line(&["a,b".to_string()]),
            "index,\"a,b\",collision_time,colliding_board_a,colliding_board_b,min_separation,peak_speed,peak_handle,peak_time"
        );
    }
}
