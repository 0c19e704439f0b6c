//! Runs a study: each run's factors become a model, a solver and a pulse; one ejection is
//! simulated and only the outputs' peaks are kept. The only module of the study that drives the
//! core.
//!
//! Runs with equal model parameters share one prepared [`Simulation`] (its discretisations
//! computed once), reset between runs; a pulse-only study prepares one per worker thread.

use std::collections::HashMap;
use std::ops::Range;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;
use toml::{Table, Value};

use crate::ejection::Ejection;
use crate::limits::SEAT_ACCELERATION;
use crate::parameter::{self, Parameter, SOLVER_EXACT, SOLVER_NEWMARK};
use crate::parameters::Parameters;
use crate::peaks::{Peaks, peaks_of_runs};
use crate::pulse::AccelerationUnit;
use crate::subject::DISC_COUNT;
use crate::{Error, Outputs, Pulse, Quantity, Simulation, Subject};

use super::injury::Injury;
use super::occupant::{self, PAPER_BODY_MASS};
use super::spec::{Key, Kind, Level, SolverChoice, Spec};

/// The paper's default scenario: t_c = 0.25 s, H = 2 m.
pub const DEFAULT_CRITICAL_TIME: f64 = 0.25;
/// The paper's height H the seat must rise in the critical time (m).
pub const DEFAULT_TAIL_HEIGHT: f64 = 2.0;

/// The most memory a run's sampled history may take (bytes): a bound on a caller's sample
/// count, so that a long run is refused with a message instead of aborting on allocation.
pub const MAX_HISTORY_BYTES: usize = 4_000_000_000;

/// Bytes of one sample of a history: its outputs, time and seat acceleration.
pub const HISTORY_SAMPLE_BYTES: usize =
    std::mem::size_of::<Outputs>() + 2 * std::mem::size_of::<f64>();

/// The most samples a history may have within [`MAX_HISTORY_BYTES`].
pub const MAX_HISTORY_SAMPLES: usize = MAX_HISTORY_BYTES / HISTORY_SAMPLE_BYTES;

/// The paper's ramp lifting the seat by `height` in `critical_time`, refused, naming the
/// critical time, when its peak 6H/t_c² leaves the valid seat acceleration (or is not finite,
/// as for t_c = 1e-300 s).
pub fn checked_ramp(height: f64, critical_time: f64) -> Result<Pulse, Error> {
    let pulse = Pulse::ramp(height, critical_time)?;
    let peak = 6.0 * height / critical_time / critical_time;
    if peak.is_nan() || peak > SEAT_ACCELERATION.max {
        let shortest = (6.0 * height / SEAT_ACCELERATION.max).sqrt();
        return Err(Error::InvalidPulse(format!(
            "critical time t_c = {critical_time:?} s is too short: lifting the seat H = \
             {height:?} m in it needs a peak seat acceleration 6H/t_c² = {peak:?} m/s², beyond \
             the valid {:?} m/s² (500 g); t_c must be at least {shortest:.4} s for this H",
            SEAT_ACCELERATION.max
        )));
    }
    Ok(pulse)
}

/// How a results column is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// A whole number (the run index, a pulse file's index).
    Integer,
    /// A real number, written so that it reads back bit for bit.
    Number,
    /// `true` or `false` (stored as 1 or 0 in a row).
    Bool,
}

#[derive(Debug, Clone, PartialEq)]
/// One column of a study's results.
pub struct Column {
    /// The column header, e.g. `run`, a factor's name or `L5_S1.force.max`.
    pub name: String,
    /// How its values are written.
    pub kind: ColumnKind,
}

/// Everything one run needs.
#[derive(Debug, Clone)]
struct Case {
    parameters: Parameters,
    pulse: Pulse,
}

/// A prepared study: the spec with its subject and pulse files loaded.
#[derive(Debug, Clone)]
pub struct Study {
    spec: Spec,
    subject: Subject,
    reference_body_mass: f64,
    pulses: Vec<Pulse>,
    quantities: Vec<Quantity>,
    columns: Vec<Column>,
}

/// Prepared simulations by model parameters, per worker; small, since runs sharing a model
/// come in blocks (the grid's last factors vary fastest).
#[derive(Default)]
struct Prepared {
    simulations: HashMap<Vec<u64>, Simulation>,
}

