//! `sym symmetrize`: make a polygon exactly mirror symmetric while moving it as little as
//! possible (Huang, Stoter, Nan), with the axis found by a sweep or given.

use crate::error::render_error;
use crate::picture::{PictureFormat, parse_size};
use crate::{CliError, Diag, io};
use clap::{Args, ValueEnum};
use std::io::{IsTerminal, Write};
use symcore::miqp::MiqpStatus;
use symcore::render::{self, Layout, RenderOptions, SymmetrizationScene};
use symcore::{
    AxisMode, RelaxationKind, Residual, SymmetrizeOptions, SymmetrizeReport,
    symmetrize_with_progress,
};
use symcore::{InputSummary, Report};

/// `--residual`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ResidualArg {
    /// `E_d − λ·|selected|` (default).
    Unbiased,
    /// The paper's Eq. 8 value (biased towards angles with few candidates).
    Paper,
}

/// `--relaxation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum RelaxationArg {
    /// The closed-form pair relaxation (default, fast).
    ClosedForm,
    /// The general dense-QP relaxation (slow; for checking).
    DenseQp,
}

/// `--layout`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum LayoutArg {
    /// Before | after.
    Side,
    /// The output over the ghosted input.
    Overlay,
}

/// Arguments of `sym symmetrize`.
#[derive(Debug, Args)]
pub struct SymmetrizeArgs {
    /// Input polygon file (`-` = stdin, needs --from).
    pub input: String,
    /// Input format (obj, txt, xyz, geojson, wkt, svg, json); default: from the extension.
    #[arg(long)]
    pub from: Option<String>,
    /// Write the symmetrized shape here (format by extension or --to; `-` = stdout).
    #[arg(short, long)]
    pub output: Option<String>,
    /// Output format of -o.
    #[arg(long)]
    pub to: Option<String>,
    /// Write the JSON report here (`-` = stdout).
    #[arg(long)]
    pub report: Option<String>,
    /// Tolerance weight λ of Eq. 8 (in squared units of the normalised shape, radius 50;
    /// raw units with --paper).
    #[arg(long, default_value_t = symcore::DEFAULT_LAMBDA)]
    pub lambda: f64,
    /// Axis: `sweep` (default), an angle in degrees (0 = the Y axis, counter-clockwise),
    /// `y` (the paper's fixed vertical axis), or two points `x1,y1,x2,y2`.
    #[arg(long, default_value = "sweep", allow_hyphen_values = true)]
    pub axis: String,
    /// Symmetry group of the output: `D1` (one mirror, the default), `Ck` (k-fold
    /// rotation), `Dk` (k mirrors and the rotations), or `auto` (the group that explains the
    /// shape best).
    #[arg(long, default_value = "D1")]
    pub group: String,
    /// Sweep step in degrees.
    #[arg(long, default_value_t = 10.0)]
    pub step: f64,
    /// Keep near-horizontal/vertical edges exactly so (Eq. 11), within DEG degrees (10 if
    /// given without a value).
    #[arg(long, num_args = 0..=1, default_missing_value = "10", require_equals = true)]
    pub hv: Option<f64>,
    /// Ranking of swept angles.
    #[arg(long, value_enum)]
    pub residual: Option<ResidualArg>,
    /// Reproduce the paper exactly: raw coordinates, its ranking, no refinement.
    #[arg(long)]
    pub paper: bool,
    /// Do not refine the swept axis continuously.
    #[arg(long)]
    pub no_refine: bool,
    /// Wall-clock limit in seconds (a status, not an error): of the whole run for one shape
    /// (default 120), of each feature in a batch (default 2).
    #[arg(long)]
    pub time_limit: Option<f64>,
    /// Branch-and-bound node limit per axis (deterministic).
    #[arg(long)]
    pub node_limit: Option<u64>,
    /// Worker threads of the sweep (results do not depend on it).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Prove every swept angle optimal (with --paper: the paper's per-angle table); by
    /// default an angle stops (status `pruned`) once its bound shows it cannot beat the best
    /// one, which gives the same axis and answer, faster.
    #[arg(long)]
    pub all_angles: bool,
    /// Node relaxation of the branch-and-bound.
    #[arg(long, value_enum, default_value = "closed-form")]
    pub relaxation: RelaxationArg,
    /// No vertex moves farther than D (input units; for geographic coordinates, metres):
    /// a constraint of the search.
    #[arg(long, value_name = "D")]
    pub max_move: Option<f64>,
    /// Accept an invalid polygon as output (the paper's formulation; default: the answer is
    /// the best valid output).
    #[arg(long)]
    pub allow_invalid: bool,
    /// Keep edges the output contracts to a point, as zero-length edges (default: removed).
    #[arg(long)]
    pub keep_contracted: bool,
    /// If the output is not a valid polygon (possible with --paper or --allow-invalid),
    /// return the input unchanged (status in the report).
    #[arg(long)]
    pub strict: bool,
    /// Draw before/after to this PNG file.
    #[arg(long)]
    pub png: Option<String>,
    /// Draw before/after to this SVG file.
    #[arg(long)]
    pub svg: Option<String>,
    /// Picture layout.
    #[arg(long, value_enum, default_value = "side")]
    pub layout: LayoutArg,
    /// Picture size in pixels: `W` or `WxH`.
    #[arg(long, default_value = "1200x600", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Feature layers (GeoJSON FeatureCollection, GeoJSONSeq, GeoPackage): batch flags.
    #[command(flatten)]
    pub batch: crate::batch::BatchArgs,
}

