//! `sym convert`: read one format, write another (shapes, or point sets).

use crate::{CliError, Diag, io};
use clap::Args;
use std::io::Write;
use symcore::Input;

/// Arguments of `sym convert`.
#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// Input file (`-` = stdin; the format is guessed from the content without --from).
    pub input: String,
    /// Output file (`-` = stdout, needs --to).
    pub output: String,
    /// Input format (obj, txt, xyz, geojson, geojsonseq, gpkg, wkt, svg, json, off);
    /// default: from the extension.
    #[arg(long)]
    pub from: Option<String>,
    /// Output format; default: from the extension.
    #[arg(long)]
    pub to: Option<String>,
    /// Convert a point set (2D/3D) instead of a shape. Inputs that cannot be shapes
    /// because they hold points (JSON `points`, MultiPoint, 3D vertices) are converted as
    /// points anyway.
    #[arg(long)]
    pub points: bool,
    /// GeoPackage input: the feature table to read (default: the first).
    #[arg(long)]
    pub layer: Option<String>,
    /// Read point labels from this field (a GeoJSON property, a JSON member, an extended
    /// XYZ column); they are written where the output format holds labels.
    #[arg(long, value_name = "NAME")]
    pub label_field: Option<String>,
}

/// Runs `sym convert`.
pub fn run(args: ConvertArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    // Feature layers (GeoPackage, GeoJSONSeq, FeatureCollections) first: a `.gpkg` output
    // is no text format.
    if !args.points
        && crate::batch::convert(
            &args.input,
            &args.output,
            args.from.as_deref(),
            args.to.as_deref(),
            args.layer.as_deref(),
            diag,
            out,
        )?
        .is_some()
    {
        return Ok(());
    }
    // An output name we cannot write is a usage problem, not unreadable input.
    let to = io::pick_format(&args.output, args.to.as_deref()).map_err(|e| match e {
        CliError::Input(m) => CliError::Usage(m),
        e => e,
    })?;
    let (text, from) = io::read_source(&args.input, args.from.as_deref())?;
    let path = &args.input;
    let read = io::read_options(args.label_field.as_deref());
    io::check_label_field(&read, from)?;
    let converted = symcore::convert_with(&text, from, to, args.points, &read)
        .map_err(|e| CliError::about(path, e))?;
    match &converted.input {
        Input::Shape { document, warnings } => {
            for w in warnings {
                diag.warn(w);
            }
            diag.info(format!(
                "{path} ({from}): {} rings, {} vertices -> {to}",
                document.shape.rings.len(),
                document.shape.vertex_count()
            ));
        }
        Input::Polyhedron { mesh } => {
            diag.info(format!(
                "{path} ({from}): a polyhedron of {} vertices, {} faces -> {to}",
                mesh.vertex_count(),
                mesh.face_count()
            ));
        }
        Input::Points { cloud, not_a_shape } => {
            if let Some(e) = not_a_shape {
                diag.info(format!("{path}: {e}; converting it as a point set"));
            }
            diag.info(format!(
                "{path} ({from}): {} points -> {to}",
                cloud.points.len()
            ));
        }
    }
    io::write_text(&args.output, &converted.text, out)
}
