//! Algorithm 3a (Wolter, Woo and Volz, §7): the rotations of a polyhedron about a given
//! axis, and its mirror planes containing the axis, from the surface graph.
//!
//! Points are in the axis frame (the axis is the z axis through the origin).
//!
//! - **Where the axis meets the surface.** A rotation about the axis fixes every point of
//!   it, so it maps the surface element the axis passes through onto itself: a vertex on
//!   the axis, an edge whose midpoint is on it (swapped end for end: a 2-fold turn), or a
//!   face whose vertex centroid is on it (its vertices turned). The topmost such element is
//!   the start Γ₀ (for a vertex, Γ₀ is the vertex alone and its neighbours form Γ₁).
//! - **ORDER.** Every vertex gets its graph distance Δ from Γ₀ (breadth first). The cycle
//!   Γ_{i+1} lists, for each vertex `x` of Γ_i in order, the children of `x` — its
//!   neighbours at distance i + 1 whose parent it is — clockwise from `x`'s back-pointer
//!   (the edge to its own parent). The parent of a vertex `w` is the last vertex, in the
//!   same rotational sense around `w`, of the one run of neighbours at distance Δ(w) − 1
//!   in `w`'s rotation: a rule that only looks at the surface around `w`, so any symmetry
//!   that keeps the sense of rotation maps the whole ordering onto itself and each Γ_i to a
//!   cyclic shift of itself. The ordering built with the opposite sense is the mirror
//!   image of this one under any mirror plane containing the axis.
//! - **ENCODE.** Each vertex becomes a symbol: its Δ, its height and distance from the axis
//!   (labels with gap `2·tol`), its number of children, and its neighbours in rotational
//!   order from the back-pointer, each as (Δ step, child or not, on the axis or not, height
//!   and radius labels). Symbols are hashed to 64 bits (a collision only adds a candidate).
//! - **CHECK.** KMP gives each cycle's smallest period; the rotation order divides
//!   `K = gcd_i (|Γ_i| / period_i)`. For each divisor `k` of `K`, largest first, the shift
//!   by `|Γ_ref|/k` of the first cycle is carried down the cycles (the image of a cycle's
//!   start is the first child of the image of its first parent), every cycle's symbols are
//!   compared under the shift, and the resulting permutation is verified geometrically and
//!   on the faces. Mirrors: KMP matches the first cycle against the first cycle of the
//!   opposite ordering; each match is carried down and checked the same way.
//!
//! Everything is O(n) for n vertices (labels by buckets, KMP, one pass per candidate; the
//! number of candidates is the number of divisors tried, one for a symmetric input).
//!
//! The ordering needs a connected surface graph pierced by the axis, manifold vertices,
//! and the run rule to apply. Where it does not — no surface element on the axis (a torus
//! about its hole), other components, a vertex on the axis that is not the start and has
//! vertices beyond it, a vertex whose lower neighbours form several runs — [`detect`]
//! returns `None` and the caller uses Algorithm 2b on the vertices with the faces checked
//! (O(n log n)).

use super::group::{self, Found, Perm};
use super::kmp;
use super::labels::linear_labels;
use super::polygon::min_cyclic_period;
use crate::polyhedron::Polyhedron;
use glam::DVec3;
use std::f64::consts::TAU;

const NONE: u32 = u32::MAX;

/// Where the axis meets the surface.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Pierce {
    Vertex(u32),
    /// A half-edge (one direction of the edge).
    Edge(u32),
    Face(u32),
}

