//! Shapes with several rings (or open polylines): the symmetries common to all rings.
//!
//! A symmetry of the shape maps rings to rings and edges to edges. The vertices of all
//! rings form a point set whose symmetry group contains the shape's, so the point-set
//! search of [`super::points2d`] runs on all vertices with one extra test on every candidate
//! generator: its vertex permutation must map each edge `{a, b}` onto an edge. A facade whose
//! windows break the mirror fails that test (or already the point-set test) and comes out
//! C₁; a rosette of congruent petals is found with its petals permuted.

use super::group::Found;
use super::points2d;
use crate::shape::Shape;
use glam::DVec3;

/// `next[i]`: the vertex after global vertex `i` in its ring (`None` at the end of an open
/// polyline).
pub fn next_vertex(shape: &Shape) -> Vec<Option<u32>> {
    let mut next = Vec::with_capacity(shape.vertex_count());
    let mut base = 0usize;
    for ring in &shape.rings {
        let n = ring.len();
        for j in 0..n {
            let (_, nx) = ring.neighbours(j);
            next.push(nx.map(|x| (base + x) as u32));
        }
        base += n;
    }
    next
}

/// Whether `perm` maps every edge onto an edge.
pub fn preserves_edges(next: &[Option<u32>], perm: &[u32]) -> bool {
    let is_edge = |a: u32, b: u32| {
        next.get(a as usize).copied().flatten() == Some(b)
            || next.get(b as usize).copied().flatten() == Some(a)
    };
    next.iter().enumerate().all(|(i, nx)| match nx {
        Some(j) => match (perm.get(i), perm.get(*j as usize)) {
            (Some(&a), Some(&b)) => is_edge(a, b),
            _ => false,
        },
        None => true,
    })
}

/// The group of a whole shape (`local` = all vertices minus the vertex mean).
pub fn detect(shape: &Shape, local: &[DVec3], tol: f64, angle_tol: f64) -> Found {
    let next = next_vertex(shape);
    let rings = points2d::split_rings(local, tol, false, None);
    points2d::search(local, &rings, tol, angle_tol, &|perm| {
        preserves_edges(&next, perm)
    })
}
