//! The study specification: which runs (a full-factorial grid or Monte Carlo samples), how long
//! and how finely each is sampled, and the factors that vary between runs.
//!
//! The same tree is read from a TOML file (the CLI) or from JSON (the Python binding, which
//! serialises a dict). Every refusal names the key at fault.

use std::path::{Path, PathBuf};

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;
use rand_distr::{Distribution, LogNormal, Normal, Uniform};
use toml::{Table, Value};

use crate::Error;
use crate::limits::Range;
use crate::parameter::{self, Parameter};
use crate::parameters;

use super::occupant::{OCCUPANT_MASS, PERCENTILES};

/// Critical time t_c (s): from ejection guns (tens of ms) to slow rocket lifts.
pub const CRITICAL_TIME: Range = Range {
    min: 1.0e-3,
    max: 10.0,
};
/// Tail height H (m) the seat must clear.
pub const TAIL_HEIGHT: Range = Range {
    min: 1.0e-3,
    max: 100.0,
};
/// Cockpit-to-tail distance L (m).
pub const TAIL_DISTANCE: Range = Range {
    min: 0.1,
    max: 1000.0,
};
/// Flight speed V (m/s).
pub const SPEED: Range = Range {
    min: 1.0,
    max: 1500.0,
};
/// Ejected mass in the drag equation (kg): occupant, seat and equipment.
pub const EJECTED_MASS: Range = Range {
    min: 10.0,
    max: 1000.0,
};
/// Factor applied to a CSV pulse's acceleration column (9.80665 converts g to m/s²).
pub const PULSE_SCALE: Range = Range {
    min: -1000.0,
    max: 1000.0,
};

/// How the runs are chosen.
#[derive(Debug, Clone, PartialEq)]
pub enum Design {
    /// The full factorial of the factors' levels; the last factor varies fastest.
    Grid,
    /// `samples` independent draws; run `i` draws from its own stream `i` of a ChaCha8 generator
    /// seeded with `seed`, so a run's values do not depend on which thread or worker draws them.
    MonteCarlo {
        /// Number of runs.
        samples: usize,
        /// Seed of the generator; equal seeds give equal runs.
        seed: u64,
    },
}

/// The solver every run uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolverChoice {
    /// The exact modal solver (`solver = "exact"`, the default).
    Exact,
    /// Newmark-β (`solver = "newmark"`), internal step `newmark.step` or else the spec's `step`.
    Newmark,
}

/// What a factor sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Key {
    /// A parameter of the table ([`crate::parameter`]) other than `solver`, which a spec sets
    /// once at its top level: `<body>.m`, `<disc>.k`, `alpha`, `cushion`, `gravity`, …
    Parameter(Parameter),
    /// `critical_time`: duration t_c of the ramp pulse (s).
    CriticalTime,
    /// `tail_height`: height H the ramp lifts the seat by in t_c (m).
    TailHeight,
    /// `tail_distance`: cockpit-to-tail distance L (m); with `speed` it sets t_c.
    TailDistance,
    /// `speed`: flight speed V (m/s); with `tail_distance` it sets t_c.
    Speed,
    /// `ejected_mass`: mass in the drag equation (kg): occupant, seat and equipment.
    EjectedMass,
    /// `pulse.file`: a CSV pulse (time in s, acceleration in m/s²) instead of the ramp.
    PulseFile,
    /// `pulse.scale`: factor applied to the CSV pulse's acceleration.
    PulseScale,
    /// `occupant.percentile`: Hybrid III size (5, 50 or 95) the subject is scaled to.
    OccupantPercentile,
}

/// The type of a factor's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A real number, in the factor's unit.
    Number,
    /// `true` or `false`.
    Bool,
    /// A file path; its column holds the index of the file in the factor's list.
    File,
}

impl Key {
    /// The key a factor name stands for (`alpha`, `Head.m`, `L5_S1.k`, …); `None` if unknown.
    pub fn parse(name: &str) -> Option<Key> {
        if let Some(parameter) = Parameter::parse(name).filter(|p| *p != Parameter::Solver) {
            return Some(Key::Parameter(parameter));
        }
        Some(match name {
            "critical_time" => Key::CriticalTime,
            "tail_height" => Key::TailHeight,
            "tail_distance" => Key::TailDistance,
            "speed" => Key::Speed,
            "ejected_mass" => Key::EjectedMass,
            "pulse.file" => Key::PulseFile,
            "pulse.scale" => Key::PulseScale,
            "occupant.percentile" => Key::OccupantPercentile,
            _ => return None,
        })
    }

