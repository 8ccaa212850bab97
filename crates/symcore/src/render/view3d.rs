//! Orthographic pictures of 3D detection results ([`Detection3dScene`]): the view, the depth
//! order of the faces, and the display list (drawn by the same PNG and SVG backends as the
//! planar pictures).
//!
//! The view puts the principal axis (the scene's first) upright on the page and looks at the
//! centre from 20° above the plane perpendicular to it, from the azimuth (of 24 tried) at
//! which no rotation axis is seen end-on and the mirror planes are seen least edge-on, so
//! every element the picture lists is visible. Faces are painted back to front
//! (painter's order by mean depth, exact for convex solids), translucent, each with its
//! outline, so hidden edges show through faintly; meshes of more than
//! [`MAX_PAINTED_FACES`] faces are drawn as their edges only. Axes are drawn on top, from
//! −1.3 R to 1.3 R about the centre (R the largest distance of a vertex from it), labelled
//! `Cn` at their upper end; each mirror plane is its dashed circle of radius 1.15 R.

use super::draw::{Builder, Canvas, Fit, Item, Px, fmt_num};
use super::scene::Detection3dScene;
use super::style::{self, fold_color};
use super::{RenderError, RenderOptions, font};
use crate::geometry::BBox;
use glam::{DVec2, DVec3};
use std::f64::consts::TAU;

/// Meshes with more faces are drawn as their edges (one stroke) instead of painted faces.
pub const MAX_PAINTED_FACES: usize = 4096;

/// Elevation of the view above the plane perpendicular to the principal axis.
const ELEVATION_DEG: f64 = 20.0;

/// The orthographic camera: page right, page up, and the direction towards the viewer.
#[derive(Clone, Copy, Debug, PartialEq)]
struct View {
    right: DVec3,
    up: DVec3,
    toward: DVec3,
}

impl View {
    fn project(&self, v: DVec3) -> DVec2 {
        DVec2::new(v.dot(self.right), v.dot(self.up))
    }

    fn depth(&self, v: DVec3) -> f64 {
        v.dot(self.toward)
    }
}

/// A unit vector perpendicular to the unit vector `u` (deterministic).
fn perpendicular(u: DVec3) -> DVec3 {
    let a = u.abs();
    let other = if a.x <= a.y && a.x <= a.z {
        DVec3::X
    } else if a.y <= a.z {
        DVec3::Y
    } else {
        DVec3::Z
    };
    u.cross(other).normalize()
}

/// The view of the module docs: the principal axis up, the best of 24 azimuths.
fn choose_view(axes: &[DVec3], normals: &[DVec3]) -> View {
    let up = axes
        .first()
        .or(normals.first())
        .copied()
        .unwrap_or(DVec3::Z);
    let a = perpendicular(up);
    let b = up.cross(a);
    let el = ELEVATION_DEG.to_radians();
    let mut best: Option<(f64, DVec3)> = None;
    for k in 0..24 {
        // 7° off the 15° grid: regular solids put no axis exactly there.
        let az = (15.0 * k as f64 + 7.0).to_radians();
        let toward = (a * az.cos() + b * az.sin()) * el.cos() + up * el.sin();
        let end_on = axes
            .iter()
            .map(|u| u.cross(toward).length())
            .fold(1.0, f64::min);
        let edge_on = normals
            .iter()
            .map(|n| n.dot(toward).abs())
            .fold(1.0, f64::min);
        let score = end_on + 0.5 * edge_on;
        if best.is_none_or(|(s, _)| score > s + 1e-12) {
            best = Some((score, toward));
        }
    }
    let toward = best.map_or(up, |(_, t)| t);
    let right = up.cross(toward).normalize();
    View {
        right,
        up: toward.cross(right),
        toward,
    }
}

/// Fails on the first non-finite coordinate, zero direction or vertex index out of range.
fn check(scene: &Detection3dScene) -> Result<(), RenderError> {
    if let Some(index) = scene.vertices.iter().position(|p| !p.is_finite()) {
        return Err(RenderError::NonFinite {
            what: "vertices",
            index,
        });
    }
    if !scene.center.is_finite() {
        return Err(RenderError::NonFinite {
            what: "center",
            index: 0,
        });
    }
    let directions = scene
        .rotation_axes
        .iter()
        .map(|a| a.0)
        .chain(scene.mirror_normals.iter().copied());
    for (index, d) in directions.enumerate() {
        if !(d.is_finite() && d.length_squared() > 0.0) {
            return Err(RenderError::BadAxis { index });
        }
    }
    let n = scene.vertices.len();
    if let Some(&vertex) = scene.faces.iter().flatten().find(|&&v| v >= n) {
        return Err(RenderError::VertexOutOfRange {
            vertex,
            vertex_count: n,
        });
    }
    Ok(())
}

