//! The Rust API of polygon symmetrization end to end: load a shape, symmetrize it, inspect
//! the axis and the pairs, write the result.
//!
//! ```text
//! cargo run --release --example symmetrize -- ../shared/data/paper/bird.obj bird_sym.obj
//! ```

use symcore::Format;
use symcore::symmetrize::{Settings, symmetrize};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let input = args
        .next()
        .unwrap_or_else(|| "../shared/data/paper/bird.obj".to_string());
    let output = args.next().unwrap_or_else(|| "symmetrized.obj".to_string());

    // 1. Load (any supported format, chosen by the extension) and validate.
    let text = std::fs::read_to_string(&input)?;
    let raw = symcore::read_shape(&text, Format::from_path(&input)?)?;
    let (shape, warnings) = symcore::validate(&raw)?;
    for w in warnings {
        eprintln!("warning: {w}");
    }

    // 2. Symmetrize: sweep 0°..170° in parallel, unbiased ranking, refinement (the defaults).
    let settings = Settings::default();
    let out = symmetrize(&shape, &settings)?;
    let r = &out.report;

    // 3. Inspect: the axis (input coordinates), the pairs, the quality.
    println!(
        "axis {:.3}° through ({:.3}, {:.3}), direction ({:.4}, {:.4}); status {:?}",
        r.axis.angle_deg,
        r.axis.point[0],
        r.axis.point[1],
        r.axis.direction[0],
        r.axis.direction[1],
        r.status
    );
    println!(
        "{} pairs of {} candidates, {} edges unpaired; E_d = {:.4}, Eq. 8 = {:.4}",
        r.pairs.len(),
        r.candidates,
        r.unpaired.len(),
        r.deformation,
        r.objective
    );
    for [e, f] in &r.pairs {
        println!("  edge {e} <-> edge {f}");
    }
    println!(
        "max vertex move {:.4}, rms {:.4}, area {:+.3}%, symmetry error {:.1e}",
        r.quality.max_displacement,
        r.quality.rms_displacement,
        100.0 * r.quality.area_change_rel,
        r.symmetry_error
    );
    let best = r
        .per_angle
        .iter()
        .map(|a| format!("{:.0}°:{:.0}", a.angle_deg, a.residual))
        .collect::<Vec<_>>();
    println!("per-angle unbiased residuals: {}", best.join(" "));

    // 4. Write the symmetrized shape (same rings and vertex numbering as the input).
    std::fs::write(
        &output,
        symcore::write_shape(&out.shape, Format::from_path(&output)?),
    )?;
    println!("wrote {output}");
    Ok(())
}
