//! GeoPackage (OGC 12-128r18) feature tables through a bundled SQLite (`rusqlite`), with
//! the geometry blobs of [`super::wkb`]; no GDAL. Behind the `gpkg` cargo feature (the
//! wasm build leaves it out).
//!
//! **Reading** ([`GpkgReader`]) opens a feature table listed in `gpkg_contents` (the first,
//! or one by name), its geometry column from `gpkg_geometry_columns`, its CRS from
//! `gpkg_spatial_ref_sys` and its attribute columns with their declared types. Rows are
//! read in primary-key order in chunks, so memory stays bounded. The integer primary key
//! is the feature's `id`; `BOOLEAN` columns read as JSON booleans, other values as
//! numbers, strings or `null` (BLOB attributes as lowercase hex strings).
//!
//! **Writing** ([`GpkgWriter`]) creates a new file (replacing one that exists) with the
//! three mandatory metadata tables, the CRS row, one feature table (`fid` primary key,
//! `geom` geometry column, the attributes) and its extent, all in one transaction.
//! Columns are declared from the layer's columns and added as new property keys appear
//! (typed from their first non-null value). Integer feature ids become the `fid` when
//! they are unique; others get a fresh `fid`.

use super::feature::{
    Column, Crs, Feature, FeatureGeometry, Geometry, LayerInfo, RawGeometry, WGS84_WKT,
};
use super::wkb::{decode_gpkg_blob, encode_gpkg_blob};
use crate::error::{FormatError, FormatErrorKind};
use rusqlite::types::{Value as Sql, ValueRef};
use rusqlite::{Connection, OpenFlags, params_from_iter};
use serde_json::{Map, Number, Value};
use std::collections::VecDeque;
use std::path::Path;

const NAME: &str = "gpkg";
/// Rows fetched per query while reading.
const CHUNK: i64 = 1024;

fn sql_err(e: rusqlite::Error) -> FormatError {
    FormatError::new(NAME, 0, FormatErrorKind::Structure, format!("SQLite: {e}"))
}

fn structure(msg: impl Into<String>) -> FormatError {
    FormatError::new(NAME, 0, FormatErrorKind::Structure, msg)
}

/// A quoted SQL identifier.
fn ident(name: &str) -> String {
    format!("\"{}\"", name.replace('"', "\"\""))
}

/// The feature tables of a GeoPackage, in `gpkg_contents` order.
///
/// # Errors
/// A [`FormatError`] when the file is no SQLite database or has no `gpkg_contents`.
pub fn gpkg_layers(path: &Path) -> Result<Vec<String>, FormatError> {
    let conn = open_read(path)?;
    layers(&conn)
}

fn layers(conn: &Connection) -> Result<Vec<String>, FormatError> {
    let mut st = conn
        .prepare("SELECT table_name FROM gpkg_contents WHERE data_type = 'features' ORDER BY rowid")
        .map_err(|e| structure(format!("not a GeoPackage (no gpkg_contents): {e}")))?;
    let names = st
        .query_map([], |r| r.get::<_, String>(0))
        .map_err(sql_err)?
        .collect::<Result<Vec<_>, _>>()
        .map_err(sql_err)?;
    Ok(names)
}

fn open_read(path: &Path) -> Result<Connection, FormatError> {
    Connection::open_with_flags(path, OpenFlags::SQLITE_OPEN_READ_ONLY)
        .map_err(|e| FormatError::new(NAME, 0, FormatErrorKind::Syntax, format!("{e}")))
}

/// Reads one feature table of a GeoPackage, feature by feature (see the module docs).
pub struct GpkgReader {
    conn: Connection,
    info: LayerInfo,
    select: String,
    /// Whether the first selected value after the geometry is the primary key.
    pk: Option<String>,
    booleans: Vec<bool>,
    after: i64,
    buffer: VecDeque<Feature>,
    done: bool,
    total: u64,
}

