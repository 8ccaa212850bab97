//! The exact detector's input pass: the checks of [`crate::validate`] without copying the
//! input, the vertex mean and extreme points gathered on the way, and the centred points with
//! the tolerance from their enclosing circle.

use super::options::ExactOptions;
use super::par;
use super::result::ToleranceUsed;
use crate::error::{Error, GeometryError};
use crate::geometry::min_enclosing_circle;
use crate::shape::Shape;
use glam::{DVec2, DVec3};

/// Vertices of a shape checked as [`crate::validate::validate`] would (same errors), without
/// copying the shape: finite, not too large, enough distinct vertices per ring, non-zero
/// extent. Returns the vertex mean.
pub(super) fn check_shape(shape: &Shape) -> Result<(DVec2, Extremes), Error> {
    if shape.rings.is_empty() {
        return Err(GeometryError::Empty.into());
    }
    let (mut lo, mut hi) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
    let (mut sum, mut count) = (DVec2::ZERO, 0usize);
    let mut ext = Extremes::new();
    for (r, ring) in shape.rings.iter().enumerate() {
        let pts = &ring.points;
        // Fixed chunks, combined in order (see `par`): the same sum on any thread count.
        let parts = par::map_chunks(pts.len(), |range| {
            let mut part = RingScan::new();
            let mut last = range.start.checked_sub(1).map(|j| pts[j]);
            for (j, &p) in range.clone().zip(&pts[range]) {
                if !p.is_finite() {
                    part.error = Some(GeometryError::NonFinite { ring: r, vertex: j });
                    break;
                }
                let m = p.abs().max_element();
                if m > crate::validate::MAX_COORDINATE {
                    part.error = Some(GeometryError::TooLarge {
                        ring: r,
                        vertex: j,
                        value: m,
                        limit: crate::validate::MAX_COORDINATE,
                    });
                    break;
                }
                if last != Some(p) {
                    part.distinct += 1;
                }
                last = Some(p);
                part.lo = part.lo.min(p);
                part.hi = part.hi.max(p);
                part.sum += p;
                part.ext.note(count + j, p);
            }
            part
        });
        let mut distinct = 0usize;
        for part in parts {
            if let Some(e) = part.error {
                return Err(e.into());
            }
            distinct += part.distinct;
            lo = lo.min(part.lo);
            hi = hi.max(part.hi);
            sum += part.sum;
            ext.merge(&part.ext);
        }
        count += pts.len();
        // validate drops a closing vertex equal to the first (repeats already merged).
        if ring.closed && distinct > 1 && pts.first() == pts.last() {
            distinct -= 1;
        }
        let (min, what) = if ring.closed {
            (3, "closed ring")
        } else {
            (2, "polyline")
        };
        if distinct < min {
            return Err(GeometryError::TooFewVertices {
                ring: r,
                count: distinct,
                min,
                what,
            }
            .into());
        }
    }
    if hi - lo == DVec2::ZERO {
        return Err(GeometryError::ZeroExtent.into());
    }
    Ok((sum / count as f64, ext))
}

/// What [`check_shape`] gathers from one chunk of a ring.
struct RingScan {
    error: Option<GeometryError>,
    distinct: usize,
    lo: DVec2,
    hi: DVec2,
    sum: DVec2,
    ext: Extremes,
}

impl RingScan {
    fn new() -> Self {
        RingScan {
            error: None,
            distinct: 0,
            lo: DVec2::splat(f64::INFINITY),
            hi: DVec2::splat(f64::NEG_INFINITY),
            sum: DVec2::ZERO,
            ext: Extremes::new(),
        }
    }
}

/// Directions along which [`planar_setup`] records the extreme points.
const EXTREME_DIRS: [DVec2; 4] = [
    DVec2::X,
    DVec2::Y,
    DVec2::new(1.0, 1.0),
    DVec2::new(1.0, -1.0),
];

/// The indices of the extreme points along [`EXTREME_DIRS`] (both ways), gathered in a pass
/// that reads the points anyway (the input check), so that centring them is a plain copy.
/// Extreme in the input's coordinates is extreme after centring too (up to round-off, which
/// only changes the starting sample of [`enclosing_radius`], not its result).
#[derive(Clone, Copy)]
pub(super) struct Extremes([(f64, usize, f64, usize); 4]);

