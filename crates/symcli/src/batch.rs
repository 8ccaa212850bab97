//! Feature layers on the command line: a GeoJSON FeatureCollection, a GeoJSONSeq file
//! (streamed) or a GeoPackage table is a batch, one shape per feature.
//!
//! `sym symmetrize` symmetrizes each feature on its own, in parallel ([`symcore::symmetrize_features`]
//! over a bounded window of features, so a GeoJSONSeq or GeoPackage input is never held
//! whole), writes the features in input order with their `sym_*` properties, one NDJSON
//! report line per feature (`--report`), and exits with [`CliError::SomeFailed`] (code 7)
//! when any feature failed; `sym info` and `sym detect` print one result per feature.
//! `--as-one` reads the layer as one multi-ring shape instead (the single-shape path).
//! `sym convert` between layer formats copies features losslessly (points and bad
//! geometries included).

use crate::{CliError, Diag, io};
use clap::{Args, ValueEnum};
use std::io::{BufRead, BufReader, BufWriter, IsTerminal, Write};
use std::path::Path;
use symcore::{
    BatchOptions, CollectionWriter, CrsMode, Feature, FeatureCollection, FeatureGeometry, Format,
    GpkgReader, GpkgWriter, LayerInfo, SeqReader, SymmetrizeOptions,
};

/// Features per parallel window: enough to keep every core busy, few enough that memory
/// stays small on streamed inputs.
const WINDOW: usize = 2048;

/// `--crs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CrsArg {
    /// The file's CRS; GeoJSON without one is longitude/latitude when it fits (RFC 7946).
    Auto,
    /// Longitude/latitude degrees: solved in a local metric frame (moves in metres).
    Geographic,
    /// Planar coordinates (moves in input units).
    Planar,
}

/// The batch flags `symmetrize`, `info` and `detect` share.
#[derive(Debug, Args, Default)]
pub struct LayerArgs {
    /// Read a feature layer as one multi-ring shape (not one shape per feature).
    #[arg(long)]
    pub as_one: bool,
    /// GeoPackage input: the feature table to read (default: the first).
    #[arg(long)]
    pub layer: Option<String>,
}

/// The flags only `symmetrize` takes for batches.
#[derive(Debug, Args)]
pub struct BatchArgs {
    /// Batch and layer flags.
    #[command(flatten)]
    pub layer: LayerArgs,
    /// Batch output: keep the properties as they are (no `sym_*` properties).
    #[arg(long)]
    pub no_props: bool,
    /// How coordinates are read (batches).
    #[arg(long, value_enum, default_value = "auto")]
    pub crs: CrsArg,
}

/// The kinds of feature layer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LayerKind {
    /// A GeoJSON FeatureCollection.
    GeoJson,
    /// GeoJSONSeq, one feature a line.
    GeoJsonSeq,
    /// A GeoPackage feature table.
    GeoPackage,
}

impl LayerKind {
    /// The kind named by `--from/--to` or the extension, if it is a layer format.
    pub fn of(path: &str, explicit: Option<&str>) -> Option<LayerKind> {
        let name = match explicit {
            Some(n) => n.to_ascii_lowercase(),
            None => Path::new(path)
                .extension()
                .and_then(|e| e.to_str())
                .unwrap_or("")
                .to_ascii_lowercase(),
        };
        match name.as_str() {
            "gpkg" | "geopackage" => Some(LayerKind::GeoPackage),
            "geojsons" | "geojsonl" | "geojsonseq" => Some(LayerKind::GeoJsonSeq),
            "geojson" => Some(LayerKind::GeoJson),
            _ => None,
        }
    }

    fn name(self) -> &'static str {
        match self {
            LayerKind::GeoJson => "geojson",
            LayerKind::GeoJsonSeq => "geojsonseq",
            LayerKind::GeoPackage => "gpkg",
        }
    }
}

enum Features {
    Memory(std::vec::IntoIter<Feature>),
    Seq(SeqReader<Box<dyn BufRead>>),
    Gpkg(Box<GpkgReader>),
}

