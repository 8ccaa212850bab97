//! XYZ molecule files (`.xyz`): standard XYZ and extended XYZ, one or several frames, and
//! the plain `x y [z] [label]` lines of the text format for `.xyz` files without a count.
//!
//! **Which one.** The first non-blank line decides: a single non-negative integer (the atom
//! count) means XYZ frames; anything else means plain text lines ([`super::text`]), as
//! `assets/cube_points.xyz` has them.
//!
//! **Standard XYZ.** Each frame is a count line `N`, a comment line, then `N` atom lines
//! `El x y z` (further columns, e.g. forces, are ignored). `El` is an element symbol
//! (case-insensitive, written back in its usual case: `CL` reads as `Cl`) or an atomic
//! number (`6` reads as `C`); the labels are the symbols. Frames follow each other; blank
//! lines between frames are allowed.
//!
//! **Extended XYZ.** When the comment line has a `Properties=` entry (the
//! `name:type:count` triples of the extended XYZ convention, e.g.
//! `Properties=species:S:1:pos:R:3:forces:R:3`), the atom lines hold those columns: `pos`
//! (`R:3`) gives the coordinates, and the labels come from `species` (element symbols, as
//! above), else from the first other string column of width 1 (any labels: feature types),
//! else from the column the reader is asked for ([`super::ReadOptions::label_field`]).
//! Other entries of the comment line (`Lattice=`, `energy=`, …) are ignored: the points are
//! read as a molecule, not a periodic crystal.
//!
//! **Errors** name the line: a count that is not a number, fewer atom lines than the count
//! says, an atom line where the next frame's count line should be (more atoms than the
//! count), an unknown element symbol, an atom line with too few columns.
//!
//! **Writing.** A labelled 3D set is written as one frame of extended XYZ, which standard
//! readers read too: `Properties=species:S:1:pos:R:3` when every label is an element
//! symbol, `Properties=label:S:1:pos:R:3` otherwise. Unlabelled sets (and 2D ones) are
//! written as plain text lines.

use super::{ReadOptions, column_of, error_at, num, parse_number_at, strip_bom, text};
use crate::error::{FormatError, FormatErrorKind};
use crate::shape::{Dim, PointCloud, Shape};
use glam::DVec3;

const NAME: &str = "xyz";

/// The element symbols by atomic number (1 = H … 118 = Og).
pub const ELEMENTS: [&str; 118] = [
    "H", "He", "Li", "Be", "B", "C", "N", "O", "F", "Ne", "Na", "Mg", "Al", "Si", "P", "S", "Cl",
    "Ar", "K", "Ca", "Sc", "Ti", "V", "Cr", "Mn", "Fe", "Co", "Ni", "Cu", "Zn", "Ga", "Ge", "As",
    "Se", "Br", "Kr", "Rb", "Sr", "Y", "Zr", "Nb", "Mo", "Tc", "Ru", "Rh", "Pd", "Ag", "Cd", "In",
    "Sn", "Sb", "Te", "I", "Xe", "Cs", "Ba", "La", "Ce", "Pr", "Nd", "Pm", "Sm", "Eu", "Gd", "Tb",
    "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf", "Ta", "W", "Re", "Os", "Ir", "Pt", "Au", "Hg", "Tl",
    "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac", "Th", "Pa", "U", "Np", "Pu", "Am", "Cm", "Bk",
    "Cf", "Es", "Fm", "Md", "No", "Lr", "Rf", "Db", "Sg", "Bh", "Hs", "Mt", "Ds", "Rg", "Cn", "Nh",
    "Fl", "Mc", "Lv", "Ts", "Og",
];

/// The element a token names: a symbol in any case, or an atomic number 1–118.
pub fn element(token: &str) -> Option<&'static str> {
    if let Ok(z) = token.parse::<usize>() {
        return z.checked_sub(1).and_then(|k| ELEMENTS.get(k)).copied();
    }
    ELEMENTS
        .iter()
        .copied()
        .find(|e| e.eq_ignore_ascii_case(token))
}

/// Whether `text` holds XYZ frames (its first non-blank line is an atom count) rather than
/// plain text lines.
pub fn has_count_line(text: &str) -> bool {
    strip_bom(text)
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .is_some_and(|l| l.parse::<usize>().is_ok())
}

/// How the atom lines of one frame are laid out.
#[derive(Clone, Debug, PartialEq)]
struct Columns {
    /// Total columns per atom line (at least this many).
    width: usize,
    /// First of the three `pos` columns.
    pos: usize,
    /// The label column and whether its values are element symbols.
    label: Option<(usize, bool)>,
}

/// Standard XYZ: `El x y z`.
const STANDARD: Columns = Columns {
    width: 4,
    pos: 1,
    label: Some((0, true)),
};

