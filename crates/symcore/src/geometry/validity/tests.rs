//! The validity check against the rational brute-force oracle, on random and degenerate
//! shapes, plus hand-made cases with their expected verdicts.

use super::oracle::{self, Found};
use super::*;
use crate::shape::Ring;
use crate::splitmix::SplitMix64;
use proptest::prelude::*;

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn found(r: &ValidityReport) -> Vec<Found> {
    let mut out: Vec<Found> = r
        .violations
        .iter()
        .map(|v| (v.kind, v.edges.clone(), v.vertices.clone()))
        .collect();
    out.sort();
    out
}

/// The sweep-based check equals the oracle: same violations (kind, edges, vertices), same
/// nesting when valid, same number of meeting pairs.
fn assert_matches_oracle(s: &Shape, what: &str) {
    let r = validate_polygon(s);
    let (expect, nesting) = oracle::brute(s);
    assert_eq!(found(&r), expect, "{what}: {s:?}");
    assert_eq!(
        r.nesting.map(|n| n.parent),
        nesting,
        "{what}: nesting of {s:?}"
    );
    assert_eq!(r.meeting_pairs, oracle::meeting_pairs(s), "{what}: {s:?}");
    assert_eq!(is_valid(s), expect.is_empty());
}

/// Random rings on a small grid: many collinear, touching, repeated and contracted points.
fn grid_shape(rng: &mut SplitMix64, grid: usize) -> Shape {
    let rings = 1 + rng.below(3);
    Shape::new(
        (0..rings)
            .map(|_| {
                let n = 1 + rng.below(8);
                let mut pts = Vec::new();
                for _ in 0..n {
                    let p = v(rng.below(grid) as f64, rng.below(grid) as f64);
                    pts.push(p);
                    // Contracted edges: the same vertex again.
                    if rng.below(5) == 0 {
                        pts.push(p);
                    }
                }
                if rng.below(6) == 0 {
                    Ring::open(pts)
                } else {
                    Ring::closed(pts)
                }
            })
            .collect(),
    )
}

/// Moves a coordinate by a relative 1e-15 or a few ulps, or the whole shape to UTM-like
/// coordinates: predicates then meet products no f64 holds.
fn nudge(rng: &mut SplitMix64, s: &Shape) -> Shape {
    let far = rng.below(2) == 0;
    s.map_points(|p| {
        let mut c = |x: f64| {
            let x = if far { 5e5 + x * 0.7 } else { x };
            match rng.below(4) {
                0 => x * (1.0 + 1e-15),
                1 => x + f64::EPSILON * x.abs().max(1.0),
                _ => x,
            }
        };
        DVec2::new(c(p.x), c(p.y))
    })
}

#[test]
fn sweep_equals_the_rational_oracle_on_random_grid_shapes() {
    let mut rng = SplitMix64(1);
    for case in 0..3000 {
        let s = grid_shape(&mut rng, 2 + case % 5);
        assert_matches_oracle(&s, &format!("grid case {case}"));
    }
}

#[test]
fn sweep_equals_the_rational_oracle_on_nearly_degenerate_shapes() {
    let mut rng = SplitMix64(2);
    for case in 0..2000 {
        let s = grid_shape(&mut rng, 3 + case % 4);
        let s = nudge(&mut rng, &s);
        assert_matches_oracle(&s, &format!("nudged case {case}"));
    }
}

/// Coordinates whose products overflow or underflow in f64 (the filters give up, the
/// exact stage decides): no panic, same answers as the oracle.
#[test]
fn sweep_equals_the_rational_oracle_at_extreme_magnitudes() {
    let mut rng = SplitMix64(8);
    for case in 0..600 {
        let s = grid_shape(&mut rng, 3 + case % 4);
        let s = if case % 3 == 0 {
            nudge(&mut rng, &s)
        } else {
            s
        };
        let f = [1e300, 1e-300, 2f64.powi(-1060), 3e-310][case % 4];
        let s = s.map_points(|p| p * f);
        assert_matches_oracle(&s, &format!("magnitude case {case}"));
    }
}

