//! The planar point groups a shape can be symmetrized to ([`GroupChoice`]), and the
//! arithmetic of their elements in the solve frame ([`Element`]).
//!
//! In the solve frame the centre is the origin and the first mirror axis is the Y axis.
//! `r` is the rotation by `2π/k` counter-clockwise and `s` the reflection `(x, y) ↦ (−x, y)`;
//! every element is `r^m s^f` (`f ∈ {0, 1}`), so `C_k = {r^m}` and `D_k = {r^m, r^m s}`.
//! `r^m s` is the reflection about the line at `π m / k` from the Y axis.

use crate::error::OptionError;
use glam::DVec2;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// Largest `k` accepted for `Ck` / `Dk`.
pub const MAX_GROUP_K: u32 = 360;

/// The symmetry the output must have ([`super::SymmetrizeOptions::group`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GroupChoice {
    /// One mirror axis (`D1`): the paper's formulation, the default.
    #[default]
    Mirror,
    /// `Ck`: `k`-fold rotation about a centre (`k ≥ 2`).
    Cyclic(u32),
    /// `Dk`: `k` mirror axes through a centre and the rotations between them (`k ≥ 2`).
    Dihedral(u32),
    /// Propose groups from the shape, solve each and `D1`, keep the one that explains the
    /// shape best (see the symmetrize docs).
    Auto,
}

impl GroupChoice {
    /// A fixed group by name and order, `None` for [`GroupChoice::Auto`].
    pub fn fixed(&self) -> Option<PlanarGroup> {
        match *self {
            GroupChoice::Mirror => Some(PlanarGroup::Dihedral(1)),
            GroupChoice::Cyclic(k) => Some(PlanarGroup::Cyclic(k)),
            GroupChoice::Dihedral(1) => Some(PlanarGroup::Dihedral(1)),
            GroupChoice::Dihedral(k) => Some(PlanarGroup::Dihedral(k)),
            GroupChoice::Auto => None,
        }
    }

    /// Rejects `k` outside `[2, MAX_GROUP_K]` (`D1` is the mirror).
    pub fn validate(&self) -> Result<(), OptionError> {
        match *self {
            GroupChoice::Cyclic(k) | GroupChoice::Dihedral(k)
                if !(1..=MAX_GROUP_K).contains(&k) || matches!(*self, GroupChoice::Cyclic(1)) =>
            {
                Err(OptionError::new(
                    "group",
                    self.to_string(),
                    "k must be in 2..=360 for Ck and 1..=360 for Dk",
                ))
            }
            _ => Ok(()),
        }
    }
}

impl fmt::Display for GroupChoice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GroupChoice::Mirror => write!(f, "D1"),
            GroupChoice::Cyclic(k) => write!(f, "C{k}"),
            GroupChoice::Dihedral(k) => write!(f, "D{k}"),
            GroupChoice::Auto => write!(f, "auto"),
        }
    }
}

impl FromStr for GroupChoice {
    type Err = OptionError;

    /// `D1` (or `mirror`), `Ck`, `Dk` (case-insensitive) or `auto`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let t = s.trim().to_ascii_lowercase();
        let bad = || {
            OptionError::new(
                "group",
                s.to_string(),
                "expected D1, Ck, Dk (k = 2..=360) or auto",
            )
        };
        let g = match t.as_str() {
            "auto" => GroupChoice::Auto,
            "mirror" | "d1" => GroupChoice::Mirror,
            _ => {
                let (kind, k) = t.split_at(1.min(t.len()));
                let k: u32 = k.parse().map_err(|_| bad())?;
                match kind {
                    "c" => GroupChoice::Cyclic(k),
                    "d" if k == 1 => GroupChoice::Mirror,
                    "d" => GroupChoice::Dihedral(k),
                    _ => return Err(bad()),
                }
            }
        };
        g.validate()?;
        Ok(g)
    }
}

impl Serialize for GroupChoice {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_string())
    }
}

impl<'de> Deserialize<'de> for GroupChoice {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

/// A fixed planar point group.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PlanarGroup {
    /// `Ck`.
    Cyclic(u32),
    /// `Dk` (`D1`: one mirror).
    Dihedral(u32),
}

impl PlanarGroup {
    /// `k`.
    pub fn k(&self) -> u32 {
        match *self {
            PlanarGroup::Cyclic(k) | PlanarGroup::Dihedral(k) => k,
        }
    }

    /// Whether the group has mirrors.
    pub fn has_mirrors(&self) -> bool {
        matches!(self, PlanarGroup::Dihedral(_))
    }

    /// Number of elements.
    pub fn order(&self) -> usize {
        match *self {
            PlanarGroup::Cyclic(k) => k as usize,
            PlanarGroup::Dihedral(k) => 2 * k as usize,
        }
    }

    /// `Ck` / `Dk`.
    pub fn name(&self) -> String {
        match *self {
            PlanarGroup::Cyclic(k) => format!("C{k}"),
            PlanarGroup::Dihedral(k) => format!("D{k}"),
        }
    }

    /// Whether a group detected as `name` (`Cm` / `Dm`) contains this one (up to where its
    /// axes lie): `Ck ⊂ Cm, Dm` when `k | m`, `Dk ⊂ Dm` when `k | m`.
    pub fn is_contained_in(&self, name: &str) -> bool {
        let (kind, m) = name.split_at(1.min(name.len()));
        let Ok(m) = m.parse::<u32>() else {
            return false;
        };
        let k = self.k();
        m % k == 0
            && match self {
                PlanarGroup::Cyclic(_) => kind == "C" || kind == "D",
                PlanarGroup::Dihedral(_) => kind == "D",
            }
    }
}