const PREPARED_PER_WORKER: usize = 8;

/// Runs a worker takes at a time: enough for stretches of one model to fill the lanes, few
/// enough to share the runs evenly between the workers and to stop soon after a cancel.
pub const RUNS_PER_TASK: usize = 64;

impl Prepared {
    /// The simulation of `case`, whose [`model_key`] is `key`.
    fn get(&mut self, key: &[u64], case: &Case) -> Result<&mut Simulation, Error> {
        if !self.simulations.contains_key(key) {
            if self.simulations.len() >= PREPARED_PER_WORKER {
                self.simulations.clear();
            }
            let simulation = case.parameters.simulation()?;
            self.simulations.insert(key.to_vec(), simulation);
        }
        let simulation = self.simulations.get_mut(key).expect("inserted above");
        simulation.reset();
        Ok(simulation)
    }
}

/// The bits of every parameter of the table, in table order ([`Parameters::key`]): equal keys,
/// identical runs.
fn model_key(case: &Case) -> Vec<u64> {
    case.parameters.key()
}

impl Study {
    /// Prepares `spec`: loads its subject and pulse files and lays out the results' columns.
    pub fn new(spec: Spec) -> Result<Study, Error> {
        let subject = match &spec.subject {
            Some(path) => Subject::from_file(path)?,
            None => Subject::paper(),
        };
        let reference_body_mass = spec.subject_mass.unwrap_or(PAPER_BODY_MASS);
        let pulses = spec
            .pulse_files
            .iter()
            .map(|p| Pulse::from_csv(p, AccelerationUnit::MetresPerSecondSquared))
            .collect::<Result<Vec<_>, _>>()?;
        // Some run has a cushion: `cushion` has a level true, or a factor implies it.
        let with_cushion = spec.factors.iter().any(|f| match f.key {
            Key::Parameter(Parameter::Cushion) => match &f.levels {
                super::spec::Levels::List(l) => l.contains(&Level::Bool(true)),
                _ => false,
            },
            Key::Parameter(p) => p.implies_cushion(),
            _ => false,
        });
        let quantities = Quantity::all(with_cushion);
        let mut columns = vec![Column {
            name: "run".into(),
            kind: ColumnKind::Integer,
        }];
        for f in &spec.factors {
            let kind = match f.key.kind() {
                Kind::Number => ColumnKind::Number,
                Kind::Bool => ColumnKind::Bool,
                Kind::File => ColumnKind::Integer,
            };
            columns.push(Column {
                name: f.name.clone(),
                kind,
            });
        }
        for q in &quantities {
            for end in ["max", "min"] {
                columns.push(Column {
                    name: format!("{}.{end}", q.name()),
                    kind: ColumnKind::Number,
                });
            }
        }
        for (i, name) in Injury::COLUMNS.iter().enumerate() {
            columns.push(Column {
                name: (*name).into(),
                kind: if i < 2 {
                    ColumnKind::Number
                } else {
                    ColumnKind::Bool
                },
            });
        }
        Ok(Study {
            spec,
            subject,
            reference_body_mass,
            pulses,
            quantities,
            columns,
        })
    }

    /// The study's specification.
    pub fn spec(&self) -> &Spec {
        &self.spec
    }

    /// Number of runs the design makes.
    pub fn run_count(&self) -> usize {
        self.spec.run_count()
    }

    /// The results' columns: `run`, the factors, `<output>.max` and `.min`, the injury measures.
    pub fn columns(&self) -> &[Column] {
        &self.columns
    }

