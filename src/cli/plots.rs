//! Figures as SVG (plotters, SVG backend only: no system font libraries needed; the text is
//! SVG `<text>` that the viewer renders).
//!
//! - `fig1_critical_time.svg`: critical time vs flight speed for several tail distances (paper
//!   Fig. 1);
//! - `fig2_ramp_pulses.svg`: ramp pulses for several tail heights (paper Fig. 2);
//! - `fig5_compression.svg`: disc compression histories, lumbar / thoracic / cervical (Fig. 5);
//! - `fig6_force.svg`: net force m(ẍ + a) of each body, by region (Fig. 6): what accelerates
//!   that body, not the load its spine carries;
//! - `disc_force.svg`: the axial force in every disc, by region, with each disc's peak: the
//!   load the spine carries, which Fig. 6 is not;
//! - `seat_pulse_dri.svg`: the run's seat and head acceleration, and the DRI;
//! - `frequency-response --plot FILE.svg`: the apparent mass and transmissibility against
//!   frequency, with the measured resonance frequencies of seated people.

use std::error::Error;
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use spine_ejection::dri::DRI_LIMIT;
use spine_ejection::model::STANDARD_GRAVITY;
use spine_ejection::subject::{BODY_NAMES, DISC_NAMES};
use spine_ejection::{History, Pulse, Quantity};

use super::critical;
use super::scenario::{DEFAULT_CRITICAL_TIME, Scenario};
use super::{CliError, CliResult, CriticalTimeArgs, PlotsArgs};

pub(super) type DrawResult<T> = Result<T, Box<dyn Error>>;

/// Line colours: Tableau 10 and two more for the 12 thoracic levels, ordered so that each is
/// far (over 170 in RGB) from the one before it, as neighbouring levels are drawn side by side
/// (navy beside black made T11 and T12 hard to tell apart in Fig. 6(b)).
pub(super) const PALETTE: [RGBColor; 12] = [
    RGBColor(31, 119, 180),  // blue
    RGBColor(255, 127, 14),  // orange
    RGBColor(44, 160, 44),   // green
    RGBColor(214, 39, 40),   // red
    RGBColor(148, 103, 189), // purple
    RGBColor(188, 189, 34),  // olive
    RGBColor(227, 119, 194), // pink
    RGBColor(230, 171, 2),   // gold
    RGBColor(23, 190, 207),  // cyan
    RGBColor(140, 86, 75),   // brown
    RGBColor(0, 0, 0),       // black
    RGBColor(127, 127, 127), // grey
];

const FONT: &str = "sans-serif";

/// One line of a panel.
pub(super) struct Series {
    name: String,
    points: Vec<(f64, f64)>,
    dashed: bool,
    color: RGBColor,
}

impl Series {
    pub(super) fn new(name: impl Into<String>, points: Vec<(f64, f64)>, index: usize) -> Self {
        Self {
            name: name.into(),
            points,
            dashed: false,
            color: PALETTE[index % PALETTE.len()],
        }
    }

    pub(super) fn dashed(mut self, color: RGBColor) -> Self {
        self.dashed = true;
        self.color = color;
        self
    }
}

/// One chart: title, axis labels with units, lines, and a legend beside it.
pub(super) struct Panel {
    pub(super) title: String,
    pub(super) x_label: String,
    pub(super) y_label: String,
    pub(super) series: Vec<Series>,
}

fn bounds(series: &[Series]) -> ((f64, f64), (f64, f64)) {
    let points = series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64, 0.0f64);
    for &(x, y) in points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
        (x0, x1) = (0.0, 1.0);
    }
    if y0 == y1 {
        y1 = y0 + 1.0;
    }
    let pad = 0.05 * (y1 - y0);
    ((x0, x1), (if y0 < 0.0 { y0 - pad } else { y0 }, y1 + pad))
}

/// A tick label: six significant digits at most, no `-0`, no rounding noise.
fn axis_label(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() {
        return "0".into();
    }
    let rounded: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    format!("{rounded}")
}

