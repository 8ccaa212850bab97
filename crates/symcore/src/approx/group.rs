//! Group structure of the symmetries found: closure, the multiplication table, and names.
//!
//! 2D groups are named `Cn` (rotations only) or `Dn` (with reflections, order 2n). 3D groups
//! get their Schoenflies symbol from their operations: the rotation axes and their orders,
//! the mirror planes, the inversion and the rotoreflections (`C1 Cs Ci Cn Cnv Cnh Sn Dn
//! Dnh Dnd T Td Th O Oh I Ih`). A planar set seen in 3D also has the reflection in its own
//! plane, which induces the identity permutation; [`name_planar`] adds it. Collinear sets
//! have every rotation about their line and get the linear groups `C∞v` and `D∞h`
//! ([`name_linear`]), a single point the whole orthogonal group `Kh` ([`POINT_3D`]).
//!
//! This is the one Schoenflies naming of approximate symmetry (fitted, noisy maps); the
//! exact 3D detector names its exactly closed groups itself.

use glam::{DMat3, DVec3};
use serde::Serialize;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// Angle (radians) within which two rotation axes count as one: fitted maps of noisy sets
/// are accurate to about the noise over the radius, a few degrees at worst.
pub const AXIS_TOL_RAD: f64 = 0.15;

/// The group facts reported for a grouping.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupInfo {
    /// `Cn`/`Dn` for 2D sets (`D1`/`D2` when collinear, `D∞` for one point), the
    /// Schoenflies symbol for 3D ones (`C∞v`, `D∞h`, `Kh` for the degenerate ones).
    pub name: String,
    /// Number of symmetries the points tell apart (distinct approximate isometries).
    pub order: usize,
    /// Schoenflies symbol of the set as a 3D point set (2D sets embedded at z = 0).
    pub point_group_3d: String,
    /// Number of 3D operations (twice `order` for planar sets: the plane's own mirror);
    /// `None` (JSON `null`) for the infinite groups `C∞v`, `D∞h` and `Kh`.
    pub order_3d: Option<usize>,
    /// Proper 3D operations (rotations); `None` when infinite.
    pub proper: Option<usize>,
    /// Improper 3D operations (reflections, inversion, rotoreflections); `None` when
    /// infinite.
    pub improper: Option<usize>,
}

/// The 3D point group of a single point (all of O(3)).
pub const POINT_3D: &str = "Kh";

/// The 2D point group of a single point (all of O(2)).
pub const POINT_2D: &str = "D∞";

/// Names for a collinear set, `(2D, 3D)`: with a symmetry that reverses its line `D2` and
/// `D∞h`, else `D1` and `C∞v` (in 2D the line's own reflection, in 3D every rotation about
/// the line and every plane through it, fix every point).
pub fn name_linear(reverses: bool) -> (&'static str, &'static str) {
    if reverses {
        ("D2", "D∞h")
    } else {
        ("D1", "C∞v")
    }
}

