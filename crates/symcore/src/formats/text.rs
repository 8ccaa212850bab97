//! Plain text: one point per line (`x y`, or `x y z` for 3D point sets), separated by
//! whitespace or commas; a blank line ends a ring; `#` starts a comment. Rings read from
//! text are closed polygons, unless the ring's first line is preceded by the directive
//! comment `#! polyline` (which other tools read as a plain comment); the writer emits it
//! for open rings so that write → read keeps them open.
//!
//! The same format serves XYZ point sets (`.xyz`): every line `x y z`.

use super::{column_of, error_at, num, parse_number_at, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{Dim, PointCloud, Ring, Shape};
use glam::DVec3;

const NAME: &str = "txt";

/// The directive that marks the next ring as an open polyline.
pub const POLYLINE_DIRECTIVE: &str = "#! polyline";

/// One point with its field count and position.
struct Pt {
    p: DVec3,
    arity: usize,
    line: usize,
}

/// A ring's points and whether it was marked open.
struct Group {
    points: Vec<Pt>,
    open: bool,
}

/// Groups of points, split at blank lines.
fn parse_groups(text: &str) -> Result<Vec<Group>, FormatError> {
    let mut groups = vec![Group {
        points: Vec::new(),
        open: false,
    }];
    for (i, raw) in strip_bom(text).lines().enumerate() {
        let line_no = i + 1;
        if raw.trim() == POLYLINE_DIRECTIVE {
            if groups.last().is_some_and(|g| !g.points.is_empty()) {
                groups.push(Group {
                    points: Vec::new(),
                    open: true,
                });
            } else if let Some(g) = groups.last_mut() {
                g.open = true;
            }
            continue;
        }
        let line = raw.split('#').next().unwrap_or("");
        if line.trim().is_empty() {
            // Only a truly blank line separates rings; a comment line does not.
            if raw.trim().is_empty() && groups.last().is_some_and(|g| !g.points.is_empty()) {
                groups.push(Group {
                    points: Vec::new(),
                    open: false,
                });
            }
            continue;
        }
        let toks: Vec<&str> = line
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .collect();
        if toks.len() != 2 && toks.len() != 3 {
            return Err(error_at(
                NAME,
                line_no,
                toks.first().map_or(0, |t| column_of(raw, t)),
                FormatErrorKind::Syntax,
                format!("expected `x y` or `x y z`, got {} fields", toks.len()),
            ));
        }
        let mut xyz = [0.0; 3];
        for (slot, tok) in xyz.iter_mut().zip(&toks) {
            *slot = parse_number_at(NAME, line_no, column_of(raw, tok), tok)?;
        }
        if let Some(g) = groups.last_mut() {
            g.points.push(Pt {
                p: DVec3::from_array(xyz),
                arity: toks.len(),
                line: line_no,
            });
        }
    }
    groups.retain(|g| !g.points.is_empty());
    if groups.is_empty() {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Empty,
            "no points",
        ));
    }
    Ok(groups)
}

/// Reads rings (closed polygons unless marked `#! polyline`); non-zero z is rejected.
///
/// # Examples
/// ```
/// let s = symcore::read_shape("0 0\n1 0\n0 1\n\n#! polyline\n5 5\n6 6\n", symcore::Format::Text).unwrap();
/// assert_eq!(s.rings.len(), 2);
/// assert!(s.rings[0].closed && !s.rings[1].closed);
/// ```
pub fn read_shape(text: &str) -> Result<Shape, FormatError> {
    let groups = parse_groups(text)?;
    let mut rings = Vec::new();
    for g in groups {
        if let Some(pt) = g.points.iter().find(|pt| pt.p.z != 0.0) {
            return Err(FormatError::new(
                NAME,
                pt.line,
                FormatErrorKind::Unsupported,
                format!(
                    "z = {} in a 2D shape (z must be 0); read it as a point set instead",
                    pt.p.z
                ),
            ));
        }
        let points = g.points.iter().map(|pt| pt.p.truncate()).collect();
        rings.push(if g.open {
            Ring::open(points)
        } else {
            Ring::closed(points)
        });
    }
    Ok(Shape::new(rings))
}

/// Reads all points (blank lines ignored); 3D if the lines have three fields.
///
/// # Errors
/// Mixing 2-field and 3-field lines is a [`FormatErrorKind::Structure`] error (it usually
/// means a lost coordinate).
pub fn read_points(text: &str) -> Result<PointCloud, FormatError> {
    let all: Vec<Pt> = parse_groups(text)?
        .into_iter()
        .flat_map(|g| g.points)
        .collect();
    let first_arity = all.first().map_or(2, |p| p.arity);
    if let Some(odd) = all.iter().find(|p| p.arity != first_arity) {
        return Err(FormatError::new(
            NAME,
            odd.line,
            FormatErrorKind::Structure,
            format!(
                "{} fields here but {first_arity} on the first point line",
                odd.arity
            ),
        ));
    }
    if first_arity == 3 {
        Ok(PointCloud::spatial(all.into_iter().map(|p| p.p).collect()))
    } else {
        Ok(PointCloud::planar(all.into_iter().map(|p| p.p.truncate())))
    }
}

/// Writes rings as `x y` lines with a blank line between rings (`#! polyline` before
/// open rings).
pub fn write_shape(shape: &Shape) -> String {
    let mut out = String::new();
    for (r, ring) in shape.rings.iter().enumerate() {
        if r > 0 {
            out.push('\n');
        }
        if !ring.closed {
            out.push_str(POLYLINE_DIRECTIVE);
            out.push('\n');
        }
        for p in &ring.points {
            out.push_str(&format!("{} {}\n", num(p.x), num(p.y)));
        }
    }
    out
}

/// Writes points as `x y` (planar) or `x y z` lines.
pub fn write_points(cloud: &PointCloud) -> String {
    cloud
        .points
        .iter()
        .map(|p| match cloud.dim {
            Dim::Two => format!("{} {}\n", num(p.x), num(p.y)),
            Dim::Three => format!("{} {} {}\n", num(p.x), num(p.y), num(p.z)),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn rings_split_at_blank_lines() {
        let s = read_shape("# square\n0 0\n1 0\n1 1\n\n\n5 5\n6 5\n6 6 # tri\n").unwrap();
        assert_eq!(s.rings.len(), 2);
        assert_eq!(s.rings[1].points[2], DVec2::new(6.0, 6.0));
        assert_eq!(read_shape(&write_shape(&s)).unwrap(), s);
    }

    #[test]
    fn polylines_survive_a_round_trip() {
        let s = Shape::new(vec![
            Ring::open(vec![DVec2::ZERO, DVec2::X]),
            Ring::closed(vec![DVec2::ZERO, DVec2::X, DVec2::Y]),
            Ring::open(vec![DVec2::Y, DVec2::ONE]),
        ]);
        assert_eq!(read_shape(&write_shape(&s)).unwrap(), s);
    }

    #[test]
    fn points_3d() {
        let c = read_points("0 0 1\n1 2 3\n").unwrap();
        assert_eq!(c.dim, crate::shape::Dim::Three);
        assert_eq!(read_points(&write_points(&c)).unwrap(), c);
        let e = read_points("1 nan\n").unwrap_err();
        assert_eq!((e.kind, e.position.column), (FormatErrorKind::NonFinite, 3));
        let e = read_points("1 2 3\n1 2\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Structure, 2));
        let e = read_shape("0 0 0\n1 0 1\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Unsupported, 2));
        assert_eq!(
            read_shape("\u{feff}# c\n\n").unwrap_err().kind,
            FormatErrorKind::Empty
        );
    }
}
