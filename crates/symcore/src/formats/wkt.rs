//! Well-known text through the `wkt` crate: `POLYGON`, `MULTIPOLYGON`, `LINESTRING`,
//! `MULTILINESTRING`, `GEOMETRYCOLLECTION` of those for shapes; `MULTIPOINT`/`POINT` (also
//! `Z`) for point sets. Input may be pasted (stdin), with surrounding whitespace and an
//! optional EWKT `SRID=…;` prefix.
//!
//! Before the `wkt` crate parses, a scan of our own checks the numbers and the parentheses,
//! so that bad numbers, NaN/inf, unbalanced or too deeply nested parentheses
//! ([`MAX_NESTING`]) are reported with line and column (the crate's own errors carry no
//! position). Polygon rings lose their closing repeat; the writer repeats it, as WKT asks.

use super::{MAX_NESTING, error_at, line_col, num, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{Dim, PointCloud, Ring, Shape};
use glam::{DVec2, DVec3};
use std::str::FromStr;
use wkt::Wkt;
use wkt::types::{Coord, LineString};

const NAME: &str = "wkt";

fn err_at(text: &str, offset: usize, kind: FormatErrorKind, msg: impl Into<String>) -> FormatError {
    let (line, col) = line_col(text, offset);
    error_at(NAME, line, col, kind, msg)
}

/// Checks numbers and parentheses with positions (see the module docs).
fn prescan(text: &str) -> Result<(), FormatError> {
    let bytes = text.as_bytes();
    let mut open: Vec<usize> = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        match c {
            b'(' => {
                open.push(i);
                if open.len() > MAX_NESTING {
                    return Err(err_at(
                        text,
                        i,
                        FormatErrorKind::TooDeep,
                        format!("parentheses nested deeper than {MAX_NESTING}"),
                    ));
                }
                i += 1;
            }
            b')' => {
                if open.pop().is_none() {
                    return Err(err_at(text, i, FormatErrorKind::Syntax, "unmatched `)`"));
                }
                i += 1;
            }
            b',' | b' ' | b'\t' | b'\r' | b'\n' | b';' | b'=' => i += 1,
            _ => {
                // A token runs to the next separator, as in the wkt tokenizer.
                let start = i;
                while i < bytes.len()
                    && !matches!(
                        bytes[i],
                        b'(' | b')' | b',' | b' ' | b'\t' | b'\r' | b'\n' | b';' | b'='
                    )
                {
                    i += 1;
                }
                let tok = text.get(start..i).unwrap_or("");
                let numberlike = matches!(c, b'.' | b'-' | b'+' | b'0'..=b'9');
                match tok.parse::<f64>() {
                    Ok(v) if !v.is_finite() => {
                        return Err(err_at(
                            text,
                            start,
                            FormatErrorKind::NonFinite,
                            format!("`{tok}` is not finite"),
                        ));
                    }
                    Ok(_) => {}
                    Err(_) if numberlike => {
                        return Err(err_at(
                            text,
                            start,
                            FormatErrorKind::BadNumber,
                            format!("`{tok}` is not a number"),
                        ));
                    }
                    Err(_) => {}
                }
            }
        }
    }
    if let Some(&at) = open.last() {
        return Err(err_at(
            text,
            at,
            FormatErrorKind::Syntax,
            format!(
                "unterminated: {} `(` not closed (the last one opened here)",
                open.len()
            ),
        ));
    }
    Ok(())
}

fn parse(text: &str) -> Result<Wkt<f64>, FormatError> {
    let mut body = strip_bom(text).trim();
    if body.is_empty() {
        return Err(error_at(NAME, 0, 0, FormatErrorKind::Empty, "empty input"));
    }
    if body.len() > 5
        && body.as_bytes()[..5].eq_ignore_ascii_case(b"SRID=")
        && let Some((_, rest)) = body.split_once(';')
    {
        body = rest.trim_start();
    }
    prescan(text)?;
    Wkt::from_str(body).map_err(|m| {
        let (line, col) = line_col(text, text.len() - text.trim_start().len());
        error_at(NAME, line, col, FormatErrorKind::Syntax, m)
    })
}

#[derive(Default)]
struct Collected {
    rings: Vec<Ring>,
    points: Vec<DVec3>,
    spatial: bool,
}

