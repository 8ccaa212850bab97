//! `sym convert`: read one format, write another (shapes, or point sets).

use crate::{CliError, Diag, io};
use clap::Args;
use std::io::Write;
use symcore::error::FormatErrorKind;
use symcore::formats;

/// Arguments of `sym convert`.
#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// Input file (`-` = stdin; the format is guessed from the content without --from).
    pub input: String,
    /// Output file (`-` = stdout, needs --to).
    pub output: String,
    /// Input format (obj, txt, geojson, wkt, svg, json); default: from the extension.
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
}

/// Runs `sym convert`.
pub fn run(args: ConvertArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    // An output name we cannot write is a usage problem, not unreadable input.
    let to = io::pick_format(&args.output, args.to.as_deref()).map_err(|e| match e {
        CliError::Input(m) => CliError::Usage(m),
        e => e,
    })?;
    let (text, from) = io::read_input(&args.input, args.from.as_deref())?;
    let path = &args.input;
    if !args.points {
        match formats::read_document(&text, from) {
            Ok(doc) => {
                let (doc, warnings) = io::validate_document(path, doc)?;
                for w in &warnings {
                    diag.warn(w);
                }
                diag.info(format!(
                    "{path} ({from}): {} rings, {} vertices -> {to}",
                    doc.shape.rings.len(),
                    doc.shape.vertex_count()
                ));
                let text = formats::write_document(&doc, to);
                return io::write_text(&args.output, &text, out);
            }
            // Point data (or 3D vertices) is not a shape: convert it as a point set, and
            // report the shape error if that fails too.
            Err(e) if e.kind == FormatErrorKind::Unsupported => {
                if formats::read_points(&text, from).is_err() {
                    return Err(CliError::Input(format!("{path}: {e}")));
                }
                diag.info(format!("{path}: {e}; converting it as a point set"));
            }
            Err(e) => return Err(CliError::Input(format!("{path}: {e}"))),
        }
    }
    let cloud =
        formats::read_points(&text, from).map_err(|e| CliError::Input(format!("{path}: {e}")))?;
    io::check_points(path, &cloud)?;
    diag.info(format!(
        "{path} ({from}): {} points -> {to}",
        cloud.points.len()
    ));
    let text = formats::write_points(&cloud, to)
        .map_err(|e| CliError::Usage(format!("{}: {e}", args.output)))?;
    io::write_text(&args.output, &text, out)
}
