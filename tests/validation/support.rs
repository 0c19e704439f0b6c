//! Support for the validation cases: the tables of `docs/VALIDATION.md` between their marker
//! comments, the published data of `validation/`, the pulses, and the peaks of a run.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Mutex;

use spine_ejection::contact::{self, Bottoming, ContactLaw};
use spine_ejection::fracture::disc_strengths;
use spine_ejection::parameter::{DEFAULT_BOTTOM_OUT, DEFAULT_K_BOTTOM};
use spine_ejection::study::occupant::{self, PAPER_BODY_MASS, PERCENTILES};
use spine_ejection::subject::{BODY_COUNT, DISC_COUNT, DISC_NAMES};
use spine_ejection::{
    Cushion, History, ModelOptions, Pulse, Simulation, Solver, SpineModel, State, Subject,
};

/// Set to 1 to rewrite the tables of `docs/VALIDATION.md` instead of checking them.
pub const REGENERATE: &str = "SPINE_REGENERATE_VALIDATION";

/// The document's tables are read and rewritten by tests running in parallel threads.
static DOCUMENT: Mutex<()> = Mutex::new(());

fn document_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("docs/VALIDATION.md")
}

fn markers(name: &str) -> (String, String) {
    (
        format!("<!-- table:{name} begin -->\n"),
        format!("<!-- table:{name} end -->"),
    )
}

/// The text between the markers of table `name` in `document`, with the byte range it spans.
fn block<'a>(document: &'a str, name: &str) -> (std::ops::Range<usize>, &'a str) {
    let (begin, end) = markers(name);
    let start = document
        .find(&begin)
        .unwrap_or_else(|| panic!("docs/VALIDATION.md has no marker {begin:?}"))
        + begin.len();
    let stop = start
        + document[start..]
            .find(&end)
            .unwrap_or_else(|| panic!("docs/VALIDATION.md has no marker {end:?} after its begin"));
    (start..stop, &document[start..stop])
}

/// Compares `table` with the block `name` of `docs/VALIDATION.md`, or with
/// `SPINE_REGENERATE_VALIDATION=1` writes it there.
pub fn check_table(name: &str, table: &str) {
    let _guard = DOCUMENT.lock().unwrap_or_else(|e| e.into_inner());
    let path = document_path();
    let document = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let (range, committed) = block(&document, name);
    if std::env::var(REGENERATE).as_deref() == Ok("1") {
        let mut updated = document.clone();
        updated.replace_range(range, table);
        if updated != document {
            std::fs::write(&path, updated)
                .unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
        }
        return;
    }
    assert!(
        committed == table,
        "table `{name}` of docs/VALIDATION.md is stale; regenerate it with\n  \
         {REGENERATE}=1 cargo test --release --test validation\n--- committed\n{committed}\n--- \
         computed\n{table}"
    );
}

/// A Markdown table: a header row, its rule, and the rows, each line ending in a newline.
pub fn markdown(header: &[&str], rows: &[Vec<String>]) -> String {
    let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
    let mut text = line(&header.iter().map(|s| s.to_string()).collect::<Vec<_>>());
    text += &line(&vec!["---".to_string(); header.len()]);
    for row in rows {
        assert_eq!(row.len(), header.len(), "a row of {} cells", row.len());
        text += &line(row);
    }
    text
}

/// `x` with `decimals` decimals.
pub fn fixed(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}")
}

/// A disc's name as printed: `T12_L1` → `T12–L1`.
pub fn disc_label(j: usize) -> String {
    DISC_NAMES[j].replace('_', "–")
}

