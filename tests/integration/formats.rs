//! The paper's 12 OBJ files: ring and vertex counts, exact round trips through every
//! format, and `sym info --json` on the self-intersecting one.

use crate::support::cli::sym_json;
use crate::support::compare::shape_bits as bits;
use crate::support::data::{PAPER, read_shape_file};
use crate::support::oracles::proper_crossings;
use symcore::Format;
use symcore::validate;

/// (file, rings, vertices), counted from the files' `f` lines and `v` lines.
const FILES: [(&str, usize, usize); 12] = [
    ("Great_bell.obj", 11, 69),
    ("bird.obj", 1, 24),
    ("building.obj", 5, 71),
    ("building_2_windows.obj", 3, 49),
    ("butterfly.obj", 1, 24),
    ("church.obj", 1, 37),
    ("design1.obj", 1, 58),
    ("leaves.obj", 1, 44),
    ("self_intersection.obj", 1, 14),
    ("sofa.obj", 1, 47),
    ("tower.obj", 1, 38),
    ("tree.obj", 1, 51),
];

#[test]
fn counts_and_round_trips() {
    for (file, rings, vertices) in FILES {
        let raw = read_shape_file(&format!("{PAPER}/{file}"));
        let (shape, warnings) = validate(&raw).unwrap();
        assert_eq!(
            (shape.rings.len(), shape.vertex_count()),
            (rings, vertices),
            "{file}"
        );
        assert!(warnings.is_empty(), "{file}: {warnings:?}");
        assert!(shape.rings.iter().all(|r| r.closed));
        for f in Format::ALL {
            let out = symcore::write_shape(&shape, f);
            let back = symcore::read_shape(&out, f).unwrap_or_else(|e| panic!("{file} {f}: {e}"));
            assert_eq!(bits(&back), bits(&shape), "{file} via {f}");
            assert!(back.rings.iter().all(|r| r.closed), "{file} via {f}");
            // And the vertices as a point set.
            let cloud = symcore::PointCloud::from_shape(&shape);
            let out = symcore::write_points(&cloud, f).unwrap();
            assert_eq!(
                symcore::read_points(&out, f).unwrap(),
                cloud,
                "{file} points via {f}"
            );
        }
    }
}

#[test]
fn info_json_reports_the_three_crossings() {
    let path = format!("{PAPER}/self_intersection.obj");
    let v = sym_json(&["info", &path, "--json"]);
    assert_eq!(v["schema_version"], 1);
    assert_eq!(v["tool"], "sym");
    assert_eq!(v["command"], "info");
    assert_eq!(v["input"]["vertices"], 14);
    let pairs: Vec<[u64; 2]> = v["self_intersections"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_u64().unwrap(), p[1].as_u64().unwrap()])
        .collect();
    assert_eq!(pairs.len(), 3, "{pairs:?}");
    // Oracle: brute force over all pairs of non-adjacent edges, proper crossings only.
    assert_eq!(pairs, proper_crossings(&read_shape_file(&path)));
}
