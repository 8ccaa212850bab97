//! Exact polygon validity: is a shape a valid polygon (every ring simple, no two rings
//! touching or crossing, rings nested as in a reference), and if not, which edges and what
//! kind of fault.
//!
//! # What is valid
//! A shape is valid when none of these [`ViolationKind`]s occurs:
//! - two non-adjacent edges meet: a proper [`Crossing`](ViolationKind::Crossing), a
//!   [`Touch`](ViolationKind::Touch) (an endpoint of one in the interior of the other: a
//!   T-junction), [`CoincidentVertices`](ViolationKind::CoincidentVertices) (an endpoint of
//!   each at one point: two rings sharing a vertex, or a ring pinched at a vertex) or an
//!   [`Overlap`](ViolationKind::Overlap) (collinear along a segment of positive length);
//! - two adjacent edges overlap beyond their shared vertex: a zero-width
//!   [`Spike`](ViolationKind::Spike), an edge folding back over its neighbour;
//! - a closed ring has fewer than three distinct vertices or all of them on one line
//!   ([`DegenerateRing`](ViolationKind::DegenerateRing); any other zero-area ring crosses
//!   itself and is reported as such);
//! - a coordinate is NaN or infinite ([`NonFinite`](ViolationKind::NonFinite): the only
//!   kind an unusable input gets — the check never panics and never errs);
//! - against a reference nesting ([`validate_polygon_against`]): a hole left its shell
//!   ([`HoleOutsideShell`](ViolationKind::HoleOutsideShell)), a shell went inside another
//!   shell ([`ShellsOverlap`](ViolationKind::ShellsOverlap)), or another containment
//!   changed ([`NestingChanged`](ViolationKind::NestingChanged)).
//!
//! This is stricter than the OGC Simple Features rule (which shapely and geo follow): OGC
//! lets a hole touch its shell, or two holes touch, at single points; here no two rings may
//! touch at all, which is what a symmetrized output must keep.
//!
//! Holes are rings inside an odd number of others (even-odd, as [`Shape::hole_flags`]); a
//! ring's role is its position, not its orientation. Open rings (polylines) are checked for
//! meeting other edges like closed rings, but take no part in the ring and nesting checks.
//!
//! # Contracted edges
//! A zero-length edge (both endpoints equal, e.g. an edge the symmetrizer contracted) is not
//! a fault by itself, and it takes no part in the edge checks. The edges around it are
//! *adjacent*: two edges of a ring are adjacent when only zero-length edges lie between them
//! along the ring, i.e. they are consecutive once repeated consecutive vertices are merged.
//! So a contracted edge never makes its neighbours "touch", while a ring that really comes
//! back to a vertex it left is caught as coincident vertices.
//!
//! # Exactness
//! Every decision is the sign of a polynomial in the input coordinates, computed exactly
//! (a floating-point filter, then exact dyadic arithmetic; see the `predicates` submodule):
//! no false positive, no missed contact, for any finite input, including nearly degenerate
//! ones. The reported location ([`Violation::at`]) is a floating-point approximation.
//!
//! # Algorithm and cost
//! All rings are swept together by one Bentley–Ottmann sweep with exact predicates (module
//! `sweep`), which finds every pair of non-zero edges that share a point in
//! O((n + k) log n) expected time for n edges and k such pairs (k counts the ≤ n pairs of
//! neighbours at their shared vertices too). Each pair is then classified in O(1). The same
//! sweep finds the edge directly below each ring's lowest-leftmost vertex, which gives the
//! nesting tree in O(log n) per ring (a second sweep over the closed rings when there are
//! open ones). Ring checks cost O(n log n). Memory is O(n + k).
//!
//! [`check_edges`] is the cheap form for a search that moves a few vertices of a valid
//! shape: it checks only the given edges against all others in O(n·m) bounding-box tests
//! for m edges (exact predicates only on overlapping boxes) plus O(n) per ring touched.

mod dyadic;
mod predicates;
mod sweep;
mod treap;

#[cfg(test)]
mod oracle;
#[cfg(test)]
mod tests;

