//! `sym info`: what a shape file holds.

use crate::{CliError, Diag, io};
use clap::Args;
use std::io::Write;
use symcore::{InputSummary, Report, ShapeInfo};

/// Arguments of `sym info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// Input file (`-` = stdin; the format is guessed from the content without --from).
    pub input: String,
    /// Input format (obj, txt, xyz, geojson, wkt, svg, json); default: from the extension.
    #[arg(long)]
    pub from: Option<String>,
    /// Print one JSON object instead of text (a feature layer: one JSON line per feature).
    #[arg(long)]
    pub json: bool,
    /// Feature layers: one result per feature unless --as-one.
    #[command(flatten)]
    pub layer: crate::batch::LayerArgs,
}

/// Runs `sym info`.
pub fn run(args: InfoArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    let (text, format) = match crate::batch::open(&args.input, args.from.as_deref(), &args.layer)? {
        crate::batch::Opened::Text(text, format) => (text, format),
        crate::batch::Opened::Layer(source) => {
            return crate::batch::per_feature(
                *source,
                "info",
                args.json,
                out,
                &|input, summary| {
                    let shape = input
                        .shape()
                        .ok_or_else(|| CliError::Input("no shape".into()))?;
                    let info = ShapeInfo::of(shape, input.warnings());
                    let text = format!(
                        "{} rings, {} vertices, area {}, {} crossing edge pairs\n",
                        summary.rings,
                        summary.vertices,
                        info.area,
                        info.self_intersections.len()
                    );
                    let v = serde_json::to_value(Report::new("info", summary.clone(), info))
                        .map_err(|e| CliError::Io(format!("json: {e}")))?;
                    Ok((v, text))
                },
            );
        }
    };
    let loaded = io::shape_from_text(&args.input, &text, format)?;
    let info = ShapeInfo::of(&loaded.shape, &loaded.warnings);
    let input = InputSummary::of_shape(&loaded.path, loaded.format.name(), &loaded.shape);
    // Diagnostics go to stderr in both modes; the JSON report carries them as well.
    for w in &info.warnings {
        diag.warn(w);
    }
    if !info.self_intersections.is_empty() {
        // Crossing edges are allowed (the engines handle them) but usually unintended.
        diag.warn(format!(
            "{} pairs of edges cross (see `self_intersections`)",
            info.self_intersections.len()
        ));
    }
    if args.json {
        return io::print_json(&Report::new("info", input, info), out);
    }
    let w = |r: std::io::Result<()>| r.map_err(|e| CliError::Io(format!("stdout: {e}")));
    w(writeln!(
        out,
        "{}: {} rings, {} vertices, {} edges",
        input.path, input.rings, input.vertices, input.edges
    ))?;
    if let Some(b) = info.bbox {
        w(writeln!(
            out,
            "bbox: [{}, {}] .. [{}, {}]",
            b.min.x, b.min.y, b.max.x, b.max.y
        ))?;
    }
    w(writeln!(out, "area: {}", info.area))?;
    if let Some(c) = info.centroid {
        w(writeln!(out, "centroid: ({}, {})", c.x, c.y))?;
    }
    if let Some(c) = info.enclosing_circle {
        w(writeln!(
            out,
            "enclosing circle: centre ({}, {}), radius {}",
            c.center.x, c.center.y, c.radius
        ))?;
    }
    for (r, d) in info.ring_details.iter().enumerate() {
        let kind = if !d.closed {
            "polyline"
        } else if d.hole {
            "hole"
        } else {
            "outer"
        };
        w(writeln!(
            out,
            "ring {r}: {} vertices, {kind}, signed area {}",
            d.vertices, d.signed_area
        ))?;
    }
    w(writeln!(
        out,
        "self-intersections: {}",
        info.self_intersections.len()
    ))?;
    for [a, b] in &info.self_intersections {
        w(writeln!(out, "  edges {a} and {b} cross"))?;
    }
    Ok(())
}
