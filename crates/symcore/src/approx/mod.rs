//! Approximate symmetry detection for 2D and 3D point sets (Mills, Langbein, Marshall,
//! Martin 2001): the tolerance is found, not given.
//!
//! | stage | module | what it does |
//! |---|---|---|
//! | 1 | [`grouping`] | union-find over the sorted pair distances: the consistent tolerance levels, each a grouping of the points into clusters replaced by their centroids |
//! | 2 | [`search`] | the symmetries of one grouping: depth-first search over images of the reference points, isometry fit, nearest-neighbour extension |
//! | | [`grid`] | the uniform grid the extension's nearest-neighbour queries read |
//! | τ | [`tolerance`] | the automatic stage-2 tolerance, one for the whole set: the most stable joint plateau of the groupings' symmetry counts on which every grouping's permutations form a group |
//! | | [`group`] | closure, multiplication table, 2D and Schoenflies names (with the linear and spherical groups of degenerate sets) |
//! | | [`rectify`] | the exactly symmetric set nearest a grouping (orbit averaging) |
//! | | [`linalg`] | 3×3 Jacobi eigen solver and best-fit orthogonal maps |
//!
//! The entry points are [`detect`] (at the crate root `detect_approx`) and [`rectify`]; their
//! results are serde-serialisable and shared by the CLI (`sym detect --approx`, `sym
//! rectify`) and the wasm API.

mod distances;
pub(crate) mod grid;
mod group;
mod grouping;
pub(crate) mod linalg;
mod rectify;
mod reference;
mod search;
mod tolerance;

use crate::clock::Deadline;
use crate::error::{Error, GeometryError, OptionError};
use crate::shape::{Dim, PointCloud};
use crate::validate::{check_labels, check_points};
use distances::Distances;
use glam::{DMat3, DVec3};
pub use group::GroupInfo;
use serde::{Deserialize, Serialize};
pub use tolerance::Plateau;

/// In automatic mode the search runs up to this fraction of the grouping's median
/// nearest-neighbour distance: the paper's τ (half the smallest centroid distance, the
/// largest tolerance at which no point's τ-ball holds another point) taken at the typical
/// point, so that one close pair does not decide it. The tolerance chosen is below the
/// smallest of these tops over the groupings, so each grouping searches only up to the
/// smallest top found before it.
pub const AUTO_TOP_SPACING: f64 = 0.5;

/// Groupings are analysed in parallel once they hold this many points in all.
const PARALLEL_MIN_POINTS: usize = 64;

/// A 3D set whose thickness (smallest principal axis) is below this fraction of its size
/// is planar: its symmetries are searched as planar maps. (Round-off in the covariance of
/// an exactly planar set leaves a thickness near 1e-8.) Whether a set *counts* as planar or
/// collinear for its group name is decided at the tolerance instead ([`Degeneracy`]).
pub const PLANAR_REL: f64 = 1e-6;

/// How the stage-2 tolerance is chosen when it is not fixed ([`ApproxOptions::eps`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ToleranceRule {
    /// One tolerance for the whole set, on the most stable joint plateau of the groupings'
    /// symmetry counts (the module `tolerance`; documented in docs/approx.md).
    #[default]
    Auto,
    /// The paper's rule: each grouping gets half its smallest centroid distance.
    Paper,
}

/// Options of [`detect`]. `Default` gives the documented defaults, and in JSON a missing field
/// takes its default.
///
/// # Examples
/// ```
/// use symcore::ApproxOptions;
/// let opts: ApproxOptions = serde_json::from_str(r#"{"max_groupings": 4}"#).unwrap();
/// assert_eq!(opts, ApproxOptions::default().max_groupings(4));
/// assert_eq!(opts.eps, None); // automatic
/// assert!(serde_json::from_str::<ApproxOptions>(r#"{"groupings": 4}"#).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[non_exhaustive]
pub struct ApproxOptions {
    /// Fixed stage-2 tolerance (absolute length); `None` = chosen by
    /// [`ApproxOptions::tolerance_rule`] (default).
    pub eps: Option<f64>,
    /// How the tolerance is chosen when `eps` is `None` (default [`ToleranceRule::Auto`]).
    pub tolerance_rule: ToleranceRule,
    /// Analyse at most this many consistent groupings (default 32).
    pub max_groupings: usize,
    /// Skip coarser groupings with fewer points (default 3: the groupings merged down to two
    /// points are always symmetric). The first grouping (the raw set) is always analysed,
    /// whatever its size: one point is `Kh`, two are `D∞h` or `C∞v`.
    pub min_points: usize,
    /// Ignore groupings whose merge distance is at or above this multiple of the set's
    /// radius about its centroid (default 2.0, i.e. every level).
    pub max_tolerance_rel: f64,
    /// Deterministic work limit per grouping (search nodes; default 20 000 000).
    pub node_limit: u64,
    /// Wall-clock limit for the whole analysis in seconds (default none).
    pub time_limit_s: Option<f64>,
}

impl Default for ApproxOptions {
    fn default() -> Self {
        Self {
            eps: None,
            tolerance_rule: ToleranceRule::Auto,
            max_groupings: 32,
            min_points: 3,
            max_tolerance_rel: 2.0,
            node_limit: 20_000_000,
            time_limit_s: None,
        }
    }
}

