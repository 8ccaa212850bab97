//! `sym`: the command-line front end of symcore.
//!
//! The logic lives in this library (`Cli` + [`run`]) so integration tests can call it
//! directly; `main.rs` only maps the result to an exit code.
//!
//! # Exit codes
//! | code | meaning |
//! |---|---|
//! | 0 | success |
//! | 2 | usage error (bad flags or option values; clap's own code) |
//! | 3 | unreadable input (malformed file, unknown format) |
//! | 4 | invalid geometry (non-finite coordinates, too few vertices, ...) |
//! | 5 | I/O error (cannot open or write a file) |
//! | 6 | the problem has no solution (e.g. an infeasible MIQP) |

pub mod commands;
pub mod error;
pub mod io;
pub mod picture;

pub use error::CliError;

use clap::{Parser, Subcommand};
use std::ffi::OsString;
use std::io::Write;

/// Find and enforce symmetry in 2D shapes and 2D/3D point sets.
#[derive(Debug, Parser)]
#[command(name = "sym", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    /// Print only errors on stderr.
    #[arg(short, long, global = true)]
    pub quiet: bool,
    /// More diagnostics on stderr (repeat for more).
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    pub verbose: u8,
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Describe a shape: rings, vertices, edges, bbox, area, enclosing circle, crossings.
    #[command(
        after_help = "Examples:\n  sym info assets/star5.wkt\n  sym info shape.geojson --json"
    )]
    Info(commands::info::InfoArgs),
    /// Convert between formats (chosen by extension or --from/--to; `-` = stdin/stdout).
    #[command(
        after_help = "Examples:\n  sym convert in.obj out.geojson\n  cat in.wkt | sym convert - out.svg --from wkt"
    )]
    Convert(commands::convert::ConvertArgs),
    /// Detect symmetry: exact (default) or approximate (--approx).
    #[command(
        after_help = "Examples:\n  sym detect assets/star5.wkt --json\n  sym detect points.txt --approx\n  sym detect pts.xyz --exact --axis 0,0,0,0,0,1"
    )]
    Detect(commands::detect::DetectArgs),
    /// Draw shapes to PNG or SVG (by the output's extension); several inputs side by side.
    #[command(
        after_help = "Examples:\n  sym render assets/star5.wkt -o star.png --size 1024\n  sym render shape.obj -o shape.svg --size 800x600 --vertices --labels\n  sym render before.obj after.obj -o compare.png --size 1200x500"
    )]
    Render(commands::render::RenderArgs),
    /// Write the exactly symmetric point set nearest an approximately symmetric one.
    #[command(
        after_help = "Examples:\n  sym rectify points.xyz -o exact.xyz\n  sym rectify pts.json -o out.obj --grouping 1 --eps 0.05"
    )]
    Rectify(commands::rectify::RectifyArgs),
    /// Solve a mixed-integer convex QP given as JSON (format: docs/miqp.md).
    #[command(
        after_help = "Examples:\n  sym miqp assets/miqp/portfolio.json\n  sym miqp problem.json --json --time-limit 5 --node-limit 100000"
    )]
    Miqp(commands::miqp::MiqpArgs),
    /// Make a polygon exactly mirror symmetric, changing it as little as possible.
    #[command(
        after_help = "Examples:\n  sym symmetrize shape.obj -o sym.obj --png before_after.png\n  sym symmetrize shape.obj --report - --axis 0\n  sym symmetrize shape.obj --paper --report r.json"
    )]
    Symmetrize(commands::symmetrize::SymmetrizeArgs),
}

/// Where diagnostics go, honouring `-q`/`-v`.
#[derive(Clone, Copy, Debug)]
pub struct Diag {
    /// `-q`.
    pub quiet: bool,
    /// `-v` count.
    pub verbose: u8,
}

impl Diag {
    /// A warning line on stderr unless quiet.
    pub fn warn(&self, msg: impl std::fmt::Display) {
        if !self.quiet {
            eprintln!("warning: {msg}");
        }
    }

    /// An informational line on stderr with `-v`.
    pub fn info(&self, msg: impl std::fmt::Display) {
        if self.verbose > 0 && !self.quiet {
            eprintln!("{msg}");
        }
    }
}

/// Runs a parsed command line, writing data to `out`.
pub fn run(cli: Cli, out: &mut dyn Write) -> Result<(), CliError> {
    let diag = Diag {
        quiet: cli.quiet,
        verbose: cli.verbose,
    };
    match cli.command {
        Command::Info(a) => commands::info::run(a, diag, out),
        Command::Convert(a) => commands::convert::run(a, diag, out),
        Command::Detect(a) => commands::detect::run(a, diag, out),
        Command::Render(a) => commands::render::run(a, diag, out),
        Command::Rectify(a) => commands::rectify::run(a, diag, out),
        Command::Miqp(a) => commands::miqp::run(a, diag, out),
        Command::Symmetrize(a) => commands::symmetrize::run(a, diag, out),
    }
}

/// Parses `args`, runs, prints errors on stderr and returns the process exit code.
pub fn main_with_args<I, T>(args: I) -> std::process::ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return std::process::ExitCode::from(e.exit_code().clamp(0, 255) as u8);
        }
    };
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    match run(cli, &mut lock) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            let _ = lock.flush();
            eprintln!("error: {e}");
            std::process::ExitCode::from(e.exit_code())
        }
    }
}