impl GpkgReader {
    /// Opens `layer` (default: the first feature table) of the GeoPackage at `path`.
    ///
    /// # Errors
    /// A [`FormatError`] when the file is no GeoPackage, has no such feature table, or its
    /// metadata is inconsistent.
    pub fn open(path: &Path, layer: Option<&str>) -> Result<Self, FormatError> {
        let conn = open_read(path)?;
        let names = layers(&conn)?;
        let table = match layer {
            Some(l) => names
                .iter()
                .find(|n| n.as_str() == l)
                .cloned()
                .ok_or_else(|| {
                    structure(format!(
                        "no feature table `{l}` (tables: {})",
                        names.join(", ")
                    ))
                })?,
            None => names.first().cloned().ok_or_else(|| {
                FormatError::new(NAME, 0, FormatErrorKind::Empty, "no feature table")
            })?,
        };
        let (geom, srs_id): (String, i64) = conn
            .query_row(
                "SELECT column_name, srs_id FROM gpkg_geometry_columns WHERE table_name = ?1",
                [&table],
                |r| Ok((r.get(0)?, r.get(1)?)),
            )
            .map_err(|e| structure(format!("`{table}` has no gpkg_geometry_columns row: {e}")))?;
        let crs = conn
            .query_row(
                "SELECT srs_name, organization, organization_coordsys_id, definition \
                 FROM gpkg_spatial_ref_sys WHERE srs_id = ?1",
                [srs_id],
                |r| {
                    Ok(Crs {
                        srs_id,
                        name: r.get(0)?,
                        organization: r.get(1)?,
                        organization_coordsys_id: r.get(2)?,
                        definition: r.get(3)?,
                    })
                },
            )
            .ok();
        let mut pk = None;
        let mut columns = Vec::new();
        {
            let mut st = conn
                .prepare(&format!("PRAGMA table_info({})", ident(&table)))
                .map_err(sql_err)?;
            let rows = st
                .query_map([], |r| {
                    Ok((
                        r.get::<_, String>(1)?,
                        r.get::<_, String>(2).unwrap_or_default(),
                        r.get::<_, i64>(5)?,
                    ))
                })
                .map_err(sql_err)?;
            for row in rows {
                let (name, sql_type, is_pk) = row.map_err(sql_err)?;
                if name.eq_ignore_ascii_case(&geom) {
                    continue;
                }
                if is_pk == 1 && sql_type.eq_ignore_ascii_case("INTEGER") && pk.is_none() {
                    pk = Some(name);
                    continue;
                }
                columns.push(Column { name, sql_type });
            }
        }
        let mut select = format!("SELECT rowid, {}", ident(&geom));
        if let Some(p) = &pk {
            select.push_str(&format!(", {}", ident(p)));
        }
        for c in &columns {
            select.push_str(&format!(", {}", ident(&c.name)));
        }
        select.push_str(&format!(
            " FROM {} WHERE rowid > ?1 ORDER BY rowid LIMIT {CHUNK}",
            ident(&table)
        ));
        let total: i64 = conn
            .query_row(
                &format!("SELECT COUNT(*) FROM {}", ident(&table)),
                [],
                |r| r.get(0),
            )
            .map_err(sql_err)?;
        let booleans = columns
            .iter()
            .map(|c| c.sql_type.eq_ignore_ascii_case("BOOLEAN"))
            .collect();
        Ok(Self {
            conn,
            info: LayerInfo {
                name: table,
                crs,
                columns,
            },
            select,
            pk,
            booleans,
            after: i64::MIN,
            buffer: VecDeque::new(),
            done: false,
            total: total.max(0) as u64,
        })
    }

    /// The layer's name, CRS and attribute columns.
    pub fn info(&self) -> &LayerInfo {
        &self.info
    }

    /// Number of features in the table.
    pub fn len(&self) -> u64 {
        self.total
    }

    /// Whether the table has no features.
    pub fn is_empty(&self) -> bool {
        self.total == 0
    }

