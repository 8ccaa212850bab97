//! One symmetrization per feature, for layers of building footprints: each feature's
//! polygon (or multipolygon) is one shape, solved on its own, in parallel, with the results
//! in input order; a feature that cannot be symmetrized gets a status and a message
//! instead of stopping the others.
//!
//! # What a feature gets
//! [`symmetrize_feature`] returns a [`FeatureOutcome`]: a [`FeatureStatus`], the geometry to
//! write (the symmetrized one on success, the input unchanged otherwise), the solver's
//! [`SymmetrizeReport`], and the `sym_*` properties ([`FeatureOutcome::properties`]):
//!
//! | property | value |
//! |---|---|
//! | `sym_status` | the [`FeatureStatus`] name (`optimal`, `time_limit`, `invalid_geometry`, …) |
//! | `sym_axis_deg` | the mirror axis, degrees from the Y axis (north) counter-clockwise |
//! | `sym_pairs` | number of mirrored edge pairs |
//! | `sym_unpaired` | number of edges in no pair |
//! | `sym_max_move` | largest vertex displacement (input units; metres in a [`SolveFrame::LocalMetric`]) |
//! | `sym_valid` | whether the symmetrized polygon is valid (no crossing edges) |
//! | `sym_error` | what went wrong, for a feature that failed |
//!
//! On failure the numbers are `null` (nothing was applied); `sym_valid` is `false` for
//! [`FeatureStatus::InvalidOutput`].
//!
//! # Input checks
//! Beyond [`crate::validate()`] (finite coordinates, enough vertices), a feature's polygon
//! must not cross itself: GIS tools treat such a polygon as invalid, and symmetrizing it
//! would keep the defect. Points, empty and `null` geometries are refused with their own
//! statuses.
//!
//! # Geographic coordinates
//! Longitude/latitude degrees are not a metric plane (a degree of longitude is
//! `cos(latitude)` times a degree of latitude), so a mirror symmetric footprint on the
//! ground is not symmetric in degrees. Such a feature is solved in a local equirectangular
//! frame about the centre of its bounding box: `x = (λ − λ0)·k·cos φ0`, `y = (φ − φ0)·k`
//! with `k = π R / 180` metres per degree (R = 6,371,008.8 m, the mean Earth radius), and
//! mapped back through the inverse of that affine map; a vertex the solver did not move
//! keeps its input coordinates bit for bit. Distances (`sym_max_move`, a `max_move`
//! option) are then metres. Over a footprint (< 1 km) the frame's scale error is below
//! 2·10⁻⁴ (the change of cos φ across the feature). Features that cross the antimeridian
//! are not unwrapped. Which features are geographic is [`CrsMode`]'s choice.
//!
//! # Determinism
//! Each feature's own axis sweep runs on one thread (the parallelism is across features),
//! so the outcomes are the same on any thread count, unless a time limit stops a search.

use crate::error::Error;
use crate::formats::{Crs, Feature, FeatureGeometry, Geometry, ShapeRefusal};
use crate::geometry::self_intersections;
use crate::miqp::MiqpStatus;
use crate::report::{InputSummary, Report};
use crate::shape::Shape;
use crate::symmetrize::{SymmetrizeOptions, SymmetrizeReport, symmetrize};
use crate::validate::validate;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value, json};

/// Default time limit per feature in a batch (seconds).
pub const BATCH_TIME_LIMIT_S: f64 = 2.0;

/// Default overall time limit of one shape symmetrized alone (seconds).
pub const SINGLE_TIME_LIMIT_S: f64 = 120.0;

/// Mean Earth radius (IUGG), metres.
const EARTH_RADIUS_M: f64 = 6_371_008.8;

/// Whether features are in longitude/latitude degrees (solved in a local metric frame).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrsMode {
    /// The layer's declared CRS decides ([`Crs::is_geographic`]); with none declared, a
    /// GeoJSON layer (RFC 7946: WGS 84 longitude/latitude) is geographic when the
    /// feature's coordinates lie within ±180° × ±90°, and every other layer is planar.
    #[default]
    Auto,
    /// Always longitude/latitude.
    Geographic,
    /// Always planar coordinates.
    Planar,
}

