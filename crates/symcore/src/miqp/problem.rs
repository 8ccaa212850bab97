//! The MIQP problem: data, a by-value builder and `validate()`.
//!
//! minimize ½xᵀHx + gᵀx + cᵀz + constant over continuous x ∈ ℝⁿ and binaries z ∈ {0,1}ᵐ
//! subject to variable bounds, linear constraints in x, indicator constraints
//! (z_k = 1 ⇒ aᵀx = b or ≤ b), linear constraints in z (e.g. Σz ≤ 1 over a set) and
//! optional mixed constraints aᵀx + dᵀz (= | ≤) b.

use super::error::MiqpError;
use serde::{Deserialize, Serialize};

/// Sense of a linear constraint: `aᵀx = b` or `aᵀx ≤ b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sense {
    /// Equality.
    Eq,
    /// Less than or equal.
    Le,
}

/// A linear constraint in x: `aᵀx (=|≤) b`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearConstraint {
    /// Coefficients (length n).
    pub a: Vec<f64>,
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub b: f64,
}

/// An indicator constraint: `z[z] = 1 ⇒ aᵀx (=|≤) b` (nothing is implied when `z[z] = 0`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Indicator {
    /// The binary that switches the constraint on.
    pub z: usize,
    /// Coefficients in x (length n).
    pub a: Vec<f64>,
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub b: f64,
}

/// A linear constraint in the binaries: `Σ coef_i z[z_i] (=|≤) b`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BinaryLinear {
    /// Indices of the binaries involved.
    pub z: Vec<usize>,
    /// Coefficients (same length as `z`); empty means all 1.
    #[serde(default)]
    pub coef: Vec<f64>,
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub b: f64,
}

impl BinaryLinear {
    /// `Σ_{k ∈ z} z_k ≤ 1`.
    pub fn at_most_one(z: Vec<usize>) -> Self {
        Self {
            z,
            coef: Vec::new(),
            sense: Sense::Le,
            b: 1.0,
        }
    }

    /// Coefficient of the i-th member (1 when `coef` is empty).
    pub fn coef_at(&self, i: usize) -> f64 {
        if self.coef.is_empty() {
            1.0
        } else {
            self.coef.get(i).copied().unwrap_or(0.0)
        }
    }
}

/// A mixed constraint `aᵀx + dᵀz (=|≤) b`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MixedConstraint {
    /// Coefficients in x (length n).
    pub a: Vec<f64>,
    /// Coefficients in z (length m).
    pub d: Vec<f64>,
    /// Sense.
    pub sense: Sense,
    /// Right-hand side.
    pub b: f64,
}

/// A mixed-integer convex QP. Build it with [`Problem::new`] and the by-value setters, then
/// [`Problem::validate`] (the solvers validate again on entry).
///
/// `h` is stored row-major (`h[i * n + j]`), must be symmetric and positive semidefinite.
/// Bounds use `-∞` / `+∞` for "none".
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Number of continuous variables.
    pub n: usize,
    /// Number of binaries.
    pub m: usize,
    /// Quadratic term (n×n row-major); the objective has ½xᵀHx.
    pub h: Vec<f64>,
    /// Linear term in x (length n).
    pub g: Vec<f64>,
    /// Cost of each binary (length m).
    pub c: Vec<f64>,
    /// Constant added to the objective.
    pub constant: f64,
    /// Lower bounds on x (length n, `-∞` = none).
    pub lower: Vec<f64>,
    /// Upper bounds on x (length n, `+∞` = none).
    pub upper: Vec<f64>,
    /// Linear constraints in x.
    pub linear: Vec<LinearConstraint>,
    /// Indicator constraints.
    pub indicators: Vec<Indicator>,
    /// Linear constraints in z.
    pub binary_linear: Vec<BinaryLinear>,
    /// Mixed constraints in x and z.
    pub mixed: Vec<MixedConstraint>,
}

impl Problem {
    /// An empty problem: H = 0, g = 0, c = 0, no bounds, no constraints.
    pub fn new(n: usize, m: usize) -> Self {
        Self {
            n,
            m,
            h: vec![0.0; n * n],
            g: vec![0.0; n],
            c: vec![0.0; m],
            constant: 0.0,
            lower: vec![f64::NEG_INFINITY; n],
            upper: vec![f64::INFINITY; n],
            linear: Vec::new(),
            indicators: Vec::new(),
            binary_linear: Vec::new(),
            mixed: Vec::new(),
        }
    }

    /// Sets H from a row-major n×n vector.
    pub fn h(mut self, h: Vec<f64>) -> Self {
        self.h = h;
        self
    }

    /// Sets H from rows.
    ///
    /// # Errors
    /// [`MiqpError::DimensionMismatch`] when there are not n rows of length n.
    pub fn h_rows(mut self, rows: &[Vec<f64>]) -> Result<Self, MiqpError> {
        check_rows("h", rows, self.n)?;
        self.h = rows.concat();
        Ok(self)
    }

    /// Sets g.
    pub fn g(mut self, g: Vec<f64>) -> Self {
        self.g = g;
        self
    }

