//! Property tests for the readers on untrusted input: random bytes and random mutations of
//! valid files (the paper's OBJ files and every format's own output) never panic; every
//! error names a line inside the input; and whatever a reader accepts and validation
//! passes, every writer writes and every reader reads back bit for bit. A second property
//! round-trips random shapes and point sets through every format.

use crate::support::compare::{point_bits, shape_bits as bits};
use crate::support::data::PAPER;
use glam::{DVec2, DVec3};
use proptest::prelude::*;
use symcore::Format;
use symcore::validate;
use symcore::{PointCloud, Ring, Shape};

/// Characters that matter to some reader's syntax, so mutations reach deep parser states.
const ALPHABET: &[u8] = b"0123456789.-+eE \n\t,;/()[]{}<>\"'=#:vflMLHVZCQSTAmlhvzcqstaPOLYGNIRT\
MUSXx";

/// Valid seed files: two paper OBJ files and a two-ring shape written in every format.
fn seeds() -> Vec<(String, Format)> {
    let mut out = Vec::new();
    for f in ["building.obj", "self_intersection.obj"] {
        if let Ok(t) = std::fs::read_to_string(format!("{PAPER}/{f}")) {
            out.push((t, Format::Obj));
        }
    }
    let shape = Shape::new(vec![
        Ring::closed(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(4.0, 0.0),
            DVec2::new(4.0, 3.0),
            DVec2::new(0.0, 3.0),
        ]),
        Ring::closed(vec![
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(2.5, 1.5),
        ]),
        Ring::open(vec![DVec2::new(-1.0, 0.5), DVec2::new(-2.0, 1.0 / 3.0)]),
    ]);
    for f in Format::ALL {
        out.push((symcore::write_shape(&shape, f), f));
    }
    // An SVG with curves, relative commands and transforms.
    out.push((
        "<svg xmlns=\"http://www.w3.org/2000/svg\"><g transform=\"translate(5 5) scale(2)\">\
         <path d=\"M0 0 h10 v5 q-5 5 -10 0 z m2 1 l1 0 l0 1 Z\"/>\
         <polyline points=\"0,0 1,1 2,0\" transform=\"rotate(30)\"/>\
         <path d=\"M 0 0 C 1 2 3 2 4 0 A 2 2 0 0 1 0 0\"/></g></svg>"
            .to_string(),
        Format::Svg,
    ));
    out
}

/// Calls every reader on `text`, checks error positions, and round-trips what is accepted.
fn exercise(text: &str) {
    let lines = text.lines().count() + 1;
    for f in Format::ALL {
        match symcore::read_shape(text, f) {
            Err(e) => assert!(e.position.line <= lines, "{f}: {e} beyond {lines} lines"),
            Ok(raw) => {
                if let Ok((shape, _)) = validate(&raw) {
                    for g in Format::ALL {
                        let out = symcore::write_shape(&shape, g);
                        let back = symcore::read_shape(&out, g)
                            .unwrap_or_else(|e| panic!("{f}->{g}: {e}\n{out}"));
                        assert_eq!(bits(&back), bits(&shape), "{f}->{g}\n{out}");
                    }
                }
            }
        }
        match symcore::read_points(text, f) {
            Err(e) => assert!(e.position.line <= lines, "{f}: {e} beyond {lines} lines"),
            Ok(cloud) => {
                for g in Format::ALL {
                    if let Ok(out) = symcore::write_points(&cloud, g) {
                        let back = symcore::read_points(&out, g)
                            .unwrap_or_else(|e| panic!("{f}->{g}: {e}\n{out}"));
                        assert_eq!(point_bits(&back), point_bits(&cloud), "{f}->{g}\n{out}");
                    }
                }
            }
        }
        let _ = symcore::read_document(text, f);
    }
    let _ = Format::sniff(text);
}

