//! From command-line options to a model, a pulse and a run, and the run itself.

use spine_ejection::ejection::{EJECTED_MASS, Ejection};
use spine_ejection::filter::ChannelFrequencyClass;
use spine_ejection::model::STANDARD_GRAVITY;
use spine_ejection::occupant;
use spine_ejection::parameter::{SOLVER_EXACT, SOLVER_NEWMARK, Value};
use spine_ejection::parameters::SettingError;
use spine_ejection::pulse::AccelerationUnit;
use spine_ejection::study::runner::{HISTORY_SAMPLE_BYTES, MAX_HISTORY_BYTES, MAX_HISTORY_SAMPLES};
use spine_ejection::{
    History, Outputs, Parameter, Parameters, Pulse, Solver, SpineModel, Subject, simulate,
};

use super::{
    CliError, CliResult, ModelArgs, PulseArgs, PulseUnit, RunArgs, ScenarioArgs, SolverKind,
};

/// The paper's default scenario (MODEL.md).
pub const DEFAULT_CRITICAL_TIME: f64 = 0.25;
pub const DEFAULT_TAIL_HEIGHT: f64 = 2.0;
pub const DEFAULT_STOP_TIME: f64 = 0.5;

/// Everything needed for one run, with a description of each part for the report.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub model: SpineModel,
    pub solver: Solver,
    pub pulse: Pulse,
    /// The pulse as read, before a CFC filter (with `--filter-cfc` only).
    pub raw_pulse: Option<Pulse>,
    /// A short name of the pulse for figure titles: the ramp's t_c and H, or the file and filter.
    pub pulse_label: String,
    pub stop_time: f64,
    pub step: f64,
    /// (label, text) lines describing the scenario.
    pub description: Vec<(String, String)>,
}

impl Scenario {
    pub fn from_args(args: &ScenarioArgs) -> CliResult<Scenario> {
        let mut description = Vec::new();
        let (pulse, raw_pulse, pulse_label) = build_pulse(&args.pulse, &mut description)?;
        let (model, parameters) = build_model(&args.model, Some(&args.run), &mut description)?;
        let (solver, step, stop_time) =
            build_run(&args.run, &parameters, &pulse, &mut description)?;
        Ok(Scenario {
            model,
            solver,
            pulse,
            raw_pulse,
            pulse_label,
            stop_time,
            step,
            description,
        })
    }

    pub fn simulate(&self) -> CliResult<History> {
        Ok(simulate(
            self.model.clone(),
            self.solver,
            &self.pulse,
            self.stop_time,
            self.step,
        )?)
    }

    /// The model alone (for `modes`), describing it into `description`.
    pub fn model_from_args(
        args: &ModelArgs,
        description: &mut Vec<(String, String)>,
    ) -> CliResult<SpineModel> {
        Ok(build_model(args, None, description)?.0)
    }

    pub fn has_cushion(&self) -> bool {
        self.model.options().cushion.is_some()
    }
}

