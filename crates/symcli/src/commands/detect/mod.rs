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
    /// Feature layers: one result per feature unless --as-one.
    #[command(flatten)]
    pub layer: crate::batch::LayerArgs,
}

/// Runs `sym detect`.
pub fn run(args: DetectArgs, diag: Diag, out: &mut dyn Write) -> Result<(), CliError> {
    if !args.layer.as_one
        && crate::batch::LayerKind::of(&args.input, args.from.as_deref()).is_some()
    {
        return per_feature(args, diag, out);
    }
    if args.approx {
        approx::run(args, diag, out)
    } else {
        exact::run(args, diag, out)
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
    let source = match open(&args.input, args.from.as_deref(), &args.layer)? {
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
    let approx = crate::commands::approx_options(args.eps, args.max_groupings);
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
