//! Plain-data scenes: what a picture shows, independent of any engine's result type.
//!
//! Any result (a symmetrization, an exact or approximate detection) is turned into one of
//! these by filling in fields; the renderers never look at engine types. All coordinates are
//! in the shape's own units with y up; edges are named by the *global* edge ids of
//! [`Shape`](crate::Shape).

use crate::shape::Shape;
use glam::{DVec2, DVec3};

/// A single shape: filled rings (even-odd) with outlines, open polylines as strokes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShapeScene {
    /// The shape to draw.
    pub shape: Shape,
    /// Draw a dot on every vertex.
    pub show_vertices: bool,
    /// Write the global edge id next to every edge.
    pub show_labels: bool,
}

impl ShapeScene {
    /// A scene showing `shape` with no dots and no labels.
    pub fn new(shape: Shape) -> Self {
        Self {
            shape,
            show_vertices: false,
            show_labels: false,
        }
    }
}

/// The numbers written in the legend band of a symmetrization picture.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Legend {
    /// Axis angle in degrees as the symmetrization report states it: θ, with 0° the Y axis and
    /// angles counter-clockwise (direction (−sin θ, cos θ)).
    pub angle_deg: f64,
    /// The trade-off weight λ of the objective.
    pub lambda: f64,
    /// Number of selected edge pairs.
    pub pairs: usize,
    /// Number of edges of the shape.
    pub edges: usize,
    /// The deformation term of the objective (sum of squared vertex moves).
    pub deformation: f64,
}

/// A symmetrization: the input, the symmetrized output, the selected edge pairs and the axis.
///
/// `input` and `output` must have the same rings and vertex counts (a symmetrization moves
/// vertices; it does not change the topology), so a global edge id names the same edge in
/// both.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SymmetrizationScene {
    /// The shape before symmetrization.
    pub input: Shape,
    /// The shape after symmetrization.
    pub output: Shape,
    /// Selected edge pairs, as global edge ids `[e, f]` (`e == f` for an edge mapped onto
    /// itself, i.e. one the axis crosses).
    pub pairs: Vec<[usize; 2]>,
    /// A point on the symmetry axis.
    pub axis_point: DVec2,
    /// The axis direction (need not be unit length, must not be zero).
    pub axis_direction: DVec2,
    /// Global ids of edges contracted to (near) zero length in the output.
    pub contracted_edges: Vec<usize>,
    /// Edge orbits of a group symmetrization, one colour each (when non-empty they colour
    /// the edges instead of `pairs`).
    pub orbits: Vec<Vec<usize>>,
    /// Further mirror axes `(point, direction)` of a group, drawn like the axis.
    pub extra_axes: Vec<(DVec2, DVec2)>,
    /// The group's centre, marked (none for the mirror).
    pub center: Option<DVec2>,
    /// Draw the axis (`false` for a rotation group, which has none).
    pub draw_axis: bool,
    /// The numbers for the legend band.
    pub legend: Legend,
}

impl SymmetrizationScene {
    /// The before/after scene of a symmetrization of `input`: the output in the input's
    /// numbering (a removed contracted edge drawn as a point), the pairs, the axis and the
    /// report's numbers for the legend.
    pub fn of(input: &Shape, out: &crate::Symmetrized) -> Self {
        let r = &out.report;
        SymmetrizationScene {
            input: input.clone(),
            output: out.in_input_numbering(input),
            pairs: r.pairs.clone(),
            axis_point: DVec2::new(r.axis.point[0], r.axis.point[1]),
            axis_direction: DVec2::new(r.axis.direction[0], r.axis.direction[1]),
            contracted_edges: r.contracted_edges.clone(),
            orbits: r
                .group
                .as_ref()
                .map(|g| g.orbits.clone())
                .unwrap_or_default(),
            extra_axes: r
                .group
                .as_ref()
                .map(|g| {
                    g.axes
                        .iter()
                        .skip(1)
                        .map(|a| {
                            (
                                DVec2::new(a.point[0], a.point[1]),
                                DVec2::new(a.direction[0], a.direction[1]),
                            )
                        })
                        .collect()
                })
                .unwrap_or_default(),
            center: r
                .group
                .as_ref()
                .map(|g| DVec2::new(g.center[0], g.center[1])),
            draw_axis: r.group.as_ref().is_none_or(|g| !g.axes.is_empty()),
            legend: Legend {
                // The report's θ (0° = the Y axis, counter-clockwise), so picture and report
                // agree.
                angle_deg: r.axis.angle_deg,
                lambda: r.parameters.lambda,
                pairs: r.pairs.len(),
                edges: input.edge_count(),
                deformation: r.deformation,
            },
        }
    }
}

/// Side by side (before | after) or one overlay panel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Layout {
    /// Two panels at the same scale: the input on the left, the output on the right.
    #[default]
    SideBySide,
    /// One panel: the output over the ghosted input.
    Overlay,
}

/// A detection result: the shape or point set, the centre, the axes and the rotation order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DetectionScene {
    /// The shape that was analysed, if it was a shape.
    pub shape: Option<Shape>,
    /// The points that were analysed (may be empty when `shape` is given).
    pub points: Vec<DVec2>,
    /// The centre of symmetry, if one was found.
    pub center: Option<DVec2>,
    /// Reflection axes as `(point on the axis, direction)`.
    pub reflection_axes: Vec<(DVec2, DVec2)>,
    /// Order of the rotational symmetry (1 = none).
    pub rotation_order: usize,
    /// Approximate detection: the points grouped into orbits, one colour per group.
    pub grouped_points: Vec<Vec<DVec2>>,
    /// Approximate detection: the points moved to the exactly symmetric positions.
    pub rectified_points: Vec<DVec2>,
    /// An extra line for the legend band (e.g. the tolerance); empty for none.
    pub caption: String,
}

/// A 3D detection result (the point group of a polyhedron or a 3D point set), drawn in an
/// orthographic view: the faces back to front, or the points; the rotation axes through the
/// centre, coloured and labelled by their fold; each mirror plane as its circle about the
/// centre. The view is chosen from the axes (see [`crate::render::detection3d_svg`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Detection3dScene {
    /// Vertices of the polyhedron, or the points.
    pub vertices: Vec<DVec3>,
    /// Faces as vertex index cycles; empty for a point set.
    pub faces: Vec<Vec<usize>>,
    /// The centre every symmetry fixes.
    pub center: DVec3,
    /// Rotation axes through the centre: direction and fold (`None` = ∞, a linear set's
    /// axis), the principal axis first.
    pub rotation_axes: Vec<(DVec3, Option<usize>)>,
    /// Normals of the mirror planes through the centre.
    pub mirror_normals: Vec<DVec3>,
    /// The group's name for the legend (`Oh`, `D5d`, …).
    pub group: String,
    /// Whether the inversion through the centre is a symmetry (legend).
    pub inversion: bool,
    /// An extra line for the legend band (e.g. the tolerance); empty for none.
    pub caption: String,
}
