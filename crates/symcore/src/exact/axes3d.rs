//! Candidate axes for the full 3D symmetry group (Algorithm 3b, and point sets without a
//! given axis): which lines through the centroid can be symmetry axes, found from one
//! small class of equivalent features.
//!
//! # Method
//! Every symmetry fixes the centroid and maps each *class* — features with equal
//! invariants (distance from the centroid; for a polyhedron also the kind: vertex with its
//! degree, face centroid with its size) — onto itself. Take the smallest class `A` (among
//! those at least a quarter of the largest radius out, so that its directions are
//! well-defined). Then the group `G` of the whole input is a subgroup of the symmetry group
//! of `A` alone, and
//! - if `A` lies on one line through the centroid (one point, or an antipodal pair), every
//!   symmetry maps that line to itself: it is the only candidate axis;
//! - otherwise `Sym(A)` is finite and is found exactly by *two-point frames*: fix two
//!   points `a₀, a₁ ∈ A` far from collinear; every symmetry maps them to a pair `(b₀, b₁)`
//!   of `A` at the same distance, and `(a₀, a₁, a₀ × a₁) ↦ (b₀, b₁, ±b₀ × b₁)` determines
//!   it (the sign is the determinant). Each candidate is matched against all of `A` (loose
//!   tolerance `6·tol`, since a map from two noisy points is off by a few `tol` at the
//!   rim), refitted to all its pairs (orthogonal Procrustes) and kept if every pair is
//!   within `2·tol`. The candidate axes are the lines of `Sym(A)`'s elements: rotation
//!   axes, mirror normals, rotoreflection axes.
//!
//! A finite subgroup of O(3) maps a line to itself for every element (axial groups), or is
//! one of the seven polyhedral groups with at most 120 elements; [`common_line`] tells which.
//!
//! # Complexity
//! Classes: O(n) expected (radius labels, see [`super::labels`], grouped by a hash). `Sym(A)` for `|A| = m`: O(m²)
//! pairs to find the `b₁` at the right distance, then O(m) per candidate: O(m²·d) for `d`
//! points of `A` at a given distance from a point (a handful). A symmetric input has a
//! class of at most |G| ≤ 120 points unless it is axial; large classes (more than
//! [`MAX_CLASS`] points, e.g. every vertex of a 1000-prism on one sphere) are first split by
//! each point's nearest-neighbour distance (a grid, O(n) expected), and if a class is still
//! large, the axis comes from the inertia tensor instead ([`inertia_line`]).

use super::group3d::{Lookup, OpKind, classify, rectify, table};
use super::labels::linear_labels;
use crate::approx::linalg::{best_orthogonal, outer, sym_eigen};
use glam::{DMat3, DVec3};

/// Classes larger than this are split further or handled through the inertia tensor.
pub const MAX_CLASS: usize = 1024;

/// The features of `pts` (centred) with invariant `keys` grouped into classes of equal key
/// and equal radius (single linkage on the radius, gap `2·tol`); features within `tol/2`
/// of the centre are left out. Classes are in a deterministic order.
pub fn classes(pts: &[DVec3], keys: &[u64], tol: f64) -> Vec<Vec<u32>> {
    let radii: Vec<f64> = pts.iter().map(|p| p.length()).collect();
    let labels = linear_labels(&radii, 2.0 * tol);
    group_by_key(
        (0..pts.len())
            .filter(|&i| radii[i] > 0.5 * tol)
            .map(|i| ((keys[i], labels[i]), i as u32)),
    )
}

/// Indices grouped by key: groups in key order, indices in input order within. O(n)
/// expected (a hash of the keys) plus a sort of the distinct keys only.
pub fn group_by_key<K: std::hash::Hash + Ord + Copy>(
    items: impl Iterator<Item = (K, u32)>,
) -> Vec<Vec<u32>> {
    let mut slot: std::collections::HashMap<K, usize> = std::collections::HashMap::new();
    let mut groups: Vec<(K, Vec<u32>)> = Vec::new();
    for (k, i) in items {
        let g = *slot.entry(k).or_insert_with(|| {
            groups.push((k, Vec::new()));
            groups.len() - 1
        });
        groups[g].1.push(i);
    }
    groups.sort_unstable_by_key(|g| g.0);
    groups.into_iter().map(|(_, g)| g).collect()
}

