//! Plain text: one point per line (`x y`, or `x y z` for 3D point sets), separated by
//! whitespace or commas; a blank line ends a ring; `#` starts a comment. Rings read from
//! text are closed polygons.

use super::parse_number;
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{PointCloud, Ring, Shape};
use glam::DVec3;

const NAME: &str = "txt";

/// Groups of `(point, arity, line)`, split at blank lines.
fn parse_groups(text: &str) -> Result<Vec<Vec<(DVec3, usize, usize)>>, FormatError> {
    let mut groups = vec![Vec::new()];
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            if raw.trim().is_empty() && groups.last().is_some_and(|g| !g.is_empty()) {
                groups.push(Vec::new());
            }
            continue;
        }
        let toks: Vec<&str> = line
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .collect();
        if toks.len() != 2 && toks.len() != 3 {
            return Err(FormatError::new(
                NAME,
                line_no,
                FormatErrorKind::Syntax,
                format!("expected `x y` or `x y z`, got {} fields", toks.len()),
            ));
        }
        let x = parse_number(NAME, line_no, toks[0])?;
        let y = parse_number(NAME, line_no, toks[1])?;
        let z = match toks.get(2) {
            Some(t) => parse_number(NAME, line_no, t)?,
            None => 0.0,
        };
        if let Some(g) = groups.last_mut() {
            g.push((DVec3::new(x, y, z), toks.len(), line_no));
        }
    }
    groups.retain(|g| !g.is_empty());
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

/// Reads rings (closed polygons); 3D lines with non-zero z are rejected.
pub fn read_shape(text: &str) -> Result<Shape, FormatError> {
    let groups = parse_groups(text)?;
    let mut rings = Vec::new();
    for g in groups {
        if let Some(&(_, _, line)) = g.iter().find(|(p, _, _)| p.z != 0.0) {
            return Err(FormatError::new(
                NAME,
                line,
                FormatErrorKind::Unsupported,
                "non-zero z in a 2D shape",
            ));
        }
        rings.push(Ring::closed(
            g.into_iter().map(|(p, _, _)| p.truncate()).collect(),
        ));
    }
    Ok(Shape::new(rings))
}

/// Reads all points (blank lines ignored); 3D if any line has three fields.
pub fn read_points(text: &str) -> Result<PointCloud, FormatError> {
    let all: Vec<(DVec3, usize, usize)> = parse_groups(text)?.into_iter().flatten().collect();
    if all.iter().any(|&(_, arity, _)| arity == 3) {
        Ok(PointCloud::spatial(
            all.into_iter().map(|(p, _, _)| p).collect(),
        ))
    } else {
        Ok(PointCloud::planar(
            all.into_iter().map(|(p, _, _)| p.truncate()),
        ))
    }
}

/// Writes rings as `x y` lines with a blank line between rings.
pub fn write_shape(shape: &Shape) -> String {
    let mut out = String::new();
    for (r, ring) in shape.rings.iter().enumerate() {
        if r > 0 {
            out.push('\n');
        }
        for p in &ring.points {
            out.push_str(&format!("{:?} {:?}\n", p.x, p.y));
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
            crate::shape::Dim::Two => format!("{:?} {:?}\n", p.x, p.y),
            crate::shape::Dim::Three => format!("{:?} {:?} {:?}\n", p.x, p.y, p.z),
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
    fn points_3d() {
        let c = read_points("0 0 1\n1 2 3\n").unwrap();
        assert_eq!(c.dim, crate::shape::Dim::Three);
        assert_eq!(read_points(&write_points(&c)).unwrap(), c);
        assert_eq!(
            read_points("1 nan\n").unwrap_err().kind,
            FormatErrorKind::NonFinite
        );
    }
}
