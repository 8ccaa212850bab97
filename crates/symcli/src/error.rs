//! CLI errors and their exit codes (see the crate docs for the table), and how symcore's
//! typed errors become them.

use symcore::{Error, FormatError, GeometryError, OptionError, RenderError};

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
    /// A batch ran to the end but some features failed (exit 7); their input was kept.
    SomeFailed(String),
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
            CliError::SomeFailed(_) => 7,
        }
    }

    /// A symcore error about the input file `path`: unreadable input and invalid geometry
    /// say which file (`path: message`); option errors name the flag, not the file.
    pub fn about(path: &str, e: Error) -> CliError {
        match CliError::from(e) {
            CliError::Input(m) => CliError::Input(format!("{path}: {m}")),
            CliError::Geometry(m) => CliError::Geometry(format!("{path}: {m}")),
            other => other,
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
            | CliError::NoSolution(m)
            | CliError::SomeFailed(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for CliError {}

/// The flag of each option field symcore names in an [`OptionError`], with the syntax of its
/// value (printed when the option is missing). A field not listed has no flag of its own and
/// keeps its name.
const FLAGS: &[(&str, &str, &str)] = &[
    ("eps", "--eps", ""),
    ("axis", "--axis", "px,py,pz,dx,dy,dz"),
    ("max_groupings", "--max-groupings", ""),
    ("time_limit_s", "--time-limit", ""),
    ("node_limit", "--node-limit", ""),
    ("lambda", "--lambda", ""),
    ("step_deg", "--step", ""),
    ("hv_deg", "--hv", ""),
    ("threads", "--threads", ""),
    ("max_move", "--max-move", ""),
    ("gap_rel", "--gap-rel", ""),
    ("gap_abs", "--gap-abs", ""),
    ("width", "--size", ""),
    ("height", "--size", ""),
    ("margin", "--margin", ""),
    ("line_width", "--line-width", ""),
    ("background", "--background", ""),
    ("to", "--to", ""),
    ("grouping", "--grouping", ""),
    ("group", "--group", ""),
    ("paper", "--paper", ""),
    ("relaxation", "--relaxation", ""),
];

/// The message of an option error, spelled with the CLI's flag.
pub fn option_message(e: &OptionError) -> String {
    match FLAGS.iter().find(|f| f.0 == e.name) {
        Some((_, flag, value)) if e.value.is_none() && !value.is_empty() => {
            e.describe(&format!("{flag} {value}"))
        }
        Some((_, flag, _)) => e.describe(flag),
        None => e.to_string(),
    }
}

/// Picture errors: bad options are usage errors, a raster that cannot be allocated or encoded
/// an I/O error, a malformed scene invalid geometry.
pub fn render_error(e: RenderError) -> CliError {
    match e {
        RenderError::Option(o) => CliError::from(o),
        RenderError::Allocation { .. } | RenderError::Encode { .. } => CliError::Io(e.to_string()),
        other => CliError::Geometry(other.to_string()),
    }
}

impl From<Error> for CliError {
    fn from(e: Error) -> Self {
        match e {
            Error::Format(f) => f.into(),
            Error::Geometry(g) => g.into(),
            // A mesh that is not a closed oriented surface: invalid geometry, as for shapes.
            Error::Mesh(m) => CliError::Geometry(m.to_string()),
            Error::Option(o) => o.into(),
            Error::Render(r) => render_error(r),
            other => CliError::Input(other.to_string()),
        }
    }
}

impl From<FormatError> for CliError {
    fn from(e: FormatError) -> Self {
        CliError::Input(e.to_string())
    }
}

impl From<GeometryError> for CliError {
    fn from(e: GeometryError) -> Self {
        CliError::Geometry(e.to_string())
    }
}

impl From<OptionError> for CliError {
    fn from(e: OptionError) -> Self {
        CliError::Usage(option_message(&e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn option_errors_name_the_flag() {
        let e = OptionError::new("max_groupings", 0, "must be at least 1");
        assert_eq!(
            CliError::from(e).to_string(),
            "option `--max-groupings` = 0: must be at least 1"
        );
        let m = OptionError::missing("axis", "3D points: exact detection needs an axis");
        assert_eq!(
            CliError::from(m).to_string(),
            "3D points: exact detection needs an axis (--axis px,py,pz,dx,dy,dz)"
        );
        let other = OptionError::new("angle_tol_deg", -1, "must be ≥ 0");
        assert_eq!(
            CliError::from(other).to_string(),
            "option `angle_tol_deg` = -1: must be ≥ 0"
        );
    }
}
