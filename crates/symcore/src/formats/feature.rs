//! The feature model of the GIS formats (GeoJSON FeatureCollections, GeoJSONSeq,
//! GeoPackage): a layer of features, each with an id, properties and a simple-features
//! [`Geometry`], plus the layer's coordinate reference system ([`Crs`]).
//!
//! A feature whose geometry cannot be read keeps its raw encoding ([`RawGeometry`]) and the
//! error, so a batch can report it and write it back unchanged instead of stopping.
//! [`Geometry::to_shape`] turns a polygonal geometry into a [`Shape`] (one ring per
//! polygon ring, exterior first, in file order) and [`Geometry::with_shape`] puts a
//! shape with the same rings back into the same structure.

use crate::error::FormatError;
use crate::shape::{Ring, Shape};
use glam::DVec2;
use serde_json::{Map, Value};

/// One position: `x`, `y` (longitude, latitude in geographic CRSs) and an optional `z`.
/// Measures (`M`) are not kept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coord {
    /// Easting or longitude.
    pub x: f64,
    /// Northing or latitude.
    pub y: f64,
    /// Height, when the geometry has one.
    pub z: Option<f64>,
}

impl Coord {
    /// A 2D position.
    pub fn xy(x: f64, y: f64) -> Self {
        Self { x, y, z: None }
    }
}

/// A simple-features geometry (the OGC types GeoJSON, WKB and GeoPackage share).
/// Polygon rings are closed as in the files: the first position is repeated at the end.
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// A point; `None` is the empty point.
    Point(Option<Coord>),
    /// A line string.
    LineString(Vec<Coord>),
    /// A polygon: exterior ring, then holes.
    Polygon(Vec<Vec<Coord>>),
    /// Points.
    MultiPoint(Vec<Coord>),
    /// Line strings.
    MultiLineString(Vec<Vec<Coord>>),
    /// Polygons.
    MultiPolygon(Vec<Vec<Vec<Coord>>>),
    /// Any geometries.
    GeometryCollection(Vec<Geometry>),
}

/// Why a feature's geometry is no shape to symmetrize.
#[derive(Clone, Debug, PartialEq)]
pub enum ShapeRefusal {
    /// No geometry, or an empty one (`POLYGON EMPTY`, a `null` geometry).
    Empty(String),
    /// A geometry type that is no polygon or line (`Point`, `MultiPoint`), or z values that
    /// vary within one geometry.
    Unsupported(String),
}

impl std::fmt::Display for ShapeRefusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ShapeRefusal::Empty(m) | ShapeRefusal::Unsupported(m) => f.write_str(m),
        }
    }
}