    /// The type of the key's values: boolean for `cushion`, a file for `pulse.file`, else a
    /// number.
    pub fn kind(self) -> Kind {
        match self {
            Key::Parameter(p) => match p.spec().start {
                parameter::Value::Boolean(_) => Kind::Bool,
                parameter::Value::Real(_) | parameter::Value::Integer(_) => Kind::Number,
            },
            Key::PulseFile => Kind::File,
            Key::CriticalTime
            | Key::TailHeight
            | Key::TailDistance
            | Key::Speed
            | Key::EjectedMass
            | Key::PulseScale
            | Key::OccupantPercentile => Kind::Number,
        }
    }

    /// The SI unit of a factor's values, as an axis label shows it (`""` for pure numbers).
    pub fn unit(self) -> &'static str {
        match self {
            // The table's unit, in the form an axis label shows it.
            Key::Parameter(p) => match p.spec().unit {
                "N.s/m" => "N·s/m",
                "m/s2" => "m/s²",
                unit => unit,
            },
            Key::EjectedMass => "kg",
            Key::CriticalTime => "s",
            Key::TailHeight | Key::TailDistance => "m",
            Key::Speed => "m/s",
            Key::PulseFile | Key::PulseScale | Key::OccupantPercentile => "",
        }
    }

    /// The valid range of a numeric factor.
    pub fn range(self) -> Range {
        match self {
            Key::Parameter(p) => p.range().unwrap_or(Range {
                min: f64::NEG_INFINITY,
                max: f64::INFINITY,
            }),
            Key::CriticalTime => CRITICAL_TIME,
            Key::TailHeight => TAIL_HEIGHT,
            Key::TailDistance => TAIL_DISTANCE,
            Key::Speed => SPEED,
            Key::EjectedMass => EJECTED_MASS,
            Key::PulseScale => PULSE_SCALE,
            Key::OccupantPercentile => Range {
                min: 5.0,
                max: 95.0,
            },
            Key::PulseFile => Range {
                min: f64::NEG_INFINITY,
                max: f64::INFINITY,
            },
        }
    }
}

/// One value of a factor in one run.
#[derive(Debug, Clone, PartialEq)]
pub enum Level {
    /// A number, in the factor's unit.
    Number(f64),
    /// On or off (`cushion`).
    Bool(bool),
    /// Index into the factor's list of files.
    File(usize),
}

impl Level {
    /// The value as written to a numeric column (booleans as 0/1, files as their index).
    pub fn as_f64(&self) -> f64 {
        match self {
            Level::Number(x) => *x,
            Level::Bool(b) => f64::from(u8::from(*b)),
            Level::File(i) => *i as f64,
        }
    }
}

/// How a factor's value is chosen.
#[derive(Debug, Clone, PartialEq)]
pub enum Levels {
    /// Grid levels, or equally likely choices in Monte Carlo.
    List(Vec<Level>),
    /// Uniform between `low` and `high`, in the factor's unit.
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal, truncated to the factor's range, in the factor's unit.
    Normal {
        /// Mean of the untruncated distribution.
        mean: f64,
        /// Standard deviation of the untruncated distribution.
        sd: f64,
    },
    /// X = exp(Y), Y normal with mean `mu` and standard deviation `sigma`.
    LogNormal {
        /// Mean of ln X (ln of the median of X in the factor's unit).
        mu: f64,
        /// Standard deviation of ln X.
        sigma: f64,
    },
}

/// One key that varies between runs, with its levels or distribution.
#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    /// The name as in the spec (and the results' column).
    pub name: String,
    /// What it sets.
    pub key: Key,
    /// The values it takes.
    pub levels: Levels,
}

