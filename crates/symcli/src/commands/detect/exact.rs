//! `sym detect --exact`: Wolter–Woo–Volz exact detection of polygons (one or several rings),
//! planar point sets (`--points`, or OBJ files without faces), 3D axial symmetry
//! (`--axis px,py,pz,dx,dy,dz`), and the whole point group of a polyhedron or a 3D point set
//! ([`super::exact3d`]).

use super::{DetectArgs, Item, Output, print_report};
use crate::error::render_error;
use crate::{CliError, Diag, io};
use glam::DVec2;
use std::io::Write;
use symcore::render::{self, DetectionScene, RenderOptions};
use symcore::{
    ExactOptions, ExactOutcome, ExactResult, InputSummary, OperationKind, OptionError, ReadAs,
    Report,
};

/// `sym detect --exact` with its options checked.
pub(super) struct Exact {
    opts: ExactOptions,
    points: bool,
}

impl Exact {
    /// The options from the flags.
    pub(super) fn new(args: &DetectArgs) -> Result<Self, CliError> {
        if args.max_groupings.is_some() {
            return Err(CliError::Usage(
                "--max-groupings belongs to --approx, not --exact".into(),
            ));
        }
        if args.tolerance_rule.is_some() {
            return Err(CliError::Usage(
                "--tolerance-rule belongs to --approx; --exact takes --eps".into(),
            ));
        }
        let mut opts = ExactOptions::default();
        if let Some(eps) = args.eps {
            opts.eps = eps;
        }
        if let Some(axis) = &args.axis {
            let six = <[f64; 6]>::try_from(axis.as_slice()).map_err(|_| {
                OptionError::new(
                    "axis",
                    format!("{axis:?}"),
                    "needs six numbers px,py,pz,dx,dy,dz",
                )
            })?;
            opts.axis = Some(six);
        }
        opts.validate()?;
        Ok(Self {
            opts,
            points: args.points,
        })
    }

    /// How the inputs are read: a polygon file unless --points or --axis; a file with no
    /// rings or faces (an OBJ of bare vertices, a JSON `points` set) is read as a point set.
    pub(super) fn read_as(&self) -> ReadAs {
        if self.points {
            ReadAs::Points
        } else {
            self.opts.read_as()
        }
    }

    /// Analyses one input.
    pub(super) fn detect(
        &self,
        item: &Item<'_>,
        args: &DetectArgs,
        diag: Diag,
        output: Output,
        out: &mut dyn Write,
    ) -> Result<(), CliError> {
        let report = symcore::detect_exact(&item.input, &self.opts)
            .map_err(|e| CliError::about(item.path, e))?;
        let input = item.summary();
        if let Some(png) = &args.png {
            let bytes = match &report.result {
                ExactOutcome::Axial(r) => {
                    let scene = detection_scene(&item.input, r);
                    render::detection_png(&scene, &RenderOptions::new(800, 800))
                        .map_err(render_error)?
                }
                ExactOutcome::PointGroup(r) => super::exact3d::picture(&item.input, r)?,
            };
            io::write_bytes(png, &bytes, out)?;
            diag.info(format!("wrote {png} ({} bytes)", bytes.len()));
        }
        if output != Output::Text {
            return print_report(&Report::new("detect", input, report), output, out);
        }
        for w in &report.warnings {
            diag.warn(w);
        }
        match &report.result {
            ExactOutcome::Axial(r) => write_text(&item.name(), &input, r, out),
            ExactOutcome::PointGroup(r) => super::exact3d::write_text(&input, r, out),
        }
        .map_err(|e| CliError::Io(format!("stdout: {e}")))
    }
}

fn fmt_vec(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:.6}")).collect();
    format!("({})", parts.join(", "))
}

fn write_text(
    name: &str,
    input: &InputSummary,
    r: &ExactResult,
    out: &mut dyn Write,
) -> std::io::Result<()> {
    let what = if input.rings > 0 {
        format!("{} rings, {} vertices", input.rings, input.vertices)
    } else {
        format!("{} points", input.vertices)
    };
    writeln!(out, "{name}: {what}")?;
    writeln!(
        out,
        "group: {} (order {}): {} rotation{}, {} mirror{}",
        r.group.name,
        r.group.order,
        r.rotation_order,
        if r.rotation_order == 1 { "" } else { "s" },
        r.mirror_count,
        if r.mirror_count == 1 { "" } else { "s" }
    )?;
    match &r.axis_direction {
        Some(d) => writeln!(out, "axis: {} + t·{}", fmt_vec(&r.center), fmt_vec(d))?,
        None => writeln!(out, "centre: {}", fmt_vec(&r.center))?,
    }
    let t = &r.tolerance;
    writeln!(
        out,
        "tolerance: eps {} × radius {:.6} = {:.3e} (angles ≥ {}°); residual bound {:.3e}",
        t.eps, t.radius, t.abs, t.angle_deg, r.residual_bound
    )?;
    let ops = r.operations();
    for op in &ops {
        match op.kind {
            OperationKind::Rotation => writeln!(
                out,
                "  rotation   {:>10.4}°            residual {:.3e}",
                op.angle_deg, op.max_residual
            )?,
            OperationKind::Reflection => writeln!(
                out,
                "  reflection axis at {:>8.4}° dir {} residual {:.3e}",
                op.angle_deg,
                fmt_vec(
                    op.normal
                        .as_deref()
                        .map_or(&op.direction, |_| &op.direction)
                ),
                op.max_residual
            )?,
        }
    }
    if ops.len() < r.operations_total {
        writeln!(
            out,
            "  ({} of {} operations listed)",
            ops.len(),
            r.operations_total
        )?;
    }
    Ok(())
}

/// At most this many mirror axes are drawn (a regular million-gon has a million).
const MAX_DRAWN_AXES: usize = 360;

/// The picture of a result: the input, the centre, every mirror axis (up to
/// [`MAX_DRAWN_AXES`]) and the rotation order. Mirrors are drawn in the plane (for 3D axial
/// results: the plane perpendicular to the axis, the axis at the origin).
fn detection_scene(input: &symcore::Input, r: &ExactResult) -> DetectionScene {
    let planar = r.axis_direction.is_none();
    let center = if planar {
        DVec2::new(r.center[0], r.center[1])
    } else {
        DVec2::ZERO
    };
    // One mirror (no permutation needed); the others are at 180°/k spacing.
    let first = r.mirror_angle_deg(0);
    let mut axes = Vec::new();
    if let Some(a0) = first {
        let k = r.mirror_count.max(1);
        for m in 0..k.min(MAX_DRAWN_AXES) {
            let a = (a0 + 180.0 * m as f64 / k as f64).to_radians();
            axes.push((center, DVec2::from_angle(a)));
        }
    }
    let (shape, points) = match input {
        symcore::Input::Shape { document, .. } => (Some(document.shape.clone()), Vec::new()),
        symcore::Input::Points { cloud, .. } => (
            None,
            cloud.points.iter().map(|&p| r.plane_point(p)).collect(),
        ),
        // A polyhedron's group is a point group (drawn by `exact3d`), never an axial result.
        symcore::Input::Polyhedron { mesh } => (
            None,
            mesh.vertices().iter().map(|&p| r.plane_point(p)).collect(),
        ),
    };
    let t = &r.tolerance;
    DetectionScene {
        shape,
        points,
        center: Some(center),
        reflection_axes: axes,
        rotation_order: r.rotation_order,
        caption: format!(
            "exact {}: eps {} (abs {:.3e}), residual <= {:.3e}",
            r.group.name, t.eps, t.abs, r.residual_bound
        ),
        ..DetectionScene::default()
    }
}
