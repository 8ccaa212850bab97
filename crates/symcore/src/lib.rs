//! # symcore — symmetry detection and symmetrization for 2D shapes, polyhedra and 2D/3D point sets
//!
//! Everything is reached from the crate root; the modules are private, except [`render`]
//! (the pictures, with their palette and font) and [`miqp`] (the solver, with its problem
//! format and the [`miqp::Relaxation`] trait a problem-specific relaxation implements).
//!
//! ## Reading, checking, writing
//! - [`read_input`] — a text in a [`Format`] as a validated [`Input`]: a [`Shape`], a
//!   [`Polyhedron`] or a [`PointCloud`], decided once ([`ReadAs`]); [`convert`] writes it in
//!   another format.
//! - [`read_input_with`], [`read_inputs`] (one input per XYZ frame), [`convert_with`] — the
//!   same with [`ReadOptions`] (where point labels come from).
//! - [`read_shape`], [`read_document`] (with GeoJSON metadata), [`read_points`],
//!   [`read_points_with`], [`read_point_frames`], [`read_polyhedron`] (OBJ, OFF) — the format
//!   readers alone; [`Format::from_name`], [`Format::from_path`], [`Format::sniff`].
//!   [`Polyhedron::new`] checks a mesh built in code.
//! - [`write_shape`], [`write_document`], [`write_points`] — the writers (exact round trips).
//! - [`validate`] (shapes), [`validate_points`] (point sets) — the one input policy.
//!
//! ## Feature layers (GIS)
//! - [`read_feature_collection`], [`SeqReader`] (GeoJSONSeq, streamed), `GpkgReader` /
//!   `GpkgWriter` (GeoPackage, `gpkg` feature), [`CollectionWriter`], [`write_seq_feature`] —
//!   layers of [`Feature`]s with a [`Geometry`], properties and the layer's [`Crs`]
//!   ([`LayerInfo`]); [`decode_wkb`] / [`encode_gpkg_blob`] for WKB and GeoPackage blobs.
//! - [`symmetrize_feature`], [`symmetrize_features`] (in parallel, in order) — one
//!   symmetrization per feature ([`BatchOptions`] → [`FeatureOutcome`] with a
//!   [`FeatureStatus`], the `sym_*` properties and a report line); geographic coordinates are
//!   solved in a local metric frame ([`SolveFrame`]).
//!
//! ## Exact symmetry (Wolter, Woo, Volz)
//! - [`detect_exact`] — the symmetry group of an [`Input`] with [`ExactOptions`], the
//!   algorithm chosen by the input: [`detect_exact_shape`] (KMP on polygons and multi-ring
//!   shapes), [`detect_exact_points`] (planar point sets), [`detect_exact_axial`] (3D points
//!   about an axis) → [`ExactResult`]; [`detect_exact_polyhedron`] (Algorithm 3b) and
//!   [`detect_exact_points_3d`] (3D points, every axis) → [`Exact3dResult`] (Schoenflies
//!   name, [`RotationAxis`], [`MirrorPlane`], [`RotoreflectionAxis`], the inversion). Reported
//!   as [`ExactReport`] holding an [`ExactOutcome`].
//! - [`certify_mirror`] — checks one given mirror of a shape.
//!
//! ## Approximate symmetry (Mills, Langbein, Marshall, Martin)
//! - [`detect_approx`] — consistent groupings of a [`PointCloud`] and their symmetries
//!   ([`ApproxOptions`] → [`ApproxResult`], reported as [`ApproxReport`]).
//! - [`rectify`] — the exactly symmetric set nearest one grouping ([`Rectified`]).
//!
//! ## Symmetrization (Huang, Stoter, Nan)
//! - [`symmetrize()`] — make a polygon exactly mirror symmetric, moving it as little as
//!   possible ([`SymmetrizeOptions`] → [`Symmetrized`]: the shape and a
//!   [`SymmetrizeReport`]); [`symmetrize_with_progress`]. Each axis is solved by the MIQP
//!   search below with a closed-form relaxation ([`RelaxationKind`]).
//!
//! ## MIQP
//! - [`miqp`] — the exact mixed-integer QP solver: one branch-and-bound
//!   ([`miqp::solve_with`]) driving a [`miqp::Relaxation`], the dense-QP relaxation
//!   ([`miqp::DenseRelaxation`], [`miqp::Problem::solve`]), [`MiqpOptions`], [`MiqpStatus`].
//!
//! ## Pictures
//! - [`shape_png`] / [`shape_svg`], [`symmetrization_png`] / [`symmetrization_svg`],
//!   [`detection_png`] / [`detection_svg`], [`detection3d_png`] / [`detection3d_svg`] —
//!   scenes ([`ShapeScene`], [`SymmetrizationScene`], [`DetectionScene`],
//!   [`Detection3dScene`]) drawn with [`RenderOptions`]; more in [`render`].
//!
//! ## Polygon validity
//! - [`validate_polygon`] — exact check that a shape is a valid polygon (simple rings, no
//!   two rings meeting, no spike or degenerate ring), every fault named by its edges
//!   ([`ValidityReport`], [`Violation`], [`ViolationKind`]); [`validate_polygon_against`]
//!   also compares the rings' [`Nesting`] with a reference; [`is_valid`]; [`check_edges`],
//!   the incremental form for a search that moves a few vertices.
//!
//! ## Facts and reports
//! - [`ShapeInfo::of`] (`sym info`), [`min_enclosing_circle`], [`self_intersections`],
//!   [`Shape::area`], [`Shape::centroid`], [`Shape::bbox`].
//! - [`Report`] — the JSON envelope `{schema_version, tool, version, command, input, ...}`
//!   the CLI and the wasm API print around every engine's report.
//!
//! # Untrusted input
//! No function in this crate panics on user data: bad input returns an [`Error`] that says
//! what is wrong and where, and keeps the typed error it comes from ([`FormatError`],
//! [`GeometryError`], [`MeshError`], [`OptionError`], [`MiqpError`], [`RenderError`]). Limits (time, nodes)
//! are statuses in results, not errors.
//!
//! # Examples
//! ```
//! use symcore::{ExactOptions, Format, detect_exact, read_input};
//! let opts = ExactOptions::default();
//! let square = read_input("POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))", Format::Wkt, opts.read_as())?;
//! let report = detect_exact(&square, &opts)?;
//! assert_eq!((report.result.group_name(), report.result.order()), ("D4", Some(8)));
//! # Ok::<(), symcore::Error>(())
//! ```

