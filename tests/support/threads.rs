//! Running a closure on a rayon thread pool of a chosen size (for the determinism tests:
//! the same result on one thread and on several).

/// Runs `f` inside a fresh rayon pool of `threads` threads and returns its result.
pub fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool")
        .install(f)
}
