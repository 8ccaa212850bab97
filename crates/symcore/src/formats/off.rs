//! Object File Format (OFF): a header line `OFF` (also `COFF`, `NOFF`, `CNOFF`, or the
//! counts on the header line), the counts `vertices faces edges`, one vertex per line
//! (`x y z`, further numbers such as colours ignored), then one face per line (`k i₁ … i_k`,
//! 0-based indices, further numbers ignored). `#` starts a comment; blank lines are skipped.
//! Errors name the line.
//!
//! OFF is a polyhedron format ([`crate::read_polyhedron`] reads it as a closed surface);
//! here it is also read as a planar shape (its faces as closed rings, when every vertex a
//! face uses has z = 0, as for OBJ) and as a point set (its vertices). OFF has no polylines:
//! [`write`] writes an open ring as a face, which reads back closed.

use super::{column_of, error_at, num, parse_number_at, strip_bom};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{Dim, PointCloud, Ring, Shape};
use glam::DVec3;

pub(crate) const NAME: &str = "off";

/// The parsed file: vertices and faces (flat), with the line each came from.
pub(crate) struct Mesh {
    pub vertices: Vec<DVec3>,
    pub vertex_line: Vec<usize>,
    /// `sizes[f]` indices of face `f`, one face after another in `indices`.
    pub sizes: Vec<usize>,
    pub indices: Vec<usize>,
    pub face_line: Vec<usize>,
    /// The line of the counts.
    pub count_line: usize,
}

/// Whether `word` is an OFF header keyword (for [`super::Format::sniff`]).
pub(crate) fn is_header(word: &str) -> bool {
    matches!(word, "OFF" | "COFF" | "NOFF" | "CNOFF")
}

/// Parses the header, the counts, the vertices and the faces (any number, also none).
pub(crate) fn parse(text: &str) -> Result<Mesh, FormatError> {
    // Non-blank lines without comments, with their 1-based numbers and raw text.
    let mut lines = strip_bom(text).lines().enumerate().filter_map(|(i, raw)| {
        let body = raw.split('#').next().unwrap_or("");
        (!body.trim().is_empty()).then_some((i + 1, raw, body))
    });
    let syntax = |line: usize, col: usize, msg: String| -> FormatError {
        error_at(NAME, line, col, FormatErrorKind::Syntax, msg)
    };
    let Some((line_no, raw, body)) = lines.next() else {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Empty,
            "empty file",
        ));
    };
    let mut tokens = body.split_whitespace();
    let head = tokens.next().unwrap_or("");
    if !is_header(head) {
        return Err(syntax(
            line_no,
            column_of(raw, head),
            format!("expected the header `OFF`, found `{head}`"),
        ));
    }
    // The counts: on the header line, or the next line.
    let rest: Vec<&str> = tokens.collect();
    let (count_line, count_raw, counts) = if rest.is_empty() {
        let Some((l, r, b)) = lines.next() else {
            return Err(syntax(
                line_no,
                0,
                "missing the counts `vertices faces edges`".into(),
            ));
        };
        (l, r, b.split_whitespace().collect::<Vec<_>>())
    } else {
        (line_no, raw, rest)
    };
    if counts.len() < 2 {
        return Err(syntax(
            count_line,
            0,
            "the counts line needs `vertices faces [edges]`".into(),
        ));
    }
    let count = |tok: &str| -> Result<usize, FormatError> {
        tok.parse::<usize>().map_err(|_| {
            error_at(
                NAME,
                count_line,
                column_of(count_raw, tok),
                FormatErrorKind::BadNumber,
                format!("`{tok}` is not a count"),
            )
        })
    };
    let (nv, nf) = (count(counts[0])?, count(counts[1])?);
    // Counts come from the file: never reserve more than the text could hold.
    let cap = text.len() / 2 + 1;
    let mut vertices = Vec::with_capacity(nv.min(cap));
    let mut vertex_line = Vec::with_capacity(nv.min(cap));
    for k in 0..nv {
        let Some((l, r, b)) = lines.next() else {
            // At the last line: where more was expected.
            return Err(syntax(
                text.lines().count().max(1),
                0,
                format!("the file ends after {k} of {nv} vertices"),
            ));
        };
        let nums: Vec<&str> = b.split_whitespace().collect();
        if nums.len() < 3 {
            return Err(syntax(
                l,
                0,
                format!("a vertex needs 3 coordinates, got {}", nums.len()),
            ));
        }
        let mut xyz = [0.0; 3];
        for (slot, tok) in xyz.iter_mut().zip(&nums) {
            *slot = parse_number_at(NAME, l, column_of(r, tok), tok)?;
        }
        vertices.push(DVec3::from_array(xyz));
        vertex_line.push(l);
    }
    let mut sizes = Vec::with_capacity(nf.min(cap));
    let mut indices = Vec::new();
    let mut face_line = Vec::with_capacity(nf.min(cap));
    for k in 0..nf {
        let Some((l, r, b)) = lines.next() else {
            // At the last line: where more was expected.
            return Err(syntax(
                text.lines().count().max(1),
                0,
                format!("the file ends after {k} of {nf} faces"),
            ));
        };
        // Non-blank: at least one token.
        let toks: Vec<&str> = b.split_whitespace().collect();
        let len: usize = toks[0].parse().map_err(|_| {
            error_at(
                NAME,
                l,
                column_of(r, toks[0]),
                FormatErrorKind::BadNumber,
                format!("`{}` is not a vertex count", toks[0]),
            )
        })?;
        if toks.len() < len + 1 {
            return Err(syntax(
                l,
                0,
                format!("the face lists {} of its {len} vertices", toks.len() - 1),
            ));
        }
        for tok in &toks[1..=len] {
            let i: usize = tok.parse().ok().filter(|&i| i < nv).ok_or_else(|| {
                error_at(
                    NAME,
                    l,
                    column_of(r, tok),
                    FormatErrorKind::BadIndex,
                    format!("`{tok}` is not a vertex index below {nv}"),
                )
            })?;
            indices.push(i);
        }
        sizes.push(len);
        face_line.push(l);
    }
    Ok(Mesh {
        vertices,
        vertex_line,
        sizes,
        indices,
        face_line,
        count_line,
    })
}

