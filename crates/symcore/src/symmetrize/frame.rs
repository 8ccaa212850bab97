//! The solve frame: centre, rotation and scale that put a candidate axis on `x' = 0`.
//!
//! `x' = s·(cos θ·x + sin θ·y)`, `y' = s·(cos θ·y − sin θ·x)` after subtracting the centre
//! (by default the centre of the minimum enclosing circle), so the axis through the centre
//! with direction `(−sin θ, cos θ)` becomes `x' = 0` (θ = 0: the Y axis; angles turn
//! counter-clockwise). The scale `s` maps the enclosing radius to a reference radius
//! (default [`REFERENCE_RADIUS`]) so that λ means the same at any input scale; the paper
//! mode uses `s = 1` and rounds the rotated coordinates to `f32` as the paper's code does.

use glam::DVec2;

/// Enclosing radius the shape is normalised to by default (the middle of the paper's data,
/// whose radii run from 16 to 115).
pub const REFERENCE_RADIUS: f64 = 50.0;

/// A solve frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisFrame {
    /// A point on the axis, in input coordinates (the frame origin).
    pub center: DVec2,
    /// Axis angle θ in radians (direction `(−sin θ, cos θ)`).
    pub angle: f64,
    /// Scale from input to frame units.
    pub scale: f64,
    /// Round frame coordinates to `f32` (paper mode).
    pub f32_coords: bool,
}

impl AxisFrame {
    /// Input point → frame point.
    pub fn frame_point(&self, p: DVec2) -> DVec2 {
        let (s, c) = self.angle.sin_cos();
        let d = p - self.center;
        let q = self.scale * DVec2::new(c * d.x + s * d.y, c * d.y - s * d.x);
        if self.f32_coords {
            DVec2::new(q.x as f32 as f64, q.y as f32 as f64)
        } else {
            q
        }
    }

    /// Frame point → input point (inverse of [`AxisFrame::frame_point`] up to the f32 rounding).
    pub fn input_point(&self, q: DVec2) -> DVec2 {
        let (s, c) = self.angle.sin_cos();
        let q = q / self.scale;
        self.center + DVec2::new(c * q.x - s * q.y, s * q.x + c * q.y)
    }
}