/// The pulse, the pulse before filtering (if filtered) and a short label for figure titles.
fn build_pulse(
    args: &PulseArgs,
    description: &mut Vec<(String, String)>,
) -> CliResult<(Pulse, Option<Pulse>, String)> {
    if let Some(path) = &args.pulse {
        let unit = match args.pulse_unit {
            PulseUnit::StandardGravity => AccelerationUnit::StandardGravity,
            PulseUnit::MetresPerSecondSquared => AccelerationUnit::MetresPerSecondSquared,
        };
        let mut pulse = Pulse::from_csv(path, unit)?;
        let mut raw = None;
        let file = path.file_name().map_or_else(
            || path.display().to_string(),
            |f| f.to_string_lossy().into_owned(),
        );
        let mut label = format!("pulse file {file}");
        if let Some(cfc) = args.filter_cfc {
            let filtered = pulse.filtered(ChannelFrequencyClass::from_number(cfc)?)?;
            raw = Some(std::mem::replace(&mut pulse, filtered));
            label.push_str(&format!(", SAE J211 CFC {cfc} filtered"));
            description.push((
                "filter".into(),
                format!("SAE J211 CFC {cfc}, forward and backward (no phase shift)"),
            ));
        }
        let (peak, at) = peak_of_pulse(&pulse);
        description.push((
            "pulse".into(),
            format!(
                "{} (acceleration in {}), {} samples to {} s, peak {:.2} g ({:.1} m/s²) at {:.1} ms",
                path.display(),
                match args.pulse_unit {
                    PulseUnit::StandardGravity => "g",
                    PulseUnit::MetresPerSecondSquared => "m/s²",
                },
                pulse.breakpoints().len(),
                fmt_g(pulse.end_time()),
                peak / STANDARD_GRAVITY,
                peak,
                at * 1e3
            ),
        ));
        return Ok((pulse, raw, label));
    }
    let height = args.tail_height.unwrap_or(DEFAULT_TAIL_HEIGHT);
    let critical_time = match (args.critical_time, args.tail_distance, args.speed) {
        (Some(t), _, _) => t,
        (None, Some(l), Some(v)) => {
            let mut ejection = Ejection::new(l, v);
            ejection.mass = args.ejected_mass.unwrap_or(EJECTED_MASS);
            let t = ejection.critical_time()?;
            description.push((
                "critical time".into(),
                format!(
                    "t_c = {t:.4} s for L = {} m at V = {} m/s (ejected mass {} kg, C_d = {}, \
                     ρ = {} kg/m³, A = {} m²)",
                    fmt_g(l),
                    fmt_g(v),
                    fmt_g(ejection.mass),
                    fmt_g(ejection.drag_coefficient),
                    fmt_g(ejection.air_density),
                    fmt_g(ejection.frontal_area)
                ),
            ));
            t
        }
        _ => DEFAULT_CRITICAL_TIME,
    };
    let pulse = spine_ejection::study::runner::checked_ramp(height, critical_time)?;
    let Pulse::Ramp { rate, duration } = pulse else {
        unreachable!("Pulse::ramp makes a ramp")
    };
    description.push((
        "pulse".into(),
        format!(
            "ramp a = k0·t for 0 ≤ t ≤ t_c = {} s, lifting the seat H = {} m: k0 = 6H/t_c³ = {:.1} m/s³ \
             ({:.1} g/s), peak {:.2} g ({:.1} m/s²)",
            fmt_g(duration),
            fmt_g(height),
            rate,
            rate / STANDARD_GRAVITY,
            rate * duration / STANDARD_GRAVITY,
            rate * duration
        ),
    ));
    let label = format!("ramp t_c = {} s, H = {} m", fmt_g(duration), fmt_g(height));
    Ok((pulse, None, label))
}

/// The model, and the parameters it was built from (the run's too, with `run`).
fn build_model(
    args: &ModelArgs,
    run: Option<&RunArgs>,
    description: &mut Vec<(String, String)>,
) -> CliResult<(SpineModel, Parameters)> {
    let subject = match &args.subject {
        Some(path) => {
            let subject = Subject::from_file(path)?;
            description.push((
                "subject".into(),
                format!(
                    "{} (total mass {:.2} kg)",
                    path.display(),
                    subject.total_mass()
                ),
            ));
            subject
        }
        None => {
            let subject = Subject::paper();
            description.push((
                "subject".into(),
                format!(
                    "the paper's Tables I and II (total mass {:.2} kg), Rayleigh α = {} 1/s, β = {} s",
                    subject.total_mass(),
                    fmt_g(subject.alpha),
                    fmt_g(subject.beta)
                ),
            ));
            subject
        }
    };
    let (labels, settings) = settings(args, run)?;
    let start = Parameters::from_start_values();
    let mut parameters = Parameters {
        subject,
        // By default one internal Newmark step per output step, within the largest it accepts.
        newmark_step: run.map_or(start.newmark_step, |run| {
            run.step.min(spine_ejection::limits::NEWMARK_STEP.max)
        }),
        ..start
    };
    parameters.apply(&settings).map_err(|e| {
        CliError(match e {
            SettingError::NeedsNewmark { setting } => {
                format!("{} needs --solver newmark", labels[setting])
            }
            e => e.message(&settings, |i| labels[i].clone()),
        })
    })?;
    if parameters.occupant_mass != parameters.reference_body_mass {
        let lambda =
            occupant::length_scale(parameters.reference_body_mass, parameters.occupant_mass)?;
        let scaled = parameters.occupant()?;
        description.push((
            "occupant".into(),
            format!(
                "{} kg, scaled from {} kg by λ = {:.4}: masses ×λ³ (total {:.2} kg, table below), \
                 disc stiffnesses and β ×λ (L5_S1.k = {} N/m, β = {} s), α ×1/λ ({} 1/s)",
                fmt_g(parameters.occupant_mass),
                fmt_g(parameters.reference_body_mass),
                lambda,
                scaled.total_mass(),
                fmt_g(scaled.stiffnesses[scaled.stiffnesses.len() - 1]),
                fmt_g(scaled.beta),
                fmt_g(scaled.alpha)
            ),
        ));
    }
    let options = parameters.options();
    let cushion = if let Some(c) = options.cushion {
        let contact = &options.contact;
        description.push((
            "cushion".into(),
            format!(
                "k = {} N/m, c = {} N·s/m under the pelvis, {}{}",
                fmt_g(c.stiffness),
                fmt_g(c.damping),
                if contact.separation {
                    "pushes only (the occupant may leave it)"
                } else {
                    "linear (pulls as well as pushes)"
                },
                contact.bottoming.map_or(String::new(), |b| format!(
                    ", bottoms out past {} m (+{} N/m)",
                    fmt_g(b.bottom_out),
                    fmt_g(b.stiffness)
                ))
            ),
        ));
        Some(c)
    } else {
        description.push((
            "cushion".into(),
            "none: pelvis strapped rigidly to the seat".into(),
        ));
        None
    };
    debug_assert_eq!(cushion, options.cushion);
    if options.gravity != 0.0 {
        description.push((
            "gravity".into(),
            format!(
                "{} m/s², from static equilibrium (compressions and disc forces include the seated pre-load)",
                fmt_g(options.gravity)
            ),
        ));
    }
    Ok((parameters.model()?, parameters))
}

