//! `sym rectify`: write the exactly symmetric point set nearest one consistent grouping of an
//! approximately symmetric set (Mills et al. 2001, orbit averaging under the grouping's group).

use crate::commands::approx_options;
use crate::{CliError, Diag, io};
use clap::Args;
use serde::Serialize;
use std::io::Write;
use symcore::Report;

/// Arguments of `sym rectify`.
#[derive(Debug, Args)]
pub struct RectifyArgs {
    /// Input point file (or polygon file: its vertices; `-` = stdin, needs --from).
    pub input: String,
    /// Output point file (`-` = stdout, needs --to); format by extension.
    #[arg(short, long)]
    pub output: String,
    /// Input format; default: from the extension.
    #[arg(long)]
    pub from: Option<String>,
    /// Output format; default: from the extension.
    #[arg(long)]
    pub to: Option<String>,
    /// Which grouping (index as listed by `sym detect --approx`); default: the largest group
    /// among the groupings that keep the most points.
    #[arg(long)]
    pub grouping: Option<usize>,
    /// Fixed stage-2 symmetry tolerance (absolute length); default: automatic.
    #[arg(long)]
    pub eps: Option<f64>,
    /// How the tolerance is chosen without --eps: `auto` or `paper` (as `sym detect`).
    #[arg(long, value_name = "auto|paper")]
    pub tolerance_rule: Option<String>,
    /// Read point labels from this field (a GeoJSON property, a JSON member, an extended
    /// XYZ column); the rectified points keep their labels where the output format can.
    #[arg(long, value_name = "NAME")]
    pub label_field: Option<String>,
    /// Analyse at most this many consistent groupings.
    #[arg(long)]
    pub max_groupings: Option<usize>,
    /// Print a JSON summary on stdout (not with `-o -`).
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct RectifyReport {
    grouping: usize,
    points: usize,
    symmetries: usize,
    group: String,
    eps: f64,
    /// Largest distance a grouping point moved.
    max_move: f64,
    output: String,
}

/// Runs `sym rectify`.
pub fn run(args: RectifyArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    let out_format = io::pick_format(&args.output, args.to.as_deref())?;
    if args.json && args.output == "-" {
        return Err(CliError::Usage(
            "--json prints on stdout: write the points to a file with -o".into(),
        ));
    }
    let opts = approx_options(args.eps, args.max_groupings, args.tolerance_rule.as_deref())?;
    opts.validate()?;
    let read = io::read_options(args.label_field.as_deref());
    let loaded = io::load_points(&args.input, args.from.as_deref(), &read)?;
    let r = symcore::rectify(&loaded.cloud, &opts, args.grouping)
        .map_err(|e| CliError::about(&loaded.path, e))?;
    let k = r.grouping.ok_or_else(|| {
        CliError::NoSolution(format!(
            "{}: no consistent grouping to rectify",
            loaded.path
        ))
    })?;
    let g = &r.result.groupings[k];
    let cloud = r.points.as_ref().ok_or_else(|| {
        CliError::NoSolution(format!(
            "{}: grouping {k}'s permutations do not form a group at eps {}; try --eps",
            loaded.path, g.eps
        ))
    })?;
    let max_move = r.max_move;
    let text = symcore::write_points(cloud, out_format)
        .map_err(|e| CliError::Usage(format!("{}: {e}", args.output)))?;
    io::write_text(&args.output, &text, out)?;
    diag.info(format!(
        "grouping {k}: {} points, {} ({} symmetries), moved at most {max_move:.3e}; wrote {}",
        g.points, g.group.name, g.symmetries, args.output
    ));
    if args.json {
        let report = RectifyReport {
            grouping: k,
            points: g.points,
            symmetries: g.symmetries,
            group: g.group.name.clone(),
            eps: g.eps,
            max_move,
            output: args.output.clone(),
        };
        return io::print_json(&Report::new("rectify", loaded.summary(), report), out);
    }
    Ok(())
}
