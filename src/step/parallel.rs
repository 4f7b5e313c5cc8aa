//! How finely the parallel stages split their work, and when they do not split at all.
//! Forces and positions do not depend on it (each particle gathers its terms in pair
//! order); the energy ledger's sums are added per chunk, in chunk order, so their last bits
//! depend on the chunk size, never on the thread count or on whether the chunks ran in
//! parallel. Tests shrink the chunks so that even a small model really runs on two threads.
//!
//! The sizes were measured (`cargo run --release --example thread_scaling -- 5000 2048:4
//! 512:2 …`, the README's "Speed"): 512 items a chunk, two chunks a task at least,
//! give the README's draft job 1.7–2.0× on two threads and dense packings of 4 000–40 000 disks
//! 1.5–1.95×; the earlier 2048 × 4 ran anything under 8 192 items on one thread.

use std::sync::atomic::{AtomicUsize, Ordering};

static CHUNK: AtomicUsize = AtomicUsize::new(512);
static MIN_CHUNKS_PER_TASK: AtomicUsize = AtomicUsize::new(2);

/// Items (pairs, particles) per chunk.
#[inline]
pub fn chunk() -> usize {
    CHUNK.load(Ordering::Relaxed)
}

/// A task gets at least this many chunks: a small model runs on the calling thread
/// instead of paying a wake-up of the pool for a few microseconds of work.
#[inline]
pub fn min_chunks_per_task() -> usize {
    MIN_CHUNKS_PER_TASK.load(Ordering::Relaxed)
}

/// Sets both (values below 1 are taken as 1).
pub fn set_granularity(chunk: usize, min_chunks_per_task: usize) {
    CHUNK.store(chunk.max(1), Ordering::Relaxed);
    MIN_CHUNKS_PER_TASK.store(min_chunks_per_task.max(1), Ordering::Relaxed);
}

/// Whether a stage over `items` runs on the calling thread as a plain loop (the same
/// chunks, in order, so the same numbers): a stage too small to split, a one-thread pool,
/// or a caller outside any pool. Rayon hands a parallel loop called from outside its pools
/// to the global pool even when it will not split, which costs a wake-up and a sleep at
/// every stage of every step, and callers on several threads (a test harness, a script's
/// own threads) then queue behind each other on the same workers. The binary and the study
/// runner step inside their pools; a library user who wants two threads does the same
/// (`ThreadPool::install`).
#[inline]
pub fn serial(items: usize) -> bool {
    items <= chunk() * min_chunks_per_task()
        || rayon::current_thread_index().is_none()
        || rayon::current_num_threads() <= 1
}

/// `work(c)` for each chunk index `c` of a stage over `items` cut into `chunks`, the results
/// in chunk order: in parallel, or as a plain loop where `serial` says.
pub fn map_chunks<R: Send>(
    items: usize,
    chunks: usize,
    work: impl Fn(usize) -> R + Sync + Send,
) -> Vec<R> {
    use rayon::prelude::*;
    if serial(items) {
        (0..chunks).map(work).collect()
    } else {
        (0..chunks)
            .into_par_iter()
            .with_min_len(min_chunks_per_task())
            .map(work)
            .collect()
    }
}

/// `work` over the chunks of a pair list and its output array side by side, chunk index
/// first, the results in chunk order: in parallel, or as a plain loop where `serial` says.
pub fn map_pair_chunks<A: Send, B: Send, R: Send>(
    items: &mut [A],
    out: &mut [B],
    work: impl Fn((usize, (&mut [A], &mut [B]))) -> R + Sync + Send,
) -> Vec<R> {
    let chunks = items.len().div_ceil(chunk());
    map_pair_chunks_with(items, out, vec![(); chunks], |(ci, (slices, ()))| {
        work((ci, slices))
    })
}

/// `map_pair_chunks` with one more item per chunk (`extra[k]` goes with chunk k), handed
/// to `work` beside the chunk's two slices.
pub fn map_pair_chunks_with<A: Send, B: Send, C: Send, R: Send>(
    items: &mut [A],
    out: &mut [B],
    extra: Vec<C>,
    work: impl Fn((usize, ((&mut [A], &mut [B]), C))) -> R + Sync + Send,
) -> Vec<R> {
    use rayon::prelude::*;
    let chunk = chunk();
    assert_eq!(
        extra.len(),
        items.len().div_ceil(chunk),
        "one extra per chunk"
    );
    if serial(items.len()) {
        items
            .chunks_mut(chunk)
            .zip(out.chunks_mut(chunk))
            .zip(extra)
            .enumerate()
            .map(work)
            .collect()
    } else {
        items
            .par_chunks_mut(chunk)
            .zip(out.par_chunks_mut(chunk))
            .zip(extra)
            .with_min_len(min_chunks_per_task())
            .enumerate()
            .map(work)
            .collect()
    }
}