/// The topmost surface element on the axis: a vertex, an edge midpoint (ends off the
/// axis) or a face's vertex centroid (vertices off the axis), within `tol/2`.
fn pierce(poly: &Polyhedron, local: &[DVec3], on_axis: &[bool], tol: f64) -> Option<Pierce> {
    let near = |p: DVec3| p.x.hypot(p.y) <= 0.5 * tol;
    let best = |a: Option<(f64, Pierce)>, z: f64, p: Pierce| match a {
        Some((bz, _)) if bz >= z => a,
        _ => Some((z, p)),
    };
    let mut found: Option<(f64, Pierce)> = None;
    for (v, p) in local.iter().enumerate() {
        if on_axis[v] {
            found = best(found, p.z, Pierce::Vertex(v as u32));
        }
    }
    if found.is_none() {
        for h in 0..poly.half_edge_count() as u32 {
            let (a, b) = (poly.from(h), poly.to(h));
            let m = (local[a as usize] + local[b as usize]) * 0.5;
            if a < b && near(m) {
                found = best(found, m.z, Pierce::Edge(h));
            }
        }
    }
    if found.is_none() {
        for f in 0..poly.face_count() {
            let face = poly.face(f);
            let c = face.iter().map(|&v| local[v as usize]).sum::<DVec3>() / face.len() as f64;
            if near(c) {
                found = best(found, c.z, Pierce::Face(f as u32));
            }
        }
    }
    found.map(|(_, p)| p)
}

/// One ordering (one sense of rotation) of the vertices into cycles.
struct Ordering {
    /// The cycles Γ₀, Γ₁, …; a start vertex is in none (it is fixed).
    levels: Vec<Vec<u32>>,
    /// Per cycle, per position: the position in the next cycle of the first child.
    first_child: Vec<Vec<u32>>,
    /// Per cycle: the first position that has children (`NONE` if none has).
    first_parent: Vec<u32>,
    /// Per cycle: the symbols.
    codes: Vec<Vec<u64>>,
}

/// The outgoing half-edges of a vertex in one sense (counter-clockwise or clockwise),
/// indexed cyclically.
#[derive(Clone, Copy)]
struct Fan<'a> {
    out: &'a [u32],
    ccw: bool,
}

impl<'a> Fan<'a> {
    fn new(poly: &'a Polyhedron, v: u32, ccw: bool) -> Self {
        Fan {
            out: poly.outgoing(v),
            ccw,
        }
    }

    fn len(&self) -> usize {
        self.out.len()
    }

    /// The `j`-th half-edge (any `j`, taken modulo the degree).
    fn at(&self, j: usize) -> u32 {
        let n = self.out.len();
        let j = j % n;
        if self.ccw {
            self.out[j]
        } else {
            self.out[n - 1 - j]
        }
    }

    /// The position of half-edge `h` (`None` if it is not here).
    fn position(&self, h: u32) -> Option<usize> {
        let p = self.out.iter().position(|&x| x == h)?;
        Some(if self.ccw { p } else { self.out.len() - 1 - p })
    }
}

/// 64-bit mixing (a fixed function: the same symbols on every platform and run).
fn mix(h: u64, x: u64) -> u64 {
    let v = (h ^ x).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    v ^ (v >> 29)
}

struct Graph<'a> {
    poly: &'a Polyhedron,
    dist: Vec<u32>,
    on_axis: &'a [bool],
    rl: Vec<u32>,
    zl: Vec<u32>,
    pierce: Pierce,
}