    fn fill(&mut self) -> Result<(), FormatError> {
        let mut st = self.conn.prepare_cached(&self.select).map_err(sql_err)?;
        let mut rows = st.query([self.after]).map_err(sql_err)?;
        let mut n = 0;
        let has_pk = self.pk.is_some() as usize;
        while let Some(row) = rows.next().map_err(sql_err)? {
            n += 1;
            self.after = row.get(0).map_err(sql_err)?;
            let geometry = match row.get_ref(1).map_err(sql_err)? {
                ValueRef::Null => FeatureGeometry::Null,
                ValueRef::Blob(b) => match decode_gpkg_blob(b) {
                    Ok((_, g)) => FeatureGeometry::Geometry(g),
                    Err(mut error) => {
                        error.message = format!("feature {}: {}", self.after, error.message);
                        FeatureGeometry::Unreadable {
                            error,
                            raw: RawGeometry::Blob(b.to_vec()),
                        }
                    }
                },
                _ => FeatureGeometry::Unreadable {
                    error: structure(format!("feature {}: the geometry is no blob", self.after)),
                    raw: RawGeometry::Blob(Vec::new()),
                },
            };
            let id = if has_pk == 1 {
                Some(json_of(row.get_ref(2).map_err(sql_err)?, false))
            } else {
                None
            };
            let mut props = Map::new();
            for (k, c) in self.info.columns.iter().enumerate() {
                let v = row.get_ref(2 + has_pk + k).map_err(sql_err)?;
                props.insert(c.name.clone(), json_of(v, self.booleans[k]));
            }
            self.buffer.push_back(Feature {
                id,
                properties: Some(props),
                geometry,
            });
        }
        if n < CHUNK {
            self.done = true;
        }
        Ok(())
    }
}

fn json_of(v: ValueRef, boolean: bool) -> Value {
    match v {
        ValueRef::Null => Value::Null,
        ValueRef::Integer(i) if boolean => Value::Bool(i != 0),
        ValueRef::Integer(i) => Value::Number(i.into()),
        ValueRef::Real(f) => Number::from_f64(f).map_or(Value::Null, Value::Number),
        ValueRef::Text(t) => Value::String(String::from_utf8_lossy(t).into_owned()),
        ValueRef::Blob(b) => Value::String(b.iter().map(|x| format!("{x:02x}")).collect()),
    }
}

impl Iterator for GpkgReader {
    type Item = Result<Feature, FormatError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.buffer.is_empty()
            && !self.done
            && let Err(e) = self.fill()
        {
            self.done = true;
            return Some(Err(e));
        }
        self.buffer.pop_front().map(Ok)
    }
}

/// Writes one feature table to a new GeoPackage (see the module docs).
pub struct GpkgWriter {
    conn: Connection,
    table: String,
    srs_id: i64,
    columns: Vec<Column>,
    insert: String,
    extent: Option<[f64; 4]>,
    kinds: Option<&'static str>,
    mixed: bool,
    z: bool,
}

/// Property keys that would collide with the writer's own columns get this suffix.
const RENAMED: &str = "_1";

