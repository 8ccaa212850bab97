//! Well-known binary (OGC WKB, ISO and EWKB dimension flags) and the GeoPackage geometry
//! blob around it (`GP` header, srs id, envelope), decoded and encoded without GDAL.
//!
//! Decoding treats the bytes as untrusted: every count is checked against the bytes left
//! before anything is allocated, and collections nest at most [`MAX_NESTING`] deep. M
//! values are read and dropped. Encoding writes little-endian ISO WKB (`1003` for a
//! polygon with z) and a GeoPackage header with an XY envelope (none for points and empty
//! geometries, which set the header's empty flag; an empty point is NaN, NaN as the
//! GeoPackage specification asks).

use super::MAX_NESTING;
use super::feature::{Coord, Geometry};
use crate::error::{FormatError, FormatErrorKind};

const NAME: &str = "gpkg";

fn bad(kind: FormatErrorKind, msg: impl Into<String>) -> FormatError {
    FormatError::new(NAME, 0, kind, msg)
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], FormatError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.b.len())
            .ok_or_else(|| {
                bad(
                    FormatErrorKind::Structure,
                    format!("WKB ends early (byte {} of {})", self.at, self.b.len()),
                )
            })?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn u8(&mut self) -> Result<u8, FormatError> {
        Ok(self.take(1)?[0])
    }

    fn u32(&mut self, le: bool) -> Result<u32, FormatError> {
        let s: [u8; 4] = self.take(4)?.try_into().unwrap_or_default();
        Ok(if le {
            u32::from_le_bytes(s)
        } else {
            u32::from_be_bytes(s)
        })
    }

    fn f64(&mut self, le: bool) -> Result<f64, FormatError> {
        let s: [u8; 8] = self.take(8)?.try_into().unwrap_or_default();
        Ok(if le {
            f64::from_le_bytes(s)
        } else {
            f64::from_be_bytes(s)
        })
    }

    /// A count of items of at least `min_size` bytes each, checked against what is left.
    fn count(&mut self, le: bool, min_size: usize) -> Result<usize, FormatError> {
        let n = self.u32(le)? as usize;
        let left = self.b.len() - self.at;
        if n.saturating_mul(min_size) > left {
            return Err(bad(
                FormatErrorKind::Structure,
                format!("WKB count {n} exceeds the {left} bytes left"),
            ));
        }
        Ok(n)
    }
}

/// Dimensions of one WKB geometry.
#[derive(Clone, Copy)]
struct Dims {
    z: bool,
    m: bool,
}

impl Dims {
    fn size(self) -> usize {
        8 * (2 + self.z as usize + self.m as usize)
    }
}

fn point(r: &mut Reader, le: bool, d: Dims) -> Result<Coord, FormatError> {
    let x = r.f64(le)?;
    let y = r.f64(le)?;
    let z = if d.z { Some(r.f64(le)?) } else { None };
    if d.m {
        r.f64(le)?;
    }
    Ok(Coord { x, y, z })
}

fn points(r: &mut Reader, le: bool, d: Dims) -> Result<Vec<Coord>, FormatError> {
    let n = r.count(le, d.size())?;
    (0..n).map(|_| point(r, le, d)).collect()
}

fn rings(r: &mut Reader, le: bool, d: Dims) -> Result<Vec<Vec<Coord>>, FormatError> {
    let n = r.count(le, 4)?;
    (0..n).map(|_| points(r, le, d)).collect()
}

