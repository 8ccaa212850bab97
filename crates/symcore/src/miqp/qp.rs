//! Dense convex QP: minimize ½xᵀHx + gᵀx subject to linear equalities, inequalities and
//! variable bounds.
//!
//! # Method
//! The Goldfarb–Idnani dual active-set method: start at the unconstrained minimum, add the
//! most violated constraint, drop constraints whose multipliers would turn negative. The
//! factorization is *updated*, not recomputed: with H = LLᵀ the method keeps J = L⁻ᵀQ and the
//! triangular R of the QR factorization of L⁻¹N (N = active constraint normals); adding or
//! dropping a constraint costs O(n²) Givens rotations. L⁻ᵀ is computed once per
//! [`QpSolver`] and reused by every solve with the same H (the branch-and-bound calls it at
//! every node with other constraints).
//!
//! H only positive *semi*definite: the dual method needs a positive definite matrix, so the
//! solver runs a proximal-point outer loop on H + ρI (each step a warm-started dual solve),
//! and after every step tries to *polish*: solve the equality-constrained problem on the
//! current active set with the true H; if that point is feasible with non-negative
//! multipliers it is optimal. A step direction d with Hd = 0, feasible for the recession
//! cone and gᵀd < 0 certifies [`QpStatus::Unbounded`].
//!
//! Infeasibility needs no objective: when a violated constraint is linearly dependent on the
//! active set and no active multiplier can be released, the constraints are inconsistent;
//! the result lists that set in `conflict`.
//!
//! Anti-cycling: every choice breaks ties by the lowest constraint index (a Bland-type
//! rule), and an iteration limit bounds the work; hitting it is a status, not an error.
//!
//! Warm start: the constraints of a previous active set are tried first (each one added if
//! it is violated), which usually leaves the main loop little to do; a start point seeds the
//! proximal centre in the semidefinite case.

// Dense matrix code: explicit indices mirror the method's formulas.
#![allow(clippy::needless_range_loop)]

use super::error::MiqpError;
use super::linalg::{cholesky_in_place, dot, matvec, solve_dense};
use super::options::QpOptions;
use super::problem::{LinearConstraint, Sense, check_finite, check_symmetric_psd};
use serde::Serialize;

/// A constraint of the QP, as reported in active sets and conflicts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ConstraintId {
    /// The i-th linear constraint row (in the order given).
    Row(usize),
    /// The lower bound of `x[i]`.
    Lower(usize),
    /// The upper bound of `x[i]`.
    Upper(usize),
}

/// How a QP solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QpStatus {
    /// Optimal within the tolerances (see the KKT residuals).
    Optimal,
    /// The constraints are inconsistent; `conflict` lists a conflicting set.
    Infeasible,
    /// The objective is unbounded below on the feasible set; `ray` is a certificate.
    Unbounded,
    /// The iteration limit was reached; `x` is the last iterate.
    IterationLimit,
    /// Round-off made the method unreliable (a dependent constraint where none should be,
    /// NaN); `x` is the last iterate.
    NumericalTrouble,
}

/// KKT residuals of a QP solution (on constraint rows scaled to unit norm).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct KktResiduals {
    /// Largest constraint violation.
    pub primal: f64,
    /// ‖Hx + g + Σλᵢ∇cᵢ‖∞ (stationarity).
    pub stationarity: f64,
    /// Most negative inequality multiplier (0 when all are ≥ 0), as a positive number.
    pub dual: f64,
    /// Largest |λᵢ·cᵢ(x)| over active inequalities.
    pub complementarity: f64,
}

/// Warm start: a previous active set and/or a start point.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WarmStart {
    /// Constraints to try first (in this order).
    pub active: Vec<ConstraintId>,
    /// A start point (length n) used as the proximal centre when H is only semidefinite.
    pub x: Option<Vec<f64>>,
}

/// The result of a QP solve.
#[derive(Clone, Debug, PartialEq)]
pub struct QpSolution {
    /// How it ended.
    pub status: QpStatus,
    /// The solution (the last iterate for non-optimal statuses; empty if none).
    pub x: Vec<f64>,
    /// ½xᵀHx + gᵀx at `x`.
    pub objective: f64,
    /// Active constraints at the solution (sorted by id), usable as a [`WarmStart`].
    pub active: Vec<ConstraintId>,
    /// Multiplier of each active constraint, λ ≥ 0 for inequalities, with
    /// Hx + g + Σλᵢ∇cᵢ = 0 for constraints written cᵢ(x) ≤ 0 (or = 0).
    pub multipliers: Vec<f64>,
    /// For [`QpStatus::Infeasible`]: constraints that cannot hold together.
    pub conflict: Vec<ConstraintId>,
    /// For [`QpStatus::Unbounded`]: a direction d with Hd = 0, feasible for the recession
    /// cone, gᵀd < 0.
    pub ray: Vec<f64>,
    /// Active-set iterations (additions + drops), summed over proximal steps.
    pub iterations: usize,
    /// KKT residuals at `x` (meaningful for `Optimal`).
    pub kkt: KktResiduals,
}

/// One constraint normalised to `nᵀx ≥ b` (or `= b`) with ‖n‖ = 1.
#[derive(Clone, Debug)]
enum Normal {
    Dense(Vec<f64>),
    /// ±e_i.
    Unit(usize, f64),
}

#[derive(Clone, Debug)]
struct NRow {
    n: Normal,
    b: f64,
    eq: bool,
    id: ConstraintId,
    /// Multiplier conversion: λ_user = sign · u / norm.
    mult: f64,
}

impl NRow {
    #[inline]
    fn dot(&self, x: &[f64]) -> f64 {
        match &self.n {
            Normal::Dense(a) => dot(a, x),
            Normal::Unit(i, s) => s * x[*i],
        }
    }

    /// Feasibility slack tolerance for this row.
    #[inline]
    fn tol(&self, feas_tol: f64) -> f64 {
        feas_tol * (1.0 + self.b.abs())
    }
}

/// A constraint row given by reference: `aᵀx (=|≤) b`.
#[derive(Clone, Copy, Debug)]
pub struct Row<'a> {
    /// Coefficients (length n).
    pub a: &'a [f64],
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub b: f64,
}

