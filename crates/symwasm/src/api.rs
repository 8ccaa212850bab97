//! The browser API as plain Rust: text in, serialisable values out, typed errors.
//!
//! Everything the wasm bindings in the crate root export goes through one function here, so
//! the logic can be tested natively (`cargo test -p symwasm`) and stays identical to what the
//! `sym` CLI does with the same input: both read the text with [`symcore::read_input`] (one
//! input path: what the text holds, and its validation), call the same entry points and build
//! the same reports ([`symcore::ExactReport`], [`symcore::ApproxReport`],
//! [`symcore::ShapeInfo`]). Options are the engines' own option structs, deserialized.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Deserializer, Serialize};
use serde_json::{Map, Value};
use symcore::render::{self, RenderOptions, ShapeScene};
use symcore::{
    ApproxOptions, ApproxReport, Error, ExactOptions, ExactReport, Format, Input, InputSummary,
    OptionError, PointCloud, ReadAs, Report, Shape, ShapeInfo, ValidationWarning,
};

/// `input.path` of reports made in the browser: there is no file.
pub const NO_PATH: &str = "";

/// The crate version (the same as `sym --version`).
pub fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// Parses a format name as the CLI's `--from/--to` spell it (`obj`, `txt`, ...).
///
/// # Errors
/// [`symcore::FormatErrorKind::UnknownFormat`] for a name no reader knows.
pub fn format(name: &str) -> Result<Format, Error> {
    Ok(Format::from_name(name)?)
}

/// Reads and validates a shape, as the CLI's loader does.
///
/// # Errors
/// A [`symcore::FormatError`] for unreadable text, a [`symcore::GeometryError`] for
/// unusable geometry.
pub fn load_shape(text: &str, format_name: &str) -> Result<(Shape, Vec<ValidationWarning>), Error> {
    match symcore::read_input(text, format(format_name)?, ReadAs::Shape)? {
        Input::Shape { document, warnings } => Ok((document.shape, warnings)),
        Input::Polyhedron { .. } | Input::Points { .. } => kind_mismatch(),
    }
}

/// The input kind [`symcore::read_input`] never gives for what was asked (a shape for
/// [`ReadAs::Points`], points for [`ReadAs::Shape`]): an error, not a panic, all the same.
fn kind_mismatch<T>() -> Result<T, Error> {
    Err(OptionError::new("input", "", "read as the other kind").into())
}

/// `sym convert`: reads `text` as `from`, validates it, writes it as `to` ([`symcore::convert`]:
/// a text that holds points rather than a shape is converted as a point set).
///
/// # Errors
/// As [`load_shape`], plus an unknown `to` format or one that cannot hold the points.
///
/// # Examples
/// ```
/// let obj = symwasm::api::convert("0 0\n1 0\n0 1\n", "txt", "obj").unwrap();
/// assert!(obj.contains("f 1 2 3"));
/// let back = symwasm::api::convert(&obj, "obj", "txt").unwrap();
/// assert_eq!(back.lines().filter(|l| !l.is_empty()).count(), 3);
/// ```
pub fn convert(text: &str, from: &str, to: &str) -> Result<String, Error> {
    let to = format(to)?;
    Ok(symcore::convert(text, format(from)?, to, false)?.text)
}

/// `sym info --json`: the same report, with an empty `input.path`.
///
/// # Errors
/// As [`load_shape`].
///
/// # Examples
/// ```
/// let r = symwasm::api::info("0 0\n2 0\n2 2\n0 2\n", "txt").unwrap();
/// assert_eq!(r.input.edges, 4);
/// assert_eq!(r.results.area, 4.0);
/// ```
pub fn info(text: &str, format_name: &str) -> Result<Report<ShapeInfo>, Error> {
    let (shape, warnings) = load_shape(text, format_name)?;
    let info = ShapeInfo::of(&shape, &warnings);
    let input = InputSummary::of_shape(NO_PATH, format(format_name)?.name(), &shape);
    Ok(Report::new("info", input, info))
}

/// The validated shape itself, for drawing: `{rings: [{points: [[x, y], ...], closed}]}`.
///
/// # Errors
/// As [`load_shape`].
pub fn parse_shape(text: &str, format_name: &str) -> Result<Shape, Error> {
    Ok(load_shape(text, format_name)?.0)
}

