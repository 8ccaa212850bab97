//! Unit tests of the entry point: errors, degenerate inputs, determinism.

use super::*;
use glam::DVec2;

fn square() -> PointCloud {
    PointCloud::planar([
        DVec2::new(1.0, 1.0),
        DVec2::new(-1.0, 1.0),
        DVec2::new(-1.0, -1.0),
        DVec2::new(1.0, -1.0),
    ])
}

#[test]
fn bad_inputs_are_typed_errors() {
    let geometry = |cloud: &PointCloud| match detect(cloud, &ApproxOptions::default()) {
        Err(Error::Geometry(g)) => g,
        other => panic!("{other:?}"),
    };
    let empty = PointCloud::spatial(vec![]);
    assert_eq!(geometry(&empty), GeometryError::Empty);
    let nan = PointCloud::planar([DVec2::ZERO, DVec2::new(f64::NAN, 0.0)]);
    assert_eq!(
        geometry(&nan),
        GeometryError::NonFinite { ring: 0, vertex: 1 }
    );
    let inf = PointCloud::spatial(vec![DVec3::ZERO, DVec3::new(0.0, 0.0, f64::INFINITY)]);
    assert_eq!(
        geometry(&inf),
        GeometryError::NonFinite { ring: 0, vertex: 1 }
    );
    let same = PointCloud::planar([DVec2::ONE; 5]);
    assert_eq!(geometry(&same), GeometryError::ZeroExtent);
    let huge = PointCloud::planar([DVec2::ZERO, DVec2::new(1e200, 0.0)]);
    assert!(matches!(
        geometry(&huge),
        GeometryError::TooLarge { vertex: 1, .. }
    ));
    for eps in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let r = detect(&square(), &ApproxOptions::default().eps(eps));
        assert!(
            matches!(r, Err(Error::Option(ref o)) if o.name == "eps"),
            "{eps}"
        );
    }
    let r = detect(&square(), &ApproxOptions::default().max_groupings(0));
    assert!(matches!(r, Err(Error::Option(ref o)) if o.name == "max_groupings"));
}

#[test]
fn duplicates_and_tiny_sets_do_not_panic() {
    // Duplicates merge at distance 0: the square with a doubled corner is the square.
    let mut pts = square().points;
    pts.push(pts[0]);
    let r = detect(
        &PointCloud {
            dim: Dim::Two,
            points: pts,
            labels: None,
        },
        &ApproxOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.groupings[0].points, 4);
    assert_eq!(r.groupings[0].symmetries, 8);
    assert_eq!(r.groupings[0].classes[0], vec![0, 4]);
    // Two points: the raw set is analysed whatever its size; the identity and the swap,
    // a segment (D2 in the plane, D∞h in space).
    let two = PointCloud::planar([DVec2::ZERO, DVec2::X]);
    let r = detect(&two, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.groupings.len(), 1);
    assert_eq!(r.groupings[0].symmetries, 2);
    assert_eq!(
        (
            r.groupings[0].group.name.as_str(),
            r.groupings[0].group.point_group_3d.as_str()
        ),
        ("D2", "D∞h")
    );
    assert_eq!(r.groupings[0].group.order_3d, None);
    // Collinear 3D points: the swap of the ends, D∞h.
    let line = PointCloud::spatial(vec![DVec3::ZERO, DVec3::ONE, DVec3::ONE * 2.0]);
    let r = detect(&line, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.groupings[0].permutations.len(), 2);
    assert_eq!(r.groupings[0].group.name, "D∞h");
    // One point: Kh (D∞ in the plane).
    let one = PointCloud::spatial(vec![DVec3::ONE]);
    let r = detect(&one, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        (r.groupings.len(), r.groupings[0].group.name.as_str()),
        (1, "Kh")
    );
    let one = PointCloud::planar([DVec2::ONE]);
    let r = detect(&one, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.groupings[0].group.name, "D∞");
    assert_eq!(r.groupings[0].group.point_group_3d, "Kh");
}

#[test]
fn two_points_are_linear_by_their_labels() {
    let pair = |a: &str, b: &str| {
        PointCloud::spatial(vec![DVec3::ZERO, DVec3::new(0.3, 0.4, 1.1)]).with_labels([a, b])
    };
    let name = |c: &PointCloud| {
        let r = detect(c, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
        r.groupings[0].group.name.clone()
    };
    assert_eq!(name(&pair("H", "H")), "D∞h");
    assert_eq!(name(&pair("C", "O")), "C∞v");
    // A label per point, or an error.
    let bad = PointCloud::spatial(vec![DVec3::ZERO, DVec3::X]).with_labels(["H"]);
    assert!(matches!(
        detect(&bad, &ApproxOptions::default()),
        Err(Error::Geometry(GeometryError::LabelCount { .. }))
    ));
}

#[test]
fn labels_split_a_ring() {
    // A regular hexagon: D6 unlabelled, D3 (D3h in space) with alternate labels.
    let hex: Vec<DVec2> = (0..6)
        .map(|k| DVec2::from_angle(k as f64 * std::f64::consts::TAU / 6.0))
        .collect();
    let plain = PointCloud::planar(hex.clone());
    let r = detect(&plain, &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.groupings[0].group.name, "D6");
    let two = PointCloud::planar(hex).with_labels(["a", "b", "a", "b", "a", "b"]);
    for opts in [ApproxOptions::default(), ApproxOptions::default().eps(0.01)] {
        let r = detect(&two, &opts).unwrap_or_else(|e| panic!("{e}"));
        let g = &r.groupings[0];
        assert_eq!(
            (g.group.name.as_str(), g.group.point_group_3d.as_str()),
            ("D3", "D3h")
        );
        assert_eq!(g.labels.as_ref().map(Vec::len), Some(6));
        for p in &g.permutations {
            assert!(p.iter().enumerate().all(|(i, &j)| i % 2 == j % 2), "{p:?}");
        }
    }
}

#[test]
fn a_large_set_with_a_doubled_point_drops_the_speculative_raw_grouping() {
    // 72 points: enough that the raw set is analysed alongside stage 1, which then lists
    // the doubled point merged instead; the answer is the 72-gon's, in both modes.
    let mut pts: Vec<DVec2> = (0..72)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 72.0;
            DVec2::new(a.cos(), a.sin())
        })
        .collect();
    pts.push(pts[0]);
    let cloud = PointCloud::planar(pts);
    for opts in [ApproxOptions::default(), ApproxOptions::default().eps(1e-3)] {
        let r = detect(&cloud, &opts).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r.status, ApproxStatus::Complete);
        assert_eq!(r.groupings[0].points, 72);
        assert_eq!(r.groupings[0].classes[0], vec![0, 72]);
        assert_eq!(r.groupings[0].symmetries, 144, "{opts:?}");
        assert_eq!(r.groupings[0].group.name, "D72");
    }
}

#[test]
fn limits_return_a_status_not_an_error() {
    let r = detect(&square(), &ApproxOptions::default().node_limit(3))
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.status, ApproxStatus::NodeLimit);
    let a = detect(&square(), &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    let b = detect(&square(), &ApproxOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(a.groupings, b.groupings);
}