/// The value of `key=` on an extended XYZ comment line (quotes removed), if any.
fn comment_value<'a>(comment: &'a str, key: &str) -> Option<&'a str> {
    let mut rest = comment;
    while let Some(at) = find_key(rest, key) {
        let after = &rest[at + key.len()..];
        let after = after.trim_start();
        if let Some(v) = after.strip_prefix('=') {
            let v = v.trim_start();
            if let Some(q) = v.strip_prefix('"') {
                return Some(q.split('"').next().unwrap_or(""));
            }
            return Some(v.split_whitespace().next().unwrap_or(""));
        }
        rest = after;
    }
    None
}

/// Byte offset of `key` in `s` as a whole word (case-insensitive, as extended XYZ keys are).
fn find_key(s: &str, key: &str) -> Option<usize> {
    let lower = s.to_ascii_lowercase();
    let key = key.to_ascii_lowercase();
    let mut from = 0;
    while let Some(k) = lower[from..].find(&key) {
        let at = from + k;
        let before_ok = at == 0 || lower.as_bytes()[at - 1].is_ascii_whitespace();
        if before_ok {
            return Some(at);
        }
        from = at + key.len();
    }
    None
}

/// The column layout a comment line declares (`Properties=`), or standard XYZ.
fn columns(comment: &str, line: usize, opts: &ReadOptions) -> Result<Columns, FormatError> {
    let Some(props) = comment_value(comment, "Properties") else {
        if let Some(f) = &opts.label_field {
            return Err(FormatError::new(
                NAME,
                line,
                FormatErrorKind::Structure,
                format!(
                    "no `Properties=` on the comment line, so no column `{f}` (label fields \
                     are extended XYZ columns)"
                ),
            ));
        }
        return Ok(STANDARD);
    };
    let bad = |msg: String| FormatError::new(NAME, line, FormatErrorKind::Structure, msg);
    let parts: Vec<&str> = props.split(':').collect();
    if !parts.len().is_multiple_of(3) {
        return Err(bad(format!(
            "`Properties={props}` is not a list of name:type:count triples"
        )));
    }
    let mut width = 0;
    let (mut pos, mut species, mut first_string, mut asked) = (None, None, None, None);
    for t in parts.chunks(3) {
        let (name, kind) = (t[0], t[1].to_ascii_uppercase());
        let count: usize = t[2]
            .parse()
            .map_err(|_| bad(format!("`{}` in `Properties=` is not a column count", t[2])))?;
        if !matches!(kind.as_str(), "S" | "R" | "I" | "L") {
            return Err(bad(format!(
                "column `{name}` has type `{}` (S, R, I or L expected)",
                t[1]
            )));
        }
        if name.eq_ignore_ascii_case("pos") {
            if kind != "R" || count != 3 {
                return Err(bad(format!("`pos` must be R:3, got {}:{count}", t[1])));
            }
            pos = Some(width);
        } else if count == 1 && opts.label_field.as_deref() == Some(name) {
            asked = Some(width);
        } else if count == 1 && kind == "S" && name.eq_ignore_ascii_case("species") {
            species = Some(width);
        } else if count == 1 && kind == "S" && first_string.is_none() {
            first_string = Some(width);
        }
        width += count;
    }
    let pos = pos.ok_or_else(|| bad("`Properties=` has no `pos:R:3` column".into()))?;
    let label = match (&opts.label_field, asked) {
        (Some(f), None) => {
            return Err(bad(format!(
                "`Properties=` has no column `{f}` of width 1 to read labels from"
            )));
        }
        (Some(f), Some(c)) => Some((c, f.eq_ignore_ascii_case("species"))),
        (None, _) => species
            .map(|c| (c, true))
            .or(first_string.map(|c| (c, false))),
    };
    Ok(Columns { width, pos, label })
}

