//! `sym detect --exact` on a polyhedron (an OBJ or OFF whose faces are in space) or a 3D
//! point set without `--axis`: the whole point group (Algorithm 3b; the axis proposal and
//! Algorithm 2b per axis for points), printed as text. The JSON report and the picture are
//! [`super::exact`]'s, like every exact result.

use crate::CliError;
use crate::error::render_error;
use glam::DVec3;
use std::io::Write;
use symcore::render::{self, Detection3dScene, RenderOptions};
use symcore::{Exact3dResult, Input, InputSummary};

/// The text report: what was read, then the group with its axes, planes and
/// rotoreflections.
pub(super) fn write_text(
    input: &InputSummary,
    r: &Exact3dResult,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let what = match input.faces {
        Some(f) => format!(
            "{} vertices, {} edges, {f} faces",
            input.vertices, input.edges
        ),
        None => format!("{} points", input.vertices),
    };
    writeln!(out, "{}: {what}", input.path)?;
    write!(out, "{}", r.to_text())
}

/// The PNG of a point group: the polyhedron (or the points) in an orthographic view with the
/// listed rotation axes and mirror planes.
pub(super) fn picture(input: &Input, r: &Exact3dResult) -> Result<Vec<u8>, CliError> {
    let (vertices, faces) = match input {
        Input::Polyhedron { mesh } => (
            mesh.vertices().to_vec(),
            mesh.faces()
                .map(|f| f.iter().map(|&v| v as usize).collect())
                .collect(),
        ),
        Input::Points { cloud, .. } => (cloud.points.clone(), Vec::new()),
        // A shape's group is axial (drawn by `exact`), never a point group.
        Input::Shape { document, .. } => (
            document.shape.vertices().map(|p| p.extend(0.0)).collect(),
            Vec::new(),
        ),
    };
    let v = DVec3::from_array;
    let mut caption = format!(
        "exact: eps {} (abs {:.3e}), residual <= {:.3e}",
        r.tolerance.eps, r.tolerance.abs, r.residual_bound
    );
    if r.axes.len() < r.axes_total || r.mirror_planes.len() < r.mirror_planes_total {
        caption.push_str(&format!(
            "; drawn {} of {} axes, {} of {} planes",
            r.axes.len(),
            r.axes_total,
            r.mirror_planes.len(),
            r.mirror_planes_total
        ));
    }
    let order = r.group.order.map_or("∞".to_string(), |o| o.to_string());
    let scene = Detection3dScene {
        vertices,
        faces,
        center: v(r.center),
        rotation_axes: r.axes.iter().map(|a| (v(a.direction), a.fold)).collect(),
        mirror_normals: r.mirror_planes.iter().map(|p| v(p.normal)).collect(),
        group: format!("{} (order {order})", r.group.name),
        inversion: r.inversion,
        caption,
    };
    render::detection3d_png(&scene, &RenderOptions::new(800, 800)).map_err(render_error)
}
