//! Closed oriented polyhedral surfaces, the input of exact 3D symmetry detection of
//! polyhedra (Wolter, Woo and Volz, 1985, §7–8): the mesh model [`Polyhedron`], its
//! validation, and the OBJ and OFF readers ([`read_polyhedron`]).
//!
//! A polyhedron here is what the paper calls one: vertices in space and faces, each face a
//! cycle of at least three distinct vertices, such that **every directed edge occurs at most
//! once and its reverse exactly once**. So the surface is closed and consistently oriented.
//! Disconnected surfaces (a box inside a box), self-intersecting surfaces, non-planar faces
//! and vertices where two surfaces touch are allowed. Everything else is a
//! [`PolyhedronError`] that says where (inside [`Error::Mesh`](crate::Error::Mesh), with
//! the file line when read from a file): an open edge, an edge shared by three or more faces,
//! two faces traversing an edge the same way (one is flipped), a face with fewer than three
//! vertices, a repeated vertex or zero area, a non-finite coordinate, a vertex in no face.
//!
//! Faces are read counter-clockwise seen from the outside (the OBJ convention); a mesh
//! oriented the other way round throughout is just as valid (symmetry does not depend on
//! which side is outside).
//!
//! # Connectivity
//! Validation builds the half-edge structure the detectors walk: a half-edge is a face
//! corner (the directed edge from the corner's vertex to the next one of the face), each
//! with its twin (the reverse half-edge) and, per vertex, the outgoing half-edges in
//! counter-clockwise order around the vertex (its *rotation*). O(n log n) for n corners
//! (one sort of the directed edges).
//!
//! # Examples
//! ```
//! use glam::DVec3;
//! use symcore::{Polyhedron, PolyhedronError};
//! let v = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z];
//! let tetra = Polyhedron::new(v.clone(), vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3], vec![2, 0, 3]]).unwrap();
//! assert_eq!((tetra.vertex_count(), tetra.face_count(), tetra.edge_count()), (4, 4, 6));
//! // One face missing: the surface is open.
//! let open = Polyhedron::new(v, vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3]]);
//! assert!(matches!(open, Err(PolyhedronError::OpenEdge { .. })));
//! ```

mod obj;
mod off;

use crate::error::{Error, FormatError, FormatErrorKind, MeshError, Position};
use crate::formats::Format;
use glam::DVec3;
use thiserror::Error;

/// What is wrong with a face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum FaceDefect {
    /// Fewer than three vertices.
    TooFewVertices {
        /// How many it has.
        count: usize,
    },
    /// A vertex occurs twice in the face.
    RepeatedVertex {
        /// The vertex.
        vertex: usize,
    },
    /// The face's vector area is zero (up to round-off: at most 10⁻¹⁰ of its longest edge
    /// squared), e.g. collinear vertices.
    ZeroArea,
}

impl std::fmt::Display for FaceDefect {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::TooFewVertices { count } => {
                write!(f, "{count} vertices, at least 3 needed")
            }
            Self::RepeatedVertex { vertex } => write!(f, "vertex {vertex} occurs twice"),
            Self::ZeroArea => write!(f, "zero area"),
        }
    }
}