    /// Runs `runs` on the current rayon pool; rows (one value per column, booleans 0/1) come back
    /// in run order. Once `cancel` is set, runs not yet started are skipped: the rows returned
    /// are those of the runs before the first one skipped, so that they are always runs
    /// `runs.start..runs.start + rows.len()` without a gap (a later run that finished is
    /// dropped). `done` is called after each run (for a progress bar).
    ///
    /// A range that is inverted or ends past [`Self::run_count`] is refused, not clamped.
    ///
    /// The runs go to the workers in tasks of [`RUNS_PER_TASK`]; in a task, each stretch of
    /// consecutive runs of one model runs on one prepared simulation, [`crate::lanes::LANES`] side
    /// by side. A run's row does not depend on its task or stretch.
    pub fn run_range(
        &self,
        runs: Range<usize>,
        cancel: &AtomicBool,
        done: &(dyn Fn() + Sync),
    ) -> Result<Vec<Vec<f64>>, Error> {
        let count = self.run_count();
        if runs.start > runs.end || runs.end > count {
            return Err(Error::InvalidParameter(format!(
                "runs {}..{}: the range must run forward within the study's 0..{count}",
                runs.start, runs.end
            )));
        }
        let (start, end) = (runs.start, runs.end);
        let task_count = (end - start).div_ceil(RUNS_PER_TASK);
        let tasks: Vec<Option<Result<Vec<Vec<f64>>, Error>>> = (0..task_count)
            .into_par_iter()
            .map_init(Prepared::default, |prepared, t| {
                if cancel.load(Ordering::Relaxed) {
                    return None;
                }
                let first = start + t * RUNS_PER_TASK;
                Some(self.run_task(first..(first + RUNS_PER_TASK).min(end), prepared, done))
            })
            .collect();
        // Tasks finish out of order: keep the ones before the first skipped (a reorder buffer
        // that stops at its first gap), so that the rows returned have none.
        let mut kept = Vec::new();
        for task in tasks.into_iter().map_while(|t| t) {
            kept.push(task?);
        }
        let rows = kept.iter().map(Vec::len).sum();
        let mut all = Vec::new();
        all.try_reserve_exact(rows).map_err(|e| {
            Error::InvalidInput(format!(
                "cannot hold the rows of {rows} runs in memory: {e}"
            ))
        })?;
        for task in kept {
            all.extend(task);
        }
        Ok(all)
    }

    /// The rows of a task's runs.
    fn run_task(
        &self,
        task: Range<usize>,
        prepared: &mut Prepared,
        done: &(dyn Fn() + Sync),
    ) -> Result<Vec<Vec<f64>>, Error> {
        let mut cases = Vec::with_capacity(task.len());
        for run in task.clone() {
            let levels = self.spec.levels_of_run(run)?;
            let case = self
                .case(&levels)
                .map_err(|e| Error::InvalidParameter(format!("run {run}: {e}")))?;
            cases.push((run, levels, model_key(&case), case));
        }
        let mut rows = Vec::with_capacity(cases.len());
        for stretch in cases.chunk_by(|a, b| a.2 == b.2) {
            let (_, _, key, case) = &stretch[0];
            let simulation = prepared.get(key, case)?;
            let pulses: Vec<Pulse> = stretch.iter().map(|c| c.3.pulse.clone()).collect();
            let peaks = peaks_of_runs(simulation, &pulses, self.spec.stop_time, self.spec.step)?;
            for ((run, levels, ..), peaks) in stretch.iter().zip(&peaks) {
                rows.push(self.row(*run, levels, peaks));
                done();
            }
        }
        Ok(rows)
    }

    /// One run's row from its factor levels and peaks.
    fn row(&self, run: usize, levels: &[Level], peaks: &Peaks) -> Vec<f64> {
        let (max, min) = peaks.of(&self.quantities);
        let mut row = Vec::with_capacity(self.columns.len());
        row.push(run as f64);
        row.extend(levels.iter().map(Level::as_f64));
        for (hi, lo) in max.iter().zip(&min) {
            row.extend([*hi, *lo]);
        }
        let dri_max = max[self.position(Quantity::DriMax)];
        let lumbar = max[self.position(Quantity::DiscForce(DISC_COUNT - 1))];
        row.extend(Injury::assess(dri_max, lumbar).values());
        row
    }

    fn position(&self, q: Quantity) -> usize {
        self.quantities
            .iter()
            .position(|&x| x == q)
            .expect("every output is tracked")
    }