/// The frame a feature was solved in.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SolveFrame {
    /// The input coordinates themselves (distances in input units).
    Planar,
    /// A local equirectangular frame in metres (see the module docs).
    LocalMetric(LocalFrame),
}

/// A local equirectangular frame about `(lon0, lat0)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LocalFrame {
    /// Centre longitude, degrees.
    pub lon0_deg: f64,
    /// Centre latitude, degrees.
    pub lat0_deg: f64,
    /// Metres per degree of longitude at the centre.
    pub m_per_deg_lon: f64,
    /// Metres per degree of latitude.
    pub m_per_deg_lat: f64,
}

impl LocalFrame {
    /// The frame about the centre of the shape's bounding box.
    fn about(shape: &Shape) -> Option<Self> {
        let b = shape.bbox()?;
        let c = (b.min + b.max) * 0.5;
        let k = std::f64::consts::PI * EARTH_RADIUS_M / 180.0;
        Some(Self {
            lon0_deg: c.x,
            lat0_deg: c.y,
            m_per_deg_lon: k * c.y.to_radians().cos(),
            m_per_deg_lat: k,
        })
    }

    fn forward(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            (p.x - self.lon0_deg) * self.m_per_deg_lon,
            (p.y - self.lat0_deg) * self.m_per_deg_lat,
        )
    }

    fn inverse(&self, q: DVec2) -> DVec2 {
        DVec2::new(
            self.lon0_deg + q.x / self.m_per_deg_lon,
            self.lat0_deg + q.y / self.m_per_deg_lat,
        )
    }
}

/// What happened to one feature.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[non_exhaustive]
pub enum FeatureStatus {
    /// Symmetrized; proven optimal over the swept axes.
    Optimal,
    /// Symmetrized; the answer is exactly symmetric but not proven optimal (numerical
    /// trouble in some node).
    Feasible,
    /// The time limit stopped the search; the input is kept.
    TimeLimit,
    /// The node limit stopped the search; the input is kept.
    NodeLimit,
    /// The solver found no symmetric answer; the input is kept.
    NoSolution,
    /// The input is no valid polygon (non-finite or huge coordinates, too few vertices,
    /// crossing edges, latitudes beyond ±90°).
    InvalidGeometry,
    /// The symmetrized polygon would be invalid (crossing edges); the input is kept.
    InvalidOutput,
    /// No geometry, or an empty one.
    Empty,
    /// A geometry that is no polygon (a point), or a 3D one with varying z.
    Unsupported,
    /// The geometry's encoding could not be decoded.
    Unreadable,
}

impl FeatureStatus {
    /// The snake_case name (as in JSON and `sym_status`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Optimal => "optimal",
            Self::Feasible => "feasible",
            Self::TimeLimit => "time_limit",
            Self::NodeLimit => "node_limit",
            Self::NoSolution => "no_solution",
            Self::InvalidGeometry => "invalid_geometry",
            Self::InvalidOutput => "invalid_output",
            Self::Empty => "empty",
            Self::Unsupported => "unsupported",
            Self::Unreadable => "unreadable",
        }
    }

    /// Whether the feature was symmetrized (its geometry replaced).
    pub fn is_success(self) -> bool {
        matches!(self, Self::Optimal | Self::Feasible)
    }
}

impl std::fmt::Display for FeatureStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The one place that says whether a symmetrized shape is valid output.
pub fn is_valid_output(report: &SymmetrizeReport) -> bool {
    report.self_intersections.is_empty()
}

