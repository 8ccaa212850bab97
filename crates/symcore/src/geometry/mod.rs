//! Geometry helpers the engines share: bounding boxes, area and centroid, the minimum
//! enclosing circle, reflections and self-intersection detection.

mod intersect;
mod mec;
mod transform;
mod validity;

pub use intersect::{Crossing, self_intersections};
pub use mec::{Circle, min_enclosing_circle};
pub use transform::reflect_across_line;
#[cfg(test)]
pub use transform::rotate_about;
pub use validity::{
    Nesting, ValidityReport, Violation, ViolationKind, check_edges, is_valid, validate_polygon,
    validate_polygon_against,
};

use crate::shape::{Ring, Shape};
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BBox {
    /// Lower-left corner.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
}

impl BBox {
    /// The box of a set of points, or `None` if it is empty.
    pub fn of(points: impl IntoIterator<Item = DVec2>) -> Option<BBox> {
        let mut it = points.into_iter();
        let first = it.next()?;
        let mut b = BBox {
            min: first,
            max: first,
        };
        for p in it {
            b.min = b.min.min(p);
            b.max = b.max.max(p);
        }
        Some(b)
    }

    /// Width and height.
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }

    /// Centre of the box.
    pub fn center(&self) -> DVec2 {
        0.5 * (self.min + self.max)
    }
}

impl Shape {
    /// Bounding box of all vertices, `None` for an empty shape.
    pub fn bbox(&self) -> Option<BBox> {
        BBox::of(self.vertices())
    }

    /// For each ring, whether it is a hole: its first vertex lies inside an odd number of the
    /// other closed rings (even-odd nesting). Open rings are never holes.
    pub fn hole_flags(&self) -> Vec<bool> {
        self.rings
            .iter()
            .enumerate()
            .map(|(i, ring)| {
                if !ring.closed || ring.is_empty() {
                    return false;
                }
                let p = ring.points[0];
                let depth = self
                    .rings
                    .iter()
                    .enumerate()
                    .filter(|&(j, other)| j != i && other.closed && point_in_ring(p, other))
                    .count();
                depth % 2 == 1
            })
            .collect()
    }

    /// Filled area under the even-odd rule: outer rings count positive, holes negative,
    /// whatever their orientation. Open rings contribute nothing.
    pub fn area(&self) -> f64 {
        let holes = self.hole_flags();
        self.rings
            .iter()
            .zip(holes)
            .map(|(r, hole)| {
                if hole {
                    -r.signed_area().abs()
                } else {
                    r.signed_area().abs()
                }
            })
            .sum()
    }

    /// Area centroid under the even-odd rule; falls back to the vertex mean when the area
    /// is zero (open polylines, degenerate rings). `None` for an empty shape.
    pub fn centroid(&self) -> Option<DVec2> {
        let n = self.vertex_count();
        if n == 0 {
            return None;
        }
        let holes = self.hole_flags();
        let mut area = 0.0;
        let mut moment = DVec2::ZERO;
        for (ring, hole) in self.rings.iter().zip(holes) {
            let (a, c) = ring_area_centroid(ring);
            let sign = if (a < 0.0) != hole { -1.0 } else { 1.0 };
            area += sign * a;
            moment += sign * a * c;
        }
        let scale = self.bbox().map(|b| b.size().length()).unwrap_or(0.0);
        if area.abs() > 1e-12 * scale * scale && area.is_finite() {
            Some(moment / area)
        } else {
            Some(self.vertices().sum::<DVec2>() / n as f64)
        }
    }
}

/// Signed area and area centroid of one closed ring (relative to its first vertex for
/// accuracy far from the origin).
fn ring_area_centroid(ring: &Ring) -> (f64, DVec2) {
    if !ring.closed || ring.len() < 3 {
        return (0.0, DVec2::ZERO);
    }
    let o = ring.points[0];
    let mut twice = 0.0;
    let mut c = DVec2::ZERO;
    for w in ring.points.windows(2) {
        let (p, q) = (w[0] - o, w[1] - o);
        let cross = p.perp_dot(q);
        twice += cross;
        c += (p + q) * cross;
    }
    if twice == 0.0 {
        return (0.0, o);
    }
    (0.5 * twice, o + c / (3.0 * twice))
}

/// Even-odd point-in-polygon test against one ring (boundary points may go either way).
pub fn point_in_ring(p: DVec2, ring: &Ring) -> bool {
    let pts = &ring.points;
    let n = pts.len();
    if n < 3 {
        return false;
    }
    let mut inside = false;
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (pts[i], pts[j]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

/// Interior angle γ at vertex `v` between its neighbours `a` and `b`, in radians `[0, π]`:
/// `acos` of the normalised dot product of `(a − v)` and `(b − v)`, cosine clamped to
/// `[−1, 1]`. A straight vertex has γ = π; a zero-length arm gives π (treated as straight).
pub fn vertex_angle(a: DVec2, v: DVec2, b: DVec2) -> f64 {
    let (u, w) = (a - v, b - v);
    let denom = u.length() * w.length();
    if denom == 0.0 || !denom.is_finite() {
        return std::f64::consts::PI;
    }
    (u.dot(w) / denom).clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Ring {
        Ring::closed(vec![
            DVec2::new(x0, y0),
            DVec2::new(x1, y0),
            DVec2::new(x1, y1),
            DVec2::new(x0, y1),
        ])
    }

    #[test]
    fn area_and_centroid_with_a_hole_of_either_orientation() {
        let outer = rect(0.0, 0.0, 4.0, 4.0);
        for hole in [rect(1.0, 1.0, 2.0, 2.0), {
            let mut h = rect(1.0, 1.0, 2.0, 2.0);
            h.points.reverse();
            h
        }] {
            let s = Shape::new(vec![outer.clone(), hole]);
            assert_eq!(s.hole_flags(), vec![false, true]);
            assert!((s.area() - 15.0).abs() < 1e-12);
            let c = s.centroid().unwrap();
            // (16·(2,2) − 1·(1.5,1.5)) / 15
            let expect = (DVec2::splat(32.0) - DVec2::splat(1.5)) / 15.0;
            assert!((c - expect).length() < 1e-12, "{c}");
        }
    }

    #[test]
    fn centroid_of_polyline_is_vertex_mean() {
        let s = Shape::new(vec![Ring::open(vec![DVec2::ZERO, DVec2::new(2.0, 0.0)])]);
        assert_eq!(s.centroid(), Some(DVec2::new(1.0, 0.0)));
        assert_eq!(Shape::default().centroid(), None);
    }

    #[test]
    fn vertex_angles() {
        let pi = std::f64::consts::PI;
        assert!((vertex_angle(DVec2::X, DVec2::ZERO, DVec2::Y) - pi / 2.0).abs() < 1e-15);
        assert!((vertex_angle(-DVec2::X, DVec2::ZERO, DVec2::X) - pi).abs() < 1e-15);
        assert_eq!(vertex_angle(DVec2::ZERO, DVec2::ZERO, DVec2::X), pi);
    }
}
