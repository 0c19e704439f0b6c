//! Command-line interface: argument definitions (clap derive) and dispatch.
//!
//! Every user error (bad file, invalid parameter, unknown option) ends as a one-line message on
//! stderr and a non-zero exit status; none of them panics.

mod critical;
mod eject;
mod frequency;
mod modes;
mod plots;
mod scenario;
mod sweep;
mod table;

use std::fmt;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// Lumped-mass model of the human spine under aircraft seat ejection
/// (Unnikrishnan & Shankar): head, 24 vertebrae and pelvis joined by 25 axial disc
/// spring-dampers, driven by the seat's vertical acceleration. SI units throughout.
#[derive(Debug, Parser)]
#[command(
    name = "spine-ejection",
    version,
    about = "Lumped-mass model of the human spine under aircraft seat ejection, with FMI 2.0 and \
             FMI 3.0 FMUs (Co-Simulation and Model Exchange)",
    long_about = None
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate an ejection (by default the paper's: t_c = 0.25 s, H = 2 m, to 0.5 s) and print
    /// the peak disc compressions, disc and body forces, seat force and DRI.
    Eject(EjectArgs),
    /// Table of the critical ejection time t_c over flight speeds and tail distances (paper Fig. 1).
    CriticalTime(CriticalTimeArgs),
    /// Natural frequencies, modal damping ratios and (optionally) mode shapes of the model.
    Modes(ModesArgs),
    /// Seated apparent mass and seat-to-head transmissibility in vertical vibration (magnitude
    /// and phase, 0.5 to 30 Hz by default): a table, and optionally a CSV file and a figure
    /// against the measured human range.
    FrequencyResponse(FrequencyResponseArgs),
    /// Print the built-in subject (the paper's Tables I and II) as TOML: a template for a
    /// `--subject` file.
    Subject(SubjectArgs),
    /// Write all figures (paper Figs. 1, 2, 5, 6, the disc forces and the seat pulse with DRI) as
    /// SVG into DIR.
    Plots(PlotsArgs),
    /// Run a design study (a grid or Monte Carlo sample of pulse, occupant and model factors,
    /// from a TOML spec) on all cores: one CSV row of peaks and injury measures per run, and a
    /// summary of the limits' exceedance and the factors' influence.
    Sweep(SweepArgs),
}

/// How the seat is driven: the paper's ramp (from H and t_c, or t_c from L and V), or a file.
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Seat pulse")]
pub struct PulseArgs {
    /// Tail height H the seat must clear (m); the ramp a = k0·t with k0 = 6H/t_c³ lifts the
    /// seat by H in t_c [default: 2.0]
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub tail_height: Option<f64>,
    /// Critical time t_c (s): duration of the ramp [default: 0.25]
    #[arg(long, value_name = "S", allow_negative_numbers = true,
          conflicts_with_all = ["tail_distance", "speed"])]
    pub critical_time: Option<f64>,
    /// Cockpit-to-tail distance L (m): with --speed, t_c is computed from the drag equation
    #[arg(
        long,
        value_name = "M",
        allow_negative_numbers = true,
        requires = "speed"
    )]
    pub tail_distance: Option<f64>,
    /// Flight speed V (m/s), with --tail-distance
    #[arg(
        long,
        value_name = "M/S",
        allow_negative_numbers = true,
        requires = "tail_distance"
    )]
    pub speed: Option<f64>,
    /// Ejected mass (kg) in the drag equation, with --tail-distance and --speed [default: 100]
    #[arg(
        long,
        value_name = "KG",
        allow_negative_numbers = true,
        requires = "tail_distance"
    )]
    pub ejected_mass: Option<f64>,
    /// Seat acceleration from a CSV file: time (s) and acceleration (positive up) as the first
    /// two columns, linearly interpolated, zero outside. A first row of numbers is the first
    /// sample, a first row of names a header; a first row mixing the two is refused. Lines
    /// starting with # are comments
    #[arg(long, value_name = "FILE",
          conflicts_with_all = ["tail_height", "critical_time", "tail_distance", "speed"])]
    pub pulse: Option<PathBuf>,
    /// Unit of the acceleration column of --pulse
    #[arg(long, value_name = "UNIT", value_enum, default_value_t = PulseUnit::MetresPerSecondSquared, requires = "pulse")]
    pub pulse_unit: PulseUnit,
    /// Filter --pulse with the SAE J211 phaseless channel frequency class filter (60, 180, 600
    /// or 1000) before use, as test engineers do before computing DRI; the pulse must be
    /// uniformly sampled
    #[arg(long, value_name = "CFC", requires = "pulse")]
    pub filter_cfc: Option<u32>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PulseUnit {
    /// standard gravity, 9.80665 m/s²
    #[value(name = "g")]
    StandardGravity,
    /// m/s²
    #[value(name = "m/s2", alias = "SI")]
    MetresPerSecondSquared,
}