/// A parsed and validated study specification.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    /// How the runs are chosen (`runs`).
    pub design: Design,
    /// End time of every run (s), a whole number of `step`s.
    pub stop_time: f64,
    /// Sampling interval of every run (s); also Newmark's internal step unless `newmark.step`
    /// is a factor.
    pub step: f64,
    /// The solver every run uses.
    pub solver: SolverChoice,
    /// A subject file instead of the paper's subject.
    pub subject: Option<PathBuf>,
    /// Whole-body mass (kg) of the person in `subject`, the reference of occupant scaling.
    pub subject_mass: Option<f64>,
    /// Files named by `pulse.file`, absolute or relative to the spec's directory.
    pub pulse_files: Vec<PathBuf>,
    /// The factors, in the spec's order.
    pub factors: Vec<Factor>,
}

/// `stop_time` when the spec gives none (s).
pub const DEFAULT_STOP_TIME: f64 = 0.5;
/// `step` when the spec gives none (s).
pub const DEFAULT_STEP: f64 = 1e-3;
/// Most samples per run (stop_time / step), as the CLI's `eject`.
const MAX_SAMPLES: f64 = 2e7;
/// Most runs one study may have.
const MAX_RUNS: f64 = 1e9;

fn refuse(key: &str, why: impl std::fmt::Display) -> Error {
    Error::InvalidParameter(format!("`{key}`: {why}"))
}

impl Spec {
    /// Parses TOML text; relative paths are taken from `base` (the spec file's directory).
    pub fn from_toml_str(text: &str, base: &Path) -> Result<Spec, Error> {
        let table: Table = toml::from_str(text)
            .map_err(|e| Error::InvalidParameter(format!("malformed study spec: {e}")))?;
        Self::from_table(&table, base)
    }

    /// Parses JSON text shaped like the TOML file.
    pub fn from_json_str(text: &str, base: &Path) -> Result<Spec, Error> {
        let table: Table = serde_json::from_str(text)
            .map_err(|e| Error::InvalidParameter(format!("malformed study spec: {e}")))?;
        Self::from_table(&table, base)
    }

