//! CLI errors and their exit codes (see the crate docs for the table).

use symcore::Error;

/// An error of the `sym` tool, with a documented exit code.
#[derive(Debug)]
pub enum CliError {
    /// Bad option value found after parsing (exit 2).
    Usage(String),
    /// Unreadable input (exit 3).
    Input(String),
    /// Invalid geometry (exit 4).
    Geometry(String),
    /// I/O failure (exit 5).
    Io(String),
    /// No solution exists (exit 6).
    NoSolution(String),
}

impl CliError {
    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Input(_) => 3,
            CliError::Geometry(_) => 4,
            CliError::Io(_) => 5,
            CliError::NoSolution(_) => 6,
        }
    }
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::Usage(m)
            | CliError::Input(m)
            | CliError::Geometry(m)
            | CliError::Io(m)
            | CliError::NoSolution(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for CliError {}

impl From<Error> for CliError {
    fn from(e: Error) -> Self {
        let msg = e.to_string();
        match e {
            Error::Format(_) => CliError::Input(msg),
            Error::Geometry(_) => CliError::Geometry(msg),
            Error::Option(_) => CliError::Usage(msg),
            _ => CliError::Input(msg),
        }
    }
}

impl From<symcore::error::FormatError> for CliError {
    fn from(e: symcore::error::FormatError) -> Self {
        CliError::Input(e.to_string())
    }
}

impl From<symcore::error::GeometryError> for CliError {
    fn from(e: symcore::error::GeometryError) -> Self {
        CliError::Geometry(e.to_string())
    }
}

impl From<symcore::error::OptionError> for CliError {
    fn from(e: symcore::error::OptionError) -> Self {
        CliError::Usage(e.to_string())
    }
}