#[test]
fn sweep_equals_the_rational_oracle_on_random_float_polygons() {
    let mut rng = SplitMix64(3);
    for case in 0..600 {
        let rings = 1 + rng.below(3);
        let s = Shape::new(
            (0..rings)
                .map(|_| {
                    let n = 3 + rng.below(12);
                    Ring::closed((0..n).map(|_| v(rng.unit(), rng.unit())).collect())
                })
                .collect(),
        );
        assert_matches_oracle(&s, &format!("float case {case}"));
    }
}

/// Valid polygons with holes and islands (nested squares, some touching, some apart), so
/// that the nesting is compared on many valid cases.
#[test]
fn nesting_equals_the_oracle_on_nested_squares() {
    let mut rng = SplitMix64(4);
    let mut valid = 0;
    for _ in 0..1500 {
        let rings: Vec<Ring> = (0..1 + rng.below(5))
            .map(|_| {
                let (x, y) = (rng.below(10) as f64, rng.below(10) as f64);
                let s = 1.0 + rng.below(9) as f64;
                let mut pts = vec![v(x, y), v(x + s, y), v(x + s, y + s), v(x, y + s)];
                if rng.below(2) == 0 {
                    pts.reverse();
                }
                let k = rng.below(4);
                pts.rotate_left(k);
                Ring::closed(pts)
            })
            .collect();
        let s = Shape::new(rings);
        assert_matches_oracle(&s, "nested squares");
        valid += usize::from(is_valid(&s));
    }
    assert!(valid > 200, "{valid}");
}

#[test]
fn large_polygons_match_the_oracle() {
    let mut rng = SplitMix64(5);
    // A noisy star-shaped ring (simple) with a hole, and a random walk (many crossings).
    let star: Vec<DVec2> = (0..300)
        .map(|k| {
            let t = k as f64 * std::f64::consts::TAU / 300.0;
            let r = rng.range(0.6, 1.0);
            v(r * t.cos(), r * t.sin())
        })
        .collect();
    let hole: Vec<DVec2> = (0..40)
        .map(|k| {
            let t = -(k as f64) * std::f64::consts::TAU / 40.0;
            v(0.3 * t.cos(), 0.3 * t.sin())
        })
        .collect();
    let s = Shape::new(vec![Ring::closed(star), Ring::closed(hole)]);
    assert_matches_oracle(&s, "star with hole");
    assert!(is_valid(&s));
    let walk: Vec<DVec2> = (0..120).map(|_| v(rng.unit(), rng.unit())).collect();
    let s = Shape::polygon(walk);
    assert_matches_oracle(&s, "random walk");
    assert!(validate_polygon(&s).count(ViolationKind::Crossing) > 500);
}

fn kinds(s: &Shape) -> Vec<(ViolationKind, Vec<usize>)> {
    validate_polygon(s)
        .violations
        .into_iter()
        .map(|v| (v.kind, v.edges))
        .collect()
}

fn square(x: f64, y: f64, s: f64) -> Vec<DVec2> {
    vec![v(x, y), v(x + s, y), v(x + s, y + s), v(x, y + s)]
}