/// The class to propose axes from: the smallest among those at least `R/4` from the
/// centre (any class if none is), ties to the larger radius, then to the earlier class.
pub fn reference_class(pts: &[DVec3], classes: &[Vec<u32>]) -> Option<usize> {
    let radius = |c: &Vec<u32>| pts[c[0] as usize].length();
    let r_max = classes.iter().map(radius).fold(0.0, f64::max);
    let pick = |far: bool| {
        (0..classes.len())
            .filter(|&c| !far || radius(&classes[c]) >= 0.25 * r_max)
            .min_by(|&a, &b| {
                classes[a]
                    .len()
                    .cmp(&classes[b].len())
                    .then(radius(&classes[b]).total_cmp(&radius(&classes[a])))
                    .then(a.cmp(&b))
            })
    };
    pick(true).or_else(|| pick(false))
}

/// Each point's distance to its nearest other point (the same for points a symmetry
/// maps onto each other), by growing grid queries.
pub fn nearest_distances(pts: &[DVec3], tol: f64) -> Vec<f64> {
    let look = Lookup::new(pts, tol);
    pts.iter()
        .enumerate()
        .map(|(i, &p)| {
            let mut r = 4.0 * tol.max(1e-300);
            loop {
                let mut best = f64::INFINITY;
                look.visit(p, r, |j| {
                    if j as usize != i {
                        best = best.min(pts[j as usize].distance(p));
                    }
                });
                if best <= r || !r.is_finite() {
                    return best;
                }
                r *= 2.0;
            }
        })
        .collect()
}

/// What the symmetries of one class say.
#[derive(Clone, Debug, PartialEq)]
pub enum ClassSym {
    /// The class lies on one line through the centre: every symmetry maps this line (a
    /// unit vector) to itself. `fixed`: the class is one point, so the direction is fixed
    /// too (no symmetry reverses it).
    Line {
        /// Unit direction.
        dir: DVec3,
        /// Whether the class is a single point.
        fixed: bool,
    },
    /// The symmetry group of the class (identity first), within the tolerance.
    Finite(Vec<DMat3>),
}

/// The symmetries of the class `a` (centred points at about one radius) within `tol`, by
/// two-point frames (module docs).
pub fn class_symmetries(a: &[DVec3], tol: f64) -> ClassSym {
    let m = a.len();
    let Some(i0) = (0..m).max_by(|&i, &j| a[i].length().total_cmp(&a[j].length()).then(j.cmp(&i)))
    else {
        return ClassSym::Finite(vec![DMat3::IDENTITY]);
    };
    let a0 = a[i0];
    let sine = |p: DVec3| a0.cross(p).length() / (a0.length() * p.length()).max(1e-300);
    let i1 = (0..m).max_by(|&i, &j| sine(a[i]).total_cmp(&sine(a[j])).then(j.cmp(&i)));
    let i1 = match i1 {
        // Collinear with the centre within the tolerance at the class's radius.
        Some(i) if sine(a[i]) * a[i].length() > 2.0 * tol => i,
        _ => {
            return ClassSym::Line {
                dir: a0.normalize(),
                fixed: m == 1,
            };
        }
    };
    let a1 = a[i1];
    let frame = |p: DVec3, q: DVec3, sign: f64| {
        // Columns x, ±n, x × n: determinant ±1.
        let x = p.normalize();
        let n = p.cross(q).normalize();
        DMat3::from_cols(x, n * sign, x.cross(n))
    };
    let fa = frame(a0, a1, 1.0);
    let d01 = a0.distance(a1);
    let loose = 6.0 * tol;
    let look = Lookup::new(a, loose);
    let planar_normal = plane_normal(a, tol);
    let mut found: Vec<DMat3> = Vec::new();
    let mut pairs: Vec<u32> = vec![0; m];
    let mut hit = vec![false; m];
    for (j0, &b0) in a.iter().enumerate() {
        if (b0.length() - a0.length()).abs() > 2.0 * tol {
            continue;
        }
        for (j1, &b1) in a.iter().enumerate() {
            if j1 == j0
                || (b0.distance(b1) - d01).abs() > 2.0 * loose
                || (b1.length() - a1.length()).abs() > 2.0 * tol
                || b0.cross(b1).length() <= 1e-12 * b0.length_squared()
            {
                continue;
            }
            for det in [1.0, -1.0] {
                let guess = frame(b0, b1, det) * fa.transpose();
                if found.iter().any(|f| close(*f, guess, 0.1)) {
                    continue;
                }
                // Match every point of the class, bijectively.
                hit.iter_mut().for_each(|h| *h = false);
                let ok = a.iter().zip(pairs.iter_mut()).all(|(&p, slot)| {
                    match look.nearest_within(guess * p, loose) {
                        Some(j) if !std::mem::replace(&mut hit[j as usize], true) => {
                            *slot = j;
                            true
                        }
                        _ => false,
                    }
                });
                if !ok {
                    continue;
                }
                let Some(fit) = refit(a, &pairs, det, planar_normal) else {
                    continue;
                };
                let within = a
                    .iter()
                    .zip(&pairs)
                    .all(|(&p, &j)| (fit * p).distance(a[j as usize]) <= 2.0 * tol);
                if within && !found.iter().any(|f| close(*f, fit, 1e-3)) {
                    found.push(fit);
                }
            }
        }
    }
    // Identity first (it is always found: b₀ = a₀, b₁ = a₁, det +1).
    if let Some(i) = found.iter().position(|f| close(*f, DMat3::IDENTITY, 1e-3)) {
        found.swap(0, i);
        found[0] = DMat3::IDENTITY;
    } else {
        found.insert(0, DMat3::IDENTITY);
    }
    // The fitted maps are a group up to their noise: made exact, their axes and kinds are
    // exact too (a fitted inversion is not a rotoreflection by π − 10⁻⁷ about a random
    // axis). Not a group (a spurious near-symmetry): kept as fitted.
    if let Some(t) = table(&found, 1e-3) {
        found = rectify(&found, &t);
    }
    ClassSym::Finite(found)
}

