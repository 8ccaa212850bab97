//! `sym detect`: exact (Wolter et al.) or approximate (Mills et al.) symmetry detection.
//! The flags are shared; each mode lives in its own module.

mod approx;
mod exact;
mod exact3d;

use crate::{CliError, Diag};
use clap::Args;
use std::io::Write;

/// Arguments of `sym detect`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("mode").args(["exact", "approx"])))]
pub struct DetectArgs {
    /// Input file: a polygon file, or a 2D/3D point file (`-` = stdin, needs --from).
    pub input: String,
    /// Input format; default: from the extension.
    #[arg(long)]
    pub from: Option<String>,
    /// Exact detection (default): KMP cyclic matching, optimal, with a round-off tolerance.
    #[arg(long)]
    pub exact: bool,
    /// Approximate detection: the tolerance is found, not given.
    #[arg(long)]
    pub approx: bool,
    /// Tolerance. Exact: relative to the enclosing-circle radius. Approx: absolute length,
    /// fixes the stage-2 symmetry tolerance instead of choosing it automatically.
    #[arg(long)]
    pub eps: Option<f64>,
    /// 3D axial symmetry about an axis `px,py,pz,dx,dy,dz` (exact mode, 3D point files);
    /// six numbers, comma- or space-separated.
    #[arg(long, value_delimiter = ',', num_args = 1..=6, allow_negative_numbers = true)]
    pub axis: Option<Vec<f64>>,
    /// Approximate mode: analyse at most this many consistent groupings.
    #[arg(long)]
    pub max_groupings: Option<usize>,
    /// Treat the input as a point set even if it is a polygon file.
    #[arg(long)]
    pub points: bool,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Also draw the result to this PNG file.
    #[arg(long)]
    pub png: Option<String>,
}

/// Runs `sym detect`.
pub fn run(args: DetectArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    if args.approx {
        approx::run(args, diag, out)
    } else {
        exact::run(args, diag, out)
    }
}
