//! The threads runs execute on: one rayon pool per run slot
//! ([`ServeLimits::runs`](super::ServeLimits)), each of one thread per
//! core, so that two runs in flight never share a pool. In one shared pool
//! (rayon's global one, which the server used before) a run's thread
//! waiting in a `join` or a parallel iterator steals whatever task is
//! queued, another run's included, and its own run then waits for that
//! task to end; and every parallel step of a run started off the pool costs
//! two thread hand-offs. With a pool of its own a run alone still uses
//! every core, and runs in flight together share the cores through the
//! operating system's scheduler. The models give the same bits for any
//! number of threads, so the answers do not depend on the pool (checked
//! below on three scenes' drawings).
//!
//! A run takes a free pool when the queue admits it and gives it back when
//! its work ends; the queue admits at most as many runs as there are pools.

use std::sync::{Arc, Mutex};

/// The run slots' pools, the free ones in a list.
#[derive(Debug)]
pub(super) struct RunPools {
    free: Mutex<Vec<Arc<rayon::ThreadPool>>>,
}

/// A pool taken for one run; given back when dropped.
#[derive(Debug)]
pub(super) struct PoolLease {
    pools: Arc<RunPools>,
    pool: Option<Arc<rayon::ThreadPool>>,
}

impl RunPools {
    /// `runs` pools of `threads` threads each, named
    /// `benchdragon-run-{slot}.{thread}` (for `top -H` and profilers).
    pub fn new(runs: usize, threads: usize) -> Result<Arc<Self>, rayon::ThreadPoolBuildError> {
        let free = (0..runs)
            .map(|slot| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads.max(1))
                    .thread_name(move |i| format!("benchdragon-run-{slot}.{i}"))
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Arc::new(Self { free: Mutex::new(free) }))
    }

    /// A free pool, if any (there is one for every admitted run).
    pub fn take(self: &Arc<Self>) -> Option<PoolLease> {
        let pool = self.free.lock().unwrap_or_else(|p| p.into_inner()).pop()?;
        Some(PoolLease {
            pools: Arc::clone(self),
            pool: Some(pool),
        })
    }
}

impl PoolLease {
    /// Runs `work` on one of the pool's threads (its parallel iterators and
    /// joins stay in this pool), gives the pool back, then hands what `work`
    /// returned to `then`, on the same thread. The queue releases the run's
    /// permit and sends its answer in `then`, so a run admitted after it
    /// finds the pool free, and whoever reads the answer finds the run over.
    pub fn spawn<W, T, A>(self, work: W, then: A)
    where
        W: FnOnce() -> T + Send + 'static,
        A: FnOnce(T) + Send + 'static,
    {
        let pool = Arc::clone(self.pool.as_ref().expect("a lease holds its pool until dropped"));
        // The lease moves into the task, so the pool returns to the free
        // list only once the work is over.
        pool.spawn(move || {
            let done = work();
            drop(self);
            then(done);
        });
    }
}

impl Drop for PoolLease {
    fn drop(&mut self) {
        if let Some(pool) = self.pool.take() {
            self.pools.free.lock().unwrap_or_else(|p| p.into_inner()).push(pool);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::serve::drawing_bytes;

    /// The drawing of `file` (in `scenes/`), run on the calling thread's pool.
    fn drawing_of(file: &str) -> Vec<u8> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenes")
            .join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        let scene = crate::scene::parse_scene(&text, file).unwrap();
        let report = crate::run::run_analytic(&scene).unwrap();
        drawing_bytes(&scene, &report)
    }

    #[test]
    fn a_run_slots_pool_draws_the_same_bytes_as_the_global_pool() {
        let pools = RunPools::new(1, 1).unwrap();
        for file in ["q1_coil_in.ron", "q2_collision.ron", "formation_serpentine.ron"] {
            let global = drawing_of(file);
            let (tx, rx) = std::sync::mpsc::channel();
            pools
                .take()
                .unwrap()
                .spawn(move || drawing_of(file), move |d| tx.send(d).unwrap());
            assert!(global == rx.recv().unwrap(), "{file}: the drawings differ");
        }
    }

    #[test]
    fn a_lease_gives_its_pool_back_when_its_work_ends() {
        let pools = RunPools::new(1, 1).unwrap();
        let lease = pools.take().unwrap();
        assert!(pools.take().is_none(), "one pool, taken");
        let (tx, rx) = std::sync::mpsc::channel::<()>();
        lease.spawn(|| (), move |()| drop(tx));
        // The sender is dropped (in `then`) only after the pool is back.
        assert!(rx.recv().is_err());
        assert!(pools.take().is_some());
    }
}