impl ApproxOptions {
    /// Sets a fixed tolerance.
    pub fn eps(mut self, eps: f64) -> Self {
        self.eps = Some(eps);
        self
    }

    /// Sets the rule that chooses the tolerance when it is not fixed.
    pub fn tolerance_rule(mut self, rule: ToleranceRule) -> Self {
        self.tolerance_rule = rule;
        self
    }

    /// Sets the maximum number of groupings.
    pub fn max_groupings(mut self, n: usize) -> Self {
        self.max_groupings = n;
        self
    }

    /// Sets the node limit.
    pub fn node_limit(mut self, n: u64) -> Self {
        self.node_limit = n;
        self
    }

    /// Sets the time limit.
    pub fn time_limit_s(mut self, s: Option<f64>) -> Self {
        self.time_limit_s = s;
        self
    }

    /// Sets the minimum grouping size.
    pub fn min_points(mut self, n: usize) -> Self {
        self.min_points = n;
        self
    }

    /// Checks every field; the error names the bad one.
    pub fn validate(&self) -> Result<(), OptionError> {
        if let Some(e) = self.eps
            && !(e.is_finite() && e > 0.0)
        {
            return Err(OptionError::new("eps", e, "must be a finite length > 0"));
        }
        if self.eps.is_some() && self.tolerance_rule != ToleranceRule::Auto {
            return Err(OptionError::new(
                "tolerance_rule",
                "paper",
                "a fixed eps leaves no tolerance to choose",
            ));
        }
        if self.max_groupings == 0 {
            return Err(OptionError::new("max_groupings", 0, "must be at least 1"));
        }
        if !(self.max_tolerance_rel.is_finite() && self.max_tolerance_rel > 0.0) {
            return Err(OptionError::new(
                "max_tolerance_rel",
                self.max_tolerance_rel,
                "must be a finite number > 0",
            ));
        }
        if self.node_limit == 0 {
            return Err(OptionError::new("node_limit", 0, "must be at least 1"));
        }
        if let Some(t) = self.time_limit_s
            && !(t.is_finite() && t > 0.0)
        {
            return Err(OptionError::new(
                "time_limit_s",
                t,
                "must be a finite number of seconds > 0",
            ));
        }
        Ok(())
    }
}

/// Whether an analysis (or one grouping's search, [`GroupingResult::search_status`]) ran to
/// the end. Hitting a limit is not an error: the results are what was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ApproxStatus {
    /// Every grouping was fully analysed (every branch of the search explored).
    Complete,
    /// A node limit cut some search short: results are what was found.
    NodeLimit,
    /// The time limit passed: results are what was found, later groupings may be missing.
    TimeLimit,
}

/// One symmetry: a permutation with its fitted map.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Isometry {
    /// Index into the grouping's `permutations`.
    pub permutation: usize,
    /// The orthogonal map about the grouping's centroid, row-major, in input coordinates.
    pub matrix: [[f64; 3]; 3],
    /// Determinant +1 (rotation) or −1.
    pub proper: bool,
    /// Largest change of a pairwise distance under the permutation.
    pub pair_deviation: f64,
    /// Largest distance between a mapped point and its partner.
    pub residual_max: f64,
    /// Root-mean-square of the same.
    pub residual_rms: f64,
    /// Which distinct isometry this is (permutations whose maps agree within 2τ share it).
    pub class: usize,
}

/// The analysis of one consistent grouping.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroupingResult {
    /// Number of points (clusters) in the grouping.
    pub points: usize,
    /// Number of distinct approximate isometries.
    pub symmetries: usize,
    /// Stage-1 interval `[merge distance, next distance)`.
    pub tolerance: [f64; 2],
    /// The stage-2 tolerance used.
    pub eps: f64,
    /// `"auto"`, `"paper"` or `"fixed"`.
    pub eps_source: &'static str,
    /// The plateau of this grouping's count that the automatic tolerance lies on: the range
    /// over which its count holds (`None` when fixed). The tolerance itself is shared by all
    /// groupings of the set.
    pub eps_plateau: Option<[f64; 2]>,
    /// The clusters, as sorted indices into the input.
    pub classes: Vec<Vec<usize>>,
    /// Cluster centroids (the grouping's points).
    pub centroids: Vec<DVec3>,
    /// Each centroid's label (of its cluster's points); absent for unlabelled sets.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub labels: Option<Vec<String>>,
    /// Symmetry permutations: `p[i]` is where point `i` goes. Identity first.
    pub permutations: Vec<Vec<usize>>,
    /// One fitted map per permutation.
    pub isometries: Vec<Isometry>,
    /// Group order, names, proper/improper counts.
    pub group: GroupInfo,
    /// Whether the permutations form a group (tolerance effects can break closure).
    pub closed: bool,
    /// The exactly symmetric set nearest the grouping (`None` if not closed).
    pub rectified: Option<Vec<DVec3>>,
    /// The count-versus-tolerance curve: which count holds over which range.
    pub sweep: Vec<Plateau>,
    /// Search work (nodes).
    pub nodes: u64,
    /// Whether the search finished.
    pub search_status: ApproxStatus,
}

