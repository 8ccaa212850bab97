//! Where the test data lives, and the project's own readers for it: shapes and points are
//! read with `symcore::read_shape` / `symcore::read_points` (the format from the file's
//! extension), never with a loader of the test's own; only the metadata of the shared point
//! sets (their tolerance and expected groupings) is read here, with serde.

use serde::Deserialize;
use symcore::{Format, PointCloud, Shape};

/// The root package (the repository root).
pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");
/// The symmetrization paper's 12 OBJ shapes (third-party: read by path, never copied).
pub const PAPER: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/paper");
/// The shared point sets with known approximate symmetries (after Mills et al. 2001).
pub const POINTSETS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/pointsets");
/// The project's own example files (`assets/README.md`).
pub const ASSETS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets");
/// The bad-input corpus and its `manifest.json`.
pub const BAD_INPUTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/bad_inputs");
/// The renderer's golden images.
pub const GOLDEN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden");

/// A file's text; panics with the path.
pub fn read_text(path: &str) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The format a file's extension names; panics with the path.
pub fn format_of(path: &str) -> Format {
    Format::from_path(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A shape file read by its extension (as read: not validated).
pub fn read_shape_file(path: &str) -> Shape {
    symcore::read_shape(&read_text(path), format_of(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A point-set file read by its extension.
pub fn read_points_file(path: &str) -> PointCloud {
    symcore::read_points(&read_text(path), format_of(path))
        .unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The names of the paper's shapes (`PAPER/{name}.obj`), sorted.
pub fn paper_names() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(PAPER)
        .unwrap_or_else(|e| panic!("{PAPER}: {e}"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "obj"))
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    names.sort();
    names
}

/// `assets/{name}` as a shape (as read).
pub fn asset(name: &str) -> Shape {
    read_shape_file(&format!("{ASSETS}/{name}"))
}

/// A shape validated (repeated vertices merged); panics if it is invalid.
pub fn valid(shape: &Shape) -> Shape {
    symcore::validate(shape).unwrap_or_else(|e| panic!("{e}")).0
}

/// One of the shared point sets: the points (read by `symcore::read_points`) and the
/// metadata the approximate detector is checked against (`POINTSETS/README.md`).
pub struct PointSet {
    /// The set's `name`.
    pub name: String,
    /// Its path.
    pub path: String,
    /// The points.
    pub cloud: PointCloud,
    /// A stage-2 tolerance (absolute length) at which every listed grouping has its count.
    pub eps: f64,
    /// Groupings whose merge distance is at or above this are not listed (∞ when absent).
    pub max_tol: f64,
    /// The listed groupings, in the detector's order.
    pub expected: Vec<Expected>,
}

/// One listed grouping of a [`PointSet`].
#[derive(Clone, Debug, Deserialize)]
pub struct Expected {
    /// Points in the grouping.
    pub points: usize,
    /// Distinct approximate isometries.
    pub symmetries: usize,
    /// Schoenflies symbol of the grouping as a 3D set (planar sets at z = 0).
    pub point_group_3d: String,
    /// The range of stage-2 tolerances giving that count.
    pub eps_window: [f64; 2],
}

#[derive(Deserialize)]
struct Meta {
    name: String,
    eps: f64,
    grouping_max_tol: Option<f64>,
    #[serde(default)]
    expected: Vec<Expected>,
}

/// Every shared point set, sorted by file name.
pub fn point_sets() -> Vec<PointSet> {
    let mut paths: Vec<String> = std::fs::read_dir(POINTSETS)
        .unwrap_or_else(|e| panic!("{POINTSETS}: {e}"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    paths.sort();
    assert!(paths.len() >= 20, "expected the shared sets in {POINTSETS}");
    paths.into_iter().map(|path| point_set_at(&path)).collect()
}

/// The shared point set `POINTSETS/{name}.json`.
pub fn point_set(name: &str) -> PointSet {
    point_set_at(&format!("{POINTSETS}/{name}.json"))
}

fn point_set_at(path: &str) -> PointSet {
    let text = read_text(path);
    let meta: Meta = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    PointSet {
        name: meta.name,
        cloud: symcore::read_points(&text, Format::Json).unwrap_or_else(|e| panic!("{path}: {e}")),
        path: path.to_string(),
        eps: meta.eps,
        max_tol: meta.grouping_max_tol.unwrap_or(f64::INFINITY),
        expected: meta.expected,
    }
}