/// Whether two matrices agree entry by entry within `tol`.
pub fn close(a: DMat3, b: DMat3, tol: f64) -> bool {
    (a - b).abs().to_cols_array().iter().all(|&x| x <= tol)
}

/// The normal of the plane through the centre containing all of `a` (within `tol`), if
/// there is one.
fn plane_normal(a: &[DVec3], tol: f64) -> Option<DVec3> {
    let cov = a.iter().fold(DMat3::ZERO, |s, &p| s + outer(p, p));
    let (_, v) = sym_eigen(cov);
    let n = v.z_axis;
    a.iter().all(|p| p.dot(n).abs() <= tol).then_some(n)
}

/// The orthogonal map of determinant `det` that best sends `a[i]` to `a[pairs[i]]`.
fn refit(a: &[DVec3], pairs: &[u32], det: f64, planar_normal: Option<DVec3>) -> Option<DMat3> {
    let h = a
        .iter()
        .zip(pairs)
        .fold(DMat3::ZERO, |s, (&p, &j)| s + outer(a[j as usize], p));
    let q = best_orthogonal(h);
    if q.determinant() * det > 0.0 {
        return Some(q);
    }
    // Planar data fits a map and its composition with the plane's mirror equally well.
    planar_normal.map(|n| q * (DMat3::IDENTITY - outer(n, n) * 2.0))
}

/// The line of an element: rotation or rotoreflection axis, mirror normal (`None` for
/// the identity and the inversion).
pub fn element_line(m: DMat3) -> Option<DVec3> {
    let op = classify(m);
    match op.kind {
        OpKind::Identity | OpKind::Inversion => None,
        _ => Some(op.axis),
    }
}

/// A line (unit vector) every element maps to itself, if there is one: the group is then
/// axial about it. Lines of elements of high order are tried first.
pub fn common_line(elems: &[DMat3]) -> Option<DVec3> {
    let mut lines: Vec<(usize, DVec3)> = elems
        .iter()
        .filter_map(|&m| {
            let op = classify(m);
            let ord = match op.kind {
                OpKind::Identity | OpKind::Inversion => return None,
                OpKind::Mirror => 2,
                _ => super::group3d::angle_order(op.angle, elems.len()),
            };
            Some((ord, op.axis))
        })
        .collect();
    lines.sort_by_key(|l| std::cmp::Reverse(l.0));
    let fixed = |l: DVec3| elems.iter().all(|&m| (m * l).dot(l).abs() > 1.0 - 1e-4);
    if lines.is_empty() {
        return Some(DVec3::Z);
    }
    let mut tried: Vec<DVec3> = Vec::new();
    for &(_, l) in &lines {
        if tried.iter().any(|t| t.dot(l).abs() > 1.0 - 1e-4) {
            continue;
        }
        tried.push(l);
        if fixed(l) {
            return Some(l);
        }
    }
    None
}