use crate::shape::{Edge, Shape};
use glam::DVec2;
use predicates::{Pt, XPt, cmp_xy, orient};
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;
use sweep::{Seg, sweep};

/// What is wrong; see the module docs for the rules.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ViolationKind {
    /// Two non-adjacent edges cross at a point interior to both.
    Crossing,
    /// An endpoint of one edge lies in the interior of another, non-adjacent edge.
    Touch,
    /// An endpoint of each of two non-adjacent edges lie at one point.
    CoincidentVertices,
    /// Two non-adjacent edges are collinear and share a segment of positive length.
    Overlap,
    /// Two adjacent edges overlap beyond their shared vertex (a zero-width spike).
    Spike,
    /// A closed ring has fewer than three distinct vertices, or all on one line.
    DegenerateRing,
    /// A hole is no longer inside the shell that holds it in the reference.
    HoleOutsideShell,
    /// A ring that is a shell in the reference is inside another such shell.
    ShellsOverlap,
    /// Some other containment between two rings differs from the reference.
    NestingChanged,
    /// A vertex has a NaN or infinite coordinate.
    NonFinite,
}

impl ViolationKind {
    /// The kind's name as in JSON (`"crossing"`, `"spike"`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            ViolationKind::Crossing => "crossing",
            ViolationKind::Touch => "touch",
            ViolationKind::CoincidentVertices => "coincident_vertices",
            ViolationKind::Overlap => "overlap",
            ViolationKind::Spike => "spike",
            ViolationKind::DegenerateRing => "degenerate_ring",
            ViolationKind::HoleOutsideShell => "hole_outside_shell",
            ViolationKind::ShellsOverlap => "shells_overlap",
            ViolationKind::NestingChanged => "nesting_changed",
            ViolationKind::NonFinite => "non_finite",
        }
    }

    /// Whether the kind is about a pair of edges (the first five kinds).
    pub fn is_edge_pair(self) -> bool {
        matches!(
            self,
            ViolationKind::Crossing
                | ViolationKind::Touch
                | ViolationKind::CoincidentVertices
                | ViolationKind::Overlap
                | ViolationKind::Spike
        )
    }
}

/// One fault, with the global ids (as in [`Shape::edges`] and [`Shape::vertices`]) of what
/// causes it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Violation {
    /// What is wrong.
    pub kind: ViolationKind,
    /// The edges involved, ascending: the two edges of an edge-pair kind; every edge of the
    /// ring(s) of a ring or nesting kind; the edges at the vertex of `non_finite`.
    pub edges: Vec<usize>,
    /// The vertices involved, ascending: for `touch` the endpoint lying on the other edge;
    /// for `coincident_vertices` the two coincident endpoints; for `overlap` and `spike` the
    /// endpoints lying on the other edge; for `non_finite` the vertex; else empty.
    pub vertices: Vec<usize>,
    /// The rings involved, ascending (for nesting kinds: the contained ring and the other).
    pub rings: Vec<usize>,
    /// Where, approximately (a crossing's point is rounded; `None` for non-finite input).
    pub at: Option<DVec2>,
}

impl Violation {
    /// Whether the violation involves edge `e`.
    pub fn involves_edge(&self, e: usize) -> bool {
        self.edges.binary_search(&e).is_ok()
    }
}

/// The containment forest of a shape's closed rings: which ring directly contains which.
///
/// Computed only for shapes whose rings are simple and pairwise disjoint (then containment
/// is well defined); holes are the rings at odd depth.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Nesting {
    /// For each ring, the ring directly containing it (`None` at the top level and for
    /// open rings).
    pub parent: Vec<Option<usize>>,
}

impl Nesting {
    /// Depth of ring `r`: the number of rings containing it (0 for unknown rings).
    pub fn depth(&self, r: usize) -> usize {
        self.ancestors(r).len()
    }

    /// Whether ring `r` is a hole (odd depth).
    pub fn is_hole(&self, r: usize) -> bool {
        self.depth(r) % 2 == 1
    }

