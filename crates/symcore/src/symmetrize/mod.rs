//! Polygon symmetrization (Huang, Stoter, Nan, CAD 2023): make a shape exactly mirror
//! symmetric while changing it as little as possible, and report the symmetric edge pairs
//! and the axis.
//!
//! | module | what it is for |
//! |---|---|
//! | `frame` | centre / rotate / normalise so the candidate axis is `x' = 0` |
//! | `hypotheses` | candidate edge pairs, endpoint matches, vertex weights (the paper's rules) |
//! | `union_find` | union-find with parity, component energies and an undo log |
//! | `relaxation` | the closed-form pair relaxation: exact energies of fixed selections, the matching bound, independent blocks; implements [`crate::miqp::Relaxation`] |
//! | `dense` | one axis as a general MIQP, for the dense QP relaxation (checking) |
//! | `axis` | one axis solved by [`crate::miqp::solve_with`] with either relaxation |
//! | `sweep` | axis sweep (parallel), ranking, cross-angle pruning by bound |
//! | `refine` | continuous refinement of the best axis's angle and offset |
//! | `output` | the output shape, quality, mirror certificate and report |
//!
//! Entry point: [`symmetrize`] with [`SymmetrizeOptions`]; the result is a [`Symmetrized`]
//! (serde, shared by the CLI and the wasm API) plus the symmetrized [`Shape`]. Every axis's
//! MIQP is solved by the one branch-and-bound of [`crate::miqp`].
//!
//! # Example
//! ```
//! use glam::DVec2;
//! use symcore::{Shape, SymmetrizeOptions, symmetrize};
//! // A slightly perturbed kite, symmetric about the Y axis.
//! let s = Shape::polygon(vec![
//!     DVec2::new(0.0, -2.0), DVec2::new(1.05, 0.0), DVec2::new(0.0, 1.0), DVec2::new(-1.0, 0.02),
//! ]);
//! let out = symmetrize(&s, &SymmetrizeOptions::default()).unwrap();
//! assert_eq!(out.report.pairs, vec![[0, 3], [1, 2]]);
//! assert!(out.report.axis.angle_deg.abs() < 1.0 || (out.report.axis.angle_deg - 180.0).abs() < 1.0);
//! // The output is exactly symmetric across the reported axis.
//! assert!(out.report.symmetry_error < 1e-9);
//! ```

mod axis;
mod choice;
mod dense;
mod frame;
mod group;
mod group_solve;
mod hypotheses;
mod orbit_dsu;
mod orbit_search;
mod orbits;
mod output;
mod refine;
mod relaxation;
mod sweep;
mod union_find;
mod valid;

pub use choice::symmetrize_with_progress;
pub use frame::REFERENCE_RADIUS;
pub use group::{GroupChoice, MAX_GROUP_K, PlanarGroup};

use crate::clock::Deadline;
use crate::error::{Error, OptionError};
use crate::miqp::{MiqpOptions, MiqpStatus};
use crate::shape::Shape;
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Default tolerance weight λ of Eq. 8 (the paper's value).
pub const DEFAULT_LAMBDA: f64 = 300.0;

/// Which axes to try.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Residual {
    /// `E_d − λ·|selected|` (equivalently `E_d + λ/2` per unpaired edge): does not depend on
    /// how many candidates an angle happens to have.
    Unbiased,
    /// The paper's Eq. 8 value, which counts λ per *unselected candidate* and so prefers
    /// angles with few candidates.
    Paper,
}

/// Which node relaxation miqp's branch-and-bound uses for each axis's MIQP.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RelaxationKind {
    /// The closed-form pair relaxation: exact component solutions, a matching bound,
    /// reduced costs and independent blocks. Fast; the default.
    #[default]
    ClosedForm,
    /// The general dense-QP relaxation ([`crate::miqp::DenseRelaxation`]), which knows nothing
    /// of the problem's structure: slow, for checking.
    DenseQp,
}

