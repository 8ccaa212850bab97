//! The shape model: an ordered list of rings of 2D vertices, and 2D/3D point clouds.
//!
//! The vertex and edge numbering every report uses is documented on [`Shape`].

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// One polygon ring (closed) or polyline (open) of 2D vertices.
///
/// A closed ring does not repeat its first vertex at the end; readers normalise that away.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ring {
    /// The vertices in order.
    pub points: Vec<DVec2>,
    /// `true` for a closed polygon ring, `false` for an open polyline.
    pub closed: bool,
}

impl Ring {
    /// A closed polygon ring.
    pub fn closed(points: Vec<DVec2>) -> Self {
        Self {
            points,
            closed: true,
        }
    }

    /// An open polyline.
    pub fn open(points: Vec<DVec2>) -> Self {
        Self {
            points,
            closed: false,
        }
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the ring has no vertices.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Number of edges: `n` for a closed ring of `n ≥ 2` vertices, `n − 1` for an open one.
    pub fn edge_count(&self) -> usize {
        let n = self.points.len();
        match (self.closed, n) {
            (_, 0 | 1) => 0,
            (true, _) => n,
            (false, _) => n - 1,
        }
    }

    /// Local vertex indices `(k, k + 1)` of local edge `k` (cyclic on closed rings).
    pub fn edge_vertices(&self, k: usize) -> (usize, usize) {
        (k, (k + 1) % self.points.len())
    }

    /// Endpoints of local edge `k`.
    pub fn edge(&self, k: usize) -> (DVec2, DVec2) {
        let (a, b) = self.edge_vertices(k);
        (self.points[a], self.points[b])
    }

    /// Signed area (shoelace); positive for counter-clockwise rings. Zero for open rings.
    pub fn signed_area(&self) -> f64 {
        if !self.closed || self.points.len() < 3 {
            return 0.0;
        }
        let o = self.points[0];
        let mut twice = 0.0;
        for w in self.points.windows(2) {
            twice += (w[0] - o).perp_dot(w[1] - o);
        }
        0.5 * twice
    }

    /// The local indices of the ring neighbours `(previous, next)` of vertex `j`;
    /// `None` stands for a missing neighbour at the ends of an open polyline.
    pub fn neighbours(&self, j: usize) -> (Option<usize>, Option<usize>) {
        let n = self.points.len();
        if self.closed {
            ((j + n - 1).checked_rem(n), (j + 1).checked_rem(n))
        } else {
            (j.checked_sub(1), (j + 1 < n).then_some(j + 1))
        }
    }
}

/// A global edge, as yielded by [`Shape::edges`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// Global edge id (see the module docs).
    pub id: usize,
    /// Ring index.
    pub ring: usize,
    /// Local edge index within the ring.
    pub local: usize,
    /// Global vertex id of the start vertex (local vertex `local`).
    pub start: usize,
    /// Global vertex id of the end vertex (local vertex `local + 1`, cyclic).
    pub end: usize,
    /// Start point.
    pub a: DVec2,
    /// End point.
    pub b: DVec2,
}

impl Edge {
    /// Euclidean length.
    pub fn length(&self) -> f64 {
        self.a.distance(self.b)
    }
}

/// An ordered list of rings: a polygon with holes, several polygons, polylines, or a mix.
///
/// # Numbering
/// Every report speaks of vertices and edges by a *global* index that is stable for a given
/// input:
/// - **vertices** are numbered ring by ring, in ring order, then in vertex order within the
///   ring: vertex `j` of ring `r` has global id `Σ_{q<r} len(q) + j`;
/// - **edges** likewise: edge `k` of ring `r` joins vertex `k` and vertex `k + 1` of that ring
///   (cyclically for a closed ring, so a closed ring of `n` vertices has `n` edges and an open
///   polyline `n − 1`), and has global id `Σ_{q<r} edges(q) + k`.
///
/// This is the numbering of the paper's data (OBJ faces in file order) and of
/// `../shared/anchors/miqp/reference.jsonl`.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Ring, Shape};
/// let square = Ring::closed(vec![DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y]);
/// let stroke = Ring::open(vec![DVec2::new(3.0, 0.0), DVec2::new(4.0, 0.0)]);
/// let shape = Shape::new(vec![square, stroke]);
/// assert_eq!((shape.vertex_count(), shape.edge_count()), (6, 5));
/// let last = shape.edges().last().unwrap();
/// assert_eq!((last.id, last.ring, last.start, last.end), (4, 1, 4, 5));
/// assert_eq!(shape.area(), 1.0);
/// ```
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Shape {
    /// The rings, in input order.
    pub rings: Vec<Ring>,
}