fn draw_panel(area: &DrawingArea<SVGBackend<'_>, Shift>, panel: &Panel) -> DrawResult<()> {
    let (width, _) = area.dim_in_pixel();
    let legend_width = 190.min(width / 4);
    let (plot_area, legend_area) = area.split_horizontally(width - legend_width);
    let ((x0, x1), (y0, y1)) = bounds(&panel.series);
    let mut chart = ChartBuilder::on(&plot_area)
        .caption(&panel.title, (FONT, 20))
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let x_labels = |v: &f64| axis_label(*v, x1 - x0);
    let y_labels = |v: &f64| axis_label(*v, y1 - y0);
    chart
        .configure_mesh()
        .x_label_formatter(&x_labels)
        .y_label_formatter(&y_labels)
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .axis_desc_style((FONT, 16))
        .label_style((FONT, 13))
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(200, 200, 200))
        .draw()?;
    for s in &panel.series {
        let style = s.color.stroke_width(2);
        if s.dashed {
            chart.draw_series(DashedLineSeries::new(s.points.iter().copied(), 8, 5, style))?;
        } else {
            chart.draw_series(LineSeries::new(s.points.iter().copied(), style))?;
        }
    }
    // The legend, in its own strip so that it never hides a line.
    let row = 20;
    let top = 12 + 30;
    for (k, s) in panel.series.iter().enumerate() {
        let y = top + k as i32 * row;
        let style = s.color.stroke_width(2);
        if s.dashed {
            legend_area.draw(&DashedPathElement::new(vec![(6, y), (36, y)], 6, 4, style))?;
        } else {
            legend_area.draw(&PathElement::new(vec![(6, y), (36, y)], style))?;
        }
        legend_area.draw(&Text::new(
            s.name.clone(),
            (44, y - 7),
            (FONT, 14).into_font().color(&BLACK),
        ))?;
    }
    Ok(())
}

