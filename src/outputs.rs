//! What an engineer reads off the model, named and signed as in MODEL.md.

use macro_rules_attribute::apply;

use crate::contact;
use crate::dri::dri_of;
use crate::fracture::spinal_injury_probability;
use crate::lanes::{Real, each_index};
use crate::limits::all_finite;
use crate::model::{Cushion, SpineModel};
use crate::subject::{BODY_COUNT, BODY_NAMES, DISC_COUNT, DISC_NAMES, Subject};

/// One named output quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// `<disc>.compression` (m), positive when the disc shortens.
    Compression(usize),
    /// `<disc>.force` (N), axial, positive in compression.
    DiscForce(usize),
    /// `<body>.force` (N), net force m (ẍ + a) on the body.
    BodyForce(usize),
    /// `seat_force` (N), force of the seat on the occupant.
    SeatForce,
    /// `head_acceleration` (m/s²), absolute, positive up.
    HeadAcceleration,
    /// `DRI`, Dynamic Response Index.
    Dri,
    /// `DRI_max`, running maximum of DRI.
    DriMax,
    /// `cushion.compression` (m), only with a cushion.
    CushionCompression,
    /// `cushion.force` (N), force of the cushion on the pelvis, positive pushing up; 0 on the
    /// rigid seat.
    CushionForce,
    /// `<disc>.risk`, compressive disc force over the strength of the weaker adjacent vertebral
    /// body ([`crate::fracture`]), 0 in tension.
    Risk(usize),
    /// `risk_max`, running maximum of the risks over the levels and time.
    RiskMax,
    /// `risk_level`, index (`DISC_NAMES` order, from 0) of the level that set `risk_max`; −1
    /// while no level has been in compression.
    RiskLevel,
    /// `DRI_injury_probability`, probability of spinal injury at `DRI_max`
    /// ([`crate::fracture::spinal_injury_probability`]).
    DriInjuryProbability,
}

impl Quantity {
    /// Every output in canonical order; `cushion.compression` only when there is a cushion.
    /// The outputs of [`Quantity::base`] come first, in their order, then the cushion force
    /// and the fracture risk.
    pub fn all(with_cushion: bool) -> Vec<Quantity> {
        let mut all = Self::base(with_cushion);
        all.push(Quantity::CushionForce);
        all.extend((0..DISC_COUNT).map(Quantity::Risk));
        all.extend([
            Quantity::RiskMax,
            Quantity::RiskLevel,
            Quantity::DriInjuryProbability,
        ]);
        all
    }

    /// The outputs as they were before the cushion force and the fracture risk were added, in
    /// canonical order (`cushion.compression` only when there is a cushion): the first
    /// [`BASE_OUTPUT_COUNT`] places of the flat array, and the FMUs' outputs until the added
    /// ones are wired in after every existing variable.
    pub fn base(with_cushion: bool) -> Vec<Quantity> {
        let mut all: Vec<Quantity> = (0..DISC_COUNT).map(Quantity::Compression).collect();
        all.extend((0..DISC_COUNT).map(Quantity::DiscForce));
        all.extend((0..BODY_COUNT).map(Quantity::BodyForce));
        all.extend([
            Quantity::SeatForce,
            Quantity::HeadAcceleration,
            Quantity::Dri,
            Quantity::DriMax,
        ]);
        if with_cushion {
            all.push(Quantity::CushionCompression);
        }
        all
    }

    /// The variable name, e.g. `L5_S1.compression` or `DRI_max`.
    pub fn name(self) -> String {
        match self {
            Quantity::Compression(j) => format!("{}.compression", DISC_NAMES[j]),
            Quantity::DiscForce(j) => format!("{}.force", DISC_NAMES[j]),
            Quantity::BodyForce(i) => format!("{}.force", BODY_NAMES[i]),
            Quantity::SeatForce => "seat_force".into(),
            Quantity::HeadAcceleration => "head_acceleration".into(),
            Quantity::Dri => "DRI".into(),
            Quantity::DriMax => "DRI_max".into(),
            Quantity::CushionCompression => "cushion.compression".into(),
            Quantity::CushionForce => "cushion.force".into(),
            Quantity::Risk(j) => format!("{}.risk", DISC_NAMES[j]),
            Quantity::RiskMax => "risk_max".into(),
            Quantity::RiskLevel => "risk_level".into(),
            Quantity::DriInjuryProbability => "DRI_injury_probability".into(),
        }
    }

    /// Whether the output is one of those added after [`Quantity::base`].
    pub fn is_added(self) -> bool {
        self.flat_index() >= BASE_OUTPUT_COUNT
    }

    /// The quantity a variable name stands for; `None` for an unknown name.
    pub fn parse(name: &str) -> Option<Quantity> {
        match name {
            "seat_force" => return Some(Quantity::SeatForce),
            "head_acceleration" => return Some(Quantity::HeadAcceleration),
            "DRI" => return Some(Quantity::Dri),
            "DRI_max" => return Some(Quantity::DriMax),
            "cushion.compression" => return Some(Quantity::CushionCompression),
            "cushion.force" => return Some(Quantity::CushionForce),
            "risk_max" => return Some(Quantity::RiskMax),
            "risk_level" => return Some(Quantity::RiskLevel),
            "DRI_injury_probability" => return Some(Quantity::DriInjuryProbability),
            _ => {}
        }
        let (level, what) = name.split_once('.')?;
        let disc = DISC_NAMES.iter().position(|d| *d == level);
        let body = BODY_NAMES.iter().position(|b| *b == level);
        match (what, disc, body) {
            ("compression", Some(j), _) => Some(Quantity::Compression(j)),
            ("force", Some(j), _) => Some(Quantity::DiscForce(j)),
            ("force", _, Some(i)) => Some(Quantity::BodyForce(i)),
            ("risk", Some(j), _) => Some(Quantity::Risk(j)),
            _ => None,
        }
    }