    /// Reads a `.toml` (or `.json`) spec file.
    pub fn from_file(path: &Path) -> Result<Spec, Error> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Io(format!("cannot read study spec {}: {e}", path.display())))?;
        let base = path.parent().unwrap_or(Path::new("."));
        match path.extension().and_then(|e| e.to_str()) {
            Some("json") => Self::from_json_str(&text, base),
            _ => Self::from_toml_str(&text, base),
        }
    }

    /// Parses and validates a spec already read into a table; relative paths are taken from
    /// `base`.
    pub fn from_table(table: &Table, base: &Path) -> Result<Spec, Error> {
        const KNOWN: [&str; 9] = [
            "runs",
            "samples",
            "seed",
            "stop_time",
            "step",
            "solver",
            "subject",
            "subject_mass",
            "factors",
        ];
        if let Some(unknown) = table.keys().find(|k| !KNOWN.contains(&k.as_str())) {
            return Err(refuse(
                unknown,
                format!("unknown key; a study spec has {}", KNOWN.join(", ")),
            ));
        }
        let design = match table.get("runs").map(|v| (v, v.as_str())) {
            Some((_, Some("grid"))) => {
                for key in ["samples", "seed"] {
                    if table.contains_key(key) {
                        return Err(refuse(key, "only for runs = \"monte-carlo\""));
                    }
                }
                Design::Grid
            }
            Some((_, Some("monte-carlo"))) => {
                let samples = integer(table, "samples")?
                    .ok_or_else(|| refuse("samples", "monte-carlo needs samples = N"))?;
                if samples < 1 || samples as f64 > MAX_RUNS {
                    return Err(refuse(
                        "samples",
                        format!("must be 1 to 1e9, got {samples}"),
                    ));
                }
                let seed = integer(table, "seed")?
                    .ok_or_else(|| refuse("seed", "monte-carlo needs seed = S"))?;
                if seed < 0 {
                    return Err(refuse("seed", format!("must be non-negative, got {seed}")));
                }
                Design::MonteCarlo {
                    samples: samples as usize,
                    seed: seed as u64,
                }
            }
            Some((v, _)) => {
                return Err(refuse(
                    "runs",
                    format!("must be \"grid\" or \"monte-carlo\", got {}", shown(v)),
                ));
            }
            None => return Err(refuse("runs", "missing: \"grid\" or \"monte-carlo\"")),
        };
        let stop_time = number(table, "stop_time")?.unwrap_or(DEFAULT_STOP_TIME);
        let step = number(table, "step")?.unwrap_or(DEFAULT_STEP);
        if !(step.is_finite() && step > 0.0) {
            return Err(refuse("step", format!("must be positive, got {step:?}")));
        }
        if !(stop_time.is_finite() && stop_time > 0.0) {
            return Err(refuse(
                "stop_time",
                format!("must be positive, got {stop_time:?}"),
            ));
        }
        let samples = (stop_time / step).round();
        if samples > MAX_SAMPLES || (samples * step - stop_time).abs() > 1e-9 * stop_time {
            return Err(refuse(
                "stop_time",
                format!(
                    "{stop_time:?} s must be a whole number (at most 2e7) of steps of {step:?} s"
                ),
            ));
        }
        let solver = match table.get("solver") {
            None => SolverChoice::Exact,
            Some(v) => match v.as_str() {
                Some("exact") => SolverChoice::Exact,
                Some("newmark") => SolverChoice::Newmark,
                _ => {
                    return Err(refuse(
                        "solver",
                        format!("must be \"exact\" or \"newmark\", got {}", shown(v)),
                    ));
                }
            },
        };
        let subject = match table.get("subject") {
            None => None,
            Some(Value::String(s)) => Some(base.join(s)),
            Some(v) => {
                return Err(refuse(
                    "subject",
                    format!("must be a file path, got {}", shown(v)),
                ));
            }
        };
        let subject_mass = number(table, "subject_mass")?;
        if let Some(m) = subject_mass {
            if subject.is_none() {
                return Err(refuse(
                    "subject_mass",
                    "only with a subject file (the paper's subject has its own reference mass)",
                ));
            }
            if !OCCUPANT_MASS.contains(m) {
                return Err(refuse("subject_mass", out_of(m, OCCUPANT_MASS)));
            }
        }
        let mut spec = Spec {
            design,
            stop_time,
            step,
            solver,
            subject,
            subject_mass,
            pulse_files: Vec::new(),
            factors: Vec::new(),
        };
        match table.get("factors") {
            Some(Value::Table(factors)) => {
                let mut flat = Vec::new();
                flatten(factors, "", &mut flat);
                for (name, value) in flat {
                    let factor = spec.parse_factor(&name, value, base)?;
                    spec.factors.push(factor);
                }
            }
            Some(v) => {
                return Err(refuse(
                    "factors",
                    format!("must be a table, got {}", shown(v)),
                ));
            }
            None => {}
        }
        spec.check_combinations()?;
        let runs = spec.run_count_f64();
        if runs > MAX_RUNS {
            return Err(refuse("factors", format!("{runs} runs is more than 1e9")));
        }
        Ok(spec)
    }

    fn parse_factor(&mut self, name: &str, value: &Value, base: &Path) -> Result<Factor, Error> {
        let key = Key::parse(name).ok_or_else(|| {
            let parameters: Vec<String> = Parameter::all()
                .filter(|p| {
                    !matches!(
                        p,
                        Parameter::Mass(_) | Parameter::Stiffness(_) | Parameter::OccupantMass
                    )
                })
                .filter(|p| Key::parse(&p.name()).is_some())
                .map(Parameter::name)
                .collect();
            refuse(
                name,
                format!(
                    "unknown factor; factors are the FMU's parameters (`<body>.m`, `<disc>.k`, \
                     {}), the pulse's (critical_time, tail_height, tail_distance, speed, \
                     ejected_mass, pulse.file, pulse.scale) and the occupant's (occupant.mass, \
                     occupant.percentile)",
                    parameters.join(", ")
                ),
            )
        })?;
        let monte_carlo = matches!(self.design, Design::MonteCarlo { .. });
        let levels = match value {
            Value::Table(t) => {
                if !monte_carlo {
                    return Err(refuse(
                        name,
                        "a distribution needs runs = \"monte-carlo\"; a grid takes a list",
                    ));
                }
                if key.kind() != Kind::Number {
                    return Err(refuse(name, "only a numeric factor takes a distribution"));
                }
                self.parse_distribution(name, key, t)?
            }
            Value::Array(items) => {
                if items.is_empty() {
                    return Err(refuse(name, "an empty list"));
                }
                let levels = items
                    .iter()
                    .map(|v| self.parse_level(name, key, v, base))
                    .collect::<Result<Vec<_>, _>>()?;
                Levels::List(levels)
            }
            single => Levels::List(vec![self.parse_level(name, key, single, base)?]),
        };
        Ok(Factor {
            name: name.to_string(),
            key,
            levels,
        })
    }

    fn parse_level(
        &mut self,
        name: &str,
        key: Key,
        v: &Value,
        base: &Path,
    ) -> Result<Level, Error> {
        match key.kind() {
            Kind::Bool => match v {
                Value::Boolean(b) => Ok(Level::Bool(*b)),
                _ => Err(refuse(
                    name,
                    format!("must be true or false, got {}", shown(v)),
                )),
            },
            Kind::File => match v {
                Value::String(s) => {
                    self.pulse_files.push(base.join(s));
                    Ok(Level::File(self.pulse_files.len() - 1))
                }
                _ => Err(refuse(
                    name,
                    format!("must be a file path, got {}", shown(v)),
                )),
            },
            Kind::Number => {
                let x = as_number(v)
                    .ok_or_else(|| refuse(name, format!("must be a number, got {}", shown(v))))?;
                if key == Key::OccupantPercentile {
                    if !PERCENTILES.iter().any(|p| p.percentile == x) {
                        return Err(refuse(
                            name,
                            format!(
                                "must be 5 (female), 50 or 95 (male), the Hybrid III sizes, got {x:?}"
                            ),
                        ));
                    }
                } else if !key.range().contains(x) {
                    return Err(refuse(name, out_of(x, key.range())));
                }
                Ok(Level::Number(x))
            }
        }
    }

    fn parse_distribution(&self, name: &str, key: Key, t: &Table) -> Result<Levels, Error> {
        let (kind, params) = match t.iter().next() {
            Some((k, v)) if t.len() == 1 => (k.as_str(), v),
            _ => {
                return Err(refuse(
                    name,
                    "a distribution is one of { uniform = [low, high] }, { normal = [mean, sd] }, \
                     { lognormal = [mu, sigma] }",
                ));
            }
        };
        let pair = params
            .as_array()
            .filter(|a| a.len() == 2)
            .and_then(|a| Some((as_number(&a[0])?, as_number(&a[1])?)))
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .ok_or_else(|| {
                refuse(
                    name,
                    format!("{kind} takes two finite numbers, got {}", shown(params)),
                )
            })?;
        let range = key.range();
        if key == Key::OccupantPercentile {
            return Err(refuse(name, "a percentile takes a list of 5, 50, 95"));
        }
        let levels = match kind {
            "uniform" => {
                let (low, high) = pair;
                if low >= high || !range.contains(low) || !range.contains(high) {
                    return Err(refuse(
                        name,
                        format!(
                            "uniform needs low < high inside [{:?}, {:?}], got [{low:?}, {high:?}]",
                            range.min, range.max
                        ),
                    ));
                }
                Levels::Uniform { low, high }
            }
            "normal" => {
                let (mean, sd) = pair;
                if sd <= 0.0 || !range.contains(mean) {
                    return Err(refuse(
                        name,
                        format!(
                            "normal needs sd > 0 and a mean inside [{:?}, {:?}], got [{mean:?}, {sd:?}]",
                            range.min, range.max
                        ),
                    ));
                }
                Levels::Normal { mean, sd }
            }
            "lognormal" => {
                let (mu, sigma) = pair;
                if sigma <= 0.0 || !range.contains(mu.exp()) {
                    return Err(refuse(
                        name,
                        format!(
                            "lognormal [mu, sigma] of ln X needs sigma > 0 and a median exp(mu) \
                             inside [{:?}, {:?}], got [{mu:?}, {sigma:?}]",
                            range.min, range.max
                        ),
                    ));
                }
                Levels::LogNormal { mu, sigma }
            }
            other => {
                return Err(refuse(
                    name,
                    format!("unknown distribution `{other}`; use uniform, normal or lognormal"),
                ));
            }
        };
        Ok(levels)
    }

    fn check_combinations(&self) -> Result<(), Error> {
        let has = |k: Key| self.factors.iter().any(|f| f.key == k);
        let name = |k: Key| {
            self.factors
                .iter()
                .find(|f| f.key == k)
                .map(|f| f.name.as_str())
        };
        // `"cushion.k"` and `cushion = { k = ... }` are two TOML keys but one factor.
        for (i, f) in self.factors.iter().enumerate() {
            if self.factors[..i].iter().any(|g| g.key == f.key) {
                return Err(refuse(&f.name, "is given twice"));
            }
        }
        let conflicts = [
            (Key::CriticalTime, Key::TailDistance),
            (Key::CriticalTime, Key::Speed),
            (
                Key::Parameter(Parameter::OccupantMass),
                Key::OccupantPercentile,
            ),
        ];
        for (a, b) in conflicts {
            if has(a) && has(b) {
                return Err(refuse(
                    name(b).unwrap_or_default(),
                    format!("conflicts with `{}`", name(a).unwrap_or_default()),
                ));
            }
        }
        let needs = [
            (Key::TailDistance, Key::Speed),
            (Key::Speed, Key::TailDistance),
            (Key::EjectedMass, Key::TailDistance),
            (Key::PulseScale, Key::PulseFile),
        ];
        for (a, b) in needs {
            if has(a) && !has(b) {
                let wanted = match b {
                    Key::Speed => "speed",
                    Key::TailDistance => "tail_distance",
                    _ => "pulse.file",
                };
                return Err(refuse(
                    name(a).unwrap_or_default(),
                    format!("needs `{wanted}` as well"),
                ));
            }
        }
        if has(Key::PulseFile) {
            for k in [
                Key::CriticalTime,
                Key::TailHeight,
                Key::TailDistance,
                Key::Speed,
            ] {
                if let Some(n) = name(k) {
                    return Err(refuse(
                        n,
                        "a ramp factor cannot vary a CSV pulse (`pulse.file`)",
                    ));
                }
            }
        }
        for f in &self.factors {
            let Key::Parameter(p) = f.key else { continue };
            if p.needs_newmark() && self.solver != SolverChoice::Newmark {
                return Err(refuse(&f.name, "needs solver = \"newmark\""));
            }
            // A setting turns its switches on (`Parameters::apply`); a level that turns one off
            // would leave the setting doing nothing in those runs.
            for switch in p.implied_switches() {
                let off = self.factors.iter().find(|g| {
                    g.key == Key::Parameter(switch)
                        && matches!(&g.levels, Levels::List(l) if l.contains(&Level::Bool(false)))
                });
                if let Some(off) = off {
                    return Err(Error::InvalidParameter(parameters::switched_off(
                        &format!("`{}`", f.name),
                        switch,
                        &format!("`{} = false`", off.name),
                    )));
                }
            }
        }
        if self.subject.is_some()
            && self.subject_mass.is_none()
            && (has(Key::Parameter(Parameter::OccupantMass)) || has(Key::OccupantPercentile))
        {
            return Err(refuse(
                "subject_mass",
                "scaling a subject file to an occupant needs that subject's whole-body mass",
            ));
        }
        Ok(())
    }

    fn run_count_f64(&self) -> f64 {
        match self.design {
            Design::MonteCarlo { samples, .. } => samples as f64,
            Design::Grid => self
                .factors
                .iter()
                .map(|f| match &f.levels {
                    Levels::List(l) => l.len() as f64,
                    _ => 1.0,
                })
                .product(),
        }
    }

    /// Number of runs.
    pub fn run_count(&self) -> usize {
        self.run_count_f64() as usize
    }

    /// The factors' values in run `run` (< `run_count()`), in factor order.
    pub fn levels_of_run(&self, run: usize) -> Result<Vec<Level>, Error> {
        match self.design {
            Design::Grid => {
                // Mixed radix, last factor fastest: run order is that of nested loops.
                let mut rest = run;
                let mut levels = vec![Level::Number(0.0); self.factors.len()];
                for (i, f) in self.factors.iter().enumerate().rev() {
                    let Levels::List(list) = &f.levels else {
                        unreachable!("grid factors are lists")
                    };
                    levels[i] = list[rest % list.len()].clone();
                    rest /= list.len();
                }
                Ok(levels)
            }
            Design::MonteCarlo { seed, .. } => {
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                rng.set_stream(run as u64);
                self.factors.iter().map(|f| sample(f, &mut rng)).collect()
            }
        }
    }
}