/// A fast, deterministic hash for permutations (SipHash, the default, dominated closure
/// checks and the search's table of tried permutations; no adversary chooses these keys).
#[derive(Default)]
pub struct FxHasher(u64);

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut w = [0u8; 8];
            w.copy_from_slice(c);
            self.write_u64(u64::from_le_bytes(w));
        }
        let rest = chunks.remainder();
        if !rest.is_empty() {
            let mut w = [0u8; 8];
            w[..rest.len()].copy_from_slice(rest);
            self.write_u64(u64::from_le_bytes(w));
        }
    }

    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x517c_c1b7_2722_0a95);
    }

    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }

    fn write_u128(&mut self, x: u128) {
        self.write_u64(x as u64);
        self.write_u64((x >> 64) as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

/// `table[a * k + b]` = index of `perms[a] ∘ perms[b]` (apply b, then a), or `None` if some
/// product is not in the set (the set is not a group).
///
/// The closure check ([`is_group`]) grows the group from the identity by generators and
/// records how it reached every element, `h = g ∘ x` for a generator `g` and an element `x`
/// reached before `h`, and every generator's products `g ∘ c`. Row `h` of the table is
/// then row `x` read through `g`'s products (`h ∘ b = g ∘ (x ∘ b)`): `O(k g m)` work for the
/// closure and one indexed read per table entry, instead of a lookup per entry.
pub fn compose_table(perms: &[&[u32]]) -> Option<Vec<usize>> {
    let c = Closure::of(perms)?;
    let k = perms.len();
    let mut table = vec![0usize; k * k];
    for (b, slot) in table[c.identity * k..(c.identity + 1) * k]
        .iter_mut()
        .enumerate()
    {
        *slot = b;
    }
    for &(h, g, x) in &c.reached {
        let left = &c.left[g];
        for b in 0..k {
            table[h * k + b] = left[table[x * k + b]];
        }
    }
    Some(table)
}

/// Whether `perms` (distinct, all of one length) form a group, without the whole table:
/// the subgroup generated so far is closed under left multiplication by its generators,
/// and every permutation not yet in it becomes a generator. A product outside the set
/// answers `false` at once. Work `O(k · g · m)` for `k` permutations of `m` points and
/// `g ≤ log₂ k` generators (each element times each generator once).
pub fn is_group(perms: &[&[u32]]) -> bool {
    Closure::of(perms).is_some()
}

/// A permutation as a hash key that hashes only its first [`KEY_PREFIX`] images (equality
/// still compares all of them): distinct elements of a group rarely agree on so many, and
/// hashing a whole permutation of a large set cost more than composing it.
#[derive(PartialEq, Eq)]
struct PermKey<'a>(&'a [u32]);

/// Images hashed by [`PermKey`].
const KEY_PREFIX: usize = 8;

impl std::hash::Hash for PermKey<'_> {
    fn hash<H: Hasher>(&self, h: &mut H) {
        self.0[..KEY_PREFIX.min(self.0.len())].hash(h);
    }
}

/// How [`is_group`] generated a group from its permutations.
struct Closure {
    /// Index of the identity.
    identity: usize,
    /// Every element but the identity as `(h, g, x)`: `perms[h] = perms[gens[g]] ∘
    /// perms[x]`, in the order reached (so `x` is the identity or reached earlier).
    reached: Vec<(usize, usize, usize)>,
    /// Per generator `g`, `left[g][c]` = index of `perms[gens[g]] ∘ perms[c]`.
    left: Vec<Vec<usize>>,
}

impl Closure {
    /// The closure of `perms`, or `None` if they are not a group.
    fn of(perms: &[&[u32]]) -> Option<Self> {
        let k = perms.len();
        let m = perms.first()?.len();
        let index: HashMap<PermKey<'_>, usize, BuildHasherDefault<FxHasher>> = perms
            .iter()
            .enumerate()
            .map(|(i, p)| (PermKey(p), i))
            .collect();
        if index.len() != k || perms.iter().any(|p| p.len() != m) {
            return None;
        }
        let id: Vec<u32> = (0..m as u32).collect();
        let &e = index.get(&PermKey(&id))?;
        let mut in_h = vec![false; k];
        in_h[e] = true;
        let mut h = vec![e];
        let mut gens: Vec<usize> = Vec::new();
        let mut left: Vec<Vec<usize>> = Vec::new();
        let mut reached = Vec::with_capacity(k.saturating_sub(1));
        let mut buf = vec![0u32; m];
        // How many generators have acted on each element so far: each product is taken once.
        let mut applied = vec![0usize; k];
        for s in 0..k {
            if in_h[s] {
                continue;
            }
            gens.push(s);
            left.push(vec![usize::MAX; k]);
            // Close again from the start: the new generator must act on every element, the
            // older ones only on the elements it brings in.
            let mut i = 0;
            while i < h.len() {
                let x = h[i];
                let from = std::mem::replace(&mut applied[x], gens.len());
                for (gi, &g) in gens.iter().enumerate().skip(from) {
                    let pg = perms[g];
                    for (slot, &xi) in buf.iter_mut().zip(perms[x].iter()) {
                        *slot = pg[xi as usize];
                    }
                    let &y = index.get(&PermKey(&buf))?;
                    left[gi][x] = y;
                    if !in_h[y] {
                        in_h[y] = true;
                        h.push(y);
                        reached.push((y, gi, x));
                    }
                }
                i += 1;
            }
        }
        Some(Self {
            identity: e,
            reached,
            left,
        })
    }
}

