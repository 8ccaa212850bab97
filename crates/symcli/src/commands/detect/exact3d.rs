//! `sym detect --exact` on 3D input without `--axis`: a polyhedron (an OBJ with 3D faces)
//! by Algorithm 3b, or a 3D point set by the axis proposal and Algorithm 2b per axis.

use super::detect::DetectArgs;
use crate::{CliError, Diag, io};
use glam::DVec3;
use serde::Serialize;
use std::io::Write;
use symcore::exact::{self, Exact3dResult, ExactOptions};
use symcore::formats::Format;
use symcore::polyhedron::{self, PolyhedronReadError};
use symcore::report::{InputSummary, Report};

/// The 3D results, flattened into the report envelope.
#[derive(Serialize)]
struct Exact3dReport {
    /// Always `"exact"`.
    mode: &'static str,
    #[serde(flatten)]
    result: Exact3dResult,
}

/// A polyhedron from an OBJ file with 3D faces.
pub fn polyhedron(
    args: &DetectArgs,
    text: &str,
    format: Format,
    opts: &ExactOptions,
    diag: Diag,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let path = args.input.as_str();
    let poly = polyhedron::obj::read(text).map_err(|e| match e {
        PolyhedronReadError::Format(_) => CliError::Input(format!("{path}: {e}")),
        _ => CliError::Geometry(format!("{path}: {e}")),
    })?;
    let input = InputSummary {
        path: path.to_string(),
        format: format.name().to_string(),
        rings: poly.face_count(),
        vertices: poly.vertex_count(),
        edges: poly.edge_count(),
    };
    let r = exact::detect_polyhedron(&poly, opts)?;
    emit(args, input, r, diag, out)
}

/// A 3D point set.
pub fn points(
    args: &DetectArgs,
    input: InputSummary,
    points: &[DVec3],
    opts: &ExactOptions,
    diag: Diag,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let r = exact::detect_points_3d(points, opts)?;
    emit(args, input, r, diag, out)
}

fn emit(
    args: &DetectArgs,
    input: InputSummary,
    result: Exact3dResult,
    diag: Diag,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    if args.png.is_some() {
        diag.warn("--png draws 2D results only; no picture written for a 3D group");
    }
    if args.json {
        let report = Exact3dReport {
            mode: "exact",
            result,
        };
        return io::print_json(&Report::new("detect", input, report), out);
    }
    let head = format!(
        "{}: {} vertices, {} edges{}\n",
        input.path,
        input.vertices,
        input.edges,
        if input.rings > 0 {
            format!(", {} faces", input.rings)
        } else {
            String::new()
        }
    );
    write!(out, "{head}{}", result.to_text()).map_err(|e| CliError::Io(format!("stdout: {e}")))
}
