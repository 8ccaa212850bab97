//! Algorithm 2b: rotational symmetry of a 3D point set about a given axis, and the mirror
//! planes that contain the axis.
//!
//! Points are expressed in cylindrical coordinates about the axis (a right-handed frame
//! `e1, e2, e3 = axis direction`, see [`frame`]); points within `tol / 2` of the axis are
//! fixed, the others are grouped into cycles of equal label and `(r, z)` (single linkage on
//! z, then on r, gap `2·tol`, within each label), and each cycle is encoded by its successive angle differences exactly as
//! in the planar case: rotation order = gcd of the cycle orders, mirrors = planes common to
//! all cycles, everything verified in 3D.

use super::group::Found;
use super::points2d;
use glam::DVec3;

/// A right-handed orthonormal frame `(e1, e2, e3)` with `e3 = dir / |dir|`; `e1` is the
/// unit vector along `e3 × a` where `a` is the world axis least aligned with `e3` (x, then
/// y, then z on ties), so the frame is a fixed function of the direction.
pub fn frame(dir: DVec3) -> Option<(DVec3, DVec3, DVec3)> {
    let e3 = dir.try_normalize()?;
    let a = e3.abs();
    let helper = if a.x <= a.y && a.x <= a.z {
        DVec3::X
    } else if a.y <= a.z {
        DVec3::Y
    } else {
        DVec3::Z
    };
    let e1 = e3.cross(helper).try_normalize()?;
    let e2 = e3.cross(e1);
    Some((e1, e2, e3))
}

/// The axial group of `local` points (already in the axis frame, axis = z), mapping points
/// only onto points of their label (`labels`: one id per point, if labelled).
pub fn detect(local: &[DVec3], tol: f64, angle_tol: f64, labels: Option<&[u32]>) -> Found {
    let rings = points2d::split_rings(local, tol, true, labels);
    points2d::search(local, &rings, tol, angle_tol, &|_| true)
}
