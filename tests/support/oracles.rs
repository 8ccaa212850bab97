//! Brute-force oracles: the answer by enumeration on small inputs, straight from the
//! definition. Each says what it is independent of: an oracle that shares the checked
//! code's assumption cannot catch that assumption's bug.

use glam::{DMat3, DVec2, DVec3};
use std::collections::HashSet;
use symcore::Shape;
use symcore::miqp::{LinearConstraint, Problem, Qp, QpOptions, QpStatus, Sense};

/// The number of permutations π of `pts` with `|d(pᵢ, pⱼ) − d(p_π(i), p_π(j))| ≤ eps` for
/// all i, j: the approximate detector's definition of a symmetry, by enumeration (with
/// pruning on the pairs fixed so far, which drops no permutation).
///
/// Independent of both detectors: no centroid, no isometry fit, no reference points, no
/// signatures or rings, no nearest-neighbour search — only pair distances. It counts
/// permutations, not distinct isometries (the same wherever no two points lie within
/// `eps` of each other).
pub fn distance_preserving_permutations(pts: &[DVec3], eps: f64) -> usize {
    fn rec(k: usize, perm: &mut Vec<usize>, used: &mut [bool], pts: &[DVec3], eps: f64) -> usize {
        if k == pts.len() {
            return 1;
        }
        let mut total = 0;
        for j in 0..pts.len() {
            if used[j] {
                continue;
            }
            let ok = (0..k)
                .all(|i| (pts[i].distance(pts[k]) - pts[perm[i]].distance(pts[j])).abs() <= eps);
            if ok {
                used[j] = true;
                perm.push(j);
                total += rec(k + 1, perm, used, pts, eps);
                perm.pop();
                used[j] = false;
            }
        }
        total
    }
    rec(0, &mut Vec::new(), &mut vec![false; pts.len()], pts, eps)
}

/// The pairs `[e, f]` (edge ids, `e < f`) of non-adjacent edges that cross properly (each
/// edge's endpoints strictly on opposite sides of the other's line), over all pairs.
///
/// Independent of `symcore::self_intersections`: no sweep line, no event order, no
/// tolerance — the orientation signs of the four triangles of every pair.
pub fn proper_crossings(shape: &Shape) -> Vec<[u64; 2]> {
    let edges: Vec<_> = shape.edges().collect();
    let orient = |a: DVec2, b: DVec2, c: DVec2| (b - a).perp_dot(c - a).signum();
    let mut out = Vec::new();
    for (i, e) in edges.iter().enumerate() {
        for f in &edges[i + 1..] {
            let adjacent = e.end == f.start || f.end == e.start;
            if !adjacent
                && orient(e.a, e.b, f.a) * orient(e.a, e.b, f.b) < 0.0
                && orient(f.a, f.b, e.a) * orient(f.a, f.b, e.b) < 0.0
            {
                out.push([e.id as u64, f.id as u64]);
            }
        }
    }
    out
}

/// The optimum of a MIQP by enumerating every binary assignment: for each z satisfying the
/// binary constraints, the continuous QP with the indicators of the ones enforced and the
/// mixed constraints with z plugged in; `None` when no assignment is feasible.
///
/// Independent of the branch-and-bound (no relaxation, bound, branching or pruning); it
/// shares only the dense QP solver, which `miqp::qp`'s unit tests check against a brute
/// force over active sets.
pub fn miqp_by_enumeration(p: &Problem) -> Option<f64> {
    let mut best: Option<f64> = None;
    for mask in 0u32..(1 << p.m) {
        let z: Vec<bool> = (0..p.m).map(|k| mask >> k & 1 == 1).collect();
        let zf: Vec<f64> = z.iter().map(|&b| f64::from(u8::from(b))).collect();
        let ok = p.binary_linear.iter().all(|c| {
            let lhs: f64 =
                c.z.iter()
                    .enumerate()
                    .map(|(i, &k)| c.coef_at(i) * zf[k])
                    .sum();
            match c.sense {
                Sense::Le => lhs <= c.b + 1e-9,
                Sense::Eq => (lhs - c.b).abs() <= 1e-9,
            }
        });
        if !ok {
            continue;
        }
        let mut cons: Vec<LinearConstraint> = p.linear.clone();
        for ind in &p.indicators {
            if z[ind.z] {
                cons.push(LinearConstraint {
                    a: ind.a.clone(),
                    sense: ind.sense,
                    b: ind.b,
                });
            }
        }
        for mc in &p.mixed {
            let dz: f64 = mc.d.iter().zip(&zf).map(|(a, b)| a * b).sum();
            cons.push(LinearConstraint {
                a: mc.a.clone(),
                sense: mc.sense,
                b: mc.b - dz,
            });
        }
        let qp = Qp {
            n: p.n,
            h: p.h.clone(),
            g: p.g.clone(),
            constraints: cons,
            lower: p.lower.clone(),
            upper: p.upper.clone(),
        };
        let s = qp.solve(&QpOptions::default(), None).expect("valid QP");
        match s.status {
            QpStatus::Optimal => {
                let zc: f64 = (0..p.m).filter(|&k| z[k]).map(|k| p.c[k]).sum();
                let v = s.objective + zc + p.constant;
                best = Some(best.map_or(v, |b: f64| b.min(v)));
            }
            QpStatus::Infeasible => {}
            other => panic!("enumeration QP ended {other:?}"),
        }
    }
    best
}