/// How a batch runs: the symmetrization's options (their `time_limit_s` is per feature;
/// each feature's sweep runs on one thread), how coordinates are read, and the layer they
/// come from.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct BatchOptions {
    /// Options of every feature's symmetrization (`threads` is ignored: see above).
    /// Default: [`SymmetrizeOptions::default`] (valid output, contracted edges removed: a GIS
    /// layer wants no repeated vertices) with a [`BATCH_TIME_LIMIT_S`] time limit.
    pub symmetrize: SymmetrizeOptions,
    /// Geographic or planar coordinates.
    pub crs_mode: CrsMode,
    /// The layer's declared CRS.
    pub layer_crs: Option<Crs>,
    /// The layer is GeoJSON (RFC 7946), whose undeclared CRS is WGS 84.
    pub rfc7946: bool,
    /// Worker threads across features (default: rayon's default; 1 = sequential).
    pub threads: Option<usize>,
}

impl Default for BatchOptions {
    fn default() -> Self {
        Self {
            symmetrize: SymmetrizeOptions::default().time_limit_s(Some(BATCH_TIME_LIMIT_S)),
            crs_mode: CrsMode::Auto,
            layer_crs: None,
            rfc7946: false,
            threads: None,
        }
    }
}

impl BatchOptions {
    /// Whether `g` is solved as longitude/latitude (see [`CrsMode`]).
    pub fn is_geographic(&self, g: &Geometry) -> bool {
        match self.crs_mode {
            CrsMode::Geographic => true,
            CrsMode::Planar => false,
            CrsMode::Auto => match &self.layer_crs {
                Some(c) => c.is_geographic(),
                None if self.rfc7946 => {
                    let mut inside = true;
                    g.for_each_position(&mut |p| {
                        inside &= !(p.x.abs() > 180.0 || p.y.abs() > 90.0);
                    });
                    inside
                }
                None => false,
            },
        }
    }
}

/// The result of one feature.
#[derive(Clone, Debug)]
pub struct FeatureOutcome {
    /// What happened.
    pub status: FeatureStatus,
    /// What went wrong (failures only).
    pub error: Option<String>,
    /// The geometry to write: the symmetrized one, or the input unchanged.
    pub geometry: FeatureGeometry,
    /// The solver's report (when the solver ran).
    pub report: Option<SymmetrizeReport>,
    /// The frame it was solved in (when the shape was read).
    pub frame: Option<SolveFrame>,
    /// Rings, vertices and edges of the input shape (when it was read).
    pub input: Option<(usize, usize, usize)>,
}

impl FeatureOutcome {
    fn refused(status: FeatureStatus, error: String, geometry: &FeatureGeometry) -> Self {
        Self {
            status,
            error: Some(error),
            geometry: geometry.clone(),
            report: None,
            frame: None,
            input: None,
        }
    }

    /// The `sym_*` properties (see the module docs).
    pub fn properties(&self) -> Map<String, Value> {
        let ok = self.status.is_success();
        let r = self.report.as_ref().filter(|_| ok);
        let mut m = Map::new();
        m.insert("sym_status".into(), json!(self.status.name()));
        m.insert("sym_axis_deg".into(), json!(r.map(|r| r.axis.angle_deg)));
        m.insert("sym_pairs".into(), json!(r.map(|r| r.pairs.len())));
        m.insert("sym_unpaired".into(), json!(r.map(|r| r.unpaired.len())));
        m.insert(
            "sym_max_move".into(),
            json!(r.map(|r| r.quality.max_displacement)),
        );
        let valid = match self.status {
            FeatureStatus::InvalidOutput => Some(false),
            _ => r.map(is_valid_output),
        };
        m.insert("sym_valid".into(), json!(valid));
        m.insert("sym_error".into(), json!(self.error));
        m
    }

    /// The output feature: the outcome's geometry, the input's id, and its properties with
    /// the `sym_*` ones added (replacing same-named ones) unless `no_props`.
    pub fn apply(&self, input: &Feature, no_props: bool) -> Feature {
        let properties = if no_props {
            input.properties.clone()
        } else {
            let mut p = input.properties.clone().unwrap_or_default();
            p.extend(self.properties());
            Some(p)
        };
        Feature {
            id: input.id.clone(),
            properties,
            geometry: self.geometry.clone(),
        }
    }