impl Geometry {
    /// The OGC type name (`Polygon`, `MultiPolygon`, …).
    pub fn type_name(&self) -> &'static str {
        match self {
            Geometry::Point(_) => "Point",
            Geometry::LineString(_) => "LineString",
            Geometry::Polygon(_) => "Polygon",
            Geometry::MultiPoint(_) => "MultiPoint",
            Geometry::MultiLineString(_) => "MultiLineString",
            Geometry::MultiPolygon(_) => "MultiPolygon",
            Geometry::GeometryCollection(_) => "GeometryCollection",
        }
    }

    /// Calls `f` on every position, in file order.
    pub fn for_each_position(&self, f: &mut impl FnMut(&Coord)) {
        match self {
            Geometry::Point(p) => p.iter().for_each(f),
            Geometry::LineString(l) | Geometry::MultiPoint(l) => l.iter().for_each(f),
            Geometry::Polygon(rs) | Geometry::MultiLineString(rs) => {
                rs.iter().flatten().for_each(f)
            }
            Geometry::MultiPolygon(ps) => ps.iter().flatten().flatten().for_each(f),
            Geometry::GeometryCollection(gs) => gs.iter().for_each(|g| g.for_each_position(f)),
        }
    }

    /// Whether the geometry has no positions at all.
    pub fn is_empty(&self) -> bool {
        let mut any = false;
        self.for_each_position(&mut |_| any = true);
        !any
    }

    /// Whether any position has a z.
    pub fn has_z(&self) -> bool {
        let mut z = false;
        self.for_each_position(&mut |p| z |= p.z.is_some());
        z
    }

    /// `[min_x, max_x, min_y, max_y]` over the positions (NaNs ignored), `None` when empty.
    pub fn envelope(&self) -> Option<[f64; 4]> {
        let mut e: Option<[f64; 4]> = None;
        self.for_each_position(&mut |p| {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return;
            }
            let b = e.get_or_insert([p.x, p.x, p.y, p.y]);
            b[0] = b[0].min(p.x);
            b[1] = b[1].max(p.x);
            b[2] = b[2].min(p.y);
            b[3] = b[3].max(p.y);
        });
        e
    }

    /// The shape of a polygonal or linear geometry: every polygon ring (exterior, then its
    /// holes; polygons in order) becomes a closed ring without the closing repeat, every
    /// line string an open ring; collections are flattened. The shape is not validated
    /// (see [`crate::validate()`]).
    ///
    /// # Errors
    /// [`ShapeRefusal::Empty`] for a geometry without rings, [`ShapeRefusal::Unsupported`]
    /// for points, or for z values that are not one constant (a flat roof is kept: see
    /// [`Geometry::with_shape`]).
    pub fn to_shape(&self) -> Result<Shape, ShapeRefusal> {
        let mut rings = Vec::new();
        self.collect_rings(&mut rings)?;
        if rings.is_empty() {
            return Err(ShapeRefusal::Empty(format!(
                "empty {} (no rings)",
                self.type_name()
            )));
        }
        let mut z: Option<Option<f64>> = None;
        let mut varying = false;
        self.for_each_position(&mut |p| match z {
            None => z = Some(p.z),
            Some(first) => varying |= first.map(f64::to_bits) != p.z.map(f64::to_bits),
        });
        if varying {
            return Err(ShapeRefusal::Unsupported(
                "z values vary within the geometry (3D shapes are not symmetrized)".into(),
            ));
        }
        Ok(Shape::new(rings))
    }

    fn collect_rings(&self, out: &mut Vec<Ring>) -> Result<(), ShapeRefusal> {
        let closed = |ring: &[Coord]| {
            let mut pts: Vec<DVec2> = ring.iter().map(|p| DVec2::new(p.x, p.y)).collect();
            if pts.len() >= 2 && pts.first() == pts.last() {
                pts.pop();
            }
            Ring::closed(pts)
        };
        let open = |line: &[Coord]| Ring::open(line.iter().map(|p| DVec2::new(p.x, p.y)).collect());
        match self {
            Geometry::Point(_) | Geometry::MultiPoint(_) => {
                return Err(ShapeRefusal::Unsupported(format!(
                    "a {} is a point, not a polygon",
                    self.type_name()
                )));
            }
            Geometry::LineString(l) => {
                if !l.is_empty() {
                    out.push(open(l));
                }
            }
            Geometry::MultiLineString(ls) => {
                out.extend(ls.iter().filter(|l| !l.is_empty()).map(|l| open(l)))
            }
            Geometry::Polygon(rs) => {
                out.extend(rs.iter().filter(|r| !r.is_empty()).map(|r| closed(r)))
            }
            Geometry::MultiPolygon(ps) => out.extend(
                ps.iter()
                    .flatten()
                    .filter(|r| !r.is_empty())
                    .map(|r| closed(r)),
            ),
            Geometry::GeometryCollection(gs) => {
                for g in gs {
                    g.collect_rings(out)?;
                }
            }
        }
        Ok(())
    }

    /// This geometry's structure with the rings of `shape` (as [`Geometry::to_shape`] made
    /// them, in the same order; vertex counts may differ): closed rings get their closing
    /// repeat back, and the geometry's z (one constant, see [`Geometry::to_shape`]) is kept.
    /// `None` when the ring counts differ.
    pub fn with_shape(&self, shape: &Shape) -> Option<Geometry> {
        let mut z = None;
        self.for_each_position(&mut |p| z = z.or(p.z));
        let mut rings = shape.rings.iter();
        let out = self.rebuild(&mut rings, z)?;
        rings.next().is_none().then_some(out)
    }

    fn rebuild<'a>(
        &self,
        rings: &mut impl Iterator<Item = &'a Ring>,
        z: Option<f64>,
    ) -> Option<Geometry> {
        let pos = |p: &DVec2| Coord { x: p.x, y: p.y, z };
        let mut ring = |old: &Vec<Coord>, close: bool| -> Option<Vec<Coord>> {
            if old.is_empty() {
                return Some(Vec::new());
            }
            let r = rings.next()?;
            let mut pts: Vec<Coord> = r.points.iter().map(pos).collect();
            if close && let Some(&first) = pts.first() {
                pts.push(first);
            }
            Some(pts)
        };
        Some(match self {
            Geometry::Point(_) | Geometry::MultiPoint(_) => self.clone(),
            Geometry::LineString(l) => Geometry::LineString(ring(l, false)?),
            Geometry::MultiLineString(ls) => {
                Geometry::MultiLineString(ls.iter().map(|l| ring(l, false)).collect::<Option<_>>()?)
            }
            Geometry::Polygon(rs) => {
                Geometry::Polygon(rs.iter().map(|r| ring(r, true)).collect::<Option<_>>()?)
            }
            Geometry::MultiPolygon(ps) => Geometry::MultiPolygon(
                ps.iter()
                    .map(|p| p.iter().map(|r| ring(r, true)).collect::<Option<_>>())
                    .collect::<Option<_>>()?,
            ),
            Geometry::GeometryCollection(gs) => Geometry::GeometryCollection(
                gs.iter()
                    .map(|g| g.rebuild(rings, z))
                    .collect::<Option<_>>()?,
            ),
        })
    }

    /// A geometry from a shape: one closed ring → `Polygon`; several closed rings →
    /// a `Polygon` with holes when every later ring is a hole of the first, else a
    /// `MultiPolygon` (holes attach to the polygon before them); open rings → line strings.
    pub fn from_shape(shape: &Shape) -> Geometry {
        let holes = shape.hole_flags();
        let close = |r: &Ring| {
            let mut pts: Vec<Coord> = r.points.iter().map(|p| Coord::xy(p.x, p.y)).collect();
            if let Some(&first) = pts.first() {
                pts.push(first);
            }
            pts
        };
        let open = |r: &Ring| {
            r.points
                .iter()
                .map(|p| Coord::xy(p.x, p.y))
                .collect::<Vec<_>>()
        };
        let mut polys: Vec<Vec<Vec<Coord>>> = Vec::new();
        let mut lines: Vec<Vec<Coord>> = Vec::new();
        for (r, hole) in shape.rings.iter().zip(holes) {
            if !r.closed {
                lines.push(open(r));
            } else if hole && let Some(p) = polys.last_mut() {
                p.push(close(r));
            } else {
                polys.push(vec![close(r)]);
            }
        }
        let poly = match polys.len() {
            0 => None,
            1 => polys.pop().map(Geometry::Polygon),
            _ => Some(Geometry::MultiPolygon(polys)),
        };
        let line = match lines.len() {
            0 => None,
            1 => lines.pop().map(Geometry::LineString),
            _ => Some(Geometry::MultiLineString(lines)),
        };
        match (poly, line) {
            (Some(p), None) => p,
            (None, Some(l)) => l,
            (Some(p), Some(l)) => Geometry::GeometryCollection(vec![p, l]),
            (None, None) => Geometry::Polygon(Vec::new()),
        }
    }
}

