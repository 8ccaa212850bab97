//! `sym symmetrize` end to end on the bundled butterfly: the written shape, the JSON report
//! (envelope, axis convention, per-angle rows, the exact detector's certificate), the
//! before/after picture, and exit codes for bad options and input.

use crate::support::cli::{scratch_file, scratch_path, sym};
use crate::support::data::{ASSETS, read_shape_file};
use symcli::CliError;

fn tmp(name: &str) -> String {
    scratch_path("symmetrize_cli", name)
}

#[test]
fn butterfly_report_shape_and_picture_agree() {
    let input = format!("{ASSETS}/butterfly.obj");
    let shape_out = tmp("butterfly_sym.obj");
    let png = tmp("butterfly.png");
    let text = sym(&[
        "symmetrize",
        &input,
        "-o",
        &shape_out,
        "--report",
        "-",
        "--png",
        &png,
    ])
    .unwrap_or_else(|e| panic!("{e}"));
    let v: serde_json::Value =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: {text}"));
    assert_eq!(v["schema_version"], 1);
    assert_eq!(v["command"], "symmetrize");
    assert_eq!(v["status"], "optimal");
    // The asset's mirror is planted at 12° (assets/README.md); θ counts from the Y axis.
    let theta = v["axis"]["angle_deg"].as_f64().unwrap();
    assert!((theta - 12.0).abs() < 0.5, "axis at {theta}°");
    let d = &v["axis"]["direction"];
    let t = theta.to_radians();
    assert!((d[0].as_f64().unwrap() + t.sin()).abs() < 1e-9, "{d}");
    assert!((d[1].as_f64().unwrap() - t.cos()).abs() < 1e-9, "{d}");
    // 32 edges, all paired: the whole output is mirror symmetric, and the exact detector says so.
    assert_eq!(v["pairs"].as_array().unwrap().len(), 16);
    assert!(v["unpaired"].as_array().unwrap().is_empty());
    assert_eq!(
        v["mirror_certificate"]["holds"], true,
        "{}",
        v["mirror_certificate"]
    );
    assert_eq!(v["per_angle"].as_array().unwrap().len(), 18);
    assert!(v["gap"].as_f64().unwrap() <= 1e-6);

    // The written shape is what the report describes: symmetric about the reported axis.
    let out = read_shape_file(&shape_out);
    let p = glam::DVec2::new(
        v["axis"]["point"][0].as_f64().unwrap(),
        v["axis"]["point"][1].as_f64().unwrap(),
    );
    let dir = glam::DVec2::new(-t.sin(), t.cos());
    let cert = symcore::certify_mirror(&out, p, dir, 1e-6).unwrap();
    assert!(cert.holds, "max residual {}", cert.max_residual);

    let picture = image::open(&png).unwrap();
    assert!(
        picture.width() > picture.height(),
        "side by side is wider than tall"
    );

    // The human summary names the same axis and the certificate.
    let summary = sym(&["symmetrize", &input]).unwrap();
    assert!(summary.contains("status: optimal"), "{summary}");
    assert!(
        summary.contains("exact detector: the whole output is mirror symmetric"),
        "{summary}"
    );
    assert!(
        summary.contains("sweep: 18 angles, ") && summary.contains(" pruned (cannot beat"),
        "{summary}"
    );
}

#[test]
fn deterministic_across_runs_and_threads() {
    let input = format!("{ASSETS}/butterfly.obj");
    let strip = |s: String| -> serde_json::Value {
        let mut v: serde_json::Value = serde_json::from_str(&s).unwrap();
        // Wall times differ; everything else must not.
        v.as_object_mut().unwrap().remove("time_ms");
        for row in v["per_angle"].as_array_mut().unwrap() {
            row.as_object_mut().unwrap().remove("time_ms");
        }
        v["parameters"].as_object_mut().unwrap().remove("threads");
        v
    };
    let one = strip(sym(&["symmetrize", &input, "--report", "-", "--threads", "1"]).unwrap());
    let two = strip(sym(&["symmetrize", &input, "--report", "-", "--threads", "2"]).unwrap());
    assert_eq!(one, two);
}

#[test]
fn bad_options_and_input_are_typed_errors() {
    let input = format!("{ASSETS}/butterfly.obj");
    for args in [
        vec!["symmetrize", input.as_str(), "--lambda", "-1"],
        vec!["symmetrize", input.as_str(), "--lambda", "NaN"],
        vec!["symmetrize", input.as_str(), "--step", "0"],
        vec!["symmetrize", input.as_str(), "--axis", "north"],
        vec!["symmetrize", input.as_str(), "-o", "-", "--report", "-"],
    ] {
        match sym(&args) {
            Err(CliError::Usage(msg)) => assert!(!msg.is_empty()),
            other => panic!("{args:?}: expected a usage error, got {other:?}"),
        }
    }
    let bad = scratch_file(
        "symmetrize_cli",
        "bad.obj",
        "v 0 0 0\nv nan 1 0\nv 1 1 0\nf 1 2 3\n",
    );
    assert!(matches!(
        sym(&["symmetrize", &bad]),
        Err(CliError::Input(_) | CliError::Geometry(_))
    ));
}

#[test]
fn all_angles_flag_proves_every_angle_with_the_same_answer() {
    let input = format!("{ASSETS}/butterfly.obj");
    let report = |extra: &[&str]| -> serde_json::Value {
        let mut args = vec!["symmetrize", input.as_str(), "--report", "-"];
        args.extend_from_slice(extra);
        let text = sym(&args).unwrap_or_else(|e| panic!("{e}"));
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}: {text}"))
    };
    let statuses = |v: &serde_json::Value| -> Vec<String> {
        v["per_angle"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a["status"].as_str().unwrap().to_string())
            .collect()
    };
    // The default mode, and --paper, which prunes the same way unless --all-angles asks
    // for its per-angle table.
    for base in [&[][..], &["--paper"][..]] {
        let pruned = report(base);
        let all = report(&[base, &["--all-angles"][..]].concat());
        assert_eq!(pruned["parameters"]["all_angles"], false, "{base:?}");
        assert_eq!(all["parameters"]["all_angles"], true, "{base:?}");
        assert!(statuses(&pruned).iter().any(|s| s == "pruned"), "{base:?}");
        assert!(statuses(&all).iter().all(|s| s == "optimal"), "{base:?}");
        for k in ["status", "axis", "pairs", "objective", "deformation"] {
            assert_eq!(pruned[k], all[k], "{base:?} {k}");
        }
        assert!(pruned["nodes"].as_u64().unwrap() < all["nodes"].as_u64().unwrap());
    }
}