    /// SI unit of the quantity ("1" for dimensionless).
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Compression(_) | Quantity::CushionCompression => "m",
            Quantity::DiscForce(_)
            | Quantity::BodyForce(_)
            | Quantity::SeatForce
            | Quantity::CushionForce => "N",
            Quantity::HeadAcceleration => "m/s2",
            Quantity::Dri
            | Quantity::DriMax
            | Quantity::Risk(_)
            | Quantity::RiskMax
            | Quantity::RiskLevel
            | Quantity::DriInjuryProbability => "1",
        }
    }
}

/// All outputs at one instant of one run.
pub type Outputs = OutputsOf<f64>;

/// All outputs at one instant: of one run ([`Outputs`]), or of several runs side by side
/// (`OutputsOf<Lanes>`, see [`crate::lanes`]).
#[derive(Debug, Clone, PartialEq)]
pub struct OutputsOf<T> {
    /// Disc compressions (m), positive when a disc shortens, `DISC_NAMES` order.
    pub compression: [T; DISC_COUNT],
    /// Axial disc forces (N), positive in compression, `DISC_NAMES` order.
    pub disc_force: [T; DISC_COUNT],
    /// Net force m (ẍ + a) on each body (N), `BODY_NAMES` order.
    pub body_force: [T; BODY_COUNT],
    /// Force of the seat on the occupant (N).
    pub seat_force: T,
    /// Absolute head acceleration (m/s²), positive up.
    pub head_acceleration: T,
    /// Dynamic Response Index (dimensionless).
    pub dri: T,
    /// Running maximum of the DRI (dimensionless).
    pub dri_max: T,
    /// Cushion compression (m), positive when it shortens; 0 without a cushion.
    pub cushion_compression: T,
    /// Force of the cushion on the pelvis (N), positive pushing up; 0 without a cushion.
    pub cushion_force: T,
    /// Risk of each disc level: compressive force over strength, 0 in tension.
    pub risk: [T; DISC_COUNT],
    /// Running maximum of the risks over the levels and time.
    pub risk_max: T,
    /// Index of the level that set `risk_max` (−1 for none yet).
    pub risk_level: T,
    /// Probability of spinal injury at `dri_max`.
    pub dri_injury_probability: T,
}

impl<T: Copy> OutputsOf<T> {
    /// Every output `value`.
    pub fn splat(value: T) -> Self {
        Self {
            compression: [value; DISC_COUNT],
            disc_force: [value; DISC_COUNT],
            body_force: [value; BODY_COUNT],
            seat_force: value,
            head_acceleration: value,
            dri: value,
            dri_max: value,
            cushion_compression: value,
            cushion_force: value,
            risk: [value; DISC_COUNT],
            risk_max: value,
            risk_level: value,
            dri_injury_probability: value,
        }
    }

    /// `f` of every output.
    pub fn map<U>(&self, f: impl Fn(T) -> U) -> OutputsOf<U> {
        OutputsOf {
            compression: self.compression.map(&f),
            disc_force: self.disc_force.map(&f),
            body_force: self.body_force.map(&f),
            seat_force: f(self.seat_force),
            head_acceleration: f(self.head_acceleration),
            dri: f(self.dri),
            dri_max: f(self.dri_max),
            cushion_compression: f(self.cushion_compression),
            cushion_force: f(self.cushion_force),
            risk: self.risk.map(&f),
            risk_max: f(self.risk_max),
            risk_level: f(self.risk_level),
            dri_injury_probability: f(self.dri_injury_probability),
        }
    }
}

/// How many outputs there are, `cushion.compression` included: the length of their flat array.
pub const OUTPUT_COUNT: usize = BASE_OUTPUT_COUNT + 1 + DISC_COUNT + 3;

/// How many outputs [`Quantity::base`] has with a cushion: the flat array's first places.
pub const BASE_OUTPUT_COUNT: usize = 2 * DISC_COUNT + BODY_COUNT + 5;

/// Where the outputs of one instant are written: the fields of an [`OutputsOf`]
/// ([`OutputsOf::slots`]), or the parts of one flat array in [`Quantity::all`] order
/// ([`OutputSlots::flat`]), which then needs no copy.
#[derive(Debug)]
pub struct OutputSlots<'a, T> {
    /// Disc compressions.
    pub compression: &'a mut [T; DISC_COUNT],
    /// Axial disc forces.
    pub disc_force: &'a mut [T; DISC_COUNT],
    /// Net body forces.
    pub body_force: &'a mut [T; BODY_COUNT],
    /// Force of the seat on the occupant.
    pub seat_force: &'a mut T,
    /// Absolute head acceleration.
    pub head_acceleration: &'a mut T,
    /// Dynamic Response Index.
    pub dri: &'a mut T,
    /// Running maximum of the DRI.
    pub dri_max: &'a mut T,
    /// Cushion compression.
    pub cushion_compression: &'a mut T,
    /// Force of the cushion on the pelvis.
    pub cushion_force: &'a mut T,
    /// Risk of each disc level.
    pub risk: &'a mut [T; DISC_COUNT],
    /// Running maximum of the risks.
    pub risk_max: &'a mut T,
    /// Level that set the running maximum.
    pub risk_level: &'a mut T,
    /// Probability of spinal injury at the running maximum of the DRI.
    pub dri_injury_probability: &'a mut T,
}