/// Draws one value; a continuous distribution is truncated to the factor's valid range (a
/// stiffness below zero does not exist), by rejection.
fn sample(factor: &Factor, rng: &mut ChaCha8Rng) -> Result<Level, Error> {
    let range = factor.key.range();
    let draw = |rng: &mut ChaCha8Rng| -> f64 {
        match factor.levels {
            Levels::Uniform { low, high } => Uniform::new_inclusive(low, high)
                .expect("checked low < high")
                .sample(rng),
            Levels::Normal { mean, sd } => {
                Normal::new(mean, sd).expect("checked sd > 0").sample(rng)
            }
            Levels::LogNormal { mu, sigma } => LogNormal::new(mu, sigma)
                .expect("checked sigma > 0")
                .sample(rng),
            Levels::List(_) => unreachable!("lists are chosen from"),
        }
    };
    if let Levels::List(list) = &factor.levels {
        let i = Uniform::new(0, list.len())
            .expect("non-empty list")
            .sample(rng);
        return Ok(list[i].clone());
    }
    for _ in 0..1000 {
        let x = draw(rng);
        if range.contains(x) {
            return Ok(Level::Number(x));
        }
    }
    Err(refuse(
        &factor.name,
        format!(
            "1000 draws in a row fell outside [{:?}, {:?}]: the distribution lies outside the valid range",
            range.min, range.max
        ),
    ))
}

