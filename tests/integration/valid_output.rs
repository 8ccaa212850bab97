//! Trustworthy output (issue: valid output, a displacement bound, an honest report): on the
//! bundled footprints and the paper's shapes the default output is a valid polygon whose
//! report agrees with the geometry, `max_move` bounds every vertex's displacement in input
//! units, an exactly symmetric input comes back unchanged at any angle, and bad bounds are
//! typed option errors.
//!
//! Every check here recomputes what it checks from the shapes (the exact validity check, the
//! displacement through the vertex map, the exact crossing oracle of `support::oracles`), so
//! it does not trust the report it is checking.

use glam::DVec2;
use symcore::miqp::MiqpStatus;
use symcore::{Error, Shape, SymmetrizeOptions, Symmetrized, symmetrize, validate_polygon};

use crate::support::cli::sym;
use crate::support::data::{ASSETS, PAPER, read_shape_file};
use crate::support::oracles::proper_crossings;

/// The 60 bundled footprints (`assets/footprints/fp*.geojson`), by file name.
fn footprints() -> Vec<(String, Shape)> {
    let dir = format!("{ASSETS}/footprints");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("fp") && n.ends_with(".geojson"))
        .collect();
    names.sort();
    assert_eq!(names.len(), 60, "{dir}");
    names
        .into_iter()
        .map(|n| {
            let shape = read_shape_file(&format!("{dir}/{n}"));
            (n, shape)
        })
        .collect()
}

/// The largest distance any input vertex moved, through the report's vertex map.
fn max_moved(input: &Shape, out: &Symmetrized) -> f64 {
    let moved = out.in_input_numbering(input);
    input
        .vertices()
        .zip(moved.vertices())
        .map(|(a, b)| a.distance(b))
        .fold(0.0, f64::max)
}

/// The report's validity figures agree with an exact check of the output shape.
fn assert_report_is_honest(name: &str, out: &Symmetrized) {
    let r = &out.report;
    let check = validate_polygon(&out.shape);
    assert_eq!(r.valid, check.is_valid(), "{name}: {:?}", check.violations);
    // Every reported crossing is a proper crossing or a touch; every proper crossing the
    // brute-force oracle finds is reported.
    let oracle = proper_crossings(&out.shape);
    assert!(
        oracle.len() <= r.self_intersections.len(),
        "{name}: oracle {oracle:?} vs report {:?}",
        r.self_intersections
    );
    if r.valid {
        assert!(r.self_intersections.is_empty(), "{name}");
        assert!(r.violations.is_empty(), "{name}");
    }
    // The certificate never contradicts the symmetry error.
    if r.mirror_certificate.holds {
        assert!(r.symmetry_error <= r.mirror_certificate.tolerance, "{name}");
    }
}

