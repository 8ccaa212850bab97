//! Minimum enclosing circle (Welzl's algorithm in its iterative form, expected linear time
//! after a deterministic shuffle, so the same input always gives the same circle).

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// A circle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Circle {
    /// Centre.
    pub center: DVec2,
    /// Radius (≥ 0).
    pub radius: f64,
}

impl Circle {
    fn contains(&self, p: DVec2) -> bool {
        // Relative slack so that points on the circle (up to round-off) count as inside.
        p.distance(self.center) <= self.radius * (1.0 + 1e-12) + 1e-300
    }

    fn from2(a: DVec2, b: DVec2) -> Circle {
        let center = 0.5 * (a + b);
        Circle {
            center,
            radius: a.distance(center).max(b.distance(center)),
        }
    }

    fn from3(a: DVec2, b: DVec2, c: DVec2) -> Circle {
        let (ab, ac) = (b - a, c - a);
        let d = 2.0 * ab.perp_dot(ac);
        if d.abs() <= f64::EPSILON * ab.length_squared().max(ac.length_squared()) {
            // Collinear: the circle on the two farthest points.
            let cands = [
                Circle::from2(a, b),
                Circle::from2(a, c),
                Circle::from2(b, c),
            ];
            return cands
                .into_iter()
                .max_by(|x, y| x.radius.total_cmp(&y.radius))
                .unwrap_or(Circle {
                    center: a,
                    radius: 0.0,
                });
        }
        let (b2, c2) = (ab.length_squared(), ac.length_squared());
        let u = DVec2::new(ac.y * b2 - ab.y * c2, ab.x * c2 - ac.x * b2) / d;
        let center = a + u;
        let radius = a
            .distance(center)
            .max(b.distance(center))
            .max(c.distance(center));
        Circle { center, radius }
    }
}

/// The smallest circle containing every point; `None` for no points.
///
/// Non-finite points give a non-finite circle; validate input first.
///
/// # Examples
/// ```
/// use glam::DVec2;
/// let c = symcore::min_enclosing_circle(&[
///     DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0), DVec2::new(0.0, 0.5),
/// ]).unwrap();
/// assert!(c.center.length() < 1e-12 && (c.radius - 1.0).abs() < 1e-12);
/// ```
pub fn min_enclosing_circle(points: &[DVec2]) -> Option<Circle> {
    let first = *points.first()?;
    let mut p = points.to_vec();
    shuffle(&mut p);
    let mut c = Circle {
        center: first,
        radius: 0.0,
    };
    c.center = p[0];
    for i in 1..p.len() {
        if c.contains(p[i]) {
            continue;
        }
        c = Circle {
            center: p[i],
            radius: 0.0,
        };
        for j in 0..i {
            if c.contains(p[j]) {
                continue;
            }
            c = Circle::from2(p[i], p[j]);
            for k in 0..j {
                if !c.contains(p[k]) {
                    c = Circle::from3(p[i], p[j], p[k]);
                }
            }
        }
    }
    Some(c)
}

/// Fisher–Yates with a fixed-seed SplitMix64: expected-linear Welzl, deterministic output.
fn shuffle(p: &mut [DVec2]) {
    let mut rng = crate::splitmix::SplitMix64(0x9E37_79B9_7F4A_7C15 ^ p.len() as u64);
    for i in (1..p.len()).rev() {
        p.swap(i, rng.below(i + 1));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: the smallest of all circles through 2 or 3 points that contains all.
    fn brute(points: &[DVec2]) -> f64 {
        let mut best = f64::INFINITY;
        let n = points.len();
        let all = |c: &Circle| {
            points
                .iter()
                .all(|&p| p.distance(c.center) <= c.radius * (1.0 + 1e-9) + 1e-12)
        };
        for i in 0..n {
            for j in i + 1..n {
                let c = Circle::from2(points[i], points[j]);
                if all(&c) {
                    best = best.min(c.radius);
                }
                for k in j + 1..n {
                    let c = Circle::from3(points[i], points[j], points[k]);
                    if all(&c) {
                        best = best.min(c.radius);
                    }
                }
            }
        }
        best
    }

    #[test]
    fn matches_brute_force_on_random_sets() {
        let mut s: u64 = 1;
        let mut rnd = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        for n in 2..25 {
            let pts: Vec<DVec2> = (0..n)
                .map(|_| DVec2::new(rnd() * 10.0, rnd() * 3.0))
                .collect();
            let c = min_enclosing_circle(&pts).unwrap();
            assert!(
                pts.iter()
                    .all(|p| p.distance(c.center) <= c.radius * (1.0 + 1e-9))
            );
            assert!(
                (c.radius - brute(&pts)).abs() < 1e-9 * c.radius.max(1.0),
                "n={n}"
            );
        }
    }

    #[test]
    fn degenerate_inputs() {
        assert!(min_enclosing_circle(&[]).is_none());
        let one = min_enclosing_circle(&[DVec2::new(2.0, 3.0)]).unwrap();
        assert_eq!((one.center, one.radius), (DVec2::new(2.0, 3.0), 0.0));
        let line = [DVec2::ZERO, DVec2::new(1.0, 1.0), DVec2::new(2.0, 2.0)];
        let c = min_enclosing_circle(&line).unwrap();
        assert!((c.center - DVec2::new(1.0, 1.0)).length() < 1e-12);
    }
}