/// A point set (2D or 3D) for drawing and detection: `{dim, points: [[x, y, z], ...]}`, its
/// coordinates checked as every input's are.
///
/// # Errors
/// A [`symcore::FormatError`] for unreadable text or an unknown format, a
/// [`symcore::GeometryError`] for a non-finite or too large coordinate.
pub fn parse_points(text: &str, format_name: &str) -> Result<PointCloud, Error> {
    match symcore::read_input(text, format(format_name)?, ReadAs::Points)? {
        Input::Points { cloud, .. } => Ok(cloud),
        Input::Shape { .. } | Input::Polyhedron { .. } => kind_mismatch(),
    }
}

/// Writes a shape given as JSON (the form [`parse_shape`] returns) in format `to`, after
/// validating it like any other input.
///
/// # Errors
/// An [`OptionError`] named `shape` when the JSON is not a shape; otherwise as [`load_shape`].
pub fn write_shape(shape_json: &str, to: &str) -> Result<String, Error> {
    let to = format(to)?;
    let shape: Shape = serde_json::from_str(shape_json)
        .map_err(|e| OptionError::new("shape", abbreviate(shape_json), e.to_string()))?;
    let (shape, _) = symcore::validate(&shape)?;
    Ok(symcore::write_shape(&shape, to))
}

/// Parses a JS options object (already `JSON.stringify`-ed; `undefined` arrives as an empty
/// string) into `T`, whose serde attributes give the defaults and reject unknown keys.
///
/// Keys are the Rust field names; the JS spelling in camelCase is accepted too (`maxGroupings`
/// is `max_groupings`, `timeLimitS` is `time_limit_s`): one rule for every option, no table.
///
/// # Errors
/// An [`OptionError`] named `options` that quotes serde's message (which names the field).
pub fn parse_options<T: DeserializeOwned + Default>(json: &str) -> Result<T, Error> {
    let trimmed = json.trim();
    if trimmed.is_empty() || trimmed == "null" {
        return Ok(T::default());
    }
    let bad = |e: serde_json::Error| -> Error {
        OptionError::new("options", abbreviate(trimmed), e.to_string()).into()
    };
    let value = match serde_json::from_str(trimmed).map_err(bad)? {
        Value::Object(map) => {
            Value::Object(map.into_iter().map(|(k, v)| (snake_case(&k), v)).collect())
        }
        other => other,
    };
    serde_json::from_value(value).map_err(bad)
}

