//! The problem JSON format of `sym miqp` (see `docs/miqp.md`).
//!
//! ```json
//! {"n": 2, "m": 2,
//!  "h": [[2, 0], [0, 2]], "g": [-2, -2], "c": [-0.5, -0.8], "constant": 0,
//!  "lower": [-5, null], "upper": null,
//!  "linear": [{"a": [1, 1], "sense": "le", "b": 3}],
//!  "indicators": [{"z": 0, "a": [1, 0], "sense": "eq", "b": 0}],
//!  "binary_linear": [{"z": [0, 1], "sense": "le", "b": 1}],
//!  "mixed": [{"a": [1, 0], "d": [0, 1], "sense": "le", "b": 2}]}
//! ```
//!
//! `n` and `m` are required; `h` (rows of an n×n symmetric PSD matrix, objective ½xᵀhx),
//! `g`, `c` default to zeros, `constant` to 0, `lower`/`upper` (the whole array, or single
//! entries, `null` = unbounded) to none, the constraint lists to empty. `binary_linear.coef`
//! defaults to all ones. `name` and `comment` are accepted and ignored; any other field is an
//! error, so a misspelt constraint list is not silently dropped.

use super::error::MiqpError;
use super::problem::{BinaryLinear, Indicator, LinearConstraint, MixedConstraint, Problem};
use serde::{Deserialize, Serialize};

/// The problem as it appears in JSON (see the module docs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProblemJson {
    /// Free-form name (ignored by the solver).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free-form comment (ignored by the solver).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comment: Option<String>,
    /// Number of continuous variables.
    pub n: usize,
    /// Number of binaries.
    pub m: usize,
    /// Rows of H (n×n); absent or `null` = 0.
    #[serde(default)]
    pub h: Option<Vec<Vec<f64>>>,
    /// Linear term in x; absent or `null` = 0.
    #[serde(default)]
    pub g: Option<Vec<f64>>,
    /// Cost of each binary; absent or `null` = 0.
    #[serde(default)]
    pub c: Option<Vec<f64>>,
    /// Objective constant.
    #[serde(default)]
    pub constant: f64,
    /// Lower bounds (`null` entries or a `null` array = none).
    #[serde(default)]
    pub lower: Option<Vec<Option<f64>>>,
    /// Upper bounds (`null` entries or a `null` array = none).
    #[serde(default)]
    pub upper: Option<Vec<Option<f64>>>,
    /// Linear constraints in x.
    #[serde(default)]
    pub linear: Vec<LinearConstraint>,
    /// Indicator constraints.
    #[serde(default)]
    pub indicators: Vec<Indicator>,
    /// Linear constraints in z.
    #[serde(default)]
    pub binary_linear: Vec<BinaryLinear>,
    /// Mixed constraints aᵀx + dᵀz (=|≤) b.
    #[serde(default)]
    pub mixed: Vec<MixedConstraint>,
}

impl ProblemJson {
    /// Converts to a validated [`Problem`].
    ///
    /// # Errors
    /// Wrong lengths, bad indices, non-finite numbers, non-symmetric or non-PSD `h`.
    pub fn to_problem(&self) -> Result<Problem, MiqpError> {
        let (n, m) = (self.n, self.m);
        let mut p = Problem::new(n, m);
        if let Some(rows) = &self.h {
            p = p.h_rows(rows)?;
        }
        if let Some(g) = &self.g {
            p.g = g.clone();
        }
        if let Some(c) = &self.c {
            p.c = c.clone();
        }
        p.constant = self.constant;
        if let Some(l) = &self.lower {
            p.lower = l.iter().map(|v| v.unwrap_or(f64::NEG_INFINITY)).collect();
        }
        if let Some(u) = &self.upper {
            p.upper = u.iter().map(|v| v.unwrap_or(f64::INFINITY)).collect();
        }
        p.linear = self.linear.clone();
        p.indicators = self.indicators.clone();
        p.binary_linear = self.binary_linear.clone();
        p.mixed = self.mixed.clone();
        p.validate()?;
        Ok(p)
    }