/// Everything [`detect`] found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ApproxResult {
    /// 2 or 3.
    pub dim: u8,
    /// Consistent groupings in increasing merge distance.
    pub groupings: Vec<GroupingResult>,
    /// Complete, or which limit was hit.
    pub status: ApproxStatus,
    /// Elapsed time.
    pub time_ms: f64,
}

impl ApproxResult {
    /// The default grouping for rectification: among the groupings that keep the most
    /// points and have more than the identity, the one with the largest group; else the
    /// first grouping.
    pub fn default_grouping(&self) -> Option<usize> {
        let symmetric: Vec<usize> = (0..self.groupings.len())
            .filter(|&k| self.groupings[k].symmetries > 1 && self.groupings[k].closed)
            .collect();
        let most = symmetric.iter().map(|&k| self.groupings[k].points).max()?;
        symmetric
            .into_iter()
            .filter(|&k| self.groupings[k].points == most)
            .max_by(|&a, &b| {
                self.groupings[a]
                    .symmetries
                    .cmp(&self.groupings[b].symmetries)
                    .then(b.cmp(&a))
            })
            .or(if self.groupings.is_empty() {
                None
            } else {
                Some(0)
            })
    }
}

/// The exactly symmetric point set nearest one consistent grouping: the analysis, and the
/// grouping's rectified points if there are any. See [`rectify`].
#[derive(Clone, Debug, PartialEq)]
pub struct Rectified {
    /// The analysis ([`detect`]).
    pub result: ApproxResult,
    /// The grouping rectified: the one asked for, else [`ApproxResult::default_grouping`];
    /// `None` when the set has no consistent grouping.
    pub grouping: Option<usize>,
    /// The exactly symmetric set nearest that grouping (its centroids averaged over their
    /// orbits, Mills et al. 2001), in the input's dimension; `None` without a grouping or
    /// when its permutations do not form a group at its tolerance.
    pub points: Option<PointCloud>,
    /// The largest distance a grouping point moved (0 without points).
    pub max_move: f64,
}

/// Analyses a point set ([`detect`], with at least `grouping + 1` groupings) and rectifies
/// one grouping: `grouping`, or by default [`ApproxResult::default_grouping`].
///
/// # Errors
/// As [`detect`]; [`Error::Option`] naming `grouping` when the set has no grouping of that
/// index. No grouping to rectify, or one whose permutations do not form a group, is not an
/// error: see [`Rectified::grouping`] and [`Rectified::points`].
///
/// # Examples
/// ```
/// use glam::DVec2;
/// use symcore::{ApproxOptions, PointCloud, rectify};
/// let noisy = PointCloud::planar([
///     DVec2::new(1.0, 1.01), DVec2::new(-0.99, 1.0),
///     DVec2::new(-1.0, -1.0), DVec2::new(1.0, -0.98),
/// ]);
/// let r = rectify(&noisy, &ApproxOptions::default(), None)?;
/// let square = r.points.unwrap();
/// let side = |a: usize, b: usize| square.points[a].distance(square.points[b]);
/// assert!((side(0, 1) - side(1, 2)).abs() < 1e-12);
/// assert!(r.max_move < 0.02);
/// assert!(rectify(&noisy, &ApproxOptions::default(), Some(7)).is_err());
/// # Ok::<(), symcore::Error>(())
/// ```
pub fn rectify(
    cloud: &PointCloud,
    opts: &ApproxOptions,
    grouping: Option<usize>,
) -> Result<Rectified, Error> {
    let mut opts = *opts;
    if let Some(k) = grouping {
        opts.max_groupings = opts.max_groupings.max(k.saturating_add(1));
    }
    let result = detect(cloud, &opts)?;
    let n = result.groupings.len();
    let k = match grouping {
        Some(k) if k >= n => {
            return Err(OptionError::new(
                "grouping",
                k,
                format!("the set has {n} grouping(s) (0..{n})"),
            )
            .into());
        }
        Some(k) => Some(k),
        None => result.default_grouping(),
    };
    let g = k.map(|k| &result.groupings[k]);
    let rectified = g.and_then(|g| g.rectified.clone());
    let max_move = match (g, &rectified) {
        (Some(g), Some(r)) => r
            .iter()
            .zip(&g.centroids)
            .map(|(a, b)| a.distance(*b))
            .fold(0.0, f64::max),
        _ => 0.0,
    };
    let points = rectified.map(|points| PointCloud {
        dim: cloud.dim,
        points,
        labels: g.and_then(|g| g.labels.clone()),
    });
    Ok(Rectified {
        result,
        grouping: k,
        points,
        max_move,
    })
}

/// The set's radius about its centroid, after the point-set checks of
/// [`crate::validate::validate_points`]: at least one point, and several points do not all
/// coincide. (One point has radius 0.)
fn set_radius(cloud: &PointCloud) -> Result<f64, GeometryError> {
    let pts = &cloud.points;
    check_points(pts.iter().map(|p| p.as_ref().as_slice()), 1, "point set")?;
    check_labels(cloud)?;
    let c = pts.iter().sum::<DVec3>() / pts.len() as f64;
    let radius = pts.iter().map(|p| p.distance(c)).fold(0.0, f64::max);
    if radius == 0.0 && pts.len() > 1 {
        return Err(GeometryError::ZeroExtent);
    }
    Ok(radius)
}