impl Graph<'_> {
    /// The ordering in one sense, or `None` where the run rule does not apply.
    fn order(&self, ccw: bool) -> Option<Ordering> {
        let poly = self.poly;
        let nv = poly.vertex_count();
        let mut parent = vec![NONE; nv];
        // The parent of every vertex beyond the start: last of its one run of lower
        // neighbours, in this sense.
        for w in 0..nv as u32 {
            let d = self.dist[w as usize];
            if d == 0 || self.on_axis[w as usize] {
                continue;
            }
            let fan = Fan::new(poly, w, ccw);
            let low = |j: usize| self.dist[poly.to(fan.at(j)) as usize] + 1 == d;
            let mut end = None;
            for j in 0..fan.len() {
                if low(j) && !low(j + 1) {
                    if end.is_some() {
                        return None; // two runs
                    }
                    end = Some(j);
                }
            }
            let p = poly.to(fan.at(end?));
            if self.on_axis[p as usize] && !matches!(self.pierce, Pierce::Vertex(v) if v == p) {
                return None;
            }
            parent[w as usize] = p;
        }
        // Γ₀ and the back-pointers of its vertices.
        let mut back = vec![NONE; nv];
        let mut levels: Vec<Vec<u32>> = Vec::new();
        match self.pierce {
            Pierce::Vertex(_) => levels.push(Vec::new()),
            Pierce::Edge(h) => {
                let (a, b) = (poly.from(h), poly.to(h));
                back[a as usize] = h;
                back[b as usize] = poly.twin(h);
                levels.push(vec![a, b]);
            }
            Pierce::Face(f) => {
                let hs: Vec<u32> = poly.face_half_edges(f as usize).collect();
                let l = hs.len();
                let mut seq = Vec::with_capacity(l);
                for t in 0..l {
                    let h = if ccw { hs[t] } else { hs[(l - t) % l] };
                    let v = poly.from(h);
                    // Back-pointer: to the next vertex of Γ₀ in this sense.
                    back[v as usize] = if ccw { h } else { poly.twin(poly.prev(h)) };
                    seq.push(v);
                }
                levels.push(seq);
            }
        }
        let children = |x: u32, back: &mut [u32], out: &mut Vec<u32>| {
            let fan = Fan::new(poly, x, ccw);
            let (s, skip) = match fan.position(back[x as usize]) {
                Some(s) => (s, 1),
                None => (0, 0), // the start vertex: all around, from its first edge
            };
            for t in skip..fan.len() {
                let h = fan.at(s + t);
                let w = poly.to(h);
                if parent[w as usize] == x && self.dist[w as usize] == self.dist[x as usize] + 1 {
                    back[w as usize] = poly.twin(h);
                    out.push(w);
                }
            }
        };
        let mut first_child = Vec::new();
        let mut first_parent = Vec::new();
        let mut placed = levels[0].len() + usize::from(matches!(self.pierce, Pierce::Vertex(_)));
        loop {
            let cur: Vec<u32> = match (levels.len(), self.pierce) {
                (1, Pierce::Vertex(v)) => vec![v],
                _ => levels.last().cloned().unwrap_or_default(),
            };
            let mut next = Vec::new();
            let mut fc = Vec::with_capacity(cur.len());
            let mut fp = NONE;
            for (j, &x) in cur.iter().enumerate() {
                let before = next.len();
                children(x, &mut back, &mut next);
                if next.len() > before {
                    fc.push(before as u32);
                    if fp == NONE {
                        fp = j as u32;
                    }
                } else {
                    fc.push(NONE);
                }
            }
            if next.is_empty() {
                // The start vertex's own table is not a cycle's.
                if !(levels.len() == 1 && matches!(self.pierce, Pierce::Vertex(_))) {
                    first_child.push(fc);
                    first_parent.push(fp);
                }
                break;
            }
            placed += next.len();
            if levels.len() == 1 && matches!(self.pierce, Pierce::Vertex(_)) {
                first_child.push(Vec::new());
                first_parent.push(NONE);
                levels[0] = Vec::new();
            } else {
                first_child.push(fc);
                first_parent.push(fp);
            }
            levels.push(next);
        }
        // Every vertex placed once (on-axis vertices other than the start are fixed and
        // must be leaves: they are in no cycle).
        let fixed = (0..nv)
            .filter(|&v| self.on_axis[v] && self.dist[v] != 0 && self.dist[v] != NONE)
            .count();
        if placed + fixed != nv {
            return None;
        }
        let codes = levels
            .iter()
            .map(|lv| {
                lv.iter()
                    .map(|&x| self.code(x, &parent, &back, ccw))
                    .collect()
            })
            .collect();
        Some(Ordering {
            levels,
            first_child,
            first_parent,
            codes,
        })
    }

    /// ENCODE: the symbol of a vertex in an ordering.
    fn code(&self, x: u32, parent: &[u32], back: &[u32], ccw: bool) -> u64 {
        let (xu, poly) = (x as usize, self.poly);
        let d = self.dist[xu];
        let fan = Fan::new(poly, x, ccw);
        let s = fan.position(back[xu]).unwrap_or(0);
        let mut h = mix(0x5EED, d as u64);
        h = mix(h, ((self.rl[xu] as u64) << 32) | self.zl[xu] as u64);
        let mut kids = 0u64;
        for t in 0..fan.len() {
            let y = poly.to(fan.at(s + t)) as usize;
            let child = parent[y] == x;
            kids += child as u64;
            let step = (self.dist[y] as i64 - d as i64 + 1).clamp(0, 3) as u64;
            let flags = step | (child as u64) << 2 | (self.on_axis[y] as u64) << 3;
            h = mix(h, flags);
            h = mix(h, ((self.rl[y] as u64) << 32) | self.zl[y] as u64);
        }
        mix(h, kids)
    }
}