fn coord(c: &Coord<f64>, planar: bool, out: &mut Collected) -> Result<DVec3, FormatError> {
    let z = c.z.unwrap_or(0.0);
    if c.z.is_some() {
        if planar && z != 0.0 {
            return Err(error_at(
                NAME,
                0,
                0,
                FormatErrorKind::Unsupported,
                format!("z = {z} in a 2D shape (z must be 0)"),
            ));
        }
        out.spatial = true;
    }
    Ok(DVec3::new(c.x, c.y, z))
}

fn ring(l: &LineString<f64>, closed: bool, out: &mut Collected) -> Result<(), FormatError> {
    let mut pts: Vec<DVec2> = Vec::with_capacity(l.coords().len());
    for c in l.coords() {
        pts.push(coord(c, true, out)?.truncate());
    }
    if closed && pts.len() >= 2 && pts.first() == pts.last() {
        pts.pop();
    }
    out.rings.push(if closed {
        Ring::closed(pts)
    } else {
        Ring::open(pts)
    });
    Ok(())
}

fn collect(g: &Wkt<f64>, shapes: bool, out: &mut Collected) -> Result<(), FormatError> {
    let point_err = || {
        error_at(
            NAME,
            0,
            0,
            FormatErrorKind::Unsupported,
            "POINT/MULTIPOINT is a point set, not a shape; read it as points",
        )
    };
    match g {
        Wkt::Point(p) => {
            if shapes {
                return Err(point_err());
            }
            if let Some(c) = p.coord() {
                let q = coord(c, false, out)?;
                out.points.push(q);
            }
        }
        Wkt::MultiPoint(mp) => {
            if shapes {
                return Err(point_err());
            }
            for p in mp.points() {
                if let Some(c) = p.coord() {
                    let q = coord(c, false, out)?;
                    out.points.push(q);
                }
            }
        }
        Wkt::LineString(l) => ring(l, false, out)?,
        Wkt::MultiLineString(ml) => {
            for l in ml.line_strings() {
                ring(l, false, out)?;
            }
        }
        Wkt::Polygon(p) => {
            for l in p.rings() {
                ring(l, true, out)?;
            }
        }
        Wkt::MultiPolygon(mp) => {
            for p in mp.polygons() {
                for l in p.rings() {
                    ring(l, true, out)?;
                }
            }
        }
        // Nesting depth is bounded by the parenthesis check in `prescan`.
        Wkt::GeometryCollection(gc) => {
            for sub in gc.geometries() {
                collect(sub, shapes, out)?;
            }
        }
    }
    Ok(())
}

/// Reads a shape.
///
/// # Examples
/// ```
/// let s = symcore::read_shape(
///     "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 2 4, 4 4, 2 2))",
///     symcore::Format::Wkt,
/// ).unwrap();
/// assert_eq!((s.rings.len(), s.vertex_count()), (2, 7));
/// ```
pub fn read_shape(text: &str) -> Result<Shape, FormatError> {
    let g = parse(text)?;
    let mut out = Collected::default();
    collect(&g, true, &mut out)?;
    if out.rings.is_empty() {
        return Err(error_at(
            NAME,
            0,
            0,
            FormatErrorKind::Empty,
            "EMPTY geometry",
        ));
    }
    Ok(Shape::new(out.rings))
}

/// Reads a point set: `MULTIPOINT`/`POINT` positions, or else the vertices of the shape.
pub fn read_points(text: &str) -> Result<PointCloud, FormatError> {
    let g = parse(text)?;
    let mut out = Collected::default();
    collect(&g, false, &mut out)?;
    if !out.points.is_empty() {
        return Ok(if out.spatial {
            PointCloud::spatial(out.points)
        } else {
            PointCloud::planar(out.points.iter().map(|p| p.truncate()))
        });
    }
    if out.rings.is_empty() {
        return Err(error_at(
            NAME,
            0,
            0,
            FormatErrorKind::Empty,
            "EMPTY geometry",
        ));
    }
    Ok(PointCloud::from_shape(&Shape::new(out.rings)))
}

/// `(x y, x y, …)`, repeating the first point at the end for closed rings.
fn ring_text(r: &Ring) -> String {
    let mut parts: Vec<String> = r
        .points
        .iter()
        .map(|p| format!("{} {}", num(p.x), num(p.y)))
        .collect();
    if r.closed
        && let Some(first) = parts.first().cloned()
    {
        parts.push(first);
    }
    format!("({})", parts.join(", "))
}

