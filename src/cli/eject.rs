//! `eject`: one run, its table of peaks, and optionally its CSV history and figures.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

use spine_ejection::dri::DRI_LIMIT;
use spine_ejection::model::STANDARD_GRAVITY;
use spine_ejection::subject::{BODY_NAMES, DISC_COUNT, DISC_NAMES, PAPER_BODY_MASS};
use spine_ejection::{History, Quantity};

use super::scenario::Scenario;
use super::table::{Align, Table};
use super::{CliError, CliResult, EjectArgs, plots};

pub fn run(args: &EjectArgs) -> CliResult<String> {
    let scenario = Scenario::from_args(&args.scenario)?;
    let history = scenario.simulate()?;
    let mut out = report(&scenario, &history);
    if let Some(path) = &args.csv {
        write_csv(path, &history, scenario.has_cushion())?;
        writeln!(out, "\nhistory written to {}", path.display()).unwrap();
    }
    if let Some(dir) = &args.plots {
        let files = plots::run_figures(dir, &scenario, &history)?;
        writeln!(out, "\nfigures written:").unwrap();
        for f in files {
            writeln!(out, "  {}", f.display()).unwrap();
        }
    }
    Ok(out)
}

/// Largest and smallest value of one output over a run, and when.
#[derive(Debug, Clone, Copy)]
pub struct Extremes {
    pub max: f64,
    pub t_max: f64,
    pub min: f64,
    pub t_min: f64,
}

pub fn extremes(history: &History, quantity: Quantity) -> Extremes {
    let mut e = Extremes {
        max: f64::NEG_INFINITY,
        t_max: 0.0,
        min: f64::INFINITY,
        t_min: 0.0,
    };
    for (t, o) in history.time.iter().zip(&history.outputs) {
        let v = o.get(quantity);
        if v > e.max {
            e.max = v;
            e.t_max = *t;
        }
        if v < e.min {
            e.min = v;
            e.t_min = *t;
        }
    }
    e
}

fn ms(t: f64) -> String {
    format!("{:.1}", t * 1e3)
}