/// The permutation of an ordering onto another (or itself) that shifts the first cycle by
/// `shift` and carries the shift down; `None` if some cycle's symbols do not match.
fn carry(a: &Ordering, b: &Ordering, shift: usize, n: usize) -> Option<Vec<u32>> {
    let mut perm: Vec<u32> = (0..n as u32).collect();
    let mut off = shift;
    for i in 0..a.levels.len() {
        let (la, lb) = (&a.levels[i], &b.levels[i]);
        let len = la.len();
        if lb.len() != len {
            return None;
        }
        if len == 0 {
            // Only Γ₀ of a vertex start is empty; the next cycle starts at shift.
            off = shift;
            continue;
        }
        let (ca, cb) = (&a.codes[i], &b.codes[i]);
        for j in 0..len {
            let k = (j + off) % len;
            if ca[j] != cb[k] {
                return None;
            }
            perm[la[j] as usize] = lb[k];
        }
        // The next cycle's offset: where the image of its first vertex sits.
        if i + 1 < a.levels.len() {
            let fp = a.first_parent[i];
            if fp == NONE {
                return None;
            }
            let img = (fp as usize + off) % len;
            let next = b.first_child[i][img];
            if next == NONE {
                return None;
            }
            off = next as usize;
        }
    }
    Some(perm)
}

/// Whether `perm` maps every face onto a face, keeping its orientation (`proper`) or
/// reversing it. O(Σ face size × degree).
pub fn preserves_faces(poly: &Polyhedron, perm: &[u32], proper: bool) -> bool {
    if perm.len() != poly.vertex_count() {
        return false;
    }
    poly.faces().all(|face| {
        let l = face.len();
        let w = |i: usize| perm[face[i % l] as usize];
        // The image face, walked from its half-edge w₀ → w₁ (proper) or w₁ → w₀.
        let (a, b) = if proper { (w(0), w(1)) } else { (w(1), w(0)) };
        let Some(h0) = poly.find_half_edge(a, b) else {
            return false;
        };
        let f = poly.face_of(h0) as usize;
        if poly.face(f).len() != l {
            return false;
        }
        let mut h = h0;
        for t in 0..l {
            let expect = if proper { w(t) } else { w(l + 1 - t) };
            if poly.from(h) != expect {
                return false;
            }
            h = poly.next(h);
        }
        true
    })
}

/// Whether `perm` maps faces onto faces with one orientation throughout (either).
pub fn preserves_faces_either(poly: &Polyhedron, perm: &[u32]) -> bool {
    preserves_faces(poly, perm, true) || preserves_faces(poly, perm, false)
}

