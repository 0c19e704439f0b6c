//! The native half of the `spine_ejection` Python package (`spine_ejection._native`): one
//! simulation from a sampled input, the frequency response (the CLI's `frequency-response`),
//! and the runs of a design study by index range, the same code the CLI's `sweep` runs. The Python half (python/spine_ejection) adds pandas and Dask.

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::exceptions::{PyMemoryError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use spine_ejection::Quantity;
use spine_ejection::frequency;
use spine_ejection::study::runner::{parameters_of_table, simulate_samples_cancellable};
use spine_ejection::study::{ColumnKind, Spec, Study};

fn value_error(e: spine_ejection::Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Most samples `simulate` takes: the core's bound on a run's history (that of the CLI's
/// `eject` and of a study's `stop_time / step`), so that one input gives one answer everywhere.
/// Below it, every allocation of the sample count is fallible and a shortage is a
/// `MemoryError`.
const MAX_SAMPLES: usize = spine_ejection::study::runner::MAX_HISTORY_SAMPLES;

/// How often the thread holding the GIL looks for signals (Ctrl-C) while Rust works.
const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// `len` values, allocated fallibly: a `MemoryError` naming `what` when there is no room.
fn try_vec(len: usize, what: &str) -> PyResult<Vec<f64>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| {
        PyMemoryError::new_err(format!(
            "simulate: not enough memory for {what} ({len} samples)"
        ))
    })?;
    Ok(v)
}

/// Runs `work` on a scoped thread while this one, holding the GIL between waits, checks for
/// signals every [`SIGNAL_POLL`]. When a signal handler raises (Ctrl-C: `KeyboardInterrupt`),
/// `cancel` is set, the worker is waited for (it stops at its next check of `cancel`), and the
/// handler's exception is returned; nothing of the cancelled work is kept.
fn interruptible<T: Send>(
    py: Python<'_>,
    cancel: &AtomicBool,
    work: impl FnOnce() -> T + Send,
) -> PyResult<T> {
    std::thread::scope(|s| {
        let waiter = std::thread::current();
        let worker = s.spawn(move || {
            let result = work();
            waiter.unpark();
            result
        });
        let mut interrupted = None;
        while !worker.is_finished() {
            py.detach(|| std::thread::park_timeout(SIGNAL_POLL));
            if worker.is_finished() {
                break;
            }
            if let Err(e) = py.check_signals() {
                cancel.store(true, Ordering::Relaxed);
                interrupted = Some(e);
                break;
            }
        }
        let result = py.detach(|| worker.join());
        match (interrupted, result) {
            (Some(e), _) => Err(e),
            (None, Ok(value)) => Ok(value),
            (None, Err(_)) => Err(PyRuntimeError::new_err(
                "the simulation thread stopped on an internal error",
            )),
        }
    })
}

/// simulate(times, seat_acceleration, parameters_json, base) -> dict of numpy arrays
#[pyfunction]
fn simulate<'py>(
    py: Python<'py>,
    times: PyReadonlyArray1<'py, f64>,
    seat_acceleration: PyReadonlyArray1<'py, f64>,
    parameters_json: &str,
    base: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let parameters: toml::Table = serde_json::from_str(parameters_json)
        .map_err(|e| PyValueError::new_err(format!("parameters: {e}")))?;
    let n = times.len()?;
    if n > MAX_SAMPLES {
        return Err(PyValueError::new_err(format!(
            "`times`: {n} samples is more than the {MAX_SAMPLES} one simulation takes (the \
             CLI's cap: 4 GB of outputs); simulate in pieces or sample more coarsely"
        )));
    }
    let mut t = try_vec(n, "the sample times")?;
    t.extend_from_slice(times.as_slice()?);
    let mut input = try_vec(seat_acceleration.len()?, "the seat acceleration")?;
    input.extend_from_slice(seat_acceleration.as_slice()?);
    // The result arrays before the run, so that a shortage is found before the work is done.
    let mut columns = Vec::new();
    for q in Quantity::all(true) {
        columns.push(try_vec(n, &q.name())?);
    }
    let cancel = AtomicBool::new(false);
    // The columns are filled on the worker too: for millions of samples that takes as long as
    // the run, and Ctrl-C must stop it as promptly.
    let (quantities, columns) = interruptible(py, &cancel, || {
        let (quantities, outputs) =
            simulate_samples_cancellable(&t, &input, &parameters, Path::new(base), &cancel)?;
        let columns = fill_columns(&quantities, &outputs, columns, &cancel);
        Ok::<_, spine_ejection::Error>((quantities, columns))
    })?
    .map_err(|e| match e {
        spine_ejection::Error::InvalidInput(m) if m.contains("not enough memory") => {
            PyMemoryError::new_err(format!("simulate: {m}"))
        }
        e => value_error(e),
    })?;
    let result = PyDict::new(py);
    result.set_item("time", t.into_pyarray(py))?;
    for (q, values) in quantities.into_iter().zip(columns) {
        result.set_item(q.name(), values.into_pyarray(py))?;
    }
    Ok(result)
}