/// The readable report of a run: scenario, per-disc and per-body peaks, summary.
pub fn report(scenario: &Scenario, history: &History) -> String {
    let mut out = String::new();
    let subject = scenario.model.subject();
    let gravity = scenario.model.options().gravity;
    writeln!(
        out,
        "Spine under seat ejection: lumped-mass model of Unnikrishnan & Shankar (26 bodies, 25 discs)"
    )
    .unwrap();
    let label_width = scenario
        .description
        .iter()
        .map(|(l, _)| l.chars().count())
        .max()
        .unwrap_or(0);
    for (label, text) in &scenario.description {
        writeln!(out, "  {label:<label_width$}  {text}").unwrap();
    }

    let (a_peak, t_a_peak) = history.seat_acceleration.iter().zip(&history.time).fold(
        (0.0f64, 0.0),
        |best, (&a, &t)| {
            if a.abs() > best.0.abs() { (a, t) } else { best }
        },
    );

    // Discs.
    writeln!(
        out,
        "\nDiscs: compression (positive when the disc shortens) and axial force (positive in compression)"
    )
    .unwrap();
    let mut discs = Table::new(8);
    discs.header([
        "Disc",
        "peak compr.",
        "at",
        "rebound",
        "peak force",
        "at",
        "quasi-static",
        "dynamic",
    ]);
    discs.header(["", "(mm)", "(ms)", "(mm)", "(kN)", "(ms)", "(kN)", "factor"]);
    for (j, name) in DISC_NAMES.iter().enumerate() {
        let c = extremes(history, Quantity::Compression(j));
        let f = extremes(history, Quantity::DiscForce(j));
        // Each disc carries the inertia of everything above it: (m_1 + … + m_j)(a + g).
        let quasi_static = subject.mass_above(j) * (a_peak + gravity);
        discs.row([
            name.to_string(),
            format!("{:.3}", c.max * 1e3),
            ms(c.t_max),
            format!("{:.3}", c.min.min(0.0) * 1e3),
            format!("{:.3}", f.max / 1e3),
            ms(f.t_max),
            format!("{:.3}", quasi_static / 1e3),
            if quasi_static != 0.0 {
                format!("{:.3}", f.max / quasi_static)
            } else {
                "-".into()
            },
        ]);
    }
    out.push_str(&discs.render());
    writeln!(
        out,
        "  rebound: largest extension (negative compression) after the pulse; quasi-static: mass \
         above the disc × peak seat acceleration{}",
        if gravity != 0.0 { " (+ gravity)" } else { "" }
    )
    .unwrap();

    // Bodies.
    writeln!(
        out,
        "\nBodies: net force m·(ẍ + a) on each body (positive up)"
    )
    .unwrap();
    let mut bodies = Table::new(6);
    bodies.header(["Body", "mass", "peak force", "at", "least force", "at"]);
    bodies.header(["", "(kg)", "(kN)", "(ms)", "(kN)", "(ms)"]);
    for (i, name) in BODY_NAMES.iter().enumerate() {
        let f = extremes(history, Quantity::BodyForce(i));
        bodies.row([
            name.to_string(),
            format!("{:.3}", subject.masses[i]),
            format!("{:.3}", f.max / 1e3),
            ms(f.t_max),
            format!("{:.3}", f.min / 1e3),
            ms(f.t_min),
        ]);
    }
    out.push_str(&bodies.render());

    // Fracture risk.
    writeln!(
        out,
        "\nFracture risk: compressive disc force over the strength of the weaker adjacent \
         vertebral body"
    )
    .unwrap();
    let mut risks = Table::new(5);
    risks.header(["Disc", "peak compr. force", "strength", "peak risk", "at"]);
    risks.header(["", "(kN)", "(kN)", "", "(ms)"]);
    let strengths = scenario.model.inverse_strengths().map(|s| 1.0 / s);
    for (j, name) in DISC_NAMES.iter().enumerate() {
        let f = extremes(history, Quantity::DiscForce(j));
        let r = extremes(history, Quantity::Risk(j));
        risks.row([
            name.to_string(),
            format!("{:.3}", f.max.max(0.0) / 1e3),
            format!("{:.3}", strengths[j] / 1e3),
            format!("{:.3}", r.max),
            ms(r.t_max),
        ]);
    }
    out.push_str(&risks.render());
    writeln!(
        out,
        "  strength: C1 to T1 3.022 kN (Duma et al. 2008), +0.17 kN per level below T1 (Singer \
         et al. 1995), scaled as an area with the occupant; risk 1 is the mean fracture load"
    )
    .unwrap();

    // Summary.
    let peak_of = |q: Quantity| extremes(history, q);
    let argmax = |qs: &mut dyn Iterator<Item = Quantity>| {
        qs.map(|q| (q, peak_of(q)))
            .max_by(|a, b| a.1.max.total_cmp(&b.1.max))
            .expect("at least one quantity")
    };
    let argmin_of_max = |qs: &mut dyn Iterator<Item = Quantity>| {
        qs.map(|q| (q, peak_of(q)))
            .min_by(|a, b| a.1.max.total_cmp(&b.1.max))
            .expect("at least one quantity")
    };
    let (cq, c) = argmax(&mut (0..DISC_COUNT).map(Quantity::Compression));
    let (lq, l) = argmin_of_max(&mut (0..DISC_COUNT).map(Quantity::Compression));
    let (fq, f) = argmax(&mut (0..DISC_COUNT).map(Quantity::DiscForce));
    // The vertebrae C1..L5, without the head and the pelvis (whose force is m·a).
    let (bq, b) = argmax(&mut (1..BODY_NAMES.len() - 1).map(Quantity::BodyForce));
    let seat = peak_of(Quantity::SeatForce);
    let head = peak_of(Quantity::HeadAcceleration);
    let dri = peak_of(Quantity::DriMax);
    let level = |q: Quantity| q.name().split('.').next().unwrap_or_default().to_string();

    writeln!(out, "\nSummary").unwrap();
    let mut summary = Table::new(2).align(1, Align::Left);
    summary.row([
        "peak seat acceleration".to_string(),
        format!(
            "{:.2} g ({:.1} m/s²) at {} ms",
            a_peak / STANDARD_GRAVITY,
            a_peak,
            ms(t_a_peak)
        ),
    ]);
    summary.row([
        "largest disc compression".to_string(),
        format!("{} {:.3} mm at {} ms", level(cq), c.max * 1e3, ms(c.t_max)),
    ]);
    summary.row([
        "least disc compression".to_string(),
        format!("{} {:.3} mm at {} ms", level(lq), l.max * 1e3, ms(l.t_max)),
    ]);
    summary.row([
        "largest disc force".to_string(),
        format!("{} {:.3} kN at {} ms", level(fq), f.max / 1e3, ms(f.t_max)),
    ]);
    summary.row([
        "largest vertebra force".to_string(),
        format!(
            "{} {:.3} kN at {} ms (net force, C1 to L5)",
            level(bq),
            b.max / 1e3,
            ms(b.t_max)
        ),
    ]);
    // The seat force is that of the 26 modelled bodies, not of the whole person: say both
    // masses, so that 47.25 kg is not read as the occupant's.
    let occupant_mass = PAPER_BODY_MASS * scenario.model.options().length_scale.powi(3);
    summary.row([
        "peak seat force".to_string(),
        format!(
            "{:.3} kN at {} ms (on the modelled head, spine and pelvis: {:.2} kg of a {:.1} kg \
             occupant)",
            seat.max / 1e3,
            ms(seat.t_max),
            subject.total_mass(),
            occupant_mass
        ),
    ]);
    summary.row([
        "peak head acceleration".to_string(),
        format!(
            "{:.2} g ({:.1} m/s²) at {} ms",
            head.max / STANDARD_GRAVITY,
            head.max,
            ms(head.t_max)
        ),
    ]);
    if scenario.has_cushion() {
        let cushion = peak_of(Quantity::CushionCompression);
        summary.row([
            "peak cushion compression".to_string(),
            format!("{:.3} mm at {} ms", cushion.max * 1e3, ms(cushion.t_max)),
        ]);
    }
    let dri_max = dri.max;
    summary.row([
        "DRI_max".to_string(),
        format!(
            "{dri_max:.2} ({} the design limit DRI ≤ {DRI_LIMIT})",
            if dri_max <= DRI_LIMIT {
                "within"
            } else {
                "EXCEEDS"
            }
        ),
    ]);
    if let Some(last) = history.outputs.last() {
        let probability = last.dri_injury_probability;
        summary.row([
            "DRI injury probability".to_string(),
            format!(
                "{:.1} % (log-normal curve through 5 % at DRI 18)",
                probability * 1e2
            ),
        ]);
        if scenario.has_cushion() {
            let force = peak_of(Quantity::CushionForce);
            summary.row([
                "peak cushion force".to_string(),
                format!("{:.3} kN at {} ms", force.max / 1e3, ms(force.t_max)),
            ]);
        }
    }
    out.push_str(&summary.render());
    // The running maximum, located inside the steps, and its level.
    if let Some(last) = history.outputs.last() {
        match usize::try_from(last.risk_level as i64) {
            Ok(j) if j < DISC_COUNT => writeln!(
                out,
                "\nlevel at risk: {} (risk {:.3})",
                DISC_NAMES[j], last.risk_max
            )
            .unwrap(),
            _ => writeln!(out, "\nlevel at risk: none (no disc in compression)").unwrap(),
        }
    }
    out
}

