//! Admission of runs: at most `runs` at a time (one per core by default,
//! a semaphore), at most `max_waiting` more waiting, the rest refused at
//! once with a JSON `busy` error. Each client (the page's id) has one lane
//! for edits and one for engine runs; a newer request in a lane cancels the
//! older one's [`CancelToken`]: a queued run is then skipped, an engine run
//! stops at its next step. Dropping a [`Ticket`] (its request gone because
//! the client went away) cancels it too.
//!
//! Runs execute on their slot's own rayon pool (`run_pools.rs`), never
//! two runs in one pool; a panic there is caught at this boundary
//! (`catch_unwind`, a last resort: the models return errors for every
//! input a user can reach) and answered as an `internal` error. A
//! run past its time budget is answered with a `budget` error at once and
//! its token cancelled; the models stop at their next cancel point (a chain
//! solve or an engine step), and the run keeps its permit until its thread
//! has returned, so the runs in flight never exceed `runs`.

use super::api_error::ApiError;
use super::run_pools::RunPools;
use crate::cancel::CancelToken;
use axum::http::StatusCode;
use std::collections::HashMap;
use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tokio::sync::Semaphore;

/// Longest client id kept (bytes); longer ids are cut.
const MAX_CLIENT_ID: usize = 64;

/// A client's lane: (client id, lane name).
type LaneKey = (String, &'static str);

/// The run queue shared by all requests.
#[derive(Debug)]
pub struct RunQueue {
    permits: Arc<Semaphore>,
    runs: usize,
    max_waiting: usize,
    waiting: AtomicUsize,
    next: AtomicU64,
    /// Each lane's current run: its generation and token.
    lanes: Mutex<HashMap<LaneKey, (u64, CancelToken)>>,
    /// One pool per permit.
    pools: Arc<RunPools>,
}

/// One request's claim on its client's lane; cancels its run when dropped
/// before [`Ticket::finish`].
#[derive(Debug)]
pub struct Ticket {
    queue: Arc<RunQueue>,
    key: LaneKey,
    generation: u64,
    token: CancelToken,
    finished: bool,
}

impl RunQueue {
    /// A queue running at most `runs` (≥ 1) at once with at most
    /// `max_waiting` more waiting, each run on its own rayon pool of one
    /// thread per core.
    pub fn new(runs: usize, max_waiting: usize) -> Result<Arc<Self>, rayon::ThreadPoolBuildError> {
        let runs = runs.max(1);
        let pools = RunPools::new(runs, threads_per_run())?;
        Ok(Arc::new(Self {
            permits: Arc::new(Semaphore::new(runs)),
            runs,
            max_waiting,
            waiting: AtomicUsize::new(0),
            next: AtomicU64::new(0),
            lanes: Mutex::new(HashMap::new()),
            pools,
        }))
    }

    /// Runs in flight now (for tests and the status route).
    pub fn running(&self) -> usize {
        self.runs - self.permits.available_permits()
    }

    /// Claims `lane` (`"edit"`, `"engine"`) of `client`, cancelling the run
    /// that held it.
    pub fn begin(self: &Arc<Self>, client: &str, lane: &'static str) -> Ticket {
        let mut id = client.to_string();
        if id.len() > MAX_CLIENT_ID {
            let mut cut = MAX_CLIENT_ID;
            while !id.is_char_boundary(cut) {
                cut -= 1;
            }
            id.truncate(cut);
        }
        let key = (id, lane);
        let generation = self.next.fetch_add(1, Ordering::Relaxed);
        let token = CancelToken::new();
        let old = self
            .lanes
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .insert(key.clone(), (generation, token.clone()));
        if let Some((_, old)) = old {
            old.cancel();
        }
        Ticket {
            queue: Arc::clone(self),
            key,
            generation,
            token,
            finished: false,
        }
    }

    /// Runs `work` on a run slot's pool once a permit is free, within
    /// `budget`. Refused at once with `busy` when the queue is full; skipped
    /// with `superseded` when `token` was cancelled while it waited.
    pub async fn run<T, W>(&self, token: &CancelToken, budget: Duration, work: W) -> Result<T, ApiError>
    where
        T: Send + 'static,
        W: FnOnce(&CancelToken) -> Result<T, ApiError> + Send + 'static,
    {
        let waiting = self.waiting.fetch_add(1, Ordering::SeqCst);
        let permit = if waiting >= self.max_waiting + self.permits.available_permits() {
            None
        } else {
            let p = Arc::clone(&self.permits).acquire_owned().await;
            p.ok()
        };
        self.waiting.fetch_sub(1, Ordering::SeqCst);
        let Some(permit) = permit else {
            return Err(ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "busy",
                format!(
                    "the server is busy: {} runs in flight and {} waiting (its limits); try again shortly",
                    self.runs, self.max_waiting
                ),
            ));
        };
        if token.is_cancelled() {
            return Err(superseded());
        }
        let Some(lease) = self.pools.take() else {
            return Err(internal(
                "no run pool was free for an admitted run; this is a bug, please report it",
            ));
        };
        let t = token.clone();
        let (tx, rx) = tokio::sync::oneshot::channel();
        // The permit is released before the answer is sent: a run's answer
        // arrives only once the run no longer counts as in flight.
        lease.spawn(
            move || std::panic::catch_unwind(AssertUnwindSafe(|| work(&t))),
            move |answer| {
                drop(permit);
                let _ = tx.send(answer);
            },
        );
        match tokio::time::timeout(budget, rx).await {
            Err(_) => {
                token.cancel();
                Err(ApiError::new(
                    StatusCode::SERVICE_UNAVAILABLE,
                    "budget",
                    format!(
                        "the run took longer than the server's budget of {} s; shorten time.end or coarsen time.step",
                        budget.as_secs_f64()
                    ),
                ))
            }
            Ok(Err(_)) => Err(internal("the run's thread ended without an answer")),
            Ok(Ok(Err(panic))) => {
                let what = panic
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| panic.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "no message".to_string());
                Err(internal(&format!(
                    "the run panicked ({what}); this is a bug, please report it"
                )))
            }
            Ok(Ok(Ok(r))) => r,
        }
    }
}

