//! `symmetry._symmetry`, the native half of the Python package `symmetry` (the Python half,
//! `python/symmetry/`, converts shapely geometries and builds the results users see).
//!
//! Geometries cross the boundary as WKB (shapely's `to_wkb`/`from_wkb` are vectorised C), so
//! the per-feature cost in Python is a few microseconds; the work itself runs with the GIL
//! released, on a rayon pool, through symcore's per-feature symmetrization
//! ([`symcore::symmetrize_geometry`]): the same statuses, `sym_*` values and report lines as
//! `sym symmetrize` on a feature layer.
//!
//! Errors: option errors raise `symmetry.OptionError` (a `ValueError`) naming the Python
//! keyword; unreadable input to the detectors raises `symmetry.InvalidGeometry` (a
//! `ValueError`). A bad feature in a batch is never an exception here: it is a status.

use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use rayon::prelude::*;
use symcore::{
    AxisMode, ExactOptions, FeatureGeometry, FeatureOutcome, Format, ReadAs, SymmetrizeOptions,
    decode_wkb, encode_wkb, geometry_to_json,
};

create_exception!(
    _symmetry,
    OptionError,
    PyValueError,
    "An option value that is not allowed (the message names the keyword)."
);
create_exception!(
    _symmetry,
    InvalidGeometry,
    PyValueError,
    "A geometry that cannot be used: unreadable, empty, no polygon, non-finite or \
     self-intersecting (the message says what and where)."
);

/// The Python keyword of a symcore option field, for messages.
fn keyword(field: &str) -> &str {
    match field {
        "lambda" => "lam",
        "hv_deg" => "hv",
        "time_limit_s" => "time_limit",
        "max_move" => "max_move",
        "angle_deg" | "axis" => "axis",
        "max_groupings" => "max_groupings",
        "eps" => "eps",
        other => other,
    }
}

fn option_error(e: &symcore::OptionError) -> PyErr {
    OptionError::new_err(e.describe(keyword(e.name)))
}

/// A symcore error as the Python exception users catch.
fn to_py(e: symcore::Error) -> PyErr {
    match e {
        symcore::Error::Option(o) => option_error(&o),
        symcore::Error::Format(_) | symcore::Error::Geometry(_) => {
            InvalidGeometry::new_err(e.to_string())
        }
        other => PyRuntimeError::new_err(other.to_string()),
    }
}

/// The symmetrization options from the Python keywords (`axis`: `"sweep"`, `"y"` or an
/// angle in degrees; `hv`: degrees or `None`).
fn symmetrize_options(
    lam: f64,
    max_move: Option<f64>,
    axis: &Bound<'_, PyAny>,
    hv: Option<f64>,
    time_limit: Option<f64>,
    paper: bool,
    group: &str,
) -> PyResult<SymmetrizeOptions> {
    let mut o = if paper {
        SymmetrizeOptions::paper()
    } else {
        SymmetrizeOptions::default()
    };
    o.lambda = lam;
    o.hv_deg = hv;
    o.time_limit_s = time_limit;
    o.max_move = max_move;
    o.group = group.parse().map_err(|e| option_error(&e))?;
    o.axis = if let Ok(s) = axis.extract::<String>() {
        match s.to_ascii_lowercase().as_str() {
            "sweep" => AxisMode::Sweep,
            "y" | "vertical" => AxisMode::Y,
            _ => {
                return Err(OptionError::new_err(format!(
                    "option `axis` = {s:?}: must be \"sweep\", \"y\" or an angle in degrees"
                )));
            }
        }
    } else if let Ok(a) = axis.extract::<f64>() {
        if !a.is_finite() {
            return Err(OptionError::new_err(format!(
                "option `axis` = {a}: an angle must be finite"
            )));
        }
        AxisMode::Angle { angle_deg: a }
    } else {
        return Err(OptionError::new_err(
            "option `axis`: must be \"sweep\", \"y\" or an angle in degrees",
        ));
    };
    o.validate().map_err(|e| option_error(&e))?;
    Ok(o)
}

/// One feature's answer, as Python receives it: `(status, error, wkb or None when the
/// input is kept, axis_deg, pairs, unpaired, max_move, valid, report_json)`.
type Row = (
    &'static str,
    Option<String>,
    Option<Vec<u8>>,
    Option<f64>,
    Option<usize>,
    Option<usize>,
    Option<f64>,
    Option<bool>,
    String,
);

