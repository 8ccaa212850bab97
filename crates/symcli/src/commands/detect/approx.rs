//! `sym detect --approx`: approximate symmetry detection (Mills et al. 2001) of a 2D or 3D
//! point set, or of a polygon file's vertices.
//!
//! Prints every consistent grouping with its tolerance interval, merged clusters, symmetry
//! group and the stage-2 tolerance (and the plateau it was chosen on); `--json` prints the
//! [`symcore::Report`] envelope around [`symcore::ApproxReport`]; `--png`
//! draws the default grouping (its orbits and the rectified points).

use super::{DetectArgs, Item, Output, print_report};
use crate::commands::approx_options;
use crate::error::render_error;
use crate::{CliError, Diag, io};
use glam::{DVec2, DVec3};
use std::io::Write;
use symcore::render::{self, DetectionScene, RenderOptions};
use symcore::{ApproxOptions, ApproxReport, ApproxResult, ApproxStatus, Dim, PointCloud, Report};

/// `sym detect --approx` with its options checked.
pub(super) struct Approx {
    opts: ApproxOptions,
}

impl Approx {
    /// The options from the flags.
    pub(super) fn new(args: &DetectArgs) -> Result<Self, CliError> {
        if args.axis.is_some() {
            return Err(CliError::Usage(
                "--axis is for exact detection; --approx finds the symmetries itself".into(),
            ));
        }
        let opts = approx_options(args.eps, args.max_groupings, args.tolerance_rule.as_deref())?;
        opts.validate()?;
        Ok(Self { opts })
    }

    /// Analyses one input (approximate detection always works on points: `--points`
    /// changes nothing here).
    pub(super) fn detect(
        &self,
        item: &Item<'_>,
        args: &DetectArgs,
        diag: Diag,
        output: Output,
        out: &mut dyn Write,
    ) -> Result<(), CliError> {
        let Some(cloud) = item.input.points() else {
            return Err(CliError::Input(format!("{}: not a point set", item.path)));
        };
        let result =
            symcore::detect_approx(cloud, &self.opts).map_err(|e| CliError::about(item.path, e))?;
        let report = ApproxReport::from(result);
        let (result, default) = (&report.result, report.default_grouping);
        if result.status != ApproxStatus::Complete {
            diag.warn(format!(
                "{}: analysis stopped early ({:?}): the groupings are what was found",
                item.name(),
                result.status
            ));
        }
        if let Some(png) = &args.png {
            let bytes = detection_picture(cloud, result, default)?;
            io::write_bytes(png, &bytes, out)?;
            diag.info(format!("wrote {png} ({} bytes)", bytes.len()));
        }
        if output != Output::Text {
            return print_report(&Report::new("detect", item.summary(), report), output, out);
        }
        let text = human(&item.name(), cloud, result, default, diag.verbose > 0);
        out.write_all(text.as_bytes())
            .map_err(|e| CliError::Io(format!("stdout: {e}")))
    }
}

/// `n` as a count, or `∞` for `None` (the infinite groups).
fn count(n: Option<usize>) -> String {
    n.map_or_else(|| "∞".to_string(), |n| n.to_string())
}

