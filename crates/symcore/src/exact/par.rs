//! Fixed-size chunking of the per-vertex passes, run in parallel with rayon behind the
//! `parallel` feature and sequentially without it.
//!
//! Every pass is cut into chunks of [`CHUNK`] indices *whatever the thread count*, and the
//! per-chunk results are combined in chunk order, so a result is bit-identical on one
//! thread, on many, and with the feature off (floating-point sums are summed per chunk,
//! then over the chunks in order). Inputs below [`PAR_MIN`] run on the calling thread (the
//! same chunks, so the same bits): a rayon hand-off costs more than they do.

use std::ops::Range;

/// Indices per chunk (a multiple of 256, the re-synchronisation period of the incremental
/// rotation in [`super::group`]).
pub const CHUNK: usize = 1 << 14;

/// Below this many indices everything runs on the calling thread.
pub const PAR_MIN: usize = 1 << 16;

/// `f` of every chunk of `0..n`, in chunk order.
pub fn map_chunks<R: Send>(n: usize, f: impl Fn(Range<usize>) -> R + Sync) -> Vec<R> {
    map_chunks_of(n, CHUNK, n >= PAR_MIN, f)
}

/// `f` of every range of `size` indices of `0..n` (the last may be shorter), in order; in
/// parallel only if `parallel` (say, when the ranges hold at least [`PAR_MIN`] steps of work).
pub fn map_chunks_of<R: Send>(
    n: usize,
    size: usize,
    parallel: bool,
    f: impl Fn(Range<usize>) -> R + Sync,
) -> Vec<R> {
    let size = size.max(1);
    let range = |c: usize| c * size..((c + 1) * size).min(n);
    #[cfg(feature = "parallel")]
    if parallel {
        use rayon::prelude::*;
        return (0..n.div_ceil(size))
            .into_par_iter()
            .map(|c| f(range(c)))
            .collect();
    }
    let _ = parallel;
    (0..n.div_ceil(size)).map(range).map(f).collect()
}

/// Calls `f(start, chunk)` on every chunk of `out` (`start` = the chunk's first index).
pub fn for_chunks_mut<T: Send>(out: &mut [T], f: impl Fn(usize, &mut [T]) + Sync) {
    #[cfg(feature = "parallel")]
    if out.len() >= PAR_MIN {
        use rayon::prelude::*;
        out.par_chunks_mut(CHUNK)
            .enumerate()
            .for_each(|(c, part)| f(c * CHUNK, part));
        return;
    }
    for (c, part) in out.chunks_mut(CHUNK).enumerate() {
        f(c * CHUNK, part);
    }
}

/// Calls `f(start, a_chunk, b_chunk)` on the matching chunks of two slices of one length.
pub fn for_chunks_mut2<A: Send, B: Send>(
    a: &mut [A],
    b: &mut [B],
    f: impl Fn(usize, &mut [A], &mut [B]) + Sync,
) {
    debug_assert_eq!(a.len(), b.len());
    #[cfg(feature = "parallel")]
    if a.len() >= PAR_MIN {
        use rayon::prelude::*;
        a.par_chunks_mut(CHUNK)
            .zip(b.par_chunks_mut(CHUNK))
            .enumerate()
            .for_each(|(c, (pa, pb))| f(c * CHUNK, pa, pb));
        return;
    }
    for (c, (pa, pb)) in a.chunks_mut(CHUNK).zip(b.chunks_mut(CHUNK)).enumerate() {
        f(c * CHUNK, pa, pb);
    }
}

/// `(a(), b())`, concurrently when `n ≥ PAR_MIN` (a hint of the work size).
pub fn join<A: Send, B: Send>(
    n: usize,
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    #[cfg(feature = "parallel")]
    if n >= PAR_MIN {
        return rayon::join(a, b);
    }
    let _ = n;
    (a(), b())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunks_cover_in_order() {
        for n in [0, 1, CHUNK - 1, CHUNK, CHUNK + 1, PAR_MIN + 3 * CHUNK + 7] {
            let got = map_chunks(n, |r| r);
            let flat: Vec<usize> = got.iter().flat_map(|r| r.clone()).collect();
            assert_eq!(flat, (0..n).collect::<Vec<_>>());
            assert!(got.iter().all(|r| r.len() <= CHUNK && !r.is_empty()));
            let mut out = vec![0usize; n];
            for_chunks_mut(&mut out, |s, part| {
                for (i, v) in part.iter_mut().enumerate() {
                    *v = s + i;
                }
            });
            assert_eq!(out, (0..n).collect::<Vec<_>>());
        }
        assert_eq!(join(PAR_MIN, || 1, || 2), (1, 2));
    }
}
