//! Rotational and dihedral symmetrization (`--group Ck|Dk|auto`): planted groups come out
//! exactly (the exact detector on the output), `auto` picks the planted group and keeps the
//! paper's shapes `D1`, the default stays the mirror, and the options, report and command
//! line behave.

use crate::support::cli::{scratch_file, sym_exit, sym_json};
use crate::support::threads::on_threads;
use glam::DVec2;
use symcore::{
    ExactOptions, GroupChoice, Shape, SymmetrizeOptions, detect_exact_shape, symmetrize,
};
use symmetry::fixtures::{clearly_planted_seed, paper_shape, planted_group_polygon};

/// `(k, mirrors)` of the planted groups.
const GROUPS: &[(u32, bool)] = &[
    (2, true),
    (3, true),
    (4, true),
    (6, true),
    (12, true),
    (24, true),
    (2, false),
    (3, false),
    (5, false),
    (8, false),
    (24, false),
];

fn choice(k: u32, mirrors: bool) -> GroupChoice {
    if mirrors {
        GroupChoice::Dihedral(k)
    } else {
        GroupChoice::Cyclic(k)
    }
}

/// The planted cases: per group, 2 and 3 vertices per domain (3 for `Ck`), noise from 0.3 %
/// to 1.5 % of the radius; the seeds are shapes clearly of their group (see
/// `clearly_planted_seed`) at 10 % of the radius.
fn cases() -> Vec<(u32, bool, usize, f64, u64)> {
    let mut out = Vec::new();
    for &(k, mirrors) in GROUPS {
        for m in [2usize, 3] {
            if !mirrors && m == 2 {
                continue;
            }
            for i in 0..3u64 {
                let sigma = 0.003 + 0.006 * i as f64;
                let seed = clearly_planted_seed(k, m, mirrors, 17 * i + u64::from(k) * 101, 0.1);
                out.push((k, mirrors, m, sigma, seed));
            }
        }
    }
    out
}

#[test]
fn planted_groups_come_out_with_exactly_that_group() {
    for (k, mirrors, m, sigma, seed) in cases() {
        let shape = planted_group_polygon(k, m, mirrors, sigma, seed);
        let g = choice(k, mirrors);
        let out = symmetrize(&shape, &SymmetrizeOptions::default().group(g)).unwrap();
        let r = &out.report;
        let gr = r.group.as_ref().expect("a group report");
        assert_eq!(gr.group.name, g.to_string());
        assert!(r.valid, "{g} m{m} σ{sigma}: invalid output");
        // The project's detector at 1e-9 of the radius, independently of the report.
        let radius = shape
            .vertices()
            .map(|p| p.distance(DVec2::new(gr.center[0], gr.center[1])))
            .fold(0.0, f64::max);
        let found = detect_exact_shape(&out.shape, &ExactOptions::with_eps(1e-9)).unwrap();
        let (kind, order) = found.group.name.split_at(1);
        let order: u32 = order.parse().unwrap();
        assert!(
            order.is_multiple_of(k) && (kind == "D" || !mirrors),
            "{g} m{m} σ{sigma} seed {seed}: output is {} (radius {radius})",
            found.group.name
        );
        assert!(
            gr.certificate.contains,
            "{g}: certificate {:?}",
            gr.certificate
        );
        assert_eq!(gr.axes.len(), if mirrors { k as usize } else { 0 });
        // Every edge in an orbit of the group's size or a divisor of it.
        let covered: usize = gr.orbits.iter().map(Vec::len).sum();
        assert_eq!(covered, shape.edge_count(), "{g}: orbits {:?}", gr.orbits);
        // The noise is the only change: no vertex moves by more than a few noise levels.
        assert!(
            r.quality.max_displacement < 40.0 * sigma * radius,
            "{g}: {:?}",
            r.quality
        );
    }
}

#[test]
fn auto_picks_the_planted_group() {
    // One noise level per group and domain size, in turn (auto solves up to 13 problems per
    // shape; the fixed groups above see all three).
    let cases: Vec<_> = cases().into_iter().skip(1).step_by(3).collect();
    let mut right = 0;
    let mut wrong = Vec::new();
    for &(k, mirrors, m, sigma, seed) in &cases {
        let shape = planted_group_polygon(k, m, mirrors, sigma, seed);
        let out = symmetrize(
            &shape,
            &SymmetrizeOptions::default().group(GroupChoice::Auto),
        )
        .unwrap();
        let gr = out.report.group.as_ref().unwrap();
        let want = choice(k, mirrors).to_string();
        if gr.group.name == want {
            right += 1;
        } else {
            wrong.push((want, gr.group.name.clone(), m, sigma));
        }
        assert_eq!(gr.auto[0].group, "D1", "D1 is always solved first");
    }
    // The acceptance: at least 95 % of the planted cases.
    assert!(
        right * 100 >= 95 * cases.len(),
        "{right} of {}: {wrong:?}",
        cases.len()
    );
}

#[test]
fn auto_keeps_the_paper_shapes_mirror_symmetric() {
    for name in crate::support::data::paper_names() {
        let shape = paper_shape(&name);
        let opts = SymmetrizeOptions::default()
            .group(GroupChoice::Auto)
            .time_limit_s(Some(60.0));
        let out = symmetrize(&shape, &opts).unwrap();
        let gr = out.report.group.as_ref().unwrap();
        assert_eq!(gr.group.name, "D1", "{name}: {:?}", gr.auto);
        // The D1 answer is the default run's.
        let d1 = symmetrize(
            &shape,
            &SymmetrizeOptions::default().time_limit_s(Some(60.0)),
        )
        .unwrap();
        assert_eq!(out.report.pairs, d1.report.pairs, "{name}");
    }
}

