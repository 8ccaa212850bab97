//! Small dense linear algebra for 3×3 problems: a cyclic Jacobi eigen solver for symmetric
//! matrices and the best-fit orthogonal map (the orthogonal polar factor) built on it.
//!
//! Everything is closed-form or a fixed number of sweeps: no allocation, no panics.

use glam::{DMat3, DVec3};

/// Sweeps of the cyclic Jacobi method; 3×3 symmetric matrices converge to round-off in
/// fewer than 10 sweeps, so 32 is a safe cap that still bounds the work.
const JACOBI_SWEEPS: usize = 32;

/// Eigen-decomposition of a symmetric 3×3 matrix: eigenvalues in decreasing order and the
/// matching unit eigenvectors as the columns of the returned matrix (a rotation or a
/// reflection).
pub fn sym_eigen(m: DMat3) -> ([f64; 3], DMat3) {
    let mut a = m.to_cols_array_2d(); // a[col][row]; symmetric so the layout does not matter
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..JACOBI_SWEEPS {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        let diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if off <= f64::EPSILON * f64::EPSILON * diag || off == 0.0 {
            break;
        }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            let apq = a[p][q];
            if apq == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A ← Jᵀ A J with the rotation J in the (p, q) plane.
            for row in a.iter_mut() {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
            for row in &mut v {
                let vp = row[p];
                let vq = row[q];
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let vals = [a[0][0], a[1][1], a[2][2]];
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| vals[j].total_cmp(&vals[i]));
    // v[row][col]: column `col` is an eigenvector.
    let col = |c: usize| DVec3::new(v[0][c], v[1][c], v[2][c]);
    (
        [vals[order[0]], vals[order[1]], vals[order[2]]],
        DMat3::from_cols(col(order[0]), col(order[1]), col(order[2])),
    )
}

/// The orthogonal matrix `Q` (proper or improper) that maximises `tr(Qᵀ M)`, i.e. the
/// least-squares map `Q xₖ ≈ yₖ` for `M = Σ yₖ xₖᵀ`.
///
/// Rank-deficient `M` (planar or collinear data) is completed with a proper choice, so the
/// answer is always a valid orthogonal matrix.
pub fn best_orthogonal(m: DMat3) -> DMat3 {
    let (vals, v) = sym_eigen(m.transpose() * m);
    let scale = vals[0].max(0.0);
    if scale == 0.0 || !scale.is_finite() {
        return DMat3::IDENTITY;
    }
    let tiny = 1e-20 * scale;
    let cols = [v.x_axis, v.y_axis, v.z_axis];
    let u0 = (m * cols[0]).normalize_or_zero();
    let u1_raw = m * cols[1];
    let u1 = if vals[1] > tiny {
        (u1_raw - u0 * u0.dot(u1_raw)).normalize_or_zero()
    } else {
        u0.any_orthonormal_vector()
    };
    let (u2, v2) = if vals[2] > tiny {
        let w = m * cols[2];
        let w = w - u0 * u0.dot(w) - u1 * u1.dot(w);
        (w.normalize_or_zero(), cols[2])
    } else {
        // Degenerate direction: either sign is optimal; pick det Q = +1.
        let u2 = u0.cross(u1);
        let v2 = if cols[0].cross(cols[1]).dot(cols[2]) < 0.0 {
            -cols[2]
        } else {
            cols[2]
        };
        (u2, v2)
    };
    let u = DMat3::from_cols(u0, u1, u2);
    let vv = DMat3::from_cols(cols[0], cols[1], v2);
    u * vv.transpose()
}

/// The best planar orthogonal map (in the xy-plane, z fixed) with the given handedness:
/// `proper = true` for a rotation, `false` for a reflection.
pub fn best_orthogonal_2d(pairs: impl Iterator<Item = (DVec3, DVec3)>, proper: bool) -> DMat3 {
    let (mut sd, mut sc) = (0.0, 0.0);
    for (x, y) in pairs {
        let x = if proper {
            x
        } else {
            DVec3::new(x.x, -x.y, 0.0)
        };
        sd += x.x * y.x + x.y * y.y;
        sc += x.x * y.y - x.y * y.x;
    }
    let th = if sd == 0.0 && sc == 0.0 {
        0.0
    } else {
        sc.atan2(sd)
    };
    let (s, c) = th.sin_cos();
    let r = DMat3::from_cols(DVec3::new(c, s, 0.0), DVec3::new(-s, c, 0.0), DVec3::Z);
    if proper {
        r
    } else {
        r * DMat3::from_diagonal(DVec3::new(1.0, -1.0, 1.0))
    }
}

/// The outer product `a bᵀ`.
pub fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_recovers_a_known_spectrum() {
        let q = DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.7);
        let m = q * DMat3::from_diagonal(DVec3::new(5.0, -1.0, 2.0)) * q.transpose();
        let (vals, v) = sym_eigen(m);
        assert!((vals[0] - 5.0).abs() < 1e-12);
        assert!((vals[1] - 2.0).abs() < 1e-12);
        assert!((vals[2] + 1.0).abs() < 1e-12);
        for (k, col) in [v.x_axis, v.y_axis, v.z_axis].into_iter().enumerate() {
            assert!((m * col - col * vals[k]).length() < 1e-11);
        }
    }

    #[test]
    fn best_orthogonal_recovers_rotations_and_reflections() {
        let pts = [
            DVec3::new(1.0, 0.2, -0.3),
            DVec3::new(-0.4, 1.1, 0.5),
            DVec3::new(0.3, -0.7, 1.2),
        ];
        let rot = DMat3::from_axis_angle(DVec3::new(-1.0, 0.5, 2.0).normalize(), 2.1);
        let refl = rot * DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
        for q in [rot, refl] {
            let mut m = DMat3::ZERO;
            for p in pts {
                m += outer(q * p, p);
            }
            let got = best_orthogonal(m);
            assert!((got - q).to_cols_array().iter().all(|d| d.abs() < 1e-10));
        }
    }

    #[test]
    fn planar_data_gives_a_proper_completion() {
        let pts = [DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 0.0)];
        let q = DMat3::from_rotation_z(0.4);
        let mut m = DMat3::ZERO;
        for p in pts {
            m += outer(q * p, p);
        }
        let got = best_orthogonal(m);
        assert!((got.determinant() - 1.0).abs() < 1e-12);
        assert!((got - q).to_cols_array().iter().all(|d| d.abs() < 1e-10));
        let r2 = best_orthogonal_2d(pts.iter().map(|&p| (p, q * p)), true);
        assert!((r2 - q).to_cols_array().iter().all(|d| d.abs() < 1e-12));
    }
}