    /// The JSON form of a problem (infinite bounds become `null`).
    pub fn from_problem(p: &Problem) -> Self {
        let n = p.n;
        let rows: Vec<Vec<f64>> = (0..n).map(|i| p.h[i * n..(i + 1) * n].to_vec()).collect();
        let finite = |v: &[f64]| -> Option<Vec<Option<f64>>> {
            if v.iter().all(|x| x.is_infinite()) {
                None
            } else {
                Some(v.iter().map(|x| x.is_finite().then_some(*x)).collect())
            }
        };
        Self {
            name: None,
            comment: None,
            n,
            m: p.m,
            h: Some(rows),
            g: Some(p.g.clone()),
            c: Some(p.c.clone()),
            constant: p.constant,
            lower: finite(&p.lower),
            upper: finite(&p.upper),
            linear: p.linear.clone(),
            indicators: p.indicators.clone(),
            binary_linear: p.binary_linear.clone(),
            mixed: p.mixed.clone(),
        }
    }
}

/// Parses and validates a problem from JSON text.
///
/// # Examples
/// ```
/// use symcore::miqp::{json::parse_problem, MiqpOptions, MiqpStatus};
/// let p = parse_problem(r#"{"n": 1, "m": 1, "h": [[2]], "g": [-2], "c": [-0.5],
///     "indicators": [{"z": 0, "a": [1], "sense": "eq", "b": 0.5}]}"#).unwrap();
/// let r = p.solve(&MiqpOptions::default()).unwrap();
/// assert_eq!(r.status, MiqpStatus::Optimal);
/// assert_eq!(r.z, vec![true]); // x = ½ costs ¼ more than x = 1 but z saves ½
/// ```
///
/// # Errors
/// [`MiqpError::Parse`] for malformed JSON (with line and column), otherwise the first
/// validation error of [`ProblemJson::to_problem`].
pub fn parse_problem(text: &str) -> Result<Problem, MiqpError> {
    let pj: ProblemJson =
        serde_json::from_str(text).map_err(|e| MiqpError::Parse(e.to_string()))?;
    pj.to_problem()
}

/// Writes a problem as pretty JSON (the inverse of [`parse_problem`]).
pub fn problem_to_json(p: &Problem) -> String {
    serde_json::to_string_pretty(&ProblemJson::from_problem(p)).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::miqp::Sense;

    #[test]
    fn round_trip_and_defaults() {
        let p = Problem::new(2, 2)
            .h(vec![2.0, 0.5, 0.5, 1.0])
            .g(vec![-1.0, 0.0])
            .c(vec![-0.3, 0.2])
            .lower(vec![-1.0, f64::NEG_INFINITY])
            .indicator(1, vec![1.0, -1.0], Sense::Le, 0.0)
            .at_most_one(vec![0, 1])
            .mixed(vec![1.0, 0.0], vec![0.0, 1.0], Sense::Eq, 1.0);
        let back = parse_problem(&problem_to_json(&p)).unwrap();
        assert_eq!(back, p);
        let bare = parse_problem(r#"{"n": 2, "m": 0}"#).unwrap();
        assert_eq!(bare, Problem::new(2, 0));
    }

    #[test]
    fn errors_say_what_and_where() {
        let e = parse_problem(r#"{"n": 2, "m": 0, "h": [[1, 0]]}"#).unwrap_err();
        assert!(e.to_string().contains("h (rows)"), "{e}");
        let e = parse_problem(r#"{"n": 2, "m": 0, "h": [[1, 2], [2, 1]]}"#).unwrap_err();
        assert!(matches!(e, MiqpError::NotPsd { .. }), "{e}");
        let e = parse_problem(
            r#"{"n": 1, "m": 1, "indicators": [{"z": 3, "a": [1], "sense": "eq", "b": 0}]}"#,
        )
        .unwrap_err();
        assert!(e.to_string().contains("indicators[0].z"), "{e}");
        let e = parse_problem(r#"{"n": 1, "m": 0, "linera": []}"#).unwrap_err();
        assert!(
            matches!(e, MiqpError::Parse(_)) && e.to_string().contains("linera"),
            "{e}"
        );
        let e = parse_problem(r#"{"n": 1, "m": 0, "g": [1e999]}"#).unwrap_err();
        assert!(matches!(e, MiqpError::Parse(_)), "{e}");
        let e = parse_problem(r#"{"n": 1, "m": 0, "lower": [2], "upper": [1]}"#).unwrap_err();
        assert!(matches!(e, MiqpError::CrossedBounds { .. }), "{e}");
        let e = parse_problem("{\"n\": 1,").unwrap_err();
        assert!(e.to_string().contains("line 1"), "{e}");
    }
}