    /// Sets the binary costs c.
    pub fn c(mut self, c: Vec<f64>) -> Self {
        self.c = c;
        self
    }

    /// Sets the constant.
    pub fn constant(mut self, k: f64) -> Self {
        self.constant = k;
        self
    }

    /// Sets the lower bounds.
    pub fn lower(mut self, l: Vec<f64>) -> Self {
        self.lower = l;
        self
    }

    /// Sets the upper bounds.
    pub fn upper(mut self, u: Vec<f64>) -> Self {
        self.upper = u;
        self
    }

    /// Adds `aᵀx (=|≤) b`.
    pub fn linear(mut self, a: Vec<f64>, sense: Sense, b: f64) -> Self {
        self.linear.push(LinearConstraint { a, sense, b });
        self
    }

    /// Adds `z_k = 1 ⇒ aᵀx (=|≤) b`.
    pub fn indicator(mut self, k: usize, a: Vec<f64>, sense: Sense, b: f64) -> Self {
        self.indicators.push(Indicator { z: k, a, sense, b });
        self
    }

    /// Adds `Σ coef_i z[z_i] (=|≤) b` (empty `coef` = all 1).
    pub fn binary_linear(mut self, z: Vec<usize>, coef: Vec<f64>, sense: Sense, b: f64) -> Self {
        self.binary_linear.push(BinaryLinear { z, coef, sense, b });
        self
    }

    /// Adds `Σ_{k∈z} z_k ≤ 1`.
    pub fn at_most_one(mut self, z: Vec<usize>) -> Self {
        self.binary_linear.push(BinaryLinear::at_most_one(z));
        self
    }

    /// Adds `aᵀx + dᵀz (=|≤) b`.
    pub fn mixed(mut self, a: Vec<f64>, d: Vec<f64>, sense: Sense, b: f64) -> Self {
        self.mixed.push(MixedConstraint { a, d, sense, b });
        self
    }

