//! The JSON reports: the envelope every command shares (CLI `--json` and the wasm API), and
//! one report per engine: [`ExactReport`], [`ApproxReport`], [`ShapeInfo`] (`info`); the
//! symmetrization's report is [`crate::SymmetrizeReport`].
//!
//! Keys are snake_case with units in the name (`angle_deg`, `time_ms`). `schema_version`
//! increases when a key changes meaning or disappears; new keys may appear at any time.

use crate::approx::ApproxResult;
use crate::exact::{Exact3dResult, ExactResult, ToleranceUsed};
use crate::geometry::{BBox, Circle};
use crate::polyhedron::Polyhedron;
use crate::shape::{PointCloud, Shape};
use crate::validate::ValidationWarning;
use serde::Serialize;

/// Version of the report schema.
pub const SCHEMA_VERSION: u32 = 1;

/// Name of the tool in reports.
pub const TOOL: &str = "sym";

/// Summary of the input a command worked on.
#[derive(Clone, Debug, Serialize)]
pub struct InputSummary {
    /// File path or `-` for stdin (empty when not from a file).
    pub path: String,
    /// Format name.
    pub format: String,
    /// Number of rings (0 for point sets and polyhedra).
    pub rings: usize,
    /// Number of vertices or points.
    pub vertices: usize,
    /// Number of edges.
    pub edges: usize,
    /// Which frame of a multi-frame file (an XYZ file of several molecules) this is,
    /// counted from 0; absent for a file that holds one input.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frame: Option<usize>,
    /// Number of distinct point labels; absent for unlabelled inputs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub labels: Option<usize>,
    /// Number of faces of a polyhedron (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faces: Option<usize>,
}

impl InputSummary {
    /// Summary of a shape.
    pub fn of_shape(path: &str, format: &str, shape: &Shape) -> Self {
        Self {
            path: path.to_string(),
            format: format.to_string(),
            rings: shape.rings.len(),
            vertices: shape.vertex_count(),
            edges: shape.edge_count(),
            frame: None,
            labels: None,
            faces: None,
        }
    }

    /// Summary of a polyhedron (no rings).
    pub fn of_polyhedron(path: &str, format: &str, mesh: &Polyhedron) -> Self {
        Self {
            path: path.to_string(),
            format: format.to_string(),
            rings: 0,
            vertices: mesh.vertex_count(),
            edges: mesh.edge_count(),
            faces: Some(mesh.face_count()),
            frame: None,
            labels: None,
        }
    }

    /// Summary of a point set (no rings, no edges).
    pub fn of_points(path: &str, format: &str, cloud: &PointCloud) -> Self {
        Self {
            path: path.to_string(),
            format: format.to_string(),
            rings: 0,
            vertices: cloud.points.len(),
            edges: 0,
            frame: None,
            labels: cloud.labels.as_ref().map(|l| {
                let mut d: Vec<&String> = l.iter().collect();
                d.sort_unstable();
                d.dedup();
                d.len()
            }),
            faces: None,
        }
    }

    /// The same summary, naming frame `k` of a multi-frame file.
    pub fn frame(mut self, k: usize) -> Self {
        self.frame = Some(k);
        self
    }
}

/// The envelope: `{schema_version, tool, version, command, input, ...results}`.
#[derive(Clone, Debug, Serialize)]
pub struct Report<T: Serialize> {
    /// [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// Always `"sym"`.
    pub tool: &'static str,
    /// Crate version.
    pub version: &'static str,
    /// Subcommand name (`info`, `detect`, `symmetrize`, ...).
    pub command: String,
    /// What was read.
    pub input: InputSummary,
    /// Command-specific results, flattened into the top-level object.
    #[serde(flatten)]
    pub results: T,
}

impl<T: Serialize> Report<T> {
    /// Wraps results in the envelope; the results' fields join the envelope's.
    ///
    /// # Examples
    /// ```
    /// use glam::DVec2;
    /// use symcore::{InputSummary, Report, Shape, ShapeInfo};
    /// let tri = Shape::polygon(vec![DVec2::ZERO, DVec2::new(2.0, 0.0), DVec2::new(0.0, 2.0)]);
    /// let input = InputSummary::of_shape("tri.txt", "txt", &tri);
    /// let report = Report::new("info", input, ShapeInfo::of(&tri, &[]));
    /// let json = serde_json::to_value(&report).unwrap();
    /// assert_eq!((json["tool"].as_str(), json["command"].as_str()), (Some("sym"), Some("info")));
    /// assert_eq!((json["input"]["edges"].as_u64(), json["area"].as_f64()), (Some(3), Some(2.0)));
    /// ```
    pub fn new(command: &str, input: InputSummary, results: T) -> Self {
        Self {
            schema_version: SCHEMA_VERSION,
            tool: TOOL,
            version: env!("CARGO_PKG_VERSION"),
            command: command.to_string(),
            input,
            results,
        }
    }
}

/// Geometry facts of `sym info`.
#[derive(Clone, Debug, Serialize)]
pub struct ShapeInfo {
    /// Bounding box.
    pub bbox: Option<BBox>,
    /// Even-odd area.
    pub area: f64,
    /// Area centroid.
    pub centroid: Option<glam::DVec2>,
    /// Minimum enclosing circle.
    pub enclosing_circle: Option<Circle>,
    /// Pairs of crossing edges (global ids).
    pub self_intersections: Vec<[usize; 2]>,
    /// Per ring: vertex count, closed, hole, signed area.
    pub ring_details: Vec<RingInfo>,
    /// Validation warnings (merged repeats etc.).
    pub warnings: Vec<String>,
}