    /// The model, solver and pulse of one run's factor values.
    fn case(&self, levels: &[Level]) -> Result<Case, Error> {
        let value = |key: Key| {
            self.spec
                .factors
                .iter()
                .zip(levels)
                .find(|(f, _)| f.key == key)
                .map(|(_, l)| l)
        };
        let number = |key: Key| match value(key) {
            Some(Level::Number(x)) => Some(*x),
            _ => None,
        };
        let subject = self.subject.clone();
        // The study's defaults where they differ from the table's start values: the spec's
        // solver, and for Newmark an internal step of the sampling step.
        let start = Parameters {
            reference_body_mass: self.reference_body_mass,
            occupant_mass: self.reference_body_mass,
            ..Parameters::from_start_values()
        };
        let mut parameters = match self.spec.solver {
            SolverChoice::Exact => Parameters {
                subject,
                solver: SOLVER_EXACT,
                ..start
            },
            SolverChoice::Newmark => Parameters {
                subject,
                solver: SOLVER_NEWMARK,
                newmark_step: self.spec.step,
                ..start
            },
        };
        let mut names = Vec::new();
        let mut settings = Vec::new();
        for (f, level) in self.spec.factors.iter().zip(levels) {
            if let Key::Parameter(p) = f.key {
                let value = match *level {
                    Level::Number(x) => parameter::Value::Real(x),
                    Level::Bool(b) => parameter::Value::Boolean(b),
                    Level::File(_) => continue,
                };
                names.push(&f.name);
                settings.push((p, value));
            }
        }
        // The factors' settings turn on the switches they imply (a cushion factor the cushion).
        parameters.apply(&settings).map_err(|e| {
            Error::InvalidParameter(e.message(&settings, |i| format!("`{}`", names[i])))
        })?;
        // A percentile is the Hybrid III mass it stands for; the model is built from the
        // subject scaled to the occupant, which must stay within the ranges.
        if let Some(p) = number(Key::OccupantPercentile) {
            parameters.occupant_mass = occupant::percentile_body_mass(p)?;
        }
        parameters.validate()?;
        parameters.occupant()?;
        let pulse = self.pulse(&value, &number)?;
        Ok(Case { parameters, pulse })
    }

    fn pulse<'a>(
        &self,
        value: &impl Fn(Key) -> Option<&'a Level>,
        number: &impl Fn(Key) -> Option<f64>,
    ) -> Result<Pulse, Error> {
        let pulse = if let Some(Level::File(i)) = value(Key::PulseFile) {
            let scale = number(Key::PulseScale).unwrap_or(1.0);
            match &self.pulses[*i] {
                Pulse::Table { time, acceleration } => Pulse::table(
                    time.clone(),
                    acceleration.iter().map(|a| a * scale).collect(),
                )?,
                ramp => ramp.clone(),
            }
        } else {
            let height = number(Key::TailHeight).unwrap_or(DEFAULT_TAIL_HEIGHT);
            let critical_time = match (number(Key::TailDistance), number(Key::Speed)) {
                (Some(l), Some(v)) => {
                    let mut ejection = Ejection::new(l, v);
                    if let Some(m) = number(Key::EjectedMass) {
                        ejection.mass = m;
                    }
                    ejection.critical_time()?
                }
                _ => number(Key::CriticalTime).unwrap_or(DEFAULT_CRITICAL_TIME),
            };
            checked_ramp(height, critical_time)?
        };
        let peak = pulse.peak_magnitude();
        if peak.is_nan() || peak > SEAT_ACCELERATION.max {
            return Err(Error::InvalidPulse(format!(
                "the pulse factors give a peak seat acceleration of {peak:?} m/s², beyond the \
                 valid ±{:?} m/s² (±500 g)",
                SEAT_ACCELERATION.max
            )));
        }
        Ok(pulse)
    }
}

/// The outputs of one run driven by a sampled seat acceleration, linear between samples (two
/// samples at one time are a jump there), from rest at `times[0]`; `parameters` are study factors (model ones only) plus `solver`,
/// `subject` and `subject_mass`. Returns the output quantities and their samples at `times`.
pub fn simulate_samples(
    times: &[f64],
    seat_acceleration: &[f64],
    parameters: &Table,
    base: &Path,
) -> Result<(Vec<Quantity>, Vec<Outputs>), Error> {
    simulate_samples_cancellable(
        times,
        seat_acceleration,
        parameters,
        base,
        &AtomicBool::new(false),
    )
}