/// Finds the consistent groupings of a point set and the approximate symmetries of each.
///
/// # What counts as a symmetry
/// A permutation π of a grouping's points is a symmetry at tolerance τ when
/// `|d(pᵢ,pⱼ) − d(p_π(i),p_π(j))| ≤ τ` for all pairs and it comes from an orthogonal map
/// about the centroid (each point goes to the point nearest its image). `symmetries`
/// counts distinct approximate isometries: permutations whose fitted maps agree within 2τ
/// on every point count once. Planar sets count planar maps (a regular pentagon has 10).
///
/// # Examples
/// ```
/// use symcore::{ApproxOptions, PointCloud, detect_approx};
/// use glam::DVec2;
/// // A slightly noisy square: one grouping, the dihedral group D4 of order 8.
/// let cloud = PointCloud::planar([
///     DVec2::new(1.0, 1.01), DVec2::new(-0.99, 1.0),
///     DVec2::new(-1.0, -1.0), DVec2::new(1.0, -0.98),
/// ]);
/// let r = detect_approx(&cloud, &ApproxOptions::default())?;
/// assert_eq!(r.groupings[0].points, 4);
/// assert_eq!(r.groupings[0].symmetries, 8);
/// assert_eq!(r.groupings[0].group.name, "D4");
/// assert_eq!(r.groupings[0].group.point_group_3d, "D4h");
/// # Ok::<(), symcore::Error>(())
/// ```
///
/// # Labels
/// In a labelled set ([`PointCloud::labels`]) stage 1 merges only points of one label and
/// every symmetry maps each point onto a point of its own label.
///
/// # Degenerate sets
/// A grouping whose points lie within τ of a plane, a line or the centroid is named by the
/// group it has as such at τ (the reflection in its plane, the rotations about its line
/// move no point by more than 2τ, so they count as the identity does): coplanar sets get
/// their plane's mirror (`D6h`, `C2v`), collinear ones `D∞h` or `C∞v`, one point `Kh`.
///
/// # Errors
/// [`Error::Geometry`] for no points, non-finite or huge coordinates, several points that
/// all coincide, and labels that do not match the points one to one; [`Error::Option`] for
/// absurd options. Hitting a node or time limit is not an error: see
/// [`ApproxResult::status`].
pub fn detect(cloud: &PointCloud, opts: &ApproxOptions) -> Result<ApproxResult, Error> {
    opts.validate()?;
    let radius = set_radius(cloud)?;
    let label_ids = cloud.label_ids();
    let names: Option<Vec<String>> = cloud.labels.as_ref().map(|l| {
        let mut d = l.clone();
        d.sort_unstable();
        d.dedup();
        d
    });
    let deadline = Deadline::new(opts.time_limit_s);
    let pts: Vec<DVec3> = match cloud.dim {
        Dim::Two => cloud
            .points
            .iter()
            .map(|p| p.truncate().extend(0.0))
            .collect(),
        Dim::Three => cloud.points.clone(),
    };
    let limits = grouping::GroupingLimits {
        max_groupings: opts.max_groupings,
        min_points: opts.min_points,
        max_tolerance: opts.max_tolerance_rel * radius,
    };
    let dim = match cloud.dim {
        Dim::Two => 2,
        Dim::Three => 3,
    };
    // Stage 1 sorts all pairs before any grouping is known, but the raw set is the first
    // grouping whenever no two points coincide (and it has enough points), and its scan top
    // depends only on its own spacing: on a large set it is analysed alongside stage 1 and
    // the other groupings, and kept when stage 1 lists it first (it always does then).
    let raw = (pts.len() >= PARALLEL_MIN_POINTS && pts.len() >= opts.min_points.max(2))
        .then(|| grouping::raw_grouping(&pts, label_ids.as_deref()))
        .flatten();
    let ctx = Context {
        dim: cloud.dim,
        opts,
        deadline: &deadline,
        names: names.as_deref(),
    };
    let mut status = ApproxStatus::Complete;
    let labels = label_ids.as_deref();
    if opts.eps.is_some() || opts.tolerance_rule == ToleranceRule::Paper {
        // A fixed tolerance, or the paper's per-grouping one, needs no joint choice: each
        // grouping is prepared, searched and finished in one task, so a large grouping's
        // work does not wait at a barrier.
        let (groupings, done) = alongside_stage1(
            &pts,
            labels,
            limits,
            raw.as_ref().map(|g| (g, || ctx.analyse_fixed(g))),
            |rest, _| {
                let each = |_, g: &grouping::Grouping| ctx.analyse_fixed(g);
                map_in_order(
                    rest.iter().collect(),
                    points_in(rest) >= PARALLEL_MIN_POINTS,
                    each,
                )
            },
        );
        let out: Vec<GroupingResult> = done.into_iter().map_while(|r| r).collect();
        if out.len() < groupings.len() {
            status = ApproxStatus::TimeLimit;
        }
        for r in &out {
            status = merge_status(status, r.search_status);
        }
        return Ok(ApproxResult {
            dim,
            groupings: out,
            status,
            time_ms: deadline.elapsed_ms(),
        });
    }
    // Scan every grouping (one search each at the top of its range), then choose one
    // automatic tolerance for the whole set, then finish each. The raw set's top (known
    // once it is prepared) caps the tops of the groupings after it.
    let raw_prep = raw.as_ref().map(|g| {
        let mut prep = prepare(g, cloud.dim);
        prep.top = auto_top(&prep, f64::INFINITY);
        prep
    });
    let raw_top = raw_prep.as_ref().map(|p| p.top);
    let (groupings, scanned) = alongside_stage1(
        &pts,
        labels,
        limits,
        raw.as_ref().zip(raw_prep).map(|(g, prep)| {
            (g, move || {
                let outcome = ctx.search(&prep);
                (prep, outcome)
            })
        }),
        |rest, listed| {
            let cap = raw_top.filter(|_| listed);
            ctx.scan_all(rest, cap, points_in(rest) >= PARALLEL_MIN_POINTS)
        },
    );
    let mut scans: Vec<Scan> = scanned
        .into_iter()
        .map_while(|(prep, outcome)| outcome.map(|o| prep.into_scan(o)))
        .collect();
    if scans.len() < groupings.len() {
        status = ApproxStatus::TimeLimit;
    }
    for s in &scans {
        status = merge_status(status, s.outcome.status);
    }
    let mut curves: Vec<tolerance::Curve<'_>> = scans
        .iter_mut()
        .map(|s| tolerance::Curve {
            perms_by_dev: s
                .by_dev
                .iter()
                .map(|&k| s.outcome.found[k].perm.as_slice())
                .collect(),
            sweep: &mut s.sweep,
            top: s.prep.top,
        })
        .collect();
    let choice = tolerance::choose_joint(&mut curves);
    let parallel = points_in(&groupings) >= PARALLEL_MIN_POINTS;
    let out: Vec<GroupingResult> = map_in_order(
        groupings.iter().zip(scans).collect(),
        parallel,
        |_, (g, s)| ctx.finish(g, s, choice),
    );
    Ok(ApproxResult {
        dim,
        groupings: out,
        status,
        time_ms: deadline.elapsed_ms(),
    })
}

