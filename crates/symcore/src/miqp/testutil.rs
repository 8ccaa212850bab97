//! Seeded random data for the solver's unit tests.

pub(crate) use crate::splitmix::SplitMix64 as Rng;

/// H = MᵀM + shift·I with M r×n uniform in [−1, 1) (rank ≤ r when shift = 0).
pub(crate) fn psd(rng: &mut Rng, n: usize, r: usize, shift: f64) -> Vec<f64> {
    let m = rng.vec(r * n, -1.0, 1.0);
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            let mut s = 0.0;
            for k in 0..r {
                s += m[k * n + i] * m[k * n + j];
            }
            h[i * n + j] = s + if i == j { shift } else { 0.0 };
        }
    }
    h
}
