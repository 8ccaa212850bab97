//! Validation and normalisation of input shapes.
//!
//! Policy (documented in the README):
//! - NaN/inf coordinates → [`GeometryError::NonFinite`];
//! - |coordinate| > [`MAX_COORDINATE`] → [`GeometryError::TooLarge`] (squared distances and
//!   weighted sums would overflow);
//! - a closed ring whose last vertex repeats its first → the repeat is dropped, with a warning;
//! - repeated consecutive vertices (zero-length edges) → merged into one, with a warning
//!   naming the ring and vertex;
//! - after merging, a closed ring needs 3 vertices and a polyline 2, else
//!   [`GeometryError::TooFewVertices`];
//! - no rings → [`GeometryError::Empty`]; all vertices equal → [`GeometryError::ZeroExtent`].
//!
//! Point sets ([`validate_points`]) follow the same policy for their coordinates; a point is
//! named as vertex `i` of ring 0 (input order). How many points an engine needs, and whether
//! they may coincide, is the engine's check (through the same [`check_points`]).

use crate::error::GeometryError;
use crate::shape::{PointCloud, Ring, Shape};
use serde::Serialize;

/// Largest accepted coordinate magnitude: its square (1e200) times any weight and vertex
/// count used here stays far from `f64::MAX` ≈ 1.8e308.
pub const MAX_COORDINATE: f64 = 1e100;

/// Something the validator changed, with where.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ValidationWarning {
    /// The closing vertex repeated the first one and was removed.
    ClosingVertexRemoved {
        /// Ring index.
        ring: usize,
    },
    /// Vertex `vertex` (input numbering) equalled its predecessor and was merged into it.
    DuplicateVertexMerged {
        /// Ring index.
        ring: usize,
        /// Input vertex index within the ring.
        vertex: usize,
    },
}

impl std::fmt::Display for ValidationWarning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::ClosingVertexRemoved { ring } => {
                write!(f, "ring {ring}: closing vertex repeats the first, removed")
            }
            Self::DuplicateVertexMerged { ring, vertex } => {
                write!(
                    f,
                    "ring {ring}, vertex {vertex}: repeats the previous vertex (zero-length edge), merged"
                )
            }
        }
    }
}

/// Checks a shape and returns its normalised form plus what was changed.
///
/// # Errors
/// See the module docs for the policy.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Shape, validate};
/// let s = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::X, DVec2::ONE, DVec2::ZERO]);
/// let (clean, warnings) = validate(&s).unwrap();
/// assert_eq!(clean.vertex_count(), 3);
/// assert_eq!(warnings.len(), 2);
/// ```
pub fn validate(shape: &Shape) -> Result<(Shape, Vec<ValidationWarning>), GeometryError> {
    if shape.rings.is_empty() {
        return Err(GeometryError::Empty);
    }
    let mut warnings = Vec::new();
    let mut rings = Vec::with_capacity(shape.rings.len());
    for (r, ring) in shape.rings.iter().enumerate() {
        for (j, p) in ring.points.iter().enumerate() {
            if !p.is_finite() {
                return Err(GeometryError::NonFinite { ring: r, vertex: j });
            }
            let m = p.abs().max_element();
            if m > MAX_COORDINATE {
                return Err(GeometryError::TooLarge {
                    ring: r,
                    vertex: j,
                    value: m,
                    limit: MAX_COORDINATE,
                });
            }
        }
        let mut pts = Vec::with_capacity(ring.len());
        for (j, &p) in ring.points.iter().enumerate() {
            if pts.last() == Some(&p) {
                warnings.push(ValidationWarning::DuplicateVertexMerged { ring: r, vertex: j });
            } else {
                pts.push(p);
            }
        }
        if ring.closed {
            while pts.len() > 1 && pts.first() == pts.last() {
                pts.pop();
                warnings.push(ValidationWarning::ClosingVertexRemoved { ring: r });
            }
        }
        let (min, what) = if ring.closed {
            (3, "closed ring")
        } else {
            (2, "polyline")
        };
        if pts.len() < min {
            return Err(GeometryError::TooFewVertices {
                ring: r,
                count: pts.len(),
                min,
                what,
            });
        }
        rings.push(Ring {
            points: pts,
            closed: ring.closed,
        });
    }
    let out = Shape::new(rings);
    if out.bbox().is_some_and(|b| b.size() == glam::DVec2::ZERO) {
        return Err(GeometryError::ZeroExtent);
    }
    Ok((out, warnings))
}