/// A geometry as its file encoded it, kept when it could not be decoded.
#[derive(Clone, Debug, PartialEq)]
pub enum RawGeometry {
    /// A GeoJSON geometry member.
    Json(Value),
    /// A GeoPackage geometry blob.
    Blob(Vec<u8>),
}

/// A feature's geometry: absent, decoded, or undecodable (with the raw encoding).
#[derive(Clone, Debug, PartialEq)]
pub enum FeatureGeometry {
    /// `null` in GeoJSON, `NULL` in GeoPackage.
    Null,
    /// A decoded geometry.
    Geometry(Geometry),
    /// The file's encoding could not be decoded.
    Unreadable {
        /// What is wrong with it, and where.
        error: FormatError,
        /// The encoding, written back unchanged to a file of the same kind.
        raw: RawGeometry,
    },
}

/// One feature: id, properties and geometry.
#[derive(Clone, Debug, PartialEq)]
pub struct Feature {
    /// The feature's id (GeoJSON `id`, the GeoPackage primary key).
    pub id: Option<Value>,
    /// The properties (`None` for GeoJSON `null` or absent properties).
    pub properties: Option<Map<String, Value>>,
    /// The geometry.
    pub geometry: FeatureGeometry,
}

impl Feature {
    /// A feature with a geometry and no id or properties.
    pub fn new(geometry: Geometry) -> Self {
        Self {
            id: None,
            properties: None,
            geometry: FeatureGeometry::Geometry(geometry),
        }
    }
}