/// Options of [`symmetrize`]; every field has a documented default.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct SymmetrizeOptions {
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
    /// Enclosing radius the shape is normalised to (default [`REFERENCE_RADIUS`]).
    pub reference_radius: f64,
    /// Wall-clock limit of the whole run in seconds (default none).
    pub time_limit_s: Option<f64>,
    /// Branch-and-bound node limit per axis (deterministic; default 1,000,000).
    pub node_limit: u64,
    /// Relative optimality gap at which the search stops (default 1e-10).
    pub rel_gap: f64,
    /// No vertex moves farther than this, in input units (default none). Each frame coordinate
    /// may move by `max_move / √2`, so the bound holds in the plane (see the docs).
    pub max_move: Option<f64>,
    /// Keep edges the output contracts to a point as zero-length edges (default false: they
    /// are removed and the report maps input vertices to output vertices).
    pub keep_contracted: bool,
    /// Accept outputs that are not valid polygons (default false: validity is a constraint of
    /// the search, the answer is the best *valid* output; paper mode always allows them, as the
    /// paper's formulation does).
    pub allow_invalid: bool,
    /// If the output is not a valid polygon, return the input unchanged with a status (default
    /// false; only matters where invalid outputs are allowed).
    pub strict: bool,
    /// Worker threads of the sweep (default: rayon's default; 1 = sequential).
    pub threads: Option<usize>,
    /// Node relaxation (default [`RelaxationKind::ClosedForm`]).
    pub relaxation: RelaxationKind,
    /// Prove every swept angle optimal (default false). Off, the sweep
    /// solves the most promising angle first and stops every other angle as soon as its
    /// bound shows it cannot beat that angle (status [`MiqpStatus::Pruned`]); the chosen
    /// axis and its answer are the same either way.
    pub all_angles: bool,
    /// The symmetry the output must have (default [`GroupChoice::Mirror`], `D1`: one mirror
    /// axis, the paper's formulation). `Ck` / `Dk` enforce a rotation group or a dihedral
    /// group about a centre; `auto` proposes groups from the shape and keeps the one that
    /// explains it (see the docs).
    pub group: GroupChoice,
}

impl Default for SymmetrizeOptions {
    fn default() -> Self {
        Self {
            lambda: DEFAULT_LAMBDA,
            axis: AxisMode::Sweep,
            step_deg: 10.0,
            hv_deg: None,
            residual: Residual::Unbiased,
            paper: false,
            refine: true,
            reference_radius: REFERENCE_RADIUS,
            time_limit_s: None,
            node_limit: 1_000_000,
            rel_gap: 1e-10,
            max_move: None,
            keep_contracted: false,
            allow_invalid: false,
            strict: false,
            threads: None,
            relaxation: RelaxationKind::ClosedForm,
            all_angles: false,
            group: GroupChoice::Mirror,
        }
    }
}

impl SymmetrizeOptions {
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

