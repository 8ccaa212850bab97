//! Plain text: one point per line (`x y`, or `x y z` for 3D point sets), separated by
//! whitespace or commas; a blank line ends a ring; `#` starts a comment. Rings read from
//! text are closed polygons, unless the ring's first line is preceded by the directive
//! comment `#! polyline` (which other tools read as a plain comment); the writer emits it
//! for open rings so that write → read keeps them open.
//!
//! A point set may carry a **label column**: one token that is not a number, last (`x y
//! [z] label`) or first (`label x y [z]`), on every line or on none (a label on some lines
//! only is a [`FormatErrorKind::Structure`] error naming the line). Labels are any strings
//! without whitespace, commas or `#` that do not parse as numbers; shapes have none.
//!
//! The same format serves `.xyz` files without an atom count line (see `xyz.rs`).

use super::{column_of, error_at, num, parse_number_at, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{Dim, PointCloud, Ring, Shape};
use glam::DVec3;

const NAME: &str = "txt";

/// The directive that marks the next ring as an open polyline.
pub const POLYLINE_DIRECTIVE: &str = "#! polyline";

/// Where a line's label is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LabelAt {
    None,
    First,
    Last,
}

/// One point with its field count, label and position.
struct Pt {
    p: DVec3,
    arity: usize,
    label: Option<String>,
    label_at: LabelAt,
    line: usize,
}

/// Whether a token is meant as a number (`nan` and `inf` are numbers, rejected later as
/// non-finite).
fn numeric(tok: &str) -> bool {
    tok.parse::<f64>().is_ok()
}

/// The label position of a line's tokens: a line of 3 or 4 tokens whose first or last (not
/// both) is not a number, the others all numbers.
fn label_at(toks: &[&str]) -> LabelAt {
    if !(3..=4).contains(&toks.len()) {
        return LabelAt::None;
    }
    let (first, last) = (numeric(toks[0]), numeric(toks[toks.len() - 1]));
    let inner = toks[1..toks.len() - 1].iter().all(|t| numeric(t));
    match (first, last, inner) {
        (true, false, true) => LabelAt::Last,
        (false, true, true) => LabelAt::First,
        _ => LabelAt::None,
    }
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
        let mut toks: Vec<&str> = line
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .collect();
        let at = label_at(&toks);
        let label = match at {
            LabelAt::None => None,
            LabelAt::First => Some(toks.remove(0).to_string()),
            LabelAt::Last => toks.pop().map(str::to_string),
        };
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
                label,
                label_at: at,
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
        if let Some(pt) = g.points.iter().find(|pt| pt.label.is_some()) {
            return Err(FormatError::new(
                NAME,
                pt.line,
                FormatErrorKind::Unsupported,
                "a labelled point: labels belong to point sets, not shapes",
            ));
        }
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

/// Reads all points (blank lines ignored); 3D if the lines have three coordinates,
/// labelled if they have a label column.
///
/// # Errors
/// Mixing 2-coordinate and 3-coordinate lines is a [`FormatErrorKind::Structure`] error (it
/// usually means a lost coordinate), and so is a label column on some lines only or in
/// another position than on the first point line.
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
                "{} coordinates here but {first_arity} on the first point line",
                odd.arity
            ),
        ));
    }
    let first_label = all.first().map_or(LabelAt::None, |p| p.label_at);
    if let Some(odd) = all.iter().find(|p| p.label_at != first_label) {
        let what = |at: LabelAt| match at {
            LabelAt::None => "no label",
            LabelAt::First => "a label first",
            LabelAt::Last => "a label last",
        };
        return Err(FormatError::new(
            NAME,
            odd.line,
            FormatErrorKind::Structure,
            format!(
                "{} here but {} on the first point line: a label column must be on every line",
                what(odd.label_at),
                what(first_label)
            ),
        ));
    }
    let labels: Option<Vec<String>> = all.iter().map(|p| p.label.clone()).collect();
    let mut cloud = if first_arity == 3 {
        PointCloud::spatial(all.into_iter().map(|p| p.p).collect())
    } else {
        PointCloud::planar(all.into_iter().map(|p| p.p.truncate()))
    };
    cloud.labels = labels;
    Ok(cloud)
}

/// A label the label column can hold and read back: not empty, no whitespace, comma or
/// `#`, not a number.
pub(super) fn writable_label(label: &str) -> bool {
    !label.is_empty()
        && !label.contains(|c: char| c.is_whitespace() || c == ',' || c == '#')
        && !numeric(label)
}

/// The first label of `cloud` that [`writable_label`] rejects, as the writers' error.
pub(super) fn check_writable_labels(
    cloud: &PointCloud,
    format: &'static str,
) -> Result<(), FormatError> {
    let bad = cloud
        .labels
        .iter()
        .flatten()
        .enumerate()
        .find(|(_, l)| !writable_label(l));
    match bad {
        Some((i, l)) => Err(FormatError::new(
            format,
            0,
            FormatErrorKind::Unsupported,
            format!(
                "point {i}: the label `{l}` cannot be written in a label column (empty, a \
                 number, or with whitespace, `,` or `#`); use json or geojson"
            ),
        )),
        None => Ok(()),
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

/// Writes points as `x y` (planar) or `x y z` lines, with the label last when labelled.
///
/// # Errors
/// A label the column cannot hold ([`FormatErrorKind::Unsupported`]).
pub fn write_points(cloud: &PointCloud) -> Result<String, FormatError> {
    check_writable_labels(cloud, NAME)?;
    Ok(cloud
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let xyz = match cloud.dim {
                Dim::Two => format!("{} {}", num(p.x), num(p.y)),
                Dim::Three => format!("{} {} {}", num(p.x), num(p.y), num(p.z)),
            };
            match cloud.label(i) {
                Some(l) => format!("{xyz} {l}\n"),
                None => format!("{xyz}\n"),
            }
        })
        .collect())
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
        assert_eq!(read_points(&write_points(&c).unwrap()).unwrap(), c);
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

    #[test]
    fn label_columns() {
        let c = read_points("0 0 0 C\n1 0 0 O # carbon monoxide\n").unwrap();
        assert_eq!(c.labels, Some(vec!["C".to_string(), "O".to_string()]));
        assert_eq!(c.dim, Dim::Three);
        assert_eq!(read_points(&write_points(&c).unwrap()).unwrap(), c);
        // First or last, 2D or 3D.
        let c = read_points("a 0 0\nb 1 0\n").unwrap();
        assert_eq!((c.dim, c.label(1)), (Dim::Two, Some("b")));
        // On some lines only: an error naming the line.
        let e = read_points("0 0 0 C\n1 0 0\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Structure, 2));
        let e = read_points("0 0\n1 0 H\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Structure, 2));
        let e = read_points("C 0 0\n1 0 H\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Structure, 2));
        // A label alone, or between numbers, is no label column.
        assert_eq!(
            read_points("0 x 0\n").unwrap_err().kind,
            FormatErrorKind::BadNumber
        );
        assert_eq!(
            read_points("1 abc\n").unwrap_err().kind,
            FormatErrorKind::BadNumber
        );
        // Shapes have no labels.
        let e = read_shape("0 0 a\n1 0 a\n0 1 a\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Unsupported, 1));
        // Labels the column cannot hold are refused by the writer.
        let bad = PointCloud::planar([glam::DVec2::ZERO]).with_labels(["two words"]);
        assert_eq!(
            write_points(&bad).unwrap_err().kind,
            FormatErrorKind::Unsupported
        );
        let num = PointCloud::planar([glam::DVec2::ZERO]).with_labels(["12"]);
        assert!(write_points(&num).is_err());
    }
}
