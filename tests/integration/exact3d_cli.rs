//! `sym detect --exact` on 3D input without an axis: an OBJ polyhedron (Algorithm 3b) and a
//! 3D point set; mesh errors are geometry errors (exit 4) naming the line.

use crate::support::cli::{scratch_file, sym};
use serde_json::Value;
use symmetry::fixtures3d::{antiprism, hull, named_solids};

fn json(args: &[&str]) -> Value {
    let mut argv = vec!["-q", "detect"];
    argv.extend_from_slice(args);
    argv.push("--json");
    serde_json::from_str(&sym(&argv).unwrap()).unwrap()
}

#[test]
fn polyhedra_and_point_sets_from_files() {
    let cube = hull(&named_solids()[1].2);
    let file = scratch_file("sym-exact3d", "cube.obj", &cube.obj_6_digits());
    let v = json(&[&file, "--exact"]);
    assert_eq!(
        (v["mode"].as_str(), v["algorithm"].as_str()),
        (Some("exact"), Some("polyhedron"))
    );
    assert_eq!(
        (v["group"]["name"].as_str(), v["group"]["order"].as_u64()),
        (Some("Oh"), Some(48))
    );
    assert_eq!(v["axes"].as_array().unwrap().len(), 13);
    assert_eq!(v["axes"][0]["fold"].as_u64(), Some(4));
    assert_eq!(v["mirror_planes"].as_array().unwrap().len(), 9);
    assert_eq!(v["inversion"], true);
    assert_eq!(v["rotoreflections"].as_array().unwrap().len(), 7); // 3 × S4, 4 × S6
    assert_eq!(v["input"]["vertices"].as_u64(), Some(8));
    let text = sym(&["-q", "detect", &file]).unwrap();
    assert!(text.contains("group: Oh (order 48)"), "{text}");
    // The same vertices as a 3D point set (JSON), and an antiprism's.
    let pts = |s: &symmetry::fixtures3d::Solid| {
        let p: Vec<String> = s
            .vertices
            .iter()
            .map(|v| format!("[{},{},{}]", v.x, v.y, v.z + 3.0))
            .collect();
        format!("{{\"dim\":3,\"points\":[{}]}}", p.join(","))
    };
    let f = scratch_file("sym-exact3d", "cube.json", &pts(&cube));
    let v = json(&[&f, "--exact"]);
    assert_eq!(
        (v["algorithm"].as_str(), v["group"]["name"].as_str()),
        (Some("points3d"), Some("Oh"))
    );
    let f = scratch_file("sym-exact3d", "anti.json", &pts(&antiprism(5, 0.4)));
    assert_eq!(json(&[&f])["group"]["name"], "D5d");
    // An open mesh: exit 4, with the line of the face.
    let mut open = cube.clone();
    open.faces.pop();
    let f = scratch_file("sym-exact3d", "open.obj", &open.obj_6_digits());
    let err = sym(&["-q", "detect", &f, "--exact"]).unwrap_err();
    assert_eq!(err.exit_code(), 4);
    assert!(err.to_string().contains("open edge"), "{err}");
    assert!(err.to_string().contains("line "), "{err}");
}