/// EPSG codes of common geographic (longitude/latitude) CRSs: WGS 84, ETRS89, NAD83, NAD27,
/// GDA94, GDA2020, NZGD2000, SIRGAS 2000, JGD2000/2011, CGCS2000, and WGS 84 3D.
const GEOGRAPHIC_EPSG: [i64; 13] = [
    4326, 4258, 4269, 4267, 4283, 7844, 4167, 4674, 4612, 6668, 4490, 4979, 4937,
];

/// A coordinate reference system, as GeoPackage's `gpkg_spatial_ref_sys` describes one.
/// It is carried from input to output and never used to reproject; it only says whether
/// coordinates are geographic ([`Crs::is_geographic`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Crs {
    /// The GeoPackage `srs_id` (the EPSG code for EPSG CRSs; −1 undefined Cartesian,
    /// 0 undefined geographic).
    pub srs_id: i64,
    /// Human-readable name.
    pub name: String,
    /// Defining organisation (`EPSG`, `OGC`, `NONE`).
    pub organization: String,
    /// The organisation's code.
    pub organization_coordsys_id: i64,
    /// WKT definition, or `undefined`.
    pub definition: String,
}

/// The WKT of EPSG:4326, as GeoPackage writes it.
pub const WGS84_WKT: &str = r#"GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563,AUTHORITY["EPSG","7030"]],AUTHORITY["EPSG","6326"]],PRIMEM["Greenwich",0,AUTHORITY["EPSG","8901"]],UNIT["degree",0.0174532925199433,AUTHORITY["EPSG","9122"]],AXIS["Latitude",NORTH],AXIS["Longitude",EAST],AUTHORITY["EPSG","4326"]]"#;

impl Crs {
    /// EPSG:4326 (WGS 84 longitude/latitude, the CRS of RFC 7946 GeoJSON).
    pub fn wgs84() -> Self {
        Self {
            srs_id: 4326,
            name: "WGS 84 geodetic".into(),
            organization: "EPSG".into(),
            organization_coordsys_id: 4326,
            definition: WGS84_WKT.into(),
        }
    }

    /// An EPSG CRS by code, without a WKT definition (`undefined`; readers look the code
    /// up), except 4326 whose WKT is built in.
    pub fn epsg(code: i64) -> Self {
        if code == 4326 {
            return Self::wgs84();
        }
        Self {
            srs_id: code,
            name: format!("EPSG:{code}"),
            organization: "EPSG".into(),
            organization_coordsys_id: code,
            definition: "undefined".into(),
        }
    }

    /// Parses a GeoJSON (2008) `crs` name: `urn:ogc:def:crs:EPSG::3857`, `EPSG:3857`,
    /// `urn:ogc:def:crs:OGC:1.3:CRS84` (= 4326 in longitude/latitude order).
    pub fn from_name(name: &str) -> Option<Self> {
        let n = name.trim();
        let upper = n.to_ascii_uppercase();
        if upper.ends_with("CRS84") {
            return Some(Self::wgs84());
        }
        let code = upper
            .strip_prefix("EPSG:")
            .or_else(|| upper.rsplit_once("EPSG:").map(|(_, c)| c))?;
        let code: i64 = code.trim_start_matches(':').parse().ok()?;
        Some(Self::epsg(code))
    }

    /// The name a GeoJSON `crs` member gives it (`urn:ogc:def:crs:EPSG::CODE`).
    pub fn urn(&self) -> Option<String> {
        (self.organization.eq_ignore_ascii_case("EPSG"))
            .then(|| format!("urn:ogc:def:crs:EPSG::{}", self.organization_coordsys_id))
    }

