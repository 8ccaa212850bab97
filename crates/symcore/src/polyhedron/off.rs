//! OFF polyhedra: the file parsed by `formats::off` (which also reads OFF as a planar shape
//! and as points), the faces built into a [`Polyhedron`].

use super::{Polyhedron, invalid};
use crate::error::{Error, FormatError, FormatErrorKind};
use crate::formats::off::{NAME, parse};

/// Reads an OFF polyhedron (errors as [`super::read_polyhedron`]).
pub(super) fn read(text: &str) -> Result<Polyhedron, Error> {
    let mesh = parse(text)?;
    if mesh.sizes.is_empty() {
        return Err(
            FormatError::new(NAME, mesh.count_line, FormatErrorKind::Empty, "no faces").into(),
        );
    }
    Polyhedron::from_flat(mesh.vertices, &mesh.sizes, &mesh.indices)
        .map_err(|e| invalid(NAME, e, &mesh.vertex_line, &mesh.face_line))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::{MeshError, Position};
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
            Error::Format(f) => (f.kind, f.position.line),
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
            Error::Mesh(MeshError {
                position: Position { line: 8, .. },
                error: PolyhedronError::InconsistentOrientation { .. },
                ..
            }) => {}
            e => panic!("{e}"),
        }
    }
}