impl<T> OutputsOf<T> {
    /// The fields, to write.
    pub fn slots(&mut self) -> OutputSlots<'_, T> {
        OutputSlots {
            compression: &mut self.compression,
            disc_force: &mut self.disc_force,
            body_force: &mut self.body_force,
            seat_force: &mut self.seat_force,
            head_acceleration: &mut self.head_acceleration,
            dri: &mut self.dri,
            dri_max: &mut self.dri_max,
            cushion_compression: &mut self.cushion_compression,
            cushion_force: &mut self.cushion_force,
            risk: &mut self.risk,
            risk_max: &mut self.risk_max,
            risk_level: &mut self.risk_level,
            dri_injury_probability: &mut self.dri_injury_probability,
        }
    }
}

impl<'a, T> OutputSlots<'a, T> {
    /// The parts of `values`, the outputs in [`Quantity::all`] order (`cushion.compression`
    /// last), at [`Quantity::flat_index`].
    pub fn flat(values: &'a mut [T; OUTPUT_COUNT]) -> Self {
        let Some((compression, rest)) = values.split_first_chunk_mut() else {
            unreachable!("the flat array holds every output")
        };
        let Some((disc_force, rest)) = rest.split_first_chunk_mut() else {
            unreachable!("the flat array holds every output")
        };
        let Some((body_force, rest)) = rest.split_first_chunk_mut() else {
            unreachable!("the flat array holds every output")
        };
        let Some((
            [
                seat_force,
                head_acceleration,
                dri,
                dri_max,
                cushion_compression,
                cushion_force,
            ],
            rest,
        )) = rest.split_first_chunk_mut()
        else {
            unreachable!("the flat array holds every output")
        };
        let Some((risk, rest)) = rest.split_first_chunk_mut() else {
            unreachable!("the flat array holds every output")
        };
        let [risk_max, risk_level, dri_injury_probability] = rest else {
            unreachable!("the flat array holds every output")
        };
        Self {
            compression,
            disc_force,
            body_force,
            seat_force,
            head_acceleration,
            dri,
            dri_max,
            cushion_compression,
            cushion_force,
            risk,
            risk_max,
            risk_level,
            dri_injury_probability,
        }
    }
}

/// What the outputs take from the run so far beside the spine's state: the DRI model's
/// deflection and the running maxima.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Running {
    /// DRI model deflection (m).
    pub dri_deflection: f64,
    /// Running maximum of the DRI.
    pub dri_max: f64,
    /// Running maximum of the disc levels' risks.
    pub risk_max: f64,
    /// The level that set `risk_max`, if any has been in compression.
    pub risk_level: Option<usize>,
    /// Probability of spinal injury at `dri_max`.
    pub dri_injury_probability: f64,
}

impl Running {
    /// The DRI model at `dri_deflection` with the running maxima `dri_max` and `risk_max` (set
    /// by `risk_level`), the injury probability computed from `dri_max`.
    pub fn new(
        dri_deflection: f64,
        dri_max: f64,
        risk_max: f64,
        risk_level: Option<usize>,
    ) -> Self {
        Self {
            dri_deflection,
            dri_max,
            risk_max,
            risk_level,
            dri_injury_probability: spinal_injury_probability(dri_max),
        }
    }
}

/// The derivative of [`spinal_injury_probability`] at `dri_max` (0 for `dri_max` ≤ 0): with
/// z = ln(DRI_max/DRI₅₀)/σ, dΦ(z)/dDRI_max = φ(z)/(σ·DRI_max).
pub fn injury_probability_slope(dri_max: f64) -> f64 {
    if dri_max > 0.0 {
        let sigma = crate::fracture::DRI_RISK_LOG_SD;
        let z = (dri_max / crate::fracture::dri_at_half_risk()).ln() / sigma;
        let density = (-0.5 * z * z).exp() / (std::f64::consts::TAU).sqrt();
        density / (sigma * dri_max)
    } else {
        0.0
    }
}

/// `risk_level` as an output: the index, or −1 for none.
pub fn level_output(level: Option<usize>) -> f64 {
    level.map_or(-1.0, |j| j as f64)
}

impl OutputSlots<'_, f64> {
    /// [`Outputs::evaluate`] in place, from the displacements and velocities of every body
    /// (the pelvis 0 when it is strapped to the seat): fixed lengths, so that every loop
    /// vectorises without branches. Returns whether every output is finite.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn fill(
        &mut self,
        model: &SpineModel,
        position: &[f64; BODY_COUNT],
        velocity: &[f64; BODY_COUNT],
        a: f64,
        g: f64,
        running: &Running,
    ) -> bool {
        let options = model.options();
        let law_force = match options.cushion {
            Some(c) if !options.contact.is_linear() => Some(contact::law_force(
                c,
                options.contact,
                -position[BODY_COUNT - 1],
                -velocity[BODY_COUNT - 1],
            )),
            _ => None,
        };
        let n = model.dof();
        let frame = contact::free_damping_frame(model, &position[..n], &velocity[..n]);
        let finite = chain_outputs(
            model.subject(),
            options.cushion,
            law_force,
            frame,
            model.inverse_strengths(),
            position,
            velocity,
            a,
            g,
            self,
        );
        *self.dri = dri_of(running.dri_deflection);
        *self.dri_max = running.dri_max;
        *self.risk_max = running.risk_max;
        *self.risk_level = level_output(running.risk_level);
        *self.dri_injury_probability = running.dri_injury_probability;
        finite
            & self.dri.is_finite()
            & running.dri_max.is_finite()
            & running.risk_max.is_finite()
            & running.dri_injury_probability.is_finite()
    }
}

