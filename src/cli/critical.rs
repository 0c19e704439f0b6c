//! `critical-time`: the paper's Fig. 1 as a table, t_c over flight speeds and tail distances.

use std::fmt::Write as _;

use spine_ejection::ejection::Ejection;

use super::scenario::shortest;
use super::table::Table;
use super::{CliError, CliResult, CriticalTimeArgs};

/// Critical times over a grid: `times[s][l]` for `speeds[s]` and `lengths[l]`.
#[derive(Debug, Clone)]
pub struct Grid {
    pub speeds: Vec<f64>,
    pub lengths: Vec<f64>,
    pub times: Vec<Vec<f64>>,
    pub drag_constant: f64,
}

/// The ejection data of `args` for one L and V.
fn ejection(args: &CriticalTimeArgs, tail_distance: f64, speed: f64) -> Ejection {
    Ejection {
        tail_distance,
        speed,
        mass: args.mass,
        drag_coefficient: args.drag_coefficient,
        air_density: args.air_density,
        frontal_area: args.frontal_area,
    }
}

/// `n + 1` evenly spaced values from `min` to `max` (inclusive), `step` apart.
pub fn speeds(min: f64, max: f64, step: f64) -> CliResult<Vec<f64>> {
    if !(min.is_finite() && max.is_finite() && step.is_finite()) || min <= 0.0 || step <= 0.0 {
        return Err(CliError(format!(
            "speeds must be finite and positive with a positive step, got {min:?} to {max:?} by {step:?}"
        )));
    }
    if max < min {
        return Err(CliError(format!(
            "--speed-max {max:?} is below --speed-min {min:?}"
        )));
    }
    let n = ((max - min) / step * (1.0 + 1e-12)).floor();
    if n > 10_000.0 {
        return Err(CliError(format!(
            "{n:?} speeds from {min:?} to {max:?} by {step:?} is too many; raise --speed-step"
        )));
    }
    Ok((0..=n as usize).map(|i| min + i as f64 * step).collect())
}

pub fn grid(args: &CriticalTimeArgs, speeds: Vec<f64>) -> CliResult<Grid> {
    if args.lengths.is_empty() {
        return Err(CliError(
            "--lengths needs at least one tail distance".into(),
        ));
    }
    let drag_constant = ejection(args, 1.0, 1.0).drag_constant()?;
    let mut times = Vec::with_capacity(speeds.len());
    for &v in &speeds {
        let row = args
            .lengths
            .iter()
            .map(|&l| ejection(args, l, v).critical_time())
            .collect::<Result<Vec<f64>, _>>()?;
        times.push(row);
    }
    Ok(Grid {
        speeds,
        lengths: args.lengths.clone(),
        times,
        drag_constant,
    })
}

pub fn run(args: &CriticalTimeArgs) -> CliResult<String> {
    let grid = grid(
        args,
        speeds(args.speed_min, args.speed_max, args.speed_step)?,
    )?;
    let mut out = String::new();
    writeln!(
        out,
        "Critical ejection time t_c (s): the time for drag to set the ejected pilot back by the \
         cockpit-to-tail distance L"
    )
    .unwrap();
    writeln!(
        out,
        "  Z − ln(1 + Z) = bL, Z = bV·t_c, b = C_d ρ A / (2m) = {} × {} × {} / (2 × {}) = {:.6e} 1/m",
        shortest(args.drag_coefficient),
        shortest(args.air_density),
        shortest(args.frontal_area),
        shortest(args.mass),
        grid.drag_constant
    )
    .unwrap();
    writeln!(
        out,
        "  (the paper gives no ejected mass m; {} kg is pilot, seat and equipment)\n",
        shortest(args.mass)
    )
    .unwrap();
    let mut table = Table::new(1 + grid.lengths.len());
    table.header(
        std::iter::once("V (m/s)".to_string()).chain(
            grid.lengths
                .iter()
                .map(|l| format!("L = {} m", shortest(*l))),
        ),
    );
    for (v, row) in grid.speeds.iter().zip(&grid.times) {
        table.row(std::iter::once(shortest(*v)).chain(row.iter().map(|t| format!("{t:.6}"))));
    }
    out.push_str(&table.render());
    Ok(out)
}