fn human(
    name: &str,
    cloud: &PointCloud,
    r: &ApproxResult,
    default: Option<usize>,
    verbose: bool,
) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let labels = cloud.labels.as_ref().map_or(String::new(), |l| {
        let mut d: Vec<&String> = l.iter().collect();
        d.sort_unstable();
        d.dedup();
        format!(", {} labels", d.len())
    });
    let _ = writeln!(
        s,
        "{name}: {} points ({}D{labels}), {} consistent grouping(s), {:?}, {:.1} ms",
        cloud.points.len(),
        r.dim,
        r.groupings.len(),
        r.status,
        r.time_ms
    );
    if r.groupings.is_empty() {
        let _ = writeln!(
            s,
            "no grouping with at least {} points",
            ApproxOptions::default().min_points
        );
    }
    for (k, g) in r.groupings.iter().enumerate() {
        let mark = if Some(k) == default { " (default)" } else { "" };
        let _ = writeln!(
            s,
            "grouping {k}{mark}: {} points, tolerance [{:.6}, {:.6})",
            g.points, g.tolerance[0], g.tolerance[1]
        );
        let merged: Vec<String> = g
            .classes
            .iter()
            .filter(|c| c.len() > 1)
            .map(|c| format!("{c:?}"))
            .collect();
        if merged.is_empty() {
            let _ = writeln!(s, "  classes: {} (no point merged)", g.classes.len());
        } else {
            let _ = writeln!(
                s,
                "  classes: {} (merged: {})",
                g.classes.len(),
                merged.join(" ")
            );
        }
        let gi = &g.group;
        let _ = writeln!(
            s,
            "  group {} (order {}; as a 3D point group {}: {} proper, {} improper){}",
            gi.name,
            gi.order,
            gi.point_group_3d,
            count(gi.proper),
            count(gi.improper),
            if g.closed {
                ""
            } else {
                "  WARNING: the permutations do not form a group"
            }
        );
        match g.eps_plateau {
            Some(p) => {
                let _ = writeln!(
                    s,
                    "  eps {:.6} (auto: {} permutations hold on [{:.6}, {:.6}))",
                    g.eps,
                    g.permutations.len(),
                    p[0],
                    p[1]
                );
            }
            None => {
                let _ = writeln!(
                    s,
                    "  eps {:.6} ({}), {} permutations",
                    g.eps,
                    g.eps_source,
                    g.permutations.len()
                );
            }
        }
        if verbose {
            let steps: Vec<String> = g
                .sweep
                .iter()
                .map(|p| {
                    format!(
                        "{}@[{:.4},{:.4})",
                        p.permutations, p.tolerance[0], p.tolerance[1]
                    )
                })
                .collect();
            let _ = writeln!(s, "  sweep: {}", steps.join(" "));
            for iso in &g.isometries {
                let _ = writeln!(
                    s,
                    "  {:?} det {} residual max {:.3e} rms {:.3e}",
                    g.permutations[iso.permutation],
                    if iso.proper { "+1" } else { "-1" },
                    iso.residual_max,
                    iso.residual_rms
                );
            }
        }
    }
    s
}

/// Orbits of a grouping's points under its permutations (sorted, by smallest member).
fn orbits(g: &symcore::GroupingResult) -> Vec<Vec<usize>> {
    let m = g.points;
    let mut orbit_of = vec![usize::MAX; m];
    let mut out: Vec<Vec<usize>> = Vec::new();
    for i in 0..m {
        if orbit_of[i] != usize::MAX {
            continue;
        }
        let mut o: Vec<usize> = g.permutations.iter().map(|p| p[i]).collect();
        o.push(i);
        o.sort_unstable();
        o.dedup();
        for &j in &o {
            orbit_of[j] = out.len();
        }
        out.push(o);
    }
    out
}

fn detection_picture(
    cloud: &PointCloud,
    r: &ApproxResult,
    default: Option<usize>,
) -> Result<Vec<u8>, CliError> {
    let flat = |p: &DVec3| p.truncate();
    let mut scene = DetectionScene {
        points: cloud.points.iter().map(flat).collect(),
        rotation_order: 1,
        ..DetectionScene::default()
    };
    if let Some(g) = default.and_then(|k| r.groupings.get(k)) {
        let c = g.centroids.iter().sum::<DVec3>() / g.centroids.len().max(1) as f64;
        scene.center = Some(c.truncate());
        scene.grouped_points = orbits(g)
            .iter()
            .map(|o| {
                o.iter()
                    .flat_map(|&k| g.classes[k].iter().map(|&i| flat(&cloud.points[i])))
                    .collect()
            })
            .collect();
        scene.rectified_points = g.rectified.iter().flatten().map(flat).collect();
        if cloud.dim == Dim::Two {
            let mut reps = std::collections::BTreeSet::new();
            let mut rotations = 0;
            for iso in &g.isometries {
                if !reps.insert(iso.class) {
                    continue;
                }
                let m = iso.matrix;
                if iso.proper {
                    rotations += 1;
                    continue;
                }
                // A planar reflection [[cos t, sin t], [sin t, -cos t]] fixes the line at t/2.
                let t = m[1][0].atan2(m[0][0]);
                let dir = DVec2::new((t / 2.0).cos(), (t / 2.0).sin());
                scene.reflection_axes.push((c.truncate(), dir));
            }
            scene.rotation_order = rotations.max(1);
        }
        scene.caption = format!(
            "grouping {}: {} points, {} (order {}), eps {:.4}",
            default.unwrap_or(0),
            g.points,
            g.group.name,
            g.group.order,
            g.eps
        );
    } else {
        scene.caption = "no symmetric grouping".into();
    }
    render::detection_png(&scene, &RenderOptions::default()).map_err(render_error)
}