/// Parses `--axis`.
pub fn parse_axis(s: &str) -> Result<AxisMode, CliError> {
    let t = s.trim();
    if t.eq_ignore_ascii_case("sweep") {
        return Ok(AxisMode::Sweep);
    }
    if t.eq_ignore_ascii_case("y") {
        return Ok(AxisMode::Y);
    }
    let bad = || {
        CliError::Usage(format!(
            "--axis `{s}`: use sweep, y, an angle in degrees, or two points x1,y1,x2,y2"
        ))
    };
    let nums: Vec<f64> = t
        .split(',')
        .map(|v| v.trim().parse::<f64>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    match nums.as_slice() {
        [a] => Ok(AxisMode::Angle { angle_deg: *a }),
        [x1, y1, x2, y2] => Ok(AxisMode::Line {
            point: [*x1, *y1],
            direction: [x2 - x1, y2 - y1],
        }),
        _ => Err(bad()),
    }
}

/// The effective options of a command line.
pub fn settings_of(args: &SymmetrizeArgs) -> Result<SymmetrizeOptions, CliError> {
    let mut s = if args.paper {
        SymmetrizeOptions::paper()
    } else {
        SymmetrizeOptions::default()
    };
    s.lambda = args.lambda;
    s.axis = parse_axis(&args.axis)?;
    s.step_deg = args.step;
    s.group = args.group.parse()?;
    s.hv_deg = args.hv;
    s.time_limit_s = Some(args.time_limit.unwrap_or(symcore::SINGLE_TIME_LIMIT_S));
    s.threads = args.threads;
    s.strict = args.strict;
    s.max_move = args.max_move;
    s.allow_invalid = args.allow_invalid;
    s.keep_contracted = args.keep_contracted;
    s.relaxation = match args.relaxation {
        RelaxationArg::ClosedForm => RelaxationKind::ClosedForm,
        RelaxationArg::DenseQp => RelaxationKind::DenseQp,
    };
    if let Some(r) = args.residual {
        s.residual = match r {
            ResidualArg::Unbiased => Residual::Unbiased,
            ResidualArg::Paper => Residual::Paper,
        };
    }
    if let Some(n) = args.node_limit {
        s.node_limit = n;
    }
    if args.no_refine {
        s.refine = false;
    }
    if args.all_angles {
        s.all_angles = true;
    }
    s.validate()?;
    Ok(s)
}

fn write_picture(
    path: &str,
    format: PictureFormat,
    scene: &SymmetrizationScene,
    layout: Layout,
    size: (u32, u32),
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let options = RenderOptions::new(size.0, size.1);
    options.validate()?;
    let bytes = match format {
        PictureFormat::Png => {
            render::symmetrization_png(scene, layout, &options).map_err(render_error)?
        }
        PictureFormat::Svg => render::symmetrization_svg(scene, layout, &options)
            .map_err(render_error)?
            .into_bytes(),
    };
    io::write_bytes(path, &bytes, out)
}

/// A few lines for people (stdout, when stdout carries no data).
fn summary(r: &SymmetrizeReport, out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(
        out,
        "axis: {:.4}° through ({}, {}){}",
        r.axis.angle_deg,
        r.axis.point[0],
        r.axis.point[1],
        if r.refined { " (refined)" } else { "" }
    )?;
    writeln!(
        out,
        "status: {}  objective {:.6}  deformation {:.6}  bound {:.6}  gap {:.2e}",
        serde_json::to_value(r.status)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default(),
        r.objective,
        r.deformation,
        r.bound,
        r.gap
    )?;
    writeln!(
        out,
        "pairs: {} of {} candidates; unpaired edges: {}",
        r.pairs.len(),
        r.candidates,
        r.unpaired.len()
    )?;
    let p: Vec<String> = r.pairs.iter().map(|[a, b]| format!("{a}-{b}")).collect();
    writeln!(out, "  {}", p.join(" "))?;
    writeln!(
        out,
        "max displacement {:.6}, rms {:.6}, area change {:+.4}%",
        r.quality.max_displacement,
        r.quality.rms_displacement,
        100.0 * r.quality.area_change_rel
    )?;
    if !r.contracted_edges.is_empty() {
        writeln!(out, "contracted edges: {:?}", r.contracted_edges)?;
    }
    if r.valid {
        writeln!(out, "output: a valid polygon")?;
    } else {
        let kinds: Vec<&str> = r.violations.iter().map(|v| v.kind.as_str()).collect();
        writeln!(
            out,
            "output: NOT a valid polygon ({}){}",
            kinds.join(", "),
            if r.returned_input {
                " (--strict: input returned)"
            } else {
                ""
            }
        )?;
    }
    let scope = match r.mirror_certificate.scope {
        symcore::CertificateScope::Whole => "the whole output",
        symcore::CertificateScope::Pairs => "the paired edges of the output",
    };
    writeln!(
        out,
        "exact detector: {scope} {} mirror symmetric about the axis (max residual {:.1e})",
        if r.mirror_certificate.holds {
            "is"
        } else {
            "is not"
        },
        r.mirror_certificate.max_residual
    )?;
    if let Some(g) = &r.group {
        writeln!(
            out,
            "group: {} (order {}) about ({}, {}); {} mirror axes; {} orbits",
            g.group.name,
            g.group.order,
            g.center[0],
            g.center[1],
            g.axes.len(),
            g.orbits.len()
        )?;
        writeln!(
            out,
            "exact detector: the output is {} ({} {})",
            g.certificate.detected.name,
            if g.certificate.contains {
                "contains"
            } else {
                "does NOT contain"
            },
            g.group.name
        )?;
        for c in &g.auto {
            writeln!(
                out,
                "  auto: {} key {:.3}{}",
                c.group,
                c.key,
                if c.eligible {
                    ""
                } else {
                    " (not exact: ineligible)"
                }
            )?;
        }
    }
    if r.per_angle.len() > 1 {
        let count = |st: MiqpStatus| r.per_angle.iter().filter(|a| a.status == st).count();
        writeln!(
            out,
            "sweep: {} angles, {} proven optimal, {} pruned (cannot beat the chosen one); {} nodes",
            r.per_angle.len(),
            count(MiqpStatus::Optimal),
            count(MiqpStatus::Pruned),
            r.nodes
        )?;
    }
    writeln!(out, "time: {:.1} ms", r.time_ms)
}

/// Runs `sym symmetrize`.
pub fn run(args: SymmetrizeArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    let settings = settings_of(&args)?;
    if args.output.as_deref() == Some("-") && args.report.as_deref() == Some("-") {
        return Err(CliError::Usage(
            "-o - and --report - both want stdout: give one of them a file".into(),
        ));
    }
    let png = args.png.as_ref().map(|p| (p.as_str(), PictureFormat::Png));
    let svg = args.svg.as_ref().map(|p| (p.as_str(), PictureFormat::Svg));
    let layout = match args.layout {
        LayoutArg::Side => Layout::SideBySide,
        LayoutArg::Overlay => Layout::Overlay,
    };
    let (text, format) =
        match crate::batch::open(&args.input, args.from.as_deref(), &args.batch.layer)? {
            crate::batch::Opened::Text(text, format) => (text, format),
            crate::batch::Opened::Layer(source) => {
                let mut settings = settings;
                settings.time_limit_s =
                    Some(args.time_limit.unwrap_or(symcore::BATCH_TIME_LIMIT_S));
                if args.png.is_some() || args.svg.is_some() {
                    return Err(CliError::Usage(
                        "--png/--svg draw one shape: add --as-one, or symmetrize one feature"
                            .into(),
                    ));
                }
                return crate::batch::symmetrize(
                    *source,
                    settings,
                    &args.batch,
                    args.output.as_deref(),
                    args.to.as_deref(),
                    args.report.as_deref(),
                    diag,
                    out,
                );
            }
        };
    let shape_format = match &args.output {
        Some(p) => Some(io::pick_format(p, args.to.as_deref())?),
        None => None,
    };
    let loaded = io::shape_from_text(&args.input, &text, format)?;
    for w in &loaded.warnings {
        diag.warn(w);
    }
    let bar = (std::io::stderr().is_terminal() && !diag.quiet && settings.axis == AxisMode::Sweep)
        .then(|| {
            let b = indicatif::ProgressBar::new(0);
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{msg} [{bar:30}] {pos}/{len} axes {per_sec} ETA {eta}",
            ) {
                b.set_style(style);
            }
            b.set_message("symmetrize");
            b
        });
    let result = symmetrize_with_progress(&loaded.shape, &settings, &|done, total| {
        if let Some(b) = &bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let result = result?;
    let r = &result.report;
    if !r.input_valid {
        diag.warn("the input is not a valid polygon: the output's validity is not enforced");
    }
    if !r.valid {
        diag.warn(format!(
            "the symmetrized shape is not a valid polygon ({} violations){}",
            r.violations.len(),
            if r.returned_input {
                "; --strict: wrote the input unchanged"
            } else {
                ""
            }
        ));
    }
    if !r.contracted_edges.is_empty() {
        diag.info(format!(
            "{} edge(s) contracted to a point{}: {:?}",
            r.contracted_edges.len(),
            if r.parameters.keep_contracted {
                ""
            } else {
                " and removed"
            },
            r.contracted_edges
        ));
    }
    if r.status == MiqpStatus::Infeasible {
        return Err(CliError::NoSolution(format!(
            "{}: no symmetric output meets the constraints (--max-move with --hv); nothing written",
            args.input
        )));
    }
    if let (Some(path), Some(format)) = (&args.output, shape_format) {
        let text = symcore::write_shape(&result.shape, format);
        io::write_text(path, &text, out)?;
        diag.info(format!("wrote {path}"));
    }
    for (path, format) in png.into_iter().chain(svg) {
        let scene = SymmetrizationScene::of(&loaded.shape, &result);
        write_picture(path, format, &scene, layout, args.size, out)?;
        diag.info(format!("wrote {path}"));
    }
    let input = InputSummary::of_shape(&loaded.path, loaded.format.name(), &loaded.shape);
    if let Some(path) = &args.report {
        let report = Report::new("symmetrize", input, r);
        let text = serde_json::to_string_pretty(&report)
            .map_err(|e| CliError::Io(format!("json: {e}")))?;
        io::write_text(path, &(text + "\n"), out)?;
    }
    let stdout_busy = args.output.as_deref() == Some("-") || args.report.as_deref() == Some("-");
    if !stdout_busy && !diag.quiet {
        summary(r, out).map_err(|e| CliError::Io(format!("stdout: {e}")))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axis_values() {
        assert_eq!(parse_axis("sweep").unwrap(), AxisMode::Sweep);
        assert_eq!(parse_axis("Y").unwrap(), AxisMode::Y);
        assert_eq!(
            parse_axis("-30").unwrap(),
            AxisMode::Angle { angle_deg: -30.0 }
        );
        assert_eq!(
            parse_axis("0,0,1,2").unwrap(),
            AxisMode::Line {
                point: [0.0, 0.0],
                direction: [1.0, 2.0]
            }
        );
        assert!(parse_axis("1,2").is_err());
        assert!(parse_axis("north").is_err());
    }
}