impl Extremes {
    pub(super) fn new() -> Self {
        Extremes([(f64::INFINITY, 0, f64::NEG_INFINITY, 0); 4])
    }

    pub(super) fn note(&mut self, i: usize, p: DVec2) {
        for (e, d) in self.0.iter_mut().zip(&EXTREME_DIRS) {
            let v = p.dot(*d);
            if v < e.0 {
                (e.0, e.1) = (v, i);
            }
            if v > e.2 {
                (e.2, e.3) = (v, i);
            }
        }
    }

    /// Merges the extremes of later points (ties keep the earlier point, as [`Self::note`]).
    fn merge(&mut self, later: &Extremes) {
        for (e, l) in self.0.iter_mut().zip(&later.0) {
            if l.0 < e.0 {
                (e.0, e.1) = (l.0, l.1);
            }
            if l.2 > e.2 {
                (e.2, e.3) = (l.2, l.3);
            }
        }
    }

    fn indices(&self) -> impl Iterator<Item = usize> + '_ {
        self.0.iter().flat_map(|e| [e.1, e.3])
    }
}

/// Radius of the minimum enclosing circle, by guess and check: the circle of a few extreme
/// points (`sample`), grown by the points found outside it, until it contains every point
/// (then it is the minimum enclosing circle of the whole set: no smaller circle contains
/// its subset). A few O(n) passes instead of a shuffle of all points; falls back to
/// [`min_enclosing_circle`] of everything if the guesses do not settle.
fn enclosing_radius(local: &[DVec3], mut sample: Vec<DVec2>) -> f64 {
    let all = || local.iter().map(|p| p.truncate()).collect::<Vec<DVec2>>();
    if local.len() <= 64 {
        return min_enclosing_circle(&all()).map_or(0.0, |c| c.radius);
    }
    for _ in 0..32 {
        let Some(c) = min_enclosing_circle(&sample) else {
            break;
        };
        // The same containment slack as `min_enclosing_circle`.
        let lim = c.radius * (1.0 + 1e-12) + 1e-300;
        let lim2 = lim * lim;
        // Per chunk: the first 16 points outside, how many, and the farthest (the first of
        // equals), merged in order, as one pass in order would find them.
        let parts = par::map_chunks(local.len(), |range| {
            let mut far = (lim2, None);
            let (mut first, mut outside) = (Vec::new(), 0usize);
            for p in &local[range] {
                let p = p.truncate();
                let d2 = p.distance_squared(c.center);
                if d2 > lim2 && p.distance(c.center) > lim {
                    if outside < 16 {
                        first.push(p);
                    }
                    outside += 1;
                    if d2 > far.0 {
                        far = (d2, Some(p));
                    }
                }
            }
            (far, first, outside)
        });
        let mut far = (lim2, None);
        let mut outside = 0usize;
        for (f, first, count) in parts {
            sample.extend(first.into_iter().take(16usize.saturating_sub(outside)));
            outside += count;
            if f.1.is_some() && f.0 > far.0 {
                far = f;
            }
        }
        match far.1 {
            None if outside == 0 => return c.radius,
            Some(p) => sample.push(p),
            None => {}
        }
    }
    min_enclosing_circle(&all()).map_or(0.0, |c| c.radius)
}

/// The centred points (z = 0), and the tolerance from their enclosing circle (started from
/// the extreme points `ext`).
pub(super) fn planar_setup(
    points: &[DVec2],
    mean: DVec2,
    ext: &Extremes,
    opts: &ExactOptions,
) -> (Vec<DVec3>, ToleranceUsed) {
    let mut local = vec![DVec3::ZERO; points.len()];
    par::for_chunks_mut(&mut local, |start, part| {
        for (l, &p) in part.iter_mut().zip(&points[start..]) {
            *l = (p - mean).extend(0.0);
        }
    });
    let sample = ext.indices().map(|i| local[i].truncate()).collect();
    let radius = enclosing_radius(&local, sample);
    let tolerance = ToleranceUsed {
        eps: opts.eps,
        radius,
        abs: opts.eps * radius,
        angle_deg: opts.angle_tol_deg,
    };
    (local, tolerance)
}
