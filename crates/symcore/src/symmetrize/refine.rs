//! Continuous refinement of the best swept axis: with the axis's matches fixed, the
//! deformation energy is a function of the axis angle θ and offset c. For fixed θ it is a
//! quadratic in c (closed form, per union-find component of the x constraints), and θ is
//! found by a grid over ±one sweep step and golden-section search.

use super::frame::AxisFrame;
use super::hypotheses::Match;
use super::union_find::Dsu;
use glam::DVec2;

/// Deformation energy of fixed `matches` as a function of the axis angle, minimised over
/// the axis offset in closed form; returns the refined `(center, angle)`.
pub(super) fn refine_axis(
    pts: &[DVec2],
    w: &[f64],
    matches: &[Match],
    frame: AxisFrame,
    step: f64,
) -> (DVec2, f64) {
    let n = pts.len();
    let zeros = vec![0.0; n];
    let mut dx = Dsu::new(w, &zeros);
    for &(a, b) in matches {
        dx.union(a, b, true);
    }
    let roots: Vec<(usize, bool)> = (0..n).map(|v| dx.find(v)).collect();
    let mut conflict = vec![false; n];
    for (v, &(r, _)) in roots.iter().enumerate() {
        let _ = v;
        if let Some(c) = conflict.get_mut(r) {
            *c = dx.root_info(r).2;
        }
    }
    let energy = |theta: f64| -> (f64, f64) {
        let f = AxisFrame {
            angle: theta,
            f32_coords: false,
            ..frame
        };
        let fp: Vec<DVec2> = pts.iter().map(|&p| f.frame_point(p)).collect();
        // y: plain components.
        let ys: Vec<f64> = fp.iter().map(|p| p.y).collect();
        let mut dy = Dsu::new(w, &ys);
        for &(a, b) in matches {
            dy.union(a, b, false);
        }
        // x: quadratic in the offset c per component.
        let mut acc = vec![[0.0f64; 5]; n]; // A, B, C, S1, S0
        for v in 0..n {
            let (r, s) = roots[v];
            let sg = if s { -1.0 } else { 1.0 };
            let (wv, x) = (w[v], fp[v].x);
            let a = &mut acc[r];
            a[0] += wv;
            a[1] += wv * x;
            a[2] += wv * x * x;
            a[3] += wv * sg * x;
            a[4] += wv * sg;
        }
        let (mut al, mut be, mut ga) = (0.0, 0.0, 0.0);
        for r in 0..n {
            let [a, b, c, s1, s0] = acc[r];
            if a <= 0.0 {
                continue;
            }
            if conflict[r] {
                al += a;
                be += -2.0 * b;
                ga += c;
            } else {
                al += a - s0 * s0 / a;
                be += -2.0 * b + 2.0 * s1 * s0 / a;
                ga += c - s1 * s1 / a;
            }
        }
        let c = if al > 1e-300 { -be / (2.0 * al) } else { 0.0 };
        (ga + be * c + al * c * c + dy.energy(), c)
    };
    let th0 = frame.angle;
    let grid = 40;
    let mut best = (energy(th0).0, th0);
    for k in 0..=grid {
        let t = th0 - step + 2.0 * step * k as f64 / grid as f64;
        let e = energy(t).0;
        if e < best.0 {
            best = (e, t);
        }
    }
    let h = 2.0 * step / grid as f64;
    let (mut lo, mut hi) = (best.1 - h, best.1 + h);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (energy(x1).0, energy(x2).0);
    for _ in 0..60 {
        if f1 < f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = energy(x1).0;
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = energy(x2).0;
        }
    }
    let theta = if f1.min(f2) < best.0 {
        0.5 * (lo + hi)
    } else {
        best.1
    };
    let (_, c) = energy(theta);
    let (s, co) = theta.sin_cos();
    (frame.center + (c / frame.scale) * DVec2::new(co, s), theta)
}