fn row(index: usize, o: &FeatureOutcome) -> Row {
    let ok = o.status.is_success();
    let r = o.report.as_ref().filter(|_| ok);
    let wkb = match (&o.geometry, ok) {
        (FeatureGeometry::Geometry(g), true) => Some(encode_wkb(g)),
        _ => None,
    };
    let valid = match o.status {
        symcore::FeatureStatus::InvalidOutput => Some(false),
        _ => r.map(symcore::is_valid_output),
    };
    let report = o.report_json(index, None, "<python>", "wkb").to_string();
    (
        o.status.name(),
        o.error.clone(),
        wkb,
        r.map(|r| r.axis.angle_deg),
        r.map(|r| r.pairs.len()),
        r.map(|r| r.unpaired.len()),
        r.map(|r| r.quality.max_displacement),
        valid,
        report,
    )
}

fn solve_one(index: usize, wkb: Option<&[u8]>, opts: &SymmetrizeOptions, geographic: bool) -> Row {
    let geometry = match wkb.map(decode_wkb) {
        None => FeatureGeometry::Null,
        Some(Ok(g)) => FeatureGeometry::Geometry(g),
        Some(Err(e)) => FeatureGeometry::Unreadable {
            error: e,
            raw: symcore::RawGeometry::Blob(wkb.unwrap_or_default().to_vec()),
        },
    };
    row(
        index,
        &symcore::symmetrize_geometry(&geometry, opts, geographic),
    )
}

/// Symmetrizes WKB geometries (`None` = no geometry), each on its own, in parallel on
/// `threads` workers (default: all cores) with the GIL released; rows in input order,
/// identical on any thread count.
#[pyfunction]
#[pyo3(signature = (wkbs, *, lam, max_move, axis, hv, time_limit, paper, geographic, threads, group="D1"))]
#[allow(clippy::too_many_arguments)]
fn symmetrize_wkb(
    py: Python<'_>,
    wkbs: Vec<Option<Vec<u8>>>,
    lam: f64,
    max_move: Option<f64>,
    axis: &Bound<'_, PyAny>,
    hv: Option<f64>,
    time_limit: Option<f64>,
    paper: bool,
    geographic: bool,
    threads: Option<usize>,
    group: &str,
) -> PyResult<Vec<Py<PyAny>>> {
    let mut opts = symmetrize_options(lam, max_move, axis, hv, time_limit, paper, group)?;
    if threads == Some(0) {
        return Err(OptionError::new_err(
            "option `threads` = 0: must be at least 1",
        ));
    }
    let rows: Vec<Row> = if wkbs.len() == 1 {
        // One geometry: its own axis sweep runs in parallel instead.
        opts.threads = threads;
        py.detach(|| vec![solve_one(0, wkbs[0].as_deref(), &opts, geographic)])
    } else {
        // Many: one thread per feature (deterministic), features in parallel.
        opts.threads = Some(1);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.unwrap_or(0))
            .build()
            .map_err(|e| PyRuntimeError::new_err(format!("thread pool: {e}")))?;
        py.detach(|| {
            pool.install(|| {
                wkbs.par_iter()
                    .enumerate()
                    .map(|(i, w)| solve_one(i, w.as_deref(), &opts, geographic))
                    .collect()
            })
        })
    };
    rows.into_iter()
        .map(
            |(status, error, wkb, axis, pairs, unpaired, moved, valid, report)| {
                let wkb = wkb.map(|b| PyBytes::new(py, &b));
                (
                    status, error, wkb, axis, pairs, unpaired, moved, valid, report,
                )
                    .into_pyobject(py)
                    .map(|t| t.into_any().unbind())
            },
        )
        .collect()
}

/// Reads one WKB geometry as a validated shape input for the detectors.
fn shape_input(wkb: &[u8]) -> PyResult<symcore::Input> {
    let g = decode_wkb(wkb).map_err(|e| InvalidGeometry::new_err(format!("WKB: {e}")))?;
    let text = geometry_to_json(&g).to_string();
    symcore::read_input(&text, Format::GeoJson, ReadAs::Shape).map_err(to_py)
}