/// An axis from the inertia of the points (centred), for inputs without a small class:
/// the eigenvector of a second moment distinct from the other two (every symmetry maps
/// it to ± itself), when one is distinct by more than `10·eps` of the largest — more than
/// a perturbation of `eps·R` per point can make (≤ 6·eps). Refined by [`refine_axis`].
/// `None` when all three moments agree (the polyhedral groups, or an accident).
pub fn inertia_line(pts: &[DVec3], tol: f64, eps: f64) -> Option<DVec3> {
    let cov = pts.iter().fold(DMat3::ZERO, |s, &p| s + outer(p, p));
    let (vals, v) = sym_eigen(cov);
    let top = vals[0].max(1e-300);
    let g12 = (vals[0] - vals[1]) / top;
    let g23 = (vals[1] - vals[2]) / top;
    let gap = 10.0 * eps;
    let u = if g12 >= g23 && g12 > gap {
        v.x_axis
    } else if g23 > gap {
        v.z_axis
    } else {
        return None;
    };
    Some(refine_axis(pts, u, tol))
}

/// Refines an approximate symmetry axis: the points are split into rings of equal height
/// and radius about it (gap `2·tol`), and the axis becomes the average normal of the rings
/// that span a plane (a ring of a rotation lies in a plane perpendicular to its axis).
pub fn refine_axis(pts: &[DVec3], u0: DVec3, tol: f64) -> DVec3 {
    let mut u = u0.normalize();
    for _ in 0..2 {
        let z: Vec<f64> = pts.iter().map(|p| p.dot(u)).collect();
        let r: Vec<f64> = pts
            .iter()
            .zip(&z)
            .map(|(p, &z)| (*p - u * z).length())
            .collect();
        let zl = linear_labels(&z, 2.0 * tol);
        let rl = linear_labels(&r, 2.0 * tol);
        let mut ids: Vec<(u32, u32, u32)> = (0..pts.len())
            .filter(|&i| r[i] > tol)
            .map(|i| (zl[i], rl[i], i as u32))
            .collect();
        ids.sort_unstable();
        let mut acc = DMat3::ZERO;
        let mut any = false;
        for ring in ids.chunk_by(|a, b| (a.0, a.1) == (b.0, b.1)) {
            if ring.len() < 3 {
                continue;
            }
            let c = ring.iter().map(|t| pts[t.2 as usize]).sum::<DVec3>() / ring.len() as f64;
            let cov = ring.iter().fold(DMat3::ZERO, |s, t| {
                let d = pts[t.2 as usize] - c;
                s + outer(d, d)
            });
            let (vals, v) = sym_eigen(cov);
            if vals[1] > 100.0 * vals[2].max(0.0) {
                let mut n = v.z_axis;
                if n.dot(u) < 0.0 {
                    n = -n;
                }
                acc += outer(n, n) * ring.len() as f64;
                any = true;
            }
        }
        if !any {
            break;
        }
        let (_, v) = sym_eigen(acc);
        u = if v.x_axis.dot(u) < 0.0 {
            -v.x_axis
        } else {
            v.x_axis
        };
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::group3d::{rotation, schoenflies};
    use std::f64::consts::{PI, TAU};

    fn name(els: &[DMat3]) -> String {
        schoenflies(&els.iter().map(|&m| classify(m)).collect::<Vec<_>>())
    }

    fn icosahedron() -> Vec<DVec3> {
        let p = (1.0 + 5f64.sqrt()) / 2.0;
        let mut v = Vec::new();
        for s1 in [-1.0, 1.0] {
            for s2 in [-1.0, 1.0] {
                v.push(DVec3::new(0.0, s1, s2 * p));
                v.push(DVec3::new(s1, s2 * p, 0.0));
                v.push(DVec3::new(s2 * p, 0.0, s1));
            }
        }
        v
    }

    #[test]
    fn symmetries_of_classes() {
        let q = rotation(DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7);
        let ico: Vec<DVec3> = icosahedron().into_iter().map(|p| q * p * 2.0).collect();
        let ClassSym::Finite(els) = class_symmetries(&ico, 1e-6) else {
            panic!()
        };
        assert_eq!((els.len(), name(&els).as_str()), (120, "Ih"));
        assert!(common_line(&els).is_none());
        // A chiral twist: the orbit of a generic point under the rotations only.
        let rot: Vec<DMat3> = els
            .iter()
            .copied()
            .filter(|m| m.determinant() > 0.0)
            .collect();
        let x = DVec3::new(0.3, 0.1, 0.9);
        let orbit: Vec<DVec3> = rot.iter().map(|m| *m * x).collect();
        let ClassSym::Finite(els) = class_symmetries(&orbit, 1e-6) else {
            panic!()
        };
        assert_eq!(name(&els), "I");
        // A regular pentagon in a plane through the centre: D5h (planar fit of the dets).
        let pent: Vec<DVec3> = (0..5)
            .map(|i| {
                q * DVec3::new(
                    (TAU * i as f64 / 5.0).cos(),
                    (TAU * i as f64 / 5.0).sin(),
                    0.0,
                )
            })
            .collect();
        let ClassSym::Finite(els) = class_symmetries(&pent, 1e-6) else {
            panic!()
        };
        assert_eq!(name(&els), "D5h");
        let axis = common_line(&els).unwrap();
        assert!((q * DVec3::Z).dot(axis).abs() > 1.0 - 1e-9);
        // One point; an antipodal pair; two points at an angle: C2v.
        assert!(matches!(
            class_symmetries(&[DVec3::X], 1e-6),
            ClassSym::Line { fixed: true, .. }
        ));
        assert!(matches!(
            class_symmetries(&[DVec3::X, -DVec3::X], 1e-6),
            ClassSym::Line { fixed: false, .. }
        ));
        let ClassSym::Finite(els) = class_symmetries(&[DVec3::X, DVec3::Y], 1e-6) else {
            panic!()
        };
        assert_eq!(name(&els), "C2v");
        // Noise within the tolerance keeps the group.
        let noisy: Vec<DVec3> = ico
            .iter()
            .enumerate()
            .map(|(i, p)| *p + DVec3::new((i as f64).sin(), (2.0 * i as f64).cos(), 0.5) * 2e-4)
            .collect();
        let ClassSym::Finite(els) = class_symmetries(&noisy, 1e-3) else {
            panic!()
        };
        assert_eq!(name(&els), "Ih");
    }

    #[test]
    fn classes_inertia_and_refinement() {
        let pts = vec![DVec3::X, -DVec3::X, DVec3::Y * 2.0, DVec3::ZERO, DVec3::Z];
        let c = classes(&pts, &[0, 0, 0, 0, 1], 1e-3);
        assert_eq!(c, vec![vec![0, 1], vec![2], vec![4]]);
        assert_eq!(reference_class(&pts, &c), Some(1));
        // A square antiprism: unique C4 axis, refined from a tilted guess.
        let q = rotation(DVec3::new(1.0, 2.0, 0.5).normalize(), 1.1);
        let mut ap = Vec::new();
        for i in 0..4 {
            let a = i as f64 * PI / 2.0;
            ap.push(q * DVec3::new(a.cos(), a.sin(), 0.4));
            ap.push(q * DVec3::new((a + PI / 4.0).cos(), (a + PI / 4.0).sin(), -0.4));
        }
        let u = inertia_line(&ap, 1e-4, 1e-4).unwrap();
        assert!(u.dot(q * DVec3::Z).abs() > 1.0 - 1e-12);
        let tilted = (q * DVec3::Z + q * DVec3::X * 1e-4).normalize();
        let r = refine_axis(&ap, tilted, 1e-3);
        assert!(
            r.dot(q * DVec3::Z).abs() > 1.0 - 1e-12,
            "{}",
            r.dot(q * DVec3::Z)
        );
        let cube: Vec<DVec3> = (0..8)
            .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64) - 0.5)
            .collect();
        assert!(inertia_line(&cube, 1e-4, 1e-4).is_none());
        let d = nearest_distances(&cube, 1e-3);
        assert!(d.iter().all(|x| (x - 1.0).abs() < 1e-12));
    }
}
