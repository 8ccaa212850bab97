//! # symcore — symmetry detection and symmetrization for 2D shapes and 2D/3D point sets
//!
//! The map of the library (one concept per module):
//!
//! | module | what it is for |
//! |---|---|
//! | [`shape`] | the data model: rings of vertices, global vertex/edge numbering, point clouds |
//! | [`geometry`] | bounding box, area/centroid, minimum enclosing circle, transforms, self-intersections |
//! | [`validate`] | input checks and normalisation with typed errors and warnings |
//! | [`formats`] | readers and writers: OBJ, plain text, GeoJSON, WKT, SVG |
//! | [`exact`] | exact symmetry detection (Wolter–Woo–Volz KMP): polygons, planar point sets, 3D axial; mirror certificates |
//! | [`approx`] | approximate symmetry detection (Mills et al.): consistent groupings, proto-symmetries, rectification |
//! | [`symmetrize`] | polygon symmetrization (Huang, Stoter, Nan): hypotheses, MIQP by branch-and-bound, axis sweep |
//! | [`report`] | the JSON report envelope shared by the CLI and the wasm API |
//! | [`miqp`] | exact MIQP solver: dense active-set QP + branch-and-bound with indicators |
//! | [`clock`] | wasm-safe time limits |
//! | [`splitmix`] | a tiny seeded generator with a platform-independent stream |
//! | [`render`] | PNG (feature `render`) and SVG pictures of shapes, symmetrizations, detections |
//! | [`error`] | typed errors |
//!
//! The engines (exact detection, approximate detection, the MIQP solver, symmetrization,
//! rendering) each live in a module of their own.
//!
//! # Untrusted input
//! No function in this crate panics on user data: bad input returns an [`Error`] that says
//! what is wrong and where. Limits (time, nodes) are statuses in results, not errors.

pub mod approx;
pub mod clock;
pub mod error;
pub mod exact;
pub mod formats;
pub mod geometry;
pub mod miqp;
pub mod polyhedron;
pub mod render;
pub mod report;
pub mod shape;
pub mod splitmix;
pub mod symmetrize;
pub mod validate;

pub use error::{Error, Result};
pub use shape::{Dim, Edge, PointCloud, Ring, Shape};