impl GpkgWriter {
    /// Creates `path` (replacing any file there) with one feature table named after
    /// `info.name` (`features` when empty), the CRS `info.crs` (none: GeoPackage's
    /// undefined Cartesian CRS, −1) and the columns `info.columns`.
    ///
    /// # Errors
    /// A [`FormatError`] when the file cannot be created.
    pub fn create(path: &Path, info: &LayerInfo) -> Result<Self, FormatError> {
        if path.exists() {
            std::fs::remove_file(path).map_err(|e| {
                FormatError::new(
                    NAME,
                    0,
                    FormatErrorKind::Syntax,
                    format!("{}: {e}", path.display()),
                )
            })?;
        }
        let conn = Connection::open(path)
            .map_err(|e| FormatError::new(NAME, 0, FormatErrorKind::Syntax, format!("{e}")))?;
        let table = if info.name.is_empty() {
            "features".to_string()
        } else {
            info.name.clone()
        };
        let crs = info.crs.clone();
        let srs_id = crs.as_ref().map_or(-1, |c| c.srs_id);
        conn.execute_batch(&format!(
            "PRAGMA application_id = 1196444487; PRAGMA user_version = 10400;
             BEGIN;
             CREATE TABLE gpkg_spatial_ref_sys (srs_name TEXT NOT NULL, srs_id INTEGER PRIMARY KEY,
               organization TEXT NOT NULL, organization_coordsys_id INTEGER NOT NULL,
               definition TEXT NOT NULL, description TEXT);
             CREATE TABLE gpkg_contents (table_name TEXT NOT NULL PRIMARY KEY, data_type TEXT NOT NULL,
               identifier TEXT UNIQUE, description TEXT DEFAULT '',
               last_change DATETIME NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
               min_x DOUBLE, min_y DOUBLE, max_x DOUBLE, max_y DOUBLE, srs_id INTEGER,
               CONSTRAINT fk_gc_r_srs_id FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys(srs_id));
             CREATE TABLE gpkg_geometry_columns (table_name TEXT NOT NULL, column_name TEXT NOT NULL,
               geometry_type_name TEXT NOT NULL, srs_id INTEGER NOT NULL, z TINYINT NOT NULL, m TINYINT NOT NULL,
               CONSTRAINT pk_geom_cols PRIMARY KEY (table_name, column_name),
               CONSTRAINT fk_gc_tn FOREIGN KEY (table_name) REFERENCES gpkg_contents(table_name),
               CONSTRAINT fk_gc_srs FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys (srs_id));
             CREATE TABLE {t} (fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, geom GEOMETRY);",
            t = ident(&table)
        ))
        .map_err(sql_err)?;
        let mut srs_rows = vec![
            (
                "Undefined Cartesian SRS".to_string(),
                -1,
                "NONE".to_string(),
                -1,
                "undefined".to_string(),
            ),
            (
                "Undefined geographic SRS".to_string(),
                0,
                "NONE".to_string(),
                0,
                "undefined".to_string(),
            ),
            (
                "WGS 84 geodetic".to_string(),
                4326,
                "EPSG".to_string(),
                4326,
                WGS84_WKT.to_string(),
            ),
        ];
        if let Some(c) = &crs
            && ![-1, 0, 4326].contains(&c.srs_id)
        {
            srs_rows.push((
                c.name.clone(),
                c.srs_id,
                c.organization.clone(),
                c.organization_coordsys_id,
                c.definition.clone(),
            ));
        }
        for (name, id, org, code, def) in srs_rows {
            conn.execute(
                "INSERT INTO gpkg_spatial_ref_sys (srs_name, srs_id, organization, \
                 organization_coordsys_id, definition) VALUES (?1, ?2, ?3, ?4, ?5)",
                rusqlite::params![name, id, org, code, def],
            )
            .map_err(sql_err)?;
        }
        conn.execute(
            "INSERT INTO gpkg_contents (table_name, data_type, identifier, srs_id) \
             VALUES (?1, 'features', ?1, ?2)",
            rusqlite::params![table, srs_id],
        )
        .map_err(sql_err)?;
        conn.execute(
            "INSERT INTO gpkg_geometry_columns VALUES (?1, 'geom', 'GEOMETRY', ?2, 0, 0)",
            rusqlite::params![table, srs_id],
        )
        .map_err(sql_err)?;
        let mut w = Self {
            conn,
            table,
            srs_id,
            columns: Vec::new(),
            insert: String::new(),
            extent: None,
            kinds: None,
            mixed: false,
            z: false,
        };
        for c in &info.columns {
            w.add_column(&c.name, &c.sql_type)?;
        }
        w.rebuild_insert();
        Ok(w)
    }

    fn column_name(key: &str) -> String {
        if key.eq_ignore_ascii_case("fid") || key.eq_ignore_ascii_case("geom") {
            format!("{key}{RENAMED}")
        } else {
            key.to_string()
        }
    }