/// A dense convex QP with owned data, for standalone use.
///
/// # Examples
/// ```
/// use symcore::miqp::{Qp, QpStatus};
/// use symcore::miqp::{QpOptions, Sense, LinearConstraint};
/// // minimize ½(x² + y²) − x − y subject to x + y ≤ 1: optimum (½, ½).
/// let qp = Qp {
///     n: 2,
///     h: vec![1.0, 0.0, 0.0, 1.0],
///     g: vec![-1.0, -1.0],
///     constraints: vec![LinearConstraint { a: vec![1.0, 1.0], sense: Sense::Le, b: 1.0 }],
///     lower: vec![f64::NEG_INFINITY; 2],
///     upper: vec![f64::INFINITY; 2],
/// };
/// let s = qp.solve(&QpOptions::default(), None).unwrap();
/// assert_eq!(s.status, QpStatus::Optimal);
/// assert!((s.x[0] - 0.5).abs() < 1e-12 && (s.x[1] - 0.5).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Qp {
    /// Number of variables.
    pub n: usize,
    /// H (n×n row-major, symmetric PSD).
    pub h: Vec<f64>,
    /// g (length n).
    pub g: Vec<f64>,
    /// Linear constraints.
    pub constraints: Vec<LinearConstraint>,
    /// Lower bounds (`-∞` = none).
    pub lower: Vec<f64>,
    /// Upper bounds (`+∞` = none).
    pub upper: Vec<f64>,
}

impl Qp {
    /// Validates and solves.
    ///
    /// # Errors
    /// Dimension mismatches, non-finite data, crossed bounds, non-symmetric or non-PSD H.
    pub fn solve(
        &self,
        settings: &QpOptions,
        warm: Option<&WarmStart>,
    ) -> Result<QpSolution, MiqpError> {
        let solver = QpSolver::new(self.n, &self.h, &self.g, settings)?;
        let rows: Vec<Row<'_>> = self
            .constraints
            .iter()
            .map(|c| Row {
                a: &c.a,
                sense: c.sense,
                b: c.b,
            })
            .collect();
        solver.solve(&rows, &self.lower, &self.upper, warm)
    }
}

/// Machine-precision based thresholds of the dual method.
/// A constraint whose normal has a component below this (relative) outside the span of the
/// active normals counts as linearly dependent.
const DEPENDENCE_TOL: f64 = 1e-12;
/// H counts as positive definite when its smallest Cholesky pivot exceeds this fraction of
/// its largest diagonal entry (else the proximal loop is used): beyond a condition number of
/// about 1e9 the dual method's L⁻¹ would amplify round-off into visible errors.
const PD_RATIO: f64 = 1e-9;
/// An "optimal" point violating a constraint by more than this many feasibility tolerances
/// is reported as numerical trouble instead.
const TRUST_FACTOR: f64 = 1e3;
/// Proximal weight relative to the largest diagonal entry of H (1 when H = 0).
const PROX_WEIGHT: f64 = 1e-1;

/// A QP solver with H factored once; solves with different constraint sets reuse it.
#[derive(Clone, Debug)]
pub struct QpSolver {
    n: usize,
    h: Vec<f64>,
    g: Vec<f64>,
    /// Proximal weight (0 when H is positive definite).
    rho: f64,
    /// L⁻ᵀ with H + ρI = LLᵀ (row-major n×n).
    j0: Vec<f64>,
    hscale: f64,
    settings: QpOptions,
}

impl QpSolver {
    /// Validates H and g and factors H (or H + ρI when H is only semidefinite).
    ///
    /// # Errors
    /// Dimension mismatches, non-finite data, non-symmetric or non-PSD H, bad settings.
    pub fn new(n: usize, h: &[f64], g: &[f64], settings: &QpOptions) -> Result<Self, MiqpError> {
        settings.validate()?;
        if h.len() != n * n {
            return Err(MiqpError::DimensionMismatch {
                what: "h".into(),
                expected: n * n,
                found: h.len(),
            });
        }
        if g.len() != n {
            return Err(MiqpError::DimensionMismatch {
                what: "g".into(),
                expected: n,
                found: g.len(),
            });
        }
        check_finite("h", h)?;
        check_finite("g", g)?;
        check_symmetric_psd(h, n)?;
        let maxdiag = (0..n).fold(0.0f64, |m, i| m.max(h[i * n + i]));
        let hscale = h.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut l = h.to_vec();
        let mut rho = 0.0;
        let pd = cholesky_in_place(&mut l, n).is_ok()
            && (0..n).all(|i| l[i * n + i] * l[i * n + i] > PD_RATIO * maxdiag);
        if !pd {
            rho = PROX_WEIGHT * if maxdiag > 0.0 { maxdiag } else { 1.0 };
            l = h.to_vec();
            for i in 0..n {
                l[i * n + i] += rho;
            }
            cholesky_in_place(&mut l, n).map_err(|(pivot, value)| MiqpError::NotPsd {
                pivot,
                value,
                shift: rho,
            })?;
        }
        // J0 = L⁻ᵀ: invert L by forward substitution, then transpose.
        let mut linv = vec![0.0; n * n];
        for col in 0..n {
            for i in col..n {
                let mut s = if i == col { 1.0 } else { 0.0 };
                for k in col..i {
                    s -= l[i * n + k] * linv[k * n + col];
                }
                linv[i * n + col] = s / l[i * n + i];
            }
        }
        let mut j0 = vec![0.0; n * n];
        for i in 0..n {
            for k in 0..n {
                j0[k * n + i] = linv[i * n + k];
            }
        }
        Ok(Self {
            n,
            h: h.to_vec(),
            g: g.to_vec(),
            rho,
            j0,
            hscale,
            settings: settings.clone(),
        })
    }

