//! Approximate symmetry detection for 2D and 3D point sets (Mills, Langbein, Marshall,
//! Martin 2001): the tolerance is found, not given.
//!
//! | stage | module | what it does |
//! |---|---|---|
//! | 1 | [`grouping`] | union-find over the sorted pair distances: the consistent tolerance levels, each a grouping of the points into clusters replaced by their centroids |
//! | 2 | [`search`] | the symmetries of one grouping: depth-first search over images of the reference points, isometry fit, nearest-neighbour extension |
//! | | [`grid`] | the uniform grid the extension's nearest-neighbour queries read |
//! | τ | [`tolerance`] | the automatic stage-2 tolerance, one for the whole set: the most stable joint plateau of the groupings' symmetry counts (soft log scale) on which every grouping's permutations form a group |
//! | | [`group`] | closure, multiplication table, 2D and Schoenflies names |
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
use crate::validate::check_points;
use distances::Distances;
use glam::{DMat3, DVec3};
pub use group::GroupInfo;
use serde::{Deserialize, Serialize};
pub use tolerance::Plateau;

/// In automatic mode the search runs up to this fraction of the grouping's median
/// nearest-neighbour distance; beyond about half the spacing every point is within τ of
/// two others and the count stops meaning anything. The tolerance chosen is below the
/// smallest of these tops over the groupings, so each grouping searches only up to the
/// smallest top found before it.
pub const AUTO_TOP_SPACING: f64 = 0.5;

/// Groupings are analysed in parallel once they hold this many points in all.
const PARALLEL_MIN_POINTS: usize = 64;

/// A 3D set whose thickness (smallest principal axis) is below this fraction of its size
/// is planar: its symmetries are searched as planar maps and it gains its plane's mirror.
/// (Round-off in the covariance of an exactly planar set leaves a thickness near 1e-8.)
pub const PLANAR_REL: f64 = 1e-6;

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
    /// Fixed stage-2 tolerance (absolute length); `None` = automatic (default).
    pub eps: Option<f64>,
    /// Analyse at most this many consistent groupings (default 32).
    pub max_groupings: usize,
    /// Skip groupings with fewer points (default 3: two points are always symmetric).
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
    /// `"auto"` or `"fixed"`.
    pub eps_source: &'static str,
    /// The plateau of this grouping's count that the automatic tolerance lies on: the range
    /// over which its count holds (`None` when fixed). The tolerance itself is shared by all
    /// groupings of the set.
    pub eps_plateau: Option<[f64; 2]>,
    /// The clusters, as sorted indices into the input.
    pub classes: Vec<Vec<usize>>,
    /// Cluster centroids (the grouping's points).
    pub centroids: Vec<DVec3>,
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

/// The set's radius about its centroid, after the point-set checks of
/// [`crate::validate::validate_points`] and at least two points that do not all coincide.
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
    });
    Ok(Rectified {
        result,
        grouping: k,
        points,
        max_move,
    })
}