/// One WKT geometry for a run of rings that are all closed or all open. Each closed ring
/// is its own polygon unless it is a hole of the exterior before it (even-odd).
fn run_text(rings: &[Ring], holes: &[bool]) -> String {
    if rings.iter().all(|r| !r.closed) {
        let parts: Vec<String> = rings.iter().map(ring_text).collect();
        return if parts.len() == 1 {
            format!("LINESTRING {}", parts.join(""))
        } else {
            format!("MULTILINESTRING ({})", parts.join(", "))
        };
    }
    let mut polys: Vec<Vec<String>> = Vec::new();
    let mut exterior: Option<&Ring> = None;
    for (k, r) in rings.iter().enumerate() {
        let hole = holes.get(k).copied().unwrap_or(false);
        let inside = hole
            && exterior.is_some_and(|e| {
                r.points
                    .first()
                    .is_some_and(|&p| crate::geometry::point_in_ring(p, e))
            });
        match polys.last_mut() {
            Some(poly) if inside => poly.push(ring_text(r)),
            _ => {
                polys.push(vec![ring_text(r)]);
                exterior = Some(r);
            }
        }
    }
    if polys.len() == 1 {
        format!("POLYGON ({})", polys.concat().join(", "))
    } else {
        let ps: Vec<String> = polys
            .iter()
            .map(|p| format!("({})", p.join(", ")))
            .collect();
        format!("MULTIPOLYGON ({})", ps.join(", "))
    }
}

/// Writes a shape (a `GEOMETRYCOLLECTION` when closed rings and polylines alternate).
pub fn write_shape(shape: &Shape) -> String {
    let holes = shape.hole_flags();
    let mut runs = Vec::new();
    let mut i = 0;
    while i < shape.rings.len() {
        let closed = shape.rings[i].closed;
        let mut j = i;
        while j < shape.rings.len() && shape.rings[j].closed == closed {
            j += 1;
        }
        runs.push(run_text(
            &shape.rings[i..j],
            holes.get(i..j).unwrap_or_default(),
        ));
        i = j;
    }
    match runs.len() {
        0 => "GEOMETRYCOLLECTION EMPTY\n".into(),
        1 => format!("{}\n", runs.concat()),
        _ => format!("GEOMETRYCOLLECTION ({})\n", runs.join(", ")),
    }
}

/// Writes a point set as `MULTIPOINT` (`MULTIPOINT Z` for 3D).
pub fn write_points(cloud: &PointCloud) -> String {
    let pts: Vec<String> = cloud
        .points
        .iter()
        .map(|p| match cloud.dim {
            Dim::Two => format!("({} {})", num(p.x), num(p.y)),
            Dim::Three => format!("({} {} {})", num(p.x), num(p.y), num(p.z)),
        })
        .collect();
    let z = if cloud.dim == Dim::Three { " Z" } else { "" };
    format!("MULTIPOINT{z} ({})\n", pts.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_have_positions() {
        let e = read_shape("POLYGON ((0 0, 1 0, 1 1, 0 0)").unwrap_err();
        assert_eq!((e.kind, e.position.column), (FormatErrorKind::Syntax, 9));
        let e = read_shape("POLYGON ((0 0, 1 0,\n 1 1.2.3, 0 0))").unwrap_err();
        assert_eq!(
            (e.kind, e.position.line, e.position.column),
            (FormatErrorKind::BadNumber, 2, 4)
        );
        let e = read_shape("POLYGON ((0 0, 1 NaN, 1 1, 0 0))").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::NonFinite);
        let e = read_shape("POLYGON ((0 0, 1 1e400, 1 1, 0 0))").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::NonFinite);
        let e = read_shape("CIRCLE (0 0, 1)").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::Syntax);
        let deep = format!("GEOMETRYCOLLECTION {}{}", "(".repeat(100), ")".repeat(100));
        assert_eq!(
            read_shape(&deep).unwrap_err().kind,
            FormatErrorKind::TooDeep
        );
        assert_eq!(read_shape("  \n").unwrap_err().kind, FormatErrorKind::Empty);
        assert_eq!(
            read_shape("MULTIPOINT ((1 2))").unwrap_err().kind,
            FormatErrorKind::Unsupported
        );
    }

    #[test]
    fn pasted_and_ewkt() {
        let s = read_shape(
            "\n  SRID=4326;MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)), ((5 5, 6 5, 5 6, 5 5)))\n\n",
        )
        .unwrap();
        assert_eq!(s.rings.len(), 2);
        let c = read_points("MULTIPOINT Z ((1 2 3), (4 5 6))").unwrap();
        assert_eq!(c.dim, Dim::Three);
        let c = read_points("MULTIPOINT (1 2, 4 5)").unwrap();
        assert_eq!(c.points.len(), 2);
    }
}