/// Why a vertex/face list is not a closed oriented polyhedron. Indices are 0-based.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum PolyhedronError {
    /// No faces at all.
    #[error("the polyhedron has no faces")]
    NoFaces,
    /// A coordinate is NaN or infinite.
    #[error("vertex {vertex}: coordinate is not finite")]
    NonFinite {
        /// The vertex.
        vertex: usize,
    },
    /// A coordinate is so large that squared distances would overflow.
    #[error("vertex {vertex}: |coordinate| = {value:e} exceeds the limit {limit:e}")]
    TooLarge {
        /// The vertex.
        vertex: usize,
        /// The offending magnitude.
        value: f64,
        /// The limit ([`crate::validate::MAX_COORDINATE`]).
        limit: f64,
    },
    /// A face refers to a vertex that does not exist.
    #[error("face {face}, corner {corner}: vertex {index} does not exist ({vertices} vertices)")]
    BadIndex {
        /// The face.
        face: usize,
        /// Position in the face.
        corner: usize,
        /// The index given.
        index: usize,
        /// Number of vertices.
        vertices: usize,
    },
    /// A face with fewer than three vertices, a repeated vertex or zero area.
    #[error("face {face}: {defect}")]
    DegenerateFace {
        /// The face.
        face: usize,
        /// What is wrong with it.
        defect: FaceDefect,
    },
    /// An edge on one face only: the surface has a hole there.
    #[error(
        "open edge {from}→{to} of face {face}: no face has the edge {to}→{from} (the surface is not closed)"
    )]
    OpenEdge {
        /// Start vertex of the directed edge.
        from: usize,
        /// End vertex.
        to: usize,
        /// The one face using it.
        face: usize,
    },
    /// An edge used by three or more faces.
    #[error("non-manifold edge {a}–{b}: used by {count} faces ({faces:?}…), at most 2 allowed")]
    NonManifoldEdge {
        /// One end.
        a: usize,
        /// The other end.
        b: usize,
        /// How many faces use it.
        count: usize,
        /// The first (up to) four of them.
        faces: Vec<usize>,
    },
    /// Two faces traverse an edge in the same direction: one of them is flipped.
    #[error(
        "inconsistent orientation: faces {} and {} both run along the edge {from}→{to} (one of them is flipped)",
        faces[0], faces[1]
    )]
    InconsistentOrientation {
        /// Start vertex of the directed edge.
        from: usize,
        /// End vertex.
        to: usize,
        /// The two faces.
        faces: [usize; 2],
    },
    /// A vertex that no face uses.
    #[error("vertex {vertex} is in no face")]
    IsolatedVertex {
        /// The vertex.
        vertex: usize,
    },
}

impl PolyhedronError {
    /// Stable name of the variant (e.g. `"OpenEdge"`), for manifests and JSON reports.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Self::NoFaces => "NoFaces",
            Self::NonFinite { .. } => "NonFinite",
            Self::TooLarge { .. } => "TooLarge",
            Self::BadIndex { .. } => "BadIndex",
            Self::DegenerateFace { .. } => "DegenerateFace",
            Self::OpenEdge { .. } => "OpenEdge",
            Self::NonManifoldEdge { .. } => "NonManifoldEdge",
            Self::InconsistentOrientation { .. } => "InconsistentOrientation",
            Self::IsolatedVertex { .. } => "IsolatedVertex",
        }
    }

    /// The face the error is about, if any (readers map it to a file line).
    pub fn face(&self) -> Option<usize> {
        match self {
            Self::BadIndex { face, .. }
            | Self::DegenerateFace { face, .. }
            | Self::OpenEdge { face, .. } => Some(*face),
            Self::NonManifoldEdge { faces, .. } => faces.first().copied(),
            Self::InconsistentOrientation { faces, .. } => Some(faces[0]),
            _ => None,
        }
    }

    /// The vertex the error is about, if it is about a vertex only.
    pub fn vertex(&self) -> Option<usize> {
        match self {
            Self::NonFinite { vertex } | Self::TooLarge { vertex, .. } => Some(*vertex),
            Self::IsolatedVertex { vertex } => Some(*vertex),
            _ => None,
        }
    }
}

/// Reads a polyhedron from an OBJ (`v x y z`, `f` faces: any slash form, negative indices
/// counting back; `vt`, `vn`, `g`, `o`, `s`, materials ignored; an `l` polyline is an error) or
/// an OFF file (`OFF`, the counts, vertices, faces `k i₁ … i_k` with 0-based indices; colours
/// ignored), faces counter-clockwise seen from outside.
///
/// # Errors
/// [`Error::Format`] for bad syntax (a vertex without three coordinates, a bad number or
/// index, an `l` element, no faces at all, a format other than OBJ or OFF), with its line and
/// column; [`Error::Mesh`] with the line of the face (or vertex) concerned when the mesh is
/// not a closed oriented polyhedron.
///
/// # Examples
/// ```
/// use symcore::{Error, Format, read_polyhedron};
/// let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
/// let p = read_polyhedron(obj, Format::Obj).unwrap();
/// assert_eq!((p.vertex_count(), p.face_count(), p.edge_count()), (4, 4, 6));
/// let off = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
/// assert_eq!(read_polyhedron(off, Format::Off).unwrap(), p);
/// // The last face flipped: a mesh error at its line.
/// let flipped = obj.replace("f 3 1 4", "f 3 4 1");
/// let Err(Error::Mesh(e)) = read_polyhedron(&flipped, Format::Obj) else { panic!() };
/// assert_eq!(e.position.line, 5); // the earliest face on a doubled edge
/// ```
pub fn read_polyhedron(text: &str, format: Format) -> Result<Polyhedron, Error> {
    match format {
        Format::Obj => obj::read(text),
        Format::Off => off::read(text),
        other => Err(FormatError::new(
            other.name(),
            0,
            FormatErrorKind::Unsupported,
            "polyhedra are read from OBJ or OFF files",
        )
        .into()),
    }
}