fn set_radius(cloud: &PointCloud) -> Result<f64, GeometryError> {
    let pts = &cloud.points;
    check_points(pts.iter().map(|p| p.as_ref().as_slice()), 2, "point set")?;
    let c = pts.iter().sum::<DVec3>() / pts.len() as f64;
    let radius = pts.iter().map(|p| p.distance(c)).fold(0.0, f64::max);
    if radius == 0.0 {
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
/// # Errors
/// [`Error::Geometry`] for fewer than 2 points, non-finite or huge coordinates and
/// coincident points; [`Error::Option`] for absurd options. Hitting a node or time limit is
/// not an error: see [`ApproxResult::status`].
pub fn detect(cloud: &PointCloud, opts: &ApproxOptions) -> Result<ApproxResult, Error> {
    opts.validate()?;
    let radius = set_radius(cloud)?;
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
        .then(|| grouping::raw_grouping(&pts))
        .flatten();
    let ctx = Context {
        dim: cloud.dim,
        opts,
        deadline: &deadline,
    };
    let mut status = ApproxStatus::Complete;
    if opts.eps.is_some() {
        // A fixed tolerance needs no joint choice: each grouping is prepared, searched and
        // finished in one task, so a large grouping's work does not wait at a barrier.
        let (groupings, done) = alongside_stage1(
            &pts,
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
        let mut prep = prepare(&g.centroids, cloud.dim);
        prep.top = auto_top(&prep, f64::INFINITY);
        prep
    });
    let raw_top = raw_prep.as_ref().map(|p| p.top);
    let (groupings, scanned) = alongside_stage1(
        &pts,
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
        |_, (g, s)| finish(g, s, opts, choice),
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
    limits: grouping::GroupingLimits,
    raw: Option<(&grouping::Grouping, impl FnOnce() -> T + Send)>,
    rest_work: impl Fn(&[grouping::Grouping], bool) -> Vec<T> + Sync,
) -> (Vec<grouping::Grouping>, Vec<T>) {
    let raw_grouping = raw.as_ref().map(|r| r.0);
    let stage1_and_rest = || {
        let groupings = grouping::consistent_groupings(pts, limits);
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
}

impl Context<'_> {
    /// One grouping's search at its scan top, unless the time is up.
    fn search(&self, prep: &Prepared) -> Option<search::Outcome> {
        (!self.deadline.expired()).then(|| scan(prep, self.opts, self.deadline))
    }

    /// With a fixed tolerance a grouping needs no joint choice: it is prepared, searched
    /// and finished in one task, so a large grouping's work does not wait at a barrier.
    fn analyse_fixed(&self, g: &grouping::Grouping) -> Option<GroupingResult> {
        let mut prep = prepare(&g.centroids, self.dim);
        prep.top = self.opts.eps.unwrap_or(f64::INFINITY);
        let outcome = self.search(&prep)?;
        Some(finish(g, prep.into_scan(outcome), self.opts, None))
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
            prepare(&g.centroids, self.dim)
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

/// Centres and aligns one grouping's points (its `top` is set by the caller: the fixed
/// tolerance, or in automatic mode [`AUTO_TOP_SPACING`] times its point spacing, at most
/// the earlier groupings' tops).
fn prepare(centroids: &[DVec3], dim: Dim) -> Prepared {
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
        frame: Distances::new(local, planar),
        basis,
        planar,
        centroid: c,
        top: f64::INFINITY,
    }
}

/// Searches one prepared grouping at its scan top.
fn scan(prep: &Prepared, opts: &ApproxOptions, deadline: &Deadline) -> search::Outcome {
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

fn finish(
    g: &grouping::Grouping,
    s: Scan,
    opts: &ApproxOptions,
    choice: Option<tolerance::Choice>,
) -> GroupingResult {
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
    let eps = match (opts.eps, choice) {
        (Some(e), _) => e,
        (None, Some(ch)) => ch.eps,
        (None, None) => top,
    };
    let plateau = match opts.eps {
        Some(_) => None,
        None => tolerance::plateau_at(&sweep, eps).map(|k| sweep[k].tolerance),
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
    let group = group_info(&qs, &classes, n_classes, planar, dim);
    let rectified = table.as_ref().map(|t| {
        let exact = rectify::exact_representation(&qs, t);
        rectify::orbit_average(&frame.pts, &perms, &exact)
            .into_iter()
            .map(|p| c + basis * p)
            .collect()
    });
    GroupingResult {
        points: m,
        symmetries: n_classes,
        tolerance: [g.merge_distance, g.next_distance],
        eps,
        eps_source: if opts.eps.is_some() { "fixed" } else { "auto" },
        eps_plateau: plateau,
        classes: g.classes.clone(),
        centroids: g.centroids.clone(),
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

fn group_info(
    qs: &[DMat3],
    classes: &[usize],
    n_classes: usize,
    planar: bool,
    dim: Dim,
) -> GroupInfo {
    // One map per distinct isometry.
    let mut reps: Vec<DMat3> = Vec::with_capacity(n_classes);
    for c in 0..n_classes {
        if let Some(k) = classes.iter().position(|&x| x == c) {
            reps.push(qs[k]);
        }
    }
    let proper2 = reps.iter().filter(|q| q.determinant() > 0.0).count();
    if planar {
        let (name2, name3) = group::name_planar(proper2, reps.len() - proper2);
        return GroupInfo {
            name: if dim == Dim::Two {
                name2
            } else {
                name3.clone()
            },
            order: reps.len(),
            point_group_3d: name3,
            order_3d: 2 * reps.len(),
            proper: reps.len(),
            improper: reps.len(),
        };
    }
    GroupInfo {
        name: group::schoenflies(&reps),
        order: reps.len(),
        point_group_3d: group::schoenflies(&reps),
        order_3d: reps.len(),
        proper: proper2,
        improper: reps.len() - proper2,
    }
}

#[cfg(test)]
mod tests;