impl Quantity {
    /// Where the quantity is in the flat array of outputs: its place in
    /// `Quantity::all(true)`.
    pub fn flat_index(self) -> usize {
        match self {
            Quantity::Compression(j) => j,
            Quantity::DiscForce(j) => DISC_COUNT + j,
            Quantity::BodyForce(i) => 2 * DISC_COUNT + i,
            Quantity::SeatForce => BASE_OUTPUT_COUNT - 5,
            Quantity::HeadAcceleration => BASE_OUTPUT_COUNT - 4,
            Quantity::Dri => BASE_OUTPUT_COUNT - 3,
            Quantity::DriMax => BASE_OUTPUT_COUNT - 2,
            Quantity::CushionCompression => BASE_OUTPUT_COUNT - 1,
            Quantity::CushionForce => BASE_OUTPUT_COUNT,
            Quantity::Risk(j) => BASE_OUTPUT_COUNT + 1 + j,
            Quantity::RiskMax => OUTPUT_COUNT - 3,
            Quantity::RiskLevel => OUTPUT_COUNT - 2,
            Quantity::DriInjuryProbability => OUTPUT_COUNT - 1,
        }
    }
}

impl Outputs {
    /// Outputs of `model` in state (x, ẋ) under seat acceleration `a`, with the DRI model's
    /// deflection and running maximum; `risk_max` 0 and no `risk_level` (the risks' running
    /// maximum is the simulation's, see [`Outputs::evaluate_running`]).
    ///
    /// The seat force is summed along its load path (the lowest disc or the cushion, the
    /// mass-proportional dampers' reactions on the seat frame, and the pelvis inertia when it is
    /// strapped to the seat), so that momentum balance is a real check on it.
    pub fn evaluate(
        model: &SpineModel,
        x: &[f64],
        v: &[f64],
        a: f64,
        dri_deflection: f64,
        dri_max: f64,
    ) -> Outputs {
        Self::evaluate_running(
            model,
            x,
            v,
            a,
            &Running::new(dri_deflection, dri_max, 0.0, None),
        )
    }

    /// [`Outputs::evaluate`] with the running values `running`.
    pub fn evaluate_running(
        model: &SpineModel,
        x: &[f64],
        v: &[f64],
        a: f64,
        running: &Running,
    ) -> Outputs {
        Self::evaluate_with_gravity(model, x, v, a, model.options().gravity, running)
    }

    /// The linear part of the outputs: every output except the running maxima, `risk_level`,
    /// the injury probability, the risks (0 in tension) and, with separation or bottoming, the
    /// cushion force is affine in (x, ẋ, a, δ), the gravity terms being the only offset, so
    /// this is [`Outputs::evaluate`] with gravity removed (and the running values 0). For those
    /// outputs it gives exact Jacobian–vector products: the change of the outputs for a change
    /// (dx, dv, da, dδ) of the state and input.
    pub fn linear_part(
        model: &SpineModel,
        dx: &[f64],
        dv: &[f64],
        da: f64,
        d_dri_deflection: f64,
    ) -> Outputs {
        let running = Running {
            dri_deflection: d_dri_deflection,
            dri_max: 0.0,
            risk_max: 0.0,
            risk_level: None,
            dri_injury_probability: 0.0,
        };
        let mut change = Self::evaluate_with_gravity(model, dx, dv, da, 0.0, &running);
        // A level index changes in jumps, never by a small change of the state: its change is
        // 0 (the index −1 of "no level" is a value, not a change).
        change.risk_level = 0.0;
        change
    }

    /// The change of the outputs for a change (dx, dv, da, dδ) of the state and input at the
    /// state (x, ẋ): [`Outputs::linear_part`] with the two outputs that are only piecewise
    /// linear taken on the piece (x, ẋ) lies on. A level's risk changes with its force while
    /// that force is positive (in compression), else not (0 at exactly 0 force too). With
    /// separation or bottoming, the cushion force (and the seat and pelvis forces it enters)
    /// changes as the contact law in the regime of (x, ẋ) ([`contact::law_regime`]): not at all
    /// airborne, as the linear cushion in contact, with k_bottom added bottomed. On a switching
    /// surface the regime `law_regime` gives there is the one differentiated. The running
    /// values (`DRI_max`, `risk_max`, `risk_level`, the injury probability) are 0 here.
    pub fn linear_part_at(
        model: &SpineModel,
        x: &[f64],
        v: &[f64],
        dx: &[f64],
        dv: &[f64],
        da: f64,
        d_dri_deflection: f64,
    ) -> Outputs {
        let mut change = Self::linear_part(model, dx, dv, da, d_dri_deflection);
        let options = model.options();
        let n = model.dof();
        if let Some(cushion) = options.cushion
            && !options.contact.is_linear()
        {
            let law = options.contact;
            let (d_delta, d_rate) = (-dx[n - 1], -dv[n - 1]);
            let d_force = match contact::law_regime(cushion, law, -x[n - 1], -v[n - 1]) {
                contact::Regime::Airborne => 0.0,
                contact::Regime::Contact => cushion.stiffness * d_delta + cushion.damping * d_rate,
                contact::Regime::Bottomed => {
                    let k_bottom = law.bottoming.map_or(0.0, |b| b.stiffness);
                    (cushion.stiffness + k_bottom) * d_delta + cushion.damping * d_rate
                }
            };
            let (mut position, mut velocity) = ([0.0; BODY_COUNT], [0.0; BODY_COUNT]);
            position[..n].copy_from_slice(&dx[..n]);
            velocity[..n].copy_from_slice(&dv[..n]);
            // Airborne, the αM term damps against the centre of mass, which moves with dv too.
            let d_frame = contact::free_damping_frame(model, x, v)
                .map(|_| contact::centre_of_mass_velocity(model.masses(), &dv[..n]));
            chain_outputs(
                model.subject(),
                Some(cushion),
                Some(d_force),
                d_frame,
                model.inverse_strengths(),
                &position,
                &velocity,
                da,
                0.0,
                &mut change.slots(),
            );
        }
        // The disc forces do not depend on the input or gravity.
        let now = Self::evaluate(model, x, v, 0.0, 0.0, 0.0);
        let inverse = model.inverse_strengths();
        for (j, risk) in change.risk.iter_mut().enumerate() {
            *risk = if now.disc_force[j] > 0.0 {
                change.disc_force[j] * inverse[j]
            } else {
                0.0
            };
        }
        change
    }

