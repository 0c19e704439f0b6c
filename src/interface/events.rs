//! Model Exchange state events of the contact cushion (separation and bottoming): the event
//! indicators, the state derivatives in the current regime and the regime an event moves to.
//!
//! How a state event is declared and handled follows FMI 2.0 section 3.1 and 3.2.2 (the event
//! indicators z(t) of `fmi2GetEventIndicators`, a crossing of zero being a state event; in
//! event mode `fmi2NewDiscreteStates` updates the discrete states, here the regime, and asks
//! for another round while they change) and FMI 3.0 sections 2.2.10 and 3.2 (the indicators
//! are variables listed as `<EventIndicator>` in the ModelStructure; `fmi3UpdateDiscreteStates`
//! reports `discreteStatesNeedUpdate`), as Reference-FMUs' BouncingBall does for its height.
//!
//! The number of event indicators is fixed by the model description (FMI 2.0's
//! `numberOfEventIndicators`; FMI 3.0 allows it to depend on structural parameters only, and
//! this FMU has none), so all [`NUMBER_OF_EVENT_INDICATORS`] are always declared. One whose
//! option is off (and all three on the rigid seat or the linear cushion) returns the constant
//! [`INACTIVE`], which never crosses zero, so the importer sees no event from it.
//!
//! A switch of the regime changes no continuous state (the cushion force is a function of the
//! state), so `valuesOfContinuousStatesChanged` stays false; the regime is a function of the
//! state's signs, so one round of event iteration settles it and the next reports no further
//! update.

use crate::Error;
use crate::contact::{self, Regime};
use crate::model::SpineModel;

/// The event indicators: δ (the cushion compression, m), the cushion force before clamping
/// k·δ + c·δ̇ [+ k_bottom·max(0, δ − bottom_out)] (N), and δ − bottom_out (m).
pub const NUMBER_OF_EVENT_INDICATORS: usize = 3;

/// The value of an indicator whose option is off: positive and constant, never a crossing.
pub const INACTIVE: f64 = 1.0;

/// The names of the event indicators' variables (FMI 3.0 declares an indicator as a variable;
/// FMI 2.0 declares the same variables, so both interfaces have them).
pub const INDICATOR_NAMES: [&str; NUMBER_OF_EVENT_INDICATORS] = [
    "cushion.indicator_contact",
    "cushion.indicator_force",
    "cushion.indicator_bottom_out",
];

/// The descriptions of the indicators' variables.
pub const INDICATOR_DESCRIPTIONS: [&str; NUMBER_OF_EVENT_INDICATORS] = [
    "Event indicator of the cushion with cushion.separation: its compression (m), zero where \
     the pelvis lands or leaves it; 1 when separation is off",
    "Event indicator of the cushion with cushion.separation: its force before the clamp at \
     zero, k*delta + c*rate [+ k_bottom*max(0, delta - bottom_out)] (N), zero where it stops \
     pushing; 1 when separation is off",
    "Event indicator of the cushion with cushion.bottoming: compression minus \
     cushion.bottom_out (m), zero where it bottoms out; 1 when bottoming is off",
];

/// Whether the model's cushion has a non-linear contact law (separation or bottoming).
pub(crate) fn has_events(model: &SpineModel) -> bool {
    let options = model.options();
    options.cushion.is_some() && !options.contact.is_linear()
}

/// The event indicators at (x, ẋ) into `out`.
pub(crate) fn indicators(
    model: &SpineModel,
    x: &[f64],
    v: &[f64],
    out: &mut [f64; NUMBER_OF_EVENT_INDICATORS],
) {
    *out = [INACTIVE; NUMBER_OF_EVENT_INDICATORS];
    let options = model.options();
    let (Some(cushion), law) = (options.cushion, options.contact) else {
        return;
    };
    let n = model.dof();
    let (delta, rate) = (-x[n - 1], -v[n - 1]);
    if law.separation {
        let bottom = law
            .bottoming
            .map_or(0.0, |b| b.stiffness * (delta - b.bottom_out).max(0.0));
        out[0] = delta;
        out[1] = cushion.stiffness * delta + cushion.damping * rate + bottom;
    }
    if let Some(b) = law.bottoming {
        out[2] = delta - b.bottom_out;
    }
}

/// The regime the state (x, ẋ) lies in, by the signs of the indicators: the regime event mode
/// moves to.
pub(crate) fn regime_at(model: &SpineModel, x: &[f64], v: &[f64]) -> Regime {
    let options = model.options();
    match options.cushion {
        Some(cushion) if !options.contact.is_linear() => {
            let n = model.dof();
            contact::law_regime(cushion, options.contact, -x[n - 1], -v[n - 1])
        }
        _ => Regime::Contact,
    }
}

