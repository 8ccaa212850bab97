//! Comparing numbers and geometry: relative closeness, and bit-exact views of shapes and
//! point sets (the round trips promise exact coordinates, so they compare bits, not values
//! within a tolerance; `-0.0` and `0.0` differ).

use symcore::{PointCloud, Shape};

/// `|a − b| ≤ rel · max(|a|, |b|, 1)`: relative for large values, absolute near zero.
pub fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0)
}

/// Every ring's coordinates as bits.
pub fn shape_bits(s: &Shape) -> Vec<Vec<(u64, u64)>> {
    s.rings
        .iter()
        .map(|r| {
            r.points
                .iter()
                .map(|p| (p.x.to_bits(), p.y.to_bits()))
                .collect()
        })
        .collect()
}

/// Every point's coordinates as bits (planar points have z = 0).
pub fn point_bits(c: &PointCloud) -> Vec<[u64; 3]> {
    c.points
        .iter()
        .map(|p| p.to_array().map(f64::to_bits))
        .collect()
}