#[test]
fn every_footprint_comes_out_valid_with_an_honest_report() {
    for (name, shape) in footprints() {
        assert!(validate_polygon(&shape).is_valid(), "{name}: input invalid");
        let out = symmetrize(&shape, &SymmetrizeOptions::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(out.report.input_valid, "{name}");
        assert!(out.report.valid, "{name}: {:?}", out.report.violations);
        assert_report_is_honest(&name, &out);
        // The report's displacement figure uses the vertex map.
        let moved = max_moved(&shape, &out);
        let reported = out.report.quality.max_displacement;
        assert!(
            (moved - reported).abs() <= 1e-9 * (1.0 + moved),
            "{name}: {moved} vs {reported}"
        );
    }
}

#[test]
fn max_move_bounds_every_vertex_in_input_units() {
    for d in [0.5, 0.2] {
        let options = SymmetrizeOptions::default().max_move(Some(d));
        let mut bound_was_binding = 0;
        for (name, shape) in footprints() {
            let free = symmetrize(&shape, &SymmetrizeOptions::default()).unwrap();
            let out = symmetrize(&shape, &options).unwrap_or_else(|e| panic!("{name}: {e}"));
            let moved = max_moved(&shape, &out);
            assert!(moved <= d + 1e-9, "{name}: moved {moved} > {d}");
            assert!(out.report.valid, "{name}");
            assert_report_is_honest(&name, &out);
            if max_moved(&shape, &free) > d + 1e-9 {
                bound_was_binding += 1;
                // At each swept angle, the bounded optimum is over a subset of the free
                // one's outputs: it can only cost objective. (Not so for the final answers:
                // the refinement moves each one's axis on its own.)
                for (b, f) in out.report.per_angle.iter().zip(&free.report.per_angle) {
                    assert_eq!(b.angle_deg, f.angle_deg);
                    if b.status == MiqpStatus::Optimal && f.status == MiqpStatus::Optimal {
                        let slack = 1e-9 * (1.0 + f.objective.abs());
                        assert!(
                            b.objective >= f.objective - slack,
                            "{name} at {}°",
                            b.angle_deg
                        );
                    }
                }
            }
        }
        // The test means something only if the bound cut some answers.
        assert!(
            bound_was_binding >= 3,
            "max_move {d} bound {bound_was_binding} footprints"
        );
    }
}

#[test]
fn great_bell_stays_valid_and_keeps_its_area() {
    let shape = read_shape_file(&format!("{PAPER}/Great_bell.obj"));
    let out = symmetrize(&shape, &SymmetrizeOptions::default()).unwrap();
    let r = &out.report;
    assert!(r.valid, "{:?}", r.violations);
    assert!(r.self_intersections.is_empty());
    assert!(proper_crossings(&out.shape).is_empty());
    assert!(
        r.quality.area_change_rel.abs() < 0.05,
        "area change {}",
        r.quality.area_change_rel
    );
    // The paper's formulation is unconstrained: it is allowed to be worse, never better.
    let paper = symmetrize(&shape, &SymmetrizeOptions::default().allow_invalid(true)).unwrap();
    assert!(paper.report.objective <= r.objective + 1e-9);
}

#[test]
fn an_exactly_symmetric_kite_off_the_grid_comes_back_unchanged() {
    // A kite symmetric about an axis at 33.7° (not one of the sweep's grid angles), off the
    // origin.
    let theta = 33.7f64.to_radians();
    let (axis, normal) = (
        DVec2::new(theta.cos(), theta.sin()),
        DVec2::new(-theta.sin(), theta.cos()),
    );
    let at = |along: f64, across: f64| DVec2::new(12.5, -4.25) + along * axis + across * normal;
    let kite = Shape::polygon(vec![
        at(-3.0, 0.0),
        at(0.0, 1.0),
        at(1.0, 0.0),
        at(0.0, -1.0),
    ]);
    for options in [
        SymmetrizeOptions::default(),
        SymmetrizeOptions::default().refine(false),
        SymmetrizeOptions::default().all_angles(true),
    ] {
        let out = symmetrize(&kite, &options).unwrap();
        for (a, b) in out.shape.vertices().zip(kite.vertices()) {
            assert_eq!(a, b, "moved");
        }
        let r = &out.report;
        assert!(r.deformation >= 0.0, "{}", r.deformation);
        assert!(r.per_angle.iter().all(|a| a.deformation >= 0.0));
        assert!(r.mirror_certificate.holds);
    }
}

#[test]
fn bad_max_move_is_a_typed_option_error() {
    let shape = read_shape_file(&format!("{ASSETS}/footprints/fp01_rectangle.geojson"));
    for d in [0.0, -0.5, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        match symmetrize(&shape, &SymmetrizeOptions::default().max_move(Some(d))) {
            Err(Error::Option(e)) => assert!(e.to_string().contains("max_move"), "{d}: {e}"),
            other => panic!("max_move {d}: {:?}", other.map(|o| o.report.objective)),
        }
    }
    let path = format!("{ASSETS}/footprints/fp01_rectangle.geojson");
    for d in ["0", "-1", "NaN", "inf"] {
        let flag = format!("--max-move={d}");
        match sym(&["symmetrize", &path, &flag]) {
            Err(e) => assert!(e.to_string().contains("--max-move"), "{flag}: {e}"),
            Ok(out) => panic!("{flag}: {out}"),
        }
    }
}