    /// The exact time derivatives of the outputs at state (x, ẋ), seat acceleration `a`
    /// changing at `a_rate`, DRI state `dri` = (δ, δ̇) and running maximum `dri_max`: the
    /// linear part applied to (ẋ, ẍ, ȧ, δ̇). The rate of `DRI_max` is that of DRI while DRI is
    /// at its maximum and rising, else 0 (the right derivative), and that of the injury
    /// probability follows it; a level's risk changes with its force in compression, else not.
    /// `risk_max` and `risk_level` are given rate 0 ([`Outputs::rates_running`] knows the
    /// risks' running maximum). With separation or bottoming the motion and the cushion force
    /// are those of the contact law in the regime of (x, ẋ) ([`Outputs::linear_part_at`]).
    pub fn rates(
        model: &SpineModel,
        x: &[f64],
        v: &[f64],
        a: f64,
        a_rate: f64,
        dri: [f64; 2],
        dri_max: f64,
    ) -> Outputs {
        Self::rates_running(model, x, v, a, a_rate, dri, dri_max, f64::INFINITY)
    }

    /// [`Outputs::rates`] with the risks' running maximum `risk_max`: its rate is that of the
    /// level at it while that level's risk is rising, else 0.
    #[allow(clippy::too_many_arguments)]
    pub fn rates_running(
        model: &SpineModel,
        x: &[f64],
        v: &[f64],
        a: f64,
        a_rate: f64,
        dri: [f64; 2],
        dri_max: f64,
        risk_max: f64,
    ) -> Outputs {
        let n = model.dof();
        let mut acceleration = [0.0; BODY_COUNT];
        model.acceleration(x, v, a + model.options().gravity, &mut acceleration[..n]);
        let options = model.options();
        if let Some(cushion) = options.cushion
            && !options.contact.is_linear()
        {
            // The contact law's force on the pelvis in place of the linear cushion's that the
            // model's equations of motion hold.
            let (delta, rate) = (-x[n - 1], -v[n - 1]);
            let law = contact::law_force(cushion, options.contact, delta, rate);
            let linear = cushion.stiffness * delta + cushion.damping * rate;
            acceleration[n - 1] += (law - linear) / model.masses()[n - 1];
            // Airborne, αM damps against the centre of mass rather than the seat.
            if let Some(frame) = contact::free_damping_frame(model, x, v) {
                let alpha = model.subject().alpha;
                acceleration[..n]
                    .iter_mut()
                    .for_each(|a| *a += alpha * frame);
            }
        }
        let mut rates = Self::linear_part_at(model, x, v, v, &acceleration[..n], a_rate, dri[1]);
        rates.dri_max = if dri_of(dri[0]) >= dri_max && dri[1] > 0.0 {
            rates.dri
        } else {
            0.0
        };
        rates.dri_injury_probability = injury_probability_slope(dri_max) * rates.dri_max;
        let now = Self::evaluate(model, x, v, a, dri[0], dri_max);
        let inverse = model.inverse_strengths();
        rates.risk_max = 0.0;
        #[allow(clippy::needless_range_loop)] // four arrays by level
        for j in 0..DISC_COUNT {
            rates.risk[j] = if now.disc_force[j] > 0.0 {
                rates.disc_force[j] * inverse[j]
            } else {
                0.0
            };
            if now.risk[j] >= risk_max && rates.risk[j] > rates.risk_max {
                rates.risk_max = rates.risk[j];
            }
        }
        rates.risk_level = 0.0;
        rates
    }

    fn evaluate_with_gravity(
        model: &SpineModel,
        x: &[f64],
        v: &[f64],
        a: f64,
        g: f64,
        running: &Running,
    ) -> Outputs {
        let n = model.dof();
        // Displacement and velocity relative to the seat of every body, the pelvis 0 when it is
        // strapped to the seat.
        let (mut position, mut velocity) = ([0.0; BODY_COUNT], [0.0; BODY_COUNT]);
        position[..n].copy_from_slice(&x[..n]);
        velocity[..n].copy_from_slice(&v[..n]);
        let mut outputs = Outputs::zeros();
        // Finite or not, as computed: the interface is where that is refused.
        outputs
            .slots()
            .fill(model, &position, &velocity, a, g, running);
        outputs
    }

    /// All outputs 0.
    pub fn zeros() -> Outputs {
        OutputsOf::splat(0.0)
    }

    /// The value of one output quantity.
    pub fn get(&self, quantity: Quantity) -> f64 {
        match quantity {
            Quantity::Compression(j) => self.compression[j],
            Quantity::DiscForce(j) => self.disc_force[j],
            Quantity::BodyForce(i) => self.body_force[i],
            Quantity::SeatForce => self.seat_force,
            Quantity::HeadAcceleration => self.head_acceleration,
            Quantity::Dri => self.dri,
            Quantity::DriMax => self.dri_max,
            Quantity::CushionCompression => self.cushion_compression,
            Quantity::CushionForce => self.cushion_force,
            Quantity::Risk(j) => self.risk[j],
            Quantity::RiskMax => self.risk_max,
            Quantity::RiskLevel => self.risk_level,
            Quantity::DriInjuryProbability => self.dri_injury_probability,
        }
    }
}