/// Canonical form of a face as an unoriented cycle.
fn canonical_cycle(face: &[usize]) -> Vec<usize> {
    let l = face.len();
    let mut best: Option<Vec<usize>> = None;
    for dir in [false, true] {
        for s in 0..l {
            let c: Vec<usize> = (0..l)
                .map(|t| {
                    if dir {
                        face[(s + l - t) % l]
                    } else {
                        face[(s + t) % l]
                    }
                })
                .collect();
            if best.as_ref().is_none_or(|b| c < *b) {
                best = Some(c);
            }
        }
    }
    best.unwrap_or_default()
}

/// Permutations of `0..n` (Heap's algorithm) passed to `f`.
fn each_permutation(n: usize, mut f: impl FnMut(&[usize])) {
    let mut a: Vec<usize> = (0..n).collect();
    let mut c = vec![0usize; n];
    f(&a);
    let mut i = 0;
    while i < n {
        if c[i] < i {
            if i % 2 == 0 {
                a.swap(0, i);
            } else {
                a.swap(c[i], i);
            }
            f(&a);
            c[i] += 1;
            i = 0;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
}

/// Every vertex permutation π of `points` that maps each face (if `faces` are given) onto a
/// face, as unoriented cycles, and is realised by an isometry fixing the centroid: the
/// linear map taking three independent centred points to their images must be orthogonal
/// and move every point within `eps · R` of its partner (R: the largest distance from the
/// centroid). Enumerates all `n!` permutations (Heap's algorithm): for n ≤ 8.
///
/// Independent of the exact 3D detector: no axis proposal, no surface cycles or encodings,
/// no classes by invariants, no nearest-point search — the group straight from its
/// definition. It does not assume the group is generated by anything, nor that faces are
/// oriented.
pub fn face_preserving_isometries(
    points: &[DVec3],
    faces: Option<&[Vec<usize>]>,
    eps: f64,
) -> HashSet<Vec<usize>> {
    let n = points.len();
    let c = points.iter().copied().sum::<DVec3>() / n as f64;
    let p: Vec<DVec3> = points.iter().map(|&x| x - c).collect();
    let tol = eps * p.iter().map(|x| x.length()).fold(0.0, f64::max);
    let mut basis = (0, 1, 2, 0.0f64);
    for a in 0..n {
        for b in a + 1..n {
            for d in b + 1..n {
                let det = DMat3::from_cols(p[a], p[b], p[d]).determinant().abs();
                if det > basis.3 {
                    basis = (a, b, d, det);
                }
            }
        }
    }
    let (a, b, d, _) = basis;
    let pinv = DMat3::from_cols(p[a], p[b], p[d]).inverse();
    let face_set: Option<HashSet<Vec<usize>>> =
        faces.map(|fs| fs.iter().map(|f| canonical_cycle(f)).collect());
    let mut out = HashSet::new();
    each_permutation(n, |perm| {
        if let (Some(fs), Some(set)) = (faces, &face_set)
            && !fs.iter().all(|f| {
                set.contains(&canonical_cycle(
                    &f.iter().map(|&v| perm[v]).collect::<Vec<_>>(),
                ))
            })
        {
            return;
        }
        let m = DMat3::from_cols(p[perm[a]], p[perm[b]], p[perm[d]]) * pinv;
        // Orthogonal up to the rounding of the three points (6 digits: ~10⁻⁴ here).
        let e = m.transpose() * m - DMat3::IDENTITY;
        if e.to_cols_array().iter().any(|x| x.abs() > 4.0 * eps) {
            return;
        }
        if (0..n).all(|i| (m * p[i]).distance(p[perm[i]]) <= tol) {
            out.insert(perm.to_vec());
        }
    });
    out
}