/// The points of all `groupings` together (small sets stay on the calling thread: a rayon
/// hand-off costs more than they do).
fn points_in(groupings: &[grouping::Grouping]) -> usize {
    groupings.iter().map(|g| g.centroids.len()).sum()
}

/// Stage 1, with the raw set's analysis (`raw`: the raw grouping, when the set is large and
/// no two points coincide, and its work) alongside it, then the work of the groupings
/// stage 1 lists (`rest_work`, told whether the raw set was listed and so left out): the
/// groupings and every grouping's result, in order. The raw set's result counts only if
/// stage 1 lists it first (it always does when no two points coincide).
fn alongside_stage1<T: Send>(
    pts: &[DVec3],
    labels: Option<&[u32]>,
    limits: grouping::GroupingLimits,
    raw: Option<(&grouping::Grouping, impl FnOnce() -> T + Send)>,
    rest_work: impl Fn(&[grouping::Grouping], bool) -> Vec<T> + Sync,
) -> (Vec<grouping::Grouping>, Vec<T>) {
    let raw_grouping = raw.as_ref().map(|r| r.0);
    let stage1_and_rest = || {
        let groupings = grouping::consistent_groupings(pts, labels, limits);
        let listed = raw_grouping.is_some_and(|r| groupings.first() == Some(r));
        let rest = rest_work(&groupings[usize::from(listed)..], listed);
        (groupings, listed, rest)
    };
    let (first, (groupings, listed, rest)) = match raw {
        Some((_, work)) => {
            let (a, b) = join(true, work, stage1_and_rest);
            (Some(a), b)
        }
        None => (None, stage1_and_rest()),
    };
    let out = first.filter(|_| listed).into_iter().chain(rest).collect();
    (groupings, out)
}

/// The automatic mode's scan top of a grouping: [`AUTO_TOP_SPACING`] times its spacing, at
/// most `cap`.
fn auto_top(prep: &Prepared, cap: f64) -> f64 {
    (AUTO_TOP_SPACING * prep.frame.spacing).min(cap)
}

/// What every grouping's analysis shares.
#[derive(Clone, Copy)]
struct Context<'a> {
    dim: Dim,
    opts: &'a ApproxOptions,
    deadline: &'a Deadline,
    /// The distinct labels in sorted order (label id `k` is `names[k]`), if labelled.
    names: Option<&'a [String]>,
}