    /// Solves with constraint `rows` and bounds (`lower`/`upper` may be empty = no bounds).
    ///
    /// # Errors
    /// Dimension mismatches, non-finite data, crossed bounds. Infeasibility, unboundedness and
    /// limits are statuses.
    pub fn solve(
        &self,
        rows: &[Row<'_>],
        lower: &[f64],
        upper: &[f64],
        warm: Option<&WarmStart>,
    ) -> Result<QpSolution, MiqpError> {
        let n = self.n;
        let mut nrows = Vec::with_capacity(rows.len() + 2 * n);
        let mut trivially_bad: Option<ConstraintId> = None;
        for (i, r) in rows.iter().enumerate() {
            if r.a.len() != n {
                return Err(MiqpError::DimensionMismatch {
                    what: format!("row[{i}].a"),
                    expected: n,
                    found: r.a.len(),
                });
            }
            check_finite(&format!("row[{i}].a"), r.a)?;
            if !r.b.is_finite() {
                return Err(MiqpError::NonFinite {
                    what: format!("row[{i}].b"),
                    index: 0,
                });
            }
            let norm = dot(r.a, r.a).sqrt();
            let id = ConstraintId::Row(i);
            if norm == 0.0 {
                // 0 (=|≤) b: no x matters.
                let ok = match r.sense {
                    Sense::Eq => r.b.abs() <= self.settings.feas_tol,
                    Sense::Le => r.b >= -self.settings.feas_tol,
                };
                if !ok && trivially_bad.is_none() {
                    trivially_bad = Some(id);
                }
                continue;
            }
            let (sign, eq) = match r.sense {
                Sense::Eq => (1.0, true),
                Sense::Le => (-1.0, false),
            };
            nrows.push(NRow {
                n: Normal::Dense(r.a.iter().map(|v| sign * v / norm).collect()),
                b: sign * r.b / norm,
                eq,
                id,
                mult: if eq { -1.0 / norm } else { 1.0 / norm },
            });
        }
        for (what, v) in [("lower", lower), ("upper", upper)] {
            if !v.is_empty() && v.len() != n {
                return Err(MiqpError::DimensionMismatch {
                    what: what.into(),
                    expected: n,
                    found: v.len(),
                });
            }
        }
        for i in 0..n {
            let l = lower.get(i).copied().unwrap_or(f64::NEG_INFINITY);
            let u = upper.get(i).copied().unwrap_or(f64::INFINITY);
            if l.is_nan() || u.is_nan() || l == f64::INFINITY || u == f64::NEG_INFINITY {
                return Err(MiqpError::NonFinite {
                    what: if l.is_nan() || l == f64::INFINITY {
                        "lower".into()
                    } else {
                        "upper".into()
                    },
                    index: i,
                });
            }
            if l > u {
                return Err(MiqpError::CrossedBounds {
                    index: i,
                    lower: l,
                    upper: u,
                });
            }
            if l == u {
                nrows.push(NRow {
                    n: Normal::Unit(i, 1.0),
                    b: l,
                    eq: true,
                    id: ConstraintId::Lower(i),
                    mult: -1.0,
                });
                continue;
            }
            if l > f64::NEG_INFINITY {
                nrows.push(NRow {
                    n: Normal::Unit(i, 1.0),
                    b: l,
                    eq: false,
                    id: ConstraintId::Lower(i),
                    mult: 1.0,
                });
            }
            if u < f64::INFINITY {
                nrows.push(NRow {
                    n: Normal::Unit(i, -1.0),
                    b: -u,
                    eq: false,
                    id: ConstraintId::Upper(i),
                    mult: 1.0,
                });
            }
        }
        if let Some(id) = trivially_bad {
            return Ok(self.finish_infeasible(vec![id], vec![0.0; n], 0));
        }
        let warm_idx: Vec<usize> = match warm {
            Some(w) => {
                let mut ids: Vec<(ConstraintId, usize)> =
                    nrows.iter().enumerate().map(|(k, r)| (r.id, k)).collect();
                ids.sort_unstable();
                w.active
                    .iter()
                    .filter_map(|id| {
                        ids.binary_search_by(|(c, _)| c.cmp(id))
                            .ok()
                            .map(|p| ids[p].1)
                    })
                    .collect()
            }
            None => Vec::new(),
        };
        if self.rho == 0.0 {
            let out = self.dual(&nrows, &self.g, &warm_idx);
            let mut sol = self.finish(&nrows, out);
            if sol.status == QpStatus::Optimal
                && sol.kkt.primal > TRUST_FACTOR * self.settings.feas_tol
            {
                sol.status = QpStatus::NumericalTrouble;
            }
            return Ok(sol);
        }
        self.proximal(&nrows, &warm_idx, warm.and_then(|w| w.x.as_deref()))
    }

    /// Proximal-point outer loop for semidefinite H.
    fn proximal(
        &self,
        rows: &[NRow],
        warm: &[usize],
        start: Option<&[f64]>,
    ) -> Result<QpSolution, MiqpError> {
        let n = self.n;
        let mut center: Vec<f64> = match start {
            Some(x) if x.len() == n && x.iter().all(|v| v.is_finite()) => x.to_vec(),
            _ => vec![0.0; n],
        };
        let mut warm_idx = warm.to_vec();
        let mut iterations = 0;
        let mut prev_active: Vec<usize> = Vec::new();
        let mut last: Option<DualOut> = None;
        let mut last_f = f64::INFINITY;
        for _ in 0..self.settings.max_prox_iter {
            let lin: Vec<f64> = (0..n).map(|i| self.g[i] - self.rho * center[i]).collect();
            let mut out = self.dual(rows, &lin, &warm_idx);
            iterations += out.iterations;
            out.iterations = iterations;
            if out.status != QpStatus::Optimal {
                return Ok(self.finish(rows, out));
            }
            // Polish on the active set with the true H.
            let mut act = out.active.clone();
            act.sort_unstable();
            if act == prev_active
                && let Some(p) = self.polish(rows, &out.active)
            {
                let mut p = p;
                p.iterations = iterations;
                return Ok(self.finish(rows, p));
            }
            prev_active = act;
            let d: Vec<f64> = (0..n).map(|i| out.x[i] - center[i]).collect();
            let dn = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let xn = out.x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let f = self.objective(&out.x);
            // Converged: the iterate stopped moving, or the objective (what bounds need)
            // stopped decreasing on a flat optimal face.
            if dn <= 1e-13 * (1.0 + xn) || (last_f - f).abs() <= 1e-15 * (1.0 + f.abs()) {
                return Ok(self.finish(rows, out));
            }
            last_f = f;
            if let Some(ray) = self.unbounded_ray(rows, &d, dn) {
                let x = out.x.clone();
                let mut sol = self.finish(rows, out);
                sol.status = QpStatus::Unbounded;
                sol.ray = ray;
                sol.x = x;
                return Ok(sol);
            }
            warm_idx = out.active.clone();
            center = out.x.clone();
            last = Some(out);
        }
        match last {
            Some(mut out) => {
                out.status = QpStatus::IterationLimit;
                Ok(self.finish(rows, out))
            }
            None => Ok(self.finish(
                rows,
                DualOut::new(QpStatus::IterationLimit, center, iterations),
            )),
        }
    }

    /// Whether `d` (step of the proximal loop) certifies unboundedness.
    fn unbounded_ray(&self, rows: &[NRow], d: &[f64], dn: f64) -> Option<Vec<f64>> {
        let n = self.n;
        let d: Vec<f64> = d.iter().map(|v| v / dn).collect();
        let tol = 1e-9;
        let gd = dot(&self.g, &d);
        let gn = self.g.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if gd >= -tol * gn.max(1e-300) || gn == 0.0 {
            return None;
        }
        let hd = matvec(&self.h, &d, n);
        if hd.iter().any(|v| v.abs() > tol * self.hscale.max(1.0)) {
            return None;
        }
        for r in rows {
            let nd = r.dot(&d);
            if (r.eq && nd.abs() > tol) || (!r.eq && nd < -tol) {
                return None;
            }
        }
        Some(d)
    }

    /// Solves the equality-constrained QP on `active` with the true H; returns it if it is
    /// feasible for all rows with inequality multipliers ≥ 0.
    fn polish(&self, rows: &[NRow], active: &[usize]) -> Option<DualOut> {
        let n = self.n;
        let q = active.len();
        let dim = n + q;
        // [H  -N][x]   [-g]
        // [Nᵀ  0][u] = [ b]
        let mut k = vec![0.0; dim * dim];
        let mut rhs = vec![0.0; dim];
        for i in 0..n {
            k[i * dim..i * dim + n].copy_from_slice(&self.h[i * n..(i + 1) * n]);
            rhs[i] = -self.g[i];
        }
        for (c, &ri) in active.iter().enumerate() {
            let r = &rows[ri];
            for i in 0..n {
                let v = match &r.n {
                    Normal::Dense(a) => a[i],
                    Normal::Unit(j, s) => {
                        if *j == i {
                            *s
                        } else {
                            0.0
                        }
                    }
                };
                k[i * dim + n + c] = -v;
                k[(n + c) * dim + i] = v;
            }
            rhs[n + c] = r.b;
        }
        let sol = solve_dense(k, rhs, dim, 1e-13)?;
        let x = sol[..n].to_vec();
        let u = sol[n..].to_vec();
        let tol = self.settings.feas_tol;
        for (c, &ri) in active.iter().enumerate() {
            if !rows[ri].eq && u[c] < -tol {
                return None;
            }
        }
        for r in rows {
            let s = r.dot(&x) - r.b;
            if s < -r.tol(tol) || (r.eq && s > r.tol(tol)) {
                return None;
            }
        }
        let mut out = DualOut::new(QpStatus::Optimal, x, 0);
        out.active = active.to_vec();
        out.u = u;
        Some(out)
    }

    /// The Goldfarb–Idnani dual method for ½xᵀ(H+ρI)x + linᵀx.
    fn dual(&self, rows: &[NRow], lin: &[f64], warm: &[usize]) -> DualOut {
        let n = self.n;
        let tol = self.settings.feas_tol;
        let mut st = GiState {
            n,
            j: self.j0.clone(),
            r: vec![0.0; n * n],
            iq: 0,
            r_norm: 1.0,
            active: Vec::new(),
            u: Vec::new(),
            in_active: vec![false; rows.len()],
        };
        // x = −G⁻¹ lin = −J0 J0ᵀ lin.
        let jt: Vec<f64> = (0..n)
            .map(|c| (0..n).map(|k| self.j0[k * n + c] * lin[k]).sum())
            .collect();
        let mut x: Vec<f64> = (0..n)
            .map(|k| -(0..n).map(|c| self.j0[k * n + c] * jt[c]).sum::<f64>())
            .collect();
        let mut iters = 0usize;
        let mut d = vec![0.0; n];
        let mut z = vec![0.0; n];
        let mut rv = vec![0.0; n];

        // Equalities first, in index order.
        for (p, row) in rows.iter().enumerate() {
            if !row.eq {
                continue;
            }
            iters += 1;
            st.directions(row, &mut d, &mut z, &mut rv);
            let s = row.dot(&x) - row.b;
            let zn = dot(&z, &n_dense(row, n));
            if zn.abs() <= DEPENDENCE_TOL {
                if s.abs() <= row.tol(tol) {
                    continue; // redundant
                }
                let mut conflict: Vec<usize> = st.active.clone();
                conflict.push(p);
                return DualOut::infeasible(conflict, x, iters);
            }
            let t = -s / zn;
            for i in 0..n {
                x[i] += t * z[i];
            }
            for i in 0..st.iq {
                st.u[i] -= t * rv[i];
            }
            if !st.add(&d, p, t) {
                return DualOut::new(QpStatus::NumericalTrouble, x, iters);
            }
        }

        let mut warm_pos = 0usize;
        loop {
            if iters >= self.settings.max_iter {
                let mut o = DualOut::new(QpStatus::IterationLimit, x, iters);
                o.active = st.active.clone();
                o.u = st.u.clone();
                return o;
            }
            // Pick the constraint to add: the most violated warm-start constraint first
            // (the same rule as below, so the warm path takes the cold path's steps minus
            // the search over all rows), then the most violated of all (ties: lowest index).
            let mut pick: Option<usize> = None;
            if warm_pos < warm.len() {
                let mut worst = 0.0;
                let mut any_left = false;
                for &p in warm {
                    let Some(row) = rows.get(p) else { continue };
                    if row.eq || st.in_active[p] {
                        continue;
                    }
                    any_left = true;
                    let s = row.dot(&x) - row.b;
                    if s < -row.tol(tol) {
                        let v = s / (1.0 + row.b.abs());
                        if v < worst || (v == worst && pick.is_some_and(|q| p < q)) {
                            worst = v;
                            pick = Some(p);
                        }
                    }
                }
                if pick.is_none() || !any_left {
                    warm_pos = warm.len(); // the warm set is satisfied: switch to all rows
                }
            }
            if pick.is_none() {
                let mut worst = 0.0;
                for (p, row) in rows.iter().enumerate() {
                    if row.eq || st.in_active[p] {
                        continue;
                    }
                    let s = row.dot(&x) - row.b;
                    if s < -row.tol(tol) {
                        let v = s / (1.0 + row.b.abs());
                        if v < worst {
                            worst = v;
                            pick = Some(p);
                        }
                    }
                }
            }
            let Some(p) = pick else {
                if x.iter().any(|v| !v.is_finite()) {
                    return DualOut::new(QpStatus::NumericalTrouble, x, iters);
                }
                let mut o = DualOut::new(QpStatus::Optimal, x, iters);
                o.active = st.active.clone();
                o.u = st.u.clone();
                return o;
            };
            let row = &rows[p];
            let np = n_dense(row, n);
            let mut up = 0.0;
            loop {
                iters += 1;
                if iters > self.settings.max_iter {
                    let mut o = DualOut::new(QpStatus::IterationLimit, x, iters);
                    o.active = st.active.clone();
                    o.u = st.u.clone();
                    return o;
                }
                let s = row.dot(&x) - row.b;
                st.directions(row, &mut d, &mut z, &mut rv);
                // Partial (dual) step: the first active inequality whose multiplier hits 0.
                let mut t1 = f64::INFINITY;
                let mut l: Option<usize> = None;
                for i in 0..st.iq {
                    if rows[st.active[i]].eq {
                        continue;
                    }
                    if rv[i] > DEPENDENCE_TOL {
                        let t = st.u[i] / rv[i];
                        if t < t1 {
                            t1 = t;
                            l = Some(i);
                        }
                    }
                }
                let zn = dot(&z, &np);
                let t2 = if zn > DEPENDENCE_TOL {
                    -s / zn
                } else {
                    f64::INFINITY
                };
                let Some(lpos) = l.filter(|_| t1 < t2) else {
                    if t2.is_infinite() {
                        // p depends on the active normals and nothing can be released.
                        let mut conflict: Vec<usize> = (0..st.iq)
                            .filter(|&i| rows[st.active[i]].eq || rv[i].abs() > DEPENDENCE_TOL)
                            .map(|i| st.active[i])
                            .collect();
                        conflict.push(p);
                        return DualOut::infeasible(conflict, x, iters);
                    }
                    // Full step: p becomes active.
                    for i in 0..n {
                        x[i] += t2 * z[i];
                    }
                    for i in 0..st.iq {
                        st.u[i] -= t2 * rv[i];
                    }
                    up += t2;
                    if !st.add(&d, p, up) {
                        return DualOut::new(QpStatus::NumericalTrouble, x, iters);
                    }
                    break;
                };
                // Partial step, then drop constraint l.
                if t2.is_finite() {
                    for i in 0..n {
                        x[i] += t1 * z[i];
                    }
                }
                for i in 0..st.iq {
                    st.u[i] -= t1 * rv[i];
                }
                up += t1;
                st.drop(lpos);
            }
        }
    }

    fn finish_infeasible(&self, conflict: Vec<ConstraintId>, x: Vec<f64>, it: usize) -> QpSolution {
        QpSolution {
            status: QpStatus::Infeasible,
            objective: self.objective(&x),
            x,
            active: Vec::new(),
            multipliers: Vec::new(),
            conflict,
            ray: Vec::new(),
            iterations: it,
            kkt: KktResiduals::default(),
        }
    }

    /// ½xᵀHx + gᵀx.
    pub fn objective(&self, x: &[f64]) -> f64 {
        if x.len() != self.n {
            return f64::NAN;
        }
        let hx = matvec(&self.h, x, self.n);
        0.5 * dot(x, &hx) + dot(&self.g, x)
    }

    fn finish(&self, rows: &[NRow], out: DualOut) -> QpSolution {
        let n = self.n;
        let mut conflict: Vec<ConstraintId> = out.conflict.iter().map(|&i| rows[i].id).collect();
        conflict.sort_unstable();
        conflict.dedup();
        // KKT residuals with the true H.
        let mut grad: Vec<f64> = matvec(&self.h, &out.x, n);
        for i in 0..n {
            grad[i] += self.g[i];
        }
        let mut dual: f64 = 0.0;
        let mut comp: f64 = 0.0;
        for (k, &ri) in out.active.iter().enumerate() {
            let r = &rows[ri];
            let u = out.u.get(k).copied().unwrap_or(0.0);
            match &r.n {
                Normal::Dense(a) => {
                    for i in 0..n {
                        grad[i] -= u * a[i];
                    }
                }
                Normal::Unit(j, s) => grad[*j] -= u * s,
            }
            if !r.eq {
                dual = dual.max(-u);
                comp = comp.max((u * (r.dot(&out.x) - r.b)).abs());
            }
        }
        let mut primal: f64 = 0.0;
        for r in rows {
            let s = r.dot(&out.x) - r.b;
            primal = primal.max(-s);
            if r.eq {
                primal = primal.max(s.abs());
            }
        }
        let stationarity = grad.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut pairs: Vec<(ConstraintId, f64)> = out
            .active
            .iter()
            .enumerate()
            .map(|(k, &ri)| {
                (
                    rows[ri].id,
                    rows[ri].mult * out.u.get(k).copied().unwrap_or(0.0),
                )
            })
            .collect();
        pairs.sort_by_key(|a| a.0);
        QpSolution {
            status: out.status,
            objective: self.objective(&out.x),
            active: pairs.iter().map(|p| p.0).collect(),
            multipliers: pairs.iter().map(|p| p.1).collect(),
            conflict,
            ray: Vec::new(),
            iterations: out.iterations,
            kkt: KktResiduals {
                primal: primal.max(0.0),
                stationarity,
                dual,
                complementarity: comp,
            },
            x: out.x,
        }
    }
}

/// A row's normal as a dense vector.
fn n_dense(row: &NRow, n: usize) -> Vec<f64> {
    match &row.n {
        Normal::Dense(a) => a.clone(),
        Normal::Unit(i, s) => {
            let mut v = vec![0.0; n];
            v[*i] = *s;
            v
        }
    }
}

/// Output of one dual solve (indices into the internal rows).
struct DualOut {
    status: QpStatus,
    x: Vec<f64>,
    active: Vec<usize>,
    u: Vec<f64>,
    conflict: Vec<usize>,
    iterations: usize,
}

impl DualOut {
    fn new(status: QpStatus, x: Vec<f64>, iterations: usize) -> Self {
        Self {
            status,
            x,
            active: Vec::new(),
            u: Vec::new(),
            conflict: Vec::new(),
            iterations,
        }
    }