/// Kinds of 3D operations.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Identity,
    /// Rotation about an axis by an angle in (0, π].
    Rotation(DVec3),
    Inversion,
    /// Reflection in a plane with this normal.
    Mirror(DVec3),
    /// Rotoreflection about this axis.
    Rotoreflection(DVec3),
}

/// Rotation angle in `[0, π]` of a rotation matrix.
fn angle(q: DMat3) -> f64 {
    ((q.x_axis.x + q.y_axis.y + q.z_axis.z - 1.0) / 2.0)
        .clamp(-1.0, 1.0)
        .acos()
}

fn rotation_axis(q: DMat3, tol: f64) -> Option<DVec3> {
    let cos = angle(q).cos();
    if angle(q) < tol {
        return None;
    }
    // The symmetric part minus cos·I is (1 − cos) a aᵀ: its largest column is along a.
    let s = (q + q.transpose()) * 0.5 - DMat3::from_diagonal(DVec3::splat(cos));
    let cols = [s.x_axis, s.y_axis, s.z_axis];
    let best = cols
        .iter()
        .copied()
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap_or(DVec3::Z);
    Some(best.normalize_or_zero())
}

fn classify(q: DMat3, tol: f64) -> Op {
    if q.determinant() > 0.0 {
        match rotation_axis(q, tol) {
            None => Op::Identity,
            Some(a) => Op::Rotation(a),
        }
    } else {
        let r = -q;
        match rotation_axis(r, tol) {
            None => Op::Inversion,
            Some(a) => {
                if angle(r) > std::f64::consts::PI - tol {
                    Op::Mirror(a)
                } else {
                    Op::Rotoreflection(a)
                }
            }
        }
    }
}

/// The angle within which two axes count as one. Distinct axes of a group whose smallest
/// rotation is by `2π/n` are at least `π/n` apart (the C2 axes of Dn), so the tolerance is a
/// quarter of the smallest rotation angle, capped by [`AXIS_TOL_RAD`] for noisy maps.
fn axis_tolerance(ops: &[DMat3]) -> f64 {
    // The identity is the proper map nearest I; the smallest angle among the others.
    let proper: Vec<f64> = ops
        .iter()
        .filter(|q| q.determinant() > 0.0)
        .map(|&q| angle(q))
        .collect();
    let id = proper
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|e| e.0);
    let smallest = proper
        .iter()
        .enumerate()
        .filter(|e| Some(e.0) != id)
        .map(|e| *e.1)
        .fold(std::f64::consts::PI, f64::min);
    AXIS_TOL_RAD.min(0.25 * smallest)
}

fn parallel(a: DVec3, b: DVec3, tol: f64) -> bool {
    a.dot(b).abs() > tol.cos()
}

fn perpendicular(a: DVec3, b: DVec3, tol: f64) -> bool {
    a.dot(b).abs() < tol.sin()
}