/// A parameter and the value an option gives it.
type Setting = (Parameter, Value);

/// Every parameter the options set, each with the option that set it for the messages: the
/// dedicated options, then `--set NAME=VALUE` ones through the parameter table (any parameter
/// by its FMU name, a value of its type: a number, `true`/`false`, or a `Solver` item's name).
fn settings(args: &ModelArgs, run: Option<&RunArgs>) -> CliResult<(Vec<String>, Vec<Setting>)> {
    let mut labels = Vec::new();
    let mut settings = Vec::new();
    let mut add = |label: String, parameter: Parameter, value: Value| {
        labels.push(label);
        settings.push((parameter, value));
    };
    for (on, option, parameter) in [
        (args.cushion, "--cushion", Parameter::Cushion),
        (
            args.separation,
            "--separation",
            Parameter::CushionSeparation,
        ),
        (args.bottoming, "--bottoming", Parameter::CushionBottoming),
    ] {
        if on {
            add(option.into(), parameter, Value::Boolean(true));
        }
    }
    let mut numbers = vec![
        (args.cushion_k, "--cushion-k", Parameter::CushionStiffness),
        (args.cushion_c, "--cushion-c", Parameter::CushionDamping),
        (args.bottom_out, "--bottom-out", Parameter::CushionBottomOut),
        (
            args.k_bottom,
            "--k-bottom",
            Parameter::CushionBottomStiffness,
        ),
        (args.gravity, "--gravity", Parameter::Gravity),
        (
            args.occupant_mass,
            "--occupant-mass",
            Parameter::OccupantMass,
        ),
    ];
    if let Some(percentile) = &args.percentile {
        let mass = percentile
            .parse()
            .ok()
            .and_then(|p| occupant::percentile_body_mass(p).ok())
            .ok_or_else(|| CliError(format!("--percentile {percentile}: expected 5, 50 or 95")))?;
        add(
            format!("--percentile {percentile}"),
            Parameter::OccupantMass,
            Value::Real(mass),
        );
    }
    if let Some(run) = run {
        if let Some(solver) = run.solver {
            let (name, item) = match solver {
                SolverKind::Exact => ("exact", SOLVER_EXACT),
                SolverKind::Newmark => ("newmark", SOLVER_NEWMARK),
            };
            add(
                format!("--solver {name}"),
                Parameter::Solver,
                Value::Integer(item),
            );
        }
        numbers.extend([
            (run.newmark_step, "--newmark-step", Parameter::NewmarkStep),
            (
                run.newmark_gamma,
                "--newmark-gamma",
                Parameter::NewmarkGamma,
            ),
            (run.newmark_beta, "--newmark-beta", Parameter::NewmarkBeta),
        ]);
    }
    for (value, option, parameter) in numbers {
        if let Some(x) = value {
            add(format!("{option} {x:?}"), parameter, Value::Real(x));
        }
    }
    for set in &args.set {
        let (name, text) = set
            .split_once('=')
            .ok_or_else(|| CliError(format!("--set {set}: expected NAME=VALUE")))?;
        let parameter = Parameter::parse(name.trim()).ok_or_else(|| {
            CliError(format!(
                "--set {set}: unknown parameter `{name}`; the parameters are `<body>.m`, \
                 `<disc>.k`, {}",
                Parameter::all()
                    .filter(|p| !matches!(p, Parameter::Mass(_) | Parameter::Stiffness(_)))
                    .map(Parameter::name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?;
        let text = text.trim();
        let value = match parameter.spec().start {
            Value::Real(_) => text.parse().ok().map(Value::Real),
            Value::Boolean(_) => text.parse().ok().map(Value::Boolean),
            Value::Integer(_) => match text {
                "exact" => Some(Value::Integer(SOLVER_EXACT)),
                "newmark" => Some(Value::Integer(SOLVER_NEWMARK)),
                _ => text.parse().ok().map(Value::Integer),
            },
        }
        .ok_or_else(|| CliError(format!("--set {set}: `{text}` is not a value of {name}")))?;
        add(format!("--set {set}"), parameter, value);
    }
    Ok((labels, settings))
}

fn build_run(
    args: &RunArgs,
    parameters: &Parameters,
    pulse: &Pulse,
    description: &mut Vec<(String, String)>,
) -> CliResult<(Solver, f64, f64)> {
    let step = args.step;
    if !(step.is_finite() && step > 0.0) {
        return Err(CliError(format!(
            "--step must be finite and positive, got {step:?}"
        )));
    }
    let stop_time = match args.stop_time {
        Some(t) => t,
        None => {
            let wanted = DEFAULT_STOP_TIME.max(2.0 * pulse.end_time());
            // Whole steps, without turning 0.5/1e-4 = 5000.000000000001 into 5001.
            (wanted / step * (1.0 - 1e-12)).ceil() * step
        }
    };
    if !(stop_time.is_finite() && stop_time > 0.0) {
        return Err(CliError(format!(
            "--stop-time must be finite and positive, got {stop_time:?}"
        )));
    }
    // The history is held in memory (for the report, the CSV and the figures): bound it, and
    // check that it can be allocated, so that a long run is refused rather than aborted.
    let samples = (stop_time / step).round();
    let most = MAX_HISTORY_SAMPLES as f64 - 1.0;
    let too_many = |why: String| {
        CliError(format!(
            "{} output samples ({stop_time:?} s every {step:?} s) are too many: {why}; \
             raise --step or shorten --stop-time",
            whole(samples)
        ))
    };
    if samples.is_nan() || samples > most {
        return Err(too_many(format!(
            "their history would take {} GB, beyond the {} GB a run may hold ({} samples)",
            gigabytes(samples * HISTORY_SAMPLE_BYTES as f64),
            gigabytes(MAX_HISTORY_BYTES as f64),
            whole(most)
        )));
    }
    if Vec::<Outputs>::new()
        .try_reserve_exact(samples as usize + 1)
        .is_err()
    {
        return Err(too_many(format!(
            "this machine cannot allocate their history ({} GB)",
            gigabytes(samples * HISTORY_SAMPLE_BYTES as f64)
        )));
    }
    let solver = parameters.solver()?;
    match solver {
        Solver::Newmark {
            parameters,
            max_step,
        } => description.push((
            "solver".into(),
            format!(
                "Newmark-β (γ = {}, β = {}), internal step ≤ {} s, output every {} s to {} s",
                fmt_g(parameters.gamma),
                fmt_g(parameters.beta),
                fmt_g(max_step),
                fmt_g(step),
                fmt_g(stop_time)
            ),
        )),
        Solver::Exact | Solver::ExactDense => description.push((
            "solver".into(),
            format!(
                "exact (matrix exponential), output every {} s to {} s",
                fmt_g(step),
                fmt_g(stop_time)
            ),
        )),
    }
    Ok((solver, step, stop_time))
}

/// Largest |a| of a pulse (signed) and when.
fn peak_of_pulse(pulse: &Pulse) -> (f64, f64) {
    pulse
        .breakpoints()
        .into_iter()
        .flat_map(|t| [(pulse.left_value(t), t), (pulse.right_value(t), t)])
        .fold(
            (0.0, 0.0),
            |best, p| if p.0.abs() > best.0.abs() { p } else { best },
        )
}

/// A value to six significant digits in its shortest round-trip form (`0.25`, `2`, `0.262894`,
/// `1e300` rather than 301 digits).
pub fn fmt_g(v: f64) -> String {
    shortest(format!("{v:.5e}").parse().unwrap_or(v))
}

/// A value in its shortest round-trip form, without a trailing `.0` (`2`, `0.25`, `1e300`).
pub fn shortest(v: f64) -> String {
    let text = format!("{v:?}");
    match text.strip_suffix(".0") {
        Some(whole) => whole.to_owned(),
        None => text,
    }
}

/// A whole number of samples: digits while exact, else the shortest round-trip form (`1e304`).
fn whole(x: f64) -> String {
    if x.abs() < 1e15 {
        format!("{}", x as i64)
    } else {
        format!("{x:?}")
    }
}

/// Bytes as gigabytes to one decimal, in the shortest round-trip form (`3.3`, `1.3e297`).
fn gigabytes(bytes: f64) -> String {
    format!("{:?}", (bytes / 1e8).round() / 10.0)
}