    /// Whether coordinates are longitude/latitude degrees: a geographic EPSG code, a WKT
    /// definition that starts `GEOGCS`/`GEOGCRS`/`GEODCRS` with no projection, or
    /// GeoPackage's undefined geographic CRS (`srs_id` 0).
    pub fn is_geographic(&self) -> bool {
        if self.srs_id == 0 {
            return true;
        }
        if self.organization.eq_ignore_ascii_case("EPSG")
            && GEOGRAPHIC_EPSG.contains(&self.organization_coordsys_id)
        {
            return true;
        }
        let d = self.definition.trim_start().to_ascii_uppercase();
        ["GEOGCS[", "GEOGCRS[", "GEODCRS[", "GEOGRAPHICCRS["]
            .iter()
            .any(|k| d.starts_with(k))
            && !d.contains("PROJCS[")
            && !d.contains("CONVERSION[")
    }
}

/// What a layer holds besides its features: name, CRS and attribute columns.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LayerInfo {
    /// Table name (GeoPackage) or `name` member (GeoJSON); may be empty.
    pub name: String,
    /// The declared CRS (`None`: none declared; for GeoJSON that means RFC 7946's
    /// WGS 84 longitude/latitude).
    pub crs: Option<Crs>,
    /// Attribute columns in order with their declared SQL types (GeoPackage); empty for
    /// GeoJSON, whose properties are untyped.
    pub columns: Vec<Column>,
}

/// An attribute column of a GeoPackage feature table.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// Column name.
    pub name: String,
    /// Declared type (`TEXT`, `INTEGER`, `REAL`, `BOOLEAN`, `DATE`, …).
    pub sql_type: String,
}

/// A whole layer in memory.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FeatureCollection {
    /// Name, CRS, columns.
    pub info: LayerInfo,
    /// The features in file order.
    pub features: Vec<Feature>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(pts: &[(f64, f64)]) -> Vec<Coord> {
        pts.iter().map(|&(x, y)| Coord::xy(x, y)).collect()
    }

    #[test]
    fn shapes_round_trip_through_the_structure() {
        let sq = ring(&[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0), (0.0, 0.0)]);
        let hole = ring(&[(1.0, 1.0), (1.0, 2.0), (2.0, 2.0), (1.0, 1.0)]);
        let g = Geometry::MultiPolygon(vec![vec![sq.clone(), hole.clone()], vec![sq.clone()]]);
        let s = g.to_shape().unwrap();
        assert_eq!((s.rings.len(), s.vertex_count()), (3, 11));
        assert_eq!(g.with_shape(&s).unwrap(), g);
        assert!(g.with_shape(&Shape::new(s.rings[..2].to_vec())).is_none());
        let single = Geometry::Polygon(vec![sq, hole]);
        assert_eq!(Geometry::from_shape(&single.to_shape().unwrap()), single);
        assert!(matches!(
            Geometry::Point(None).to_shape(),
            Err(ShapeRefusal::Unsupported(_))
        ));
        assert!(matches!(
            Geometry::Polygon(vec![]).to_shape(),
            Err(ShapeRefusal::Empty(_))
        ));
        assert_eq!(g.envelope(), Some([0.0, 4.0, 0.0, 4.0]));
    }

    #[test]
    fn crs_names_and_kinds() {
        assert!(
            Crs::from_name("urn:ogc:def:crs:OGC:1.3:CRS84")
                .unwrap()
                .is_geographic()
        );
        let merc = Crs::from_name("urn:ogc:def:crs:EPSG::3857").unwrap();
        assert_eq!(merc.srs_id, 3857);
        assert!(!merc.is_geographic());
        assert_eq!(merc.urn().unwrap(), "urn:ogc:def:crs:EPSG::3857");
        assert!(Crs::from_name("EPSG:4258").unwrap().is_geographic());
        assert!(Crs::from_name("hello").is_none());
        let mut custom = Crs::epsg(99999);
        custom.definition = "PROJCS[\"x\",GEOGCS[\"y\"]]".into();
        assert!(!custom.is_geographic());
        custom.definition = "GEOGCS[\"y\"]".into();
        assert!(custom.is_geographic());
    }
}