/// An open feature layer, read a window at a time.
pub struct Source {
    /// Its kind.
    pub kind: LayerKind,
    /// Name, CRS, columns.
    pub info: LayerInfo,
    /// Number of features, when known before reading (not for GeoJSONSeq).
    pub len: Option<u64>,
    /// The path given.
    pub path: String,
    features: Features,
}

impl Source {
    /// The next up to `n` features (empty at the end).
    pub fn next_chunk(&mut self, n: usize) -> Result<Vec<Feature>, CliError> {
        let mut v = Vec::with_capacity(n.min(4096));
        while v.len() < n {
            let next = match &mut self.features {
                Features::Memory(it) => it.next().map(Ok),
                Features::Seq(r) => r.next(),
                Features::Gpkg(r) => r.next(),
            };
            match next {
                Some(Ok(f)) => v.push(f),
                Some(Err(e)) => return Err(CliError::about(&self.path, e.into())),
                None => break,
            }
        }
        Ok(v)
    }

    /// Whether an undeclared CRS means WGS 84 (GeoJSON and GeoJSONSeq).
    pub fn rfc7946(&self) -> bool {
        self.kind != LayerKind::GeoPackage && self.info.crs.is_none()
    }

    /// Every remaining feature, as one collection.
    pub fn collect(mut self) -> Result<FeatureCollection, CliError> {
        let mut features = Vec::new();
        loop {
            let chunk = self.next_chunk(WINDOW)?;
            if chunk.is_empty() {
                break;
            }
            features.extend(chunk);
        }
        Ok(FeatureCollection {
            info: self.info,
            features,
        })
    }
}

/// An input: a feature layer (a batch), or a text for the single-shape path.
pub enum Opened {
    /// A layer, one shape per feature.
    Layer(Box<Source>),
    /// One shape (or point set): the text and its format.
    Text(String, Format),
}

/// Opens `path`: a GeoPackage or GeoJSONSeq file, or a GeoJSON FeatureCollection, is a
/// layer (with `as_one`, the layer as one GeoJSON text); anything else is text.
pub fn open(path: &str, from: Option<&str>, layer: &LayerArgs) -> Result<Opened, CliError> {
    let kind = LayerKind::of(path, from);
    let source = match kind {
        Some(LayerKind::GeoPackage) => {
            if path == "-" {
                return Err(CliError::Usage(
                    "a GeoPackage cannot be read from stdin: give its path".into(),
                ));
            }
            if !Path::new(path).exists() {
                return Err(CliError::Io(format!("{path}: no such file")));
            }
            let r = GpkgReader::open(Path::new(path), layer.layer.as_deref())
                .map_err(|e| CliError::about(path, e.into()))?;
            Source {
                kind: LayerKind::GeoPackage,
                info: r.info().clone(),
                len: Some(r.len()),
                path: path.into(),
                features: Features::Gpkg(Box::new(r)),
            }
        }
        Some(LayerKind::GeoJsonSeq) => {
            let input: Box<dyn BufRead> = if path == "-" {
                Box::new(BufReader::new(std::io::stdin()))
            } else {
                let f =
                    std::fs::File::open(path).map_err(|e| CliError::Io(format!("{path}: {e}")))?;
                Box::new(BufReader::new(f))
            };
            Source {
                kind: LayerKind::GeoJsonSeq,
                info: LayerInfo::default(),
                len: None,
                path: path.into(),
                features: Features::Seq(SeqReader::new(input)),
            }
        }
        _ => {
            let (text, format) = io::read_source(path, from)?;
            if format == Format::GeoJsonSeq {
                return open_seq_text(path, text, layer);
            }
            if format != Format::GeoJson || !symcore::is_feature_collection(&text) {
                return Ok(Opened::Text(text, format));
            }
            if layer.as_one {
                return Ok(Opened::Text(text, format));
            }
            let fc = symcore::read_feature_collection(&text)
                .map_err(|e| CliError::about(path, e.into()))?;
            Source {
                kind: LayerKind::GeoJson,
                info: fc.info,
                len: Some(fc.features.len() as u64),
                path: path.into(),
                features: Features::Memory(fc.features.into_iter()),
            }
        }
    };
    if layer.as_one {
        let fc = source.collect()?;
        return Ok(Opened::Text(
            symcore::write_feature_collection(&fc),
            Format::GeoJson,
        ));
    }
    Ok(Opened::Layer(Box::new(source)))
}

