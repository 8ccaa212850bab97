//! One module per subcommand; no command uses another (what they share is in `io`, `picture`
//! and here).

pub mod convert;
pub mod detect;
pub mod info;
pub mod miqp;
pub mod rectify;
pub mod render;
pub mod symmetrize;

/// The approximate detector's options from the flags `detect --approx` and `rectify` share.
pub(crate) fn approx_options(
    eps: Option<f64>,
    max_groupings: Option<usize>,
    tolerance_rule: Option<&str>,
) -> Result<symcore::ApproxOptions, crate::CliError> {
    let mut opts = symcore::ApproxOptions::default();
    if let Some(e) = eps {
        opts = opts.eps(e);
    }
    if let Some(n) = max_groupings {
        opts = opts.max_groupings(n);
    }
    if let Some(rule) = tolerance_rule {
        let rule = match rule {
            "auto" => symcore::ToleranceRule::Auto,
            "paper" => symcore::ToleranceRule::Paper,
            other => {
                return Err(crate::CliError::Usage(format!(
                    "--tolerance-rule {other}: expected auto or paper"
                )));
            }
        };
        opts = opts.tolerance_rule(rule);
    }
    Ok(opts)
}