/// Schoenflies symbol of a set of 3D orthogonal maps (assumed to be a point group).
pub fn schoenflies(ops: &[DMat3]) -> String {
    let tol = axis_tolerance(ops);
    let ops: Vec<Op> = ops.iter().map(|&q| classify(q, tol)).collect();
    // Rotation axes with their orders (number of rotations about them + 1).
    let mut axes: Vec<(DVec3, usize)> = Vec::new();
    for op in &ops {
        if let Op::Rotation(a) = op {
            match axes.iter_mut().find(|(b, _)| parallel(*a, *b, tol)) {
                Some(e) => e.1 += 1,
                None => axes.push((*a, 2)),
            }
        }
    }
    let inversion = ops.contains(&Op::Inversion);
    let mirrors: Vec<DVec3> = ops
        .iter()
        .filter_map(|o| match o {
            Op::Mirror(n) => Some(*n),
            _ => None,
        })
        .collect();
    let improper = ops
        .iter()
        .any(|o| matches!(o, Op::Inversion | Op::Mirror(_) | Op::Rotoreflection(_)));
    let high = axes.iter().filter(|a| a.1 >= 3).count();
    if high >= 2 {
        let top = axes.iter().map(|a| a.1).max().unwrap_or(0);
        return match top {
            5.. => if inversion { "Ih" } else { "I" }.into(),
            4 => if improper { "Oh" } else { "O" }.into(),
            _ => if inversion {
                "Th"
            } else if !mirrors.is_empty() {
                "Td"
            } else {
                "T"
            }
            .into(),
        };
    }
    if axes.is_empty() {
        return if inversion {
            "Ci"
        } else if !mirrors.is_empty() {
            "Cs"
        } else {
            "C1"
        }
        .into();
    }
    let n = axes.iter().map(|a| a.1).max().unwrap_or(1);
    let mut best: Option<(u8, String)> = None;
    for &(a, order) in axes.iter().filter(|x| x.1 == n) {
        let perp_c2 = axes
            .iter()
            .any(|&(b, o)| o % 2 == 0 && perpendicular(a, b, tol));
        let sigma_h = mirrors.iter().any(|&m| parallel(m, a, tol));
        let sigma_v = mirrors.iter().any(|&m| perpendicular(m, a, tol));
        let (rank, name) = if perp_c2 {
            if sigma_h {
                (3, format!("D{order}h"))
            } else if sigma_v {
                (2, format!("D{order}d"))
            } else {
                (1, format!("D{order}"))
            }
        } else if sigma_h {
            (3, format!("C{order}h"))
        } else if sigma_v {
            (2, format!("C{order}v"))
        } else if improper {
            (2, format!("S{}", 2 * order))
        } else {
            (1, format!("C{order}"))
        };
        if best.as_ref().is_none_or(|b| rank > b.0) {
            best = Some((rank, name));
        }
    }
    best.map_or_else(|| "C1".into(), |b| b.1)
}