/// A mesh error with the file line of the face or vertex it names.
fn invalid(
    format: &'static str,
    error: PolyhedronError,
    vertex_line: &[usize],
    face_line: &[usize],
) -> Error {
    let line = error
        .face()
        .and_then(|f| face_line.get(f))
        .or_else(|| error.vertex().and_then(|v| vertex_line.get(v)))
        .copied()
        .unwrap_or(0);
    Error::Mesh(MeshError {
        format,
        position: Position { line, column: 0 },
        error,
    })
}

/// A closed, consistently oriented polyhedral surface with its half-edge connectivity.
///
/// Built only through [`Polyhedron::new`] (or the readers), so every value is valid.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyhedron {
    vertices: Vec<DVec3>,
    /// `face_start[f]..face_start[f + 1]` indexes `corners` for face `f`.
    face_start: Vec<u32>,
    /// The vertex of every corner; corner `h` is also the half-edge from `corners[h]` to
    /// the next corner's vertex of the same face.
    corners: Vec<u32>,
    /// The face of every half-edge.
    face_of: Vec<u32>,
    /// The reverse half-edge of every half-edge.
    twin: Vec<u32>,
    /// `rot_start[v]..rot_start[v + 1]` indexes `rot` for vertex `v`.
    rot_start: Vec<u32>,
    /// Outgoing half-edges of each vertex, counter-clockwise around it, fan after fan.
    rot: Vec<u32>,
    /// Whether every vertex's outgoing half-edges form a single fan (a manifold vertex).
    single_fan: bool,
}

/// Largest vertex, corner or face count (indices are stored as `u32`).
const MAX_ELEMENTS: usize = u32::MAX as usize - 1;

impl Polyhedron {
    /// Validates and builds a polyhedron from vertices and faces (vertex index lists,
    /// 0-based, each face counter-clockwise seen from outside).
    ///
    /// # Errors
    /// The first problem found, in this order: [`PolyhedronError::NoFaces`]; vertex
    /// coordinates ([`NonFinite`](PolyhedronError::NonFinite),
    /// [`TooLarge`](PolyhedronError::TooLarge)) in vertex order; faces
    /// ([`BadIndex`](PolyhedronError::BadIndex),
    /// [`DegenerateFace`](PolyhedronError::DegenerateFace)) in face order; edges
    /// ([`OpenEdge`](PolyhedronError::OpenEdge),
    /// [`NonManifoldEdge`](PolyhedronError::NonManifoldEdge),
    /// [`InconsistentOrientation`](PolyhedronError::InconsistentOrientation)) — the one of
    /// the earliest face; then [`IsolatedVertex`](PolyhedronError::IsolatedVertex).
    pub fn new(vertices: Vec<DVec3>, faces: Vec<Vec<usize>>) -> Result<Self, PolyhedronError> {
        let sizes: Vec<usize> = faces.iter().map(Vec::len).collect();
        let flat: Vec<usize> = faces.into_iter().flatten().collect();
        Self::from_flat(vertices, &sizes, &flat)
    }