    /// Rejects absurd values, naming the field.
    ///
    /// # Errors
    /// An [`OptionError`] naming the field (`"lambda"`, `"step_deg"`, …).
    pub fn validate(&self) -> Result<(), OptionError> {
        if !(self.lambda.is_finite() && self.lambda > 0.0) {
            return Err(OptionError::new(
                "lambda",
                self.lambda,
                "must be a positive finite number",
            ));
        }
        if !(self.step_deg.is_finite() && self.step_deg > 0.0 && self.step_deg <= 180.0) {
            return Err(OptionError::new(
                "step_deg",
                self.step_deg,
                "must be in (0, 180] degrees",
            ));
        }
        if self.step_deg < 0.01 {
            return Err(OptionError::new(
                "step_deg",
                self.step_deg,
                "at least 0.01° (at most 18,000 axes)",
            ));
        }
        if let Some(h) = self.hv_deg
            && !(h.is_finite() && (0.0..45.0).contains(&h))
        {
            return Err(OptionError::new("hv_deg", h, "must be in [0, 45) degrees"));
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
                "time_limit_s",
                t,
                "must be a non-negative number of seconds",
            ));
        }
        if self.node_limit == 0 {
            return Err(OptionError::new("node_limit", 0, "must be at least 1"));
        }
        if !(self.rel_gap.is_finite() && (0.0..1.0).contains(&self.rel_gap)) {
            return Err(OptionError::new(
                "rel_gap",
                self.rel_gap,
                "must be in [0, 1)",
            ));
        }
        if let Some(d) = self.max_move
            && !(d.is_finite() && d > 0.0)
        {
            return Err(OptionError::new(
                "max_move",
                d,
                "must be a positive finite distance",
            ));
        }
        self.group.validate()?;
        if !matches!(self.group, GroupChoice::Mirror) {
            let why = "applies to the mirror (D1) only";
            if self.paper {
                return Err(OptionError::new("paper", true, why));
            }
            if let Some(h) = self.hv_deg {
                return Err(OptionError::new("hv_deg", h, why));
            }
            if self.axis != AxisMode::Sweep {
                return Err(OptionError::new("axis", format!("{:?}", self.axis), why));
            }
            if self.relaxation != RelaxationKind::ClosedForm {
                return Err(OptionError::new("relaxation", "dense_qp", why));
            }
        }
        if self.threads == Some(0) {
            return Err(OptionError::new("threads", 0, "must be at least 1"));
        }
        match self.axis {
            AxisMode::Angle { angle_deg } if !angle_deg.is_finite() => {
                Err(OptionError::new("axis", angle_deg, "angle must be finite"))
            }
            AxisMode::Line { point, direction }
                if !(point.iter().chain(&direction).all(|v| v.is_finite())
                    && (direction[0] != 0.0 || direction[1] != 0.0)) =>
            {
                Err(OptionError::new(
                    "axis",
                    format!("{point:?} {direction:?}"),
                    "needs a finite point and a non-zero direction",
                ))
            }
            _ => Ok(()),
        }
    }
}

/// By-value setters, one per field (`SymmetrizeOptions::default().lambda(30.0).all_angles(true)`).
impl SymmetrizeOptions {
    /// Sets [`SymmetrizeOptions::lambda`].
    pub fn lambda(mut self, v: f64) -> Self {
        self.lambda = v;
        self
    }
    /// Sets [`SymmetrizeOptions::axis`].
    pub fn axis(mut self, v: AxisMode) -> Self {
        self.axis = v;
        self
    }
    /// Sets [`SymmetrizeOptions::step_deg`].
    pub fn step_deg(mut self, v: f64) -> Self {
        self.step_deg = v;
        self
    }
    /// Sets [`SymmetrizeOptions::hv_deg`].
    pub fn hv_deg(mut self, v: Option<f64>) -> Self {
        self.hv_deg = v;
        self
    }
    /// Sets [`SymmetrizeOptions::residual`].
    pub fn residual(mut self, v: Residual) -> Self {
        self.residual = v;
        self
    }
    /// Sets [`SymmetrizeOptions::refine`].
    pub fn refine(mut self, v: bool) -> Self {
        self.refine = v;
        self
    }
    /// Sets [`SymmetrizeOptions::time_limit_s`].
    pub fn time_limit_s(mut self, v: Option<f64>) -> Self {
        self.time_limit_s = v;
        self
    }
    /// Sets [`SymmetrizeOptions::node_limit`].
    pub fn node_limit(mut self, v: u64) -> Self {
        self.node_limit = v;
        self
    }
    /// Sets [`SymmetrizeOptions::rel_gap`].
    pub fn rel_gap(mut self, v: f64) -> Self {
        self.rel_gap = v;
        self
    }
    /// Sets [`SymmetrizeOptions::strict`].
    pub fn strict(mut self, v: bool) -> Self {
        self.strict = v;
        self
    }
    /// Sets [`SymmetrizeOptions::max_move`].
    pub fn max_move(mut self, v: Option<f64>) -> Self {
        self.max_move = v;
        self
    }
    /// Sets [`SymmetrizeOptions::allow_invalid`].
    pub fn allow_invalid(mut self, v: bool) -> Self {
        self.allow_invalid = v;
        self
    }
    /// Sets [`SymmetrizeOptions::keep_contracted`].
    pub fn keep_contracted(mut self, v: bool) -> Self {
        self.keep_contracted = v;
        self
    }
    /// Sets [`SymmetrizeOptions::threads`].
    pub fn threads(mut self, v: Option<usize>) -> Self {
        self.threads = v;
        self
    }
    /// Sets [`SymmetrizeOptions::relaxation`].
    pub fn relaxation(mut self, v: RelaxationKind) -> Self {
        self.relaxation = v;
        self
    }
    /// Sets [`SymmetrizeOptions::group`].
    pub fn group(mut self, v: GroupChoice) -> Self {
        self.group = v;
        self
    }
    /// Sets [`SymmetrizeOptions::all_angles`].
    pub fn all_angles(mut self, v: bool) -> Self {
        self.all_angles = v;
        self
    }
}