/// A JS key as the Rust field spells it: `maxGroupings` → `max_groupings` (snake_case keys
/// stay as they are).
fn snake_case(key: &str) -> String {
    let mut out = String::with_capacity(key.len() + 4);
    for c in key.chars() {
        if c.is_ascii_uppercase() {
            out.push('_');
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

/// An options object split into the keys the adapter reads itself (`K`) and the engine's.
#[derive(Deserialize)]
struct Split<K> {
    #[serde(flatten)]
    own: K,
    #[serde(flatten)]
    engine: Map<String, Value>,
}

/// The keys of [`DetectOptions`] and [`RenderOpts`] that are not the engine's.
#[derive(Default, Deserialize)]
#[serde(default)]
struct DetectKeys {
    mode: DetectMode,
    points: bool,
}

/// See [`DetectKeys`].
#[derive(Default, Deserialize)]
#[serde(default)]
struct SceneKeys {
    vertices: bool,
    labels: bool,
}

impl<K> Split<K> {
    /// The engine's options `T` from the other keys.
    fn engine<T: DeserializeOwned, E: serde::de::Error>(self) -> Result<T, E> {
        serde_json::from_value(Value::Object(self.engine)).map_err(E::custom)
    }
}

/// Serialises a result for the JS side (which `JSON.parse`s it: f64 survive exactly, since
/// serde_json prints the shortest round-trip form).
///
/// # Errors
/// An [`OptionError`] named `output` if serialisation fails (only non-string map keys can
/// make it fail; none of our types has them).
pub fn to_json<T: Serialize>(value: &T) -> Result<String, Error> {
    serde_json::to_string(value).map_err(|e| OptionError::new("output", "", e.to_string()).into())
}

/// Options of [`symmetrize`]: the flags of `sym symmetrize` (keys in camelCase or
/// snake_case, see [`parse_options`]), with its defaults (those of
/// [`symcore::SymmetrizeOptions`], or of its `paper()` with `paper`).
///
/// Mapped to the engine's settings field by field until `SymmetrizeOptions` itself is what the page sends (then
/// this struct goes, as [`DetectOptions`] holds the engines' own options).
///
/// - `lambda`: number (default 300);
/// - `axis`: `"sweep"` (default), `"y"`, an angle in degrees, two points `[x1, y1, x2, y2]` (as
///   the CLI's `--axis x1,y1,x2,y2`) or `{point: [x, y], direction: [dx, dy]}`;
/// - `step`: sweep step in degrees (default 10);
/// - `hv`: H/V constraints within this many degrees, `true` for 10, `false`/absent for off;
/// - `residual`: `"unbiased"` (default) or `"paper"`;
/// - `maxMove` (no vertex moves farther, input units), `allowInvalid` (accept an invalid
///   polygon as output), `keepContracted` (keep contracted edges as zero-length edges);
/// - `timeLimit` (seconds; default [`symcore::SINGLE_TIME_LIMIT_S`], as the CLI), `nodeLimit`,
///   `paper`, `noRefine`, `strict`,
///   `allAngles` (prove every swept angle, as `--all-angles`);
/// - `group`: `"D1"` (default), `"Ck"`, `"Dk"` or `"auto"`, as `--group`.
#[derive(Clone, Debug, Default, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SymmetrizeOptions {
    /// λ of Eq. 8.
    pub lambda: Option<f64>,
    /// Which axes to try (see the type docs).
    pub axis: Option<serde_json::Value>,
    /// Sweep step in degrees.
    pub step: Option<f64>,
    /// H/V constraint angle, `true` (10°) or `false`.
    pub hv: Option<serde_json::Value>,
    /// Wall-clock limit in seconds.
    pub time_limit: Option<f64>,
    /// Branch-and-bound node limit per axis.
    pub node_limit: Option<u64>,
    /// The paper's exact setting.
    pub paper: bool,
    /// Ranking of swept angles: `unbiased` or `paper`.
    pub residual: Option<String>,
    /// Do not refine the swept axis continuously.
    pub no_refine: bool,
    /// Return the input if the output self-intersects.
    pub strict: bool,
    /// No vertex moves farther than this (input units).
    pub max_move: Option<f64>,
    /// Accept an invalid polygon as output.
    pub allow_invalid: bool,
    /// Keep edges contracted to a point (as zero-length edges).
    pub keep_contracted: bool,
    /// Prove every swept angle optimal (`--all-angles`).
    pub all_angles: bool,
    /// The output's symmetry group (`--group`).
    pub group: Option<String>,
}

fn option_error(name: &'static str, value: impl std::fmt::Display, why: &str) -> Error {
    OptionError::new(name, value.to_string(), why.to_string()).into()
}

/// The H/V angle `hv: true` stands for.
pub const DEFAULT_HV_DEG: f64 = 10.0;

impl SymmetrizeOptions {
    /// The engine's settings, checked.
    ///
    /// # Errors
    /// An [`OptionError`] naming the option.
    pub fn settings(&self) -> Result<symcore::SymmetrizeOptions, Error> {
        use serde_json::Value;
        use symcore::{AxisMode, Residual, SymmetrizeOptions as Options};
        let mut s = if self.paper {
            Options::paper()
        } else {
            Options::default()
        };
        if let Some(l) = self.lambda {
            s.lambda = l;
        }
        if let Some(st) = self.step {
            s.step_deg = st;
        }
        // The CLI's default limit for one shape, so that nothing hangs the page either.
        s.time_limit_s = Some(self.time_limit.unwrap_or(symcore::SINGLE_TIME_LIMIT_S));
        if let Some(n) = self.node_limit {
            s.node_limit = n;
        }
        if self.no_refine {
            s.refine = false;
        }
        if self.all_angles {
            s.all_angles = true;
        }
        s.residual = match self
            .residual
            .as_deref()
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            None => s.residual,
            Some("unbiased") => Residual::Unbiased,
            Some("paper") => Residual::Paper,
            Some(other) => return Err(option_error("residual", other, "use unbiased or paper")),
        };
        if let Some(g) = &self.group {
            s.group = g.parse()?;
        }
        s.strict = self.strict;
        s.keep_contracted = self.keep_contracted;
        s.max_move = self.max_move;
        s.allow_invalid = self.allow_invalid;
        s.hv_deg = match &self.hv {
            None | Some(Value::Null) | Some(Value::Bool(false)) => None,
            Some(Value::Bool(true)) => Some(DEFAULT_HV_DEG),
            Some(Value::Number(n)) => n.as_f64(),
            Some(other) => {
                return Err(option_error(
                    "hv",
                    other,
                    "use a number of degrees, true or false",
                ));
            }
        };
        let bad_axis = |v: &Value| {
            option_error(
                "axis",
                v,
                "use \"sweep\", \"y\", an angle in degrees, [x1, y1, x2, y2] or {point: [x, y], direction: [dx, dy]}",
            )
        };
        s.axis = match &self.axis {
            None | Some(Value::Null) => AxisMode::Sweep,
            Some(Value::String(m)) if m.eq_ignore_ascii_case("sweep") => AxisMode::Sweep,
            Some(Value::String(m)) if m.eq_ignore_ascii_case("y") => AxisMode::Y,
            Some(Value::Number(n)) => AxisMode::Angle {
                angle_deg: n.as_f64().unwrap_or(f64::NAN),
            },
            Some(v @ Value::Array(a)) => {
                let n: Option<Vec<f64>> = a.iter().map(Value::as_f64).collect();
                match n.as_deref() {
                    Some(&[x1, y1, x2, y2]) => AxisMode::Line {
                        point: [x1, y1],
                        direction: [x2 - x1, y2 - y1],
                    },
                    _ => return Err(bad_axis(v)),
                }
            }
            Some(v @ Value::Object(o)) => {
                let pair = |key: &str| -> Option<[f64; 2]> {
                    let a = o.get(key)?.as_array()?;
                    match a.as_slice() {
                        [x, y] => Some([x.as_f64()?, y.as_f64()?]),
                        _ => None,
                    }
                };
                if o.keys().any(|k| k != "point" && k != "direction") {
                    return Err(bad_axis(v));
                }
                match (pair("point"), pair("direction")) {
                    (Some(point), Some(direction)) => AxisMode::Line { point, direction },
                    _ => return Err(bad_axis(v)),
                }
            }
            Some(v) => return Err(bad_axis(v)),
        };
        s.validate()?;
        Ok(s)
    }
}

/// The report of [`symmetrize`] plus the symmetrized shape (`output`, in the form
/// [`parse_shape`] returns), which the CLI writes to a file instead.
#[derive(Clone, Debug, Serialize)]
pub struct SymmetrizeResults {
    /// The engine's report.
    #[serde(flatten)]
    pub report: symcore::SymmetrizeReport,
    /// The symmetrized shape.
    pub output: Shape,
}

/// `sym symmetrize --report -`: the report, with the symmetrized shape as `output`.
///
/// # Errors
/// As [`load_shape`], plus an [`OptionError`] for a bad option. Time and node limits are
/// statuses in the report, not errors.
///
/// # Examples
/// ```
/// let kite = "0 -2\n1.05 0\n0 1\n-1 0.02\n";
/// let o = symwasm::api::SymmetrizeOptions::default();
/// let r = symwasm::api::symmetrize(kite, "txt", &o).unwrap();
/// assert_eq!(r.results.report.pairs, vec![[0, 3], [1, 2]]);
/// assert_eq!(r.results.output.vertex_count(), 4);
/// ```
pub fn symmetrize(
    text: &str,
    format_name: &str,
    opts: &SymmetrizeOptions,
) -> Result<Report<SymmetrizeResults>, Error> {
    let settings = opts.settings()?;
    let fmt = format(format_name)?;
    let (shape, _) = load_shape(text, format_name)?;
    let out = symcore::symmetrize(&shape, &settings)?;
    let input = InputSummary::of_shape(NO_PATH, fmt.name(), &shape);
    let results = SymmetrizeResults {
        report: out.report,
        output: out.shape,
    };
    Ok(Report::new("symmetrize", input, results))
}

/// Detection mode, as the CLI's `--exact` / `--approx`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DetectMode {
    /// Exact detection (Wolter et al.), the default.
    #[default]
    Exact,
    /// Approximate detection (Mills et al.).
    Approx,
}