/// Algorithm 3a on `local` (the polyhedron's vertices in the axis frame): the largest
/// verified group C_k / C_kv about the z axis whose permutations also map faces to faces
/// (rotations keeping, mirrors reversing the orientation). `None` where the ordering does
/// not apply (module docs): use Algorithm 2b with the face check instead.
pub fn detect(poly: &Polyhedron, local: &[DVec3], tol: f64) -> Option<Found> {
    let nv = poly.vertex_count();
    if !poly.manifold_vertices() || local.len() != nv {
        return None;
    }
    let on_axis: Vec<bool> = local.iter().map(|p| p.x.hypot(p.y) <= 0.5 * tol).collect();
    let start_el = pierce(poly, local, &on_axis, tol)?;
    let start: Vec<u32> = match start_el {
        Pierce::Vertex(v) => vec![v],
        Pierce::Edge(h) => vec![poly.from(h), poly.to(h)],
        Pierce::Face(f) => poly.face(f as usize).to_vec(),
    };
    // Graph distances from Γ₀.
    let mut dist = vec![NONE; nv];
    let mut queue: Vec<u32> = start.clone();
    for &v in &start {
        dist[v as usize] = 0;
    }
    let mut head = 0;
    while head < queue.len() {
        let x = queue[head];
        head += 1;
        for &h in poly.outgoing(x) {
            let y = poly.to(h);
            if dist[y as usize] == NONE {
                dist[y as usize] = dist[x as usize] + 1;
                queue.push(y);
            }
        }
    }
    if queue.len() != nv {
        return None; // other components
    }
    let r: Vec<f64> = local.iter().map(|p| p.x.hypot(p.y)).collect();
    let z: Vec<f64> = local.iter().map(|p| p.z).collect();
    let g = Graph {
        poly,
        dist,
        on_axis: &on_axis,
        rl: linear_labels(&r, 2.0 * tol),
        zl: linear_labels(&z, 2.0 * tol),
        pierce: start_el,
    };
    let ccw = g.order(true)?;
    // CHECK, rotations: K = gcd of the cycles' orders.
    let big_k = ccw
        .codes
        .iter()
        .filter(|c| !c.is_empty())
        .fold(0usize, |acc, c| {
            group::gcd(acc, c.len() / min_cyclic_period(c))
        });
    let Some(ref_level) = ccw.levels.iter().position(|l| !l.is_empty()) else {
        return Some(Found::trivial(nv));
    };
    let ref_len = ccw.levels[ref_level].len();
    let big_k = big_k.max(1);
    // Mirrors: matches of the opposite ordering's first cycle (built lazily).
    let cw = g.order(false);
    let mirror_shifts: Vec<usize> = match &cw {
        Some(cw) if cw.levels[ref_level].len() == ref_len => {
            kmp::cyclic_matches(&cw.codes[ref_level], &ccw.codes[ref_level], |a, b| a == b)
        }
        _ => Vec::new(),
    };
    for k in group::divisors_desc(big_k) {
        let perm_r = if k == 1 {
            Some((0..nv as u32).collect::<Vec<u32>>())
        } else {
            rotation_perm(&ccw, local, ref_level, k, nv)
        };
        let Some(perm_r) = perm_r else { continue };
        if k > 1 && !preserves_faces(poly, &perm_r, true) {
            continue;
        }
        let mirrors = mirror_shifts.iter().filter_map(|&s| {
            let cw = cw.as_ref()?;
            let p = carry(&ccw, cw, s, nv)?;
            preserves_faces(poly, &p, false).then_some(Perm::Table(p))
        });
        if let Some(found) =
            group::verify_rotation_and_mirrors(local, k, Perm::Table(perm_r), mirrors, tol)
        {
            return Some(found);
        }
    }
    Some(Found::trivial(nv))
}