    /// The rings containing ring `r`, innermost first.
    pub fn ancestors(&self, r: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut cur = self.parent.get(r).copied().flatten();
        while let Some(p) = cur {
            // A forest built by this module has no cycle; the bound only guards a
            // hand-made one.
            if out.len() > self.parent.len() {
                break;
            }
            out.push(p);
            cur = self.parent.get(p).copied().flatten();
        }
        out
    }
}

/// The result of a validity check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidityReport {
    /// Every violation, sorted by kind, then edges.
    pub violations: Vec<Violation>,
    /// The nesting of the rings, when there is no other violation (else `None`).
    pub nesting: Option<Nesting>,
    /// The number of pairs of non-zero edges that share a point, including neighbours at
    /// their shared vertex (the k of the sweep's cost).
    pub meeting_pairs: usize,
}

impl ValidityReport {
    /// No violation.
    pub fn is_valid(&self) -> bool {
        self.violations.is_empty()
    }

    /// Every edge that takes part in some violation, ascending.
    pub fn edges(&self) -> Vec<usize> {
        let mut out: Vec<usize> = self
            .violations
            .iter()
            .flat_map(|v| v.edges.iter().copied())
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The number of violations of one kind.
    pub fn count(&self, kind: ViolationKind) -> usize {
        self.violations.iter().filter(|v| v.kind == kind).count()
    }
}

/// Checks a shape: simple rings, no two rings meeting, no degenerate ring, finite
/// coordinates. Without a reference, nesting is computed but not judged.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Shape, ViolationKind, validate_polygon};
///
/// let bowtie = Shape::polygon(vec![
///     DVec2::new(0.0, 0.0),
///     DVec2::new(1.0, 1.0),
///     DVec2::new(1.0, 0.0),
///     DVec2::new(0.0, 1.0),
/// ]);
/// let report = validate_polygon(&bowtie);
/// assert_eq!(report.violations.len(), 1);
/// assert_eq!(report.violations[0].kind, ViolationKind::Crossing);
/// assert_eq!(report.violations[0].edges, vec![0, 2]);
///
/// // A contracted edge (vertex 1 = vertex 2) is not a fault.
/// let square = Shape::polygon(vec![
///     DVec2::new(0.0, 0.0),
///     DVec2::new(1.0, 0.0),
///     DVec2::new(1.0, 0.0),
///     DVec2::new(1.0, 1.0),
///     DVec2::new(0.0, 1.0),
/// ]);
/// assert!(validate_polygon(&square).is_valid());
/// ```
pub fn validate_polygon(shape: &Shape) -> ValidityReport {
    let topo = Topo::new(shape);
    let mut violations = topo.point_violations();
    let ring_faults = topo.ring_violations(0..shape.rings.len());
    violations.extend(ring_faults);

    let closed_only = shape.rings.iter().all(|r| r.closed);
    let queries = topo.nesting_queries();
    let query_points: Vec<DVec2> = queries.iter().map(|q| q.1).collect();
    let segs: Vec<Seg> = topo.swept.iter().map(|&e| topo.seg(e)).collect();
    let result = sweep(&segs, if closed_only { &query_points } else { &[] });
    for &(i, j) in &result.pairs {
        let (e, f) = (topo.swept[i], topo.swept[j]);
        if let Some(v) = topo.classify(e, f) {
            violations.push(v);
        }
    }
    let nesting = violations.is_empty().then(|| {
        let below = if closed_only {
            result.below
        } else {
            let closed: Vec<usize> = (0..segs.len())
                .filter(|&i| shape.rings[topo.edges[topo.swept[i]].ring].closed)
                .collect();
            let sub: Vec<Seg> = closed.iter().map(|&i| segs[i]).collect();
            sweep(&sub, &query_points)
                .below
                .into_iter()
                .map(|b| b.map(|k| closed[k]))
                .collect()
        };
        topo.nesting_from(&queries, &below)
    });
    sort_violations(&mut violations);
    ValidityReport {
        violations,
        nesting,
        meeting_pairs: result.pairs.len(),
    }
}

/// [`validate_polygon`], and the nesting must equal `reference` (typically the input's:
/// `validate_polygon(&input).nesting`). Rings without an entry in the reference count as
/// top-level shells there.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Ring, Shape, ViolationKind, validate_polygon, validate_polygon_against};
///
/// let square = |x: f64, y: f64, s: f64| {
///     Ring::closed(vec![
///         DVec2::new(x, y),
///         DVec2::new(x + s, y),
///         DVec2::new(x + s, y + s),
///         DVec2::new(x, y + s),
///     ])
/// };
/// let input = Shape::new(vec![square(0.0, 0.0, 4.0), square(1.0, 1.0, 1.0)]);
/// let reference = validate_polygon(&input).nesting.unwrap();
/// assert!(reference.is_hole(1));
/// // The hole moved out of its shell: both are simple and disjoint, but the nesting changed.
/// let moved = Shape::new(vec![square(0.0, 0.0, 4.0), square(6.0, 1.0, 1.0)]);
/// let report = validate_polygon_against(&moved, &reference);
/// assert_eq!(report.violations[0].kind, ViolationKind::HoleOutsideShell);
/// assert_eq!(report.violations[0].rings, vec![0, 1]);
/// ```
pub fn validate_polygon_against(shape: &Shape, reference: &Nesting) -> ValidityReport {
    let mut report = validate_polygon(shape);
    if let Some(found) = &report.nesting {
        let topo = Topo::new(shape);
        let mut v = Vec::new();
        for i in 0..shape.rings.len() {
            if !shape.rings[i].closed {
                continue;
            }
            let now = found.ancestors(i);
            let before = reference.ancestors(i);
            for &j in before.iter().filter(|j| !now.contains(j)) {
                v.push(topo.nesting_violation(i, j, false, reference));
            }
            for &j in now.iter().filter(|j| !before.contains(j)) {
                v.push(topo.nesting_violation(i, j, true, reference));
            }
        }
        sort_violations(&mut v);
        report.violations = v;
    }
    report
}

/// Whether [`validate_polygon`] finds no violation.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Shape, is_valid};
///
/// let tri = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::Y]);
/// assert!(is_valid(&tri));
/// let flat = Shape::polygon(vec![DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)]);
/// assert!(!is_valid(&flat));
/// ```
pub fn is_valid(shape: &Shape) -> bool {
    validate_polygon(shape).is_valid()
}

/// The violations that involve at least one of `edges` (global ids; unknown ids are
/// ignored): edge-pair kinds with one of them, and ring kinds of the rings they belong to;
/// nesting against `reference` for those rings when nothing else is found.
///
/// For a search that moves a few vertices of a valid shape: pass every edge with a moved
/// endpoint. If `shape` differs from a shape that passed [`validate_polygon_against`] only
/// in the endpoints of `edges`, it is valid exactly when this returns nothing, and what it
/// returns is what the full check would. Cost: O(n·m) bounding-box tests for m given edges among n, exact predicates on
/// the overlapping ones, plus O(n) point-in-ring work per ring touched.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{Shape, ViolationKind, check_edges};
///
/// // A square whose vertex 2 was moved across edge 0.
/// let s = Shape::polygon(vec![
///     DVec2::new(0.0, 0.0),
///     DVec2::new(2.0, 0.0),
///     DVec2::new(1.0, -1.0),
///     DVec2::new(0.0, 2.0),
/// ]);
/// let v = check_edges(&s, &[1, 2], None);
/// assert_eq!(v.len(), 1);
/// assert_eq!(v[0].kind, ViolationKind::Crossing);
/// assert_eq!(v[0].edges, vec![0, 2]);
/// ```
pub fn check_edges(shape: &Shape, edges: &[usize], reference: Option<&Nesting>) -> Vec<Violation> {
    let topo = Topo::new(shape);
    let mut query: Vec<usize> = edges
        .iter()
        .copied()
        .filter(|&e| e < topo.edges.len())
        .collect();
    query.sort_unstable();
    query.dedup();
    let mut rings: Vec<usize> = query.iter().map(|&e| topo.edges[e].ring).collect();
    rings.dedup();
    let mut out: Vec<Violation> = topo
        .point_violations()
        .into_iter()
        .filter(|v| rings.contains(&v.rings[0]))
        .collect();
    out.extend(topo.ring_violations(rings.iter().copied()));
    let in_query = |e: usize| query.binary_search(&e).is_ok();
    for &e in query.iter().filter(|&&e| topo.swept_rank[e].is_some()) {
        let (lo, hi) = topo.bbox(e);
        for &f in &topo.swept {
            if f == e || (in_query(f) && f < e) {
                continue;
            }
            let (flo, fhi) = topo.bbox(f);
            if flo.x > hi.x || fhi.x < lo.x || flo.y > hi.y || fhi.y < lo.y {
                continue;
            }
            if let Some(v) = topo.classify(e.min(f), e.max(f)) {
                out.push(v);
            }
        }
    }
    if let Some(reference) = reference
        && out.is_empty()
    {
        out = topo.nesting_pairs(&rings, reference);
    }
    sort_violations(&mut out);
    out.dedup();
    out
}

fn sort_violations(v: &mut [Violation]) {
    v.sort_by(|a, b| {
        (a.kind, &a.edges, &a.vertices, &a.rings).cmp(&(b.kind, &b.edges, &b.vertices, &b.rings))
    });
}

/// Where two edges sit relative to each other along their ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Adjacency {
    /// Not consecutive (or different rings).
    No,
    /// Consecutive at one shared vertex.
    One,
    /// The only two non-zero edges of a closed ring: consecutive at both ends.
    Both,
}

