//! `sym convert`: read one format, write another.

use crate::{CliError, Diag, io};
use clap::Args;
use std::io::Write;
use symcore::formats;

/// Arguments of `sym convert`.
#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// Input file (`-` = stdin).
    pub input: String,
    /// Output file (`-` = stdout).
    pub output: String,
    /// Input format; default: from the extension.
    #[arg(long)]
    pub from: Option<String>,
    /// Output format; default: from the extension.
    #[arg(long)]
    pub to: Option<String>,
}

/// Runs `sym convert`.
pub fn run(args: ConvertArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    let loaded = io::load_shape(&args.input, args.from.as_deref())?;
    for w in &loaded.warnings {
        diag.warn(w);
    }
    let to = io::pick_format(&args.output, args.to.as_deref())?;
    let text = formats::write_shape(&loaded.shape, to);
    io::write_text(&args.output, &text, out)
}