/// frequency_response(frequencies, start, stop, step, points, parameters_json, base) -> dict of
/// numpy arrays, one per column of `frequency::COLUMNS`: at `frequencies` if given, else
/// `points` log-spaced ones or every `step` from `start` to `stop` (Hz), as the CLI's
/// `--points` and `--step`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (frequencies, start, stop, step, points, parameters_json, base))]
fn frequency_response<'py>(
    py: Python<'py>,
    frequencies: Option<PyReadonlyArray1<'py, f64>>,
    start: f64,
    stop: f64,
    step: f64,
    points: Option<usize>,
    parameters_json: &str,
    base: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let parameters: toml::Table = serde_json::from_str(parameters_json)
        .map_err(|e| PyValueError::new_err(format!("parameters: {e}")))?;
    let grid = match (frequencies, points) {
        (Some(f), _) => f.as_slice()?.to_vec(),
        (None, Some(points)) => frequency::log_spaced(start, stop, points).map_err(value_error)?,
        (None, None) => frequency::evenly_spaced(start, stop, step).map_err(value_error)?,
    };
    let model = parameters_of_table(&parameters, Path::new(base))
        .and_then(|p| p.model())
        .map_err(value_error)?;
    let responses = frequency::frequency_response(&model, &grid).map_err(value_error)?;
    let static_mass = frequency::static_apparent_mass(&model).map_err(value_error)?;
    let rows: Vec<[f64; 6]> = responses.iter().map(|r| r.row(static_mass)).collect();
    let result = PyDict::new(py);
    for (k, name) in frequency::COLUMNS.iter().enumerate() {
        let column: Vec<f64> = rows.iter().map(|row| row[k]).collect();
        result.set_item(*name, column.into_pyarray(py))?;
    }
    Ok(result)
}

/// `columns` (one per quantity, empty, with room for every sample) filled from `outputs` block
/// by block of samples, so that a block's outputs stay in cache while every column takes its
/// values; it stops early once `cancel` is set (the caller then keeps nothing).
fn fill_columns(
    quantities: &[Quantity],
    outputs: &[spine_ejection::Outputs],
    mut columns: Vec<Vec<f64>>,
    cancel: &AtomicBool,
) -> Vec<Vec<f64>> {
    const BLOCK: usize = 1024;
    for block in outputs.chunks(BLOCK) {
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        for (&q, column) in quantities.iter().zip(&mut columns) {
            column.extend(block.iter().map(|o| o.get(q)));
        }
    }
    columns
}

/// parameters() -> [(name, unit, type, start, min, max, description)]: the model's parameter
/// table, the FMU's parameters in their order (the `<body>.m` and `<disc>.k` families one row
/// each); type is "float", "int" or "bool", min and max are None without a range.
#[pyfunction]
#[allow(clippy::type_complexity)]
fn parameters() -> Vec<(
    String,
    &'static str,
    &'static str,
    f64,
    Option<f64>,
    Option<f64>,
    String,
)> {
    use spine_ejection::parameter::{Parameter, Value};
    Parameter::all()
        .map(|p| {
            let spec = p.spec();
            let (kind, start) = match spec.start {
                Value::Real(x) => ("float", x),
                Value::Integer(i) => ("int", f64::from(i)),
                Value::Boolean(b) => ("bool", f64::from(u8::from(b))),
            };
            (
                spec.name,
                spec.unit,
                kind,
                start,
                spec.range.map(|r| r.min),
                spec.range.map(|r| r.max),
                spec.description,
            )
        })
        .collect()
}

/// A parsed study: its columns, its number of runs, and its runs by index range.
#[pyclass(frozen)]
struct NativeStudy {
    study: Study,
}

#[pymethods]
impl NativeStudy {
    /// NativeStudy(text, is_toml, base): the spec as TOML or JSON text; relative paths from base.
    #[new]
    fn new(text: &str, is_toml: bool, base: &str) -> PyResult<Self> {
        let base = Path::new(base);
        let spec = if is_toml {
            Spec::from_toml_str(text, base)
        } else {
            Spec::from_json_str(text, base)
        }
        .map_err(value_error)?;
        Ok(Self {
            study: Study::new(spec).map_err(value_error)?,
        })
    }

    #[getter]
    fn run_count(&self) -> usize {
        self.study.run_count()
    }

    /// [(name, kind)] with kind "int", "float" or "bool".
    #[getter]
    fn columns(&self) -> Vec<(String, &'static str)> {
        self.study
            .columns()
            .iter()
            .map(|c| {
                let kind = match c.kind {
                    ColumnKind::Integer => "int",
                    ColumnKind::Number => "float",
                    ColumnKind::Bool => "bool",
                };
                (c.name.clone(), kind)
            })
            .collect()
    }

    /// Runs start..stop on all cores (without the GIL); a dict of column name to numpy array.
    /// Ctrl-C raises `KeyboardInterrupt` once the runs in progress end.
    fn run_range<'py>(
        &self,
        py: Python<'py>,
        start: usize,
        stop: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        let cancel = AtomicBool::new(false);
        let rows = interruptible(py, &cancel, || {
            self.study.run_range(start..stop, &cancel, &|| {})
        })?
        .map_err(value_error)?;
        let result = PyDict::new(py);
        for (i, c) in self.study.columns().iter().enumerate() {
            let values = rows.iter().map(|r| r[i]);
            match c.kind {
                ColumnKind::Integer => {
                    let v: Vec<i64> = values.map(|x| x as i64).collect();
                    result.set_item(&c.name, v.into_pyarray(py))?
                }
                ColumnKind::Bool => {
                    let v: Vec<bool> = values.map(|x| x != 0.0).collect();
                    result.set_item(&c.name, v.into_pyarray(py))?
                }
                ColumnKind::Number => {
                    let v: Vec<f64> = values.collect();
                    result.set_item(&c.name, v.into_pyarray(py))?
                }
            }
        }
        Ok(result)
    }
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(frequency_response, m)?)?;
    m.add_function(wrap_pyfunction!(parameters, m)?)?;
    m.add_class::<NativeStudy>()?;
    Ok(())
}