fn geometry(r: &mut Reader, depth: usize) -> Result<Geometry, FormatError> {
    if depth > MAX_NESTING {
        return Err(bad(
            FormatErrorKind::TooDeep,
            format!("WKB collections nested deeper than {MAX_NESTING}"),
        ));
    }
    let le = match r.u8()? {
        0 => false,
        1 => true,
        o => {
            return Err(bad(
                FormatErrorKind::Structure,
                format!("WKB byte order {o} (must be 0 or 1)"),
            ));
        }
    };
    let code = r.u32(le)?;
    // EWKB flags in the high bits, ISO dimensions in the thousands.
    let mut d = Dims {
        z: code & 0x8000_0000 != 0,
        m: code & 0x4000_0000 != 0,
    };
    if code & 0x2000_0000 != 0 {
        r.u32(le)?; // EWKB SRID: the GeoPackage header's srs id is the one that counts
    }
    let iso = code & 0x0fff_ffff;
    match iso / 1000 {
        1 => d.z = true,
        2 => d.m = true,
        3 => (d.z, d.m) = (true, true),
        _ => {}
    }
    let member = |r: &mut Reader| geometry(r, depth + 1);
    Ok(match iso % 1000 {
        1 => {
            let p = point(r, le, d)?;
            Geometry::Point((!(p.x.is_nan() && p.y.is_nan())).then_some(p))
        }
        2 => Geometry::LineString(points(r, le, d)?),
        3 => Geometry::Polygon(rings(r, le, d)?),
        4..=7 => {
            let n = r.count(le, 5)?;
            let parts: Vec<Geometry> = (0..n).map(|_| member(r)).collect::<Result<_, _>>()?;
            let wrong = |want: &str| {
                bad(
                    FormatErrorKind::Structure,
                    format!("a WKB Multi{want} holds a member of another type"),
                )
            };
            match iso % 1000 {
                4 => Geometry::MultiPoint(
                    parts
                        .into_iter()
                        .map(|g| match g {
                            Geometry::Point(Some(p)) => Ok(p),
                            _ => Err(wrong("Point")),
                        })
                        .collect::<Result<_, _>>()?,
                ),
                5 => Geometry::MultiLineString(
                    parts
                        .into_iter()
                        .map(|g| match g {
                            Geometry::LineString(l) => Ok(l),
                            _ => Err(wrong("LineString")),
                        })
                        .collect::<Result<_, _>>()?,
                ),
                6 => Geometry::MultiPolygon(
                    parts
                        .into_iter()
                        .map(|g| match g {
                            Geometry::Polygon(p) => Ok(p),
                            _ => Err(wrong("Polygon")),
                        })
                        .collect::<Result<_, _>>()?,
                ),
                _ => Geometry::GeometryCollection(parts),
            }
        }
        other => {
            return Err(bad(
                FormatErrorKind::Unsupported,
                format!("WKB geometry type {other} (curves and surfaces are not supported)"),
            ));
        }
    })
}

/// Decodes WKB (ISO or EWKB flags, either byte order); trailing bytes are an error.
///
/// # Errors
/// [`FormatErrorKind::Structure`] for truncated or inconsistent bytes,
/// [`FormatErrorKind::Unsupported`] for curve types, [`FormatErrorKind::TooDeep`].
///
/// # Examples
/// ```
/// use symcore::{Geometry, Coord, decode_wkb, encode_wkb};
/// let g = Geometry::Polygon(vec![vec![
///     Coord::xy(0.0, 0.0), Coord::xy(1.0, 0.0), Coord::xy(0.0, 1.0), Coord::xy(0.0, 0.0),
/// ]]);
/// assert_eq!(decode_wkb(&encode_wkb(&g)).unwrap(), g);
/// assert!(decode_wkb(&[1, 3, 0, 0, 0, 255, 255, 255, 255]).is_err()); // 4 billion rings
/// ```
pub fn decode_wkb(bytes: &[u8]) -> Result<Geometry, FormatError> {
    let mut r = Reader { b: bytes, at: 0 };
    let g = geometry(&mut r, 0)?;
    if r.at != bytes.len() {
        return Err(bad(
            FormatErrorKind::Structure,
            format!("{} bytes after the WKB geometry", bytes.len() - r.at),
        ));
    }
    Ok(g)
}

fn put_u32(out: &mut Vec<u8>, v: u32) {
    out.extend_from_slice(&v.to_le_bytes());
}

fn put_point(out: &mut Vec<u8>, p: &Coord, z: bool) {
    out.extend_from_slice(&p.x.to_le_bytes());
    out.extend_from_slice(&p.y.to_le_bytes());
    if z {
        out.extend_from_slice(&p.z.unwrap_or(0.0).to_le_bytes());
    }
}

fn put_points(out: &mut Vec<u8>, ps: &[Coord], z: bool) {
    put_u32(out, ps.len() as u32);
    for p in ps {
        put_point(out, p, z);
    }
}