/// The chain's outputs at one state (all but the DRI's): disc compressions and forces, body
/// forces, the seat force along its load path and the head's acceleration; and whether they
/// are all finite, tested here on the values just computed (mostly still in registers: loads
/// of what was just stored, in other widths than it was stored with, would wait for the
/// stores).
#[apply(crate::lanes::unfused_targets!)]
#[allow(clippy::too_many_arguments)]
fn chain_outputs<'a>(
    subject: &Subject,
    cushion: Option<Cushion>,
    law_force: Option<f64>,
    frame: Option<f64>,
    inverse_strength: &[f64; DISC_COUNT],
    position: &[f64; BODY_COUNT],
    velocity: &[f64; BODY_COUNT],
    a: f64,
    g: f64,
    outputs: &mut OutputSlots<'a, f64>,
) -> bool {
    chain_outputs_of(
        subject,
        cushion,
        law_force,
        frame,
        inverse_strength,
        position,
        velocity,
        a,
        g,
        outputs,
    );
    // Sums, differences and products of finite values are finite or overflow, and a non-finite
    // operand makes them non-finite; each compression enters its disc's force, and each disc
    // force a body force: finite body forces (with the outputs beside them) mean finite
    // compressions and disc forces (and risks, a disc force's positive part over a strength).
    // A third of the values to test.
    all_finite(&*outputs.body_force)
        & all_finite(&[
            *outputs.seat_force,
            *outputs.head_acceleration,
            *outputs.cushion_compression,
            *outputs.cushion_force,
        ])
}

