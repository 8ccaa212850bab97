//! `sym miqp`: solve a mixed-integer convex QP given as JSON (format: `docs/miqp.md`,
//! [`symcore::miqp::json`]).
//!
//! Exit codes: 0 when solved or stopped by a limit (the status says which), 3 for a
//! malformed or inconsistent problem, 2 for bad option values, 6 when the problem is proven
//! infeasible (the result is still printed).

use crate::{CliError, Diag, io};
use clap::{Args, ValueEnum};
use std::io::Write;
use symcore::miqp::{BranchRule, MiqpError, MiqpStatus, NodeSelection, Settings, json};

/// Branching rule names on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum BranchArg {
    /// The relaxation's hint (the most valuable binary the rounding could not take).
    Oracle,
    /// Most negative cost first.
    MostPromising,
    /// The binary whose indicators the relaxed x violates most.
    MostFractional,
    /// Pseudocosts (average bound gain per branching).
    Pseudocost,
    /// Lowest index first (baseline).
    FirstFree,
}

/// Node selection names on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SelectArg {
    /// Best bound with depth-first dives.
    Dive,
    /// Pure best bound.
    BestBound,
    /// Pure depth first.
    DepthFirst,
}

/// Arguments of `sym miqp`.
#[derive(Debug, Args)]
pub struct MiqpArgs {
    /// Problem file in JSON (`-` = stdin).
    pub input: String,
    /// Print the result as one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Time limit in seconds (the incumbent is returned with the proven bound).
    #[arg(long, value_name = "S")]
    pub time_limit: Option<f64>,
    /// Deterministic limit on the number of nodes.
    #[arg(long, value_name = "N")]
    pub node_limit: Option<u64>,
    /// Branching rule.
    #[arg(long, value_enum, default_value_t = BranchArg::Oracle)]
    pub branching: BranchArg,
    /// Node selection.
    #[arg(long, value_enum, default_value_t = SelectArg::Dive)]
    pub select: SelectArg,
    /// Relative gap tolerance.
    #[arg(long)]
    pub gap_rel: Option<f64>,
    /// Absolute gap tolerance.
    #[arg(long)]
    pub gap_abs: Option<f64>,
    /// Skip the greedy start heuristic.
    #[arg(long)]
    pub no_greedy: bool,
    /// Include per-node statistics in the JSON result.
    #[arg(long)]
    pub node_stats: bool,
}

impl MiqpArgs {
    /// The solver settings these flags ask for.
    pub fn settings(&self) -> Settings {
        let mut s = Settings::default();
        s.time_limit_s = self.time_limit;
        s.node_limit = self.node_limit;
        s.branching = match self.branching {
            BranchArg::Oracle => BranchRule::Oracle,
            BranchArg::MostPromising => BranchRule::MostPromising,
            BranchArg::MostFractional => BranchRule::MostFractional,
            BranchArg::Pseudocost => BranchRule::Pseudocost,
            BranchArg::FirstFree => BranchRule::FirstFree,
        };
        s.node_selection = match self.select {
            SelectArg::Dive => NodeSelection::BestBoundDive,
            SelectArg::BestBound => NodeSelection::BestBound,
            SelectArg::DepthFirst => NodeSelection::DepthFirst,
        };
        if let Some(g) = self.gap_rel {
            s.gap_rel = g;
        }
        if let Some(g) = self.gap_abs {
            s.gap_abs = g;
        }
        s.greedy_start = !self.no_greedy;
        s.record_nodes = self.node_stats;
        s
    }
}

fn cli_error(path: &str, e: MiqpError) -> CliError {
    match e {
        MiqpError::Option(o) => CliError::from(o),
        other => CliError::Input(format!("{path}: {other}")),
    }
}

/// Runs `sym miqp`.
pub fn run(args: MiqpArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    let settings = args.settings();
    settings.validate()?;
    let text = io::read_text(&args.input)?;
    let problem = json::parse_problem(&text).map_err(|e| cli_error(&args.input, e))?;
    diag.info(format!(
        "{}: {} continuous, {} binaries, {} linear, {} indicators, {} binary constraints",
        args.input,
        problem.n,
        problem.m,
        problem.linear.len(),
        problem.indicators.len(),
        problem.binary_linear.len()
    ));
    let r = problem
        .solve(&settings)
        .map_err(|e| cli_error(&args.input, e))?;
    if args.json {
        io::print_json(&r, out)?;
    } else {
        let w = |res: std::io::Result<()>| res.map_err(|e| CliError::Io(format!("stdout: {e}")));
        w(writeln!(out, "status: {}", r.status.name()))?;
        if r.has_solution() {
            w(writeln!(out, "objective: {}", r.objective))?;
        }
        w(writeln!(out, "bound: {}", r.bound))?;
        w(writeln!(out, "gap: {:e}", r.gap))?;
        w(writeln!(out, "nodes: {}", r.nodes))?;
        w(writeln!(out, "time: {:.3} ms", r.time_ms))?;
        if r.has_solution() {
            let z: String = r.z.iter().map(|&b| if b { '1' } else { '0' }).collect();
            w(writeln!(out, "z: {z}"))?;
            let x: Vec<String> = r.x.iter().map(|v| format!("{v}")).collect();
            w(writeln!(out, "x: [{}]", x.join(", ")))?;
        }
        if r.unresolved_nodes > 0 {
            diag.warn(format!(
                "{} nodes had numerical trouble; optimality is not proven",
                r.unresolved_nodes
            ));
        }
    }
    if r.status == MiqpStatus::Infeasible {
        return Err(CliError::NoSolution(format!(
            "{}: the problem is infeasible",
            args.input
        )));
    }
    Ok(())
}