impl Shape {
    /// A shape from rings.
    pub fn new(rings: Vec<Ring>) -> Self {
        Self { rings }
    }

    /// A shape made of one closed ring.
    pub fn polygon(points: Vec<DVec2>) -> Self {
        Self::new(vec![Ring::closed(points)])
    }

    /// Total number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.rings.iter().map(Ring::len).sum()
    }

    /// Total number of edges.
    pub fn edge_count(&self) -> usize {
        self.rings.iter().map(Ring::edge_count).sum()
    }

    /// All vertices in global order.
    pub fn vertices(&self) -> impl Iterator<Item = DVec2> + '_ {
        self.rings.iter().flat_map(|r| r.points.iter().copied())
    }

    /// Global id of the first vertex of each ring, plus the total at the end
    /// (so ring `r` owns ids `offsets[r]..offsets[r + 1]`).
    pub fn vertex_offsets(&self) -> Vec<usize> {
        let mut out = Vec::with_capacity(self.rings.len() + 1);
        let mut acc = 0;
        out.push(0);
        for r in &self.rings {
            acc += r.len();
            out.push(acc);
        }
        out
    }

    /// `(ring, local index)` of a global vertex id, or `None` if out of range.
    pub fn locate_vertex(&self, id: usize) -> Option<(usize, usize)> {
        let mut rest = id;
        for (r, ring) in self.rings.iter().enumerate() {
            if rest < ring.len() {
                return Some((r, rest));
            }
            rest -= ring.len();
        }
        None
    }

    /// Vertex by global id.
    pub fn vertex(&self, id: usize) -> Option<DVec2> {
        self.locate_vertex(id).map(|(r, j)| self.rings[r].points[j])
    }

    /// All edges in global order.
    pub fn edges(&self) -> impl Iterator<Item = Edge> + '_ {
        let mut vertex_base = 0;
        let mut edge_base = 0;
        self.rings.iter().enumerate().flat_map(move |(r, ring)| {
            let vb = vertex_base;
            let eb = edge_base;
            vertex_base += ring.len();
            edge_base += ring.edge_count();
            (0..ring.edge_count()).map(move |k| {
                let (i, j) = ring.edge_vertices(k);
                Edge {
                    id: eb + k,
                    ring: r,
                    local: k,
                    start: vb + i,
                    end: vb + j,
                    a: ring.points[i],
                    b: ring.points[j],
                }
            })
        })
    }

    /// Replace every vertex by `f(vertex)`, keeping the structure.
    pub fn map_points(&self, mut f: impl FnMut(DVec2) -> DVec2) -> Shape {
        Shape {
            rings: self
                .rings
                .iter()
                .map(|r| Ring {
                    points: r.points.iter().map(|&p| f(p)).collect(),
                    closed: r.closed,
                })
                .collect(),
        }
    }

    /// A copy with vertex positions taken from `positions` in global order.
    /// Returns `None` if the length does not match [`Shape::vertex_count`].
    pub fn with_positions(&self, positions: &[DVec2]) -> Option<Shape> {
        if positions.len() != self.vertex_count() {
            return None;
        }
        let mut it = positions.iter().copied();
        Some(self.map_points(|_| it.next().unwrap_or_default()))
    }
}

/// Dimension of a point cloud.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Dim {
    /// Planar points (z is 0).
    Two,
    /// Spatial points.
    Three,
}