impl Ticket {
    /// The token the run checks.
    pub fn token(&self) -> &CancelToken {
        &self.token
    }
    /// Marks the request answered: dropping the ticket no longer cancels.
    pub fn finish(mut self) {
        self.finished = true;
    }
}

impl Drop for Ticket {
    fn drop(&mut self) {
        if !self.finished {
            self.token.cancel();
        }
        let mut lanes = self.queue.lanes.lock().unwrap_or_else(|p| p.into_inner());
        if lanes.get(&self.key).is_some_and(|(g, _)| *g == self.generation) {
            lanes.remove(&self.key);
        }
    }
}

/// The threads of each run's pool: every core, so that a run alone uses
/// them all (a question-1 edit's run takes 7.6 ms on two threads against
/// 10.8 ms on one, `benches/serve_load.rs` with one client); runs in flight
/// together share the cores through the operating system's scheduler,
/// which, unlike one shared rayon pool, never makes a run wait for another
/// run's task.
fn threads_per_run() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The error of a run a newer request of the same client replaced.
pub(super) fn superseded() -> ApiError {
    ApiError::new(
        StatusCode::CONFLICT,
        "superseded",
        "superseded by a newer request from the same page",
    )
}

fn internal(message: &str) -> ApiError {
    ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, "internal", message)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_newer_edit_cancels_the_older_and_the_lane_is_freed() {
        let q = RunQueue::new(1, 4).unwrap();
        let a = q.begin("page", "edit");
        let b = q.begin("page", "edit");
        assert!(a.token().is_cancelled());
        assert!(!b.token().is_cancelled());
        let r = q.run(a.token(), Duration::from_secs(5), |_| Ok(1)).await;
        assert_eq!(r.unwrap_err().kind, "superseded");
        let r = q.run(b.token(), Duration::from_secs(5), |_| Ok(2)).await;
        assert_eq!(r.unwrap(), 2);
        b.finish();
        drop(a);
        assert!(q.lanes.lock().unwrap().is_empty());
    }

    #[tokio::test]
    async fn a_panic_is_an_internal_error() {
        let q = RunQueue::new(1, 4).unwrap();
        let t = q.begin("page", "edit");
        let r: Result<(), _> = q.run(t.token(), Duration::from_secs(5), |_| panic!("boom")).await;
        let e = r.unwrap_err();
        assert_eq!(e.kind, "internal");
        assert!(e.message.contains("boom"));
        assert_eq!(q.running(), 0);
    }
}
