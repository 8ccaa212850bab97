//! Acceptance against the reference optima (`../shared/anchors/miqp/reference.jsonl`, Gurobi 13
//! and SCIP 10 on the paper's formulation): in paper mode, at every (shape, angle) a reference
//! solver proved optimal our Eq. 8 optimum equals its `obj_polished` within 1e-6 relative;
//! where the reference only has an incumbent and a bound, ours is proven optimal and at or
//! below the incumbent.

use std::collections::BTreeMap;
use symcore::symmetrize::{AxisMode, Settings, SolveStatus, symmetrize};

const SHARED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/");

fn load(shape: &str) -> symcore::Shape {
    let path = if shape == "gear192" {
        format!("{SHARED}anchors/miqp/gear192.obj")
    } else {
        format!("{SHARED}data/paper/{shape}.obj")
    };
    symcore::formats::obj::read(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Per (shape, angle): (proven optimum if any solver proved one, best incumbent otherwise,
/// candidates).
type Reference = BTreeMap<(String, i64), (Option<f64>, f64, usize)>;

fn reference() -> Reference {
    let text = std::fs::read_to_string(format!("{SHARED}anchors/miqp/reference.jsonl")).unwrap();
    let mut out: Reference = BTreeMap::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let r: serde_json::Value = serde_json::from_str(line).unwrap();
        let key = (
            r["shape"].as_str().unwrap().to_string(),
            r["theta_deg"].as_i64().unwrap(),
        );
        let n_pairs = r["n_pairs"].as_u64().unwrap() as usize;
        let e = out.entry(key).or_insert((None, f64::INFINITY, n_pairs));
        let value = r["obj_polished"].as_f64().or(r["obj"].as_f64());
        match (r["status"].as_str().unwrap(), value) {
            ("optimal", Some(v)) => e.0 = Some(v),
            ("timelimit", Some(v)) => e.1 = e.1.min(v),
            _ => {}
        }
    }
    out
}

/// The shapes every CI run checks (debug build, a few seconds): every angle is proven optimal
/// by us; where a reference solver proved an optimum it must match.
#[test]
fn paper_mode_matches_reference_optima() {
    check(
        &[
            "self_intersection",
            "bird",
            "butterfly",
            "church",
            "tower",
            "leaves",
        ],
        70,
    );
}

/// The larger shapes proven within the default node limit in seconds (the reference solvers
/// proved few of their angles: Gurobi 3 of tree's, SCIP 2 of building_2_windows').
#[test]
fn paper_mode_matches_reference_optima_larger_shapes() {
    check(&["tree", "building_2_windows", "design1"], 5);
}

// sofa, Great_bell and building are proven too but take tens of seconds to minutes (sofa: 2.2M
// nodes), and gear192 at 0° is not proven (docs/symmetrize.md); they are compared, with
// per-angle tables, by `cargo run --release --example symmetrize_vs_reference -- SHAPE...`.

fn check(names: &[&str], min_proven: usize) {
    let reference = reference();
    let shapes: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    let (mut proven, mut beaten) = (0, 0);
    for name in shapes {
        let shape = load(&name);
        let angles: Vec<i64> = reference
            .keys()
            .filter(|k| k.0 == name)
            .map(|k| k.1)
            .collect();
        let per_angle = if angles.len() == 18 {
            let out = symmetrize(&shape, &Settings::paper()).unwrap();
            out.report.per_angle
        } else {
            // The gear: only the angles the reference has.
            angles
                .iter()
                .flat_map(|&a| {
                    let s = Settings {
                        axis: AxisMode::Angle {
                            angle_deg: a as f64,
                        },
                        ..Settings::paper()
                    };
                    symmetrize(&shape, &s).unwrap().report.per_angle
                })
                .collect()
        };
        assert_eq!(per_angle.len(), angles.len(), "{name}");
        for r in per_angle {
            let key = (name.clone(), r.angle_deg.round() as i64);
            let (opt, inc, n_pairs) = reference[&key];
            assert_eq!(r.candidates, n_pairs, "{key:?} candidates");
            assert_eq!(r.status, SolveStatus::Optimal, "{key:?} not proven");
            match opt {
                Some(v) => {
                    let rel = (r.objective - v).abs() / v.abs();
                    assert!(
                        rel <= 1e-6,
                        "{key:?}: ours {} ref {v} (rel {rel:.2e})",
                        r.objective
                    );
                    proven += 1;
                }
                None => {
                    assert!(
                        r.objective <= inc * (1.0 + 1e-6),
                        "{key:?}: ours {} above the reference incumbent {inc}",
                        r.objective
                    );
                    beaten += 1;
                }
            }
        }
    }
    // Every angle of every listed shape is checked, most against a proven reference optimum.
    assert_eq!(proven + beaten, 18 * names.len());
    assert!(proven >= min_proven, "{proven} proven");
}