/// A 2D or 3D point set; 2D points have `z = 0`. Points may carry labels (element symbols,
/// feature types, any string): every symmetry, exact and approximate, maps a point only onto
/// a point with the same label.
///
/// # Examples
/// ```
/// use glam::DVec3;
/// use symcore::PointCloud;
/// let co = PointCloud::spatial(vec![DVec3::ZERO, DVec3::new(0.0, 0.0, 1.128)])
///     .with_labels(["C", "O"]);
/// assert_eq!(co.label(1), Some("O"));
/// assert_eq!(co.label_ids(), Some(vec![0, 1])); // ids in sorted label order
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PointCloud {
    /// Whether the set is planar or spatial.
    pub dim: Dim,
    /// The points (z = 0 for planar sets).
    pub points: Vec<DVec3>,
    /// One label per point, or `None` for an unlabelled set ([`crate::validate_points`]
    /// checks that there is one per point).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub labels: Option<Vec<String>>,
}

impl PointCloud {
    /// A planar set.
    pub fn planar(points: impl IntoIterator<Item = DVec2>) -> Self {
        Self {
            dim: Dim::Two,
            points: points.into_iter().map(|p| p.extend(0.0)).collect(),
            labels: None,
        }
    }

    /// A spatial set.
    pub fn spatial(points: Vec<DVec3>) -> Self {
        Self {
            dim: Dim::Three,
            points,
            labels: None,
        }
    }

    /// The same set with these labels, one per point.
    pub fn with_labels<S: Into<String>>(mut self, labels: impl IntoIterator<Item = S>) -> Self {
        self.labels = Some(labels.into_iter().map(Into::into).collect());
        self
    }

    /// The label of point `i` (`None` for an unlabelled set or an index out of range).
    pub fn label(&self, i: usize) -> Option<&str> {
        self.labels.as_ref()?.get(i).map(String::as_str)
    }

    /// The labels interned as small integers, one per point: equal labels get equal ids,
    /// numbered in sorted label order (so the ids do not depend on the point order).
    /// `None` for an unlabelled set.
    pub fn label_ids(&self) -> Option<Vec<u32>> {
        let labels = self.labels.as_ref()?;
        let mut distinct: Vec<&str> = labels.iter().map(String::as_str).collect();
        distinct.sort_unstable();
        distinct.dedup();
        Some(
            labels
                .iter()
                .map(|l| distinct.binary_search(&l.as_str()).unwrap_or(0) as u32)
                .collect(),
        )
    }

    /// The vertices of a shape as a planar set (global vertex order).
    pub fn from_shape(shape: &Shape) -> Self {
        Self::planar(shape.vertices())
    }

    /// The points projected to the plane (drops z).
    pub fn points_2d(&self) -> Vec<DVec2> {
        self.points.iter().map(|p| p.truncate()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Ring {
        Ring::closed(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ])
    }

    #[test]
    fn edge_numbering_is_ring_then_vertex_order() {
        let shape = Shape::new(vec![
            square(),
            Ring::open(vec![DVec2::ZERO, DVec2::X, DVec2::Y]),
        ]);
        let edges: Vec<_> = shape.edges().collect();
        assert_eq!(edges.len(), 6);
        assert_eq!(shape.edge_count(), 6);
        assert_eq!((edges[3].start, edges[3].end), (3, 0));
        assert_eq!(
            (edges[4].id, edges[4].ring, edges[4].start, edges[4].end),
            (4, 1, 4, 5)
        );
        assert_eq!((edges[5].start, edges[5].end), (5, 6));
        assert_eq!(shape.locate_vertex(5), Some((1, 1)));
        assert_eq!(shape.locate_vertex(7), None);
    }

    #[test]
    fn signed_area_and_neighbours() {
        let r = square();
        assert_eq!(r.signed_area(), 1.0);
        assert_eq!(r.neighbours(0), (Some(3), Some(1)));
        let open = Ring::open(vec![DVec2::ZERO, DVec2::X]);
        assert_eq!(open.neighbours(0), (None, Some(1)));
        assert_eq!(open.neighbours(1), (Some(0), None));
        assert_eq!(open.signed_area(), 0.0);
    }
}