/// Per-shape bookkeeping: edges, which of them the sweep sees, adjacency ranks.
struct Topo<'a> {
    shape: &'a Shape,
    edges: Vec<Edge>,
    /// Whether each vertex has finite coordinates.
    finite: Vec<bool>,
    /// Non-zero, finite edges: the ones swept and classified.
    swept: Vec<usize>,
    /// For each edge: its rank among the non-zero edges of its ring, `None` for a
    /// zero-length edge; and `None` in `swept_rank` also for non-finite edges.
    rank: Vec<Option<usize>>,
    swept_rank: Vec<Option<usize>>,
    /// Number of non-zero edges of each ring.
    nonzero: Vec<usize>,
    /// First global edge id of each ring.
    edge_base: Vec<usize>,
}

impl<'a> Topo<'a> {
    fn new(shape: &'a Shape) -> Topo<'a> {
        // The same edges as `Shape::edges`, without its nested iterator (this runs at every
        // node of a search).
        let mut edges: Vec<Edge> = Vec::with_capacity(shape.edge_count());
        let mut finite: Vec<bool> = Vec::with_capacity(shape.vertex_count());
        for (r, ring) in shape.rings.iter().enumerate() {
            let vb = finite.len();
            finite.extend(ring.points.iter().map(|p| p.is_finite()));
            for k in 0..ring.edge_count() {
                let (i, j) = ring.edge_vertices(k);
                edges.push(Edge {
                    id: edges.len(),
                    ring: r,
                    local: k,
                    start: vb + i,
                    end: vb + j,
                    a: ring.points[i],
                    b: ring.points[j],
                });
            }
        }
        let mut rank = vec![None; edges.len()];
        let mut swept_rank = vec![None; edges.len()];
        let mut swept = Vec::new();
        let mut nonzero = vec![0; shape.rings.len()];
        let mut edge_base = Vec::with_capacity(shape.rings.len());
        let mut base = 0;
        for r in &shape.rings {
            edge_base.push(base);
            base += r.edge_count();
        }
        for e in &edges {
            let ok = finite[e.start] && finite[e.end];
            // A zero-length edge is one whose finite endpoints are equal; an edge at a
            // non-finite vertex keeps its rank so that adjacency around it stays right.
            if ok && e.a == e.b {
                continue;
            }
            rank[e.id] = Some(nonzero[e.ring]);
            nonzero[e.ring] += 1;
            if ok {
                swept_rank[e.id] = rank[e.id];
                swept.push(e.id);
            }
        }
        Topo {
            shape,
            edges,
            finite,
            swept,
            rank,
            swept_rank,
            nonzero,
            edge_base,
        }
    }

    fn seg(&self, e: usize) -> Seg {
        Seg::new(self.edges[e].a, self.edges[e].b)
    }

    fn bbox(&self, e: usize) -> (DVec2, DVec2) {
        let (a, b) = (self.edges[e].a, self.edges[e].b);
        (a.min(b), a.max(b))
    }

    fn ring_edges(&self, r: usize) -> Vec<usize> {
        let b = self.edge_base[r];
        (b..b + self.shape.rings[r].edge_count()).collect()
    }

    fn adjacency(&self, e: usize, f: usize) -> Adjacency {
        let (ee, ff) = (&self.edges[e], &self.edges[f]);
        let (Some(i), Some(j)) = (self.rank[e], self.rank[f]) else {
            return Adjacency::No;
        };
        if ee.ring != ff.ring {
            return Adjacency::No;
        }
        let m = self.nonzero[ee.ring];
        let closed = self.shape.rings[ee.ring].closed;
        let (lo, hi) = (i.min(j), i.max(j));
        if closed && m == 2 {
            Adjacency::Both
        } else if hi - lo == 1 || (closed && m > 2 && lo == 0 && hi == m - 1) {
            Adjacency::One
        } else {
            Adjacency::No
        }
    }

    /// Non-finite vertices.
    fn point_violations(&self) -> Vec<Violation> {
        let mut out = Vec::new();
        if self.finite.iter().all(|&f| f) {
            return out;
        }
        let offsets = self.shape.vertex_offsets();
        for (v, &ok) in self.finite.iter().enumerate() {
            if ok {
                continue;
            }
            let ring = offsets.partition_point(|&o| o <= v) - 1;
            let edges = self
                .ring_edges(ring)
                .into_iter()
                .filter(|&e| self.edges[e].start == v || self.edges[e].end == v)
                .collect();
            out.push(Violation {
                kind: ViolationKind::NonFinite,
                edges,
                vertices: vec![v],
                rings: vec![ring],
                at: None,
            });
        }
        out
    }

    /// Degenerate closed rings among `rings` (rings with a non-finite vertex are skipped:
    /// they already have a violation).
    fn ring_violations(&self, rings: impl Iterator<Item = usize>) -> Vec<Violation> {
        let mut out = Vec::new();
        for r in rings {
            let ring = &self.shape.rings[r];
            if !ring.closed || !ring.points.iter().all(|p| p.is_finite()) {
                continue;
            }
            // Degenerate exactly when no three vertices are distinct and off one line:
            // look for a second distinct vertex, then one off their line (O(n), no sort).
            let pts = &ring.points;
            let degenerate = match pts.iter().find(|&&p| p != pts[0]) {
                None => true,
                Some(&q) => pts.iter().all(|&p| orient(pts[0], q, p) == Ordering::Equal),
            };
            if degenerate {
                out.push(Violation {
                    kind: ViolationKind::DegenerateRing,
                    edges: self.ring_edges(r),
                    vertices: Vec::new(),
                    rings: vec![r],
                    at: ring.points.first().copied(),
                });
            }
        }
        out
    }

    /// The violation, if any, of two non-zero finite edges `e < f` that may meet.
    fn classify(&self, e: usize, f: usize) -> Option<Violation> {
        let (ee, ff) = (&self.edges[e], &self.edges[f]);
        let adj = self.adjacency(e, f);
        if adj == Adjacency::Both {
            return None; // the ring is degenerate, reported as such
        }
        let (a, b, c, d) = (ee.a, ee.b, ff.a, ff.b);
        let (o1, o2) = (orient(a, b, c), orient(a, b, d));
        let eq = Ordering::Equal;
        // Neighbours share their vertex; only a collinear fold-back is a fault.
        if adj == Adjacency::One && (o1 != eq || o2 != eq) {
            return None;
        }
        let (o3, o4) = (orient(c, d, a), orient(c, d, b));
        // `p` lies on the closed segment `s` given that it is on the segment's line.
        let within = |s: (DVec2, DVec2), p: DVec2| {
            let (lo, hi) = sorted(s.0, s.1);
            cmp_xy(lo, p) != Ordering::Greater && cmp_xy(p, hi) != Ordering::Greater
        };
        let mut on = Vec::new(); // (vertex, point) of endpoints on the other edge
        if o3 == eq && within((c, d), a) {
            on.push((ee.start, a));
        }
        if o4 == eq && within((c, d), b) {
            on.push((ee.end, b));
        }
        let e_on = on.len();
        if o1 == eq && within((a, b), c) {
            on.push((ff.start, c));
        }
        if o2 == eq && within((a, b), d) {
            on.push((ff.end, d));
        }
        let make = |kind, vertices: Vec<usize>, at| {
            let mut vertices = vertices;
            vertices.sort_unstable();
            vertices.dedup();
            let mut rings = vec![ee.ring, ff.ring];
            rings.dedup();
            Some(Violation {
                kind,
                edges: vec![e, f],
                vertices,
                rings,
                at: Some(at),
            })
        };
        if [o1, o2, o3, o4].iter().all(|&o| o == eq) {
            // Collinear: compare the two lexicographic intervals.
            let ((el, eh), (fl, fh)) = (sorted(a, b), sorted(c, d));
            let start = if cmp_xy(el, fl) == Ordering::Less {
                fl
            } else {
                el
            };
            let end = if cmp_xy(eh, fh) == Ordering::Less {
                eh
            } else {
                fh
            };
            let vertices = on.iter().map(|o| o.0).collect();
            return match cmp_xy(start, end) {
                Ordering::Greater => None,
                Ordering::Equal if adj == Adjacency::One => None,
                Ordering::Equal => make(ViolationKind::CoincidentVertices, vertices, start),
                Ordering::Less if adj == Adjacency::One => {
                    make(ViolationKind::Spike, vertices, start)
                }
                Ordering::Less => make(ViolationKind::Overlap, vertices, start),
            };
        }
        if let Some(x) = XPt::new(a, b, c, d) {
            return make(ViolationKind::Crossing, Vec::new(), Pt::X(x).approx());
        }
        // Not collinear, not crossing: they meet in at most one point, an endpoint.
        let at = on.first()?.1;
        if e_on > 0 && on.len() > e_on {
            // An endpoint of each: the same point.
            if adj == Adjacency::One {
                return None; // the shared vertex of neighbours
            }
            let vertices = on.iter().map(|o| o.0).collect();
            return make(ViolationKind::CoincidentVertices, vertices, at);
        }
        make(ViolationKind::Touch, on.iter().map(|o| o.0).collect(), at)
    }

    /// For each closed ring with a non-zero edge: (ring, its lexicographically smallest
    /// vertex), in ring order.
    fn nesting_queries(&self) -> Vec<(usize, DVec2)> {
        let mut out = Vec::new();
        for (r, ring) in self.shape.rings.iter().enumerate() {
            if !ring.closed || self.nonzero[r] == 0 {
                continue;
            }
            if let Some(&m) = ring.points.iter().min_by(|a, b| cmp_xy(**a, **b)) {
                out.push((r, m));
            }
        }
        out
    }

    /// Whether closed ring `r` runs counter-clockwise: the turn at its smallest vertex
    /// (an extreme vertex, so the turn there is the ring's orientation when it is simple).
    fn counter_clockwise(&self, r: usize) -> bool {
        let pts = &self.shape.rings[r].points;
        let n = pts.len();
        let Some(m) = (0..n).min_by(|&a, &b| cmp_xy(pts[a], pts[b])) else {
            return true;
        };
        let v = pts[m];
        let prev = (1..n).map(|k| pts[(m + n - k) % n]).find(|&p| p != v);
        let next = (1..n).map(|k| pts[(m + k) % n]).find(|&p| p != v);
        match (prev, next) {
            (Some(p), Some(q)) => orient(p, v, q) == Ordering::Greater,
            _ => true,
        }
    }

    /// The nesting forest from the edge below each ring's smallest vertex: if that edge's
    /// ring has its interior above the edge, it is the parent; otherwise the parent is
    /// that ring's parent. Only meaningful when rings are simple and disjoint.
    fn nesting_from(&self, queries: &[(usize, DVec2)], below: &[Option<usize>]) -> Nesting {
        let mut parent = vec![None; self.shape.rings.len()];
        let mut order: Vec<usize> = (0..queries.len()).collect();
        // A ring's below-edge belongs to a ring whose smallest vertex comes earlier.
        order.sort_by(|&a, &b| cmp_xy(queries[a].1, queries[b].1).then(a.cmp(&b)));
        let ccw: Vec<Option<bool>> = (0..self.shape.rings.len())
            .map(|r| {
                self.shape.rings[r]
                    .closed
                    .then(|| self.counter_clockwise(r))
            })
            .collect();
        for q in order {
            let r = queries[q].0;
            let Some(seg) = below[q] else { continue };
            let g = &self.edges[self.swept[seg]];
            let Some(g_ccw) = ccw[g.ring] else { continue };
            let rightward = cmp_xy(g.a, g.b) == Ordering::Less;
            parent[r] = if rightward == g_ccw {
                Some(g.ring)
            } else {
                parent[g.ring]
            };
        }
        Nesting { parent }
    }

    /// The violation for a containment that changed: ring `inner` is (`gained`) or is no
    /// longer (`!gained`) inside ring `outer`.
    fn nesting_violation(
        &self,
        inner: usize,
        outer: usize,
        gained: bool,
        reference: &Nesting,
    ) -> Violation {
        let kind = if !gained
            && reference.parent.get(inner).copied().flatten() == Some(outer)
            && reference.is_hole(inner)
        {
            ViolationKind::HoleOutsideShell
        } else if gained && !reference.is_hole(inner) && !reference.is_hole(outer) {
            ViolationKind::ShellsOverlap
        } else {
            ViolationKind::NestingChanged
        };
        let mut edges = self.ring_edges(inner);
        edges.extend(self.ring_edges(outer));
        edges.sort_unstable();
        Violation {
            kind,
            edges,
            vertices: Vec::new(),
            rings: vec![inner.min(outer), inner.max(outer)],
            at: self.shape.rings[inner].points.first().copied(),
        }
    }

    /// Nesting violations between the given rings and all others, by exact point-in-ring
    /// tests (the incremental form of the sweep's nesting).
    fn nesting_pairs(&self, rings: &[usize], reference: &Nesting) -> Vec<Violation> {
        let usable = |r: usize| {
            let ring = &self.shape.rings[r];
            ring.closed && self.nonzero[r] > 0 && ring.points.iter().all(|p| p.is_finite())
        };
        let mut out = Vec::new();
        for &a in rings.iter().filter(|&&a| usable(a)) {
            for b in (0..self.shape.rings.len()).filter(|&b| b != a && usable(b)) {
                // Each unordered pair once when both are given.
                if rings.contains(&b) && b < a {
                    continue;
                }
                for (inner, outer) in [(a, b), (b, a)] {
                    let now = self.inside(inner, outer);
                    let before = reference.ancestors(inner).contains(&outer);
                    if now != before {
                        out.push(self.nesting_violation(inner, outer, now, reference));
                    }
                }
            }
        }
        out
    }

    /// Whether ring `inner` (disjoint from `outer`) lies inside ring `outer`: its first
    /// vertex by the exact crossing-number test.
    fn inside(&self, inner: usize, outer: usize) -> bool {
        let Some(&q) = self.shape.rings[inner].points.first() else {
            return false;
        };
        let pts = &self.shape.rings[outer].points;
        let mut inside = false;
        for k in 0..pts.len() {
            let (u, v) = (pts[k], pts[(k + 1) % pts.len()]);
            if (u.y > q.y) != (v.y > q.y) {
                let (lo, hi) = if u.y < v.y { (u, v) } else { (v, u) };
                // The rightward ray from q crosses an upward edge that q is left of.
                if orient(lo, hi, q) == Ordering::Greater {
                    inside = !inside;
                }
            }
        }
        inside
    }
}

fn sorted(a: DVec2, b: DVec2) -> (DVec2, DVec2) {
    if cmp_xy(a, b) == Ordering::Greater {
        (b, a)
    } else {
        (a, b)
    }
}