    /// The JSON report of this feature, in the CLI's envelope: `feature` (its index), `id`,
    /// `outcome` (the [`FeatureStatus`]), `error`, `frame`, and the solver's report fields
    /// (whose `status` is the solver's).
    pub fn report_json(
        &self,
        feature: usize,
        id: Option<&Value>,
        path: &str,
        format: &str,
    ) -> Value {
        let (rings, vertices, edges) = self.input.unwrap_or((0, 0, 0));
        let input = InputSummary {
            path: path.to_string(),
            format: format.to_string(),
            rings,
            vertices,
            edges,
            faces: None,
            frame: None,
            labels: None,
        };
        #[derive(Serialize)]
        struct Line<'a> {
            feature: usize,
            id: Option<&'a Value>,
            outcome: FeatureStatus,
            error: Option<&'a str>,
            frame: Option<&'a SolveFrame>,
            #[serde(flatten)]
            result: Option<&'a SymmetrizeReport>,
        }
        let line = Line {
            feature,
            id,
            outcome: self.status,
            error: self.error.as_deref(),
            frame: self.frame.as_ref(),
            result: self.report.as_ref(),
        };
        serde_json::to_value(Report::new("symmetrize", input, line)).unwrap_or(Value::Null)
    }
}

/// Symmetrizes one feature's geometry with `options` (threads as given), in a local metric
/// frame when `geographic` (see the module docs).
///
/// # Examples
/// ```
/// use symcore::{FeatureGeometry, FeatureStatus, Geometry, Coord, SymmetrizeOptions, symmetrize_geometry};
/// let p = |x, y| Coord::xy(x, y);
/// let house = Geometry::Polygon(vec![vec![
///     p(0.0, 0.0), p(10.0, 0.1), p(10.0, 6.0), p(5.0, 9.0), p(-0.1, 6.0), p(0.0, 0.0),
/// ]]);
/// let out = symmetrize_geometry(&FeatureGeometry::Geometry(house), &SymmetrizeOptions::default(), false);
/// assert_eq!(out.status, FeatureStatus::Optimal);
/// assert_eq!(out.properties()["sym_pairs"], 2);
/// let point = FeatureGeometry::Geometry(Geometry::Point(Some(p(1.0, 2.0))));
/// let out = symmetrize_geometry(&point, &SymmetrizeOptions::default(), false);
/// assert_eq!(out.status, FeatureStatus::Unsupported);
/// assert_eq!(out.geometry, point); // written back unchanged
/// ```
pub fn symmetrize_geometry(
    geometry: &FeatureGeometry,
    options: &SymmetrizeOptions,
    geographic: bool,
) -> FeatureOutcome {
    use FeatureStatus as S;
    let g = match geometry {
        FeatureGeometry::Null => {
            return FeatureOutcome::refused(S::Empty, "no geometry (null)".into(), geometry);
        }
        FeatureGeometry::Unreadable { error, .. } => {
            return FeatureOutcome::refused(S::Unreadable, error.to_string(), geometry);
        }
        FeatureGeometry::Geometry(g) => g,
    };
    let raw = match g.to_shape() {
        Ok(s) => s,
        Err(ShapeRefusal::Empty(m)) => return FeatureOutcome::refused(S::Empty, m, geometry),
        Err(ShapeRefusal::Unsupported(m)) => {
            return FeatureOutcome::refused(S::Unsupported, m, geometry);
        }
    };
    let invalid = |m: String| FeatureOutcome::refused(S::InvalidGeometry, m, geometry);
    let shape = match validate(&raw) {
        Ok((s, _)) => s,
        Err(e) => return invalid(e.to_string()),
    };
    let input = Some((shape.rings.len(), shape.vertex_count(), shape.edge_count()));
    let crossings = self_intersections(&shape);
    if let Some(c) = crossings.first() {
        return invalid(format!(
            "the polygon crosses itself ({} crossing edge pairs; edges {} and {} cross)",
            crossings.len(),
            c.a,
            c.b
        ));
    }
    let local = if geographic {
        if let Some(lat) = shape.vertices().map(|p| p.y).find(|y| y.abs() > 90.0) {
            return invalid(format!(
                "latitude {lat} outside ±90° in geographic coordinates"
            ));
        }
        LocalFrame::about(&shape)
    } else {
        None
    };
    let solve_shape = match &local {
        Some(f) => shape.map_points(|p| f.forward(p)),
        None => shape.clone(),
    };
    let frame = Some(local.map_or(SolveFrame::Planar, SolveFrame::LocalMetric));
    let failed = |status: S, error: String, report: Option<SymmetrizeReport>| FeatureOutcome {
        status,
        error: Some(error),
        geometry: geometry.clone(),
        report,
        frame,
        input,
    };
    let out = match symmetrize(&solve_shape, options) {
        Ok(o) => o,
        Err(Error::Geometry(e)) => return failed(S::InvalidGeometry, e.to_string(), None),
        Err(e) => return failed(S::NoSolution, e.to_string(), None),
    };
    let r = out.report;
    let status = match r.status {
        MiqpStatus::Optimal => S::Optimal,
        MiqpStatus::Feasible => S::Feasible,
        MiqpStatus::TimeLimit => S::TimeLimit,
        MiqpStatus::NodeLimit => S::NodeLimit,
        MiqpStatus::Infeasible | MiqpStatus::Pruned | MiqpStatus::Unknown => S::NoSolution,
    };
    if !status.is_success() {
        let m = format!(
            "the search stopped ({}) with the best answer at objective {:.6}, bound {:.6}; input kept",
            r.status.name(),
            r.objective,
            r.bound
        );
        return failed(status, m, Some(r));
    }
    if !is_valid_output(&r) || r.returned_input {
        let m = format!(
            "the symmetrized polygon would cross itself ({} crossing edge pairs); input kept",
            r.self_intersections.len()
        );
        return failed(S::InvalidOutput, m, Some(r));
    }
    let back = match &local {
        Some(f) if out.shape.vertex_count() == solve_shape.vertex_count() => {
            let mut moved = solve_shape.vertices().zip(shape.vertices());
            out.shape.map_points(|q| match moved.next() {
                Some((before, orig)) if before == q => orig,
                _ => f.inverse(q),
            })
        }
        Some(f) => out.shape.map_points(|q| f.inverse(q)),
        None => out.shape,
    };
    match g.with_shape(&back) {
        Some(sym) => FeatureOutcome {
            status,
            error: None,
            geometry: FeatureGeometry::Geometry(sym),
            report: Some(r),
            frame,
            input,
        },
        None => failed(
            S::InvalidOutput,
            "the output's rings do not match the input's".into(),
            Some(r),
        ),
    }
}