/// A value in its shortest exact decimal form: the CSV round-trips to the same f64.
pub(super) fn exact(v: f64) -> String {
    if v != 0.0 && !(1e-5..1e15).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// `time,seat_acceleration,<every output in Quantity::all order>`, SI units.
pub fn write_csv(path: &Path, history: &History, with_cushion: bool) -> CliResult<()> {
    let io_error = |e: std::io::Error| CliError(format!("cannot write {}: {e}", path.display()));
    let file = std::fs::File::create(path).map_err(io_error)?;
    let mut w = std::io::BufWriter::new(file);
    let quantities = Quantity::all(with_cushion);
    let mut header = String::from("time,seat_acceleration");
    for q in &quantities {
        header.push(',');
        header.push_str(&q.name());
    }
    writeln!(w, "{header}").map_err(io_error)?;
    let mut line = String::new();
    for ((t, a), o) in history
        .time
        .iter()
        .zip(&history.seat_acceleration)
        .zip(&history.outputs)
    {
        line.clear();
        line.push_str(&exact(*t));
        line.push(',');
        line.push_str(&exact(*a));
        for q in &quantities {
            line.push(',');
            line.push_str(&exact(o.get(*q)));
        }
        writeln!(w, "{line}").map_err(io_error)?;
    }
    w.flush().map_err(io_error)
}