/// Options of [`detect`]: `mode` (`"exact"`, the default, or `"approx"`), `points` (read a
/// shape's vertices as a point set, as `--points`), and the chosen engine's own options
/// ([`ExactOptions`]: `eps`, `axis` `[px, py, pz, dx, dy, dz]`, `angleTolDeg`, ...;
/// [`ApproxOptions`]: `eps`, `maxGroupings`, `timeLimitS`, ...). A key the engine does not
/// have is an error.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DetectOptions {
    /// Which detector.
    pub mode: DetectMode,
    /// Analyse a shape's vertices as a point set.
    pub points: bool,
    /// The exact detector's options (mode `exact`).
    pub exact: ExactOptions,
    /// The approximate detector's options (mode `approx`).
    pub approx: ApproxOptions,
}

impl<'de> Deserialize<'de> for DetectOptions {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let split = Split::<DetectKeys>::deserialize(d)?;
        let mut opts = DetectOptions::default();
        (opts.mode, opts.points) = (split.own.mode, split.own.points);
        match opts.mode {
            DetectMode::Exact => opts.exact = split.engine()?,
            DetectMode::Approx => opts.approx = split.engine()?,
        }
        Ok(opts)
    }
}

/// The results of [`detect`], by mode.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum DetectResults {
    /// Exact detection.
    Exact(Box<ExactReport>),
    /// Approximate detection.
    Approx(ApproxReport),
}

