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
    /// A labelled point set whose labels do not match its points one to one.
    #[error("{labels} labels for {points} points: a labelled point set needs one label per point")]
    LabelCount {
        /// Number of labels.
        labels: usize,
        /// Number of points.
        points: usize,
    },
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
            Self::LabelCount { .. } => "LabelCount",
        }
    }
}

/// An option has an absurd value, or a needed option is missing.
///
/// `name` is the option's Rust field (`"eps"`, `"max_groupings"`, `"time_limit_s"`; nested
/// as `"qp.max_iter"`), so the message means the same to every caller; the CLI prints its
/// flag instead and the wasm API the camelCase key.
#[derive(Clone, Debug, PartialEq)]
pub struct OptionError {
    /// The option's field name.
    pub name: &'static str,
    /// The value given, printed; `None` when the option is missing.
    pub value: Option<String>,
    /// Why it is rejected, what is allowed, or why it is needed.
    pub reason: String,
}

impl OptionError {
    /// A value that is not allowed.
    pub fn new(
        name: &'static str,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            name,
            value: Some(value.to_string()),
            reason: reason.into(),
        }
    }

    /// An option that this input needs but was not given.
    pub fn missing(name: &'static str, reason: impl Into<String>) -> Self {
        Self {
            name,
            value: None,
            reason: reason.into(),
        }
    }

    /// The message with the option spelled `option` (a CLI flag, a JS key): ``option `x` =
    /// 3: reason``, or `reason (x)` for a missing option.
    ///
    /// # Examples
    /// ```
    /// use symcore::OptionError;
    /// let e = OptionError::new("max_groupings", 0, "must be at least 1");
    /// assert_eq!(e.to_string(), "option `max_groupings` = 0: must be at least 1");
    /// assert_eq!(e.describe("--max-groupings"), "option `--max-groupings` = 0: must be at least 1");
    /// let m = OptionError::missing("axis", "3D points need an axis");
    /// assert_eq!(m.describe("--axis x,y"), "3D points need an axis (--axis x,y)");
    /// ```
    pub fn describe(&self, option: &str) -> String {
        match &self.value {
            Some(v) => format!("option `{option}` = {v}: {}", self.reason),
            None => format!("{} ({option})", self.reason),
        }
    }
}

impl std::fmt::Display for OptionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.describe(self.name))
    }
}

impl std::error::Error for OptionError {}

/// A vertex/face list that is not a closed oriented polyhedron, and where it was read.
///
/// # Examples
/// ```
/// use symcore::{Error, Format, PolyhedronError, read_polyhedron};
/// // A tetrahedron with its last face missing: the surface is open.
/// let open = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n";
/// let Err(Error::Mesh(e)) = read_polyhedron(open, Format::Obj) else { panic!() };
/// assert_eq!((e.format, e.position.line), ("obj", 5));
/// assert!(matches!(e.error, PolyhedronError::OpenEdge { face: 0, .. }));
/// assert!(e.to_string().starts_with("obj input, line 5: open edge"), "{e}");
/// ```
#[derive(Clone, Debug, PartialEq, Error)]
pub struct MeshError {
    /// Format name (`obj`, `off`); empty for a mesh built in code ([`crate::Polyhedron::new`]).
    pub format: &'static str,
    /// The line of the face (or vertex) concerned; line 0 when not read from a file or when
    /// the error is about no face or vertex.
    pub position: Position,
    /// What is wrong.
    #[source]
    pub error: crate::polyhedron::PolyhedronError,
}

impl std::fmt::Display for MeshError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (self.format, self.position.line) {
            ("", _) => write!(f, "{}", self.error),
            (format, 0) => write!(f, "{format} input: {}", self.error),
            (format, _) => write!(f, "{format} input, {}: {}", self.position, self.error),
        }
    }
}

/// Any symcore error. Every variant keeps the typed error it comes from; limits reached by
/// long computations are statuses in results, never errors.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// Unreadable input.
    #[error(transparent)]
    Format(#[from] FormatError),
    /// Invalid geometry.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A mesh that is not a closed oriented polyhedron (open or non-manifold edge, flipped
    /// or degenerate face, …), with the file line where it was read from one.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// Invalid or missing option (also the option errors of the solver and the renderer).
    #[error(transparent)]
    Option(#[from] OptionError),
    /// Invalid optimisation problem data (dimension mismatch, non-finite, not PSD).
    #[error(transparent)]
    Miqp(crate::miqp::MiqpError),
    /// A picture could not be drawn (malformed scene, allocation or encoding failure).
    #[error(transparent)]
    Render(crate::render::RenderError),
}

/// The renderer's option errors are [`Error::Option`], like every other option error.
impl From<crate::render::RenderError> for Error {
    fn from(e: crate::render::RenderError) -> Self {
        match e {
            crate::render::RenderError::Option(o) => Error::Option(o),
            other => Error::Render(other),
        }
    }
}

/// A mesh built in code ([`crate::Polyhedron::new`]): no file position.
impl From<crate::polyhedron::PolyhedronError> for Error {
    fn from(error: crate::polyhedron::PolyhedronError) -> Self {
        Error::Mesh(MeshError {
            format: "",
            position: Position::default(),
            error,
        })
    }
}

/// Result alias.
pub type Result<T, E = Error> = std::result::Result<T, E>;