/// Reads points (rows of 2 or 3 coordinates) as a validated point-set input.
fn points_input(points: &[Vec<f64>]) -> PyResult<symcore::Input> {
    let mut text = String::with_capacity(points.len() * 40);
    for (i, p) in points.iter().enumerate() {
        if p.len() != 2 && p.len() != 3 {
            return Err(InvalidGeometry::new_err(format!(
                "point {i}: {} coordinates (2 or 3 expected)",
                p.len()
            )));
        }
        for (k, c) in p.iter().enumerate() {
            if !c.is_finite() {
                return Err(InvalidGeometry::new_err(format!(
                    "point {i}: coordinate {k} is {c} (not finite)"
                )));
            }
        }
        // `{:?}` round-trips every f64 exactly.
        let line: Vec<String> = p.iter().map(|c| format!("{c:?}")).collect();
        text.push_str(&line.join(" "));
        text.push('\n');
    }
    if points.is_empty() {
        return Err(InvalidGeometry::new_err("no points"));
    }
    symcore::read_input(&text, Format::Text, ReadAs::Points).map_err(to_py)
}

/// Exact symmetry of a shape (WKB) or a point set: the JSON of `sym detect --exact --json`.
#[pyfunction]
#[pyo3(signature = (*, wkb=None, points=None, eps=1e-3, axis=None))]
fn detect_exact(
    py: Python<'_>,
    wkb: Option<Vec<u8>>,
    points: Option<Vec<Vec<f64>>>,
    eps: f64,
    axis: Option<[f64; 6]>,
) -> PyResult<String> {
    let input = match (&wkb, &points) {
        (Some(w), None) => shape_input(w)?,
        (None, Some(p)) => points_input(p)?,
        _ => return Err(PyValueError::new_err("give a geometry or points")),
    };
    let mut opts = ExactOptions::default();
    opts.eps = eps;
    opts.axis = axis;
    py.detach(|| {
        let report = symcore::detect_exact(&input, &opts)?;
        let summary = input.summary("<python>", Format::GeoJson);
        Ok(symcore::Report::new("detect", summary, report))
    })
    .map_err(to_py)
    .map(|r| serde_json::to_string(&r).unwrap_or_default())
}

/// Approximate symmetry of a point set: the JSON of `sym detect --approx --json`.
#[pyfunction]
#[pyo3(signature = (points, *, labels=None, eps=None, max_groupings=32, time_limit=None))]
fn detect_approx(
    py: Python<'_>,
    points: Vec<Vec<f64>>,
    labels: Option<Vec<String>>,
    eps: Option<f64>,
    max_groupings: usize,
    time_limit: Option<f64>,
) -> PyResult<String> {
    let input = points_input(&points)?;
    let symcore::Input::Points { cloud, .. } = &input else {
        return Err(InvalidGeometry::new_err("not a point set"));
    };
    let labelled;
    let cloud = match labels {
        Some(l) if l.len() != cloud.points.len() => {
            return Err(OptionError::new_err(format!(
                "option `labels`: {} labels for {} points",
                l.len(),
                cloud.points.len()
            )));
        }
        Some(l) => {
            labelled = cloud.clone().with_labels(l);
            &labelled
        }
        None => cloud,
    };
    let mut opts = symcore::ApproxOptions::default();
    opts.eps = eps;
    opts.max_groupings = max_groupings;
    opts.time_limit_s = time_limit;
    opts.validate().map_err(|e| option_error(&e))?;
    py.detach(|| {
        let result = symcore::detect_approx(cloud, &opts)?;
        let summary = input.summary("<python>", Format::Text);
        Ok(symcore::Report::new(
            "detect",
            summary,
            symcore::ApproxReport::from(result),
        ))
    })
    .map_err(to_py)
    .map(|r| serde_json::to_string(&r).unwrap_or_default())
}

/// The native module.
#[pymodule]
fn _symmetry(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("OptionError", m.py().get_type::<OptionError>())?;
    m.add("InvalidGeometry", m.py().get_type::<InvalidGeometry>())?;
    m.add("DEFAULT_LAMBDA", symcore::DEFAULT_LAMBDA)?;
    m.add("BATCH_TIME_LIMIT_S", symcore::BATCH_TIME_LIMIT_S)?;
    m.add("SINGLE_TIME_LIMIT_S", symcore::SINGLE_TIME_LIMIT_S)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(symmetrize_wkb, m)?)?;
    m.add_function(wrap_pyfunction!(detect_exact, m)?)?;
    m.add_function(wrap_pyfunction!(detect_approx, m)?)?;
    Ok(())
}
