//! Wavefront OBJ polyhedra: `v x y z [w]` vertices and `f` faces (any slash form `a`, `a/b`,
//! `a//c`, `a/b/c`; negative indices count back from the last vertex read), each face
//! counter-clockwise seen from outside. `vt`, `vn`, `g`, `o`, `s`, `usemtl`, `mtllib`,
//! unknown statements and comments are ignored; an `l` polyline is an error (a closed surface
//! has none). Errors name the line (and column for syntax), mesh errors the line of the face
//! or vertex concerned.
//!
//! The 2D shape reader is `formats::obj`; this one keeps the third coordinate and the faces
//! as a surface.

use super::{Polyhedron, invalid};
use crate::error::{Error, FormatError, FormatErrorKind};
use crate::formats::{column_of, error_at, parse_number_at, strip_bom};
use glam::DVec3;

const NAME: &str = "obj";

/// Reads an OBJ polyhedron (errors as [`super::read_polyhedron`]).
pub(super) fn read(text: &str) -> Result<Polyhedron, Error> {
    let mut vertices: Vec<DVec3> = Vec::new();
    let mut vertex_line: Vec<usize> = Vec::new();
    let mut sizes: Vec<usize> = Vec::new();
    let mut indices: Vec<usize> = Vec::new();
    let mut face_line: Vec<usize> = Vec::new();
    for (i, raw) in strip_bom(text).lines().enumerate() {
        let line_no = i + 1;
        let line = raw.split('#').next().unwrap_or("");
        let mut tokens = line.split_whitespace();
        let Some(tag) = tokens.next() else { continue };
        match tag {
            "v" => {
                let nums: Vec<&str> = tokens.collect();
                if nums.len() != 3 && nums.len() != 4 {
                    return Err(error_at(
                        NAME,
                        line_no,
                        column_of(raw, tag),
                        FormatErrorKind::Syntax,
                        format!("`v` needs 3 coordinates (optionally w), got {}", nums.len()),
                    )
                    .into());
                }
                let mut xyz = [0.0; 3];
                for (slot, tok) in xyz.iter_mut().zip(&nums) {
                    *slot = parse_number_at(NAME, line_no, column_of(raw, tok), tok)?;
                }
                vertices.push(DVec3::from_array(xyz));
                vertex_line.push(line_no);
            }
            "f" => {
                let before = indices.len();
                for tok in tokens {
                    indices.push(face_index(raw, tok, line_no, vertices.len())?);
                }
                sizes.push(indices.len() - before);
                face_line.push(line_no);
            }
            "l" => {
                return Err(error_at(
                    NAME,
                    line_no,
                    column_of(raw, tag),
                    FormatErrorKind::Unsupported,
                    "`l` polylines cannot be part of a closed surface",
                )
                .into());
            }
            _ => {}
        }
    }
    if sizes.is_empty() {
        return Err(FormatError::new(NAME, 0, FormatErrorKind::Empty, "no `f` faces").into());
    }
    Polyhedron::from_flat(vertices, &sizes, &indices)
        .map_err(|e| invalid(NAME, e, &vertex_line, &face_line))
}

/// A 0-based vertex index from an `f` token (`a`, `a/b`, `a//c`, `a/b/c`, negative = relative).
fn face_index(raw: &str, tok: &str, line_no: usize, read: usize) -> Result<usize, FormatError> {
    let col = column_of(raw, tok);
    let idx: i64 = tok.split('/').next().unwrap_or("").parse().map_err(|_| {
        error_at(
            NAME,
            line_no,
            col,
            FormatErrorKind::BadIndex,
            format!("`{tok}` is not a vertex index"),
        )
    })?;
    let n = read as i64;
    let resolved = if idx > 0 {
        idx - 1
    } else {
        n.saturating_add(idx)
    };
    usize::try_from(resolved)
        .ok()
        .filter(|&r| idx != 0 && r < read)
        .ok_or_else(|| {
            error_at(
                NAME,
                line_no,
                col,
                FormatErrorKind::BadIndex,
                format!("vertex index {idx} refers to no vertex ({n} read so far)"),
            )
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::{MeshError, Position};
    use crate::polyhedron::PolyhedronError;

    const CUBE: &str = "# unit cube\no cube\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n\
        v 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\nvn 0 0 1\n\
        f 1/1/1 3//1 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf -7 -5 -1 -3\n";

    #[test]
    fn cube_with_slashes_and_negative_indices() {
        let p = read(CUBE).unwrap();
        assert_eq!(
            (p.vertex_count(), p.face_count(), p.edge_count()),
            (8, 6, 12)
        );
        assert_eq!(p.face(5), &[1, 3, 7, 5]);
    }

    #[test]
    fn errors_name_the_line() {
        let lines: Vec<&str> = CUBE.lines().collect();
        let with = |i: usize, new: &str| {
            let mut l = lines.clone();
            l[i] = new;
            l.join("\n")
        };
        // open: the last face dropped → its neighbours' edges are open; the earliest face.
        let open = lines[..lines.len() - 1].join("\n");
        let e = read(&open).unwrap_err();
        assert!(
            matches!(
                e,
                Error::Mesh(MeshError {
                    position: Position { line: 12, .. },
                    error: PolyhedronError::OpenEdge { .. },
                    ..
                })
            ),
            "{e}"
        );
        // a flipped face on line 13
        let e = read(&with(12, "f 5 7 8 6")).unwrap_err();
        assert!(
            matches!(
                &e,
                Error::Mesh(MeshError {
                    position: Position { line: 13, .. },
                    error: PolyhedronError::InconsistentOrientation { .. },
                    ..
                })
            ),
            "{e}"
        );
        let e = read(&with(3, "v 1 nan 0")).unwrap_err();
        assert!(
            matches!(&e, Error::Format(f) if f.kind == FormatErrorKind::NonFinite && f.position.line == 4),
            "{e}"
        );
        let e = read(&with(3, "v 1 0")).unwrap_err();
        assert!(matches!(&e, Error::Format(f) if f.kind == FormatErrorKind::Syntax));
        let e = read(&with(12, "f 5 6 9 7")).unwrap_err();
        assert!(
            matches!(&e, Error::Format(f) if f.kind == FormatErrorKind::BadIndex && f.position.line == 13)
        );
        let e = read(&with(12, "f 5 6")).unwrap_err();
        assert!(
            matches!(
                &e,
                Error::Mesh(MeshError {
                    position: Position { line: 13, .. },
                    error: PolyhedronError::DegenerateFace { .. },
                    ..
                })
            ),
            "{e}"
        );
        let e = read(&with(12, "l 5 6")).unwrap_err();
        assert!(matches!(&e, Error::Format(f) if f.kind == FormatErrorKind::Unsupported));
        let e = read("v 0 0 0\n").unwrap_err();
        assert!(matches!(&e, Error::Format(f) if f.kind == FormatErrorKind::Empty));
        let e = read(&format!("{CUBE}v 3 3 3\n")).unwrap_err();
        assert!(
            matches!(
                &e,
                Error::Mesh(MeshError {
                    position: Position { line: 18, .. },
                    error: PolyhedronError::IsolatedVertex { vertex: 8 },
                    ..
                })
            ),
            "{e}"
        );
    }
}