impl Context<'_> {
    /// One grouping's search at its scan top, unless the time is up.
    fn search(&self, prep: &Prepared) -> Option<search::Outcome> {
        (!self.deadline.expired()).then(|| scan(prep, self.opts, self.deadline))
    }

    /// With a fixed tolerance (or the paper's, half the grouping's smallest centroid
    /// distance) a grouping needs no joint choice: it is prepared, searched and finished in
    /// one task, so a large grouping's work does not wait at a barrier.
    fn analyse_fixed(&self, g: &grouping::Grouping) -> Option<GroupingResult> {
        let mut prep = prepare(g, self.dim);
        prep.top = self
            .opts
            .eps
            .unwrap_or_else(|| paper_tolerance(&prep.frame));
        let outcome = self.search(&prep)?;
        Some(self.finish(g, prep.into_scan(outcome), None))
    }

    /// The automatic mode's scans: each grouping searched at [`AUTO_TOP_SPACING`] times its
    /// spacing, at most the tops before it (starting from `cap`). The tops depend only on
    /// the spacings, so they are fixed before any search and the searches (independent,
    /// each with its own node limit) run in parallel.
    fn scan_all(
        &self,
        groupings: &[grouping::Grouping],
        cap: Option<f64>,
        parallel: bool,
    ) -> Vec<(Prepared, Option<search::Outcome>)> {
        let mut preps = map_in_order(groupings.iter().collect(), parallel, |_, g| {
            prepare(g, self.dim)
        });
        let mut cap = cap.unwrap_or(f64::INFINITY);
        for prep in &mut preps {
            prep.top = auto_top(prep, cap);
            cap = cap.min(prep.top);
        }
        let outs = map_in_order(preps.iter().collect(), parallel, |_, p| self.search(p));
        preps.into_iter().zip(outs).collect()
    }
}

/// The analysis status after one more search: a time limit outranks a node limit.
fn merge_status(status: ApproxStatus, search: ApproxStatus) -> ApproxStatus {
    match search {
        ApproxStatus::Complete => status,
        ApproxStatus::NodeLimit if status == ApproxStatus::Complete => ApproxStatus::NodeLimit,
        ApproxStatus::NodeLimit => status,
        ApproxStatus::TimeLimit => ApproxStatus::TimeLimit,
    }
}

/// The working frame: centroid, basis (columns; the third is the normal when planar),
/// and whether the set is planar.
fn working_basis(x: &[DVec3], dim: Dim) -> (DMat3, bool) {
    if dim == Dim::Two {
        return (DMat3::IDENTITY, true);
    }
    let mut cov = DMat3::ZERO;
    for p in x {
        cov += linalg::outer(*p, *p);
    }
    let (vals, vecs) = linalg::sym_eigen(cov);
    let planar = vals[2].max(0.0).sqrt() <= PLANAR_REL * vals[0].max(0.0).sqrt();
    if !planar {
        return (DMat3::IDENTITY, false);
    }
    // A right-handed basis so that planar proper maps stay proper in 3D.
    let (u, v) = (vecs.x_axis, vecs.y_axis);
    (DMat3::from_cols(u, v, u.cross(v)), true)
}

/// One grouping before its search: its centred, aligned points and the tolerance to
/// search at (its scan top).
struct Prepared {
    dim: Dim,
    frame: Distances,
    basis: DMat3,
    planar: bool,
    centroid: DVec3,
    top: f64,
}

/// One grouping after its search: everything needed to choose the tolerance and finish.
struct Scan {
    prep: Prepared,
    outcome: search::Outcome,
    /// Indices into `outcome.found` in increasing pair deviation.
    by_dev: Vec<usize>,
    sweep: Vec<Plateau>,
}

/// `f(index, item)` of every item, in parallel (rayon, behind the `parallel` feature, if
/// `parallel`) or sequentially; the output is in the items' order either way.
fn map_in_order<T: Send, U: Send>(
    items: Vec<T>,
    parallel: bool,
    f: impl Fn(usize, T) -> U + Sync,
) -> Vec<U> {
    #[cfg(not(feature = "parallel"))]
    let _ = parallel;
    #[cfg(feature = "parallel")]
    if parallel && items.len() > 1 {
        use rayon::prelude::*;
        return items
            .into_par_iter()
            .enumerate()
            .map(|(i, t)| f(i, t))
            .collect();
    }
    items
        .into_iter()
        .enumerate()
        .map(|(i, t)| f(i, t))
        .collect()
}

/// `(a(), b())`, in parallel (rayon, behind the `parallel` feature) if `parallel`.
fn join<A: Send, B: Send>(
    parallel: bool,
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    #[cfg(not(feature = "parallel"))]
    let _ = parallel;
    #[cfg(feature = "parallel")]
    if parallel {
        return rayon::join(a, b);
    }
    (a(), b())
}

/// The paper's tolerance of a grouping: half its smallest centroid distance (0 for one
/// point).
fn paper_tolerance(frame: &Distances) -> f64 {
    let m = frame.pts.len();
    let mut least = f64::INFINITY;
    for i in 0..m {
        for j in i + 1..m {
            least = least.min(frame.d(i, j));
        }
    }
    if least.is_finite() { 0.5 * least } else { 0.0 }
}

/// Centres and aligns one grouping's points (its `top` is set by the caller: the fixed
/// tolerance, or in automatic mode [`AUTO_TOP_SPACING`] times its point spacing, at most
/// the earlier groupings' tops).
fn prepare(g: &grouping::Grouping, dim: Dim) -> Prepared {
    let centroids = &g.centroids;
    let m = centroids.len();
    let c = centroids.iter().sum::<DVec3>() / m as f64;
    let centred: Vec<DVec3> = centroids.iter().map(|p| *p - c).collect();
    let (basis, planar) = working_basis(&centred, dim);
    let local: Vec<DVec3> = centred
        .iter()
        .map(|p| {
            let q = basis.transpose() * *p;
            if planar { DVec3::new(q.x, q.y, 0.0) } else { q }
        })
        .collect();
    Prepared {
        dim,
        frame: Distances::new(local, planar, g.labels.clone()),
        basis,
        planar,
        centroid: c,
        top: f64::INFINITY,
    }
}