mod approx;
mod batch;
mod clock;
mod error;
mod exact;
mod formats;
mod geometry;
mod input;
mod matching;
pub mod miqp;
mod polyhedron;
pub mod render;
mod report;
mod shape;
mod splitmix;
mod symmetrize;
mod validate;

pub use approx::{
    ApproxOptions, ApproxResult, ApproxStatus, GroupInfo, GroupingResult, Isometry, Plateau,
    Rectified, ToleranceRule, detect as detect_approx, rectify,
};
pub use batch::{
    BATCH_TIME_LIMIT_S, BatchOptions, CrsMode, FeatureOutcome, FeatureStatus, LocalFrame,
    SINGLE_TIME_LIMIT_S, SolveFrame, is_valid_output, symmetrize_feature, symmetrize_features,
    symmetrize_geometry,
};
pub use error::{
    Error, FormatError, FormatErrorKind, GeometryError, MeshError, OptionError, Position, Result,
};
pub use exact::{
    Algorithm as ExactAlgorithm, Algorithm3d as ExactAlgorithm3d, Element as GroupElement,
    Element3d as GroupElement3d, Exact3dResult, ExactOptions, ExactResult, Group3dName, GroupName,
    MirrorCertificate, MirrorPlane, Operation, OperationKind, RotationAxis, RotoreflectionAxis,
    Search3d, ToleranceUsed, certify_mirror, detect_axial_3d as detect_exact_axial, detect_exact,
    detect_points_2d as detect_exact_points, detect_points_3d as detect_exact_points_3d,
    detect_polyhedron as detect_exact_polyhedron, detect_shape as detect_exact_shape,
};
pub use formats::{
    CollectionWriter, Column, Coord, Crs, Document, ELEMENTS, Feature, FeatureCollection,
    FeatureGeometry, FeatureMeta, Format, Geometry, LayerInfo, MAX_NESTING, RawGeometry,
    ReadOptions, SeqReader, ShapeRefusal, WGS84_WKT, decode_gpkg_blob, decode_wkb,
    encode_gpkg_blob, encode_wkb, feature_from_json, feature_to_json, geometry_from_json,
    geometry_to_json, is_feature_collection, read_document, read_feature_collection,
    read_point_frames, read_points, read_points_with, read_shape, write_document,
    write_feature_collection, write_points, write_seq_feature, write_shape,
};
#[cfg(feature = "gpkg")]
pub use formats::{GpkgReader, GpkgWriter, gpkg_layers};
pub use geometry::{
    BBox, Circle, Crossing, Nesting, ValidityReport, Violation, ViolationKind, check_edges,
    is_valid, min_enclosing_circle, self_intersections, validate_polygon, validate_polygon_against,
};
pub use input::{
    Converted, Input, ReadAs, convert, convert_with, read_input, read_input_with, read_inputs,
};
pub use miqp::{MiqpError, MiqpOptions, MiqpStatus, QpOptions};
pub use polyhedron::{FaceDefect, Polyhedron, PolyhedronError, read_polyhedron};
pub use render::{
    Detection3dScene, DetectionScene, Layout, Legend, RenderError, RenderOptions, Rgba, ShapeScene,
    SymmetrizationScene, detection_svg, detection3d_svg, shape_svg, symmetrization_svg,
};
#[cfg(feature = "render")]
pub use render::{detection_png, detection3d_png, shape_png, symmetrization_png};
pub use report::{
    ApproxReport, ExactOutcome, ExactReport, InputSummary, Report, RingInfo, SCHEMA_VERSION,
    ShapeInfo,
};
pub use shape::{Dim, Edge, PointCloud, Ring, Shape};
pub use splitmix::SplitMix64;
pub use symmetrize::{
    AngleResult, AutoCandidate, Axis, AxisMode, CertificateScope, DEFAULT_LAMBDA, GroupCertificate,
    GroupChoice, GroupReport, MAX_GROUP_K, MirrorCheck, PlanarGroup, Quality, REFERENCE_RADIUS,
    RelaxationKind, Residual, SymmetrizeOptions, SymmetrizeReport, Symmetrized, symmetrize,
    symmetrize_with_progress,
};
pub use validate::{MAX_COORDINATE, ValidationWarning, validate, validate_points};