/// The permutation of the rotation by +2π/k (counter-clockwise about z): the shift by
/// `|Γ_ref|/k` carried down, then re-based on the power that turns by +2π/k (a cycle may
/// wind around the axis more than once).
fn rotation_perm(
    ord: &Ordering,
    local: &[DVec3],
    ref_level: usize,
    k: usize,
    n: usize,
) -> Option<Vec<u32>> {
    let len = ord.levels[ref_level].len();
    if !len.is_multiple_of(k) {
        return None;
    }
    let step = len / k;
    let perm = carry(ord, ord, step, n)?;
    // Its angle, measured at the reference cycle's vertex farthest from the axis.
    let far = *ord.levels[ref_level].iter().max_by(|&&a, &&b| {
        let (pa, pb) = (local[a as usize], local[b as usize]);
        pa.x.hypot(pa.y)
            .total_cmp(&pb.x.hypot(pb.y))
            .then(b.cmp(&a))
    })?;
    let (p, q) = (local[far as usize], local[perm[far as usize] as usize]);
    let turn = (p.x * q.y - p.y * q.x).atan2(p.x * q.x + p.y * q.y);
    let m = ((turn / TAU * k as f64).round() as i64).rem_euclid(k as i64) as usize;
    if m == 1 {
        return Some(perm);
    }
    let inv = group::inv_mod(m, k)?;
    carry(ord, ord, (step * inv) % len, n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::axial3d;

    /// A regular n-prism (faces outward), radius 1, height 2h, axis z.
    fn prism(n: usize, h: f64) -> Polyhedron {
        let mut v = Vec::new();
        for z in [-h, h] {
            for i in 0..n {
                let a = TAU * i as f64 / n as f64;
                v.push(DVec3::new(a.cos(), a.sin(), z));
            }
        }
        let mut f: Vec<Vec<usize>> = vec![(0..n).rev().collect(), (n..2 * n).collect()];
        for i in 0..n {
            let j = (i + 1) % n;
            f.push(vec![i, j, n + j, n + i]);
        }
        Polyhedron::new(v, f).unwrap()
    }

    fn in_frame(poly: &Polyhedron, axis: DVec3) -> Vec<DVec3> {
        let (e1, e2, e3) = axial3d::frame(axis).unwrap();
        poly.vertices()
            .iter()
            .map(|&p| DVec3::new(p.dot(e1), p.dot(e2), p.dot(e3)))
            .collect()
    }

    #[test]
    fn prisms_about_their_axes() {
        for n in [3, 4, 5, 8, 12] {
            let p = prism(n, 0.7);
            // main axis: through the two n-gon faces
            let f = detect(&p, &in_frame(&p, DVec3::Z), 1e-6).unwrap();
            assert_eq!(f.cand.k, n, "n = {n}");
            assert!(f.cand.mirror.is_some());
            // a 2-fold axis through a square face's centre
            let a = DVec3::new(
                (TAU / n as f64 * 0.5).cos(),
                (TAU / n as f64 * 0.5).sin(),
                0.0,
            );
            let f = detect(&p, &in_frame(&p, a), 1e-6).unwrap();
            assert_eq!(f.cand.k, 2, "n = {n}");
            // for even n, through two opposite vertical edges' midpoints
            if n % 2 == 0 {
                let f = detect(&p, &in_frame(&p, DVec3::X), 1e-6).unwrap();
                assert_eq!(f.cand.k, 2);
                assert!(f.cand.mirror.is_some());
            }
            // an axis that is none: C1
            let f = detect(&p, &in_frame(&p, DVec3::new(0.2, 0.3, 1.0)), 1e-6);
            assert!(f.is_none_or(|f| f.cand.k == 1));
        }
    }

    #[test]
    fn twisted_faces_are_not_mirrors() {
        // A square prism whose top and bottom are split by a diagonal: C4 about z becomes
        // C2.
        let p = prism(4, 0.5);
        let v = p.vertices().to_vec();
        let mut f: Vec<Vec<usize>> = p
            .faces()
            .map(|f| f.iter().map(|&i| i as usize).collect())
            .collect();
        let bottom = f.remove(0);
        let top = f.remove(0);
        f.push(vec![bottom[0], bottom[1], bottom[2]]);
        f.push(vec![bottom[0], bottom[2], bottom[3]]);
        f.push(vec![top[0], top[1], top[2]]);
        f.push(vec![top[0], top[2], top[3]]);
        let q = Polyhedron::new(v, f).unwrap();
        // The axis meets the two diagonals at their midpoints: edge starts.
        let found = detect(&q, &in_frame(&q, DVec3::Z), 1e-6).unwrap();
        // The two diagonals are parallel: C2v about z (the planes through the axis along
        // and across the diagonals).
        assert_eq!(found.cand.k, 2);
        assert!(found.cand.mirror.is_some());
        // Only the face check tells the two diagonals apart from the prism's symmetry.
        let r: Vec<u32> = vec![1, 2, 3, 0, 5, 6, 7, 4];
        assert!(!preserves_faces(&q, &r, true));
        assert!(preserves_faces(&p, &r, true));
        assert!(!preserves_faces(&p, &r, false));
    }
}