/// Searches one prepared grouping at its scan top (one point: the identity alone).
fn scan(prep: &Prepared, opts: &ApproxOptions, deadline: &Deadline) -> search::Outcome {
    if prep.frame.pts.len() < 2 || prep.top <= 0.0 {
        return search::Outcome::identity(prep.frame.pts.len());
    }
    search::search(
        &prep.frame,
        prep.top,
        search::Limits {
            node_limit: opts.node_limit,
            deadline,
        },
    )
}

impl Prepared {
    /// The scan of this grouping from its search's outcome.
    fn into_scan(self, outcome: search::Outcome) -> Scan {
        let mut by_dev: Vec<usize> = (0..outcome.found.len()).collect();
        by_dev.sort_by(|&a, &b| {
            outcome.found[a]
                .pair_dev
                .total_cmp(&outcome.found[b].pair_dev)
                .then(a.cmp(&b))
        });
        let devs: Vec<f64> = by_dev.iter().map(|&k| outcome.found[k].pair_dev).collect();
        let sweep = tolerance::plateaus(&devs, self.top);
        Scan {
            prep: self,
            outcome,
            by_dev,
            sweep,
        }
    }
}

impl Context<'_> {
    /// The result of one grouping from its scan, at the fixed, paper or chosen tolerance.
    fn finish(
        &self,
        g: &grouping::Grouping,
        s: Scan,
        choice: Option<tolerance::Choice>,
    ) -> GroupingResult {
        let opts = self.opts;
        let Scan {
            prep:
                Prepared {
                    dim,
                    frame,
                    basis,
                    planar,
                    centroid: c,
                    top,
                },
            outcome,
            by_dev: _,
            sweep,
        } = s;
        let m = g.centroids.len();
        let (eps, eps_source) = match (opts.eps, choice) {
            (Some(e), _) => (e, "fixed"),
            (None, _) if opts.tolerance_rule == ToleranceRule::Paper => (top, "paper"),
            (None, Some(ch)) => (ch.eps, "auto"),
            (None, None) => (top, "auto"),
        };
        let plateau = match eps_source {
            "auto" => tolerance::plateau_at(&sweep, eps).map(|k| sweep[k].tolerance),
            _ => None,
        };
        // The symmetries at eps, identity first then lexicographic (the search's order).
        let chosen: Vec<usize> = (0..outcome.found.len())
            .filter(|&k| outcome.found[k].pair_dev <= eps)
            .collect();
        let perms: Vec<&[u32]> = chosen
            .iter()
            .map(|&k| outcome.found[k].perm.as_slice())
            .collect();
        let table = group::compose_table(&perms);
        let qs: Vec<DMat3> = chosen.iter().map(|&k| outcome.found[k].q).collect();
        let classes = isometry_classes(&frame, &qs, eps);
        let n_classes = classes.iter().copied().max().map_or(0, |k| k + 1);
        let to_input = |q: DMat3| basis * q * basis.transpose();
        let isometries: Vec<Isometry> = chosen
            .iter()
            .enumerate()
            .map(|(idx, &k)| {
                let f = &outcome.found[k];
                let q = to_input(f.q);
                Isometry {
                    permutation: idx,
                    matrix: rows(q),
                    proper: q.determinant() > 0.0,
                    pair_deviation: f.pair_dev,
                    residual_max: f.res_max,
                    residual_rms: f.res_rms,
                    class: classes[idx],
                }
            })
            .collect();
        // Turning about a line (or reflecting in a plane) moves a point at distance ρ from
        // it by up to 2ρ; that counts as the identity only while 2ρ stays within the
        // half-spacing of points of any label, so ρ is bounded by a quarter of it too.
        let shape = Degeneracy::of(&frame.pts, planar, eps.min(frame.spacing_any / 4.0));
        let group = group_info(&frame.pts, &perms, &qs, &classes, n_classes, shape, dim);
        let rectified = table.as_ref().map(|t| {
            let exact = rectify::exact_representation(&qs, t);
            rectify::orbit_average(&frame.pts, &perms, &exact)
                .into_iter()
                .map(|p| c + basis * p)
                .collect()
        });
        let labels = match (&g.labels, self.names) {
            (Some(ids), Some(names)) => Some(
                ids.iter()
                    .map(|&k| names.get(k as usize).cloned().unwrap_or_default())
                    .collect(),
            ),
            _ => None,
        };
        GroupingResult {
            points: m,
            symmetries: n_classes,
            tolerance: [g.merge_distance, g.next_distance],
            eps,
            eps_source,
            eps_plateau: plateau,
            classes: g.classes.clone(),
            centroids: g.centroids.clone(),
            labels,
            permutations: perms
                .iter()
                .map(|p| p.iter().map(|&j| j as usize).collect())
                .collect(),
            isometries,
            group,
            closed: table.is_some(),
            rectified,
            sweep,
            nodes: outcome.nodes,
            search_status: outcome.status,
        }
    }
}

fn rows(q: DMat3) -> [[f64; 3]; 3] {
    let r = q.transpose();
    [
        r.x_axis.to_array(),
        r.y_axis.to_array(),
        r.z_axis.to_array(),
    ]
}