fn put_header(out: &mut Vec<u8>, base: u32, z: bool) {
    out.push(1);
    put_u32(out, base + if z { 1000 } else { 0 });
}

fn put_geometry(out: &mut Vec<u8>, g: &Geometry, z: bool) {
    match g {
        Geometry::Point(p) => {
            put_header(out, 1, z);
            let nan = Coord {
                x: f64::NAN,
                y: f64::NAN,
                z: z.then_some(f64::NAN),
            };
            put_point(out, p.as_ref().unwrap_or(&nan), z);
        }
        Geometry::LineString(l) => {
            put_header(out, 2, z);
            put_points(out, l, z);
        }
        Geometry::Polygon(rs) => {
            put_header(out, 3, z);
            put_u32(out, rs.len() as u32);
            for r in rs {
                put_points(out, r, z);
            }
        }
        Geometry::MultiPoint(ps) => {
            put_header(out, 4, z);
            put_u32(out, ps.len() as u32);
            for p in ps {
                put_geometry(out, &Geometry::Point(Some(*p)), z);
            }
        }
        Geometry::MultiLineString(ls) => {
            put_header(out, 5, z);
            put_u32(out, ls.len() as u32);
            for l in ls {
                put_geometry(out, &Geometry::LineString(l.clone()), z);
            }
        }
        Geometry::MultiPolygon(ps) => {
            put_header(out, 6, z);
            put_u32(out, ps.len() as u32);
            for p in ps {
                put_geometry(out, &Geometry::Polygon(p.clone()), z);
            }
        }
        Geometry::GeometryCollection(gs) => {
            put_header(out, 7, z);
            put_u32(out, gs.len() as u32);
            for g in gs {
                put_geometry(out, g, z);
            }
        }
    }
}

/// Encodes little-endian ISO WKB (with z when any position has one; a missing z is 0).
pub fn encode_wkb(g: &Geometry) -> Vec<u8> {
    let mut out = Vec::new();
    put_geometry(&mut out, g, g.has_z());
    out
}

/// Decodes a GeoPackage geometry blob: returns its srs id and geometry (`None` when the
/// header's empty flag is set and the WKB is an empty geometry).
///
/// # Errors
/// As [`decode_wkb`], and [`FormatErrorKind::Structure`] for a header that is not `GP`
/// version 0, or [`FormatErrorKind::Unsupported`] for an extended (non-standard) blob.
///
/// # Examples
/// ```
/// use symcore::{Geometry, Coord, decode_gpkg_blob, encode_gpkg_blob};
/// let g = Geometry::Point(Some(Coord::xy(7.5, 47.1)));
/// assert_eq!(decode_gpkg_blob(&encode_gpkg_blob(&g, 4326)).unwrap(), (4326, g));
/// ```
pub fn decode_gpkg_blob(blob: &[u8]) -> Result<(i32, Geometry), FormatError> {
    if blob.len() < 8 || &blob[..2] != b"GP" {
        return Err(bad(
            FormatErrorKind::Structure,
            "not a GeoPackage geometry blob (no `GP` magic)",
        ));
    }
    if blob[2] != 0 {
        return Err(bad(
            FormatErrorKind::Unsupported,
            format!("GeoPackage blob version {}", blob[2]),
        ));
    }
    let flags = blob[3];
    if flags & 0b0010_0000 != 0 {
        return Err(bad(
            FormatErrorKind::Unsupported,
            "extended GeoPackage geometry blob",
        ));
    }
    let le = flags & 1 == 1;
    let srs: [u8; 4] = blob[4..8].try_into().unwrap_or_default();
    let srs_id = if le {
        i32::from_le_bytes(srs)
    } else {
        i32::from_be_bytes(srs)
    };
    let envelope = match (flags >> 1) & 0b111 {
        0 => 0,
        1 => 32,
        2 | 3 => 48,
        4 => 64,
        e => {
            return Err(bad(
                FormatErrorKind::Structure,
                format!("GeoPackage envelope code {e}"),
            ));
        }
    };
    let start = 8 + envelope;
    let wkb = blob.get(start..).ok_or_else(|| {
        bad(
            FormatErrorKind::Structure,
            "GeoPackage blob ends inside its envelope",
        )
    })?;
    Ok((srs_id, decode_wkb(wkb)?))
}