/// [`chain_outputs`] of one run or of several side by side: fixed lengths, so that every loop
/// vectorises without branches. `law_force`, with a cushion, is the force of its contact law
/// on the pelvis (separation or bottoming); `None` for the linear cushion. `frame` is the
/// velocity the αM term damps against when that is not the seat's
/// ([`contact::free_damping_frame`]: the airborne occupant's centre of mass); its forces then
/// act within the occupant and none on the seat.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn chain_outputs_of<T: Real>(
    subject: &Subject,
    cushion: Option<Cushion>,
    law_force: Option<T>,
    frame: Option<T>,
    inverse_strength: &[f64; DISC_COUNT],
    position: &[T; BODY_COUNT],
    velocity: &[T; BODY_COUNT],
    a: T,
    g: f64,
    outputs: &mut OutputSlots<'_, T>,
) {
    let (alpha, beta) = (subject.alpha, subject.beta);
    let (compression, disc_force) = (&mut *outputs.compression, &mut *outputs.disc_force);
    each_index!(T, DISC_COUNT, |j| {
        compression[j] = position[j + 1] - position[j];
        let rate = velocity[j + 1] - velocity[j];
        disc_force[j] = (compression[j] + rate * beta) * subject.stiffnesses[j];
    });
    let zero = T::splat(0.0);
    let risk = &mut *outputs.risk;
    each_index!(T, DISC_COUNT, |j| {
        risk[j] = disc_force[j].raise_to(zero) * inverse_strength[j];
    });
    // The elastic force from below on each body (its disc's, or the cushion's on the pelvis)
    // and from above (the disc over it, none on the head): m ẍ = below − above − α m ẋ − m u,
    // the chain's K x + C ẋ in one pass.
    let masses = &subject.masses;
    let relative: [T; BODY_COUNT];
    let damped = match frame {
        None => velocity,
        Some(f) => {
            relative = std::array::from_fn(|i| velocity[i] - f);
            &relative
        }
    };
    let damper = |i: usize| damped[i] * (alpha * masses[i]);
    let weight = |i: usize| T::splat(masses[i] * g);
    let body_force = &mut *outputs.body_force;
    // The head: nothing above it (x − 0 is x, so no term is written for it).
    body_force[0] = disc_force[0] - damper(0) - weight(0);
    each_index!(T, DISC_COUNT - 1, |j| {
        let i = j + 1;
        body_force[i] = disc_force[i] - disc_force[j] - damper(i) - weight(i);
    });
    let last = BODY_COUNT - 1;
    let below = match (cushion, law_force) {
        (Some(_), Some(force)) => force,
        (Some(c), None) => position[last] * -c.stiffness - velocity[last] * c.damping,
        (None, _) => zero,
    };
    body_force[last] = below - disc_force[DISC_COUNT - 1] - damper(last) - weight(last);
    // The dampers' reactions on the seat frame, summed in four lanes (a short dependency chain
    // instead of one add after another).
    let mut lanes = [zero; 4];
    each_index!(T, BODY_COUNT, |i| {
        lanes[i % 4] = lanes[i % 4] + damper(i);
    });
    // Against the occupant's own centre of mass the dampers' forces sum to zero (to rounding)
    // and none reaches the seat.
    let damper_reaction = if frame.is_some() {
        zero
    } else {
        (lanes[0] + lanes[1]) + (lanes[2] + lanes[3])
    };
    if cushion.is_none() {
        // The strapped pelvis moves with the seat: m a, whatever the forces on it.
        body_force[BODY_COUNT - 1] = a * subject.masses[BODY_COUNT - 1];
    }
    let (seat_force, cushion_compression, cushion_force) = match cushion {
        Some(c) => {
            let compression = -position[BODY_COUNT - 1];
            // The linear law's force, the same bits as `below` (a product by −k is the negated
            // product by k).
            let force = match law_force {
                Some(force) => force,
                None => compression * c.stiffness - velocity[BODY_COUNT - 1] * c.damping,
            };
            (force - damper_reaction, compression, force)
        }
        None => {
            let pelvis = (a + T::splat(g)) * subject.masses[BODY_COUNT - 1];
            (
                disc_force[DISC_COUNT - 1] - damper_reaction + pelvis,
                zero,
                zero,
            )
        }
    };
    *outputs.seat_force = seat_force;
    *outputs.cushion_compression = cushion_compression;
    *outputs.cushion_force = cushion_force;
    *outputs.head_acceleration = body_force[0] / subject.masses[0];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Cushion, ModelOptions, STANDARD_GRAVITY};
    use crate::simulation::{Simulation, Solver};
    use crate::subject::Subject;

    fn as_vec(o: &Outputs) -> Vec<f64> {
        Quantity::all(true).iter().map(|q| o.get(*q)).collect()
    }

    fn models() -> Vec<SpineModel> {
        let cushioned = ModelOptions {
            cushion: Some(Cushion::VAN_TOEN_MEAN),
            gravity: STANDARD_GRAVITY,
            ..Default::default()
        };
        vec![
            SpineModel::paper(),
            SpineModel::new(Subject::paper(), cushioned).unwrap(),
        ]
    }

    /// A state mid-pulse: 60 ms into a 20 g/0.1 s ramp.
    fn mid_pulse(model: &SpineModel) -> Simulation {
        let mut sim = Simulation::new(model.clone(), Solver::Exact).unwrap();
        for k in 0..60 {
            sim.advance(
                1e-3,
                2000.0 * k as f64 * 1e-3,
                2000.0 * (k + 1) as f64 * 1e-3,
            )
            .unwrap();
        }
        sim
    }

    /// `fill` calls the outputs finite exactly when all of them are: a NaN or an infinity in
    /// any displacement or velocity, or one so large that a force overflows, is seen.
    #[test]
    fn fill_tells_whether_every_output_is_finite() {
        let as_array = |values: &[f64]| -> [f64; BODY_COUNT] {
            std::array::from_fn(|i| values.get(i).copied().unwrap_or(0.0))
        };
        for model in models() {
            let sim = mid_pulse(&model);
            let s = sim.state();
            let (x, v) = (as_array(&s.x), as_array(&s.v));
            let mut checked = 0;
            for body in 0..model.dof() {
                for bad in [
                    f64::NAN,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    1e305,
                    -1e305,
                    1e200,
                ] {
                    for (position, velocity) in [(with(&x, body, bad), v), (x, with(&v, body, bad))]
                    {
                        let mut outputs = Outputs::zeros();
                        let finite = outputs.slots().fill(
                            &model,
                            &position,
                            &velocity,
                            120.0,
                            9.81,
                            &running(s.dri[0]),
                        );
                        let all = as_vec(&outputs).iter().all(|o| o.is_finite());
                        assert_eq!(finite, all, "body {body}, {bad}");
                        checked += usize::from(!finite);
                    }
                }
            }
            assert!(checked > 4 * model.dof(), "{checked} non-finite cases");
            let mut outputs = Outputs::zeros();
            assert!(
                outputs
                    .slots()
                    .fill(&model, &x, &v, 120.0, 9.81, &running(s.dri[0]))
            );
        }
    }

    fn running(dri_deflection: f64) -> Running {
        Running::new(dri_deflection, 0.5, 0.7, Some(3))
    }

    fn with(values: &[f64; BODY_COUNT], i: usize, value: f64) -> [f64; BODY_COUNT] {
        let mut changed = *values;
        changed[i] = value;
        changed
    }

    /// The flat array is the outputs in [`Quantity::all`] order, each at its `flat_index`.
    #[test]
    fn flat_outputs_are_in_canonical_order() {
        for (k, quantity) in Quantity::all(true).into_iter().enumerate() {
            assert_eq!(quantity.flat_index(), k, "{}", quantity.name());
        }
        for model in models() {
            let sim = mid_pulse(&model);
            let mut flat = [f64::NAN; OUTPUT_COUNT];
            sim.outputs_into(120.0, &mut OutputSlots::flat(&mut flat));
            assert_eq!(flat.to_vec(), as_vec(&sim.outputs(120.0)));
        }
    }

    #[test]
    fn linear_part_is_the_outputs_without_their_offset() {
        for model in models() {
            let sim = mid_pulse(&model);
            let s = sim.state();
            let a = 120.0;
            let full = Outputs::evaluate(&model, &s.x, &s.v, a, s.dri[0], 0.0);
            let zero = vec![0.0; model.dof()];
            let offset = Outputs::evaluate(&model, &zero, &zero, 0.0, 0.0, 0.0);
            let linear = Outputs::linear_part(&model, &s.x, &s.v, a, s.dri[0]);
            let (full, offset, linear) = (as_vec(&full), as_vec(&offset), as_vec(&linear));
            for k in 0..full.len() {
                let q = Quantity::all(true)[k];
                let affine = !matches!(
                    q,
                    Quantity::DriMax
                        | Quantity::Risk(_)
                        | Quantity::RiskMax
                        | Quantity::RiskLevel
                        | Quantity::DriInjuryProbability
                );
                if !affine {
                    continue;
                }
                let scale = full[k].abs().max(offset[k].abs()).max(1e-9);
                assert!(
                    (full[k] - offset[k] - linear[k]).abs() <= 1e-12 * scale,
                    "{}: {} vs {}",
                    Quantity::all(true)[k].name(),
                    full[k] - offset[k],
                    linear[k]
                );
            }
        }
    }

    #[test]
    fn one_pass_over_the_chain_equals_its_equations_of_motion() {
        for model in models() {
            let sim = mid_pulse(&model);
            let s = sim.state();
            let (a, n) = (120.0, model.dof());
            let outputs = sim.outputs(a);
            // ẍ from M ẍ = −K x − C ẋ − M (a + g), the matrices as assembled.
            let mut acceleration = vec![0.0; n];
            model.acceleration(&s.x, &s.v, a + model.options().gravity, &mut acceleration);
            let masses = &model.subject().masses;
            let expected: Vec<f64> = (0..BODY_COUNT)
                .map(|i| masses[i] * (acceleration.get(i).copied().unwrap_or(0.0) + a))
                .collect();
            // Each body's force is the difference of the disc forces on either side of it: its
            // rounding is on their scale.
            let scale = outputs
                .disc_force
                .iter()
                .fold(0.0f64, |m, f| m.max(f.abs()));
            for (i, (got, want)) in outputs.body_force.iter().zip(&expected).enumerate() {
                assert!(
                    (got - want).abs() <= 1e-12 * scale,
                    "{}: {got} vs {want}",
                    BODY_NAMES[i]
                );
            }
            let head = acceleration[0] + a;
            assert!((outputs.head_acceleration - head).abs() <= 1e-12 * head.abs());
        }
    }

    /// The models of [`models`], and the cushion with separation and bottoming (bottomed at
    /// 10 mm, so that the mid-pulse state is bottomed, away from every switching surface) and
    /// lifted off the seat (airborne).
    fn models_with_contact() -> Vec<(SpineModel, f64)> {
        let contact = ModelOptions {
            cushion: Some(Cushion::VAN_TOEN_MEAN),
            gravity: STANDARD_GRAVITY,
            contact: crate::model::ContactLaw {
                separation: true,
                bottoming: Some(crate::model::Bottoming {
                    bottom_out: 0.01,
                    stiffness: 1e6,
                }),
            },
            ..Default::default()
        };
        let contact = SpineModel::new(Subject::paper(), contact).unwrap();
        let mut all: Vec<_> = models().into_iter().map(|m| (m, 0.0)).collect();
        all.extend([(contact.clone(), 0.0), (contact, 0.05)]);
        all
    }

    #[test]
    fn rates_are_the_time_derivatives_of_the_outputs() {
        for (model, lift) in models_with_contact() {
            let mut sim = mid_pulse(&model);
            if lift > 0.0 {
                let mut state = sim.state().clone();
                state.x.iter_mut().for_each(|x| *x += lift);
                state.regime = crate::contact::law_regime(
                    Cushion::VAN_TOEN_MEAN,
                    model.options().contact,
                    -state.x[model.dof() - 1],
                    -state.v[model.dof() - 1],
                );
                sim.set_state(state).unwrap();
            }
            let regime = crate::contact::law_regime(
                Cushion::VAN_TOEN_MEAN,
                model.options().contact,
                -sim.state().x[model.dof() - 1],
                -sim.state().v[model.dof() - 1],
            );
            let (a0, slope) = (120.0, 2000.0);
            let s = sim.state().clone();
            let exact =
                Outputs::rates_running(&model, &s.x, &s.v, a0, slope, s.dri, s.dri_max, s.risk_max);
            // Second-order one-sided difference along the exact solution (the lifted chain's
            // pelvis is under the force of its disc alone, its jerk large: shorter steps).
            let h = if lift > 0.0 { 5e-8 } else { 2e-6 };
            let at = |k: f64| {
                let mut sim = sim.clone();
                if k > 0.0 {
                    sim.advance(k * h, a0, a0 + slope * k * h).unwrap();
                }
                as_vec(&sim.outputs(a0 + slope * k * h))
            };
            let (y0, y1, y2) = (at(0.0), at(1.0), at(2.0));
            let exact = as_vec(&exact);
            let quantities = Quantity::all(true);
            // The largest rate of each unit: a body's force is a difference of its discs'.
            let unit_scale = |q: Quantity| {
                quantities
                    .iter()
                    .zip(&exact)
                    .filter(|(p, _)| p.unit() == q.unit())
                    .fold(0.0f64, |m, (_, e)| m.max(e.abs()))
            };
            for (k, &q) in quantities.iter().enumerate() {
                let fd = (-3.0 * y0[k] + 4.0 * y1[k] - y2[k]) / (2.0 * h);
                // The lifted chain's difference is good to a few parts in 10⁷ of its unit's
                // largest rate (near the pelvis): checked to 10⁻⁶ of it.
                let floor = if lift > 0.0 { 0.1 * unit_scale(q) } else { 0.0 };
                let scale = exact[k].abs().max(1e-6).max(floor);
                assert!(
                    (fd - exact[k]).abs() <= 1e-5 * scale,
                    "{:?} {regime:?}: {}: finite difference {fd} vs exact {}",
                    model.options().contact,
                    q.name(),
                    exact[k]
                );
            }
        }
    }

    #[test]
    fn names_parse_back_to_their_quantity() {
        let all = Quantity::all(true);
        assert_eq!(all.len(), 25 * 2 + 26 + 5 + 1 + 25 + 3);
        assert_eq!(all.len(), OUTPUT_COUNT);
        assert_eq!(Quantity::base(true).len(), BASE_OUTPUT_COUNT);
        assert_eq!(all[..BASE_OUTPUT_COUNT], Quantity::base(true)[..]);
        assert!(all[BASE_OUTPUT_COUNT..].iter().all(|q| q.is_added()));
        assert_eq!(Quantity::parse("T12_L1.risk"), Some(Quantity::Risk(19)));
        assert_eq!(Quantity::parse("T12.risk"), None);
        for q in all {
            assert_eq!(Quantity::parse(&q.name()), Some(q), "{}", q.name());
        }
        assert_eq!(
            Quantity::parse("L5_S1.compression"),
            Some(Quantity::Compression(24))
        );
        assert_eq!(Quantity::parse("T1.force"), Some(Quantity::BodyForce(8)));
        assert_eq!(Quantity::parse("T1.compression"), None);
        assert_eq!(Quantity::parse("T13.force"), None);
        assert_eq!(Quantity::parse("seat_acceleration"), None);
    }
}