    fn infeasible(conflict: Vec<usize>, x: Vec<f64>, iterations: usize) -> Self {
        let mut o = Self::new(QpStatus::Infeasible, x, iterations);
        o.conflict = conflict;
        o
    }
}

/// The factorization state of the dual method: J = L⁻ᵀQ and R (upper triangular, the first
/// `iq` columns used), with the active rows and their multipliers.
struct GiState {
    n: usize,
    j: Vec<f64>,
    r: Vec<f64>,
    iq: usize,
    r_norm: f64,
    active: Vec<usize>,
    u: Vec<f64>,
    in_active: Vec<bool>,
}

impl GiState {
    /// d = Jᵀn, z = J₂d₂ (primal step), r = R⁻¹d₁ (dual step).
    fn directions(&self, row: &NRow, d: &mut [f64], z: &mut [f64], rv: &mut [f64]) {
        let n = self.n;
        match &row.n {
            Normal::Dense(a) => {
                d.fill(0.0);
                for (k, &ak) in a.iter().enumerate() {
                    if ak != 0.0 {
                        let jr = &self.j[k * n..(k + 1) * n];
                        for (dj, &jv) in d.iter_mut().zip(jr) {
                            *dj += jv * ak;
                        }
                    }
                }
            }
            Normal::Unit(i, s) => {
                let jr = &self.j[i * n..(i + 1) * n];
                for (dj, &jv) in d.iter_mut().zip(jr) {
                    *dj = jv * s;
                }
            }
        }
        let iq = self.iq;
        for k in 0..n {
            let jr = &self.j[k * n..(k + 1) * n];
            z[k] = jr[iq..].iter().zip(&d[iq..]).map(|(a, b)| a * b).sum();
        }
        for i in (0..iq).rev() {
            let mut s = d[i];
            for jj in (i + 1)..iq {
                s -= self.r[i * n + jj] * rv[jj];
            }
            rv[i] = s / self.r[i * n + i];
        }
    }

