//! `frequency-response`: the seated apparent mass and the seat-to-head transmissibility in
//! vertical vibration, as a table, a CSV file and a figure.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

use spine_ejection::frequency::{self, COLUMNS, Response, phase_degrees};

use super::eject::exact;
use super::scenario::Scenario;
use super::table::Table;
use super::{CliError, CliResult, FrequencyResponseArgs, plots};

/// Frequency step when neither --step nor --points is given (Hz).
const DEFAULT_STEP: f64 = 0.5;

pub fn run(args: &FrequencyResponseArgs) -> CliResult<String> {
    let mut description = Vec::new();
    let model = Scenario::model_from_args(&args.model, &mut description)?;
    let grid = match args.points {
        Some(points) => frequency::log_spaced(args.from, args.to, points)?,
        None => frequency::evenly_spaced(args.from, args.to, args.step.unwrap_or(DEFAULT_STEP))?,
    };
    let responses = frequency::frequency_response(&model, &grid)?;
    let static_mass = frequency::static_apparent_mass(&model)?;
    if let Some(path) = &args.csv {
        write_csv(path, &responses, static_mass)?;
    }
    if let Some(path) = &args.plot {
        plots::draw(
            path.clone(),
            plots::frequency_response(path, &responses, static_mass),
        )?;
    }
    let mut out = String::new();
    writeln!(
        out,
        "Frequency response in vertical vibration (linear model, steady state; gravity does not \
         enter)\n  \
         apparent mass M = seat force / seat acceleration (kg), M(0) = {static_mass:.3} kg, the \
         occupant's modelled mass\n  \
         transmissibility T = absolute head acceleration / seat acceleration"
    )
    .unwrap();
    for (label, text) in &description {
        writeln!(out, "  {label}: {text}").unwrap();
    }
    out.push('\n');
    let mut table = Table::new(6);
    table.header([
        "f (Hz)",
        "|M| (kg)",
        "phase M (deg)",
        "|M|/M(0)",
        "|T|",
        "phase T (deg)",
    ]);
    for r in &responses {
        table.row([
            format!("{:.4}", r.frequency_hz),
            format!("{:.3}", r.apparent_mass.norm()),
            format!("{:.2}", phase_degrees(r.apparent_mass)),
            format!("{:.4}", r.apparent_mass.norm() / static_mass),
            format!("{:.4}", r.transmissibility.norm()),
            format!("{:.2}", phase_degrees(r.transmissibility)),
        ]);
    }
    out.push_str(&table.render());
    let largest = |value: fn(&Response) -> f64| {
        responses
            .iter()
            .max_by(|a, b| value(a).total_cmp(&value(b)))
            .map(|r| (r.frequency_hz, value(r)))
    };
    if let (Some((f_m, m)), Some((f_t, t))) = (
        largest(|r| r.apparent_mass.norm()),
        largest(|r| r.transmissibility.norm()),
    ) {
        writeln!(
            out,
            "\nOn this grid: largest |M| {m:.3} kg ({:.3} × M(0)) at {f_m} Hz; largest |T| \
             {t:.3} at {f_t} Hz; first undamped mode {:.4} Hz (`modes`)",
            m / static_mass,
            model.modes().frequencies_hz[0]
        )
        .unwrap();
    }
    Ok(out)
}

fn write_csv(path: &Path, responses: &[Response], static_mass: f64) -> CliResult<()> {
    let io_error = |e: std::io::Error| CliError(format!("cannot write {}: {e}", path.display()));
    let file = std::fs::File::create(path).map_err(io_error)?;
    let mut w = std::io::BufWriter::new(file);
    writeln!(w, "{}", COLUMNS.join(",")).map_err(io_error)?;
    for r in responses {
        let line: Vec<String> = r.row(static_mass).iter().map(|v| exact(*v)).collect();
        writeln!(w, "{}", line.join(",")).map_err(io_error)?;
    }
    w.flush().map_err(io_error)
}