/// The display list of a [`Detection3dScene`].
pub(crate) fn detection3d_canvas(
    scene: &Detection3dScene,
    o: &RenderOptions,
) -> Result<Canvas, RenderError> {
    check(scene)?;
    let mut b = Builder::new(o)?;
    let axes: Vec<DVec3> = scene
        .rotation_axes
        .iter()
        .map(|a| a.0.normalize())
        .collect();
    let normals: Vec<DVec3> = scene.mirror_normals.iter().map(|n| n.normalize()).collect();
    let view = choose_view(&axes, &normals);
    let c = scene.center;
    let radius = scene
        .vertices
        .iter()
        .map(|p| p.distance(c))
        .fold(0.0, f64::max);
    // A single point (or none) still gets axes of a visible length.
    let radius = if radius > 0.0 { radius } else { 1.0 };
    let on_page = |p: DVec3| view.project(p - c);

    let mut entries = vec![
        format!("group {}", scene.group),
        format!("rotation axes {}", scene.rotation_axes.len()),
        format!("mirror planes {}", scene.mirror_normals.len()),
        format!("inversion {}", if scene.inversion { "yes" } else { "no" }),
        format!(
            "centre ({}, {}, {})",
            fmt_num(c.x),
            fmt_num(c.y),
            fmt_num(c.z)
        ),
    ];
    if !scene.caption.is_empty() {
        entries.push(scene.caption.clone());
    }
    let full = b.legend(&entries, o.legend);
    let area = full.inset(b.margin);

    // Everything drawn lies within 1.3 R of the centre (axes) or 1.15 R (planes).
    let reach = 1.3 * radius;
    let corners = [DVec2::new(-reach, -reach), DVec2::new(reach, reach)];
    let bbox = BBox::of(scene.vertices.iter().map(|&p| on_page(p)).chain(corners));
    let fit = Fit::new(bbox, area);
    let px = |p: DVec3| fit.px(on_page(p));
    let w = b.pens.line;

    // Mirror planes first, under the solid: dashed circles.
    for n in &normals {
        let e1 = perpendicular(*n);
        let e2 = n.cross(e1);
        let r = 1.15 * radius;
        let circle: Vec<Px> = (0..96)
            .map(|k| {
                let t = TAU * k as f64 / 96.0;
                px(c + r * (e1 * t.cos() + e2 * t.sin()))
            })
            .collect();
        b.push(Item::Stroke {
            paths: vec![(circle, true)],
            color: style::AXIS,
            width: (w * 0.8).max(1.0),
            dash: Some((5.0 * w, 3.0 * w)),
        });
    }

    if scene.faces.is_empty() {
        if !scene.vertices.is_empty() {
            b.push(Item::Dots {
                centers: scene.vertices.iter().map(|&p| px(p)).collect(),
                radius: w * 1.5 + 1.5,
                fill: Some(style::POINT),
                outline: None,
            });
        }
    } else if scene.faces.len() <= MAX_PAINTED_FACES {
        let depth = |f: &Vec<usize>| {
            f.iter()
                .map(|&v| view.depth(scene.vertices[v] - c))
                .sum::<f64>()
                / f.len().max(1) as f64
        };
        let mut order: Vec<(f64, usize)> = scene
            .faces
            .iter()
            .enumerate()
            .map(|(i, f)| (depth(f), i))
            .collect();
        // Far faces first; ties by face index, so the picture is deterministic.
        order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        for (_, i) in order {
            let ring: Vec<Px> = scene.faces[i]
                .iter()
                .map(|&v| px(scene.vertices[v]))
                .collect();
            b.push(Item::Fill {
                rings: vec![ring.clone()],
                color: style::FILL_TRANSLUCENT,
            });
            b.push(Item::Stroke {
                paths: vec![(ring, true)],
                color: style::BLACK,
                width: w,
                dash: None,
            });
        }
    } else {
        let paths = scene
            .faces
            .iter()
            .map(|f| (f.iter().map(|&v| px(scene.vertices[v])).collect(), true))
            .collect();
        b.push(Item::Stroke {
            paths,
            color: style::GHOST,
            width: (w * 0.5).max(0.5),
            dash: None,
        });
    }

    // Rotation axes on top, labelled at the end that is higher on the page.
    let ts = b.pens.text_scale;
    for (u, &(_, fold)) in axes.iter().zip(&scene.rotation_axes) {
        let color = fold_color(fold);
        let (p, q) = (c - reach * *u, c + reach * *u);
        b.push(Item::Stroke {
            paths: vec![(vec![px(p), px(q)], false)],
            color,
            width: w * 1.5,
            dash: None,
        });
        let top = if on_page(q).y >= on_page(p).y { q } else { p };
        let at = fit.map(on_page(top));
        let label = match fold {
            Some(k) => format!("C{k}"),
            None => "C∞".to_string(),
        };
        let h = f64::from(font::GLYPH_HEIGHT * ts);
        b.push(Item::Text {
            x: (at.x + f64::from(2 * ts)) as f32,
            y: (at.y - h - f64::from(ts)) as f32,
            text: label,
            scale: ts,
            color,
        });
    }
    b.push(Item::Dots {
        centers: vec![px(c)],
        radius: 2.0 * w + 1.5,
        fill: Some(style::CENTER),
        outline: None,
    });
    Ok(b.canvas)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Detection3dScene {
        let vertices: Vec<DVec3> = (0..8)
            .map(|i| DVec3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let faces = vec![
            vec![0, 2, 3, 1],
            vec![4, 5, 7, 6],
            vec![0, 1, 5, 4],
            vec![2, 6, 7, 3],
            vec![0, 4, 6, 2],
            vec![1, 3, 7, 5],
        ];
        Detection3dScene {
            vertices,
            faces,
            center: DVec3::splat(0.5),
            rotation_axes: vec![(DVec3::Z, Some(4)), (DVec3::new(1.0, 1.0, 1.0), Some(3))],
            mirror_normals: vec![DVec3::X],
            group: "Oh".into(),
            inversion: true,
            caption: String::new(),
        }
    }

    #[test]
    fn view_keeps_the_principal_axis_up_and_no_axis_end_on() {
        let axes = [
            DVec3::Z,
            DVec3::X,
            DVec3::Y,
            DVec3::new(1.0, 1.0, 1.0).normalize(),
        ];
        let v = choose_view(&axes, &[DVec3::X]);
        assert!(v.project(DVec3::Z).x.abs() < 1e-12 && v.project(DVec3::Z).y > 0.9);
        for u in axes {
            assert!(u.cross(v.toward).length() > 0.2, "{u} seen end-on");
        }
        // An orthonormal frame.
        assert!((v.right.cross(v.up) - v.toward).length() < 1e-12);
    }

    #[test]
    fn faces_axes_and_planes_are_drawn() {
        let canvas = detection3d_canvas(&cube(), &RenderOptions::new(200, 200)).unwrap();
        let fills = canvas
            .items
            .iter()
            .filter(|i| matches!(i, Item::Fill { .. }))
            .count();
        assert_eq!(fills, 6);
        let labels: Vec<&str> = canvas
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Text { text, .. } => Some(text.as_str()),
                _ => None,
            })
            .collect();
        assert!(
            labels.contains(&"C4") && labels.contains(&"C3"),
            "{labels:?}"
        );
        // Same scene, same picture.
        assert_eq!(
            canvas,
            detection3d_canvas(&cube(), &RenderOptions::new(200, 200)).unwrap()
        );
    }

    #[test]
    fn bad_scenes_are_errors() {
        let o = RenderOptions::new(50, 50);
        let mut s = cube();
        s.faces[2][1] = 8;
        assert_eq!(
            detection3d_canvas(&s, &o).unwrap_err(),
            RenderError::VertexOutOfRange {
                vertex: 8,
                vertex_count: 8
            }
        );
        let mut s = cube();
        s.mirror_normals[0] = DVec3::ZERO;
        assert_eq!(
            detection3d_canvas(&s, &o).unwrap_err(),
            RenderError::BadAxis { index: 2 }
        );
        let mut s = cube();
        s.vertices[3].y = f64::NAN;
        assert!(matches!(
            detection3d_canvas(&s, &o),
            Err(RenderError::NonFinite { index: 3, .. })
        ));
        // No vertices, no axes: an empty picture with its legend, no panic.
        assert!(detection3d_canvas(&Detection3dScene::default(), &o).is_ok());
    }
}