/// A GeoJSONSeq text that was sniffed on stdin.
fn open_seq_text(path: &str, text: String, layer: &LayerArgs) -> Result<Opened, CliError> {
    if layer.as_one {
        return Ok(Opened::Text(text, Format::GeoJsonSeq));
    }
    let input: Box<dyn BufRead> = Box::new(std::io::Cursor::new(text.into_bytes()));
    Ok(Opened::Layer(Box::new(Source {
        kind: LayerKind::GeoJsonSeq,
        info: LayerInfo::default(),
        len: None,
        path: path.into(),
        features: Features::Seq(SeqReader::new(input)),
    })))
}

/// A feature layer being written.
pub enum Sink<'a> {
    /// A FeatureCollection.
    GeoJson(CollectionWriter<Box<dyn Write + 'a>>),
    /// One feature a line.
    Seq(Box<dyn Write + 'a>),
    /// A GeoPackage table.
    Gpkg(Box<GpkgWriter>),
}

impl<'a> Sink<'a> {
    /// Creates the output `path` (`-` = `out`) of kind `kind` for a layer like `info`.
    pub fn create(
        path: &str,
        kind: LayerKind,
        info: &LayerInfo,
        out: &'a mut dyn Write,
    ) -> Result<Sink<'a>, CliError> {
        let io_err = |e: std::io::Error| CliError::Io(format!("{path}: {e}"));
        let writer = |out: &'a mut dyn Write| -> Result<Box<dyn Write + 'a>, CliError> {
            Ok(if path == "-" {
                Box::new(BufWriter::new(out))
            } else {
                Box::new(BufWriter::new(std::fs::File::create(path).map_err(io_err)?))
            })
        };
        Ok(match kind {
            LayerKind::GeoJson => {
                Sink::GeoJson(CollectionWriter::begin(writer(out)?, info).map_err(io_err)?)
            }
            LayerKind::GeoJsonSeq => Sink::Seq(writer(out)?),
            LayerKind::GeoPackage => {
                if path == "-" {
                    return Err(CliError::Usage(
                        "a GeoPackage cannot be written to stdout: give a path".into(),
                    ));
                }
                let mut info = info.clone();
                if info.name.is_empty() {
                    info.name = Path::new(path)
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .unwrap_or("features")
                        .to_string();
                }
                Sink::Gpkg(Box::new(
                    GpkgWriter::create(Path::new(path), &info)
                        .map_err(|e| CliError::Io(format!("{path}: {e}")))?,
                ))
            }
        })
    }

    /// Writes one feature.
    pub fn write(&mut self, f: &Feature) -> Result<(), CliError> {
        let io_err = |e: std::io::Error| CliError::Io(format!("output: {e}"));
        match self {
            Sink::GeoJson(w) => w.write(f).map_err(io_err),
            Sink::Seq(w) => symcore::write_seq_feature(w, f).map_err(io_err),
            Sink::Gpkg(w) => w.write(f).map_err(|e| CliError::Io(format!("output: {e}"))),
        }
    }

    /// Completes the file.
    pub fn finish(self) -> Result<(), CliError> {
        let io_err = |e: std::io::Error| CliError::Io(format!("output: {e}"));
        match self {
            Sink::GeoJson(w) => w.finish().map(drop).map_err(io_err),
            Sink::Seq(mut w) => w.flush().map_err(io_err),
            Sink::Gpkg(w) => w.finish().map_err(|e| CliError::Io(format!("output: {e}"))),
        }
    }
}

/// The output layer's info: the input's, with WGS 84 made explicit for a GeoJSON input
/// read as longitude/latitude (so a GeoPackage output says what the coordinates are).
fn output_info(source: &Source, crs: CrsArg) -> LayerInfo {
    let mut info = source.info.clone();
    if info.crs.is_none() && source.rfc7946() && crs != CrsArg::Planar {
        info.crs = Some(symcore::Crs::wgs84());
    }
    info
}