/// Symmetrizes one feature of a batch (its sweep on one thread).
pub fn symmetrize_feature(feature: &Feature, options: &BatchOptions) -> FeatureOutcome {
    let geographic = match &feature.geometry {
        FeatureGeometry::Geometry(g) => options.is_geographic(g),
        _ => false,
    };
    let opts = options.symmetrize.clone().threads(Some(1));
    symmetrize_geometry(&feature.geometry, &opts, geographic)
}

/// Symmetrizes every feature, in parallel across features (rayon, `options.threads`), and
/// returns the outcomes in input order; `done` is called once per finished feature (from
/// any thread), for progress.
///
/// # Errors
/// [`Error::Option`] for absurd symmetrization options (checked once, before any feature).
pub fn symmetrize_features(
    features: &[Feature],
    options: &BatchOptions,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<FeatureOutcome>, Error> {
    options.symmetrize.validate()?;
    let one = |f: &Feature| {
        let o = symmetrize_feature(f, options);
        done();
        o
    };
    #[cfg(feature = "parallel")]
    if options.threads != Some(1) {
        use rayon::prelude::*;
        let run = || features.par_iter().map(one).collect::<Vec<_>>();
        let pool = options
            .threads
            .and_then(|t| rayon::ThreadPoolBuilder::new().num_threads(t).build().ok());
        return Ok(match pool {
            Some(pool) => pool.install(run),
            None => run(),
        });
    }
    Ok(features.iter().map(one).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::Coord;

    fn poly(pts: &[(f64, f64)]) -> Geometry {
        let mut ring: Vec<Coord> = pts.iter().map(|&(x, y)| Coord::xy(x, y)).collect();
        ring.push(ring[0]);
        Geometry::Polygon(vec![ring])
    }

    #[test]
    fn geographic_features_are_symmetric_on_the_ground() {
        // A kite symmetric about north-south on the ground at 60° N: in degrees its
        // east-west extent is doubled (cos 60° = 1/2). Perturb one vertex.
        let lat0 = 60.0;
        let k = std::f64::consts::PI * EARTH_RADIUS_M / 180.0;
        let deg = |x_m: f64, y_m: f64| (10.0 + x_m / (k * 0.5), lat0 + y_m / k);
        let g = poly(&[
            deg(0.0, -20.0),
            deg(10.5, 0.0),
            deg(0.0, 10.0),
            deg(-10.0, 0.3),
        ]);
        let opts = SymmetrizeOptions::default();
        let out = symmetrize_geometry(&FeatureGeometry::Geometry(g.clone()), &opts, true);
        assert_eq!(out.status, FeatureStatus::Optimal);
        let r = out.report.as_ref().unwrap();
        // The moves are in metres: about 0.25 m (half the 0.5 m asymmetry), not degrees.
        assert!(
            r.quality.max_displacement > 0.1 && r.quality.max_displacement < 0.5,
            "{}",
            r.quality.max_displacement
        );
        assert!(r.axis.angle_deg.abs() < 2.0 || (r.axis.angle_deg - 180.0).abs() < 2.0);
        let FeatureGeometry::Geometry(Geometry::Polygon(rings)) = &out.geometry else {
            panic!()
        };
        // On the ground (the local frame), vertices 1 and 3 are mirror images across the
        // reported axis, whose point and direction are in that frame's metres.
        let f = LocalFrame::about(&g.to_shape().unwrap()).unwrap();
        let m = |p: &Coord| f.forward(DVec2::new(p.x, p.y));
        let (o, d) = (
            DVec2::from(r.axis.point),
            DVec2::from(r.axis.direction).normalize(),
        );
        let reflect = |p: DVec2| o + 2.0 * (p - o).dot(d) * d - (p - o);
        let (a, b) = (m(&rings[0][1]), m(&rings[0][3]));
        assert!(reflect(a).distance(b) < 1e-6, "{a} {b}");
        // Planar solving of the same degrees is a different (skewed) answer.
        let planar = symmetrize_geometry(&FeatureGeometry::Geometry(g), &opts, false);
        assert_ne!(planar.geometry, out.geometry);
    }

    #[test]
    fn bad_features_get_statuses() {
        let opts = BatchOptions::default();
        let cases = [
            (
                FeatureGeometry::Geometry(poly(&[(0.0, 0.0), (f64::NAN, 0.0), (1.0, 1.0)])),
                FeatureStatus::InvalidGeometry,
            ),
            (
                FeatureGeometry::Geometry(poly(&[(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)])),
                FeatureStatus::InvalidGeometry,
            ),
            (FeatureGeometry::Null, FeatureStatus::Empty),
            (
                FeatureGeometry::Geometry(Geometry::MultiPolygon(vec![])),
                FeatureStatus::Empty,
            ),
            (
                FeatureGeometry::Geometry(Geometry::Point(Some(Coord::xy(1.0, 1.0)))),
                FeatureStatus::Unsupported,
            ),
        ];
        let features: Vec<Feature> = cases
            .iter()
            .map(|(g, _)| Feature {
                id: None,
                properties: None,
                geometry: g.clone(),
            })
            .collect();
        let out = symmetrize_features(&features, &opts, &|| {}).unwrap();
        for ((g, want), o) in cases.iter().zip(&out) {
            assert_eq!(o.status, *want, "{:?}", o.error);
            assert_eq!(format!("{:?}", o.geometry), format!("{g:?}")); // NaN != NaN
            let p = o.properties();
            assert_eq!(p["sym_status"], want.name());
            assert!(p["sym_error"].is_string());
            assert!(p["sym_max_move"].is_null());
        }
    }
}