    /// [`Polyhedron::new`] with the faces given flat: `sizes[f]` vertices each, listed one
    /// face after another in `indices` (so that large meshes need no vector per face).
    ///
    /// # Errors
    /// As [`Polyhedron::new`]; also [`BadIndex`](PolyhedronError::BadIndex) (corner = the
    /// position past the end) when `indices` is shorter than the sizes say.
    pub fn from_flat(
        vertices: Vec<DVec3>,
        sizes: &[usize],
        indices: &[usize],
    ) -> Result<Self, PolyhedronError> {
        if sizes.is_empty() {
            return Err(PolyhedronError::NoFaces);
        }
        for (i, p) in vertices.iter().enumerate() {
            if !p.is_finite() {
                return Err(PolyhedronError::NonFinite { vertex: i });
            }
            let m = p.abs().max_element();
            if m > crate::validate::MAX_COORDINATE {
                return Err(PolyhedronError::TooLarge {
                    vertex: i,
                    value: m,
                    limit: crate::validate::MAX_COORDINATE,
                });
            }
        }
        let nv = vertices.len();
        let total: usize = sizes.iter().sum();
        if nv > MAX_ELEMENTS || total > MAX_ELEMENTS || sizes.len() > MAX_ELEMENTS {
            // Not reachable with real files; reported as an index problem rather than a panic.
            return Err(PolyhedronError::BadIndex {
                face: 0,
                corner: 0,
                index: nv.max(total),
                vertices: MAX_ELEMENTS,
            });
        }
        let mut face_start = Vec::with_capacity(sizes.len() + 1);
        let mut corners: Vec<u32> = Vec::with_capacity(total);
        let mut face_of: Vec<u32> = Vec::with_capacity(total);
        face_start.push(0u32);
        let mut pos = 0usize;
        for (f, &len) in sizes.iter().enumerate() {
            let face = indices
                .get(pos..pos + len)
                .ok_or(PolyhedronError::BadIndex {
                    face: f,
                    corner: indices.len().saturating_sub(pos),
                    index: usize::MAX,
                    vertices: nv,
                })?;
            check_face(&vertices, f, face)?;
            corners.extend(face.iter().map(|&v| v as u32));
            face_of.extend(std::iter::repeat_n(f as u32, len));
            pos += len;
            face_start.push(pos as u32);
        }
        let mut p = Polyhedron {
            vertices,
            face_start,
            corners,
            face_of,
            twin: Vec::new(),
            rot_start: Vec::new(),
            rot: Vec::new(),
            single_fan: true,
        };
        p.link_twins()?;
        p.build_rotations()?;
        Ok(p)
    }

    /// Pairs every half-edge with its reverse (one sort of the directed edges), reporting
    /// the edge problem of the earliest face.
    fn link_twins(&mut self) -> Result<(), PolyhedronError> {
        let m = self.corners.len();
        // (undirected key, direction bit, half-edge): equal undirected edges sort together.
        let mut keys: Vec<(u64, u32)> = (0..m)
            .map(|h| {
                let (a, b) = (self.from(h as u32), self.to(h as u32));
                let (lo, hi, dir) = if a < b { (a, b, 0) } else { (b, a, 1) };
                ((((lo as u64) << 32) | hi as u64) << 1 | dir, h as u32)
            })
            .collect();
        keys.sort_unstable();
        let mut twin = vec![u32::MAX; m];
        let mut worst: Option<(usize, PolyhedronError)> = None;
        let mut note = |face: usize, e: PolyhedronError| {
            if worst.as_ref().is_none_or(|(f, _)| face < *f) {
                worst = Some((face, e));
            }
        };
        let mut i = 0;
        while i < m {
            let und = keys[i].0 >> 1;
            let mut j = i;
            while j < m && keys[j].0 >> 1 == und {
                j += 1;
            }
            let group = &keys[i..j];
            let faces = |g: &[(u64, u32)]| -> Vec<usize> {
                g.iter()
                    .map(|&(_, h)| self.face_of[h as usize] as usize)
                    .collect()
            };
            match group {
                [(k0, h0), (k1, h1)] if k0 & 1 != k1 & 1 => {
                    twin[*h0 as usize] = *h1;
                    twin[*h1 as usize] = *h0;
                }
                [(_, h)] => {
                    let f = self.face_of[*h as usize] as usize;
                    let e = PolyhedronError::OpenEdge {
                        from: self.from(*h) as usize,
                        to: self.to(*h) as usize,
                        face: f,
                    };
                    note(f, e);
                }
                [(_, h0), _] => {
                    let fs = faces(group);
                    let e = PolyhedronError::InconsistentOrientation {
                        from: self.from(*h0) as usize,
                        to: self.to(*h0) as usize,
                        faces: [fs[0].min(fs[1]), fs[0].max(fs[1])],
                    };
                    note(fs[0].min(fs[1]), e);
                }
                _ => {
                    let mut fs = faces(group);
                    fs.sort_unstable();
                    let lo = (und >> 32) as usize;
                    let hi = (und & 0xffff_ffff) as usize;
                    let first = fs[0];
                    let count = fs.len();
                    fs.truncate(4);
                    note(
                        first,
                        PolyhedronError::NonManifoldEdge {
                            a: lo,
                            b: hi,
                            count,
                            faces: fs,
                        },
                    );
                }
            }
            i = j;
        }
        if let Some((_, e)) = worst {
            return Err(e);
        }
        self.twin = twin;
        Ok(())
    }