/// Checks a point set's coordinates: every one finite and at most [`MAX_COORDINATE`] in
/// magnitude, at least one point, and one label per point when the set is labelled. Points
/// are never merged or reordered.
///
/// # Errors
/// [`GeometryError::NonFinite`] or [`GeometryError::TooLarge`] naming the first bad point
/// (as vertex `i` of ring 0), [`GeometryError::Empty`] for no points,
/// [`GeometryError::LabelCount`] when the labels do not match the points.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{GeometryError, PointCloud, validate_points};
/// assert!(validate_points(&PointCloud::planar([DVec2::ZERO, DVec2::X])).is_ok());
/// let huge = PointCloud::planar([DVec2::ZERO, DVec2::new(1e200, 0.0)]);
/// assert!(matches!(validate_points(&huge), Err(GeometryError::TooLarge { vertex: 1, .. })));
/// let short = PointCloud::planar([DVec2::ZERO, DVec2::X]).with_labels(["a"]);
/// assert!(matches!(validate_points(&short), Err(GeometryError::LabelCount { labels: 1, points: 2 })));
/// ```
pub fn validate_points(cloud: &PointCloud) -> Result<(), GeometryError> {
    check_points(
        cloud.points.iter().map(|p| p.as_ref().as_slice()),
        1,
        "point set",
    )?;
    check_labels(cloud)
}

/// A labelled set has one label per point ([`GeometryError::LabelCount`]).
pub(crate) fn check_labels(cloud: &PointCloud) -> Result<(), GeometryError> {
    match &cloud.labels {
        Some(l) if l.len() != cloud.points.len() => Err(GeometryError::LabelCount {
            labels: l.len(),
            points: cloud.points.len(),
        }),
        _ => Ok(()),
    }
}

/// The point-set policy of [`validate_points`] for any point type, with the number of points
/// `min` the caller needs (`what` names the input in the error): the first non-finite or too
/// large coordinate, then no points ([`GeometryError::Empty`]), then fewer than `min`
/// ([`GeometryError::TooFewVertices`]). Returns the number of points.
pub(crate) fn check_points<'a>(
    points: impl IntoIterator<Item = &'a [f64]>,
    min: usize,
    what: &'static str,
) -> Result<usize, GeometryError> {
    let mut count = 0;
    for (i, p) in points.into_iter().enumerate() {
        if p.iter().any(|v| !v.is_finite()) {
            return Err(GeometryError::NonFinite { ring: 0, vertex: i });
        }
        let m = p.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        if m > MAX_COORDINATE {
            return Err(GeometryError::TooLarge {
                ring: 0,
                vertex: i,
                value: m,
                limit: MAX_COORDINATE,
            });
        }
        count += 1;
    }
    if count == 0 {
        return Err(GeometryError::Empty);
    }
    if count < min {
        return Err(GeometryError::TooFewVertices {
            ring: 0,
            count,
            min,
            what,
        });
    }
    Ok(count)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn rejects_bad_coordinates_with_position() {
        let s = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::new(f64::NAN, 0.0)]);
        assert_eq!(
            validate(&s).unwrap_err(),
            GeometryError::NonFinite { ring: 0, vertex: 2 }
        );
        let s = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::new(1e101, 0.0)]);
        assert!(matches!(
            validate(&s).unwrap_err(),
            GeometryError::TooLarge { vertex: 2, .. }
        ));
    }

    #[test]
    fn too_few_and_empty() {
        let s = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::ZERO]);
        assert!(matches!(
            validate(&s).unwrap_err(),
            GeometryError::TooFewVertices { count: 2, .. }
        ));
        assert_eq!(
            validate(&Shape::default()).unwrap_err(),
            GeometryError::Empty
        );
        let s = Shape::new(vec![Ring::open(vec![DVec2::ONE, DVec2::ONE])]);
        assert!(matches!(
            validate(&s).unwrap_err(),
            GeometryError::TooFewVertices { count: 1, .. }
        ));
    }
}
