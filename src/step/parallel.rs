//! How finely the parallel stages split their work. Forces and positions do not depend on
//! it at all (each particle gathers its terms in pair order); the energy ledger's sums are
//! added per chunk, so their last bits depend on the chunk size, never on the thread
//! count. Tests shrink the chunks so that even a small model really runs on two threads.

use std::sync::atomic::{AtomicUsize, Ordering};

static CHUNK: AtomicUsize = AtomicUsize::new(2048);
static MIN_CHUNKS_PER_TASK: AtomicUsize = AtomicUsize::new(4);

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