/// `sym detect --json`: exact or approximate symmetry of a shape, a polyhedron or a point set.
/// What the text is read as is symcore's rule ([`ExactOptions::read_as`]: an OBJ or OFF whose
/// faces are in space is a polyhedron; or the points with `points` or in mode `approx`), and
/// which exact algorithm runs is [`symcore::detect_exact`]'s: a polyhedron or a 3D point set
/// without `axis` gets its whole point group (`Oh`, `D5d`, …; JSON with `axes`,
/// `mirror_planes`, `inversion`, `rotoreflections`).
///
/// # Errors
/// Format, geometry and mesh errors of the input, an [`OptionError`] for a bad option, the
/// engines' typed errors.
///
/// # Examples
/// ```
/// let o = symwasm::api::DetectOptions::default();
/// let r = symwasm::api::detect("0 0\n2 0\n2 1\n0 1\n", "txt", &o).unwrap();
/// let json = serde_json::to_value(&r).unwrap();
/// assert_eq!(json["group"]["name"], "D2");
/// assert_eq!(json["mode"], "exact");
/// // The corners of a cube, without an axis: the whole group.
/// let cube = "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n";
/// let json = serde_json::to_value(&symwasm::api::detect(cube, "txt", &o).unwrap()).unwrap();
/// assert_eq!((json["group"]["name"].as_str(), json["algorithm"].as_str()), (Some("Oh"), Some("points3d")));
/// ```
pub fn detect(
    text: &str,
    format_name: &str,
    opts: &DetectOptions,
) -> Result<Report<DetectResults>, Error> {
    let fmt = format(format_name)?;
    let (input, results) = match opts.mode {
        DetectMode::Approx => {
            opts.approx.validate()?;
            let input = symcore::read_input(text, fmt, ReadAs::Points)?;
            let Input::Points { cloud, .. } = &input else {
                return kind_mismatch();
            };
            let result = symcore::detect_approx(cloud, &opts.approx)?;
            let summary = input.summary(NO_PATH, fmt);
            (summary, DetectResults::Approx(result.into()))
        }
        DetectMode::Exact => {
            opts.exact.validate()?;
            let read_as = if opts.points {
                ReadAs::Points
            } else {
                opts.exact.read_as()
            };
            let input = symcore::read_input(text, fmt, read_as)?;
            let report = symcore::detect_exact(&input, &opts.exact)?;
            (
                input.summary(NO_PATH, fmt),
                DetectResults::Exact(Box::new(report)),
            )
        }
    };
    Ok(Report::new("detect", input, results))
}

/// Options of [`render_svg`] / [`render_png`]: the picture's [`RenderOptions`] (`width`,
/// `height`, `margin`, `background` (`#rrggbb`, `white`, `black` or `none`), `lineWidth`,
/// ...) and what the shape scene shows: `vertices` (a dot on every vertex) and `labels` (the
/// global edge ids), as `sym render --vertices --labels`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RenderOpts {
    /// Size and pens.
    pub options: RenderOptions,
    /// Draw a dot on every vertex.
    pub vertices: bool,
    /// Write the global edge id next to every edge.
    pub labels: bool,
}

