//! Rectification: the exactly symmetric point set nearest a grouping.
//!
//! The fitted maps `Q_g` of a closed set of permutations are only approximately a group. They
//! are first made an exact representation by averaging, `Q_g ← polar((1/|G|) Σ_h Q_{gh} Q_hᵀ)`,
//! repeated until it stops changing (the fixed points are exactly the representations of
//! the group; convergence is quadratic). Then every point is replaced by the average of its
//! aligned orbit, `rᵢ = (1/|G|) Σ_g Q_gᵀ x_{π_g(i)}`, which satisfies `r_{π_k(i)} = Q_k rᵢ`
//! exactly for every `k`: the rectified set has the group as exact symmetries.

use super::linalg::best_orthogonal;
use glam::{DMat3, DVec3};

/// Groups of at least this order average their maps in parallel (below it, waking the
/// worker threads every round costs more than the rounds).
#[cfg(feature = "parallel")]
pub const PARALLEL_MIN_ORDER: usize = 160;

/// Averaging rounds; each squares the error, so 8 rounds reach round-off from any
/// reasonable start.
const ROUNDS: usize = 8;

/// The averaging stops once a round moves no map entry by more than this: convergence is
/// quadratic, so the next round would move them by about its square, i.e. round-off
/// (further rounds only stir the last bits: on prism60's 240 maps a round moving them by
/// 5e-7 is followed by 1e-14, then 1e-15 and 7e-16).
const CONVERGED: f64 = 1e-9;

/// Turns approximate maps into an exact representation of the group given by `table`
/// (`table[a * k + b]` = index of `a ∘ b`).
pub fn exact_representation(qs: &[DMat3], table: &[usize]) -> Vec<DMat3> {
    let k = qs.len();
    let mut cur = qs.to_vec();
    for _ in 0..ROUNDS {
        let tr: Vec<DMat3> = cur.iter().map(|q| q.transpose()).collect();
        let row = |g: usize| {
            let mut acc = DMat3::ZERO;
            for (h, t) in tr.iter().enumerate() {
                acc += cur[table[g * k + h]] * *t;
            }
            best_orthogonal(acc * (1.0 / k as f64))
        };
        // Each map's average is independent of the others: large groups average in
        // parallel (the same values on any thread count).
        #[cfg(feature = "parallel")]
        let next: Vec<DMat3> = if k >= PARALLEL_MIN_ORDER {
            use rayon::prelude::*;
            (0..k).into_par_iter().map(row).collect()
        } else {
            (0..k).map(row).collect()
        };
        #[cfg(not(feature = "parallel"))]
        let next: Vec<DMat3> = (0..k).map(row).collect();
        let change = next.iter().zip(&cur).fold(0.0f64, |c, (q, p)| {
            (*q - *p)
                .to_cols_array()
                .iter()
                .fold(c, |a, d| a.max(d.abs()))
        });
        cur = next;
        if change < CONVERGED {
            break;
        }
    }
    cur
}

/// Orbit averages of the centred points `x` under the exact maps `qs` and their
/// permutations.
pub fn orbit_average(x: &[DVec3], perms: &[&[u32]], qs: &[DMat3]) -> Vec<DVec3> {
    let k = perms.len().max(1) as f64;
    let tr: Vec<DMat3> = qs.iter().map(|q| q.transpose()).collect();
    let point = |i: usize| {
        perms
            .iter()
            .zip(&tr)
            .map(|(p, t)| *t * x[p[i] as usize])
            .sum::<DVec3>()
            / k
    };
    #[cfg(feature = "parallel")]
    if perms.len() >= PARALLEL_MIN_ORDER && perms.len() * x.len() >= 20_000 {
        use rayon::prelude::*;
        return (0..x.len()).into_par_iter().map(point).collect();
    }
    (0..x.len()).map(point).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::approx::group::compose_table;

    #[test]
    fn rectified_square_is_exactly_symmetric() {
        // A noisy square with its rotation group C4.
        let x = [
            DVec3::new(1.02, 0.0, 0.0),
            DVec3::new(0.01, 0.97, 0.0),
            DVec3::new(-1.0, 0.03, 0.0),
            DVec3::new(0.0, -1.01, 0.0),
        ];
        let perms: Vec<Vec<u32>> = (0..4u32)
            .map(|s| (0..4u32).map(|i| (i + s) % 4).collect())
            .collect();
        let refs: Vec<&[u32]> = perms.iter().map(|p| p.as_slice()).collect();
        let qs: Vec<DMat3> = (0..4)
            .map(|s| {
                DMat3::from_rotation_z(s as f64 * std::f64::consts::FRAC_PI_2 + 0.01 * s as f64)
            })
            .collect();
        let table = compose_table(&refs).unwrap_or_default();
        let exact = exact_representation(&qs, &table);
        let r = orbit_average(&x, &refs, &exact);
        for (g, p) in refs.iter().enumerate() {
            for i in 0..4 {
                assert!((exact[g] * r[i] - r[p[i] as usize]).length() < 1e-12);
            }
        }
        assert!((r[0].length() - 1.0).abs() < 0.03);
    }
}
