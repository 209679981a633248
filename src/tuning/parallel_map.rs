//! A map over numbered items on every core, with results in the items' order.

use crate::progress::Progress;
use std::num::NonZeroUsize;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};

/// One worker per core the process may use.
pub fn worker_count() -> usize {
    std::thread::available_parallelism().map_or(1, NonZeroUsize::get)
}

/// `work(worker, i)` for i in 0..count, the items shared out among the workers (one thread
/// each, the calling thread the first): the results in the order of i, or the failure of the
/// first item that failed (items after it are skipped). A worker holds buffers, never state
/// an item leaves for the next, so the outcome, and whatever is folded from the results in
/// order, is the same on any number of threads. `steps(result)` is how far an item takes
/// `progress`, which only the calling thread tells.
pub fn parallel_map<W: Send, R: Send, E: Send>(
    workers: &mut [W],
    count: usize,
    work: impl Fn(&mut W, usize) -> Result<R, E> + Sync,
    steps: impl Fn(&R) -> u64 + Sync,
    progress: &mut dyn Progress,
) -> Result<Vec<R>, E> {
    let next = AtomicUsize::new(0);
    let first_failed = AtomicUsize::new(usize::MAX);
    let done = AtomicU64::new(0);
    let slots: Vec<Mutex<Option<Result<R, E>>>> = (0..count).map(|_| Mutex::new(None)).collect();
    let run_one = |worker: &mut W| -> bool {
        let i = next.fetch_add(1, Ordering::Relaxed);
        if i >= count {
            return false;
        }
        if i < first_failed.load(Ordering::Relaxed) {
            let result = work(worker, i);
            match &result {
                Ok(r) => _ = done.fetch_add(steps(r), Ordering::Relaxed),
                Err(_) => _ = first_failed.fetch_min(i, Ordering::Relaxed),
            }
            *slots[i].lock().expect("no worker panicked") = Some(result);
        }
        true
    };
    let mut reported = 0;
    std::thread::scope(|scope| {
        let (first, others) = workers.split_first_mut().expect("at least one worker");
        for worker in others {
            scope.spawn(|| while run_one(worker) {});
        }
        while run_one(first) {
            let now = done.load(Ordering::Relaxed);
            progress.advance(now - reported);
            reported = now;
        }
    });
    progress.advance(done.load(Ordering::Relaxed) - reported);
    // An item is skipped only after one that failed, which comes first here.
    slots
        .into_iter()
        .map(|slot| {
            slot.into_inner()
                .expect("no worker panicked")
                .expect("ran, or after a failure")
        })
        .collect()
}