impl SymmetrizeOptions {
    /// The branch-and-bound options of each axis's solve (limits, gap) under the run's
    /// `deadline`.
    fn search_options(&self, deadline: Deadline) -> MiqpOptions {
        MiqpOptions {
            node_limit: Some(self.node_limit),
            deadline: Some(deadline),
            gap_abs: 1e-9,
            gap_rel: self.rel_gap,
            ..MiqpOptions::default()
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

/// What [`MirrorCheck`] certifies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CertificateScope {
    /// The whole output: the mirror maps every vertex onto a vertex and every edge onto an
    /// edge.
    Whole,
    /// Only the selected pairs (unpaired edges remain, and the whole output is not mirror
    /// symmetric): each matched vertex's reflection lands on its partner.
    Pairs,
}

/// The exact detector's verdict on the final output ([`crate::certify_mirror`], after
/// contracted edges are removed): whether the mirror about the reported axis maps the whole
/// output onto itself (`scope: whole`), or, when unpaired edges keep it from doing so, whether
/// it maps every selected pair onto its partner (`scope: pairs`, then `holds` agrees with
/// `symmetry_error`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MirrorCheck {
    /// What is certified.
    pub scope: CertificateScope,
    /// Whether the mirror maps it onto itself within `tolerance`.
    pub holds: bool,
    /// Largest distance from a reflected vertex to its image (input units).
    pub max_residual: f64,
    /// The tolerance used: 1e-9 of the input's enclosing radius.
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
    pub status: MiqpStatus,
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
    pub parameters: SymmetrizeOptions,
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
    pub status: MiqpStatus,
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
    /// Input edges the output contracts to a point (removed from the output shape unless
    /// `keep_contracted`).
    pub contracted_edges: Vec<usize>,
    /// Per input vertex (global id), its vertex in the output shape: the identity unless
    /// contracted edges were removed. Every displacement figure uses it.
    pub vertex_map: Vec<usize>,
    /// Whether the output is a valid polygon (exact check, [`crate::validate_polygon`]
    /// against the input's nesting).
    pub valid: bool,
    /// Whether the input was (if not, validity could not be a constraint of the search).
    pub input_valid: bool,
    /// What makes the output invalid (output ids; empty when valid).
    pub violations: Vec<crate::Violation>,
    /// Edge pairs of the output that cross or touch (output ids; true contacts only, exact).
    pub self_intersections: Vec<[usize; 2]>,
    /// `strict` found the output invalid and returned the input unchanged.
    pub returned_input: bool,
    /// Whether the exact detector finds the whole output mirror symmetric about the axis.
    pub mirror_certificate: MirrorCheck,
    /// Per swept angle (empty for a single given axis: then the one solve is listed).
    pub per_angle: Vec<AngleResult>,
    /// Branch-and-bound nodes of the whole run (sweep and refinement re-solves).
    pub nodes: u64,
    /// Wall time of the whole run.
    pub time_ms: f64,
    /// The group, its centre, axes and orbits (runs with a group other than the default
    /// `D1`; `auto` reports the choice even when it is `D1`).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub group: Option<GroupReport>,
}

/// What a group symmetrization did: serialised as top-level fields of the report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupReport {
    /// The enforced group.
    pub group: crate::exact::GroupName,
    /// Its centre (input coordinates).
    pub center: [f64; 2],
    /// Its mirror axes (none for `Ck`), the first at [`SymmetrizeReport::axis`].
    pub axes: Vec<Axis>,
    /// The smallest rotation, `360°/k` (`360` for `D1`).
    pub rotation_deg: f64,
    /// Edge orbits: the edges joined by selected relations (input edge ids; orbits of one
    /// edge left out).
    pub orbits: Vec<Vec<usize>>,
    /// The exact detector's group of the output.
    pub certificate: GroupCertificate,
    /// With `auto`: every group solved, its ranking key and whether it was eligible.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub auto: Vec<AutoCandidate>,
}