/// Who sits in the seat, and the model's options beyond the paper.
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Model")]
pub struct ModelArgs {
    /// Subject file (.json or .toml; `spine-ejection subject` prints a template) instead of the
    /// paper's Tables I and II
    #[arg(long, value_name = "FILE")]
    pub subject: Option<PathBuf>,
    /// Put a seat cushion (buttock tissue, spring-damper) under the pelvis, which then moves:
    /// Van Toen et al. (2012) mean, 180.5 kN/m and 3.13 kN·s/m, unless --cushion-k/-c are given
    #[arg(long)]
    pub cushion: bool,
    /// Cushion stiffness (N/m); implies --cushion
    #[arg(long, value_name = "N/M", allow_negative_numbers = true)]
    pub cushion_k: Option<f64>,
    /// Cushion damping (N·s/m); implies --cushion
    #[arg(long, value_name = "N*S/M", allow_negative_numbers = true)]
    pub cushion_c: Option<f64>,
    /// The cushion only pushes: the occupant leaves it and lands again (FMU
    /// cushion.separation); implies --cushion
    #[arg(long)]
    pub separation: bool,
    /// The cushion bottoms out past --bottom-out, stiffening by --k-bottom (FMU
    /// cushion.bottoming); implies --cushion
    #[arg(long)]
    pub bottoming: bool,
    /// Cushion compression past which it bottoms out (m) [default: 0.03]; implies --bottoming
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub bottom_out: Option<f64>,
    /// Stiffness added past --bottom-out (N/m) [default: 1e6]; implies --bottoming
    #[arg(long, value_name = "N_PER_M", allow_negative_numbers = true)]
    pub k_bottom: Option<f64>,
    /// Gravity along the spine (m/s²; 9.80665 for a pilot seated in 1 g): the run starts from
    /// static equilibrium under it and the seat acceleration acts on top [default: 0]
    #[arg(long, value_name = "M/S2", allow_negative_numbers = true)]
    pub gravity: Option<f64>,
    /// Whole-body mass of the occupant (kg, 40 to 150): the subject (the paper's, a
    /// 50th-percentile male of 77.7 kg; a --subject file is taken as such a person) is scaled
    /// to it with the Hybrid III scaling, as the FMUs' occupant.mass does
    #[arg(
        long,
        value_name = "KG",
        allow_negative_numbers = true,
        conflicts_with = "percentile"
    )]
    pub occupant_mass: Option<f64>,
    /// Occupant size: 5 (Hybrid III 5th-percentile female, 49.1 kg), 50 (77.7 kg) or 95
    /// (95th-percentile male, 101.3 kg), the masses studies use for occupant.percentile
    #[arg(long, value_name = "5|50|95", value_parser = ["5", "50", "95"])]
    pub percentile: Option<String>,
    /// Set any parameter of the FMU by its name, e.g. `--set L5_S1.k=1.2e6`, `--set
    /// alpha=25`, `--set cushion=true`, `--set solver=newmark` (repeatable). A cushion setting
    /// implies the cushion, `cushion.bottom_out` and `cushion.k_bottom` the bottoming too; an
    /// option and a `--set` that disagree, or a setting whose switch another turns off, are
    /// refused
    #[arg(long = "set", value_name = "NAME=VALUE", allow_negative_numbers = true)]
    pub set: Vec<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SolverKind {
    /// matrix exponential, exact for the piecewise-linear input
    Exact,
    /// Newmark-β (the paper's method), average acceleration by default
    Newmark,
}