/// Reads every frame.
///
/// # Errors
/// See the module docs; a text without a count line is read as plain text lines.
pub fn read_frames(text: &str, opts: &ReadOptions) -> Result<Vec<PointCloud>, FormatError> {
    if !has_count_line(text) {
        if opts.label_field.is_some() {
            return Err(FormatError::new(
                NAME,
                0,
                FormatErrorKind::Unsupported,
                "label fields are extended XYZ columns; this file has plain text lines",
            ));
        }
        return text::read_points(text).map(|c| vec![c]);
    }
    let lines: Vec<&str> = strip_bom(text).lines().collect();
    let mut frames = Vec::new();
    let mut k = 0;
    loop {
        while k < lines.len() && lines[k].trim().is_empty() {
            k += 1;
        }
        // A frame of 0 atoms whose comment line is missing ends past the last line.
        if k >= lines.len() {
            break;
        }
        let count_line = k + 1;
        let raw = lines[k];
        let count: usize = raw.trim().parse().map_err(|_| {
            let what = match frames.len() {
                0 => "the atom count".to_string(),
                n => format!(
                    "the atom count of frame {} (or an atom line beyond the {} atoms frame {} \
                     announced)",
                    n + 1,
                    frames.last().map_or(0, |f: &PointCloud| f.points.len()),
                    n
                ),
            };
            error_at(
                NAME,
                count_line,
                column_of(raw, raw.trim()),
                FormatErrorKind::Structure,
                format!("expected {what}, got `{}`", raw.trim()),
            )
        })?;
        let comment = lines.get(k + 1).copied().unwrap_or("");
        let cols = columns(comment, k + 2, opts)?;
        let first_atom = k + 2;
        let mut points = Vec::with_capacity(count);
        let mut labels = Vec::with_capacity(count);
        for a in 0..count {
            let idx = first_atom + a;
            let Some(&raw) = lines.get(idx).filter(|l| !l.trim().is_empty()) else {
                return Err(FormatError::new(
                    NAME,
                    (idx + 1).min(lines.len() + 1),
                    FormatErrorKind::Structure,
                    format!(
                        "the count line (line {count_line}) says {count} atoms but only {a} \
                         follow"
                    ),
                ));
            };
            let (p, label) = atom(raw, idx + 1, &cols)?;
            points.push(p);
            labels.push(label);
        }
        let cloud = PointCloud::spatial(points);
        frames.push(match cols.label {
            Some(_) => cloud.with_labels(labels.into_iter().flatten()),
            None => cloud,
        });
        k = first_atom + count;
    }
    if frames.is_empty() {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Empty,
            "no frames",
        ));
    }
    if let Some(f) = frames.iter().position(|f| f.points.is_empty()) {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Empty,
            format!("frame {} has no atoms", f + 1),
        ));
    }
    Ok(frames)
}

/// One atom line: its position and label.
fn atom(raw: &str, line: usize, cols: &Columns) -> Result<(DVec3, Option<String>), FormatError> {
    let toks: Vec<&str> = raw.split_whitespace().collect();
    if toks.len() < cols.width {
        return Err(error_at(
            NAME,
            line,
            toks.first().map_or(0, |t| column_of(raw, t)),
            FormatErrorKind::Syntax,
            format!(
                "an atom line needs {} columns ({}), got {}",
                cols.width,
                if cols == &STANDARD {
                    "`El x y z`"
                } else {
                    "as `Properties=` says"
                },
                toks.len()
            ),
        ));
    }
    let mut xyz = [0.0; 3];
    for (slot, tok) in xyz.iter_mut().zip(&toks[cols.pos..cols.pos + 3]) {
        *slot = parse_number_at(NAME, line, column_of(raw, tok), tok)?;
    }
    let label = match cols.label {
        None => None,
        Some((c, false)) => Some(toks[c].to_string()),
        Some((c, true)) => Some(
            element(toks[c])
                .ok_or_else(|| {
                    error_at(
                        NAME,
                        line,
                        column_of(raw, toks[c]),
                        FormatErrorKind::Syntax,
                        format!("`{}` is not an element symbol", toks[c]),
                    )
                })?
                .to_string(),
        ),
    };
    Ok((DVec3::from_array(xyz), label))
}

/// Reads a point set: the one frame (several frames are an error: read them with
/// [`read_frames`]).
pub fn read_points(text: &str, opts: &ReadOptions) -> Result<PointCloud, FormatError> {
    let mut frames = read_frames(text, opts)?;
    if frames.len() > 1 {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Structure,
            format!(
                "{} frames (molecules) in one file; read them one by one (symcore::read_point_frames, or `sym detect`, which reports each)",
                frames.len()
            ),
        ));
    }
    Ok(frames.remove(0))
}

/// Reads a shape: only from plain text lines (XYZ frames are atoms, a point set).
pub fn read_shape(text: &str) -> Result<Shape, FormatError> {
    if has_count_line(text) {
        return Err(FormatError::new(
            NAME,
            1,
            FormatErrorKind::Unsupported,
            "an XYZ file with a count line holds atoms: a point set, not a shape",
        ));
    }
    text::read_shape(text)
}