/// Nested tables (`cushion.k = ...` written unquoted) become dotted names; any other table (a
/// distribution) is a value.
fn flatten<'a>(table: &'a Table, prefix: &str, out: &mut Vec<(String, &'a Value)>) {
    for (k, v) in table {
        let name = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            Value::Table(t)
                if t.iter().all(|(child, value)| {
                    value.is_table() || Key::parse(&format!("{name}.{child}")).is_some()
                }) =>
            {
                flatten(t, &name, out)
            }
            _ => out.push((name, v)),
        }
    }
}

/// A spec value as a message shows it: numbers in their shortest round-trip form (`1e300`, where
/// TOML's own writer gives 301 digits), arrays and tables element by element, the rest as TOML.
fn shown(v: &Value) -> String {
    let join = |items: Vec<String>| items.join(", ");
    match v {
        Value::Float(x) => format!("{x:?}"),
        Value::Array(a) => format!("[{}]", join(a.iter().map(shown).collect())),
        Value::Table(t) => format!(
            "{{ {} }}",
            join(
                t.iter()
                    .map(|(k, v)| format!("{k} = {}", shown(v)))
                    .collect()
            )
        ),
        other => other.to_string(),
    }
}

fn as_number(v: &Value) -> Option<f64> {
    match v {
        Value::Float(x) => Some(*x),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

fn number(table: &Table, key: &str) -> Result<Option<f64>, Error> {
    table
        .get(key)
        .map(|v| {
            as_number(v).ok_or_else(|| refuse(key, format!("must be a number, got {}", shown(v))))
        })
        .transpose()
}

fn integer(table: &Table, key: &str) -> Result<Option<i64>, Error> {
    table
        .get(key)
        .map(|v| match v {
            Value::Integer(i) => Ok(*i),
            // JSON from Python may carry 1000.0 for 1000.
            Value::Float(x) if x.fract() == 0.0 && x.abs() < 9e15 => Ok(*x as i64),
            _ => Err(refuse(
                key,
                format!("must be a whole number, got {}", shown(v)),
            )),
        })
        .transpose()
}

fn out_of(x: f64, range: Range) -> String {
    format!(
        "{x:?} is outside the valid range [{:?}, {:?}]",
        range.min, range.max
    )
}