/// Time grid and integrator.
#[derive(Debug, Clone, Args)]
#[command(next_help_heading = "Run")]
pub struct RunArgs {
    /// End of the simulation (s) [default: 0.5, or twice the pulse duration if longer, rounded
    /// up to whole steps]
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub stop_time: Option<f64>,
    /// Output sample interval (s)
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1e-4,
        allow_negative_numbers = true
    )]
    pub step: f64,
    /// Integrator [default: exact]
    #[arg(long, value_enum)]
    pub solver: Option<SolverKind>,
    /// Largest internal Newmark step (s) [default: --step, at most 0.01]
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub newmark_step: Option<f64>,
    /// Newmark γ [default: 0.5]
    #[arg(long, value_name = "GAMMA", allow_negative_numbers = true)]
    pub newmark_gamma: Option<f64>,
    /// Newmark β (¼ with γ = ½ is average acceleration) [default: 0.25]
    #[arg(long, value_name = "BETA", allow_negative_numbers = true)]
    pub newmark_beta: Option<f64>,
}

/// A complete scenario: pulse, model and run.
#[derive(Debug, Clone, Args)]
pub struct ScenarioArgs {
    #[command(flatten)]
    pub pulse: PulseArgs,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub run: RunArgs,
}

#[derive(Debug, Clone, Args)]
pub struct EjectArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Write the whole history as CSV: `time`, `seat_acceleration`, then every output
    /// (`Head_C1.compression`, …, `T1.force`, …, `seat_force`, `DRI`, …), SI units
    #[arg(long, value_name = "FILE", help_heading = "Output")]
    pub csv: Option<PathBuf>,
    /// Write this run's figures (SVG) into DIR, created if needed
    #[arg(long, value_name = "DIR", help_heading = "Output")]
    pub plots: Option<PathBuf>,
}

#[derive(Debug, Clone, Args)]
pub struct CriticalTimeArgs {
    /// Lowest flight speed (m/s)
    #[arg(
        long,
        value_name = "M/S",
        default_value_t = 100.0,
        allow_negative_numbers = true
    )]
    pub speed_min: f64,
    /// Highest flight speed (m/s)
    #[arg(
        long,
        value_name = "M/S",
        default_value_t = 400.0,
        allow_negative_numbers = true
    )]
    pub speed_max: f64,
    /// Speed increment (m/s)
    #[arg(
        long,
        value_name = "M/S",
        default_value_t = 25.0,
        allow_negative_numbers = true
    )]
    pub speed_step: f64,
    /// Cockpit-to-tail distances L (m), comma-separated
    #[arg(long, value_name = "M,...", value_delimiter = ',', default_values_t = [5.0, 10.0, 15.0, 20.0],
          allow_negative_numbers = true)]
    pub lengths: Vec<f64>,
    /// Ejected mass m (kg): pilot, seat and equipment (the paper gives none)
    #[arg(long, value_name = "KG", default_value_t = spine_ejection::ejection::EJECTED_MASS,
          allow_negative_numbers = true)]
    pub mass: f64,
    /// Drag coefficient C_d
    #[arg(long, value_name = "CD", default_value_t = spine_ejection::ejection::DRAG_COEFFICIENT,
          allow_negative_numbers = true)]
    pub drag_coefficient: f64,
    /// Air density ρ (kg/m³)
    #[arg(long, value_name = "KG/M3", default_value_t = spine_ejection::ejection::AIR_DENSITY,
          allow_negative_numbers = true)]
    pub air_density: f64,
    /// Frontal area A (m²)
    #[arg(long, value_name = "M2", default_value_t = spine_ejection::ejection::FRONTAL_AREA,
          allow_negative_numbers = true)]
    pub frontal_area: f64,
}

#[derive(Debug, Clone, Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Also print the mode shapes (each scaled to a largest component of 1)
    #[arg(long)]
    pub shapes: bool,
    /// Only the first N modes [default: all]
    #[arg(long, value_name = "N")]
    pub count: Option<usize>,
}