#[test]
fn the_default_is_the_mirror_and_reports_no_group() {
    let shape = paper_shape("butterfly");
    let out = symmetrize(&shape, &SymmetrizeOptions::default()).unwrap();
    assert!(out.report.group.is_none());
    let json = serde_json::to_value(&out.report).unwrap();
    assert!(json.get("orbits").is_none());
    assert_eq!(json["parameters"]["group"], "D1");
}

#[test]
fn an_exactly_symmetric_input_comes_back_unchanged() {
    // A regular hexagon with a notch per side: exactly D6.
    let mut pts = Vec::new();
    for j in 0..6 {
        let a = std::f64::consts::TAU * f64::from(j) / 6.0;
        pts.push(DVec2::from_angle(a) * 10.0);
        pts.push(DVec2::from_angle(a + std::f64::consts::FRAC_PI_6) * 7.0);
    }
    let shape = Shape::polygon(pts);
    for g in [
        GroupChoice::Dihedral(6),
        GroupChoice::Cyclic(3),
        GroupChoice::Dihedral(2),
    ] {
        let out = symmetrize(&shape, &SymmetrizeOptions::default().group(g)).unwrap();
        let before: Vec<DVec2> = shape.vertices().collect();
        let after: Vec<DVec2> = out.shape.vertices().collect();
        assert_eq!(before, after, "{g}");
        assert!(out.report.group.as_ref().unwrap().certificate.contains);
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let shape = planted_group_polygon(6, 3, true, 0.01, clearly_planted_seed(6, 3, true, 5, 0.1));
    let run = |t: usize| {
        on_threads(t, || {
            let o = SymmetrizeOptions::default()
                .group(GroupChoice::Dihedral(6))
                .threads(Some(t));
            symmetrize(&shape, &o).unwrap()
        })
    };
    let (a, b) = (run(1), run(2));
    let bits = |s: &Shape| {
        s.vertices()
            .map(|p| (p.x.to_bits(), p.y.to_bits()))
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&a.shape), bits(&b.shape));
    assert_eq!(a.report.nodes, b.report.nodes);
}

#[test]
fn the_displacement_bound_holds_for_groups() {
    let shape = planted_group_polygon(4, 3, true, 0.015, clearly_planted_seed(4, 3, true, 9, 0.1));
    let free = symmetrize(
        &shape,
        &SymmetrizeOptions::default().group(GroupChoice::Dihedral(4)),
    )
    .unwrap();
    let d = 0.6 * free.report.quality.max_displacement;
    let o = SymmetrizeOptions::default()
        .group(GroupChoice::Dihedral(4))
        .max_move(Some(d));
    let out = symmetrize(&shape, &o).unwrap();
    assert!(
        out.report.quality.max_displacement <= d * (1.0 + 1e-9),
        "{} > {d}",
        out.report.quality.max_displacement
    );
}

#[test]
fn group_options_that_apply_to_the_mirror_only_are_errors() {
    let shape = planted_group_polygon(3, 2, true, 0.0, 1);
    for o in [
        SymmetrizeOptions::paper().group(GroupChoice::Dihedral(3)),
        SymmetrizeOptions::default()
            .group(GroupChoice::Cyclic(3))
            .hv_deg(Some(10.0)),
        SymmetrizeOptions::default()
            .group(GroupChoice::Dihedral(3))
            .axis(symcore::AxisMode::Y),
    ] {
        let e = symmetrize(&shape, &o).unwrap_err();
        assert!(matches!(e, symcore::Error::Option(_)), "{e}");
    }
    for bad in ["C1", "D0", "E5", "C361", "Dk"] {
        assert!(bad.parse::<GroupChoice>().is_err(), "{bad}");
    }
}

#[test]
fn the_command_line_takes_a_group_and_reports_it() {
    let shape = planted_group_polygon(5, 3, false, 0.01, clearly_planted_seed(5, 3, false, 3, 0.1));
    let text = symcore::write_shape(&shape, symcore::Format::Text);
    let path = scratch_file("groups", "c5.txt", &text);
    let r = sym_json(&["symmetrize", &path, "--group", "C5", "--report", "-"]);
    assert_eq!(r["group"]["name"], "C5");
    assert_eq!(r["group"]["order"], 5);
    assert_eq!(r["axes"].as_array().unwrap().len(), 0);
    assert!(r["certificate"]["contains"].as_bool().unwrap());
    assert!(r["orbits"].as_array().unwrap().len() >= 3);
    assert!(r["center"].as_array().unwrap().len() == 2);
    let (code, msg) = sym_exit(&["symmetrize", &path, "--group", "C1"]);
    assert_eq!(code, 2, "{msg}");
}

#[test]
fn the_bundled_gear_with_noise_becomes_exactly_d24() {
    let gear = crate::support::data::asset("gear24.obj");
    let mut rng = symcore::SplitMix64(24);
    let radius = gear.vertices().map(|p| p.length()).fold(0.0, f64::max);
    let moved: Vec<DVec2> = gear
        .vertices()
        .map(|p| p + DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) * 0.01 * radius)
        .collect();
    let noisy = gear.with_positions(&moved).unwrap();
    let out = symmetrize(
        &noisy,
        &SymmetrizeOptions::default().group(GroupChoice::Dihedral(24)),
    )
    .unwrap();
    let gr = out.report.group.as_ref().unwrap();
    assert!(gr.certificate.contains, "{:?}", gr.certificate);
    assert_eq!(out.report.status, symcore::miqp::MiqpStatus::Optimal);
}