#[test]
fn hand_made_cases_have_the_documented_verdicts() {
    use ViolationKind::*;
    // T-junction: vertex 4 of ring 1 lies on edge 0 of ring 0.
    let t = Shape::new(vec![
        Ring::closed(square(0.0, 0.0, 4.0)),
        Ring::closed(vec![v(2.0, 0.0), v(3.0, -2.0), v(1.0, -2.0)]),
    ]);
    assert_eq!(kinds(&t), vec![(Touch, vec![0, 4]), (Touch, vec![0, 6])]);
    // A hole touching its shell at a vertex (valid for OGC, not here).
    let h = Shape::new(vec![
        Ring::closed(square(0.0, 0.0, 4.0)),
        Ring::closed(vec![v(0.0, 0.0), v(1.0, 2.0), v(2.0, 1.0)]),
    ]);
    assert!(kinds(&h).iter().all(|k| k.0 == CoincidentVertices));
    assert_eq!(kinds(&h).len(), 4);
    // Collinear overlap of two rings side by side.
    let o = Shape::new(vec![
        Ring::closed(square(0.0, 0.0, 2.0)),
        Ring::closed(vec![v(2.0, 0.5), v(3.0, 0.5), v(3.0, 1.5), v(2.0, 1.5)]),
    ]);
    // (edges 4 and 6 end on edge 1 too: T-junctions)
    assert_eq!(
        kinds(&o),
        vec![
            (Touch, vec![1, 4]),
            (Touch, vec![1, 6]),
            (Overlap, vec![1, 7])
        ]
    );
    // A spike: edge 1 folds back along edge 0. (Its end lies inside edge 0, so edge 2
    // starts there: a T-junction too. A closed ring cannot fold back without one.)
    let sp = Shape::polygon(vec![v(0.0, 0.0), v(4.0, 0.0), v(2.0, 0.0), v(2.0, 3.0)]);
    assert_eq!(kinds(&sp), vec![(Touch, vec![0, 2]), (Spike, vec![0, 1])]);
    // An open polyline's spike at its end is the only fault.
    let open = Shape::new(vec![Ring::open(vec![
        v(0.0, 0.0),
        v(4.0, 0.0),
        v(2.0, 0.0),
    ])]);
    assert_eq!(kinds(&open), vec![(Spike, vec![0, 1])]);
    // Contracted edges everywhere: still a valid square, as in a symmetrizer's output.
    let c = Shape::polygon(vec![
        v(0.0, 0.0),
        v(0.0, 0.0),
        v(1.0, 0.0),
        v(1.0, 1.0),
        v(1.0, 1.0),
        v(1.0, 1.0),
        v(0.0, 1.0),
        v(0.0, 0.0),
    ]);
    assert!(is_valid(&c), "{:?}", kinds(&c));
    // A ring that returns to a vertex it left (pinched figure-eight): coincident vertices.
    let pinch = Shape::polygon(vec![
        v(0.0, 0.0),
        v(2.0, 1.0),
        v(0.0, 2.0),
        v(0.0, 0.0),
        v(-2.0, -1.0),
        v(0.0, -2.0),
    ]);
    assert!(kinds(&pinch).iter().all(|k| k.0 == CoincidentVertices));
    // Degenerate rings: two distinct points; collinear points (also spikes).
    let two = Shape::polygon(vec![v(0.0, 0.0), v(1.0, 1.0), v(1.0, 1.0)]);
    assert_eq!(kinds(&two), vec![(DegenerateRing, vec![0, 1, 2])]);
    let line = Shape::polygon(vec![v(0.0, 0.0), v(1.0, 0.0), v(3.0, 0.0)]);
    assert!(kinds(&line).contains(&(DegenerateRing, vec![0, 1, 2])));
    assert_eq!(validate_polygon(&Shape::default()).violations, vec![]);
}

#[test]
fn the_false_crossings_of_the_old_check_are_gone() {
    // The old check exempted only edges sharing a vertex *index*: a contracted edge made
    // its neighbours "touch".
    let s = Shape::polygon(vec![
        v(0.0, 0.0),
        v(2.0, 0.0),
        v(2.0, 0.0),
        v(2.0, 2.0),
        v(0.0, 2.0),
    ]);
    assert!(!crate::geometry::self_intersections(&s).is_empty());
    assert!(is_valid(&s));
}

