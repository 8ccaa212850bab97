//! Wavefront OBJ as in the paper's data: `v x y z` vertices (z must be 0 for shapes),
//! `f` faces (any slash form `a`, `a/b`, `a//c`, `a/b/c`; negative indices count back from the
//! last vertex read) as closed rings, `l` lines as open polylines. `vt`, `vn`, `g`, `o`,
//! `s`, `usemtl`, `mtllib` and comments are ignored, even when faces refer to texture or
//! normal indices that do not exist.

use super::{column_of, error_at, num, parse_number_at, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{Dim, PointCloud, Ring, Shape};
use glam::DVec3;

const NAME: &str = "obj";

struct Parsed {
    /// Vertex positions with the line each was read from.
    vertices: Vec<(DVec3, usize)>,
    rings: Vec<Ring>,
}

/// Parses the file; with `points_only`, `f`/`l` elements are skipped (point sets may have
/// faces over 3D vertices, which would be rejected as shapes).
fn parse(text: &str, points_only: bool) -> Result<Parsed, FormatError> {
    let mut vertices: Vec<(DVec3, usize)> = Vec::new();
    let mut rings = Vec::new();
    for (i, raw) in strip_bom(text).lines().enumerate() {
        let line_no = i + 1;
        let line = raw.split('#').next().unwrap_or("");
        let mut tokens = line.split_whitespace();
        let Some(tag) = tokens.next() else { continue };
        match tag {
            "v" => {
                let nums: Vec<&str> = tokens.collect();
                if nums.len() < 2 || nums.len() > 4 {
                    return Err(error_at(
                        NAME,
                        line_no,
                        column_of(raw, tag),
                        FormatErrorKind::Syntax,
                        format!(
                            "`v` needs 2 or 3 coordinates (optionally w), got {}",
                            nums.len()
                        ),
                    ));
                }
                let mut xyz = [0.0; 3];
                for (slot, tok) in xyz.iter_mut().zip(&nums) {
                    *slot = parse_number_at(NAME, line_no, column_of(raw, tok), tok)?;
                }
                vertices.push((DVec3::from_array(xyz), line_no));
            }
            "f" | "l" if !points_only => {
                let mut points = Vec::new();
                for tok in tokens {
                    let col = column_of(raw, tok);
                    let idx_str = tok.split('/').next().unwrap_or("");
                    let idx: i64 = idx_str.parse().map_err(|_| {
                        error_at(
                            NAME,
                            line_no,
                            col,
                            FormatErrorKind::BadIndex,
                            format!("`{tok}` is not a vertex index"),
                        )
                    })?;
                    let n = vertices.len() as i64;
                    // Positive indices are 1-based; negative ones count back from the last
                    // vertex read so far (-1 = the latest).
                    let resolved = if idx > 0 {
                        idx - 1
                    } else {
                        n.saturating_add(idx)
                    };
                    let Some(&(p, vline)) = usize::try_from(resolved)
                        .ok()
                        .filter(|_| idx != 0)
                        .and_then(|r| vertices.get(r))
                    else {
                        return Err(error_at(
                            NAME,
                            line_no,
                            col,
                            FormatErrorKind::BadIndex,
                            format!("vertex index {idx} refers to no vertex ({n} read so far)"),
                        ));
                    };
                    if p.z != 0.0 {
                        return Err(error_at(
                            NAME,
                            vline,
                            0,
                            FormatErrorKind::Unsupported,
                            format!(
                                "vertex has z = {} but shapes are planar (z must be 0); \
                                 read it as a point set instead",
                                p.z
                            ),
                        ));
                    }
                    points.push(p.truncate());
                }
                if points.is_empty() {
                    return Err(error_at(
                        NAME,
                        line_no,
                        column_of(raw, tag),
                        FormatErrorKind::Syntax,
                        format!("`{tag}` lists no vertices"),
                    ));
                }
                // Too few vertices is a geometric problem: validation reports it per ring.
                rings.push(if tag == "f" {
                    Ring::closed(points)
                } else {
                    Ring::open(points)
                });
            }
            _ => {}
        }
    }
    Ok(Parsed { vertices, rings })
}

/// Reads faces and lines as a shape.
///
/// # Examples
/// ```
/// let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1 2//2 -1\n";
/// let s = symcore::read_shape(obj, symcore::Format::Obj).unwrap();
/// assert_eq!((s.rings.len(), s.vertex_count()), (1, 3));
/// ```
pub fn read(text: &str) -> Result<Shape, FormatError> {
    let parsed = parse(text, false)?;
    if parsed.rings.is_empty() {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Empty,
            "no `f` or `l` elements",
        ));
    }
    Ok(Shape::new(parsed.rings))
}