    /// Appends constraint `p` (with d = Jᵀn) with multiplier `u`; Givens rotations bring d to
    /// the form (d₁, δ, 0, …). False if p is numerically dependent on the active set.
    fn add(&mut self, d: &[f64], p: usize, u: f64) -> bool {
        let n = self.n;
        let mut d = d.to_vec();
        let iq = self.iq;
        for jcol in ((iq + 1)..n).rev() {
            let (mut cc, mut ss) = (d[jcol - 1], d[jcol]);
            let h = cc.hypot(ss);
            if h == 0.0 {
                continue;
            }
            d[jcol] = 0.0;
            ss /= h;
            cc /= h;
            if cc < 0.0 {
                cc = -cc;
                ss = -ss;
                d[jcol - 1] = -h;
            } else {
                d[jcol - 1] = h;
            }
            let xny = ss / (1.0 + cc);
            for k in 0..n {
                let t1 = self.j[k * n + jcol - 1];
                let t2 = self.j[k * n + jcol];
                let a = t1 * cc + t2 * ss;
                self.j[k * n + jcol - 1] = a;
                self.j[k * n + jcol] = xny * (t1 + a) - t2;
            }
        }
        if iq >= n || d[iq].abs() <= f64::EPSILON * self.r_norm {
            return false;
        }
        for i in 0..=iq {
            self.r[i * n + iq] = d[i];
        }
        self.r_norm = self.r_norm.max(d[iq].abs());
        self.iq += 1;
        self.active.push(p);
        self.u.push(u);
        if let Some(f) = self.in_active.get_mut(p) {
            *f = true;
        }
        true
    }