impl<'de> Deserialize<'de> for RenderOpts {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let split = Split::<SceneKeys>::deserialize(d)?;
        let (vertices, labels) = (split.own.vertices, split.own.labels);
        Ok(RenderOpts {
            options: split.engine()?,
            vertices,
            labels,
        })
    }
}

fn render_setup(text: &str, format_name: &str, opts: &RenderOpts) -> Result<ShapeScene, Error> {
    opts.options.validate()?;
    let (shape, _) = load_shape(text, format_name)?;
    Ok(ShapeScene {
        shape,
        show_vertices: opts.vertices,
        show_labels: opts.labels,
    })
}

/// `sym render -o out.svg`: the shape as SVG text.
///
/// # Errors
/// As [`load_shape`], plus an [`OptionError`] for a bad size, margin or background.
///
/// # Examples
/// ```
/// let o = symwasm::api::RenderOpts::default();
/// let svg = symwasm::api::render_svg("0 0\n1 0\n0 1\n", "txt", &o).unwrap();
/// assert!(svg.contains("<svg"));
/// ```
pub fn render_svg(text: &str, format_name: &str, opts: &RenderOpts) -> Result<String, Error> {
    let scene = render_setup(text, format_name, opts)?;
    Ok(render::shape_svg(&scene, &opts.options)?)
}

/// `sym render -o out.png`: the shape as PNG bytes.
///
/// # Errors
/// As [`render_svg`], plus a [`symcore::Error::Render`] if the raster cannot be allocated.
pub fn render_png(text: &str, format_name: &str, opts: &RenderOpts) -> Result<Vec<u8>, Error> {
    let scene = render_setup(text, format_name, opts)?;
    Ok(render::shape_png(&scene, &opts.options)?)
}

/// First 60 characters of a value, for error messages.
fn abbreviate(s: &str) -> String {
    let mut out: String = s.chars().take(60).collect();
    if out.len() < s.len() {
        out.push('…');
    }
    out
}

/// A Rust field name as the JS key spells it: `max_groupings` → `maxGroupings`.
fn camel_case(field: &str) -> String {
    let mut out = String::with_capacity(field.len());
    let mut upper = false;
    for c in field.chars() {
        if c == '_' {
            upper = true;
        } else if upper {
            out.extend(c.to_uppercase());
            upper = false;
        } else {
            out.push(c);
        }
    }
    out
}

