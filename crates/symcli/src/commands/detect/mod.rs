//! `sym detect`: exact (Wolter et al.) or approximate (Mills et al.) symmetry detection of one
//! or several inputs. The flags are shared; each mode lives in its own module.
//!
//! Several inputs (several files, or a file of several frames such as a multi-molecule XYZ
//! file) are analysed in one process: with `--json` each prints one JSON object on one line
//! (JSON Lines), an input that fails prints an error object in its place and the others go
//! on; the exit code is the first failure's.

mod approx;
mod exact;
mod exact3d;

use crate::{CliError, Diag, io};
use clap::Args;
use serde::Serialize;
use std::io::Write;
use symcore::{Format, Input, InputSummary, ReadAs, ReadOptions};

/// Arguments of `sym detect`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("mode").args(["exact", "approx"])))]
pub struct DetectArgs {
    /// Input files: polygon files, or 2D/3D point files (`-` = stdin, needs --from). Each
    /// frame of a multi-frame XYZ file is an input of its own.
    #[arg(required = true, num_args = 1..)]
    pub inputs: Vec<String>,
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
    /// Approximate mode: how the tolerance is chosen when --eps is not given: `auto` (one
    /// tolerance for the set, on the most stable plateau of the symmetry counts) or `paper`
    /// (each grouping half its smallest centroid distance, as Mills et al.).
    #[arg(long, value_name = "auto|paper")]
    pub tolerance_rule: Option<String>,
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
    /// Read point labels from this field: a GeoJSON Feature property, a JSON member, an
    /// extended XYZ column. Symmetries map points only onto points with the same label.
    #[arg(long, value_name = "NAME")]
    pub label_field: Option<String>,
    /// Print one JSON object instead of text (one per line for several inputs).
    #[arg(long)]
    pub json: bool,
    /// Also draw the result to this PNG file (one input only).
    #[arg(long)]
    pub png: Option<String>,
    /// Feature layers: one result per feature unless --as-one.
    #[command(flatten)]
    pub layer: crate::batch::LayerArgs,
}

/// One input to analyse: where it came from and what it is.
pub(crate) struct Item<'a> {
    /// The path given (`-` for stdin).
    pub path: &'a str,
    /// Its format.
    pub format: Format,
    /// The validated input.
    pub input: Input,
    /// Its frame in a multi-frame file, if the file has several.
    pub frame: Option<usize>,
}

impl Item<'_> {
    /// The report's summary of this input.
    pub fn summary(&self) -> InputSummary {
        let s = self.input.summary(self.path, self.format);
        match self.frame {
            Some(k) => s.frame(k),
            None => s,
        }
    }

    /// The input's name in text output: the path, and the frame when there are several.
    pub fn name(&self) -> String {
        match self.frame {
            Some(k) => format!("{} [frame {k}]", self.path),
            None => self.path.to_string(),
        }
    }
}

/// How one item's result is printed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Output {
    /// Text for people.
    Text,
    /// One pretty JSON object (a single input).
    Json,
    /// One JSON object per line (several inputs).
    JsonLines,
}

/// Prints a report as `output` says (never [`Output::Text`]).
pub(crate) fn print_report(
    report: &impl Serialize,
    output: Output,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    match output {
        Output::JsonLines => io::print_json_line(report, out),
        _ => io::print_json(report, out),
    }
}

/// The JSON line of an input that failed, in a batch.
#[derive(Serialize)]
struct Failure<'a> {
    schema_version: u32,
    tool: &'static str,
    version: &'static str,
    command: &'static str,
    input: FailedInput<'a>,
    error: FailureKind,
}

#[derive(Serialize)]
struct FailedInput<'a> {
    path: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    frame: Option<usize>,
}

#[derive(Serialize)]
struct FailureKind {
    exit_code: u8,
    message: String,
}

/// The engine chosen by the flags, with its options checked once for all inputs.
enum Engine {
    Exact(exact::Exact),
    Approx(approx::Approx),
}