/// Writes `panels` stacked vertically into one SVG file under a figure title.
pub(super) fn write_figure(
    path: &Path,
    title: &str,
    panel_height: u32,
    panels: &[Panel],
) -> DrawResult<()> {
    let height = 50 + panel_height * panels.len() as u32;
    let root = SVGBackend::new(path, (1000, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let body = root.titled(title, (FONT, 24))?;
    let areas = body.split_evenly((panels.len(), 1));
    for (area, panel) in areas.iter().zip(panels) {
        draw_panel(area, panel)?;
    }
    root.present()?;
    Ok(())
}

/// At most about 1500 points per line: the SVG stays small, the shape stays exact to the eye.
fn decimated(time: &[f64], values: impl Fn(usize) -> f64) -> Vec<(f64, f64)> {
    let stride = time.len().div_ceil(1500).max(1);
    let mut points: Vec<(f64, f64)> = (0..time.len())
        .step_by(stride)
        .map(|k| (time[k], values(k)))
        .collect();
    let last = time.len() - 1;
    if !last.is_multiple_of(stride) {
        points.push((time[last], values(last)));
    }
    points
}

/// The three regions of the paper's Figs. 5 and 6: (title, first level, last level), with each
/// disc assigned to the region of the body above it.
const REGIONS: [(&str, usize, usize); 3] = [
    ("(a) lumbar", 20, 24),
    ("(b) thoracic", 8, 19),
    ("(c) cervical", 0, 7),
];

fn fig1(path: &Path) -> DrawResult<()> {
    let args = CriticalTimeArgs {
        speed_min: 100.0,
        speed_max: 400.0,
        speed_step: 5.0,
        lengths: vec![5.0, 10.0, 15.0, 20.0],
        mass: spine_ejection::ejection::EJECTED_MASS,
        drag_coefficient: spine_ejection::ejection::DRAG_COEFFICIENT,
        air_density: spine_ejection::ejection::AIR_DENSITY,
        frontal_area: spine_ejection::ejection::FRONTAL_AREA,
    };
    let grid = critical::grid(&args, critical::speeds(100.0, 400.0, 5.0)?)?;
    let mut series: Vec<Series> = grid
        .lengths
        .iter()
        .enumerate()
        .map(|(l, length)| {
            let points = grid
                .speeds
                .iter()
                .zip(&grid.times)
                .map(|(v, row)| (*v, row[l]))
                .collect();
            Series::new(format!("L = {length} m"), points, l)
        })
        .collect();
    series.push(
        Series::new(
            "t_c = 0.25 s",
            vec![
                (100.0, DEFAULT_CRITICAL_TIME),
                (400.0, DEFAULT_CRITICAL_TIME),
            ],
            0,
        )
        .dashed(RGBColor(90, 90, 90)),
    );
    let panel = Panel {
        title: format!(
            "Drag b = CdρA/(2m) = {:.3e} 1/m (m = {} kg)",
            grid.drag_constant, args.mass
        ),
        x_label: "flight speed V (m/s)".into(),
        y_label: "critical time t_c (s)".into(),
        series,
    };
    write_figure(
        path,
        "Fig. 1  Critical time of ejection vs flight speed",
        600,
        &[panel],
    )
}

fn fig2(path: &Path, critical_time: f64) -> DrawResult<()> {
    let heights = [1.0, 1.5, 2.0, 2.5, 3.0];
    let mut series = Vec::new();
    for (i, &h) in heights.iter().enumerate() {
        let pulse = Pulse::ramp(h, critical_time)?;
        // A straight line: its two ends draw it exactly.
        let points = vec![
            (0.0, 0.0),
            (
                critical_time,
                pulse.left_value(critical_time) / STANDARD_GRAVITY,
            ),
        ];
        series.push(Series::new(format!("H = {h} m"), points, i));
    }
    let panel = Panel {
        title: format!("a = k0·t, k0 = 6H/t_c³, t_c = {critical_time} s"),
        x_label: "time t (s)".into(),
        y_label: "seat acceleration (g)".into(),
        series,
    };
    write_figure(
        path,
        "Fig. 2  Linearly increasing acceleration for several tail heights H",
        600,
        &[panel],
    )
}

fn fig5(path: &Path, pulse: &str, history: &History) -> DrawResult<()> {
    let panels: Vec<Panel> = REGIONS
        .iter()
        .map(|&(region, first, last)| Panel {
            title: format!("{region} discs"),
            x_label: "time (s)".into(),
            y_label: "compression (mm)".into(),
            series: (first..=last)
                .enumerate()
                .map(|(k, j)| {
                    let points = decimated(&history.time, |i| {
                        history.outputs[i].get(Quantity::Compression(j)) * 1e3
                    });
                    Series::new(DISC_NAMES[j], points, k)
                })
                .collect(),
        })
        .collect();
    write_figure(
        path,
        &format!("Fig. 5  Compression of the intervertebral discs ({pulse})"),
        400,
        &panels,
    )
}

fn fig6(path: &Path, pulse: &str, history: &History) -> DrawResult<()> {
    let panels: Vec<Panel> = REGIONS
        .iter()
        .map(|&(region, first, last)| Panel {
            title: format!("{region} bodies (the spine's load: disc_force.svg)"),
            x_label: "time (s)".into(),
            y_label: "net force m(ẍ + a) (kN)".into(),
            series: (first..=last)
                .enumerate()
                .map(|(k, i)| {
                    let points = decimated(&history.time, |s| {
                        history.outputs[s].get(Quantity::BodyForce(i)) / 1e3
                    });
                    Series::new(BODY_NAMES[i], points, k)
                })
                .collect(),
        })
        .collect();
    write_figure(
        path,
        &format!("Fig. 6  Net force on each body, not the spinal load ({pulse})"),
        400,
        &panels,
    )
}

/// The disc forces (positive in compression), each disc's peak in its legend: the load the
/// spine carries, which a seat engineer reads first and Fig. 6's net forces are not.
fn disc_force(path: &Path, pulse: &str, history: &History) -> DrawResult<()> {
    let panels: Vec<Panel> = REGIONS
        .iter()
        .map(|&(region, first, last)| Panel {
            title: format!("{region} discs (peak force in the legend)"),
            x_label: "time (s)".into(),
            y_label: "disc force, compression + (kN)".into(),
            series: (first..=last)
                .enumerate()
                .map(|(k, j)| {
                    let force = |s: usize| history.outputs[s].get(Quantity::DiscForce(j)) / 1e3;
                    let peak = (0..history.time.len())
                        .map(force)
                        .fold(f64::NEG_INFINITY, f64::max);
                    let points = decimated(&history.time, force);
                    Series::new(format!("{} ({peak:.3} kN)", DISC_NAMES[j]), points, k)
                })
                .collect(),
        })
        .collect();
    write_figure(
        path,
        &format!("Disc forces: the axial load each disc carries ({pulse})"),
        400,
        &panels,
    )
}

fn pulse_and_dri(path: &Path, scenario: &Scenario, history: &History) -> DrawResult<()> {
    let t = &history.time;
    let mut series = Vec::new();
    // With a CFC filter, the pulse as measured too: the filter's effect is part of the result.
    if let Some(raw) = &scenario.raw_pulse {
        series.push(Series::new(
            "seat, unfiltered",
            decimated(t, |i| raw.left_value(t[i]) / STANDARD_GRAVITY),
            11,
        ));
    }
    series.push(Series::new(
        if scenario.raw_pulse.is_some() {
            "seat, filtered"
        } else {
            "seat"
        },
        decimated(t, |i| history.seat_acceleration[i] / STANDARD_GRAVITY),
        0,
    ));
    series.push(Series::new(
        "head",
        decimated(t, |i| {
            history.outputs[i].head_acceleration / STANDARD_GRAVITY
        }),
        1,
    ));
    let accelerations = Panel {
        title: format!("seat and head acceleration: {}", scenario.pulse_label),
        x_label: "time (s)".into(),
        y_label: "acceleration (g)".into(),
        series,
    };
    let (t0, t1) = (t[0], t[t.len() - 1]);
    let dri = Panel {
        title: "Dynamic Response Index".into(),
        x_label: "time (s)".into(),
        y_label: "DRI (dimensionless)".into(),
        series: vec![
            Series::new("DRI", decimated(t, |i| history.outputs[i].dri), 0),
            Series::new("DRI_max", decimated(t, |i| history.outputs[i].dri_max), 3),
            Series::new(
                format!("limit {DRI_LIMIT}"),
                vec![(t0, DRI_LIMIT), (t1, DRI_LIMIT)],
                0,
            )
            .dashed(RGBColor(90, 90, 90)),
        ],
    };
    write_figure(
        path,
        &format!(
            "Seat pulse, head response and DRI ({})",
            scenario.pulse_label
        ),
        400,
        &[accelerations, dri],
    )
}

pub(super) fn create_dir(dir: &Path) -> CliResult<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError(format!("cannot create directory {}: {e}", dir.display())))
}