/// Turns the linear cushion's pelvis acceleration change `d_acceleration` (of
/// [`SpineModel::acceleration`], for a state change (dx, dv)) into that of `regime`: the
/// airborne pelvis feels no cushion and every airborne body's αM damping acts against the
/// centre of mass, the bottomed pelvis also feels k_bottom·(δ − bottom_out). With
/// `affine` the constant part (−k_bottom·bottom_out) is added too: the accelerations
/// themselves rather than their change.
pub(crate) fn correct_acceleration(
    model: &SpineModel,
    dx: &[f64],
    dv: &[f64],
    regime: Regime,
    affine: bool,
    d_acceleration: &mut [f64],
) {
    let options = model.options();
    if options.cushion.is_none() || options.contact.is_linear() {
        return;
    }
    let n = model.dof();
    let mass = model.masses()[n - 1];
    let (delta, rate) = (-dx[n - 1], -dv[n - 1]);
    match regime {
        Regime::Contact => {}
        Regime::Airborne => {
            // The pelvis's diagonal terms less the cushion's, as the contact integrator's
            // airborne system has them: the L5-S1 disc's stiffness and its Rayleigh damping.
            let subject = model.subject();
            let disc = subject.stiffnesses[n - 2];
            let k_cushion = model.stiffness().diagonal[n - 1] - disc;
            let c_cushion =
                model.damping().diagonal[n - 1] - (subject.beta * disc + subject.alpha * mass);
            d_acceleration[n - 1] -= (k_cushion * delta + c_cushion * rate) / mass;
            // Nothing ties the airborne occupant to the seat: αM damps against its centre of
            // mass (`contact::free_damping_frame`), α·v̄ back on every body.
            let frame = subject.alpha * contact::centre_of_mass_velocity(model.masses(), dv);
            d_acceleration[..n].iter_mut().for_each(|a| *a += frame);
        }
        Regime::Bottomed => {
            if let Some(b) = options.contact.bottoming {
                let offset = if affine { b.bottom_out } else { 0.0 };
                d_acceleration[n - 1] += b.stiffness * (delta - offset) / mass;
            }
        }
    }
}

/// The reason a Co-Simulation step is discarded rather than failed: the contact switched more
/// often inside it than [`contact::MAX_SWITCHES`], or the step is longer than the contact
/// screens in bounded work ([`contact::ContactIntegrator::longest_step`]). Either way the
/// contact integrator leaves the state as it was, and shorter steps go on.
pub(crate) fn discarded_step(error: &Error) -> Option<String> {
    match error {
        Error::Chattering(chattering) => Some(chattering.to_string()),
        Error::StepTooLong(too_long) => Some(too_long.to_string()),
        _ => None,
    }
}

/// How far ahead (s) event mode looks at the motion to decide the regime: far past the
/// importer's root location (a few ulps of the time), far short of any motion of the spine.
pub const PROBE: f64 = 1e-8;

/// The regime event mode moves to at (x, ẋ) with pelvis acceleration `acceleration`: that of
/// the state [`PROBE`] later, to first order (so that a state within rounding of a switching
/// surface goes where the motion takes it).
pub(crate) fn regime_after(model: &SpineModel, x: &[f64], v: &[f64], acceleration: f64) -> Regime {
    let n = model.dof();
    let (mut x, mut v) = (x.to_vec(), v.to_vec());
    x[n - 1] += v[n - 1] * PROBE;
    v[n - 1] += acceleration * PROBE;
    regime_at(model, &x, &v)
}

#[cfg(test)]
mod tests {
    use super::discarded_step;
    use crate::Error;
    use crate::contact::{ContactIntegrator, ContactLaw, Regime};
    use crate::model::{Cushion, ModelOptions, SpineModel};
    use crate::numerical::NumericalError;
    use crate::subject::Subject;

    #[test]
    fn a_chattering_step_is_discarded_and_another_failure_is_not() {
        // Dropped from 5 cm onto a stiff, nearly undamped cushion that it may leave, a subject
        // without the αM damping bounces dozens of times in one second: more switches than one
        // step may hold.
        let options = ModelOptions {
            cushion: Some(Cushion {
                stiffness: 1e6,
                damping: 20.0,
            }),
            gravity: 9.81,
            ..Default::default()
        };
        let subject = Subject {
            alpha: 0.0,
            beta: 1e-5,
            ..Subject::paper()
        };
        let model = SpineModel::new(subject, options).unwrap();
        let law = ContactLaw {
            separation: true,
            bottoming: None,
        };
        let mut integrator = ContactIntegrator::new(&model, law).unwrap();
        let (mut x, mut v, _) = integrator.initial_state().unwrap();
        x.iter_mut().for_each(|xi| *xi += 0.05);
        let mut regime = Regime::Airborne;
        let error = integrator
            .advance(&mut x, &mut v, &mut regime, 1.0, 9.81, 9.81)
            .unwrap_err();
        let Error::Chattering(chattering) = &error else {
            panic!("not refused as chattering: {error}");
        };
        assert_eq!((chattering.max_switches, chattering.step), (16, 1.0));
        let reason = discarded_step(&error).expect("a chattering step is discarded");
        let at = format!("{:?}", chattering.at);
        assert_eq!(
            reason,
            format!(
                "the contact switches more than 16 times in one step of 1.0 s (chattering, \
                 refused at {at} s into it); take shorter steps"
            )
        );
        assert_eq!(error.to_string(), format!("numerical failure: {reason}"));
        // The same words as another numerical failure are not a chattering contact.
        assert_eq!(
            discarded_step(&Error::Numerical(NumericalError(reason.clone()))),
            None
        );
    }
}