/// A progress bar on a terminal (none with `-q` or when stderr is no terminal).
pub fn progress(len: Option<u64>, what: &str, diag: Diag) -> Option<indicatif::ProgressBar> {
    if diag.quiet || !std::io::stderr().is_terminal() {
        return None;
    }
    let (bar, template) = match len {
        Some(n) => (
            indicatif::ProgressBar::new(n),
            "{msg} [{bar:30}] {pos}/{len} {per_sec} ETA {eta}",
        ),
        None => (
            indicatif::ProgressBar::new_spinner(),
            "{spinner} {msg} {pos} {per_sec} {elapsed}",
        ),
    };
    if let Ok(style) = indicatif::ProgressStyle::with_template(template) {
        bar.set_style(style);
    }
    bar.set_message(what.to_string());
    Some(bar)
}

/// Runs a batch `sym symmetrize`: every feature of `source` with `settings` (whose time
/// limit is per feature), written to `output` as `to` says.
#[allow(clippy::too_many_arguments)]
pub fn symmetrize(
    mut source: Source,
    settings: SymmetrizeOptions,
    batch: &BatchArgs,
    output: Option<&str>,
    to: Option<&str>,
    report: Option<&str>,
    diag: Diag,
    out: &mut dyn Write,
) -> Result<(), CliError> {
    let threads = settings.threads;
    let mut opts = BatchOptions::default();
    opts.symmetrize = settings;
    opts.crs_mode = match batch.crs {
        CrsArg::Auto => CrsMode::Auto,
        CrsArg::Geographic => CrsMode::Geographic,
        CrsArg::Planar => CrsMode::Planar,
    };
    opts.layer_crs = source.info.crs.clone();
    opts.rfc7946 = source.rfc7946();
    opts.threads = threads;
    opts.symmetrize.validate()?;
    let out_kind = match output {
        Some(p) => Some(LayerKind::of(p, to).ok_or_else(|| {
            CliError::Usage(format!(
                "{p}: a batch is written as geojson, geojsonseq (.geojsons) or gpkg; \
                 use --as-one for one shape"
            ))
        })?),
        None => None,
    };
    let stdout_busy = output == Some("-") || report == Some("-");
    let info = output_info(&source, batch.crs);
    // Reports go to a file, or to stdout when the features do not.
    let mut report_file: Option<Box<dyn Write>> = match report {
        Some("-") | None => None,
        Some(p) => Some(Box::new(BufWriter::new(
            std::fs::File::create(p).map_err(|e| CliError::Io(format!("{p}: {e}")))?,
        ))),
    };
    let mut report_lines: Vec<u8> = Vec::new();
    let mut counts: std::collections::BTreeMap<&'static str, usize> = Default::default();
    let mut failed = 0usize;
    let mut first_failure: Option<String> = None;
    let mut index = 0usize;
    let bar = progress(source.len, "symmetrize", diag);
    let fmt_name = source.kind.name();
    let path = source.path.clone();
    {
        let mut sink = match (output, out_kind) {
            (Some(p), Some(k)) => Some(Sink::create(p, k, &info, out)?),
            _ => None,
        };
        loop {
            let chunk = source.next_chunk(WINDOW)?;
            if chunk.is_empty() {
                break;
            }
            let outcomes = symcore::symmetrize_features(&chunk, &opts, &|| {
                if let Some(b) = &bar {
                    b.inc(1);
                }
            })?;
            for (f, o) in chunk.iter().zip(&outcomes) {
                *counts.entry(o.status.name()).or_default() += 1;
                if !o.status.is_success() {
                    failed += 1;
                    if first_failure.is_none() {
                        first_failure = Some(format!(
                            "feature {index}: {}: {}",
                            o.status,
                            o.error.as_deref().unwrap_or("")
                        ));
                    }
                    if diag.verbose > 0 {
                        diag.warn(format!(
                            "feature {index}: {}: {}",
                            o.status,
                            o.error.as_deref().unwrap_or("")
                        ));
                    }
                }
                if let Some(s) = &mut sink {
                    s.write(&o.apply(f, batch.no_props))?;
                }
                if report.is_some() {
                    let line = o.report_json(index, f.id.as_ref(), &path, fmt_name);
                    let w: &mut dyn Write = match &mut report_file {
                        Some(w) => w,
                        None => &mut report_lines,
                    };
                    serde_json::to_writer(&mut *w, &line)
                        .map_err(|e| CliError::Io(format!("report: {e}")))?;
                    w.write_all(b"\n")
                        .map_err(|e| CliError::Io(format!("report: {e}")))?;
                }
                index += 1;
            }
            if let Some(b) = &bar {
                b.set_position(index as u64);
            }
        }
        if let Some(s) = sink {
            s.finish()?;
        }
    }
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if let Some(mut w) = report_file {
        w.flush()
            .map_err(|e| CliError::Io(format!("report: {e}")))?;
    }
    if report == Some("-") {
        out.write_all(&report_lines)
            .map_err(|e| CliError::Io(format!("stdout: {e}")))?;
    }
    let tally: Vec<String> = counts.iter().map(|(k, v)| format!("{v} {k}")).collect();
    let line = format!("{index} features: {}", tally.join(", "));
    if !stdout_busy && !diag.quiet {
        writeln!(out, "{line}").map_err(|e| CliError::Io(format!("stdout: {e}")))?;
    } else {
        diag.info(&line);
    }
    if failed > 0 {
        return Err(CliError::SomeFailed(format!(
            "{failed} of {index} features were not symmetrized (input kept; see sym_status); first: {}",
            first_failure.unwrap_or_default()
        )));
    }
    Ok(())
}