    /// Removes the active constraint at position `l` and restores R's triangular form.
    fn drop(&mut self, l: usize) {
        let n = self.n;
        let p = self.active.remove(l);
        self.u.remove(l);
        if let Some(f) = self.in_active.get_mut(p) {
            *f = false;
        }
        let iq = self.iq;
        // Shift R's columns left.
        for c in l..iq - 1 {
            for rr in 0..n {
                self.r[rr * n + c] = self.r[rr * n + c + 1];
            }
        }
        for rr in 0..n {
            self.r[rr * n + iq - 1] = 0.0;
        }
        self.iq -= 1;
        let iq = self.iq;
        for jj in l..iq {
            let (mut cc, mut ss) = (self.r[jj * n + jj], self.r[(jj + 1) * n + jj]);
            let h = cc.hypot(ss);
            if h == 0.0 {
                continue;
            }
            cc /= h;
            ss /= h;
            self.r[(jj + 1) * n + jj] = 0.0;
            if cc < 0.0 {
                self.r[jj * n + jj] = -h;
                cc = -cc;
                ss = -ss;
            } else {
                self.r[jj * n + jj] = h;
            }
            let xny = ss / (1.0 + cc);
            for k in (jj + 1)..iq {
                let t1 = self.r[jj * n + k];
                let t2 = self.r[(jj + 1) * n + k];
                let a = t1 * cc + t2 * ss;
                self.r[jj * n + k] = a;
                self.r[(jj + 1) * n + k] = xny * (t1 + a) - t2;
            }
            for k in 0..n {
                let t1 = self.j[k * n + jj];
                let t2 = self.j[k * n + jj + 1];
                let a = t1 * cc + t2 * ss;
                self.j[k * n + jj] = a;
                self.j[k * n + jj + 1] = xny * (a + t1) - t2;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::testutil::{Rng, psd};

    fn inf_bounds(n: usize) -> (Vec<f64>, Vec<f64>) {
        (vec![f64::NEG_INFINITY; n], vec![f64::INFINITY; n])
    }

    fn qp(n: usize, h: Vec<f64>, g: Vec<f64>, cons: Vec<LinearConstraint>) -> Qp {
        let (lower, upper) = inf_bounds(n);
        Qp {
            n,
            h,
            g,
            constraints: cons,
            lower,
            upper,
        }
    }

    /// Plants a KKT point: x*, active rows with λ > 0, inactive rows with slack, then g.
    fn planted(rng: &mut Rng, n: usize) -> (Qp, Vec<f64>) {
        let h = psd(rng, n, n, 0.5);
        let xs = rng.vec(n, -2.0, 2.0);
        let mut grad_c = vec![0.0; n]; // Σ λ ∇c
        let mut cons = Vec::new();
        let me = rng.below(n / 2 + 1);
        let mi = rng.below(2 * n + 1);
        for _ in 0..me {
            let a = rng.vec(n, -1.0, 1.0);
            let lam = rng.range(-1.0, 1.0);
            for i in 0..n {
                grad_c[i] += lam * a[i];
            }
            let b = dot(&a, &xs);
            cons.push(LinearConstraint {
                a,
                sense: Sense::Eq,
                b,
            });
        }
        let mut active_in = 0;
        for _ in 0..mi {
            let a = rng.vec(n, -1.0, 1.0);
            let ax = dot(&a, &xs);
            if active_in + me < n && rng.unit() < 0.5 {
                active_in += 1;
                let lam = rng.range(0.1, 2.0);
                for i in 0..n {
                    grad_c[i] += lam * a[i];
                }
                cons.push(LinearConstraint {
                    a,
                    sense: Sense::Le,
                    b: ax,
                });
            } else {
                cons.push(LinearConstraint {
                    a,
                    sense: Sense::Le,
                    b: ax + rng.range(0.1, 1.0),
                });
            }
        }
        let hx = matvec(&h, &xs, n);
        let g: Vec<f64> = (0..n).map(|i| -hx[i] - grad_c[i]).collect();
        (qp(n, h, g, cons), xs)
    }

    #[test]
    fn planted_kkt_points_are_recovered() {
        let mut rng = Rng(11);
        for t in 0..300 {
            let n = 1 + t % 12;
            let (p, xs) = planted(&mut rng, n);
            let s = p.solve(&QpOptions::default(), None).unwrap();
            assert_eq!(s.status, QpStatus::Optimal, "trial {t}");
            for i in 0..n {
                assert!(
                    (s.x[i] - xs[i]).abs() < 1e-7,
                    "trial {t}: {:?} vs {:?}",
                    s.x,
                    xs
                );
            }
            assert!(s.kkt.primal < 1e-8 && s.kkt.stationarity < 1e-8 && s.kkt.dual < 1e-8);
            // Warm start from the optimal active set and from a scrambled one: same answer.
            for warm in [
                WarmStart {
                    active: s.active.clone(),
                    x: None,
                },
                WarmStart {
                    active: (0..p.constraints.len())
                        .rev()
                        .map(ConstraintId::Row)
                        .collect(),
                    x: None,
                },
            ] {
                let w = p.solve(&QpOptions::default(), Some(&warm)).unwrap();
                assert_eq!(w.status, QpStatus::Optimal);
                assert!((w.objective - s.objective).abs() <= 1e-9 * (1.0 + s.objective.abs()));
            }
        }
    }

    /// Brute force: every subset of ≤ n constraints as the active set; the feasible KKT
    /// point with non-negative multipliers is the optimum.
    fn brute(p: &Qp) -> Option<f64> {
        let n = p.n;
        let m = p.constraints.len();
        let mut best: Option<f64> = None;
        for mask in 0u32..(1 << m) {
            let act: Vec<usize> = (0..m).filter(|&i| mask >> i & 1 == 1).collect();
            if act.len() > n {
                continue;
            }
            let q = act.len();
            let dim = n + q;
            let mut k = vec![0.0; dim * dim];
            let mut rhs = vec![0.0; dim];
            for i in 0..n {
                k[i * dim..i * dim + n].copy_from_slice(&p.h[i * n..(i + 1) * n]);
                rhs[i] = -p.g[i];
            }
            for (c, &ci) in act.iter().enumerate() {
                for i in 0..n {
                    k[i * dim + n + c] = p.constraints[ci].a[i];
                    k[(n + c) * dim + i] = p.constraints[ci].a[i];
                }
                rhs[n + c] = p.constraints[ci].b;
            }
            let Some(sol) = solve_dense(k, rhs, dim, 1e-12) else {
                continue;
            };
            let x = &sol[..n];
            let ok_dual = act
                .iter()
                .enumerate()
                .all(|(c, &ci)| p.constraints[ci].sense == Sense::Eq || sol[n + c] >= -1e-9);
            let ok_primal = p.constraints.iter().enumerate().all(|(ci, c)| {
                let ax = dot(&c.a, x);
                match c.sense {
                    Sense::Eq => act.contains(&ci) || (ax - c.b).abs() < 1e-9,
                    Sense::Le => ax <= c.b + 1e-9,
                }
            });
            let eq_all = p
                .constraints
                .iter()
                .enumerate()
                .all(|(ci, c)| c.sense != Sense::Eq || act.contains(&ci));
            if ok_dual && ok_primal && eq_all {
                let hx = matvec(&p.h, x, n);
                let f = 0.5 * dot(x, &hx) + dot(&p.g, x);
                best = Some(best.map_or(f, |b: f64| b.min(f)));
            }
        }
        best
    }

    #[test]
    fn matches_brute_force_over_active_sets() {
        let mut rng = Rng(5);
        let mut infeasible_seen = 0;
        for t in 0..400 {
            let n = 1 + t % 4;
            let m = 1 + rng.below(7);
            let h = psd(&mut rng, n, n, 0.2);
            let g = rng.vec(n, -3.0, 3.0);
            let cons: Vec<LinearConstraint> = (0..m)
                .map(|_| LinearConstraint {
                    a: rng.vec(n, -1.0, 1.0),
                    sense: if rng.unit() < 0.15 {
                        Sense::Eq
                    } else {
                        Sense::Le
                    },
                    b: rng.range(-1.0, 1.0),
                })
                .collect();
            let p = qp(n, h, g, cons);
            let s = p.solve(&QpOptions::default(), None).unwrap();
            match brute(&p) {
                Some(f) => {
                    assert_eq!(s.status, QpStatus::Optimal, "trial {t}");
                    assert!(
                        (s.objective - f).abs() < 1e-8 * (1.0 + f.abs()),
                        "trial {t}"
                    );
                }
                None => {
                    infeasible_seen += 1;
                    assert_eq!(s.status, QpStatus::Infeasible, "trial {t}");
                    assert!(!s.conflict.is_empty());
                }
            }
        }
        assert!(infeasible_seen > 0);
    }

    #[test]
    fn degenerate_and_redundant_constraints() {
        // min ½‖x‖² − 2x₀ − 2x₁ with x₀ + x₁ ≤ 1 three times, a redundant equality
        // copy, and a weakly active bound.
        let c = |a: Vec<f64>, sense, b| LinearConstraint { a, sense, b };
        let mut p = qp(
            3,
            vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            vec![-2.0, -2.0, 0.0],
            vec![
                c(vec![1.0, 1.0, 0.0], Sense::Le, 1.0),
                c(vec![1.0, 1.0, 0.0], Sense::Le, 1.0),
                c(vec![2.0, 2.0, 0.0], Sense::Le, 2.0),
                c(vec![1.0, -1.0, 0.0], Sense::Eq, 0.0),
                c(vec![2.0, -2.0, 0.0], Sense::Eq, 0.0),
            ],
        );
        p.lower[2] = 0.0; // active with zero multiplier (x₂ = 0 anyway)
        let s = p.solve(&QpOptions::default(), None).unwrap();
        assert_eq!(s.status, QpStatus::Optimal);
        assert!((s.x[0] - 0.5).abs() < 1e-12 && (s.x[1] - 0.5).abs() < 1e-12);
        assert!(s.x[2].abs() < 1e-12);
        // Inconsistent duplicate equality → infeasible, both rows in the conflict.
        p.constraints[4].b = 1.0;
        let s = p.solve(&QpOptions::default(), None).unwrap();
        assert_eq!(s.status, QpStatus::Infeasible);
        assert!(s.conflict.contains(&ConstraintId::Row(3)));
        assert!(s.conflict.contains(&ConstraintId::Row(4)));
    }

    #[test]
    fn infeasible_bounds_and_rows() {
        // x ≥ 1 (row) and x ≤ 0 (bound).
        let mut p = qp(
            1,
            vec![1.0],
            vec![0.0],
            vec![LinearConstraint {
                a: vec![-1.0],
                sense: Sense::Le,
                b: -1.0,
            }],
        );
        p.upper[0] = 0.0;
        let s = p.solve(&QpOptions::default(), None).unwrap();
        assert_eq!(s.status, QpStatus::Infeasible);
        assert_eq!(
            s.conflict,
            vec![ConstraintId::Row(0), ConstraintId::Upper(0)]
        );
        // 0·x ≤ −1.
        let p = qp(
            1,
            vec![1.0],
            vec![0.0],
            vec![LinearConstraint {
                a: vec![0.0],
                sense: Sense::Le,
                b: -1.0,
            }],
        );
        let s = p.solve(&QpOptions::default(), None).unwrap();
        assert_eq!(s.status, QpStatus::Infeasible);
    }

    #[test]
    fn semidefinite_bounded_and_unbounded() {
        // H = diag(1, 0): min ½x₀² − x₁ with x₁ ≤ 3 → x₁ = 3, objective −3.
        let mut p = qp(2, vec![1.0, 0.0, 0.0, 0.0], vec![1.0, -1.0], Vec::new());
        p.upper[1] = 3.0;
        let s = p.solve(&QpOptions::default(), None).unwrap();
        assert_eq!(s.status, QpStatus::Optimal);
        assert!((s.objective - (-0.5 - 3.0)).abs() < 1e-9, "{s:?}");
        // Without the bound: unbounded along +x₁.
        p.upper[1] = f64::INFINITY;
        let s = p.solve(&QpOptions::default(), None).unwrap();
        assert_eq!(s.status, QpStatus::Unbounded);
        assert!(s.ray[1] > 0.0 && s.ray[0].abs() < 1e-9);
        // An LP: min −x₀ − x₁ on the box [0,1]² with x₀ + 2x₁ ≤ 2 → (1, ½).
        let mut p = qp(
            2,
            vec![0.0; 4],
            vec![-1.0, -1.0],
            vec![LinearConstraint {
                a: vec![1.0, 2.0],
                sense: Sense::Le,
                b: 2.0,
            }],
        );
        p.lower = vec![0.0; 2];
        p.upper = vec![1.0; 2];
        let s = p.solve(&QpOptions::default(), None).unwrap();
        assert_eq!(s.status, QpStatus::Optimal);
        assert!((s.objective + 1.5).abs() < 1e-9, "{s:?}");
    }

    #[test]
    fn random_semidefinite_matches_brute_force() {
        let mut rng = Rng(77);
        for t in 0..150 {
            let n = 2 + t % 3;
            let h = psd(&mut rng, n, n - 1, 0.0);
            let g = rng.vec(n, -1.0, 1.0);
            let mut p = qp(n, h, g, Vec::new());
            // A box keeps it bounded.
            p.lower = vec![-1.0; n];
            p.upper = vec![1.0; n];
            for _ in 0..rng.below(3) {
                p.constraints.push(LinearConstraint {
                    a: rng.vec(n, -1.0, 1.0),
                    sense: Sense::Le,
                    b: rng.range(0.0, 1.0),
                });
            }
            // Brute force needs the box as rows.
            let mut bp = p.clone();
            for i in 0..n {
                let mut e = vec![0.0; n];
                e[i] = 1.0;
                bp.constraints.push(LinearConstraint {
                    a: e.clone(),
                    sense: Sense::Le,
                    b: 1.0,
                });
                e[i] = -1.0;
                bp.constraints.push(LinearConstraint {
                    a: e,
                    sense: Sense::Le,
                    b: 1.0,
                });
            }
            bp.lower = vec![f64::NEG_INFINITY; n];
            bp.upper = vec![f64::INFINITY; n];
            let f = brute(&bp).unwrap();
            let s = p.solve(&QpOptions::default(), None).unwrap();
            assert_eq!(s.status, QpStatus::Optimal, "trial {t}");
            assert!(
                (s.objective - f).abs() < 1e-7 * (1.0 + f.abs()),
                "trial {t}: {} vs {f} {s:?} {p:?}",
                s.objective
            );
        }
    }

    #[test]
    fn typed_errors() {
        let p = qp(2, vec![1.0, 2.0, 0.0, 1.0], vec![0.0; 2], Vec::new());
        assert!(matches!(
            p.solve(&QpOptions::default(), None),
            Err(MiqpError::NotSymmetric { .. })
        ));
        let p = qp(2, vec![1.0, 0.0, 0.0, -1.0], vec![0.0; 2], Vec::new());
        assert!(matches!(
            p.solve(&QpOptions::default(), None),
            Err(MiqpError::NotPsd { .. })
        ));
        let p = qp(2, vec![1.0, 0.0, 0.0, 1.0], vec![f64::NAN, 0.0], Vec::new());
        assert!(matches!(
            p.solve(&QpOptions::default(), None),
            Err(MiqpError::NonFinite { .. })
        ));
        let p = qp(2, vec![1.0, 0.0, 0.0, 1.0], vec![0.0], Vec::new());
        assert!(matches!(
            p.solve(&QpOptions::default(), None),
            Err(MiqpError::DimensionMismatch { .. })
        ));
    }
}