/// [`simulate_samples`] that stops with an error at the first step after `cancel` is set.
pub fn simulate_samples_cancellable(
    times: &[f64],
    seat_acceleration: &[f64],
    parameters: &Table,
    base: &Path,
    cancel: &AtomicBool,
) -> Result<(Vec<Quantity>, Vec<Outputs>), Error> {
    if times.len() > MAX_HISTORY_SAMPLES {
        return Err(Error::InvalidInput(format!(
            "{} samples is more than the {MAX_HISTORY_SAMPLES} allowed: their outputs would \
             take {:.1} GB, beyond the {:.0} GB a run may hold; simulate fewer samples",
            times.len(),
            (times.len() as f64) * (HISTORY_SAMPLE_BYTES as f64) / 1e9,
            MAX_HISTORY_BYTES as f64 / 1e9
        )));
    }
    if times.len() != seat_acceleration.len() || times.is_empty() {
        return Err(Error::InvalidInput(format!(
            "`seat_acceleration`: {} samples for {} times",
            seat_acceleration.len(),
            times.len()
        )));
    }
    if let Some(i) = (0..times.len()).find(|&i| !times[i].is_finite()) {
        return Err(Error::InvalidInput(format!(
            "`times`: sample {i} is not finite"
        )));
    }
    // Two samples at one time are a jump of the input there (as in FMPy's input tables).
    if let Some(i) = (1..times.len()).find(|&i| times[i] < times[i - 1]) {
        return Err(Error::InvalidInput(format!(
            "`times`: must not decrease, sample {i} is {:?} after {:?}",
            times[i],
            times[i - 1]
        )));
    }
    if let Some(i) = (0..times.len()).find(|&i| !SEAT_ACCELERATION.contains(seat_acceleration[i])) {
        return Err(Error::InvalidInput(format!(
            "`seat_acceleration`: sample {i} = {:?} m/s² is outside ±{:?} m/s²",
            seat_acceleration[i], SEAT_ACCELERATION.max
        )));
    }
    let mut simulation = parameters_of_table(parameters, base)?.simulation()?;
    let mut outputs = Vec::new();
    outputs.try_reserve_exact(times.len()).map_err(|_| {
        Error::InvalidInput(format!(
            "`times`: not enough memory for the outputs of {} samples",
            times.len()
        ))
    })?;
    outputs.push(simulation.outputs(seat_acceleration[0]));
    for i in 1..times.len() {
        if cancel.load(Ordering::Relaxed) {
            return Err(Error::InvalidInput(format!("cancelled at sample {i}")));
        }
        let h = times[i] - times[i - 1];
        if h > 0.0 {
            simulation.advance(h, seat_acceleration[i - 1], seat_acceleration[i])?;
        }
        outputs.push(simulation.outputs(seat_acceleration[i]));
    }
    let with_cushion = simulation.model().options().cushion.is_some();
    Ok((Quantity::all(with_cushion), outputs))
}

/// The model's parameters from `parameters` (FMU parameter names, `solver`, `subject` and
/// `subject_mass`, one value each), a subject file relative to `base`: what
/// [`simulate_samples_cancellable`] and the frequency response of the Python package run.
pub fn parameters_of_table(parameters: &Table, base: &Path) -> Result<Parameters, Error> {
    let mut table = Table::new();
    let mut factors = Table::new();
    table.insert("runs".into(), Value::String("grid".into()));
    for (name, value) in parameters {
        match name.as_str() {
            "solver" | "subject" | "subject_mass" => {
                table.insert(name.clone(), value.clone());
            }
            _ => {
                let key = Key::parse(name);
                let pulse_key = matches!(
                    key,
                    Some(
                        Key::CriticalTime
                            | Key::TailHeight
                            | Key::TailDistance
                            | Key::Speed
                            | Key::EjectedMass
                            | Key::PulseFile
                            | Key::PulseScale
                    )
                );
                if pulse_key || matches!(value, Value::Array(_)) {
                    return Err(Error::InvalidParameter(format!(
                        "`{name}`: not a model parameter with one value (the input is \
                         `seat_acceleration`)"
                    )));
                }
                factors.insert(name.clone(), value.clone());
            }
        }
    }
    table.insert("factors".into(), Value::Table(factors));
    let study = Study::new(Spec::from_table(&table, base)?)?;
    let levels = study.spec.levels_of_run(0)?;
    Ok(study.case(&levels)?.parameters)
}
