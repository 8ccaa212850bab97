//! Acceptance against the reference optima (`../shared/anchors/miqp/reference.jsonl`, Gurobi 13
//! and SCIP 10 on the paper's formulation): in paper mode, at every (shape, angle) a reference
//! solver proved optimal our Eq. 8 optimum equals its `obj_polished` within 1e-6 relative;
//! where the reference only has an incumbent and a bound, ours is proven optimal and at or
//! below the incumbent.
//!
//! The shapes that take seconds in a release build but minutes in a debug one (Great_bell,
//! sofa, building, the gear at 0°) run only in release builds, as `scripts/test.sh` (the
//! README's test command) does: `cargo test --release -p symcore --test symmetrize_reference`.

use std::collections::BTreeMap;
use symcore::symmetrize::{AxisMode, Settings, SolveStatus, symmetrize};

const SHARED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/");

fn load(shape: &str) -> symcore::Shape {
    let path = if shape == "gear192" {
        format!("{SHARED}anchors/miqp/gear192.obj")
    } else {
        format!("{SHARED}data/paper/{shape}.obj")
    };
    symcore::read_shape(
        &std::fs::read_to_string(path).unwrap(),
        symcore::Format::Obj,
    )
    .unwrap()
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

/// Release only (`scripts/test.sh`): Great_bell's full sweep (≈ 8 s of CPU in release).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes in a debug build; scripts/test.sh runs them in release"
)]
fn release_great_bell_matches_reference() {
    check(&["Great_bell"], 0);
}

/// Release only: sofa's full sweep (its 30° angle alone needs > 600,000 nodes).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes in a debug build; scripts/test.sh runs them in release"
)]
fn release_sofa_matches_reference() {
    check(&["sofa"], 0);
}

/// The (shape, angle)s that need more than the default 1,000,000 nodes, with their limit
/// (building at 70° and 110°: 2,150,627 and 2,449,667 nodes, ≈ 85 s and 98 s of CPU in
/// release; docs/symmetrize.md, "Search order (session 4)").
const NODE_LIMITS: &[(&str, i64, u64)] =
    &[("building", 70, 3_000_000), ("building", 110, 3_000_000)];

/// Release only: building at every angle, one angle at a time (two need [`NODE_LIMITS`]).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes in a debug build; scripts/test.sh runs them in release"
)]
fn release_building_matches_reference() {
    check(&["building"], 0);
}

/// Release only: the 192-edge gear at 0° (754 candidates), against SCIP's incumbent after
/// 300 s (the paper needed 56 minutes with Gurobi).
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "minutes in a debug build; scripts/test.sh runs them in release"
)]
fn release_gear192_beats_reference_incumbent() {
    check(&["gear192"], 0);
}

fn check(names: &[&str], min_proven: usize) {
    let reference = reference();
    let shapes: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    let (mut proven, mut beaten, mut expected) = (0, 0, 0);
    for name in shapes {
        let shape = load(&name);
        let angles: Vec<i64> = reference
            .keys()
            .filter(|k| k.0 == name)
            .map(|k| k.1)
            .collect();
        expected += angles.len();
        let per_angle = if angles.len() == 18 && NODE_LIMITS.iter().all(|l| l.0 != name) {
            // Every angle's own optimum: the paper's per-angle table.
            let all = Settings {
                all_angles: true,
                ..Settings::paper()
            };
            let out = symmetrize(&shape, &all).unwrap();
            out.report.per_angle
        } else {
            // The gear (only the angles the reference has) and shapes with larger node limits.
            // One thread per angle (each solve is single-threaded).
            std::thread::scope(|scope| {
                let runs: Vec<_> = angles
                    .iter()
                    .map(|&a| {
                        let shape = &shape;
                        let name = name.as_str();
                        scope.spawn(move || {
                            let node_limit = NODE_LIMITS
                                .iter()
                                .find(|l| l.0 == name && l.1 == a)
                                .map_or(Settings::paper().node_limit, |l| l.2);
                            let s = Settings {
                                axis: AxisMode::Angle {
                                    angle_deg: a as f64,
                                },
                                node_limit,
                                ..Settings::paper()
                            };
                            symmetrize(shape, &s).unwrap().report.per_angle
                        })
                    })
                    .collect();
                runs.into_iter().flat_map(|r| r.join().unwrap()).collect()
            })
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
    assert_eq!(proven + beaten, expected);
    assert!(proven >= min_proven, "{proven} proven");
}
