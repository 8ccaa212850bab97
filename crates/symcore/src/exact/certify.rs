//! Certifying one given mirror of a shape, for engines that produce symmetric output
//! (symmetrization) and want an independent check.

use crate::error::{Error, GeometryError, OptionError};
use crate::geometry::reflect_across_line;
use crate::shape::Shape;
use glam::DVec2;
use serde::Serialize;
use std::collections::HashMap;

/// The verdict of [`certify_mirror`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MirrorCertificate {
    /// Whether the mirror maps every vertex within the tolerance onto a vertex, bijectively,
    /// and every edge onto an edge.
    pub holds: bool,
    /// `permutation[i]` = the vertex that vertex `i` maps to (global numbering); empty when
    /// some vertex has no image within the tolerance.
    pub permutation: Vec<usize>,
    /// Largest distance from a reflected vertex to the nearest vertex found near it (∞ when
    /// no vertex at all lies in the grid cells around some reflected vertex).
    pub max_residual: f64,
}

/// Checks whether the line through `point` along `direction` is a mirror of `shape` within
/// the absolute tolerance `tol_abs`: each vertex, reflected, must land within `tol_abs` of a
/// vertex (the nearest is taken, ties by index), the map must be a bijection, and it must map
/// edges onto edges. Expected O(n) with a grid of cell size ≥ `tol_abs`.
///
/// # Errors
/// [`Error::Option`] for a zero/non-finite line or `tol_abs` not finite and > 0;
/// [`Error::Geometry`] for an invalid shape (as [`crate::validate::validate`]).
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Shape, certify_mirror};
/// let kite = Shape::polygon(vec![
///     DVec2::new(0.0, 2.0), DVec2::new(-1.0, 0.0), DVec2::new(0.0, -1.0), DVec2::new(1.0, 0.0),
/// ]);
/// let c = certify_mirror(&kite, DVec2::ZERO, DVec2::Y, 1e-9).unwrap();
/// assert!(c.holds);
/// assert_eq!(c.permutation, vec![0, 3, 2, 1]);
/// assert!(!certify_mirror(&kite, DVec2::ZERO, DVec2::X, 1e-9).unwrap().holds);
/// ```
pub fn certify_mirror(
    shape: &Shape,
    point: DVec2,
    direction: DVec2,
    tol_abs: f64,
) -> Result<MirrorCertificate, Error> {
    if !(tol_abs.is_finite() && tol_abs > 0.0) {
        return Err(OptionError::new("tol_abs", tol_abs, "must be finite and > 0").into());
    }
    let map = point
        .is_finite()
        .then(|| reflect_across_line(point, direction))
        .flatten()
        .ok_or_else(|| {
            Error::from(OptionError::new(
                "mirror",
                format!("{point} + t·{direction}"),
                "the line needs a finite point and a non-zero finite direction",
            ))
        })?;
    crate::validate::validate(shape)?;
    let pts: Vec<DVec2> = shape.vertices().collect();
    let n = pts.len();
    let bbox = shape.bbox().ok_or(GeometryError::Empty)?;
    let extent = bbox.size().max_element().max(f64::MIN_POSITIVE);
    // Cells at least tol wide, so all vertices within tol of a point are in its 3×3 block;
    // and about √n per side, so cells hold O(1) vertices on average.
    let cell = tol_abs.max(extent / (n as f64).sqrt().max(1.0));
    let key = |p: DVec2| {
        let q = (p - bbox.min) / cell;
        (q.x.floor() as i64, q.y.floor() as i64)
    };
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, &p) in pts.iter().enumerate() {
        grid.entry(key(p)).or_default().push(i);
    }
    let mut perm = Vec::with_capacity(n);
    let mut max_residual = 0.0f64;
    let mut complete = true;
    for &p in &pts {
        let x = map.transform_point2(p);
        let (cx, cy) = key(x);
        let mut best: Option<(f64, usize)> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                let Some(ids) = grid.get(&(cx.saturating_add(dx), cy.saturating_add(dy))) else {
                    continue;
                };
                for &j in ids {
                    let d = x.distance(pts[j]);
                    if best.is_none_or(|(bd, bj)| d < bd || (d == bd && j < bj)) {
                        best = Some((d, j));
                    }
                }
            }
        }
        match best {
            Some((d, j)) if d <= tol_abs => {
                max_residual = max_residual.max(d);
                perm.push(j);
            }
            Some((d, _)) => {
                max_residual = max_residual.max(d);
                complete = false;
            }
            None => {
                max_residual = f64::INFINITY;
                complete = false;
            }
        }
    }
    if !complete {
        return Ok(MirrorCertificate {
            holds: false,
            permutation: Vec::new(),
            max_residual,
        });
    }
    let mut hit = vec![false; n];
    let bijective = perm.iter().all(|&j| !std::mem::replace(&mut hit[j], true));
    let next = super::multiring::next_vertex(shape);
    let perm32: Vec<u32> = perm.iter().map(|&j| j as u32).collect();
    let holds = bijective && super::multiring::preserves_edges(&next, &perm32);
    Ok(MirrorCertificate {
        holds,
        permutation: perm,
        max_residual,
    })
}
