//! Wavefront OBJ as in the paper's data: `v x y z` vertices (z must be 0 for shapes),
//! `f` faces (any slash form `a`, `a/b`, `a//c`, `a/b/c`; negative indices count back from the
//! last vertex read) as closed rings, `l` lines as open polylines. `vt`, `vn`, `g`, `o`,
//! `s`, `usemtl`, `mtllib` and comments are ignored, even when faces refer to texture or
//! normal indices that do not exist.

use super::parse_number;
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{PointCloud, Ring, Shape};
use glam::{DVec2, DVec3};

const NAME: &str = "obj";

struct Parsed {
    vertices: Vec<(DVec3, usize)>,
    rings: Vec<Ring>,
}

fn parse(text: &str) -> Result<Parsed, FormatError> {
    let mut vertices: Vec<(DVec3, usize)> = Vec::new();
    let mut rings = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        let mut tokens = line.split_whitespace();
        let Some(tag) = tokens.next() else { continue };
        match tag {
            "v" => {
                let nums: Vec<&str> = tokens.collect();
                if nums.len() < 2 || nums.len() > 4 {
                    return Err(FormatError::new(
                        NAME,
                        line_no,
                        FormatErrorKind::Syntax,
                        format!(
                            "`v` needs 2 or 3 coordinates (optionally w), got {}",
                            nums.len()
                        ),
                    ));
                }
                let x = parse_number(NAME, line_no, nums[0])?;
                let y = parse_number(NAME, line_no, nums[1])?;
                let z = match nums.get(2) {
                    Some(t) => parse_number(NAME, line_no, t)?,
                    None => 0.0,
                };
                vertices.push((DVec3::new(x, y, z), line_no));
            }
            "f" | "l" => {
                let mut points = Vec::new();
                for tok in tokens {
                    let idx_str = tok.split('/').next().unwrap_or("");
                    let idx: i64 = idx_str.parse().map_err(|_| {
                        FormatError::new(
                            NAME,
                            line_no,
                            FormatErrorKind::Syntax,
                            format!("bad index `{tok}`"),
                        )
                    })?;
                    let n = vertices.len() as i64;
                    let resolved = if idx > 0 { idx - 1 } else { n + idx };
                    if idx == 0 || resolved < 0 || resolved >= n {
                        return Err(FormatError::new(
                            NAME,
                            line_no,
                            FormatErrorKind::BadIndex,
                            format!("vertex index {idx} refers to no vertex ({n} read so far)"),
                        ));
                    }
                    let (p, vline) = vertices[resolved as usize];
                    if p.z != 0.0 {
                        return Err(FormatError::new(
                            NAME,
                            vline,
                            FormatErrorKind::Unsupported,
                            format!("vertex has z = {} but shapes are planar (z must be 0)", p.z),
                        ));
                    }
                    points.push(p.truncate());
                }
                let min = if tag == "f" { 3 } else { 2 };
                if points.len() < min {
                    return Err(FormatError::new(
                        NAME,
                        line_no,
                        FormatErrorKind::Syntax,
                        format!(
                            "`{tag}` needs at least {min} vertices, got {}",
                            points.len()
                        ),
                    ));
                }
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
pub fn read(text: &str) -> Result<Shape, FormatError> {
    let parsed = parse(text)?;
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
    let parsed = parse_points_only(text)?;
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

fn parse_points_only(text: &str) -> Result<Vec<DVec3>, FormatError> {
    // Faces may be 3D here: only the vertex lines matter.
    let filtered: String = text
        .lines()
        .map(|l| {
            if l.trim_start().starts_with("v ") {
                l
            } else {
                ""
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    Ok(parse(&filtered)?
        .vertices
        .into_iter()
        .map(|(p, _)| p)
        .collect())
}

/// Writes vertices (z = 0), then one `f` per closed ring and one `l` per polyline.
pub fn write(shape: &Shape) -> String {
    let mut out = String::from("# written by sym\n");
    for p in shape.vertices() {
        out.push_str(&format!("v {:?} {:?} 0\n", p.x, p.y));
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

/// Writes a planar point list as `v` lines (helper for point-set output).
pub fn write_points_2d(points: &[DVec2]) -> String {
    points
        .iter()
        .map(|p| format!("v {:?} {:?} 0\n", p.x, p.y))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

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
    }
}
