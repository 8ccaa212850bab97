//! Options of the exact detector.

use crate::error::OptionError;
use crate::input::ReadAs;
use serde::{Deserialize, Serialize};

/// Options of the exact detector ([`crate::detect_exact`]); `Default` gives the documented
/// defaults, and in JSON a missing field takes its default.
///
/// # Examples
/// ```
/// use symcore::ExactOptions;
/// let opts: ExactOptions = serde_json::from_str(r#"{"eps": 0.01}"#).unwrap();
/// assert_eq!((opts.eps, opts.axis), (0.01, None));
/// assert!(serde_json::from_str::<ExactOptions>(r#"{"epsilon": 0.01}"#).is_err());
/// let mut opts = ExactOptions::default();
/// opts.axis = Some([0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// assert_eq!(opts.validate().unwrap_err().name, "axis");
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct ExactOptions {
    /// Length tolerance relative to the minimum-enclosing-circle radius, in `(0, 1)`.
    /// Default `1e-3`.
    pub eps: f64,
    /// Absolute angle tolerance floor in degrees, in `[0, 180)`. Default `0.01`.
    pub angle_tol_deg: f64,
    /// The axis `[px, py, pz, dx, dy, dz]` (a point and a non-zero direction) for 3D axial
    /// symmetry of a point set: the rotations about it and the mirror planes containing it.
    /// Needed for 3D points that are not planar; default none.
    pub axis: Option<[f64; 6]>,
    /// List at most this many operations (the group is verified whole anyway; any operation
    /// can still be built with [`crate::ExactResult::operation`]). The generators — the
    /// rotation by 360°/k and one mirror — are always listed. Default 64.
    pub max_listed_operations: usize,
    /// List operations only while their permutations hold at most this many entries in
    /// total (a regular million-gon has two million operations of a million entries each);
    /// the generators are listed regardless. Default `4_000_000`.
    pub max_permutation_entries: usize,
}

impl Default for ExactOptions {
    fn default() -> Self {
        Self {
            eps: 1e-3,
            angle_tol_deg: 0.01,
            axis: None,
            max_listed_operations: 64,
            max_permutation_entries: 4_000_000,
        }
    }
}

impl ExactOptions {
    /// The defaults with another `eps`.
    pub fn with_eps(eps: f64) -> Self {
        Self {
            eps,
            ..Self::default()
        }
    }

    /// Rejects absurd values, naming the option.
    ///
    /// # Errors
    /// [`OptionError`] for `eps` NaN, ≤ 0 or ≥ 1, `angle_tol_deg` NaN, < 0 or ≥ 180, or an
    /// `axis` with a non-finite number or a zero direction.
    pub fn validate(&self) -> Result<(), OptionError> {
        if !(self.eps > 0.0 && self.eps < 1.0) {
            return Err(OptionError::new(
                "eps",
                self.eps,
                "must be a number in (0, 1) (relative to the enclosing-circle radius)",
            ));
        }
        if !(self.angle_tol_deg >= 0.0 && self.angle_tol_deg < 180.0) {
            return Err(OptionError::new(
                "angle_tol_deg",
                self.angle_tol_deg,
                "must be a number of degrees in [0, 180)",
            ));
        }
        if let Some(axis) = self.axis {
            let bad = |why: &str| OptionError::new("axis", format!("{axis:?}"), why);
            if axis.iter().any(|v| !v.is_finite()) {
                return Err(bad("all six numbers must be finite"));
            }
            if glam::DVec3::new(axis[3], axis[4], axis[5]).length_squared() == 0.0 {
                return Err(bad("the direction must be non-zero"));
            }
        }
        Ok(())
    }

    /// How the exact detector reads a text ([`crate::read_input`]): the points when an axis
    /// is given (axial symmetry is a property of points), else the shape, or the points of
    /// a text that holds no shape.
    pub fn read_as(&self) -> ReadAs {
        if self.axis.is_some() {
            ReadAs::Points
        } else {
            ReadAs::ShapeOrPoints
        }
    }
}