/// Rows of a CSV file of `validation/` (lines starting with `#` are comments), each a map from
/// column name to text.
pub fn published(file: &str) -> Vec<HashMap<String, String>> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("validation")
        .join(file);
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let header = reader.headers().expect("a header row").clone();
    reader
        .records()
        .map(|record| {
            let record = record.expect("a well-formed row");
            header
                .iter()
                .zip(record.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

/// The number in column `column` of `row`; `None` if blank.
pub fn number(row: &HashMap<String, String>, column: &str) -> Option<f64> {
    let text = row
        .get(column)
        .unwrap_or_else(|| panic!("no column {column:?}"));
    (!text.trim().is_empty()).then(|| {
        text.trim()
            .parse()
            .unwrap_or_else(|e| panic!("{column}: {text:?}: {e}"))
    })
}

/// Sampling interval of the tabulated pulses (s).
pub const PULSE_SEGMENT: f64 = 0.5e-3;

/// A half-sine acceleration of duration `duration` whose integral is exactly `delta_v`: sampled
/// every [`PULSE_SEGMENT`] (or finer, for pulses under 50 segments) and linear between samples,
/// its amplitude set so that the piecewise-linear pulse integrates to `delta_v` (the sampled
/// peak is then within 0.01 % of ΔV·π/(2T)).
pub fn half_sine(delta_v: f64, duration: f64) -> Pulse {
    let segments = ((duration / PULSE_SEGMENT).round() as usize).max(50);
    let shape: Vec<f64> = (0..=segments)
        .map(|i| (std::f64::consts::PI * i as f64 / segments as f64).sin())
        .collect();
    let dt = duration / segments as f64;
    // Trapezoids; the two end samples are zero.
    let area: f64 = shape.iter().sum::<f64>() * dt;
    let amplitude = delta_v / area;
    Pulse::table(
        (0..=segments).map(|i| i as f64 * dt).collect(),
        shape.iter().map(|s| amplitude * s).collect(),
    )
    .expect("a valid pulse")
}

/// The integral of a tabulated pulse (m/s).
pub fn delta_v(pulse: &Pulse) -> f64 {
    match pulse {
        Pulse::Table { time, acceleration } => time
            .windows(2)
            .zip(acceleration.windows(2))
            .map(|(t, a)| 0.5 * (a[0] + a[1]) * (t[1] - t[0]))
            .sum(),
        Pulse::Ramp { rate, duration } => 0.5 * rate * duration * duration,
    }
}

/// An occupant: the paper's subject scaled to a whole-body mass, with its length scale λ.
#[derive(Debug, Clone)]
pub struct Occupant {
    /// "5th", "50th" or "95th".
    pub label: &'static str,
    /// The scaled subject.
    pub subject: Subject,
    /// Length scale λ against the paper's 77.7 kg subject.
    pub lambda: f64,
}

/// The 5th-percentile female, 50th- and 95th-percentile males of the studies' occupant scaling.
pub fn occupants() -> [Occupant; 3] {
    let labels = ["5th", "50th", "95th"];
    std::array::from_fn(|i| {
        let p = PERCENTILES[i];
        Occupant {
            label: labels[i],
            subject: occupant::scale(&Subject::paper(), PAPER_BODY_MASS, p.body_mass)
                .expect("a standard occupant scales"),
            lambda: occupant::length_scale(PAPER_BODY_MASS, p.body_mass).expect("in range"),
        }
    })
}

/// The 50th-percentile male: the paper's subject itself.
pub fn mid_male() -> Occupant {
    Occupant {
        label: "50th",
        subject: Subject::paper(),
        lambda: 1.0,
    }
}

/// The seat under the pelvis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Seat {
    /// The paper's pelvis strapped rigidly to the seat.
    Rigid,
    /// A linear spring-damper under the pelvis.
    Linear(Cushion),
    /// The same spring-damper with separation (it only pushes) and bottoming at the FMU's
    /// defaults (`cushion.bottom_out` 30 mm, `cushion.k_bottom` 1 MN/m).
    Contact(Cushion),
}

/// The contact law of [`Seat::Contact`].
pub fn contact_law() -> ContactLaw {
    ContactLaw {
        separation: true,
        bottoming: Some(Bottoming {
            bottom_out: DEFAULT_BOTTOM_OUT,
            stiffness: DEFAULT_K_BOTTOM,
        }),
    }
}

/// The model of `occupant` on `seat` with `gravity` (m/s²).
pub fn model(occupant: &Occupant, seat: Seat, gravity: f64) -> SpineModel {
    let (cushion, law) = match seat {
        Seat::Rigid => (None, ContactLaw::default()),
        Seat::Linear(c) => (Some(c), ContactLaw::default()),
        Seat::Contact(c) => (Some(c), contact_law()),
    };
    SpineModel::new(
        occupant.subject.clone(),
        ModelOptions {
            contact: law,
            ..ModelOptions::new(cushion, gravity)
        },
    )
    .expect("a valid model")
}

/// The peaks of one run.
#[derive(Debug, Clone)]
pub struct Peaks {
    /// Largest compressive force of each disc (N); 0 if never in compression.
    pub disc_force: [f64; DISC_COUNT],
    /// Largest compression of each disc (m).
    pub compression: [f64; DISC_COUNT],
    /// Largest net force on each body (N).
    pub body_force: [f64; BODY_COUNT],
    /// Largest force of the seat (or floor) on the occupant (N).
    pub seat_force: f64,
    /// Largest DRI.
    pub dri_max: f64,
    /// Largest risk of each disc level: peak compressive force over the strength of its
    /// weaker vertebra, for the occupant's λ.
    pub risk: [f64; DISC_COUNT],
}

impl Peaks {
    fn new() -> Self {
        Peaks {
            disc_force: [0.0; DISC_COUNT],
            compression: [f64::NEG_INFINITY; DISC_COUNT],
            body_force: [f64::NEG_INFINITY; BODY_COUNT],
            seat_force: f64::NEG_INFINITY,
            dri_max: 0.0,
            risk: [0.0; DISC_COUNT],
        }
    }

    fn add(&mut self, o: &spine_ejection::Outputs) {
        for j in 0..DISC_COUNT {
            self.disc_force[j] = self.disc_force[j].max(o.disc_force[j]);
            self.compression[j] = self.compression[j].max(o.compression[j]);
        }
        for i in 0..BODY_COUNT {
            self.body_force[i] = self.body_force[i].max(o.body_force[i]);
        }
        self.seat_force = self.seat_force.max(o.seat_force);
        self.dri_max = self.dri_max.max(o.dri_max);
    }

    fn finish(mut self, lambda: f64) -> Self {
        let strength = disc_strengths(lambda);
        self.risk = std::array::from_fn(|j| {
            spine_ejection::fracture::risk(self.disc_force[j], strength[j])
        });
        self
    }

    /// The disc levels by decreasing risk.
    pub fn risk_ranking(&self) -> Vec<usize> {
        let mut levels: Vec<usize> = (0..DISC_COUNT).collect();
        levels.sort_by(|&a, &b| self.risk[b].total_cmp(&self.risk[a]));
        levels
    }

    /// The disc of largest compressive force.
    pub fn most_loaded_disc(&self) -> usize {
        (0..DISC_COUNT)
            .max_by(|&a, &b| self.disc_force[a].total_cmp(&self.disc_force[b]))
            .expect("25 discs")
    }
}

/// Sample interval of the runs (s).
pub const STEP: f64 = 1e-4;

/// The peaks of `occupant` on `seat` under `pulse` from rest, sampled every [`STEP`] to
/// `stop_time`, exact solver.
pub fn run(occupant: &Occupant, seat: Seat, gravity: f64, pulse: &Pulse, stop_time: f64) -> Peaks {
    let m = model(occupant, seat, gravity);
    let history: History =
        spine_ejection::simulate(m, Solver::Exact, pulse, stop_time, STEP).expect("a run");
    let mut peaks = Peaks::new();
    for o in &history.outputs {
        peaks.add(o);
    }
    peaks.finish(occupant.lambda)
}

/// The peaks of an impact: `occupant` on `seat`, every body moving down at `speed` (m/s)
/// relative to a seat at rest and no disc loaded (the state at the end of a free fall), seat
/// acceleration zero, gravity `gravity`; sampled every [`STEP`] to `stop_time`.
pub fn impact(occupant: &Occupant, seat: Seat, gravity: f64, speed: f64, stop_time: f64) -> Peaks {
    let m = model(occupant, seat, gravity);
    let n = m.dof();
    let mut simulation = Simulation::new(m, Solver::Exact).expect("a simulation");
    let at_rest = simulation.state().clone();
    // At contact: the cushion uncompressed and closing at `speed` (with separation, the
    // pelvis is at the surface, about to land).
    let regime = match seat {
        Seat::Contact(c) => contact::law_regime(c, contact_law(), 0.0, speed),
        _ => at_rest.regime,
    };
    simulation
        .set_state(State {
            time: 0.0,
            x: vec![0.0; n],
            v: vec![-speed; n],
            dri: [0.0; 2],
            dri_max: 0.0,
            risk_max: 0.0,
            risk_level: None,
            regime,
        })
        .expect("a valid state");
    let mut peaks = Peaks::new();
    peaks.add(&simulation.outputs(0.0));
    let steps = (stop_time / STEP).round() as usize;
    for _ in 0..steps {
        simulation.advance(STEP, 0.0, 0.0).expect("a step");
        peaks.add(&simulation.outputs(0.0));
    }
    peaks.finish(occupant.lambda)
}
