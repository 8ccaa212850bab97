//! `sym detect --exact`.

use super::detect::DetectArgs;
use crate::{CliError, Diag};
use std::io::Write;

/// Runs `sym detect --exact`.
pub fn run(_args: DetectArgs, _diag: Diag, _out: &mut dyn Write) -> Result<(), CliError> {
    Err(CliError::Usage("exact detection is being built".into()))
}