/// What `sym info`/`sym detect` compute for one feature's shape: its JSON and its text.
pub type PerFeature<'a> = dyn Fn(&symcore::Input, &symcore::InputSummary) -> Result<(serde_json::Value, String), CliError>
    + 'a;

/// One line of `sym info`/`sym detect` per feature: the feature's shape, or why it has none.
pub fn per_feature(
    mut source: Source,
    command: &str,
    json: bool,
    out: &mut dyn Write,
    one: &PerFeature<'_>,
) -> Result<(), CliError> {
    let w = |r: std::io::Result<()>| r.map_err(|e| CliError::Io(format!("stdout: {e}")));
    let mut index = 0usize;
    let mut failed = 0usize;
    loop {
        let chunk = source.next_chunk(WINDOW)?;
        if chunk.is_empty() {
            break;
        }
        for f in &chunk {
            let id = f.id.clone();
            let label = match &id {
                Some(i) => format!("feature {index} (id {i})"),
                None => format!("feature {index}"),
            };
            let result = feature_input(&f.geometry).and_then(|input| {
                let summary = input.summary(&source.path, Format::GeoJson);
                let summary = symcore::InputSummary {
                    format: source.kind.name().into(),
                    ..summary
                };
                one(&input, &summary)
            });
            match result {
                Ok((mut v, text)) => {
                    if json {
                        if let Some(o) = v.as_object_mut() {
                            o.insert("feature".into(), index.into());
                            o.insert("id".into(), id.unwrap_or(serde_json::Value::Null));
                        }
                        w(writeln!(out, "{v}"))?;
                    } else {
                        w(write!(out, "{label}: {text}"))?;
                    }
                }
                Err(e) => {
                    failed += 1;
                    if json {
                        let v = serde_json::json!({
                            "schema_version": symcore::SCHEMA_VERSION, "tool": "sym",
                            "version": env!("CARGO_PKG_VERSION"), "command": command,
                            "feature": index, "id": id, "error": e.to_string(),
                            "exit_code": e.exit_code()
                        });
                        w(writeln!(out, "{v}"))?;
                    } else {
                        w(writeln!(out, "{label}: error: {e}"))?;
                    }
                }
            }
            index += 1;
        }
    }
    if failed > 0 {
        return Err(CliError::SomeFailed(format!(
            "{failed} of {index} features could not be read as shapes"
        )));
    }
    Ok(())
}

/// A feature's geometry as a validated shape input (or why not).
fn feature_input(g: &FeatureGeometry) -> Result<symcore::Input, CliError> {
    let g = match g {
        FeatureGeometry::Null => return Err(CliError::Geometry("no geometry (null)".into())),
        FeatureGeometry::Unreadable { error, .. } => {
            return Err(CliError::Input(error.to_string()));
        }
        FeatureGeometry::Geometry(g) => g,
    };
    let shape = g
        .to_shape()
        .map_err(|e| CliError::Geometry(e.to_string()))?;
    let (shape, warnings) = symcore::validate(&shape)?;
    Ok(symcore::Input::Shape {
        document: symcore::Document {
            shape,
            features: Vec::new(),
        },
        warnings,
    })
}

