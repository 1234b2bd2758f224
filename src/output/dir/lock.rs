//! Runs into one `--out` take turns: an advisory `flock` on its lock file.

use super::OutputError;
#[cfg(unix)]
use super::{io, LOCK_FILE};
use std::path::Path;
use std::time::Duration;

/// The advisory lock on `out`, held until dropped; waits up to `wait` for
/// another holder.
#[cfg(unix)]
pub(super) fn lock(out: &Path, wait: Duration) -> Result<std::fs::File, OutputError> {
    use rustix::fs::{flock, FlockOperation};
    use std::os::unix::fs::OpenOptionsExt as _;
    let path = out.join(LOCK_FILE);
    let file = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .custom_flags(rustix::fs::OFlags::NOFOLLOW.bits() as i32)
        .open(&path)
        .map_err(io(&path))?;
    let until = std::time::Instant::now() + wait;
    loop {
        match flock(&file, FlockOperation::NonBlockingLockExclusive) {
            Ok(()) => return Ok(file),
            Err(rustix::io::Errno::WOULDBLOCK) if std::time::Instant::now() < until => {
                std::thread::sleep(Duration::from_millis(20));
            }
            Err(rustix::io::Errno::WOULDBLOCK) => {
                return Err(OutputError::Locked {
                    path: out.to_path_buf(),
                })
            }
            Err(e) => return Err(io(&path)(e.into())),
        }
    }
}

/// No advisory lock where `flock` is missing: runs into one folder must not
/// overlap there.
#[cfg(not(unix))]
pub(super) fn lock(_out: &Path, _wait: Duration) -> Result<(), OutputError> {
    Ok(())
}
