//! Typed errors. Every error says what went wrong and where (ring, vertex, file line).
//!
//! Limits reached by long computations are *not* errors: results carry a status instead.

use thiserror::Error;

/// Position in an input file (1-based line and column; column 0 = unknown).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Position {
    /// 1-based line number (0 = unknown).
    pub line: usize,
    /// 1-based column (0 = unknown).
    pub column: usize,
}

impl std::fmt::Display for Position {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (self.line, self.column) {
            (0, _) => write!(f, "unknown position"),
            (l, 0) => write!(f, "line {l}"),
            (l, c) => write!(f, "line {l}, column {c}"),
        }
    }
}

/// A file could not be read as the format it claims to be.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("{format} input, {position}: {message}")]
pub struct FormatError {
    /// Format name (`obj`, `txt`, `geojson`, `wkt`, `svg`, `json`).
    pub format: &'static str,
    /// Where in the input.
    pub position: Position,
    /// What kind of problem.
    pub kind: FormatErrorKind,
    /// Human-readable detail.
    pub message: String,
}

impl FormatError {
    /// Shorthand constructor.
    pub fn new(
        format: &'static str,
        line: usize,
        kind: FormatErrorKind,
        message: impl Into<String>,
    ) -> Self {
        Self {
            format,
            position: Position { line, column: 0 },
            kind,
            message: message.into(),
        }
    }
}

/// Kinds of [`FormatError`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum FormatErrorKind {
    /// Malformed syntax (bad token, missing field, unbalanced brackets).
    Syntax,
    /// A number that does not parse.
    BadNumber,
    /// NaN or infinity in the input.
    NonFinite,
    /// An index that refers to nothing (OBJ face index out of range, zero).
    BadIndex,
    /// Valid in the format but not something we handle (e.g. non-zero z in 2D OBJ).
    Unsupported,
    /// No geometry at all.
    Empty,
    /// The format could not be guessed from the name.
    UnknownFormat,
    /// Well-formed syntax but the wrong structure: an unknown geometry type, a missing
    /// member, coordinates nested at the wrong depth.
    Structure,
    /// Nesting deeper than the reader accepts (GeoJSON collections, SVG groups, WKT
    /// parentheses); guards against stack exhaustion.
    TooDeep,
}

impl FormatErrorKind {
    /// Stable name of the kind (the variant name, e.g. `"BadNumber"`), for manifests,
    /// JSON reports and the wasm API.
    pub fn name(self) -> &'static str {
        match self {
            Self::Syntax => "Syntax",
            Self::BadNumber => "BadNumber",
            Self::NonFinite => "NonFinite",
            Self::BadIndex => "BadIndex",
            Self::Unsupported => "Unsupported",
            Self::Empty => "Empty",
            Self::UnknownFormat => "UnknownFormat",
            Self::Structure => "Structure",
            Self::TooDeep => "TooDeep",
        }
    }
}

/// The geometry is unusable as given.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum GeometryError {
    /// A coordinate is NaN or infinite.
    #[error("ring {ring}, vertex {vertex}: coordinate is not finite")]
    NonFinite {
        /// Ring index.
        ring: usize,
        /// Vertex index within the ring.
        vertex: usize,
    },
    /// A coordinate is so large that squared distances would overflow.
    #[error("ring {ring}, vertex {vertex}: |coordinate| = {value:e} exceeds the limit {limit:e}")]
    TooLarge {
        /// Ring index.
        ring: usize,
        /// Vertex index within the ring.
        vertex: usize,
        /// The offending magnitude.
        value: f64,
        /// The limit ([`crate::validate::MAX_COORDINATE`]).
        limit: f64,
    },
    /// A ring has fewer distinct vertices than its kind needs.
    #[error("ring {ring}: {count} distinct vertices, at least {min} needed for a {what}")]
    TooFewVertices {
        /// Ring index.
        ring: usize,
        /// Distinct vertices after merging repeats.
        count: usize,
        /// Minimum required.
        min: usize,
        /// `closed ring` or `polyline`.
        what: &'static str,
    },
    /// The shape has no rings or points at all.
    #[error("the input has no geometry")]
    Empty,
    /// The whole shape has zero extent (all vertices coincide).
    #[error("all vertices coincide: the shape has zero extent")]
    ZeroExtent,
}

impl GeometryError {
    /// Stable name of the variant (e.g. `"TooFewVertices"`), for manifests, JSON reports
    /// and the wasm API.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Self::NonFinite { .. } => "NonFinite",
            Self::TooLarge { .. } => "TooLarge",
            Self::TooFewVertices { .. } => "TooFewVertices",
            Self::Empty => "Empty",
            Self::ZeroExtent => "ZeroExtent",
        }
    }
}

/// An option has an absurd value.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("option `{name}` = {value}: {reason}")]
pub struct OptionError {
    /// The option's name as the CLI spells it.
    pub name: &'static str,
    /// The value given, printed.
    pub value: String,
    /// Why it is rejected / what is allowed.
    pub reason: String,
}

impl OptionError {
    /// Shorthand constructor.
    pub fn new(
        name: &'static str,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            name,
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

/// Any symcore error.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// Unreadable input.
    #[error(transparent)]
    Format(#[from] FormatError),
    /// Invalid geometry.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// Invalid option.
    #[error(transparent)]
    Option(#[from] OptionError),
    /// Invalid optimisation problem data (dimension mismatch, non-finite, not PSD).
    #[error("invalid problem: {0}")]
    Problem(String),
}

/// Result alias.
pub type Result<T, E = Error> = std::result::Result<T, E>;