pub(super) fn draw(path: PathBuf, result: DrawResult<()>) -> CliResult<PathBuf> {
    result
        .map(|()| path.clone())
        .map_err(|e| CliError(format!("cannot write figure {}: {e}", path.display())))
}

/// The figures of one run (Figs. 5, 6, the disc forces and the pulse with DRI); returns the
/// files written.
pub fn run_figures(dir: &Path, scenario: &Scenario, history: &History) -> CliResult<Vec<PathBuf>> {
    create_dir(dir)?;
    let label = &scenario.pulse_label;
    let mut files = Vec::new();
    let p = dir.join("fig5_compression.svg");
    files.push(draw(p.clone(), fig5(&p, label, history))?);
    let p = dir.join("fig6_force.svg");
    files.push(draw(p.clone(), fig6(&p, label, history))?);
    let p = dir.join("disc_force.svg");
    files.push(draw(p.clone(), disc_force(&p, label, history))?);
    let p = dir.join("seat_pulse_dri.svg");
    files.push(draw(p.clone(), pulse_and_dri(&p, scenario, history))?);
    Ok(files)
}

/// `plots DIR`: every figure, for the default scenario (or the one given by the options).
pub fn run(args: &PlotsArgs) -> CliResult<String> {
    let scenario = Scenario::from_args(&args.scenario)?;
    create_dir(&args.dir)?;
    let critical_time = match scenario.pulse {
        Pulse::Ramp { duration, .. } => duration,
        Pulse::Table { .. } => DEFAULT_CRITICAL_TIME,
    };
    let mut files = Vec::new();
    let p = args.dir.join("fig1_critical_time.svg");
    files.push(draw(p.clone(), fig1(&p))?);
    let p = args.dir.join("fig2_ramp_pulses.svg");
    files.push(draw(p.clone(), fig2(&p, critical_time))?);
    let history = scenario.simulate()?;
    files.extend(run_figures(&args.dir, &scenario, &history)?);
    let mut out = String::from("figures written:\n");
    for f in files {
        out.push_str(&format!("  {}\n", f.display()));
    }
    Ok(out)
}