/// The JS `Error.name` and a machine-readable kind for each error, so the page can tell a
/// bad file from a bad option without parsing messages.
pub fn error_kind(e: &Error) -> (&'static str, String) {
    match e {
        Error::Format(f) => ("FormatError", f.kind.name().to_ascii_lowercase()),
        Error::Geometry(g) => ("GeometryError", g.kind_name().to_ascii_lowercase()),
        Error::Mesh(m) => ("MeshError", m.error.kind_name().to_ascii_lowercase()),
        Error::Option(o) => ("OptionError", camel_case(o.name)),
        Error::Miqp(_) => ("MiqpError", "problem".to_string()),
        Error::Render(r) => ("RenderError", r.kind_name().to_ascii_lowercase()),
        _ => ("SymError", "other".to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn info_matches_the_geometry_of_a_square_with_a_hole() {
        let text = "0 0\n4 0\n4 4\n0 4\n\n1 1\n1 2\n2 2\n2 1\n";
        let r = info(text, "txt").unwrap();
        assert_eq!(r.input.rings, 2);
        assert_eq!(r.input.vertices, 8);
        assert_eq!(r.results.area, 15.0);
        assert_eq!(r.command, "info");
        assert_eq!(r.input.path, NO_PATH);
        assert!(r.results.ring_details[1].hole);
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let e = info("0 0\n1 x\n", "txt").unwrap_err();
        assert_eq!(error_kind(&e).0, "FormatError");
        assert_eq!(error_kind(&e).1, "badnumber");
        assert!(e.to_string().contains("line 2"), "{e}");
        let e = info("0 0\n1 0\n", "txt").unwrap_err();
        assert_eq!(error_kind(&e), ("GeometryError", "toofewvertices".into()));
        let e = info("0 0\n1 0\n0 1\n", "nope").unwrap_err();
        assert_eq!(error_kind(&e).1, "unknownformat");
        let e = convert("0 0\n1 0\n0 1\n", "txt", "nope").unwrap_err();
        assert_eq!(error_kind(&e).0, "FormatError");
        let e = write_shape("{\"rings\": 3}", "obj").unwrap_err();
        assert_eq!(error_kind(&e), ("OptionError", "shape".into()));
    }

    #[test]
    fn polyhedra_get_their_point_group_and_mesh_errors_their_kind() {
        let o: DetectOptions = parse_options("").unwrap();
        let off =
            "OFF\n4 4 6\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
        let json = serde_json::to_value(detect(off, "off", &o).unwrap()).unwrap();
        assert_eq!(json["algorithm"], "polyhedron");
        assert_eq!(
            (
                json["group"]["name"].as_str(),
                json["group"]["order"].as_u64()
            ),
            (Some("Td"), Some(24))
        );
        assert_eq!(json["mirror_planes"].as_array().unwrap().len(), 6);
        // The last face missing: an open surface, named by kind and line.
        let open = off.replace("4 4 6", "4 3 6").replace("3 1 3 2\n", "");
        let e = detect(&open, "off", &o).unwrap_err();
        assert_eq!(error_kind(&e), ("MeshError", "openedge".into()));
        assert!(e.to_string().contains("line "), "{e}");
    }

    #[test]
    fn shape_json_round_trips_through_write_shape() {
        let text = "0 0\n3 0\n3 1.5\n0.1 2.7\n";
        let shape = parse_shape(text, "txt").unwrap();
        let json = to_json(&shape).unwrap();
        let out = write_shape(&json, "txt").unwrap();
        assert_eq!(parse_shape(&out, "txt").unwrap(), shape);
        assert_eq!(convert(text, "txt", "txt").unwrap(), out);
    }

    #[derive(serde::Deserialize, Default, Debug, PartialEq)]
    #[serde(default, deny_unknown_fields)]
    struct Opts {
        time_limit: Option<f64>,
        step_deg: f64,
    }

    #[test]
    fn options_default_when_absent_and_reject_unknown_keys() {
        assert_eq!(parse_options::<Opts>("").unwrap(), Opts::default());
        assert_eq!(parse_options::<Opts>("null").unwrap(), Opts::default());
        let o: Opts = parse_options(r#"{"timeLimit": 2.5}"#).unwrap();
        assert_eq!(o.time_limit, Some(2.5));
        let o: Opts = parse_options(r#"{"step_deg": 3}"#).unwrap();
        assert_eq!(o.step_deg, 3.0);
        let e = parse_options::<Opts>(r#"{"lamda": 3}"#).unwrap_err();
        assert_eq!(error_kind(&e), ("OptionError", "options".into()));
        assert!(e.to_string().contains("lamda"), "{e}");
    }

    #[test]
    fn detect_and_render_options_are_the_engines_own() {
        let o: DetectOptions =
            parse_options(r#"{"mode": "approx", "maxGroupings": 3, "timeLimitS": 2}"#).unwrap();
        assert_eq!(o.mode, DetectMode::Approx);
        assert_eq!(
            o.approx,
            ApproxOptions::default()
                .max_groupings(3)
                .time_limit_s(Some(2.0))
        );
        let o: DetectOptions =
            parse_options(r#"{"points": true, "axis": [0, 0, 0, 0, 0, 1]}"#).unwrap();
        assert!(o.points);
        assert_eq!(o.exact.axis, Some([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]));
        for bad in [
            r#"{"mode": "fuzzy"}"#,
            r#"{"maxGroupings": 3}"#,
            r#"{"mode": "approx", "axis": [0, 0, 0, 0, 0, 1]}"#,
            r#"{"axis": [1, 2]}"#,
        ] {
            let e = parse_options::<DetectOptions>(bad).unwrap_err();
            assert_eq!(error_kind(&e), ("OptionError", "options".into()), "{bad}");
        }
        let r: RenderOpts =
            parse_options(r#"{"width": 320, "background": "none", "vertices": true}"#).unwrap();
        assert_eq!(
            (r.options.width, r.options.background, r.vertices),
            (320, None, true)
        );
        assert!(parse_options::<RenderOpts>(r#"{"size": 3}"#).is_err());
        let e = render_svg(
            "0 0\n1 0\n0 1\n",
            "txt",
            &parse_options(r#"{"width": 0}"#).unwrap(),
        )
        .unwrap_err();
        assert_eq!(error_kind(&e), ("OptionError", "width".into()));
    }

    #[test]
    fn symmetrize_options_map_to_the_engine_settings() {
        use symcore::{AxisMode, Residual};
        let s = parse_options::<SymmetrizeOptions>("")
            .unwrap()
            .settings()
            .unwrap();
        // The engine's defaults, with the CLI's time limit for one shape.
        assert_eq!(
            s,
            symcore::SymmetrizeOptions::default().time_limit_s(Some(symcore::SINGLE_TIME_LIMIT_S))
        );
        let o: SymmetrizeOptions = parse_options(
            r#"{"lambda": 50, "axis": 30, "step": 5, "hv": true, "timeLimit": 2, "nodeLimit": 9}"#,
        )
        .unwrap();
        let s = o.settings().unwrap();
        assert_eq!(
            (s.lambda, s.step_deg, s.hv_deg),
            (50.0, 5.0, Some(DEFAULT_HV_DEG))
        );
        assert_eq!(s.axis, AxisMode::Angle { angle_deg: 30.0 });
        assert_eq!((s.time_limit_s, s.node_limit), (Some(2.0), 9));
        let y: SymmetrizeOptions = parse_options(r#"{"axis": "Y", "hv": false}"#).unwrap();
        assert_eq!(y.settings().unwrap().axis, AxisMode::Y);
        let line: SymmetrizeOptions =
            parse_options(r#"{"axis": {"point": [1, 2], "direction": [0, 1]}}"#).unwrap();
        assert_eq!(
            line.settings().unwrap().axis,
            AxisMode::Line {
                point: [1.0, 2.0],
                direction: [0.0, 1.0]
            }
        );
        let two: SymmetrizeOptions = parse_options(r#"{"axis": [1, 2, 1, 5]}"#).unwrap();
        assert_eq!(
            two.settings().unwrap().axis,
            AxisMode::Line {
                point: [1.0, 2.0],
                direction: [0.0, 3.0]
            }
        );
        let r: SymmetrizeOptions =
            parse_options(r#"{"residual": "paper", "noRefine": true}"#).unwrap();
        let rs = r.settings().unwrap();
        assert_eq!((rs.residual, rs.refine), (Residual::Paper, false));
        let all: SymmetrizeOptions = parse_options(r#"{"allAngles": true}"#).unwrap();
        assert!(all.settings().unwrap().all_angles);
        assert!(!SymmetrizeOptions::default().settings().unwrap().all_angles);
        let paper: SymmetrizeOptions = parse_options(r#"{"paper": true}"#).unwrap();
        assert_eq!(
            paper.settings().unwrap(),
            symcore::SymmetrizeOptions::paper().time_limit_s(Some(symcore::SINGLE_TIME_LIMIT_S))
        );
        for bad in [
            r#"{"axis": "x"}"#,
            r#"{"axis": {"point": [0, 0]}}"#,
            r#"{"axis": {"point": [0, 0], "direction": [1, 0], "up": 1}}"#,
            r#"{"axis": [0, 1]}"#,
            r#"{"axis": [0, 0, 0, 0]}"#,
            r#"{"residual": "best"}"#,
            r#"{"hv": "yes"}"#,
            r#"{"hv": 50}"#,
            r#"{"lambda": 0}"#,
            r#"{"step": 0}"#,
        ] {
            let o: SymmetrizeOptions = parse_options(bad).unwrap();
            let e = o.settings().unwrap_err();
            assert_eq!(error_kind(&e).0, "OptionError", "{bad}: {e}");
        }
        assert!(parse_options::<SymmetrizeOptions>(r#"{"lamda": 1}"#).is_err());
    }

    #[test]
    fn symmetrize_returns_the_report_and_the_output_shape() {
        let kite = "0 -2\n1.05 0\n0 1\n-1 0.02\n";
        let r = symmetrize(kite, "txt", &SymmetrizeOptions::default()).unwrap();
        assert_eq!(r.command, "symmetrize");
        assert_eq!(r.input.edges, 4);
        let json: serde_json::Value = serde_json::from_str(&to_json(&r).unwrap()).unwrap();
        assert_eq!(json["pairs"], serde_json::json!([[0, 3], [1, 2]]));
        assert_eq!(
            json["output"]["rings"][0]["points"]
                .as_array()
                .unwrap()
                .len(),
            4
        );
        assert!(json["symmetry_error"].as_f64().unwrap() < 1e-9);
    }
}