    fn add_column(&mut self, name: &str, sql_type: &str) -> Result<(), FormatError> {
        let name = Self::column_name(name);
        if self
            .columns
            .iter()
            .any(|c| c.name.eq_ignore_ascii_case(&name))
        {
            return Ok(());
        }
        let t = if sql_type.is_empty() {
            "TEXT"
        } else {
            sql_type
        };
        self.conn
            .execute_batch(&format!(
                "ALTER TABLE {} ADD COLUMN {} {t}",
                ident(&self.table),
                ident(&name)
            ))
            .map_err(sql_err)?;
        self.columns.push(Column {
            name,
            sql_type: t.to_string(),
        });
        Ok(())
    }

    fn rebuild_insert(&mut self) {
        let mut cols = String::from("fid, geom");
        let mut marks = String::from("?1, ?2");
        for (k, c) in self.columns.iter().enumerate() {
            cols.push_str(&format!(", {}", ident(&c.name)));
            marks.push_str(&format!(", ?{}", k + 3));
        }
        self.insert = format!(
            "INSERT INTO {} ({cols}) VALUES ({marks})",
            ident(&self.table)
        );
    }

    /// Appends one feature.
    ///
    /// # Errors
    /// A [`FormatError`] when SQLite fails.
    pub fn write(&mut self, f: &Feature) -> Result<(), FormatError> {
        let empty = Map::new();
        let props = f.properties.as_ref().unwrap_or(&empty);
        let mut added = false;
        for (k, v) in props {
            let name = Self::column_name(k);
            if !self
                .columns
                .iter()
                .any(|c| c.name.eq_ignore_ascii_case(&name))
                && !v.is_null()
            {
                let t = match v {
                    Value::Bool(_) => "BOOLEAN",
                    Value::Number(n) if n.is_i64() || n.is_u64() => "INTEGER",
                    Value::Number(_) => "REAL",
                    _ => "TEXT",
                };
                self.add_column(k, t)?;
                added = true;
            }
        }
        if added {
            self.rebuild_insert();
        }
        let blob = match &f.geometry {
            FeatureGeometry::Null => Sql::Null,
            FeatureGeometry::Geometry(g) => {
                self.note(g);
                Sql::Blob(encode_gpkg_blob(g, self.srs_id as i32))
            }
            FeatureGeometry::Unreadable { raw, .. } => match raw {
                RawGeometry::Blob(b) => Sql::Blob(b.clone()),
                RawGeometry::Json(_) => Sql::Null,
            },
        };
        let mut values = vec![Sql::Null, blob];
        for c in &self.columns {
            let v = props
                .iter()
                .find(|(k, _)| Self::column_name(k).eq_ignore_ascii_case(&c.name))
                .map(|(_, v)| v);
            values.push(match v {
                None | Some(Value::Null) => Sql::Null,
                Some(Value::Bool(b)) => Sql::Integer(*b as i64),
                Some(Value::Number(n)) => match n.as_i64() {
                    Some(i) => Sql::Integer(i),
                    None => Sql::Real(n.as_f64().unwrap_or(f64::NAN)),
                },
                Some(Value::String(s)) => Sql::Text(s.clone()),
                Some(other) => Sql::Text(other.to_string()),
            });
        }
        let fid = f.id.as_ref().and_then(Value::as_i64);
        let mut st = self.conn.prepare_cached(&self.insert).map_err(sql_err)?;
        if let Some(fid) = fid {
            values[0] = Sql::Integer(fid);
            if st.execute(params_from_iter(values.iter())).is_ok() {
                return Ok(());
            }
            values[0] = Sql::Null; // a repeated id: a fresh fid instead
        }
        st.execute(params_from_iter(values.iter()))
            .map_err(sql_err)?;
        Ok(())
    }

    fn note(&mut self, g: &Geometry) {
        if let Some(e) = g.envelope() {
            let x = self.extent.get_or_insert(e);
            x[0] = x[0].min(e[0]);
            x[1] = x[1].max(e[1]);
            x[2] = x[2].min(e[2]);
            x[3] = x[3].max(e[3]);
        }
        self.z |= g.has_z();
        let t = g.type_name();
        match self.kinds {
            None => self.kinds = Some(t),
            Some(k) if k != t => self.mixed = true,
            _ => {}
        }
    }

