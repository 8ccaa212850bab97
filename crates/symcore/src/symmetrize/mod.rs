//! Polygon symmetrization (Huang, Stoter, Nan, CAD 2023): make a shape exactly mirror
//! symmetric while changing it as little as possible, and report the symmetric edge pairs
//! and the axis.
//!
//! | module | what it is for |
//! |---|---|
//! | [`frame`] | centre / rotate / normalise so the candidate axis is `x' = 0` |
//! | [`hypotheses`] | candidate edge pairs, endpoint matches, vertex weights (the paper's rules) |
//! | [`oracle`] | closed-form energies of fixed selections and the node lower bound |
//! | [`solve`] | exact branch-and-bound for one axis |
//! | [`dense`] | the generic path: [`crate::miqp`] branch-and-bound on the dense QP (`--qp dense`) |
//! | [`sweep`] | axis sweep (parallel), ranking, continuous refinement, output and report |
//!
//! Entry point: [`symmetrize`] with [`Settings`]; the result is a [`Symmetrized`]
//! (serde, shared by the CLI and the wasm API) plus the symmetrized [`Shape`].
//!
//! # Example
//! ```
//! use glam::DVec2;
//! use symcore::Shape;
//! use symcore::symmetrize::{symmetrize, Settings};
//! // A slightly perturbed kite, symmetric about the Y axis.
//! let s = Shape::polygon(vec![
//!     DVec2::new(0.0, -2.0), DVec2::new(1.05, 0.0), DVec2::new(0.0, 1.0), DVec2::new(-1.0, 0.02),
//! ]);
//! let out = symmetrize(&s, &Settings::default()).unwrap();
//! assert_eq!(out.report.pairs, vec![[0, 3], [1, 2]]);
//! assert!(out.report.axis.angle_deg.abs() < 1.0 || (out.report.axis.angle_deg - 180.0).abs() < 1.0);
//! // The output is exactly symmetric across the reported axis.
//! assert!(out.report.symmetry_error < 1e-9);
//! ```

pub mod dense;
pub mod frame;
pub mod hypotheses;
pub mod oracle;
pub mod solve;
pub mod sweep;

pub use solve::SolveStatus;
pub use sweep::symmetrize_with_progress;

use crate::error::{Error, OptionError};
use crate::shape::Shape;
use glam::DVec2;
use serde::Serialize;

/// Default tolerance weight λ of Eq. 8 (the paper's value).
pub const DEFAULT_LAMBDA: f64 = 300.0;

/// Which axes to try.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(tag = "mode", rename_all = "snake_case")]
pub enum AxisMode {
    /// Sweep `0°, step, 2·step, … < 180°` through the enclosing-circle centre, then refine.
    Sweep,
    /// One axis angle (degrees, direction `(−sin θ, cos θ)`) through the enclosing-circle centre.
    Angle {
        /// θ in degrees.
        angle_deg: f64,
    },
    /// One axis through a point with a direction (input coordinates).
    Line {
        /// A point on the axis.
        point: [f64; 2],
        /// The axis direction (any non-zero length).
        direction: [f64; 2],
    },
    /// The paper's fixed mode: the vertical axis through the enclosing-circle centre.
    Y,
}

/// How sweep angles are ranked.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Residual {
    /// `E_d − λ·|selected|` (equivalently `E_d + λ/2` per unpaired edge): does not depend on
    /// how many candidates an angle happens to have.
    Unbiased,
    /// The paper's Eq. 8 value, which counts λ per *unselected candidate* and so prefers
    /// angles with few candidates.
    Paper,
}

/// Which node relaxation solves each axis's MIQP.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QpBackend {
    /// Closed-form component solution and matching bound ([`oracle`], [`solve`]): fast.
    Oracle,
    /// The general MIQP solver on the dense active-set QP ([`dense`]): slow, for checking.
    Dense,
}

