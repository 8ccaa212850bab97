//! `sym detect --exact`: Wolter–Woo–Volz exact detection of polygons (one or several rings),
//! planar point sets (`--points`, or OBJ files without faces) and 3D axial symmetry
//! (`--axis px,py,pz,dx,dy,dz`).

use super::detect::DetectArgs;
use crate::{CliError, Diag, io};
use glam::DVec2;
use serde::Serialize;
use std::io::Write;
use symcore::error::FormatErrorKind;
use symcore::exact::{self, ExactOptions, ExactResult, OperationKind};
use symcore::formats::{self, Format};
use symcore::render::{self, DetectionScene, RenderOptions};
use symcore::report::{InputSummary, Report};
use symcore::shape::{Dim, PointCloud, Shape};

/// The `detect --exact` results, flattened into the report envelope.
#[derive(Serialize)]
struct ExactReport {
    /// Always `"exact"`.
    mode: &'static str,
    #[serde(flatten)]
    result: ExactResult,
    /// Validation warnings (merged repeats etc.).
    warnings: Vec<String>,
}

fn points_summary(path: &str, format: Format, cloud: &PointCloud) -> InputSummary {
    InputSummary {
        path: path.to_string(),
        format: format.name().to_string(),
        rings: 0,
        vertices: cloud.points.len(),
        edges: 0,
    }
}

/// What the picture shows: the analysed shape, or the points (3D points projected along the
/// axis into its frame).
enum Drawn {
    Shape(Shape),
    Points(Vec<DVec2>),
}

/// Runs `sym detect --exact`.
pub fn run(args: DetectArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    if args.max_groupings.is_some() {
        return Err(CliError::Usage(
            "--max-groupings belongs to --approx, not --exact".into(),
        ));
    }
    let mut opts = ExactOptions::default();
    if let Some(eps) = args.eps {
        opts.eps = eps;
    }
    opts.validate()?;
    let format = io::pick_format(&args.input, args.from.as_deref())?;
    let text = io::read_text(&args.input)?;
    let path = args.input.as_str();
    let read_cloud =
        || formats::read_points(&text, format).map_err(|e| CliError::Input(format!("{path}: {e}")));
    let (input, result, warnings, drawn) = if let Some(axis) = &args.axis {
        let (axis_point, axis_dir) = exact::axis_from_slice(axis)?;
        let cloud = read_cloud()?;
        let r = exact::detect_axial_3d(&cloud.points, axis_point, axis_dir, &opts)?;
        let projected = match exact::axial3d::frame(axis_dir) {
            Some((e1, e2, _)) => cloud
                .points
                .iter()
                .map(|&p| DVec2::new((p - axis_point).dot(e1), (p - axis_point).dot(e2)))
                .collect(),
            None => Vec::new(),
        };
        (
            points_summary(path, format, &cloud),
            r,
            Vec::new(),
            Drawn::Points(projected),
        )
    } else {
        // A polygon file unless --points; a file with no rings or faces (an OBJ of bare
        // vertices, a JSON `points` set) is read as a point set.
        let shape = if args.points {
            None
        } else {
            match formats::read_shape(&text, format) {
                Ok(s) => Some(s),
                // 3D faces: a polyhedron.
                Err(e) if e.kind == FormatErrorKind::Unsupported && format == Format::Obj => {
                    return super::detect_exact3d::polyhedron(
                        &args, &text, format, &opts, diag, out,
                    );
                }
                Err(e)
                    if matches!(
                        e.kind,
                        FormatErrorKind::Empty | FormatErrorKind::Unsupported
                    ) && formats::read_points(&text, format).is_ok() =>
                {
                    None
                }
                Err(e) => return Err(CliError::Input(format!("{path}: {e}"))),
            }
        };
        match shape {
            Some(raw) => {
                let (shape, warnings) = symcore::validate::validate(&raw)
                    .map_err(|e| CliError::Geometry(format!("{path}: {e}")))?;
                let r = exact::detect_shape(&shape, &opts)?;
                let warnings: Vec<String> = warnings.iter().map(|w| w.to_string()).collect();
                (
                    InputSummary::of_shape(path, format.name(), &shape),
                    r,
                    warnings,
                    Drawn::Shape(shape),
                )
            }
            None => {
                let cloud = read_cloud()?;
                if cloud.dim == Dim::Three && cloud.points.iter().any(|p| p.z != 0.0) {
                    let input = points_summary(path, format, &cloud);
                    return super::detect_exact3d::points(
                        &args,
                        input,
                        &cloud.points,
                        &opts,
                        diag,
                        out,
                    );
                }
                let pts = cloud.points_2d();
                let r = exact::detect_points_2d(&pts, &opts)?;
                (
                    points_summary(path, format, &cloud),
                    r,
                    Vec::new(),
                    Drawn::Points(pts),
                )
            }
        }
    };
    if let Some(png) = &args.png {
        let scene = detection_scene(drawn, &result);
        let bytes = render::detection_png(&scene, &RenderOptions::new(800, 800))
            .map_err(super::render::render_error)?;
        super::render::write_bytes(png, &bytes, out)?;
        diag.info(format!("wrote {png} ({} bytes)", bytes.len()));
    }
    if args.json {
        let report = ExactReport {
            mode: "exact",
            result,
            warnings,
        };
        return io::print_json(&Report::new("detect", input, report), out);
    }
    for w in &warnings {
        diag.warn(w);
    }
    write_text(&input, &result, out).map_err(|e| CliError::Io(format!("stdout: {e}")))
}

fn fmt_vec(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:.6}")).collect();
    format!("({})", parts.join(", "))
}

fn write_text(input: &InputSummary, r: &ExactResult, out: &mut dyn Write) -> std::io::Result<()> {
    let what = if input.rings > 0 {
        format!("{} rings, {} vertices", input.rings, input.vertices)
    } else {
        format!("{} points", input.vertices)
    };
    writeln!(out, "{}: {what}", input.path)?;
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
fn detection_scene(drawn: Drawn, r: &ExactResult) -> DetectionScene {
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
    let (shape, points) = match drawn {
        Drawn::Shape(s) => (Some(s), Vec::new()),
        Drawn::Points(p) => (None, p),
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