/// Writes a point set (module docs: extended XYZ when labelled and 3D, else text lines).
///
/// # Errors
/// A label with whitespace (or empty), which no XYZ column can hold.
pub fn write_points(cloud: &PointCloud) -> Result<String, FormatError> {
    let Some(labels) = cloud.labels.as_ref().filter(|_| cloud.dim == Dim::Three) else {
        return text::write_points(cloud);
    };
    if let Some((i, l)) = labels
        .iter()
        .enumerate()
        .find(|(_, l)| l.is_empty() || l.contains(char::is_whitespace))
    {
        return Err(FormatError::new(
            NAME,
            0,
            FormatErrorKind::Unsupported,
            format!("point {i}: the label `{l}` is empty or has whitespace; use json or geojson"),
        ));
    }
    let elements = labels.iter().all(|l| ELEMENTS.contains(&l.as_str()));
    let column = if elements { "species" } else { "label" };
    let mut out = format!("{}\nProperties={column}:S:1:pos:R:3\n", cloud.points.len());
    for (p, l) in cloud.points.iter().zip(labels) {
        out.push_str(&format!("{l} {} {} {}\n", num(p.x), num(p.y), num(p.z)));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Result<Vec<PointCloud>, FormatError> {
        read_frames(text, &ReadOptions::default())
    }

    #[test]
    fn standard_xyz_frames() {
        let water = "3\nwater\nO 0 0 0.1173\nh 0 0.7572 -0.4692\n1 0 -0.7572 -0.4692\n";
        let f = read(water).unwrap();
        assert_eq!(f.len(), 1);
        assert_eq!(
            f[0].labels,
            Some(vec!["O".to_string(), "H".into(), "H".into()])
        );
        assert_eq!(f[0].points[1], DVec3::new(0.0, 0.7572, -0.4692));
        // Two frames with a blank line between them, extra columns ignored.
        let two = format!("{water}\n2\nH2\nH 0 0 0 9 9 9\nH 0 0 0.74\n");
        let f = read(&two).unwrap();
        assert_eq!((f.len(), f[1].points.len()), (2, 2));
        assert!(read_points(&two, &ReadOptions::default()).is_err());
        // Written back: extended XYZ that reads the same.
        let back = write_points(&f[0]).unwrap();
        assert!(back.starts_with("3\nProperties=species:S:1:pos:R:3\n"));
        assert_eq!(read(&back).unwrap()[0], f[0]);
    }

    #[test]
    fn bad_frames_name_the_line() {
        let e = read("3\nc\nC 0 0 0\nO 0 0 1\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Structure, 5));
        assert!(e.message.contains("says 3 atoms but only 2"), "{e}");
        let e = read("1\nc\nC 0 0 0\nO 0 0 1\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Structure, 4));
        let e = read("2\nc\nC 0 0 0\nXx 0 0 1\n").unwrap_err();
        assert_eq!(
            (e.kind, e.position.line, e.position.column),
            (FormatErrorKind::Syntax, 4, 1)
        );
        assert!(e.message.contains("`Xx` is not an element"), "{e}");
        let e = read("2\nc\nC 0 0 0\n0 0 1\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Syntax, 4));
        let e = read("1\nc\nC 0 nan 0\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::NonFinite, 3));
        assert_eq!(element("119"), None);
        assert_eq!(element("cl"), Some("Cl"));
    }

    #[test]
    fn extended_xyz_columns() {
        let text = "2\nLattice=\"5 0 0 0 5 0 0 0 5\" Properties=species:S:1:pos:R:3:tag:S:1 e=1\n\
                    C 0 0 0 a\nO 0 0 1.13 b\n";
        let f = read(text).unwrap();
        assert_eq!(f[0].labels, Some(vec!["C".to_string(), "O".into()]));
        let opts = ReadOptions {
            label_field: Some("tag".into()),
        };
        assert_eq!(
            read_frames(text, &opts).unwrap()[0].labels,
            Some(vec!["a".to_string(), "b".into()])
        );
        // Labels from the first string column when there is no species.
        let t = "2\nProperties=kind:S:1:pos:R:3\nvertex 0 0 0\nface 1 0 0\n";
        let f = read(t).unwrap();
        assert_eq!(f[0].label(1), Some("face"));
        assert_eq!(read(&write_points(&f[0]).unwrap()).unwrap(), f);
        // Unknown species, missing pos, missing field.
        let e = read("1\nProperties=species:S:1:pos:R:3\nQq 0 0 0\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Syntax, 3));
        let e = read("1\nProperties=species:S:1\nC\n").unwrap_err();
        assert_eq!((e.kind, e.position.line), (FormatErrorKind::Structure, 2));
        let opts = ReadOptions {
            label_field: Some("nope".into()),
        };
        assert!(read_frames(text, &opts).is_err());
    }

    #[test]
    fn plain_lines_without_a_count() {
        assert!(!has_count_line("0 0 0\n1 0 0\n"));
        let f = read("# cube\n0 0 0\n1 0 0\n").unwrap();
        assert_eq!(
            (f.len(), f[0].points.len(), f[0].labels.is_none()),
            (1, 2, true)
        );
        let c = PointCloud::spatial(vec![DVec3::ZERO, DVec3::X]);
        assert_eq!(write_points(&c).unwrap(), "0.0 0.0 0.0\n1.0 0.0 0.0\n");
    }
}