/// Reads the faces as closed rings of a planar shape.
///
/// # Errors
/// As [`parse`]; [`FormatErrorKind::Empty`] without faces; [`FormatErrorKind::Unsupported`]
/// (at the vertex's line) when a face uses a vertex with z ≠ 0: a polyhedron, not a shape.
pub fn read_shape(text: &str) -> Result<Shape, FormatError> {
    let mesh = parse(text)?;
    if mesh.sizes.is_empty() {
        return Err(FormatError::new(
            NAME,
            mesh.count_line,
            FormatErrorKind::Empty,
            "no faces",
        ));
    }
    let mut rings = Vec::with_capacity(mesh.sizes.len());
    let mut at = 0;
    for &len in &mesh.sizes {
        let mut points = Vec::with_capacity(len);
        for &i in &mesh.indices[at..at + len] {
            let p = mesh.vertices[i];
            if p.z != 0.0 {
                return Err(FormatError::new(
                    NAME,
                    mesh.vertex_line[i],
                    FormatErrorKind::Unsupported,
                    format!(
                        "vertex has z = {} but shapes are planar (z must be 0); \
                         read it as a polyhedron or a point set instead",
                        p.z
                    ),
                ));
            }
            points.push(p.truncate());
        }
        // Too few vertices is a geometric problem: validation reports it per ring.
        rings.push(Ring::closed(points));
        at += len;
    }
    Ok(Shape::new(rings))
}

/// Reads the vertices as a point set (planar when every z is 0).
///
/// # Errors
/// As [`parse`]; [`FormatErrorKind::Empty`] without vertices.
pub fn read_points(text: &str) -> Result<PointCloud, FormatError> {
    let mesh = parse(text)?;
    if mesh.vertices.is_empty() {
        return Err(FormatError::new(
            NAME,
            mesh.count_line,
            FormatErrorKind::Empty,
            "no vertices",
        ));
    }
    if mesh.vertices.iter().any(|p| p.z != 0.0) {
        Ok(PointCloud::spatial(mesh.vertices))
    } else {
        Ok(PointCloud::planar(
            mesh.vertices.iter().map(|p| p.truncate()),
        ))
    }
}

/// Writes a shape: its vertices (z = 0) in the global numbering, one face per ring (an open
/// ring too: OFF has no polylines).
pub fn write(shape: &Shape) -> String {
    let mut out = format!(
        "OFF\n# written by sym\n{} {} 0\n",
        shape.vertex_count(),
        shape.rings.len()
    );
    for p in shape.vertices() {
        out.push_str(&format!("{} {} 0\n", num(p.x), num(p.y)));
    }
    let mut base = 0;
    for ring in &shape.rings {
        out.push_str(&ring.len().to_string());
        for j in 0..ring.len() {
            out.push_str(&format!(" {}", base + j));
        }
        out.push('\n');
        base += ring.len();
    }
    out
}

/// Writes a point set as vertices without faces.
pub fn write_points(cloud: &PointCloud) -> String {
    let mut out = format!("OFF\n# written by sym\n{} 0 0\n", cloud.points.len());
    for p in &cloud.points {
        let z = if cloud.dim == Dim::Two { 0.0 } else { p.z };
        out.push_str(&format!("{} {} {}\n", num(p.x), num(p.y), num(z)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planar_faces_are_rings_and_3d_faces_are_not_a_shape() {
        let square = "OFF\n4 1 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n4 0 1 2 3\n";
        let s = read_shape(square).unwrap();
        assert_eq!((s.rings.len(), s.vertex_count(), s.area()), (1, 4, 4.0));
        let tetra = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
        let e = read_shape(tetra).unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Unsupported, 6));
        let c = read_points(tetra).unwrap();
        assert_eq!((c.dim, c.points.len()), (Dim::Three, 4));
        let e = read_shape("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Empty, 2));
        assert_eq!(
            read_points("OFF 0 0 0\n").unwrap_err().kind,
            FormatErrorKind::Empty
        );
    }

    #[test]
    fn errors_name_the_line() {
        let fmt = |t: &str| {
            let e = parse(t).err().expect("an error");
            (e.kind, e.position.line)
        };
        assert_eq!(fmt("PLY\n"), (FormatErrorKind::Syntax, 1));
        assert_eq!(fmt(""), (FormatErrorKind::Empty, 0));
        assert_eq!(fmt("OFF\nfour 4 6\n").0, FormatErrorKind::BadNumber);
        assert_eq!(fmt("OFF\n4\n"), (FormatErrorKind::Syntax, 2));
        assert_eq!(fmt("OFF\n1 0\n0 nan 0\n"), (FormatErrorKind::NonFinite, 3));
        assert_eq!(
            fmt("OFF\n1 1\n0 0 0\n3 0 0 1\n"),
            (FormatErrorKind::BadIndex, 4)
        );
        assert_eq!(
            fmt("OFF\n1 1\n0 0 0\n3 0 0\n"),
            (FormatErrorKind::Syntax, 4)
        );
        assert_eq!(fmt("OFF\n4 4 6\n0 0 0\n").0, FormatErrorKind::Syntax);
    }
}
