//! Object File Format (OFF) polyhedra: a header line `OFF` (also `COFF`, `NOFF`, `CNOFF`, or
//! the counts on the header line), the counts `vertices faces edges`, one vertex per line
//! (`x y z`, further numbers such as colours ignored), then one face per line (`k i₁ … i_k`,
//! 0-based indices, further numbers ignored). `#` starts a comment; blank lines are skipped.
//! Faces are counter-clockwise seen from outside. Errors name the line.
//!
//! # Examples
//! ```
//! let text = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
//! let p = symcore::polyhedron::off::read(text).unwrap();
//! assert_eq!((p.vertex_count(), p.face_count()), (4, 4));
//! ```

use super::obj::invalid;
use super::{Polyhedron, PolyhedronReadError};
use crate::error::{FormatError, FormatErrorKind};
use crate::formats::{column_of, error_at, parse_number_at, strip_bom};
use glam::DVec3;

const NAME: &str = "off";

/// Reads an OFF polyhedron.
///
/// # Errors
/// [`PolyhedronReadError::Format`] for a missing header, bad counts, numbers or indices, or
/// fewer lines than the counts say; [`PolyhedronReadError::Invalid`] with the line of the
/// face or vertex when the mesh is not a closed oriented polyhedron.
pub fn read(text: &str) -> Result<Polyhedron, PolyhedronReadError> {
    // Non-blank lines without comments, with their 1-based numbers and raw text.
    let mut lines = strip_bom(text).lines().enumerate().filter_map(|(i, raw)| {
        let body = raw.split('#').next().unwrap_or("");
        (!body.trim().is_empty()).then_some((i + 1, raw, body))
    });
    let syntax = |line: usize, col: usize, msg: String| -> PolyhedronReadError {
        error_at(NAME, line, col, FormatErrorKind::Syntax, msg).into()
    };
    let Some((line_no, raw, body)) = lines.next() else {
        return Err(FormatError::new(NAME, 0, FormatErrorKind::Empty, "empty file").into());
    };
    let mut tokens = body.split_whitespace();
    let head = tokens.next().unwrap_or("");
    if !matches!(head, "OFF" | "COFF" | "NOFF" | "CNOFF") {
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
    let count = |tok: &str| -> Result<usize, PolyhedronReadError> {
        tok.parse::<usize>().map_err(|_| {
            error_at(
                NAME,
                count_line,
                column_of(count_raw, tok),
                FormatErrorKind::BadNumber,
                format!("`{tok}` is not a count"),
            )
            .into()
        })
    };
    let (nv, nf) = (count(counts[0])?, count(counts[1])?);
    // Counts come from the file: never reserve more than the text could hold.
    let cap = text.len() / 2 + 1;
    let mut vertices = Vec::with_capacity(nv.min(cap));
    let mut vertex_line = Vec::with_capacity(nv.min(cap));
    for k in 0..nv {
        let Some((l, r, b)) = lines.next() else {
            return Err(syntax(
                0,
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
            return Err(syntax(
                0,
                0,
                format!("the file ends after {k} of {nf} faces"),
            ));
        };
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
    if nf == 0 {
        return Err(FormatError::new(NAME, count_line, FormatErrorKind::Empty, "no faces").into());
    }
    Polyhedron::from_flat(vertices, &sizes, &indices)
        .map_err(|e| invalid(NAME, e, &vertex_line, &face_line))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polyhedron::PolyhedronError;

    const TETRA: &str = "OFF # a tetrahedron\n\n4 4 6\n0 0 0\n1 0 0 255 0 0\n0 1 0\n0 0 1\n\
        3 0 2 1\n3 0 1 3  0.5 0.5 0.5\n3 1 2 3\n3 2 0 3\n";

    #[test]
    fn tetrahedron_with_colours_and_comments() {
        let p = read(TETRA).unwrap();
        assert_eq!(
            (p.vertex_count(), p.face_count(), p.edge_count()),
            (4, 4, 6)
        );
        let inline =
            read("OFF 4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n");
        assert_eq!(inline.unwrap(), p);
    }

    #[test]
    fn errors_name_the_line() {
        let fmt = |t: &str| match read(t).unwrap_err() {
            PolyhedronReadError::Format(f) => (f.kind, f.position.line),
            e => panic!("{e}"),
        };
        assert_eq!(fmt("PLY\n"), (FormatErrorKind::Syntax, 1));
        assert_eq!(fmt(""), (FormatErrorKind::Empty, 0));
        assert_eq!(fmt("OFF\nfour 4 6\n").0, FormatErrorKind::BadNumber);
        assert_eq!(
            fmt(&TETRA.replace("0 0 1\n3", "0 inf 1\n3")),
            (FormatErrorKind::NonFinite, 7)
        );
        assert_eq!(
            fmt(&TETRA.replace("3 1 2 3", "3 1 2 4")),
            (FormatErrorKind::BadIndex, 10)
        );
        assert_eq!(
            fmt(&TETRA.replace("3 1 2 3", "4 1 2 3")),
            (FormatErrorKind::Syntax, 10)
        );
        assert_eq!(fmt("OFF\n4 4 6\n0 0 0\n").0, FormatErrorKind::Syntax);
        match read(&TETRA.replace("3 1 2 3\n", "3 1 3 2\n")).unwrap_err() {
            PolyhedronReadError::Invalid {
                line: 8,
                error: PolyhedronError::InconsistentOrientation { .. },
                ..
            } => {}
            e => panic!("{e}"),
        }
    }
}
