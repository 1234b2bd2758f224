//! Long work with the GIL released and Ctrl-C honoured.
//!
//! Python runs signal handlers on its main thread only, and only when that
//! thread asks. So the work runs on a worker thread while the calling
//! thread, GIL released, waits for it and every [`POLL`] takes the GIL
//! for a moment to run pending handlers (`PyErr_CheckSignals`). When a
//! handler raises (Ctrl-C: `KeyboardInterrupt`), the [`CancelToken`] is
//! cancelled, the worker is joined (an engine run stops at its next step,
//! an analytic run, studies and sweep points included, at its next chain
//! solve) and the handler's exception is raised.

use benchdragon::cancel::CancelToken;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::time::Duration;

/// How often pending signals are run while work is under way: Ctrl-C is
/// seen within this, a run stops one step or chain solve later.
pub const POLL: Duration = Duration::from_millis(20);

/// Runs `work` on a worker thread with the GIL released; see the module doc.
/// A panic in `work` (a bug) becomes a `RuntimeError`, never a
/// `PanicException` (as in [`no_panic`]).
pub fn run_interruptible<T: Send>(py: Python<'_>, work: impl FnOnce(&CancelToken) -> T + Send) -> PyResult<T> {
    let token = CancelToken::new();
    py.detach(|| {
        std::thread::scope(|s| {
            let (done, finished) = channel::<()>();
            let worker_token = token.clone();
            let worker = s.spawn(move || {
                let out = work(&worker_token);
                // The receiver outlives the worker (both live in this scope).
                let _ = done.send(());
                out
            });
            loop {
                match finished.recv_timeout(POLL) {
                    Ok(()) | Err(RecvTimeoutError::Disconnected) => break,
                    Err(RecvTimeoutError::Timeout) => {}
                }
                if let Err(interrupt) = Python::attach(|py| py.check_signals()) {
                    token.cancel();
                    let _ = worker.join();
                    return Err(interrupt);
                }
            }
            worker.join().map_err(panic_error)
        })
    })
}

/// Runs `f` on this thread, a panic in it (a bug) becoming a
/// `RuntimeError` rather than pyo3's `PanicException`.
pub fn no_panic<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|panic| Err(panic_error(panic)))
}

/// The `RuntimeError` of a caught panic.
fn panic_error(panic: Box<dyn std::any::Any + Send>) -> PyErr {
    let what = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "no message".into());
    PyRuntimeError::new_err(format!("benchdragon: internal error (a bug; please report it): {what}"))
}