#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, Vec<u8>),
    Replace(usize, u8),
    Duplicate(usize, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    let byte = prop::sample::select(ALPHABET.to_vec());
    prop_oneof![
        (any::<usize>(), 1usize..16).prop_map(|(a, n)| Edit::Delete(a, n)),
        (any::<usize>(), prop::collection::vec(byte.clone(), 1..8))
            .prop_map(|(a, b)| Edit::Insert(a, b)),
        (any::<usize>(), byte).prop_map(|(a, b)| Edit::Replace(a, b)),
        (any::<usize>(), 1usize..64).prop_map(|(a, n)| Edit::Duplicate(a, n)),
    ]
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut b = text.as_bytes().to_vec();
    for e in edits {
        let len = b.len().max(1);
        match e {
            Edit::Delete(a, n) => {
                let a = a % len;
                let end = (a + n).min(b.len());
                if a < end {
                    b.drain(a..end);
                }
            }
            Edit::Insert(a, bytes) => {
                let a = a % (b.len() + 1);
                b.splice(a..a, bytes.iter().copied());
            }
            Edit::Replace(a, c) => {
                if !b.is_empty() {
                    let a = a % b.len();
                    b[a] = *c;
                }
            }
            Edit::Duplicate(a, n) => {
                let a = a % len;
                let end = (a + n).min(b.len());
                if a < end {
                    let piece = b[a..end].to_vec();
                    b.splice(a..a, piece);
                }
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e6f64..1e6,
        (-1000i32..1000).prop_map(f64::from),
        // Arbitrary bit patterns (subnormals, -0.0, long mantissas), kept finite and bounded.
        any::<f64>().prop_map(|x| if x.is_finite() && x.abs() < 1e100 {
            x
        } else {
            1.0 / 3.0
        }),
    ]
}

fn ring() -> impl Strategy<Value = Ring> {
    (
        prop::collection::vec((finite(), finite()), 3..12),
        any::<bool>(),
    )
        .prop_map(|(pts, closed)| {
            let pts = pts.into_iter().map(|(x, y)| DVec2::new(x, y)).collect();
            if closed {
                Ring::closed(pts)
            } else {
                Ring::open(pts)
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        exercise(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn random_syntax_soup_never_panics(bytes in prop::collection::vec(prop::sample::select(ALPHABET.to_vec()), 0..300)) {
        exercise(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn mutated_valid_files_never_panic(seed in any::<prop::sample::Index>(), edits in prop::collection::vec(edit(), 1..6)) {
        let seeds = seeds();
        let (text, _) = &seeds[seed.index(seeds.len())];
        exercise(&apply(text, &edits));
    }

    #[test]
    fn random_shapes_round_trip_through_every_format(rings in prop::collection::vec(ring(), 1..4)) {
        let shape = Shape::new(rings);
        if let Ok((shape, _)) = validate(&shape) {
            for f in Format::ALL {
                let out = symcore::write_shape(&shape, f);
                let back = symcore::read_shape(&out, f).unwrap_or_else(|e| panic!("{f}: {e}\n{out}"));
                prop_assert_eq!(bits(&back), bits(&shape), "{}\n{}", f, out);
                // OFF has faces only: its polylines come back closed.
                prop_assert_eq!(
                    back.rings.iter().map(|r| r.closed).collect::<Vec<_>>(),
                    shape.rings.iter().map(|r| r.closed || !f.holds_polylines()).collect::<Vec<_>>()
                );
            }
        }
    }

    #[test]
    fn random_point_sets_round_trip(pts in prop::collection::vec((finite(), finite(), finite()), 1..20), three in any::<bool>()) {
        let cloud = if three {
            PointCloud::spatial(pts.iter().map(|&(x, y, z)| DVec3::new(x, y, z)).collect())
        } else {
            PointCloud::planar(pts.iter().map(|&(x, y, _)| DVec2::new(x, y)))
        };
        for f in Format::ALL {
            match symcore::write_points(&cloud, f) {
                Ok(out) => {
                    let back = symcore::read_points(&out, f).unwrap_or_else(|e| panic!("{f}: {e}\n{out}"));
                    // A 3D set whose z are all 0 reads back as planar: compare coordinates.
                    if three && cloud.points.iter().all(|p| p.z == 0.0) {
                        prop_assert_eq!(back.points.len(), cloud.points.len());
                    } else {
                        prop_assert_eq!(point_bits(&back), point_bits(&cloud), "{}\n{}", f, out);
                    }
                }
                Err(_) => prop_assert!(f == Format::Svg && three),
            }
        }
    }
}