/// The exact detector's verdict on the output of a group symmetrization.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupCertificate {
    /// The output's exact group at `tolerance`.
    pub detected: crate::exact::GroupName,
    /// Whether it contains the enforced group.
    pub contains: bool,
    /// The tolerance: 1e-9 of the input's enclosing radius.
    pub tolerance: f64,
}

/// One group `auto` solved.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AutoCandidate {
    /// `D1`, `Ck`, `Dk`.
    pub group: String,
    /// `E_d − Σ savings` (solve-frame units; the ranking key, lower is better).
    pub key: f64,
    /// Whether the output has the group exactly (`D1` always counts).
    pub eligible: bool,
}

/// The symmetrized shape and the report.
#[derive(Clone, Debug)]
pub struct Symmetrized {
    /// The output shape (same ring structure as the input; numbering as the input unless
    /// contracted edges were removed: see [`SymmetrizeReport::vertex_map`]).
    pub shape: Shape,
    /// What was done.
    pub report: SymmetrizeReport,
}

impl Symmetrized {
    /// The output in the input's numbering: `input` with every vertex at its output position
    /// (through [`SymmetrizeReport::vertex_map`]; a contracted edge becomes a zero-length edge).
    /// `input` is the shape that was symmetrized.
    ///
    /// # Examples
    /// ```
    /// use glam::DVec2;
    /// use symcore::{Shape, SymmetrizeOptions, symmetrize};
    /// let kite = Shape::polygon(vec![
    ///     DVec2::new(0.0, -2.0), DVec2::new(1.05, 0.0), DVec2::new(0.0, 1.0), DVec2::new(-1.0, 0.02),
    /// ]);
    /// let out = symmetrize(&kite, &SymmetrizeOptions::default()).unwrap();
    /// let numbered = out.in_input_numbering(&kite);
    /// assert_eq!(numbered.vertex_count(), kite.vertex_count());
    /// ```
    pub fn in_input_numbering(&self, input: &Shape) -> Shape {
        let out: Vec<DVec2> = self.shape.vertices().collect();
        let full: Vec<DVec2> = self
            .report
            .vertex_map
            .iter()
            .map(|&m| out.get(m).copied().unwrap_or_default())
            .collect();
        input
            .with_positions(&full)
            .unwrap_or_else(|| self.shape.clone())
    }
}

/// Symmetrizes `shape` (see the module docs).
///
/// # Errors
/// [`Error::Option`] for absurd settings, [`Error::Geometry`] for unusable input (see
/// [`crate::validate::validate`]). Limits are statuses, not errors.
pub fn symmetrize(shape: &Shape, settings: &SymmetrizeOptions) -> Result<Symmetrized, Error> {
    symmetrize_with_progress(shape, settings, &|_, _| {})
}