#[test]
fn non_finite_coordinates_are_a_violation_not_a_panic() {
    let s = Shape::new(vec![
        Ring::closed(vec![
            v(0.0, 0.0),
            v(f64::NAN, 0.0),
            v(1.0, 1.0),
            v(0.0, 1.0),
        ]),
        Ring::open(vec![v(f64::INFINITY, 0.0), v(2.0, 2.0)]),
    ]);
    let r = validate_polygon(&s);
    assert!(!r.is_valid());
    assert_eq!(r.count(ViolationKind::NonFinite), 2);
    assert_eq!(r.violations[0].vertices, vec![1]);
    assert_eq!(r.violations[0].edges, vec![0, 1]);
    assert_eq!(r.violations[1].edges, vec![4]);
    assert!(r.nesting.is_none());
    assert_eq!(check_edges(&s, &[0, 99], None).len(), 1);
}

#[test]
fn nesting_against_a_reference() {
    use ViolationKind::*;
    let shell = Ring::closed(square(0.0, 0.0, 10.0));
    let hole = Ring::closed(square(2.0, 2.0, 3.0));
    let island = Ring::closed(square(3.0, 3.0, 1.0));
    let other = Ring::closed(square(20.0, 0.0, 5.0));
    let input = Shape::new(vec![
        shell.clone(),
        hole.clone(),
        island.clone(),
        other.clone(),
    ]);
    let reference = validate_polygon(&input).nesting.unwrap();
    assert_eq!(reference.parent, vec![None, Some(0), Some(1), None]);
    assert!(reference.is_hole(1) && !reference.is_hole(2));
    assert!(validate_polygon_against(&input, &reference).is_valid());
    // The hole (with its island) moves out of the shell.
    let moved =
        |r: &Ring, dx: f64| Ring::closed(r.points.iter().map(|p| *p + v(dx, 0.0)).collect());
    let out = Shape::new(vec![
        shell.clone(),
        moved(&hole, 30.0),
        moved(&island, 30.0),
        other.clone(),
    ]);
    let r = validate_polygon_against(&out, &reference);
    let got: Vec<(ViolationKind, Vec<usize>)> = r
        .violations
        .iter()
        .map(|v| (v.kind, v.rings.clone()))
        .collect();
    assert_eq!(
        got,
        vec![(HoleOutsideShell, vec![0, 1]), (NestingChanged, vec![0, 2])]
    );
    // The second shell moves inside the first (between hole and boundary).
    let inside = Shape::new(vec![
        shell.clone(),
        hole.clone(),
        island.clone(),
        Ring::closed(square(7.0, 7.0, 2.0)),
    ]);
    let r = validate_polygon_against(&inside, &reference);
    assert_eq!(r.violations.len(), 1);
    assert_eq!(r.violations[0].kind, ShellsOverlap);
    assert_eq!(r.violations[0].rings, vec![0, 3]);
    assert_eq!(
        r.violations[0].edges,
        (0..4).chain(12..16).collect::<Vec<_>>()
    );
    // The incremental form finds the same from the moved ring's edges.
    assert_eq!(
        check_edges(&inside, &[12, 13, 14, 15], Some(&reference)),
        r.violations
    );
    // An open ring takes no part in nesting.
    let with_line = Shape::new(vec![shell, Ring::open(vec![v(1.0, 1.0), v(2.0, 1.0)])]);
    let r = validate_polygon(&with_line);
    assert_eq!(r.nesting.unwrap().parent, vec![None, None]);
}

/// `check_edges` returns what the full check reports about the given edges and their rings.
#[test]
fn incremental_check_agrees_with_the_full_check() {
    let mut rng = SplitMix64(6);
    for case in 0..2000 {
        let s = grid_shape(&mut rng, 3 + case % 4);
        let s = if case % 2 == 0 {
            nudge(&mut rng, &s)
        } else {
            s
        };
        let full = validate_polygon(&s);
        let n = s.edge_count();
        let query: Vec<usize> = (0..1 + rng.below(3)).map(|_| rng.below(n.max(1))).collect();
        let rings: Vec<usize> = query
            .iter()
            .filter(|&&e| e < n)
            .map(|&e| s.edges().nth(e).unwrap().ring)
            .collect();
        let expect: Vec<Violation> = full
            .violations
            .iter()
            .filter(|v| {
                if v.kind.is_edge_pair() {
                    query.iter().any(|&e| v.involves_edge(e))
                } else {
                    rings.contains(&v.rings[0])
                }
            })
            .cloned()
            .collect();
        assert_eq!(
            check_edges(&s, &query, None),
            expect,
            "case {case}: {s:?} {query:?}"
        );
    }
}