/// One ring in [`ShapeInfo`].
#[derive(Clone, Debug, Serialize)]
pub struct RingInfo {
    /// Vertices.
    pub vertices: usize,
    /// Closed ring or open polyline.
    pub closed: bool,
    /// Whether it is a hole under the even-odd rule.
    pub hole: bool,
    /// Signed area (CCW positive).
    pub signed_area: f64,
}

impl ShapeInfo {
    /// Computes the facts of a shape, with what its validation changed. See [`Report::new`]
    /// for an example.
    pub fn of(shape: &Shape, warnings: &[ValidationWarning]) -> Self {
        let verts: Vec<_> = shape.vertices().collect();
        let holes = shape.hole_flags();
        Self {
            bbox: shape.bbox(),
            area: shape.area(),
            centroid: shape.centroid(),
            enclosing_circle: crate::geometry::min_enclosing_circle(&verts),
            self_intersections: crate::geometry::self_intersections(shape)
                .into_iter()
                .map(|c| [c.a, c.b])
                .collect(),
            ring_details: shape
                .rings
                .iter()
                .zip(holes)
                .map(|(r, hole)| RingInfo {
                    vertices: r.len(),
                    closed: r.closed,
                    hole,
                    signed_area: r.signed_area(),
                })
                .collect(),
            warnings: warnings.iter().map(ToString::to_string).collect(),
        }
    }
}

/// The results of exact detection (`detect --exact`): the mode, the engine's result and what
/// the input's validation changed.
#[derive(Clone, Debug, Serialize)]
pub struct ExactReport {
    /// Always `"exact"`.
    mode: &'static str,
    /// The engine's result.
    #[serde(flatten)]
    pub result: ExactOutcome,
    /// Validation warnings (merged repeats etc.).
    pub warnings: Vec<String>,
}

impl ExactReport {
    /// The report of a result, with the input's validation warnings.
    pub fn new(result: impl Into<ExactOutcome>, warnings: &[ValidationWarning]) -> Self {
        Self {
            mode: "exact",
            result: result.into(),
            warnings: warnings.iter().map(ToString::to_string).collect(),
        }
    }
}

/// What exact detection found: the group about one axis, or a whole point group in space.
/// The JSON form is the result's own (its `algorithm` tells which).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ExactOutcome {
    /// A group with one rotation axis: `Ck`/`Dk` of a polygon, a multi-ring shape or a planar
    /// point set (the axis perpendicular to the plane), `Ck`/`Ckv` of 3D points about a given
    /// axis.
    Axial(ExactResult),
    /// The whole symmetry group of a polyhedron or of a 3D point set (`Oh`, `D5d`, `C∞v`, …).
    PointGroup(Exact3dResult),
}

impl ExactOutcome {
    /// The group's name (`D5`, `C3v`, `Ih`, …).
    pub fn group_name(&self) -> &str {
        match self {
            Self::Axial(r) => &r.group.name,
            Self::PointGroup(r) => &r.group.name,
        }
    }

    /// The group's order, identity included (`None` for the infinite groups `C∞v`, `D∞h`).
    pub fn order(&self) -> Option<usize> {
        match self {
            Self::Axial(r) => Some(r.group.order),
            Self::PointGroup(r) => r.group.order,
        }
    }

    /// The tolerance used.
    pub fn tolerance(&self) -> &ToleranceUsed {
        match self {
            Self::Axial(r) => &r.tolerance,
            Self::PointGroup(r) => &r.tolerance,
        }
    }

    /// Bound on the residual of every element of the group, in input units.
    pub fn residual_bound(&self) -> f64 {
        match self {
            Self::Axial(r) => r.residual_bound,
            Self::PointGroup(r) => r.residual_bound,
        }
    }

    /// The axial result, if that is what was found.
    pub fn axial(&self) -> Option<&ExactResult> {
        match self {
            Self::Axial(r) => Some(r),
            Self::PointGroup(_) => None,
        }
    }

    /// The point group, if that is what was found.
    pub fn point_group(&self) -> Option<&Exact3dResult> {
        match self {
            Self::PointGroup(r) => Some(r),
            Self::Axial(_) => None,
        }
    }
}

impl From<ExactResult> for ExactOutcome {
    fn from(r: ExactResult) -> Self {
        Self::Axial(r)
    }
}

impl From<Exact3dResult> for ExactOutcome {
    fn from(r: Exact3dResult) -> Self {
        Self::PointGroup(r)
    }
}

/// The results of approximate detection (`detect --approx`): the mode, the grouping
/// rectification uses by default, and the engine's result.
#[derive(Clone, Debug, Serialize)]
pub struct ApproxReport {
    /// Always `"approx"`.
    mode: &'static str,
    /// Index of the grouping `sym rectify` uses by default
    /// ([`ApproxResult::default_grouping`]).
    pub default_grouping: Option<usize>,
    /// The engine's result.
    #[serde(flatten)]
    pub result: ApproxResult,
}

impl From<ApproxResult> for ApproxReport {
    fn from(result: ApproxResult) -> Self {
        Self {
            mode: "approx",
            default_grouping: result.default_grouping(),
            result,
        }
    }
}