/// Options of [`symmetrize`]; every field has a documented default.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Settings {
    /// Tolerance weight λ of Eq. 8, in squared frame units (default [`DEFAULT_LAMBDA`]).
    pub lambda: f64,
    /// Axes to try (default [`AxisMode::Sweep`]).
    pub axis: AxisMode,
    /// Sweep step in degrees (default 10; must divide into (0, 180]).
    pub step_deg: f64,
    /// H/V constraints for edges within this many degrees of an axis (default off).
    pub hv_deg: Option<f64>,
    /// Sweep ranking (default [`Residual::Unbiased`]; paper mode: [`Residual::Paper`]).
    pub residual: Residual,
    /// Reproduce the paper exactly: raw coordinates (no normalisation), f32 frame
    /// coordinates, the paper's ranking, no refinement (default false). The chosen angle and
    /// its answer are the paper's; set `all_angles` too for the paper's per-angle table
    /// (every angle's own optimum).
    pub paper: bool,
    /// Refine the best swept axis continuously (default true; off in paper mode).
    pub refine: bool,
    /// Enclosing radius the shape is normalised to (default [`frame::REFERENCE_RADIUS`]).
    pub reference_radius: f64,
    /// Wall-clock limit of the whole run in seconds (default none).
    pub time_limit_s: Option<f64>,
    /// Branch-and-bound node limit per axis (deterministic; default 1,000,000).
    pub node_limit: u64,
    /// Relative optimality gap at which the search stops (default 1e-10).
    pub rel_gap: f64,
    /// If the output self-intersects, return the input unchanged with a status (default false).
    pub strict: bool,
    /// Remove edges contracted to a point from the output (default false: report them only).
    pub remove_degenerate: bool,
    /// Worker threads of the sweep (default: rayon's default; 1 = sequential).
    pub threads: Option<usize>,
    /// Node relaxation (default [`QpBackend::Oracle`]).
    pub qp: QpBackend,
    /// Prove every swept angle optimal (default false). Off, the sweep
    /// solves the most promising angle first and stops every other angle as soon as its
    /// bound shows it cannot beat that angle (status [`SolveStatus::Pruned`]); the chosen
    /// axis and its answer are the same either way.
    pub all_angles: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            lambda: DEFAULT_LAMBDA,
            axis: AxisMode::Sweep,
            step_deg: 10.0,
            hv_deg: None,
            residual: Residual::Unbiased,
            paper: false,
            refine: true,
            reference_radius: frame::REFERENCE_RADIUS,
            time_limit_s: None,
            node_limit: 1_000_000,
            rel_gap: 1e-10,
            strict: false,
            remove_degenerate: false,
            threads: None,
            qp: QpBackend::Oracle,
            all_angles: false,
        }
    }
}

impl Settings {
    /// The paper's exact setting: raw coordinates, f32 frame, Eq. 8 ranking, no refinement.
    /// Angles that cannot beat the best are pruned with a proof, as by default (the same
    /// chosen angle, pairs and objective); add `all_angles: true` to prove every angle.
    pub fn paper() -> Self {
        Self {
            paper: true,
            refine: false,
            residual: Residual::Paper,
            ..Self::default()
        }
    }

    /// Rejects absurd values, naming the option as the CLI spells it.
    pub fn validate(&self) -> Result<(), OptionError> {
        if !(self.lambda.is_finite() && self.lambda > 0.0) {
            return Err(OptionError::new(
                "--lambda",
                self.lambda,
                "must be a positive finite number",
            ));
        }
        if !(self.step_deg.is_finite() && self.step_deg > 0.0 && self.step_deg <= 180.0) {
            return Err(OptionError::new(
                "--step",
                self.step_deg,
                "must be in (0, 180] degrees",
            ));
        }
        if self.step_deg < 0.01 {
            return Err(OptionError::new(
                "--step",
                self.step_deg,
                "at least 0.01° (at most 18,000 axes)",
            ));
        }
        if let Some(h) = self.hv_deg
            && !(h.is_finite() && (0.0..45.0).contains(&h))
        {
            return Err(OptionError::new("--hv", h, "must be in [0, 45) degrees"));
        }
        if !(self.reference_radius.is_finite() && self.reference_radius > 0.0) {
            return Err(OptionError::new(
                "reference_radius",
                self.reference_radius,
                "must be positive",
            ));
        }
        if let Some(t) = self.time_limit_s
            && !(t.is_finite() && t >= 0.0)
        {
            return Err(OptionError::new(
                "--time-limit",
                t,
                "must be a non-negative number of seconds",
            ));
        }
        if self.node_limit == 0 {
            return Err(OptionError::new("--node-limit", 0, "must be at least 1"));
        }
        if !(self.rel_gap.is_finite() && (0.0..1.0).contains(&self.rel_gap)) {
            return Err(OptionError::new(
                "rel_gap",
                self.rel_gap,
                "must be in [0, 1)",
            ));
        }
        if self.threads == Some(0) {
            return Err(OptionError::new("--threads", 0, "must be at least 1"));
        }
        match self.axis {
            AxisMode::Angle { angle_deg } if !angle_deg.is_finite() => Err(OptionError::new(
                "--axis",
                angle_deg,
                "angle must be finite",
            )),
            AxisMode::Line { point, direction }
                if !(point.iter().chain(&direction).all(|v| v.is_finite())
                    && (direction[0] != 0.0 || direction[1] != 0.0)) =>
            {
                Err(OptionError::new(
                    "--axis",
                    format!("{point:?} {direction:?}"),
                    "needs a finite point and a non-zero direction",
                ))
            }
            _ => Ok(()),
        }
    }
}

/// The mirror axis in input coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Axis {
    /// θ in `[0°, 180°)`: the axis direction is `(−sin θ, cos θ)` (0° = the Y axis,
    /// counter-clockwise).
    pub angle_deg: f64,
    /// Unit direction `(−sin θ, cos θ)`.
    pub direction: [f64; 2],
    /// A point on the axis.
    pub point: [f64; 2],
}

impl Axis {
    /// The axis through `point` at angle `theta` (radians, any value; normalised).
    pub fn new(point: DVec2, theta: f64) -> Self {
        let mut deg = theta.to_degrees().rem_euclid(180.0);
        if deg >= 180.0 {
            deg = 0.0;
        }
        let (s, c) = deg.to_radians().sin_cos();
        Self {
            angle_deg: deg,
            direction: [-s, c],
            point: [point.x, point.y],
        }
    }
}

