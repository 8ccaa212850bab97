//! `sym detect --exact` end to end: polygons, point sets (JSON, OBJ), 3D axial, the JSON
//! report, the PNG, and the errors.

use clap::Parser;
use serde_json::Value;
use std::f64::consts::TAU;
use symcli::{Cli, CliError};

fn run(args: &[&str]) -> Result<String, CliError> {
    let mut argv = vec!["sym", "-q", "detect"];
    argv.extend_from_slice(args);
    let cli = Cli::try_parse_from(argv).map_err(|e| CliError::Usage(e.to_string()))?;
    let mut out = Vec::new();
    symcli::run(cli, &mut out)?;
    Ok(String::from_utf8(out).unwrap())
}

fn json(args: &[&str]) -> Value {
    let mut a = args.to_vec();
    a.push("--json");
    serde_json::from_str(&run(&a).unwrap()).unwrap()
}

/// A file in the temp directory, unique per test.
fn temp(name: &str, text: &str) -> String {
    let path = std::env::temp_dir().join(format!("sym-exact-{}-{name}", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

fn obj_polygon(pts: &[(f64, f64)]) -> String {
    let mut s: String = pts
        .iter()
        .map(|(x, y)| format!("v {x:.6} {y:.6} 0\n"))
        .collect();
    let idx: Vec<String> = (1..=pts.len()).map(|i| i.to_string()).collect();
    s.push_str(&format!("f {}\n", idx.join(" ")));
    s
}

#[test]
fn pentagon_json_report_and_png() {
    let pts: Vec<(f64, f64)> = (0..5)
        .map(|i| {
            let a = TAU * i as f64 / 5.0 + 0.3;
            (3.0 + 2.0 * a.cos(), 1.0 + 2.0 * a.sin())
        })
        .collect();
    let file = temp("penta.obj", &obj_polygon(&pts));
    let v = json(&[&file, "--exact"]);
    assert_eq!(v["command"], "detect");
    assert_eq!(v["mode"], "exact");
    assert_eq!(v["group"]["name"], "D5");
    assert_eq!(v["group"]["order"], 10);
    assert!((v["center"][0].as_f64().unwrap() - 3.0).abs() < 1e-5);
    let ops = v["operations"].as_array().unwrap();
    assert_eq!(ops.len(), 9);
    for op in ops {
        assert!(op["type"] == "rotation" || op["type"] == "reflection");
        assert!(op["max_residual"].as_f64().unwrap() <= v["tolerance"]["abs"].as_f64().unwrap());
        let mut perm: Vec<u64> = op["permutation"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect();
        perm.sort_unstable();
        assert_eq!(perm, vec![0, 1, 2, 3, 4]);
        assert_eq!(op["point"].as_array().unwrap().len(), 2);
    }
    // human output
    let text = run(&[&file]).unwrap();
    assert!(text.contains("group: D5 (order 10)"), "{text}");
    assert!(text.contains("reflection"), "{text}");
    // the picture
    let png = std::env::temp_dir().join(format!("sym-exact-{}-penta.png", std::process::id()));
    run(&[&file, "--exact", "--png", png.to_str().unwrap()]).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    // a 1 % bend breaks it; a 5 % tolerance accepts it again
    let mut bent = pts.clone();
    bent[2].0 += 0.02;
    let file = temp("bent.obj", &obj_polygon(&bent));
    assert_eq!(json(&[&file, "--exact"])["group"]["name"], "C1");
    assert_eq!(
        json(&[&file, "--exact", "--eps", "0.05"])["group"]["name"],
        "D5"
    );
}

#[test]
fn shared_point_sets_and_paper_shapes() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data/");
    // ngon5_2d: 1 % noise; its README tolerance is 0.1 (absolute), the radius ≈ 1.
    let f = format!("{dir}pointsets/ngon5_2d.json");
    let v = json(&[&f, "--exact", "--eps", "0.1"]);
    assert_eq!(
        (v["group"]["name"].as_str(), v["algorithm"].as_str()),
        (Some("D5"), Some("points2d"))
    );
    assert_eq!(json(&[&f, "--exact"])["group"]["name"], "C1");
    let v = json(&[&format!("{dir}paper/building.obj"), "--exact"]);
    assert_eq!(v["group"]["name"], "C1");
    assert_eq!(v["algorithm"], "multi_ring");
    assert_eq!(v["input"]["rings"], 5);
}

#[test]
fn axial_3d_and_points_flag() {
    // A C3v arrangement about the axis through (1, 2, *) along z: two triangles, one
    // flipped; plus a twisted copy that removes the mirrors.
    let mut mirror = Vec::new();
    let mut twisted = Vec::new();
    for i in 0..3 {
        let a = TAU * i as f64 / 3.0;
        for (dz, da) in [(0.5, 0.0), (1.5, std::f64::consts::PI / 3.0)] {
            mirror.push(format!(
                "[{},{},{dz}]",
                1.0 + (a + da).cos(),
                2.0 + (a + da).sin()
            ));
        }
        for (dz, da) in [(0.5, 0.0), (1.5, 0.3)] {
            twisted.push(format!(
                "[{},{},{dz}]",
                1.0 + (a + da).cos(),
                2.0 + (a + da).sin()
            ));
        }
    }
    let m = temp(
        "c3v.json",
        &format!("{{\"dim\":3,\"points\":[{}]}}", mirror.join(",")),
    );
    let t = temp(
        "c3.json",
        &format!("{{\"dim\":3,\"points\":[{}]}}", twisted.join(",")),
    );
    let v = json(&[&m, "--exact", "--axis", "1,2,0,0,0,1"]);
    assert_eq!(v["group"]["name"], "C3v");
    assert_eq!(
        (v["rotation_order"].as_u64(), v["mirror_count"].as_u64()),
        (Some(3), Some(3))
    );
    assert_eq!(v["axis_direction"][2].as_f64(), Some(1.0));
    let v = json(&[&t, "--exact", "--axis", "1", "2", "-3", "0", "0", "-2"]);
    assert_eq!(v["group"]["name"], "C3");
    // without an axis, 3D points are a usage error (exit 2)
    assert_eq!(run(&[&t, "--exact"]).unwrap_err().exit_code(), 2);
    assert_eq!(run(&[&t, "--axis", "1,2,3"]).unwrap_err().exit_code(), 2);
    assert_eq!(
        run(&[&t, "--axis", "0,0,0,0,0,0"]).unwrap_err().exit_code(),
        2
    );
    // --points: a square polygon file read as its four corners plus nothing else → D4
    let sq = temp(
        "sq.obj",
        &obj_polygon(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]),
    );
    let v = json(&[&sq, "--points"]);
    assert_eq!(
        (v["group"]["name"].as_str(), v["algorithm"].as_str()),
        (Some("D4"), Some("points2d"))
    );
    // bad options and inputs
    assert_eq!(run(&[&sq, "--eps", "0"]).unwrap_err().exit_code(), 2);
    assert_eq!(run(&[&sq, "--eps", "1.5"]).unwrap_err().exit_code(), 2);
    assert_eq!(run(&["/nonexistent/x.obj"]).unwrap_err().exit_code(), 5); // unreadable: I/O
    let bad = temp("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n");
    assert!(run(&[&bad]).is_err());
}