/// The incremental nesting test (exact point-in-ring) agrees with the sweep's nesting.
#[test]
fn incremental_nesting_agrees_with_the_full_check() {
    let mut rng = SplitMix64(7);
    let mut changed = 0;
    for _ in 0..800 {
        // Squares about two centres with distinct sizes: nested or apart, never meeting.
        let make = |rng: &mut SplitMix64| -> Vec<Ring> {
            let mut sizes: Vec<f64> = (1..10).map(|h| h as f64).collect();
            (0..2 + rng.below(4))
                .map(|_| {
                    let h = sizes.swap_remove(rng.below(sizes.len()));
                    let c = if rng.below(2) == 0 { 0.0 } else { 30.0 };
                    Ring::closed(square(c - h, -h, 2.0 * h))
                })
                .collect()
        };
        let input = Shape::new(make(&mut rng));
        let Some(reference) = validate_polygon(&input).nesting else {
            continue;
        };
        // Move one ring somewhere else.
        let k = rng.below(input.rings.len());
        let mut out = input.clone();
        let (dx, dy) = (
            [0.0, 30.0, -30.0, 0.5][rng.below(4)],
            [0.0, 0.25, 20.0][rng.below(3)],
        );
        for p in &mut out.rings[k].points {
            *p += v(dx, dy);
        }
        let full = validate_polygon_against(&out, &reference);
        if validate_polygon(&out).nesting.is_none() {
            continue; // the move made rings meet
        }
        let base: usize = out.rings[..k].iter().map(|r| r.edge_count()).sum();
        let query: Vec<usize> = (base..base + 4).collect();
        assert_eq!(check_edges(&out, &query, Some(&reference)), full.violations);
        changed += usize::from(!full.is_valid());
    }
    assert!(changed > 200, "{changed}");
}

fn arb_shape() -> impl Strategy<Value = Shape> {
    let point = (0i8..5, 0i8..5).prop_map(|(x, y)| v(x as f64, y as f64));
    let ring = (prop::collection::vec(point, 1..9), any::<bool>(), 0u8..4).prop_map(
        |(pts, open, nudge)| {
            // Sometimes nudge one coordinate by an ulp: nearly degenerate.
            let mut pts = pts;
            if nudge == 0 {
                pts[0].x += f64::EPSILON * 4.0;
            }
            if open && pts.len() > 1 {
                Ring::open(pts)
            } else {
                Ring::closed(pts)
            }
        },
    );
    prop::collection::vec(ring, 1..4).prop_map(Shape::new)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn proptest_sweep_equals_oracle(s in arb_shape()) {
        let r = validate_polygon(&s);
        let (expect, nesting) = oracle::brute(&s);
        prop_assert_eq!(found(&r), expect);
        prop_assert_eq!(r.nesting.map(|n| n.parent), nesting);
    }

    #[test]
    fn proptest_result_does_not_depend_on_ring_start(s in arb_shape(), k in 0usize..8) {
        // Rotating where each closed ring starts renumbers but keeps validity.
        let rotated = Shape::new(s.rings.iter().map(|r| {
            let mut r = r.clone();
            if r.closed && !r.points.is_empty() {
                let n = r.points.len();
                r.points.rotate_left(k % n);
            }
            r
        }).collect());
        prop_assert_eq!(is_valid(&s), is_valid(&rotated));
    }
}