/// The exact detector's verdict on the output (`symcore::exact::certify_mirror`): whether the
/// mirror about the reported axis maps the whole output onto itself. It holds when every edge is
/// paired (or lies across the axis); unpaired edges usually break it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MirrorCheck {
    /// The mirror maps every vertex onto a vertex and every edge onto an edge.
    pub holds: bool,
    /// Largest distance from a reflected vertex to its image (input units).
    pub max_residual: f64,
    /// The tolerance used: 1e-9 of the output's enclosing radius.
    pub tolerance: f64,
}

/// How much the output differs from the input (input units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Quality {
    /// Largest vertex displacement.
    pub max_displacement: f64,
    /// Root-mean-square vertex displacement.
    pub rms_displacement: f64,
    /// Input area (even-odd).
    pub area_before: f64,
    /// Output area.
    pub area_after: f64,
    /// `(after − before) / before` (0 when the input has no area).
    pub area_change_rel: f64,
}

/// One swept axis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct AngleResult {
    /// θ in degrees.
    pub angle_deg: f64,
    /// Candidate pairs at this angle.
    pub candidates: usize,
    /// The paper's Eq. 8 value of the optimum at this angle (solve-frame units).
    pub objective: f64,
    /// `E_d` of the optimum.
    pub deformation: f64,
    /// `E_d − λ·|selected|`, the default ranking key.
    pub residual: f64,
    /// Selected pairs.
    pub selected: usize,
    /// Solve status: `pruned` when the angle was proven unable to beat the chosen one (then
    /// `objective` is the best found and `bound` the proven lower bound).
    pub status: SolveStatus,
    /// Proven lower bound on the Eq. 8 optimum.
    pub bound: f64,
    /// Branch-and-bound nodes.
    pub nodes: u64,
    /// Solve time.
    pub time_ms: f64,
}

/// What [`symmetrize`] did (serialised into the JSON report).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SymmetrizeReport {
    /// Every effective parameter.
    pub parameters: Settings,
    /// Scale from input units to solve-frame units (1 in paper mode).
    pub frame_scale: f64,
    /// The chosen axis (after refinement when on).
    pub axis: Axis,
    /// Whether the axis was refined continuously after the sweep.
    pub refined: bool,
    /// Eq. 8 value at the chosen axis (solve-frame units).
    pub objective: f64,
    /// Deformation energy `E_d` (solve-frame units).
    pub deformation: f64,
    /// `λ · (candidates − selected)`.
    pub tolerance_term: f64,
    /// Proven lower bound on the Eq. 8 optimum at the chosen axis.
    pub bound: f64,
    /// `(objective − bound) / |objective|`.
    pub gap: f64,
    /// `optimal` when the answer is proven best over the swept angles, else which limit
    /// stopped a search that could still have beaten it (with `all_angles`: the worst over
    /// all solved axes). Never `pruned`.
    pub status: SolveStatus,
    /// Candidate pairs at the chosen axis.
    pub candidates: usize,
    /// Selected edge pairs (global edge ids, ascending).
    pub pairs: Vec<[usize; 2]>,
    /// Edges in no pair.
    pub unpaired: Vec<usize>,
    /// Displacement and area change.
    pub quality: Quality,
    /// Largest distance between a selected match's reflected vertex and its partner (input
    /// units); ~1e-13 relative in practice.
    pub symmetry_error: f64,
    /// Edges the output contracts to a point (removed when `remove_degenerate`).
    pub degenerate_edges: Vec<usize>,
    /// Crossing edge pairs of the output (global ids of the output shape).
    pub self_intersections: Vec<[usize; 2]>,
    /// `strict` found crossings and returned the input unchanged.
    pub returned_input: bool,
    /// Whether the exact detector finds the whole output mirror symmetric about the axis.
    pub mirror_certificate: MirrorCheck,
    /// Per swept angle (empty for a single given axis: then the one solve is listed).
    pub per_angle: Vec<AngleResult>,
    /// Branch-and-bound nodes of the whole run (sweep and refinement re-solves).
    pub nodes: u64,
    /// Wall time of the whole run.
    pub time_ms: f64,
}

/// The symmetrized shape and the report.
#[derive(Clone, Debug)]
pub struct Symmetrized {
    /// The output shape (same ring structure and numbering as the input unless
    /// `remove_degenerate` removed vertices).
    pub shape: Shape,
    /// What was done.
    pub report: SymmetrizeReport,
}

/// Symmetrizes `shape` (see the module docs).
///
/// # Errors
/// [`Error::Option`] for absurd settings, [`Error::Geometry`] for unusable input (see
/// [`crate::validate::validate`]). Limits are statuses, not errors.
pub fn symmetrize(shape: &Shape, settings: &Settings) -> Result<Symmetrized, Error> {
    symmetrize_with_progress(shape, settings, &|_, _| {})
}