/// Names for a planar set with `rotations` proper and `reflections` improper planar
/// symmetries: the 2D name and the 3D point group of the set embedded in space.
pub fn name_planar(rotations: usize, reflections: usize) -> (String, String) {
    let n = rotations.max(1);
    if reflections > 0 {
        let three = if n == 1 {
            "C2v".to_string()
        } else {
            format!("D{n}h")
        };
        (format!("D{n}"), three)
    } else {
        let three = if n == 1 {
            "Cs".to_string()
        } else {
            format!("C{n}h")
        };
        (format!("C{n}"), three)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closes a set of generators under multiplication (snapping round-off).
    fn close(gens: &[DMat3]) -> Vec<DMat3> {
        let mut g = vec![DMat3::IDENTITY];
        let same = |a: &DMat3, b: &DMat3| (*a - *b).to_cols_array().iter().all(|d| d.abs() < 1e-6);
        let mut k = 0;
        while k < g.len() {
            for s in gens {
                let p = *s * g[k];
                if !g.iter().any(|h| same(h, &p)) {
                    g.push(p);
                }
            }
            k += 1;
        }
        g
    }

    #[test]
    fn names_of_generated_point_groups() {
        let pi = std::f64::consts::PI;
        let rz = |n: f64| DMat3::from_rotation_z(2.0 * pi / n);
        let rx = DMat3::from_rotation_x(pi);
        let sz = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
        let sx = DMat3::from_diagonal(DVec3::new(-1.0, 1.0, 1.0));
        let inv = -DMat3::IDENTITY;
        let c3_111 = DMat3::from_axis_angle(DVec3::ONE.normalize(), 2.0 * pi / 3.0);
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        let c5 = DMat3::from_axis_angle(DVec3::new(0.0, 1.0, phi).normalize(), 2.0 * pi / 5.0);
        let cases: Vec<(Vec<DMat3>, &str, usize)> = vec![
            (vec![], "C1", 1),
            (vec![sz], "Cs", 2),
            (vec![inv], "Ci", 2),
            (vec![rz(5.0)], "C5", 5),
            (vec![rz(3.0), sx], "C3v", 6),
            (vec![rz(4.0), sz], "C4h", 8),
            (vec![rz(4.0) * sz], "S4", 4),
            (vec![rz(6.0), rx], "D6", 12),
            (vec![rz(60.0), rx, sz], "D60h", 240),
            (vec![rz(30.0), rx], "D30", 60),
            (vec![rz(5.0), rx, sz], "D5h", 20),
            (vec![rz(4.0) * sz, rx], "D2d", 8),
            (vec![rz(3.0), rx, inv], "D3d", 12),
            (vec![rx, c3_111], "T", 12),
            (vec![rx, c3_111, inv], "Th", 24),
            (vec![rz(4.0) * sz, c3_111], "Td", 24),
            (vec![rz(4.0), c3_111], "O", 24),
            (vec![rz(4.0), c3_111, inv], "Oh", 48),
            (vec![rx, c3_111, c5], "I", 60),
            (vec![rx, c3_111, c5, inv], "Ih", 120),
        ];
        for (gens, name, order) in cases {
            let g = close(&gens);
            assert_eq!(g.len(), order, "{name}");
            assert_eq!(schoenflies(&g), name);
        }
    }

    #[test]
    fn compose_table_matches_direct_composition() {
        // D7 on a heptagon's vertices, listed in a scrambled order: every entry of the
        // table read through the generators equals the product composed point by point.
        let n = 7u32;
        let mut perms: Vec<Vec<u32>> = (0..n)
            .flat_map(|r| {
                [
                    (0..n).map(|i| (i + r) % n).collect::<Vec<u32>>(),
                    (0..n).map(|i| (n + r - i) % n).collect(),
                ]
            })
            .collect();
        perms.sort_by_key(|p| std::cmp::Reverse(p.clone()));
        perms.rotate_left(5);
        let refs: Vec<&[u32]> = perms.iter().map(|p| p.as_slice()).collect();
        let k = refs.len();
        let t = compose_table(&refs).expect("D7 is a group");
        for a in 0..k {
            for b in 0..k {
                let ab: Vec<u32> = refs[b].iter().map(|&x| refs[a][x as usize]).collect();
                assert_eq!(refs[t[a * k + b]], ab.as_slice(), "{a} ∘ {b}");
            }
        }
        // One permutation short of the group: not closed.
        assert_eq!(compose_table(&refs[..k - 1]), None);
    }

    #[test]
    fn compose_table_checks_closure() {
        let e: &[u32] = &[0, 1, 2];
        let r: &[u32] = &[1, 2, 0];
        let r2: &[u32] = &[2, 0, 1];
        let t = compose_table(&[e, r, r2]);
        assert_eq!(t, Some(vec![0, 1, 2, 1, 2, 0, 2, 0, 1]));
        assert_eq!(compose_table(&[e, r]), None);
        assert!(is_group(&[e, r, r2]));
        assert!(!is_group(&[e, r]));
        assert!(!is_group(&[r, r2]));
        assert_eq!(name_planar(5, 5), ("D5".into(), "D5h".into()));
        assert_eq!(name_planar(1, 1), ("D1".into(), "C2v".into()));
    }
}