    /// Checks lengths, indices, finiteness, bound order, symmetry and PSD-ness of H.
    ///
    /// # Errors
    /// The first problem found, as a [`MiqpError`] naming the datum and position.
    pub fn validate(&self) -> Result<(), MiqpError> {
        let (n, m) = (self.n, self.m);
        check_len("h", &self.h, n * n)?;
        check_finite("h", &self.h)?;
        check_len("g", &self.g, n)?;
        check_finite("g", &self.g)?;
        check_len("c", &self.c, m)?;
        check_finite("c", &self.c)?;
        if !self.constant.is_finite() {
            return Err(MiqpError::NonFinite {
                what: "constant".into(),
                index: 0,
            });
        }
        check_len("lower", &self.lower, n)?;
        check_len("upper", &self.upper, n)?;
        for i in 0..n {
            let (l, u) = (self.lower[i], self.upper[i]);
            if l.is_nan() || l == f64::INFINITY {
                return Err(MiqpError::NonFinite {
                    what: "lower".into(),
                    index: i,
                });
            }
            if u.is_nan() || u == f64::NEG_INFINITY {
                return Err(MiqpError::NonFinite {
                    what: "upper".into(),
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
        }
        for (i, c) in self.linear.iter().enumerate() {
            let w = format!("linear[{i}].a");
            check_len(&w, &c.a, n)?;
            check_finite(&w, &c.a)?;
            check_scalar(&format!("linear[{i}].b"), c.b)?;
        }
        for (i, c) in self.indicators.iter().enumerate() {
            if c.z >= m {
                return Err(MiqpError::BadIndex {
                    what: format!("indicators[{i}].z"),
                    index: c.z,
                    limit: m,
                });
            }
            let w = format!("indicators[{i}].a");
            check_len(&w, &c.a, n)?;
            check_finite(&w, &c.a)?;
            check_scalar(&format!("indicators[{i}].b"), c.b)?;
        }
        for (i, c) in self.binary_linear.iter().enumerate() {
            validate_binary_linear(i, c, m)?;
        }
        for (i, c) in self.mixed.iter().enumerate() {
            let w = format!("mixed[{i}].a");
            check_len(&w, &c.a, n)?;
            check_finite(&w, &c.a)?;
            let w = format!("mixed[{i}].d");
            check_len(&w, &c.d, m)?;
            check_finite(&w, &c.d)?;
            check_scalar(&format!("mixed[{i}].b"), c.b)?;
        }
        check_symmetric_psd(&self.h, n)
    }

    /// Objective value ½xᵀHx + gᵀx + cᵀz + constant (lengths must match; extra entries ignored).
    pub fn objective(&self, x: &[f64], z: &[bool]) -> f64 {
        let n = self.n.min(x.len());
        let mut q = 0.0;
        for i in 0..n {
            let row = &self.h[i * self.n..i * self.n + n];
            let hx: f64 = row.iter().zip(x).map(|(a, b)| a * b).sum();
            q += x[i] * (0.5 * hx + self.g[i]);
        }
        let zc: f64 = self
            .c
            .iter()
            .zip(z)
            .map(|(c, &on)| if on { *c } else { 0.0 })
            .sum();
        q + zc + self.constant
    }

    /// Largest violation of any constraint (bounds, linear, active indicators, binary
    /// linear, mixed) at (x, z); 0 when feasible. Wrong lengths give `+∞`.
    pub fn max_violation(&self, x: &[f64], z: &[bool]) -> f64 {
        if x.len() != self.n || z.len() != self.m {
            return f64::INFINITY;
        }
        let dot = |a: &[f64], v: &[f64]| -> f64 { a.iter().zip(v).map(|(p, q)| p * q).sum() };
        let viol = |lhs: f64, sense: Sense, b: f64| -> f64 {
            match sense {
                Sense::Eq => (lhs - b).abs(),
                Sense::Le => (lhs - b).max(0.0),
            }
        };
        let mut v: f64 = 0.0;
        for ((xi, l), u) in x.iter().zip(&self.lower).zip(&self.upper) {
            v = v.max(l - xi).max(xi - u);
        }
        for c in &self.linear {
            v = v.max(viol(dot(&c.a, x), c.sense, c.b));
        }
        for c in &self.indicators {
            if z.get(c.z).copied().unwrap_or(false) {
                v = v.max(viol(dot(&c.a, x), c.sense, c.b));
            }
        }
        let zf: Vec<f64> = z.iter().map(|&b| if b { 1.0 } else { 0.0 }).collect();
        for c in &self.binary_linear {
            let lhs: f64 =
                c.z.iter()
                    .enumerate()
                    .map(|(i, &k)| c.coef_at(i) * zf.get(k).copied().unwrap_or(0.0))
                    .sum();
            v = v.max(viol(lhs, c.sense, c.b));
        }
        for c in &self.mixed {
            v = v.max(viol(dot(&c.a, x) + dot(&c.d, &zf), c.sense, c.b));
        }
        v
    }
}

/// Validates one binary-linear constraint against `m` binaries.
pub(crate) fn validate_binary_linear(
    i: usize,
    c: &BinaryLinear,
    m: usize,
) -> Result<(), MiqpError> {
    if !c.coef.is_empty() {
        check_len(&format!("binary_linear[{i}].coef"), &c.coef, c.z.len())?;
        check_finite(&format!("binary_linear[{i}].coef"), &c.coef)?;
    }
    for &k in &c.z {
        if k >= m {
            return Err(MiqpError::BadIndex {
                what: format!("binary_linear[{i}].z"),
                index: k,
                limit: m,
            });
        }
    }
    check_scalar(&format!("binary_linear[{i}].b"), c.b)
}

/// Checks that `rows` is an n×n table.
pub(crate) fn check_rows(what: &str, rows: &[Vec<f64>], n: usize) -> Result<(), MiqpError> {
    if rows.len() != n {
        return Err(MiqpError::DimensionMismatch {
            what: format!("{what} (rows)"),
            expected: n,
            found: rows.len(),
        });
    }
    for (i, r) in rows.iter().enumerate() {
        if r.len() != n {
            return Err(MiqpError::DimensionMismatch {
                what: format!("{what}[{i}]"),
                expected: n,
                found: r.len(),
            });
        }
    }
    Ok(())
}

fn check_len(what: &str, v: &[f64], expected: usize) -> Result<(), MiqpError> {
    if v.len() != expected {
        return Err(MiqpError::DimensionMismatch {
            what: what.to_string(),
            expected,
            found: v.len(),
        });
    }
    Ok(())
}

pub(crate) fn check_finite(what: &str, v: &[f64]) -> Result<(), MiqpError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(index) => Err(MiqpError::NonFinite {
            what: what.to_string(),
            index,
        }),
        None => Ok(()),
    }
}

fn check_scalar(what: &str, b: f64) -> Result<(), MiqpError> {
    if b.is_finite() {
        Ok(())
    } else {
        Err(MiqpError::NonFinite {
            what: what.to_string(),
            index: 0,
        })
    }
}

/// Relative tolerance for symmetry of H (scaled by the largest |h_ij|).
const SYMMETRY_TOL: f64 = 1e-10;
/// Diagonal shift (relative to n·max|h_ij|) under which a Cholesky of H must succeed:
/// tolerates round-off in PSD matrices built as products, rejects clearly indefinite ones.
const PSD_SHIFT: f64 = 1e-9;

/// Checks that `h` (n×n row-major, right length) is symmetric and PSD up to round-off.
pub(crate) fn check_symmetric_psd(h: &[f64], n: usize) -> Result<(), MiqpError> {
    let scale = h.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for i in 0..n {
        for j in (i + 1)..n {
            let (a, b) = (h[i * n + j], h[j * n + i]);
            if (a - b).abs() > SYMMETRY_TOL * scale.max(1e-300) {
                return Err(MiqpError::NotSymmetric {
                    row: i,
                    col: j,
                    a,
                    b,
                });
            }
        }
    }
    if scale == 0.0 {
        return Ok(());
    }
    let shift = PSD_SHIFT * scale * n as f64;
    let mut l = h.to_vec();
    for i in 0..n {
        l[i * n + i] += shift;
    }
    super::linalg::cholesky_in_place(&mut l, n).map_err(|(pivot, value)| MiqpError::NotPsd {
        pivot,
        value,
        shift,
    })
}