    /// Records the extent and geometry type, and commits.
    ///
    /// # Errors
    /// A [`FormatError`] when SQLite fails.
    pub fn finish(self) -> Result<(), FormatError> {
        let kind = match (self.kinds, self.mixed) {
            (Some(k), false) => k.to_ascii_uppercase(),
            _ => "GEOMETRY".to_string(),
        };
        self.conn
            .execute(
                "UPDATE gpkg_geometry_columns SET geometry_type_name = ?1, z = ?2 WHERE table_name = ?3",
                rusqlite::params![kind, self.z as i64, self.table],
            )
            .map_err(sql_err)?;
        if let Some([min_x, max_x, min_y, max_y]) = self.extent {
            self.conn
                .execute(
                    "UPDATE gpkg_contents SET min_x = ?1, min_y = ?2, max_x = ?3, max_y = ?4 \
                     WHERE table_name = ?5",
                    rusqlite::params![min_x, min_y, max_x, max_y, self.table],
                )
                .map_err(sql_err)?;
        }
        self.conn.execute_batch("COMMIT").map_err(sql_err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formats::feature::Coord;
    use serde_json::json;

    #[test]
    fn tables_round_trip_with_crs_columns_and_bad_blobs() {
        let dir = std::env::temp_dir().join(format!("symcore-gpkg-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.gpkg");
        let sq = |o: f64| {
            Geometry::Polygon(vec![vec![
                Coord::xy(o, 0.0),
                Coord::xy(o + 1.0, 0.0),
                Coord::xy(o + 1.0, 1.0),
                Coord::xy(o, 0.0),
            ]])
        };
        let mut crs = Crs::epsg(25832);
        crs.definition = "PROJCS[\"ETRS89 / UTM zone 32N\"]".into();
        let info = LayerInfo {
            name: "buildings".into(),
            crs: Some(crs.clone()),
            columns: vec![Column {
                name: "height".into(),
                sql_type: "REAL".into(),
            }],
        };
        let props = |v: Value| v.as_object().cloned();
        let features = vec![
            Feature {
                id: Some(json!(10)),
                properties: props(json!({"height": 3.5, "name": "a", "flat": true})),
                geometry: FeatureGeometry::Geometry(sq(0.0)),
            },
            Feature {
                id: Some(json!(11)),
                properties: props(json!({"height": null, "name": "b", "flat": false})),
                geometry: FeatureGeometry::Null,
            },
            Feature {
                id: Some(json!(10)), // repeated: gets a fresh fid
                properties: props(json!({"height": 1, "fid": "x"})),
                geometry: FeatureGeometry::Unreadable {
                    error: structure("x"),
                    raw: RawGeometry::Blob(b"GPjunk".to_vec()),
                },
            },
        ];
        let mut w = GpkgWriter::create(&path, &info).unwrap();
        for f in &features {
            w.write(f).unwrap();
        }
        w.finish().unwrap();
        assert_eq!(gpkg_layers(&path).unwrap(), vec!["buildings".to_string()]);
        let r = GpkgReader::open(&path, None).unwrap();
        assert_eq!(r.len(), 3);
        assert_eq!(r.info().crs.as_ref().unwrap(), &crs);
        let names: Vec<&str> = r.info().columns.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["height", "flat", "name", "fid_1"]);
        let back: Vec<Feature> = r.map(Result::unwrap).collect();
        assert_eq!(back[0].id, Some(json!(10)));
        assert_eq!(back[0].geometry, features[0].geometry);
        assert_eq!(back[0].properties.as_ref().unwrap()["flat"], json!(true));
        assert_eq!(back[0].properties.as_ref().unwrap()["height"], json!(3.5));
        assert_eq!(back[1].geometry, FeatureGeometry::Null);
        assert_eq!(back[2].id, Some(json!(12)));
        assert!(matches!(
            &back[2].geometry,
            FeatureGeometry::Unreadable { raw: RawGeometry::Blob(b), .. } if b == b"GPjunk"
        ));
        assert!(GpkgReader::open(&path, Some("nope")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