    /// Per vertex, its outgoing half-edges counter-clockwise (fan after fan).
    fn build_rotations(&mut self) -> Result<(), PolyhedronError> {
        let nv = self.vertices.len();
        let m = self.corners.len();
        let mut count = vec![0u32; nv + 1];
        for &v in &self.corners {
            count[v as usize + 1] += 1;
        }
        if let Some(v) = (0..nv).find(|&v| count[v + 1] == 0) {
            return Err(PolyhedronError::IsolatedVertex { vertex: v });
        }
        for v in 0..nv {
            count[v + 1] += count[v];
        }
        let rot_start = count;
        // Half-edges of each vertex in corner order, then walked fan by fan.
        let mut fill = rot_start.clone();
        let mut by_vertex = vec![0u32; m];
        for h in 0..m {
            let v = self.corners[h] as usize;
            by_vertex[fill[v] as usize] = h as u32;
            fill[v] += 1;
        }
        let mut placed = vec![false; m];
        let mut rot = Vec::with_capacity(m);
        let mut single_fan = true;
        for v in 0..nv {
            let (s, e) = (rot_start[v] as usize, rot_start[v + 1] as usize);
            let mut fans = 0;
            for &start in &by_vertex[s..e] {
                if placed[start as usize] {
                    continue;
                }
                fans += 1;
                let mut h = start;
                loop {
                    placed[h as usize] = true;
                    rot.push(h);
                    h = self.ccw_next(h);
                    if h == start || placed[h as usize] {
                        break;
                    }
                }
            }
            single_fan &= fans == 1;
        }
        self.rot_start = rot_start;
        self.rot = rot;
        self.single_fan = single_fan;
        Ok(())
    }

    /// The vertices.
    pub fn vertices(&self) -> &[DVec3] {
        &self.vertices
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.vertices.len()
    }

    /// Number of faces.
    pub fn face_count(&self) -> usize {
        self.face_start.len() - 1
    }

    /// Number of (undirected) edges.
    pub fn edge_count(&self) -> usize {
        self.corners.len() / 2
    }

    /// The vertices of face `f`, in order. Panics if `f >= face_count()`.
    pub fn face(&self, f: usize) -> &[u32] {
        &self.corners[self.face_start[f] as usize..self.face_start[f + 1] as usize]
    }

    /// All faces, in order.
    pub fn faces(&self) -> impl ExactSizeIterator<Item = &[u32]> + '_ {
        (0..self.face_count()).map(|f| self.face(f))
    }

    /// Whether every vertex is a manifold vertex (its faces form a single fan).
    pub fn manifold_vertices(&self) -> bool {
        self.single_fan
    }

    /// The vertex centroid of face `f`.
    pub fn face_centroid(&self, f: usize) -> DVec3 {
        let face = self.face(f);
        face.iter()
            .map(|&v| self.vertices[v as usize])
            .sum::<DVec3>()
            / face.len() as f64
    }

    /// Number of half-edges (twice the edges).
    pub(crate) fn half_edge_count(&self) -> usize {
        self.corners.len()
    }

    /// Start vertex of half-edge `h`.
    #[inline]
    pub(crate) fn from(&self, h: u32) -> u32 {
        self.corners[h as usize]
    }

    /// End vertex of half-edge `h`.
    #[inline]
    pub(crate) fn to(&self, h: u32) -> u32 {
        self.corners[self.next(h) as usize]
    }

    /// The next half-edge of the same face.
    #[inline]
    pub(crate) fn next(&self, h: u32) -> u32 {
        let f = self.face_of[h as usize] as usize;
        if h + 1 == self.face_start[f + 1] {
            self.face_start[f]
        } else {
            h + 1
        }
    }

    /// The previous half-edge of the same face.
    #[inline]
    pub(crate) fn prev(&self, h: u32) -> u32 {
        let f = self.face_of[h as usize] as usize;
        if h == self.face_start[f] {
            self.face_start[f + 1] - 1
        } else {
            h - 1
        }
    }

    /// The face of half-edge `h`.
    #[inline]
    pub(crate) fn face_of(&self, h: u32) -> u32 {
        self.face_of[h as usize]
    }

    /// The reverse half-edge.
    #[inline]
    pub(crate) fn twin(&self, h: u32) -> u32 {
        self.twin[h as usize]
    }

    /// The outgoing half-edge after `h` counter-clockwise around its start vertex.
    #[inline]
    pub(crate) fn ccw_next(&self, h: u32) -> u32 {
        self.twin[self.prev(h) as usize]
    }

    /// Outgoing half-edges of `v`, counter-clockwise (one fan after another at a
    /// non-manifold vertex).
    #[inline]
    pub(crate) fn outgoing(&self, v: u32) -> &[u32] {
        &self.rot[self.rot_start[v as usize] as usize..self.rot_start[v as usize + 1] as usize]
    }

    /// The half-edge `u → v`, if there is one. O(degree of `u`).
    pub(crate) fn find_half_edge(&self, u: u32, v: u32) -> Option<u32> {
        self.outgoing(u).iter().copied().find(|&h| self.to(h) == v)
    }

    /// Index range of face `f`'s half-edges.
    pub(crate) fn face_half_edges(&self, f: usize) -> std::ops::Range<u32> {
        self.face_start[f]..self.face_start[f + 1]
    }
}