/// Encodes a GeoPackage geometry blob (standard, little endian, XY envelope; the empty
/// flag and no envelope for empty geometries and points).
pub fn encode_gpkg_blob(g: &Geometry, srs_id: i32) -> Vec<u8> {
    let envelope = match g {
        Geometry::Point(_) => None,
        _ => g.envelope(),
    };
    let empty = g.is_empty();
    let mut out = Vec::with_capacity(64);
    out.extend_from_slice(b"GP");
    out.push(0);
    let mut flags = 1u8; // little endian
    if envelope.is_some() {
        flags |= 1 << 1;
    }
    if empty {
        flags |= 1 << 4;
    }
    out.push(flags);
    out.extend_from_slice(&srs_id.to_le_bytes());
    if let Some(e) = envelope {
        for v in e {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    put_geometry(&mut out, g, g.has_z());
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Vec<Geometry> {
        let p = |x: f64, y: f64| Coord::xy(x, y);
        let sq = vec![p(0.0, 0.0), p(2.0, 0.0), p(2.0, 2.0), p(0.0, 0.0)];
        let z = |x: f64, y: f64| Coord { x, y, z: Some(5.0) };
        vec![
            Geometry::Point(Some(p(1.0, 2.0))),
            Geometry::Point(None),
            Geometry::LineString(vec![p(0.0, 0.0), p(1.0, 1.0)]),
            Geometry::Polygon(vec![sq.clone()]),
            Geometry::Polygon(vec![]),
            Geometry::MultiPoint(vec![p(0.0, 0.0), p(1.0, 0.5)]),
            Geometry::MultiLineString(vec![vec![p(0.0, 0.0), p(1.0, 1.0)]]),
            Geometry::MultiPolygon(vec![vec![sq.clone()], vec![sq]]),
            Geometry::Polygon(vec![vec![
                z(0.0, 0.0),
                z(1.0, 0.0),
                z(0.0, 1.0),
                z(0.0, 0.0),
            ]]),
            Geometry::GeometryCollection(vec![
                Geometry::Point(Some(p(3.0, 3.0))),
                Geometry::GeometryCollection(vec![]),
            ]),
        ]
    }

    #[test]
    fn wkb_and_blobs_round_trip() {
        for g in sample() {
            assert_eq!(decode_wkb(&encode_wkb(&g)).unwrap(), g, "{g:?}");
            assert_eq!(
                decode_gpkg_blob(&encode_gpkg_blob(&g, 3857)).unwrap(),
                (3857, g)
            );
        }
    }

    #[test]
    fn big_endian_ewkb_and_m_values_decode() {
        // Big-endian EWKB point with Z and M flags and an SRID.
        let mut b = vec![0u8];
        b.extend_from_slice(&(1u32 | 0x8000_0000 | 0x4000_0000 | 0x2000_0000).to_be_bytes());
        b.extend_from_slice(&4326u32.to_be_bytes());
        for v in [1.0f64, 2.0, 3.0, 4.0] {
            b.extend_from_slice(&v.to_be_bytes());
        }
        assert_eq!(
            decode_wkb(&b).unwrap(),
            Geometry::Point(Some(Coord {
                x: 1.0,
                y: 2.0,
                z: Some(3.0)
            }))
        );
    }

    #[test]
    fn every_truncation_is_an_error_not_a_panic() {
        for g in sample() {
            let bytes = encode_gpkg_blob(&g, 1);
            for n in 0..bytes.len() {
                assert!(decode_gpkg_blob(&bytes[..n]).is_err(), "{g:?} at {n}");
            }
        }
        let mut deep = Vec::new();
        for _ in 0..100 {
            deep.push(1);
            deep.extend_from_slice(&7u32.to_le_bytes());
            deep.extend_from_slice(&1u32.to_le_bytes());
        }
        assert_eq!(
            decode_wkb(&deep).unwrap_err().kind,
            FormatErrorKind::TooDeep
        );
        assert!(decode_wkb(&[1, 8, 0, 0, 0]).is_err()); // CircularString
    }
}
