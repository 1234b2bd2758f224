//! Reading a shard file back: its header, then its points, a torn last
//! line discarded (see `shard_file.rs` for the format).

use super::shard_file::{
    column_line, io, parse_point, ShardFileError, ShardHeader, HEADER_MAGIC, MAX_HEADER_BYTES, MAX_LINE_BYTES,
};
use super::SweepPoint;
use std::io::BufRead as _;
use std::path::Path;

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

/// The header in the first line `buf` (`n` bytes read) of the shard file at
/// `path`; `None` when the line is torn (the run was killed while writing
/// it). A line that does not start as a shard header is refused as not ours.
fn header_line(path: &Path, buf: &[u8], n: usize) -> Result<Option<ShardHeader>, ShardFileError> {
    let damaged = |why: String| ShardFileError::Damaged {
        path: path.to_path_buf(),
        line: 1,
        why,
    };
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
    if !buf.ends_with(b"\n") {
        if n > MAX_HEADER_BYTES {
            return Err(damaged(format!("the header is longer than {MAX_HEADER_BYTES} bytes")));
        }
        return Ok(None);
    }
    let text = std::str::from_utf8(&buf[HEADER_MAGIC.len().min(buf.len())..buf.len() - 1])
        .map_err(|_| damaged("the header is not UTF-8".into()))?;
    serde_json::from_str(text)
        .map(Some)
        .map_err(|e| damaged(format!("the header does not read: {e}")))
}

/// The point lines after the column line, each passed to `on_point`;
/// `whole_bytes` grows by every complete line. Returns the points read and
/// whether the last line was torn (and so discarded).
fn read_points<R: std::io::BufRead>(
    r: &mut R,
    path: &Path,
    fields: &[String],
    on_point: &mut dyn FnMut(usize, SweepPoint, usize) -> Result<(), String>,
    whole_bytes: &mut u64,
) -> Result<(usize, bool), ShardFileError> {
    let damaged = |line: usize, why: String| ShardFileError::Damaged {
        path: path.to_path_buf(),
        line,
        why,
    };
    let mut buf = Vec::new();
    let (mut points, mut line) = (0, 2);
    loop {
        let n = read_line(r, &mut buf, MAX_LINE_BYTES).map_err(io(path))?;
        if n == 0 {
            return Ok((points, false));
        }
        line += 1;
        if !buf.ends_with(b"\n") {
            if n > MAX_LINE_BYTES {
                return Err(damaged(line, format!("longer than {MAX_LINE_BYTES} bytes")));
            }
            // The last line, torn when the run was killed: discarded.
            return Ok((points, true));
        }
        let text = std::str::from_utf8(&buf[..n - 1]).map_err(|_| damaged(line, "not UTF-8".into()))?;
        let (index, point) = parse_point(text, fields).map_err(|why| damaged(line, why))?;
        on_point(index, point, line).map_err(|why| damaged(line, why))?;
        points += 1;
        *whole_bytes += n as u64;
    }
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
    let Some(header) = header_line(path, &buf, n)? else {
        // Killed while the header was written.
        return Ok(ShardRead { torn: true, ..empty });
    };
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
    let (points, torn) = read_points(&mut r, path, &fields, on_point, &mut whole_bytes)?;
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
