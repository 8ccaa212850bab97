//! Rigid transforms as `glam::DAffine2`: reflection across a line, and (for tests) rotation
//! about a point.

use glam::{DAffine2, DMat2, DVec2};

/// Rotation by `angle` radians (counter-clockwise) about `center`.
#[cfg(test)]
pub fn rotate_about(center: DVec2, angle: f64) -> DAffine2 {
    DAffine2::from_translation(center)
        * DAffine2::from_angle(angle)
        * DAffine2::from_translation(-center)
}

/// Reflection across the line through `point` with direction `direction` (need not be unit).
/// Returns `None` if the direction is zero or not finite.
pub fn reflect_across_line(point: DVec2, direction: DVec2) -> Option<DAffine2> {
    let d = direction.try_normalize()?;
    // Householder form: R = 2 d dᵀ − I.
    let m = DMat2::from_cols(
        DVec2::new(2.0 * d.x * d.x - 1.0, 2.0 * d.x * d.y),
        DVec2::new(2.0 * d.x * d.y, 2.0 * d.y * d.y - 1.0),
    );
    Some(
        DAffine2::from_translation(point)
            * DAffine2::from_mat2(m)
            * DAffine2::from_translation(-point),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection_is_an_involution_that_fixes_the_line() {
        let r = reflect_across_line(DVec2::new(1.0, 2.0), DVec2::new(1.0, 1.0)).unwrap();
        let p = DVec2::new(3.0, -1.0);
        assert!((r.transform_point2(r.transform_point2(p)) - p).length() < 1e-12);
        let on = DVec2::new(4.0, 5.0);
        assert!((r.transform_point2(on) - on).length() < 1e-12);
        assert!(reflect_across_line(DVec2::ZERO, DVec2::ZERO).is_none());
    }

    #[test]
    fn rotation_about_a_point() {
        let r = rotate_about(DVec2::new(1.0, 1.0), std::f64::consts::FRAC_PI_2);
        let q = r.transform_point2(DVec2::new(2.0, 1.0));
        assert!((q - DVec2::new(1.0, 2.0)).length() < 1e-12);
    }
}