/// `sym convert` between layer formats (features copied as they are), or from a layer
/// to a text format / from a text to a layer. `None` when neither side is a layer file
/// that needs this path.
pub fn convert(
    input: &str,
    output: &str,
    from: Option<&str>,
    to: Option<&str>,
    layer: Option<&str>,
    diag: Diag,
    out: &mut dyn Write,
) -> Result<Option<()>, CliError> {
    let in_kind = LayerKind::of(input, from);
    let out_kind = LayerKind::of(output, to);
    let needed = in_kind == Some(LayerKind::GeoPackage)
        || out_kind == Some(LayerKind::GeoPackage)
        || (in_kind.is_some() && out_kind.is_some() && in_kind != out_kind);
    if !needed {
        return Ok(None);
    }
    let args = LayerArgs {
        as_one: false,
        layer: layer.map(str::to_string),
    };
    let mut source = match open(input, from, &args)? {
        Opened::Layer(s) => *s,
        Opened::Text(text, format) => {
            // A shape file (or a single GeoJSON Feature) becomes a one-layer collection.
            let read = symcore::read_input(&text, format, symcore::ReadAs::Shape)
                .map_err(|e| CliError::about(input, e))?;
            let symcore::Input::Shape { document, .. } = read else {
                return Err(CliError::Input(format!("{input}: no shape to convert")));
            };
            let fc = document_features(&document, &text, format);
            let text = symcore::write_feature_collection(&fc);
            match open_text_layer(text)? {
                Some(s) => s,
                None => return Ok(None),
            }
        }
    };
    let Some(out_kind) = out_kind else {
        // A layer into a text format: the features as one shape.
        let fc = source.collect()?;
        let text = symcore::write_feature_collection(&fc);
        let to_format = io::pick_format(output, to)?;
        let converted = symcore::convert(&text, Format::GeoJson, to_format, false)
            .map_err(|e| CliError::about(input, e))?;
        io::write_text(output, &converted.text, out)?;
        return Ok(Some(()));
    };
    let mut info = source.info.clone();
    if info.crs.is_none() && source.rfc7946() && out_kind == LayerKind::GeoPackage {
        info.crs = Some(symcore::Crs::wgs84());
    }
    let mut n = 0usize;
    let mut sink = Sink::create(output, out_kind, &info, out)?;
    loop {
        let chunk = source.next_chunk(WINDOW)?;
        if chunk.is_empty() {
            break;
        }
        for f in &chunk {
            sink.write(f)?;
        }
        n += chunk.len();
    }
    sink.finish()?;
    diag.info(format!(
        "{input} ({}): {n} features -> {output} ({})",
        source.kind.name(),
        out_kind.name()
    ));
    Ok(Some(()))
}

fn open_text_layer(text: String) -> Result<Option<Source>, CliError> {
    let fc = symcore::read_feature_collection(&text).map_err(|e| CliError::Input(e.to_string()))?;
    Ok(Some(Source {
        kind: LayerKind::GeoJson,
        len: Some(fc.features.len() as u64),
        info: fc.info,
        path: "-".into(),
        features: Features::Memory(fc.features.into_iter()),
    }))
}

/// The features of a shape read from a text: GeoJSON Features keep their metadata; any
/// other shape is one feature.
fn document_features(doc: &symcore::Document, text: &str, format: Format) -> FeatureCollection {
    if matches!(format, Format::GeoJson | Format::GeoJsonSeq) {
        let fc_text = if format == Format::GeoJsonSeq {
            symcore::write_document(doc, Format::GeoJson)
        } else {
            text.to_string()
        };
        if let Ok(fc) = symcore::read_feature_collection(&fc_text) {
            return fc;
        }
    }
    FeatureCollection {
        info: LayerInfo::default(),
        features: vec![Feature::new(symcore::Geometry::from_shape(&doc.shape))],
    }
}