/// Reads the `v` vertices as a point set (3D if any z is non-zero).
pub fn read_points(text: &str) -> Result<PointCloud, FormatError> {
    let parsed: Vec<DVec3> = parse(text, true)?
        .vertices
        .into_iter()
        .map(|(p, _)| p)
        .collect();
    if parsed.is_empty() {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Empty,
            "no `v` vertices",
        ));
    }
    if parsed.iter().any(|p| p.z != 0.0) {
        Ok(PointCloud::spatial(parsed))
    } else {
        Ok(PointCloud::planar(parsed.iter().map(|p| p.truncate())))
    }
}

/// Writes vertices (z = 0), then one `f` per closed ring and one `l` per polyline.
pub fn write(shape: &Shape) -> String {
    let mut out = String::from("# written by sym\n");
    for p in shape.vertices() {
        out.push_str(&format!("v {} {} 0\n", num(p.x), num(p.y)));
    }
    let mut base = 1;
    for ring in &shape.rings {
        out.push_str(if ring.closed { "f" } else { "l" });
        for j in 0..ring.len() {
            out.push_str(&format!(" {}", base + j));
        }
        out.push('\n');
        base += ring.len();
    }
    out
}

/// Writes a point set as `v` lines (z = 0 for planar sets).
pub fn write_points(cloud: &PointCloud) -> String {
    let mut out = String::from("# written by sym\n");
    for p in &cloud.points {
        let z = if cloud.dim == Dim::Two { 0.0 } else { p.z };
        out.push_str(&format!("v {} {} {}\n", num(p.x), num(p.y), num(z)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn faces_with_slashes_and_negative_indices() {
        let s = read("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/9/9 2//5 -1\nl 1 2\n").unwrap();
        assert_eq!(s.rings.len(), 2);
        assert!(s.rings[0].closed && !s.rings[1].closed);
        assert_eq!(s.rings[0].points[2], DVec2::new(1.0, 1.0));
    }

    #[test]
    fn round_trip_is_exact() {
        let s = Shape::polygon(vec![
            DVec2::new(0.1, 1.0 / 3.0),
            DVec2::new(-2e-7, 5.0),
            DVec2::new(1e12, -0.3),
        ]);
        assert_eq!(read(&write(&s)).unwrap(), s);
    }

    #[test]
    fn errors_name_the_line() {
        let e = read("v 0 0 0\nv 1 x 0\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::BadNumber, 2));
        let e = read("v 0 0 0\nf 1 2 3\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::BadIndex, 2));
        let e = read("v 0 0 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Unsupported, 1));
        let e = read("v 0 0 0\nv 1 0 0\nf 1 2 -3\n").unwrap_err();
        assert_eq!((e.kind, e.position.column), (FormatErrorKind::BadIndex, 7));
        let e = read("v 0 0 0\nf 0 1 1\n").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::BadIndex);
        let e = read("v 0 0 0\nf -9223372036854775808\n").unwrap_err();
        assert_eq!(e.kind, FormatErrorKind::BadIndex);
        assert_eq!(
            read("# nothing\n").unwrap_err().kind,
            FormatErrorKind::Empty
        );
    }
}
