//! `sym detect --approx`.

use super::detect::DetectArgs;
use crate::{CliError, Diag};
use std::io::Write;

/// Runs `sym detect --approx`.
pub fn run(_args: DetectArgs, _diag: Diag, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Usage("approx detection is being built".into()))
}