/// One group element `r^rot s^mirror` of `C_k` / `D_k` in the solve frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Element {
    /// Power of the rotation `r` (in `0..k`).
    pub(crate) rot: u32,
    /// Whether the reflection `s` comes first.
    pub(crate) mirror: bool,
}

impl Element {
    pub(crate) const IDENTITY: Element = Element {
        rot: 0,
        mirror: false,
    };
}

/// The elements of `C_k` / `D_k` with their matrices, for fast application.
#[derive(Clone, Debug)]
pub(crate) struct Algebra {
    pub(crate) k: u32,
    /// `cos`, `sin` of `2π m / k` per `m`.
    trig: Vec<(f64, f64)>,
}

impl Algebra {
    pub(crate) fn new(k: u32) -> Self {
        let k = k.max(1);
        let trig = (0..k)
            .map(|m| {
                // Exact values at the quarter turns, so that C4 / D2 / D4 outputs are exact.
                let a = 2.0 * PI * m as f64 / k as f64;
                match (4 * m) % k {
                    0 => match 4 * m / k {
                        0 => (1.0, 0.0),
                        1 => (0.0, 1.0),
                        2 => (-1.0, 0.0),
                        _ => (0.0, -1.0),
                    },
                    _ => (a.cos(), a.sin()),
                }
            })
            .collect();
        Self { k, trig }
    }

    /// The rotation generator `r`.
    pub(crate) fn r(&self) -> Element {
        Element {
            rot: 1 % self.k,
            mirror: false,
        }
    }

    /// The reflection generator `s` (about the Y axis).
    pub(crate) fn s(&self) -> Element {
        Element {
            rot: 0,
            mirror: true,
        }
    }

    /// `a ∘ b` (apply `b` first).
    pub(crate) fn compose(&self, a: Element, b: Element) -> Element {
        let k = self.k;
        // s r^b = r^{−b} s.
        let rot = if a.mirror {
            (a.rot + k - b.rot % k) % k
        } else {
            (a.rot + b.rot) % k
        };
        Element {
            rot,
            mirror: a.mirror ^ b.mirror,
        }
    }

    /// `a⁻¹`.
    pub(crate) fn inverse(&self, a: Element) -> Element {
        if a.mirror {
            a
        } else {
            Element {
                rot: (self.k - a.rot) % self.k,
                mirror: false,
            }
        }
    }

    /// `g · p`.
    pub(crate) fn apply(&self, g: Element, p: DVec2) -> DVec2 {
        let p = if g.mirror { DVec2::new(-p.x, p.y) } else { p };
        let (c, s) = self.trig[g.rot as usize];
        DVec2::new(c * p.x - s * p.y, s * p.x + c * p.y)
    }

    /// `g⁻¹ · p`.
    pub(crate) fn apply_inverse(&self, g: Element, p: DVec2) -> DVec2 {
        self.apply(self.inverse(g), p)
    }

    /// The unit direction of the mirror line of a reflection `r^m s`: the Y axis turned by
    /// `π m / k`.
    pub(crate) fn mirror_direction(&self, g: Element) -> DVec2 {
        let a = PI * g.rot as f64 / self.k as f64;
        DVec2::new(-a.sin(), a.cos())
    }

    /// Every element (rotations first).
    #[cfg(test)]
    pub(crate) fn elements(&self, mirrors: bool) -> Vec<Element> {
        let mut out: Vec<Element> = (0..self.k)
            .map(|rot| Element { rot, mirror: false })
            .collect();
        if mirrors {
            out.extend((0..self.k).map(|rot| Element { rot, mirror: true }));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elements_compose_as_their_matrices() {
        for k in [1u32, 2, 3, 5, 6, 24] {
            let a = Algebra::new(k);
            let p = DVec2::new(0.3, -1.7);
            for g in a.elements(true) {
                for h in a.elements(true) {
                    let gh = a.compose(g, h);
                    let want = a.apply(g, a.apply(h, p));
                    assert!(
                        (a.apply(gh, p) - want).length() < 1e-12,
                        "k {k} {g:?} {h:?}"
                    );
                }
                assert!((a.apply_inverse(g, a.apply(g, p)) - p).length() < 1e-12);
                if g.mirror {
                    let d = a.mirror_direction(g);
                    assert!((a.apply(g, d) - d).length() < 1e-12, "k {k} {g:?}");
                }
            }
        }
    }

    #[test]
    fn names_parse_and_print() {
        for (s, g) in [
            ("D1", GroupChoice::Mirror),
            ("mirror", GroupChoice::Mirror),
            ("c5", GroupChoice::Cyclic(5)),
            ("D24", GroupChoice::Dihedral(24)),
            ("auto", GroupChoice::Auto),
        ] {
            assert_eq!(s.parse::<GroupChoice>().unwrap(), g);
        }
        for bad in ["C1", "C0", "D0", "E3", "D", "C361", "Dx"] {
            assert!(bad.parse::<GroupChoice>().is_err(), "{bad}");
        }
        assert_eq!(GroupChoice::Dihedral(6).to_string(), "D6");
        assert!(PlanarGroup::Cyclic(3).is_contained_in("D6"));
        assert!(PlanarGroup::Dihedral(3).is_contained_in("D6"));
        assert!(!PlanarGroup::Dihedral(3).is_contained_in("C6"));
        assert!(!PlanarGroup::Cyclic(4).is_contained_in("C6"));
    }
}