/// The measured resonance frequencies of seated people's apparent mass that
/// `validation/seated_vibration_resonance.csv` marks verified: (frequency (Hz), condition).
fn measured_resonances() -> Vec<(f64, String)> {
    include_str!("../../validation/seated_vibration_resonance.csv")
        .lines()
        .filter(|line| !line.starts_with('#'))
        .filter_map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            match cells.as_slice() {
                ["apparent_mass_resonance", condition, f, .., "verified"] => {
                    Some((f.parse().ok()?, condition.to_string()))
                }
                _ => None,
            }
        })
        .collect()
}

/// `frequency-response --plot`: the normalised apparent mass, its phase and the seat-to-head
/// transmissibility against frequency, with the measured resonance frequencies of seated people
/// as vertical dashed lines.
pub(super) fn frequency_response(
    path: &Path,
    responses: &[spine_ejection::frequency::Response],
    static_mass: f64,
) -> DrawResult<()> {
    use spine_ejection::frequency::phase_degrees;
    let line = |value: &dyn Fn(&spine_ejection::frequency::Response) -> f64| -> Vec<(f64, f64)> {
        responses
            .iter()
            .map(|r| (r.frequency_hz, value(r)))
            .collect()
    };
    let normalised = line(&|r| r.apparent_mass.norm() / static_mass);
    let transmissibility = line(&|r| r.transmissibility.norm());
    let phases = [
        Series::new(
            "apparent mass",
            line(&|r| phase_degrees(r.apparent_mass)),
            0,
        ),
        Series::new(
            "transmissibility",
            line(&|r| phase_degrees(r.transmissibility)),
            1,
        ),
    ];
    // A measured resonance as a vertical line spanning the panel's values.
    let marks = |values: &[(f64, f64)]| -> Vec<Series> {
        let (low, high) = values
            .iter()
            .fold((0.0f64, 0.0f64), |(lo, hi), &(_, v)| (lo.min(v), hi.max(v)));
        measured_resonances()
            .into_iter()
            .enumerate()
            .map(|(k, (f, condition))| {
                Series::new(
                    format!("people, {f} Hz ({condition})"),
                    vec![(f, low), (f, high)],
                    0,
                )
                .dashed(PALETTE[(k + 10) % PALETTE.len()])
            })
            .collect()
    };
    let mut magnitude = vec![Series::new("model |M|/M(0)", normalised.clone(), 0)];
    magnitude.extend(marks(&normalised));
    let mut seat_to_head = vec![Series::new("model |T|", transmissibility.clone(), 1)];
    seat_to_head.extend(marks(&transmissibility));
    let panels = [
        Panel {
            title: format!(
                "(a) normalised apparent mass, M(0) = {static_mass:.2} kg; dashed: measured \
                 resonance of seated people (Fairley & Griffin 1989)"
            ),
            x_label: "frequency (Hz)".into(),
            y_label: "|M|/M(0)".into(),
            series: magnitude,
        },
        Panel {
            title: "(b) phase against the seat acceleration".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "phase (deg)".into(),
            series: phases.into(),
        },
        Panel {
            title: "(c) seat-to-head transmissibility of the absolute accelerations".into(),
            x_label: "frequency (Hz)".into(),
            y_label: "|T|".into(),
            series: seat_to_head,
        },
    ];
    write_figure(
        path,
        "Frequency response in vertical vibration",
        330,
        &panels,
    )
}
