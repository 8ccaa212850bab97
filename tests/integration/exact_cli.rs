//! `sym detect --exact` end to end: polygons, point sets (JSON, OBJ), 3D axial, the JSON
//! report, the PNG, and the errors.

use crate::support::cli::{scratch_file, scratch_path, sym};
use crate::support::data::{PAPER, POINTSETS, point_set};
use serde_json::Value;
use std::f64::consts::TAU;
use symcli::CliError;

fn run(args: &[&str]) -> Result<String, CliError> {
    let mut argv = vec!["-q", "detect"];
    argv.extend_from_slice(args);
    sym(&argv)
}

fn json(args: &[&str]) -> Value {
    let mut a = args.to_vec();
    a.push("--json");
    serde_json::from_str(&run(&a).unwrap()).unwrap()
}

/// A file in the temp directory, unique per test.
fn temp(name: &str, text: &str) -> String {
    scratch_file("exact_cli", name, text)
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
    let png = scratch_path("exact_cli", "penta.png");
    run(&[&file, "--exact", "--png", &png]).unwrap();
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
    // ngon5_2d: 1 % noise; its README tolerance is 0.1 (absolute), the radius ≈ 1.
    let f = format!("{POINTSETS}/ngon5_2d.json");
    let v = json(&[&f, "--exact", "--eps", "0.1"]);
    assert_eq!(
        (v["group"]["name"].as_str(), v["algorithm"].as_str()),
        (Some("D5"), Some("points2d"))
    );
    assert_eq!(json(&[&f, "--exact"])["group"]["name"], "C1");
    let v = json(&[&format!("{PAPER}/building.obj"), "--exact"]);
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
    // without an axis, every axis is found (tests/exact3d_cli.rs): the half-turns that
    // swap the two twisted triangles make it D3
    assert_eq!(json(&[&t, "--exact"])["group"]["name"], "D3");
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

/// The centroid and the principal axis of inertia whose moment differs from the other two
/// (the symmetry axis of an axially symmetric set), from the points alone.
fn principal_axis(points: &[glam::DVec3]) -> (glam::DVec3, glam::DVec3) {
    use glam::{DMat3, DVec3};
    let c = points.iter().copied().sum::<DVec3>() / points.len() as f64;
    let mut m = DMat3::ZERO;
    for &p in points {
        let d = p - c;
        m += DMat3::from_cols(d * d.x, d * d.y, d * d.z);
    }
    // Eigenvalues of the symmetric covariance (trigonometric closed form).
    let a = m.to_cols_array_2d();
    let p1 = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
    let q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    let p2 = (a[0][0] - q).powi(2) + (a[1][1] - q).powi(2) + (a[2][2] - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let b = (m - DMat3::from_diagonal(DVec3::splat(q))) * (1.0 / p);
    let phi = (b.determinant() / 2.0).clamp(-1.0, 1.0).acos() / 3.0;
    let l1 = q + 2.0 * p * phi.cos();
    let l3 = q + 2.0 * p * (phi + TAU / 3.0).cos();
    let l2 = 3.0 * q - l1 - l3;
    let unique = if l1 - l2 > l2 - l3 { l1 } else { l3 };
    // Its eigenvector: orthogonal to the rows of M − λI.
    let r = m - DMat3::from_diagonal(DVec3::splat(unique));
    let (r0, r1, r2) = (r.row(0), r.row(1), r.row(2));
    let axis = [r0.cross(r1), r0.cross(r2), r1.cross(r2)]
        .into_iter()
        .max_by(|u, v| u.length_squared().total_cmp(&v.length_squared()))
        .unwrap()
        .normalize();
    (c, axis)
}

/// The shared 3D sets with an axis of symmetry (`prism60`: three coaxial 60-gons; `penta`:
/// a planar pentagon, axis = its normal), the axis derived from the inertia tensor: the
/// exact axial detector finds the rotations about it and the mirror planes containing it
/// (C60v, C5v) at the set's own tolerance, and nothing about a tilted axis.
#[test]
fn shared_3d_point_sets_about_their_principal_axis() {
    for (name, expect, k) in [("prism60", "C60v", 60), ("penta", "C5v", 5)] {
        let set = point_set(name);
        let (file, points) = (&set.path, &set.cloud.points);
        let (c, d) = principal_axis(points);
        // The set's absolute tolerance, relative to the largest distance from the centroid.
        let radius = points.iter().map(|p| p.distance(c)).fold(0.0, f64::max);
        let eps = (set.eps / radius).to_string();
        let axis =
            |d: glam::DVec3| format!("--axis={},{},{},{},{},{}", c.x, c.y, c.z, d.x, d.y, d.z);
        let v = json(&[file, &axis(d), "--eps", &eps]);
        assert_eq!(v["algorithm"], "axial3d", "{name}");
        assert_eq!(v["group"]["name"], expect, "{name}");
        assert_eq!(v["rotation_order"], k, "{name}");
        assert_eq!(v["mirror_count"], k, "{name}");
        assert_eq!(v["group"]["order"], 2 * k, "{name}");
        assert!(v["residual_bound"].as_f64().unwrap() <= v["tolerance"]["abs"].as_f64().unwrap());
        // Tilted by 10°: no rotation or mirror plane contains that axis.
        let tilted = (d + d.any_orthonormal_vector() * 10f64.to_radians().tan()).normalize();
        let v = json(&[file, &axis(tilted), "--eps", &eps]);
        assert_eq!(v["group"]["name"], "C1", "{name} about a tilted axis");
    }
}