/// Class index per map: maps agreeing within `2 eps` on every point share a class
/// (first-come order, so the identity is class 0).
fn isometry_classes(frame: &Distances, qs: &[DMat3], eps: f64) -> Vec<usize> {
    let far = frame
        .pts
        .iter()
        .copied()
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap_or(DVec3::ZERO);
    let mut rep: Vec<usize> = Vec::new();
    let mut class = Vec::with_capacity(qs.len());
    for (k, q) in qs.iter().enumerate() {
        let same = rep.iter().position(|&r| {
            let d = |p: DVec3| (*q * p - qs[r] * p).length();
            d(far) <= 2.0 * eps && frame.pts.iter().all(|&p| d(p) <= 2.0 * eps)
        });
        match same {
            Some(c) => class.push(c),
            None => {
                class.push(rep.len());
                rep.push(k);
            }
        }
    }
    class
}

/// What a grouping is at the tolerance τ: its points within τ of the centroid, of a line
/// or of a plane through the centroid, or none of these. At τ the maps that move no point
/// by more than 2τ count as the identity (they are the same approximate isometry): the
/// rotations about such a line, the reflection in such a plane. So the set's group contains
/// them, and it is named as a point, linear or planar group.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Degeneracy {
    /// Every point within τ of the centroid.
    Point,
    /// Every point within τ of the line through the centroid along `axis`.
    Linear {
        /// Unit direction of the line (working frame).
        axis: DVec3,
    },
    /// Every point within τ of the plane through the centroid with unit `normal`.
    Planar {
        /// Unit normal (working frame).
        normal: DVec3,
    },
    /// None of these.
    Spatial,
}

impl Degeneracy {
    /// The degeneracy of centred points `x` at `eps` (`planar`: the search found the set
    /// planar, its normal the working frame's z).
    fn of(x: &[DVec3], planar: bool, eps: f64) -> Self {
        if x.iter().all(|p| p.length() <= eps) {
            return Degeneracy::Point;
        }
        let mut cov = DMat3::ZERO;
        for p in x {
            cov += linalg::outer(*p, *p);
        }
        let (_, vecs) = linalg::sym_eigen(cov);
        let (axis, normal) = (vecs.x_axis, if planar { DVec3::Z } else { vecs.z_axis });
        if x.iter().all(|p| (*p - axis * p.dot(axis)).length() <= eps) {
            return Degeneracy::Linear { axis };
        }
        if planar || x.iter().all(|p| p.dot(normal).abs() <= eps) {
            return Degeneracy::Planar { normal };
        }
        Degeneracy::Spatial
    }
}

/// The group facts of a grouping (centred points `x`, its permutations and fitted maps,
/// their isometry classes) named as its [`Degeneracy`] says.
fn group_info(
    x: &[DVec3],
    perms: &[&[u32]],
    qs: &[DMat3],
    classes: &[usize],
    n_classes: usize,
    shape: Degeneracy,
    dim: Dim,
) -> GroupInfo {
    // One map per distinct isometry.
    let mut reps: Vec<DMat3> = Vec::with_capacity(n_classes);
    for c in 0..n_classes {
        if let Some(k) = classes.iter().position(|&x| x == c) {
            reps.push(qs[k]);
        }
    }
    let order = reps.len();
    let two = dim == Dim::Two;
    let infinite = |name2: &str, name3: &str| GroupInfo {
        name: if two { name2 } else { name3 }.to_string(),
        order,
        point_group_3d: name3.to_string(),
        order_3d: None,
        proper: None,
        improper: None,
    };
    match shape {
        Degeneracy::Point => infinite(group::POINT_2D, group::POINT_3D),
        Degeneracy::Linear { axis } => {
            // A permutation reverses the line when it sends the points' positions along it
            // to the opposite side (its map restricted to the line is −1).
            let s: Vec<f64> = x.iter().map(|p| p.dot(axis)).collect();
            let reverses = perms.iter().any(|p| {
                s.iter()
                    .zip(p.iter())
                    .map(|(a, &j)| a * s[j as usize])
                    .sum::<f64>()
                    < 0.0
            });
            let (name2, name3) = group::name_linear(reverses);
            infinite(name2, name3)
        }
        Degeneracy::Planar { normal } => {
            // The in-plane action of a map that keeps the plane: its determinant times the
            // sign it gives the normal (a fitted 3D map of a nearly planar set may carry
            // the plane's reflection or not; the permutation is the same).
            let rotations = reps
                .iter()
                .filter(|q| q.determinant() * normal.dot(**q * normal) > 0.0)
                .count();
            let (name2, name3) = group::name_planar(rotations, order - rotations);
            GroupInfo {
                name: if two { name2 } else { name3.clone() },
                order,
                point_group_3d: name3,
                order_3d: Some(2 * order),
                proper: Some(order),
                improper: Some(order),
            }
        }
        Degeneracy::Spatial => {
            let proper = reps.iter().filter(|q| q.determinant() > 0.0).count();
            let name = group::schoenflies(&reps);
            GroupInfo {
                name: name.clone(),
                order,
                point_group_3d: name,
                order_3d: Some(order),
                proper: Some(proper),
                improper: Some(order - proper),
            }
        }
    }
}

#[cfg(test)]
mod tests;
