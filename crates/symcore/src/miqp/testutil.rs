//! Seeded random data for the solver's unit tests.

/// SplitMix64: a tiny deterministic generator.
pub(crate) struct Rng(pub u64);

impl Rng {
    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub(crate) fn f(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [a, b).
    pub(crate) fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.f()
    }
    /// Uniform integer in [0, k).
    pub(crate) fn below(&mut self, k: usize) -> usize {
        (self.next_u64() % k.max(1) as u64) as usize
    }
    pub(crate) fn vec(&mut self, n: usize, a: f64, b: f64) -> Vec<f64> {
        (0..n).map(|_| self.range(a, b)).collect()
    }
    /// H = MᵀM + shift·I with M r×n (rank ≤ r when shift = 0).
    pub(crate) fn psd(&mut self, n: usize, r: usize, shift: f64) -> Vec<f64> {
        let m = self.vec(r * n, -1.0, 1.0);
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
}