/// Checks one face: enough vertices, indices in range, no repeats, non-zero area.
fn check_face(vertices: &[DVec3], f: usize, face: &[usize]) -> Result<(), PolyhedronError> {
    let nv = vertices.len();
    for (corner, &index) in face.iter().enumerate() {
        if index >= nv {
            return Err(PolyhedronError::BadIndex {
                face: f,
                corner,
                index,
                vertices: nv,
            });
        }
    }
    if face.len() < 3 {
        return Err(PolyhedronError::DegenerateFace {
            face: f,
            defect: FaceDefect::TooFewVertices { count: face.len() },
        });
    }
    // Repeats: faces are short, so a quadratic scan is cheaper than a set, up to a point.
    if face.len() <= 32 {
        for (i, &a) in face.iter().enumerate() {
            if face[..i].contains(&a) {
                return Err(PolyhedronError::DegenerateFace {
                    face: f,
                    defect: FaceDefect::RepeatedVertex { vertex: a },
                });
            }
        }
    } else {
        let mut sorted = face.to_vec();
        sorted.sort_unstable();
        if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
            return Err(PolyhedronError::DegenerateFace {
                face: f,
                defect: FaceDefect::RepeatedVertex { vertex: w[0] },
            });
        }
    }
    // Vector area about the first vertex (translation-invariant, no cancellation far from
    // the origin), against the longest edge squared.
    let p0 = vertices[face[0]];
    let mut area = DVec3::ZERO;
    let mut longest = 0.0f64;
    for i in 0..face.len() {
        let a = vertices[face[i]] - p0;
        let b = vertices[face[(i + 1) % face.len()]] - p0;
        area += a.cross(b);
        longest = longest.max((b - a).length_squared());
    }
    if area.length() * 0.5 <= 1e-10 * longest {
        return Err(PolyhedronError::DegenerateFace {
            face: f,
            defect: FaceDefect::ZeroArea,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> (Vec<DVec3>, Vec<Vec<usize>>) {
        let v: Vec<DVec3> = (0..8)
            .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        // Outward counter-clockwise faces of the unit cube (vertex i = bits x, y, z).
        let f = vec![
            vec![0, 2, 3, 1],
            vec![4, 5, 7, 6],
            vec![0, 1, 5, 4],
            vec![2, 6, 7, 3],
            vec![0, 4, 6, 2],
            vec![1, 3, 7, 5],
        ];
        (v, f)
    }

    #[test]
    fn cube_connectivity() {
        let (v, f) = cube();
        let p = Polyhedron::new(v, f).unwrap();
        assert_eq!(
            (p.vertex_count(), p.face_count(), p.edge_count()),
            (8, 6, 12)
        );
        assert!(p.manifold_vertices());
        for h in 0..p.half_edge_count() as u32 {
            let t = p.twin(h);
            assert_eq!((p.from(t), p.to(t)), (p.to(h), p.from(h)));
            assert_eq!(p.prev(p.next(h)), h);
        }
        for v in 0..8u32 {
            let out = p.outgoing(v);
            assert_eq!(out.len(), 3);
            // Counter-clockwise seen from outside: (a × b)·v_outward > 0 for successive
            // neighbours a, b.
            let c = p.vertices()[v as usize] - DVec3::splat(0.5);
            for k in 0..3 {
                let a = p.vertices()[p.to(out[k]) as usize] - p.vertices()[v as usize];
                let b = p.vertices()[p.to(out[(k + 1) % 3]) as usize] - p.vertices()[v as usize];
                assert!(a.cross(b).dot(c) > 0.0, "vertex {v}");
            }
            assert_eq!(p.find_half_edge(v, p.to(out[1])), Some(out[1]));
        }
        assert_eq!(p.face_centroid(0), DVec3::new(0.5, 0.5, 0.0));
    }

    #[test]
    fn every_defect_is_named_with_its_place() {
        let (v, f) = cube();
        let e = |v: Vec<DVec3>, f: Vec<Vec<usize>>| Polyhedron::new(v, f).unwrap_err();
        // open: a face removed
        let mut g = f.clone();
        g.pop();
        assert!(matches!(e(v.clone(), g), PolyhedronError::OpenEdge { .. }));
        // flipped face
        let mut g = f.clone();
        g[3].reverse();
        let err = e(v.clone(), g);
        assert!(
            matches!(err, PolyhedronError::InconsistentOrientation { faces, .. } if faces.contains(&3)),
            "{err}"
        );
        // non-manifold: a face repeated
        let mut g = f.clone();
        g.push(f[0].clone());
        g.push(f[0].iter().rev().copied().collect());
        assert!(matches!(
            e(v.clone(), g),
            PolyhedronError::NonManifoldEdge { count: 4, .. }
        ));
        // non-finite
        let mut w = v.clone();
        w[5].y = f64::NAN;
        assert_eq!(e(w, f.clone()), PolyhedronError::NonFinite { vertex: 5 });
        // bad index, short face, repeated vertex, zero area
        let mut g = f.clone();
        g[2][1] = 8;
        assert!(matches!(
            e(v.clone(), g),
            PolyhedronError::BadIndex {
                face: 2,
                corner: 1,
                index: 8,
                ..
            }
        ));
        let mut g = f.clone();
        g[1] = vec![4, 5];
        assert!(matches!(
            e(v.clone(), g),
            PolyhedronError::DegenerateFace {
                face: 1,
                defect: FaceDefect::TooFewVertices { count: 2 }
            }
        ));
        let mut g = f.clone();
        g[1] = vec![4, 5, 4, 6];
        assert!(matches!(
            e(v.clone(), g),
            PolyhedronError::DegenerateFace {
                defect: FaceDefect::RepeatedVertex { vertex: 4 },
                ..
            }
        ));
        let flat = vec![DVec3::ZERO, DVec3::X, DVec3::X * 2.0, DVec3::Y];
        let err = e(flat, vec![vec![0, 1, 2], vec![0, 2, 1]]);
        assert!(matches!(
            err,
            PolyhedronError::DegenerateFace {
                defect: FaceDefect::ZeroArea,
                ..
            }
        ));
        assert_eq!(e(v.clone(), vec![]), PolyhedronError::NoFaces);
        let mut w = v.clone();
        w.push(DVec3::ONE);
        assert_eq!(e(w, f), PolyhedronError::IsolatedVertex { vertex: 8 });
    }

    #[test]
    fn disconnected_and_touching_surfaces_are_allowed() {
        let (v, f) = cube();
        // Two cubes sharing the vertex 7 (= second cube's vertex 0): a non-manifold vertex.
        let mut w = v.clone();
        w.extend(v.iter().skip(1).map(|p| *p + DVec3::ONE));
        let map = |i: usize| if i == 0 { 7 } else { i + 7 };
        let mut g = f.clone();
        g.extend(
            f.iter()
                .map(|face| face.iter().map(|&i| map(i)).collect::<Vec<_>>()),
        );
        let p = Polyhedron::new(w, g).unwrap();
        assert!(!p.manifold_vertices());
        assert_eq!(p.outgoing(7).len(), 6);
        // A flat "dihedron": two triangles back to back.
        let tri = vec![DVec3::ZERO, DVec3::X, DVec3::Y];
        let d = Polyhedron::new(tri, vec![vec![0, 1, 2], vec![0, 2, 1]]).unwrap();
        assert_eq!(d.edge_count(), 3);
    }
}
