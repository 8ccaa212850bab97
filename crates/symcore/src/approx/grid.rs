//! A uniform grid over a grouping's points for fixed-radius queries: the extension step of
//! the search ([`super::search`]) sends every point's image to the nearest admissible point
//! within the match radius, and the grid lists the few points near the image instead of a
//! band of a distance row.
//!
//! Cells have a given size, or a larger one when the set would need more than
//! [`MAX_CELLS_PER_POINT`] cells per point (a tolerance far below the spacing); a query of
//! radius `r` visits `1 + 2r/h` cells per axis at most. The points are stored cell by cell
//! (counting sort), so building is `O(m + cells)`. A query returns a superset of the points
//! within its radius (the caller measures the distances), never missing one: the cell
//! range is widened by a margin far above round-off.

use glam::DVec3;

/// At most this many cells per point (and at least 64 cells in all).
pub const MAX_CELLS_PER_POINT: usize = 16;

/// Points bucketed by cell.
#[derive(Clone, Debug)]
pub struct Grid {
    lo: DVec3,
    /// The far corner of the last cells.
    hi: DVec3,
    /// One over the cell size.
    inv_h: f64,
    n: [usize; 3],
    /// `start[c]..start[c + 1]` indexes `items` for cell `c` (x fastest).
    start: Vec<u32>,
    items: Vec<u32>,
    /// Added to every query radius: covers the round-off of the cell coordinates.
    margin: f64,
}

impl Grid {
    /// Buckets `pts` in cells at least `cell` wide.
    pub fn new(pts: &[DVec3], cell: f64) -> Self {
        let lo = pts
            .iter()
            .copied()
            .fold(DVec3::splat(f64::INFINITY), DVec3::min);
        let hi = pts
            .iter()
            .copied()
            .fold(DVec3::splat(f64::NEG_INFINITY), DVec3::max);
        if pts.is_empty() || !(lo.is_finite() && hi.is_finite()) {
            return Self {
                lo: DVec3::ZERO,
                hi: DVec3::ZERO,
                inv_h: 1.0,
                n: [1, 1, 1],
                start: vec![0, 0],
                items: Vec::new(),
                margin: 0.0,
            };
        }
        let ext = hi - lo;
        let scale = lo.abs().max(hi.abs()).max_element();
        let cap = (MAX_CELLS_PER_POINT * pts.len()).max(64) as f64;
        let mut h = if cell.is_finite() && cell > 0.0 {
            cell
        } else {
            ext.max_element()
        };
        if !h.is_finite() || h <= 0.0 {
            h = 1.0;
        }
        let cells_for = |h: f64| {
            ext.to_array()
                .iter()
                .map(|e| (e / h).floor() + 1.0)
                .product::<f64>()
        };
        while cells_for(h) > cap {
            h *= 2.0;
        }
        let count = |e: f64| (e / h) as usize + 1;
        let n = [count(ext.x), count(ext.y), count(ext.z)];
        let mut g = Self {
            lo,
            hi: lo + DVec3::new(n[0] as f64, n[1] as f64, n[2] as f64) * h,
            inv_h: 1.0 / h,
            n,
            start: vec![0; n[0] * n[1] * n[2] + 1],
            items: vec![0; pts.len()],
            margin: 1e-9 * (scale + h),
        };
        let cell: Vec<usize> = pts.iter().map(|&p| g.cell_of(p)).collect();
        for &c in &cell {
            g.start[c + 1] += 1;
        }
        for c in 0..g.start.len() - 1 {
            g.start[c + 1] += g.start[c];
        }
        let mut fill = g.start.clone();
        for (i, &c) in cell.iter().enumerate() {
            g.items[fill[c] as usize] = i as u32;
            fill[c] += 1;
        }
        g
    }

    /// The cell coordinate of `x` along axis `a`, clamped to the grid (truncation is the
    /// floor for the non-negative values that reach it).
    fn coord(&self, x: f64, a: usize) -> usize {
        let lo = [self.lo.x, self.lo.y, self.lo.z][a];
        let t = (x - lo) * self.inv_h;
        if t > 0.0 {
            (t as usize).min(self.n[a] - 1)
        } else {
            0
        }
    }

    fn cell_of(&self, p: DVec3) -> usize {
        let (x, y, z) = (self.coord(p.x, 0), self.coord(p.y, 1), self.coord(p.z, 2));
        (z * self.n[1] + y) * self.n[0] + x
    }

    /// The point indices cell by cell (neighbours in space are mostly neighbours here).
    pub fn order(&self) -> &[u32] {
        &self.items
    }

    /// Calls `f` with every point within `r` of `y` (and possibly a few more), cell by
    /// cell (every point when the query covers at least as many cells as there are
    /// points).
    pub fn near(&self, y: DVec3, r: f64, mut f: impl FnMut(u32)) {
        let r = r + self.margin;
        let (a, b) = (y - DVec3::splat(r), y + DVec3::splat(r));
        if b.cmplt(self.lo).any() || a.cmpgt(self.hi).any() {
            return;
        }
        let (x0, x1) = (self.coord(a.x, 0), self.coord(b.x, 0));
        let (y0, y1) = (self.coord(a.y, 1), self.coord(b.y, 1));
        let (z0, z1) = (self.coord(a.z, 2), self.coord(b.z, 2));
        if (x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1) >= self.items.len() {
            // More cells than points: listing every point is cheaper.
            self.items.iter().for_each(|&i| f(i));
            return;
        }
        for z in z0..=z1 {
            for yy in y0..=y1 {
                let row = (z * self.n[1] + yy) * self.n[0];
                let (s, e) = (self.start[row + x0], self.start[row + x1 + 1]);
                for &i in &self.items[s as usize..e as usize] {
                    f(i);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::SmallRng;
    use rand::{Rng, SeedableRng};

    #[test]
    fn queries_find_every_point_within_the_radius() {
        let mut rng = SmallRng::seed_from_u64(3);
        for (m, planar, r) in [
            (200, false, 0.1),
            (50, true, 0.3),
            (100, false, 1e-12),
            (30, false, 5.0),
        ] {
            let pts: Vec<DVec3> = (0..m)
                .map(|_| {
                    let z = if planar {
                        0.0
                    } else {
                        rng.random_range(-1.0..1.0)
                    };
                    DVec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), z)
                })
                .collect();
            let g = Grid::new(&pts, r);
            assert!(g.start.len() <= (MAX_CELLS_PER_POINT * m).max(64) + 1);
            for k in 0..100 {
                // Queries at the points (exact hits) and around and outside the box.
                let y = if k < m.min(50) {
                    pts[k]
                } else {
                    DVec3::new(
                        rng.random_range(-1.5..1.5),
                        rng.random_range(-1.5..1.5),
                        0.0,
                    )
                };
                let mut got = Vec::new();
                g.near(y, r, |i| got.push(i));
                got.sort_unstable();
                let want: Vec<u32> = (0..m as u32)
                    .filter(|&i| pts[i as usize].distance(y) <= r)
                    .collect();
                assert!(
                    want.iter().all(|i| got.binary_search(i).is_ok()),
                    "{m} {r} {y}"
                );
                let mut dedup = got.clone();
                dedup.dedup();
                assert_eq!(dedup.len(), got.len());
            }
        }
    }
}