/// Runs `sym detect`.
pub fn run(args: DetectArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    if let [input] = args.inputs.as_slice()
        && !args.layer.as_one
        && crate::batch::LayerKind::of(input, args.from.as_deref()).is_some()
    {
        return per_feature(args, diag, out);
    }
    let engine = if args.approx {
        Engine::Approx(approx::Approx::new(&args)?)
    } else {
        Engine::Exact(exact::Exact::new(&args)?)
    };
    if args.png.is_some() && args.inputs.len() > 1 {
        return Err(CliError::Usage(
            "--png draws one input: give one file, or leave --png out".into(),
        ));
    }
    let read_as = match &engine {
        Engine::Exact(e) => e.read_as(),
        Engine::Approx(_) => ReadAs::Points,
    };
    let read = io::read_options(args.label_field.as_deref());
    // Read every file first (an unreadable one is reported in its place), so that whether
    // the run is a batch is known before anything is printed.
    let loads: Vec<(&str, Loaded)> = args
        .inputs
        .iter()
        .map(|p| (p.as_str(), load(p, args.from.as_deref(), read_as, &read)))
        .collect();
    let count: usize = loads
        .iter()
        .map(|(_, l)| l.as_ref().map_or(1, |(v, _)| v.len()))
        .sum();
    let batch = count > 1;
    if args.png.is_some() && batch {
        return Err(CliError::Usage(
            "--png draws one input, and this file holds several frames".into(),
        ));
    }
    let output = match (args.json, batch) {
        (false, _) => Output::Text,
        (true, false) => Output::Json,
        (true, true) => Output::JsonLines,
    };
    let mut first_error: Option<CliError> = None;
    let mut failed = 0usize;
    for (path, load) in loads {
        let items: Vec<Result<Item<'_>, (Option<usize>, CliError)>> = match load {
            Err(e) => vec![Err((None, e))],
            Ok((inputs, format)) => {
                let several = inputs.len() > 1;
                inputs
                    .into_iter()
                    .enumerate()
                    .map(|(k, input)| {
                        Ok(Item {
                            path,
                            format,
                            input,
                            frame: several.then_some(k),
                        })
                    })
                    .collect()
            }
        };
        for item in items {
            let result = item.and_then(|item| {
                let frame = item.frame;
                match &engine {
                    Engine::Exact(e) => e.detect(&item, &args, diag, output, out),
                    Engine::Approx(a) => a.detect(&item, &args, diag, output, out),
                }
                .map_err(|e| (frame, e))
            });
            let Err((frame, e)) = result else { continue };
            if !batch {
                return Err(e);
            }
            failed += 1;
            eprintln!("error: {e}");
            if output == Output::JsonLines {
                let line = Failure {
                    schema_version: symcore::SCHEMA_VERSION,
                    tool: "sym",
                    version: env!("CARGO_PKG_VERSION"),
                    command: "detect",
                    input: FailedInput { path, frame },
                    error: FailureKind {
                        exit_code: e.exit_code(),
                        message: e.to_string(),
                    },
                };
                io::print_json_line(&line, out)?;
            }
            first_error.get_or_insert(e);
        }
    }
    match first_error {
        None => Ok(()),
        Some(e) => Err(batch_error(e, failed, count)),
    }
}

/// One file's inputs and format, or why it could not be read.
type Loaded = Result<(Vec<Input>, Format), CliError>;

/// Reads one file's inputs.
fn load(path: &str, from: Option<&str>, read_as: ReadAs, read: &ReadOptions) -> Loaded {
    io::load_all(path, from, read_as, read)
}

/// The error a batch ends with: the first failure's kind (its exit code), saying how many
/// inputs failed (each was reported on its own already).
fn batch_error(first: CliError, failed: usize, total: usize) -> CliError {
    let msg = format!("{failed} of {total} inputs failed (first: {first})");
    match first {
        CliError::Usage(_) => CliError::Usage(msg),
        CliError::Input(_) => CliError::Input(msg),
        CliError::Geometry(_) => CliError::Geometry(msg),
        CliError::Io(_) => CliError::Io(msg),
        CliError::NoSolution(_) => CliError::NoSolution(msg),
        CliError::SomeFailed(_) => CliError::SomeFailed(msg),
    }
}

/// `sym detect` on a feature layer: one exact (or, with `--approx`, approximate) result per
/// feature; a file that is no layer after all (a single GeoJSON Feature) takes the usual path.
fn per_feature(args: DetectArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    use crate::batch::{Opened, open};
    if args.png.is_some() || args.points || args.axis.is_some() {
        return Err(CliError::Usage(
            "--png, --points and --axis take one input: add --as-one for a feature layer".into(),
        ));
    }
    let source = match open(&args.inputs[0], args.from.as_deref(), &args.layer)? {
        Opened::Layer(s) => *s,
        Opened::Text(..) => {
            let mut args = args;
            args.layer.as_one = true;
            return run(args, diag, out);
        }
    };
    let exact = {
        let mut o = symcore::ExactOptions::default();
        if let Some(eps) = args.eps {
            o.eps = eps;
        }
        o.validate()?;
        o
    };
    let approx = crate::commands::approx_options(
        args.eps,
        args.max_groupings,
        args.tolerance_rule.as_deref(),
    )?;
    approx.validate()?;
    let json = args.json;
    crate::batch::per_feature(source, "detect", json, out, &|input, summary| {
        if args.approx {
            let cloud =
                symcore::PointCloud::from_shape(input.shape().unwrap_or(&Default::default()));
            let r = symcore::detect_approx(&cloud, &approx)?;
            let report = symcore::ApproxReport::from(r);
            let groups: Vec<String> = report
                .result
                .groupings
                .iter()
                .map(|g| g.group.name.clone())
                .collect();
            let text = format!("approx groupings: {}\n", groups.join(", "));
            let v = serde_json::to_value(symcore::Report::new("detect", summary.clone(), report))
                .map_err(|e| CliError::Io(format!("json: {e}")))?;
            Ok((v, text))
        } else {
            let report = symcore::detect_exact(input, &exact)?;
            let r = &report.result;
            let order = r.order().map_or("infinite".to_string(), |o| o.to_string());
            let text = format!("group {} (order {order})\n", r.group_name());
            let v = serde_json::to_value(symcore::Report::new("detect", summary.clone(), report))
                .map_err(|e| CliError::Io(format!("json: {e}")))?;
            Ok((v, text))
        }
    })
}