#[derive(Debug, Clone, Args)]
pub struct FrequencyResponseArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Lowest frequency (Hz); above 0 with --points
    #[arg(
        long,
        value_name = "HZ",
        default_value_t = 0.5,
        allow_negative_numbers = true
    )]
    pub from: f64,
    /// Highest frequency (Hz)
    #[arg(
        long,
        value_name = "HZ",
        default_value_t = 30.0,
        allow_negative_numbers = true
    )]
    pub to: f64,
    /// Frequency step (Hz) [default: 0.5]
    #[arg(
        long,
        value_name = "HZ",
        allow_negative_numbers = true,
        conflicts_with = "points"
    )]
    pub step: Option<f64>,
    /// N frequencies from --from to --to, equally spaced on a logarithmic scale, instead of
    /// --step
    #[arg(long, value_name = "N")]
    pub points: Option<usize>,
    /// Write the table as CSV: frequency_hz, apparent_mass_kg, apparent_mass_phase_deg,
    /// normalised_apparent_mass, transmissibility, transmissibility_phase_deg
    #[arg(long, value_name = "FILE", help_heading = "Output")]
    pub csv: Option<PathBuf>,
    /// Draw magnitude and phase against frequency, with the measured range of seated people, as
    /// an SVG file
    #[arg(long, value_name = "FILE.svg", help_heading = "Output")]
    pub plot: Option<PathBuf>,
}

#[derive(Debug, Clone, Args)]
pub struct SubjectArgs {
    /// Print JSON instead of TOML
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Clone, Args)]
pub struct PlotsArgs {
    /// Directory for the SVG files, created if needed
    pub dir: PathBuf,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
}

#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// The study spec (TOML): `runs = "grid"` or `"monte-carlo"` (with `samples`, `seed`),
    /// `stop_time`, `step` and a `[factors]` table
    pub spec: PathBuf,
    /// The results CSV: one row per run, in run order (not the spec itself). On Ctrl-C it holds
    /// the runs completed before the interruption, 0 to N-1 without a gap, N as reported
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Also write SVG figures into DIR: the DRI_max histogram and, for grids, DRI_max over the
    /// first two factors
    #[arg(long, value_name = "DIR")]
    pub plots: Option<PathBuf>,
    /// Worker threads [default: one per core, at most 4 per core]; the results do not depend
    /// on it
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
}

/// A user-facing error: printed as one line, exit status 1.
#[derive(Debug)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CliError {}

impl From<spine_ejection::Error> for CliError {
    fn from(e: spine_ejection::Error) -> Self {
        CliError(e.to_string())
    }
}

impl From<String> for CliError {
    fn from(s: String) -> Self {
        CliError(s)
    }
}

pub type CliResult<T> = Result<T, CliError>;

pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = run(cli).and_then(|text| {
        let mut out = std::io::stdout().lock();
        match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
            Ok(()) => Ok(()),
            // `spine-ejection eject | head` is not an error.
            Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
            Err(e) => Err(CliError(format!("cannot write to stdout: {e}"))),
        }
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Runs one command; returns what it prints on stdout.
pub fn run(cli: Cli) -> CliResult<String> {
    match cli.command {
        Command::Eject(args) => eject::run(&args),
        Command::CriticalTime(args) => critical::run(&args),
        Command::Modes(args) => modes::run(&args),
        Command::FrequencyResponse(args) => frequency::run(&args),
        Command::Subject(args) => {
            let subject = spine_ejection::Subject::paper();
            Ok(if args.json {
                subject.to_json_string() + "\n"
            } else {
                format!(
                    "# The paper's subject (Unnikrishnan & Shankar, Tables I and II), SI units:\n\
                     # alpha (1/s) and beta (s) are the Rayleigh coefficients, C = alpha M + beta K;\n\
                     # masses (kg) by body, stiffnesses (N/m) by disc. Edit and pass with --subject.\n{}",
                    subject.to_toml_string()
                )
            })
        }
        Command::Plots(args) => plots::run(&args),
        Command::Sweep(args) => sweep::run(&args),
    }
}
