//! Model Exchange on an [`Instance`]: the continuous states and their derivatives, the event
//! and continuous-time modes, the DRI peak over accepted steps, and the directional and adjoint
//! derivatives (and Co-Simulation's output derivatives) from the model's linear structure.

use crate::contact::{ExplicitLimit, explicit_limit};
use crate::dri::{dri_derivative, hermite_peak};
use crate::levels::DISC_NAMES;
use crate::outputs::{Outputs, Quantity, injury_probability_slope};
use crate::risk::RiskPeak;
use crate::simulation::State;

use super::description::NUMBER_OF_EVENT_INDICATORS;
use super::events;
use super::instance::{Instance, require_finite, state_name, variable_name};
use super::logger::CATEGORY_ERROR;
use super::phase::{Call, Phase};
use super::variables::{Binding, Kind, STATE_COUNT, STATE_VECTOR, StateVariable, lookup};
use super::{CallError, CallResult, FmiVersion, LogSink, Status};

/// `x` to three significant digits, in its shortest round-trip form (`1710.0`, `0.0244`).
fn three_digits(x: f64) -> String {
    let rounded: f64 = format!("{x:.2e}").parse().unwrap_or(x);
    format!("{rounded:?}")
}

/// The body state of largest magnitude (the one that makes a state unusable), with its value.
fn largest_body_state(state: &State) -> (&'static str, f64) {
    let slots = (0..state.x.len())
        .map(|i| (StateVariable::X(i).slot(), state.x[i]))
        .chain((0..state.v.len()).map(|i| (StateVariable::V(i).slot(), state.v[i])));
    slots
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .map_or(("?", f64::NAN), |(slot, value)| (state_name(slot), value))
}

impl<S: LogSink> Instance<S> {
    /// The continuous state vector now (the Pelvis states are 0 with the rigid seat).
    pub(super) fn continuous_states(&mut self) -> Result<[f64; STATE_COUNT], String> {
        let sim = self.ensure_simulation()?;
        let s = sim.state();
        let mut out = [0.0; STATE_COUNT];
        for (i, (x, v)) in s.x.iter().zip(&s.v).enumerate() {
            out[StateVariable::X(i).slot()] = *x;
            out[StateVariable::V(i).slot()] = *v;
        }
        out[StateVariable::DriX.slot()] = s.dri[0];
        out[StateVariable::DriV.slot()] = s.dri[1];
        Ok(out)
    }

    /// The derivatives of the state vector at the current state and input.
    pub(super) fn derivatives(&mut self) -> Result<[f64; STATE_COUNT], String> {
        let input = self.input;
        let sim = self.ensure_simulation()?;
        let model = sim.model();
        let s = sim.state();
        let mut acceleration = vec![0.0; model.dof()];
        model.acceleration(
            &s.x,
            &s.v,
            input + model.options().gravity,
            &mut acceleration,
        );
        // The cushion's regime (separation, bottoming), which changes only at events.
        events::correct_acceleration(model, &s.x, &s.v, s.regime, true, &mut acceleration);
        let mut out = [0.0; STATE_COUNT];
        for (i, (v, a)) in s.v.iter().zip(&acceleration).enumerate() {
            out[StateVariable::X(i).slot()] = *v;
            out[StateVariable::V(i).slot()] = *a;
        }
        let dri = dri_derivative(s.dri, input);
        out[StateVariable::DriX.slot()] = dri[0];
        out[StateVariable::DriV.slot()] = dri[1];
        Ok(out)
    }

    /// Model Exchange: takes the current point as accepted, folding the DRI peak since the
    /// last accepted point (cubic Hermite interpolant of the DRI states) into `DRI_max`.
    pub(super) fn commit_dri(&mut self) -> Result<(), String> {
        let Some((_, sim)) = self.simulation.as_mut() else {
            return Ok(());
        };
        let mut state = sim.state().clone();
        let (t0, s0) = self.dri_commit;
        let peak = hermite_peak(t0, s0, state.time, state.dri);
        // The levels' risks at the accepted point raise risk_max (the importer's solver
        // decides how finely the run is sampled).
        let model = sim.model();
        let u = self.input + model.options().gravity;
        let risk = RiskPeak::at(&sim.loads_at(&state.x, &state.v, u));
        let risen = risk.max > state.risk_max;
        if risen {
            (state.risk_max, state.risk_level) = (risk.max, risk.level);
        }
        if peak > state.dri_max || risen {
            state.dri_max = state.dri_max.max(peak);
            let refused = |_| {
                if peak.is_finite() {
                    let (name, value) = largest_body_state(&state);
                    format!(
                        "risk_max would become {:?}: the body states are not usable ({name} = \
                         {value:?})",
                        state.risk_max
                    )
                } else {
                    format!(
                        "DRI_max would become {peak:?}: the DRI states are not usable (DRI.x = \
                         {:?}, DRI.v = {:?})",
                        state.dri[0], state.dri[1]
                    )
                }
            };
            sim.set_state(state.clone()).map_err(refused)?;
        }
        self.dri_commit = (state.time, state.dri);
        self.outputs_fresh = false;
        Ok(())
    }

    /// FMI 2.0 also allows it in event mode (FMI 2.0 section 3.2.3), FMI 3.0 only from
    /// continuous-time mode (FMI 3.0 sections 2.3.5 and 3.2.1).
    pub(crate) fn enter_event_mode(&mut self) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::EnterEventMode)?;
        self.commit_dri()?;
        self.phase = Phase::EventMode;
        Ok(Status::Ok)
    }

    /// fmi2NewDiscreteStates / fmi3UpdateDiscreteStates: one round of event iteration (FMI
    /// 2.0 section 3.2.2, FMI 3.0 section 3.2.3). The one discrete state is the cushion's
    /// regime: it becomes the regime the state's event indicators give; when that changed it,
    /// the second value (newDiscreteStatesNeeded, discreteStatesNeedUpdate) asks for another
    /// round, which then finds it settled. The continuous states never change at an event.
    pub(crate) fn new_discrete_states(&mut self) -> Result<(Status, bool), CallError> {
        self.require_interface(true)?;
        self.require(Call::NewDiscreteStates)?;
        if !events::has_events(self.simulation_mut()?.model()) {
            return Ok((Status::Ok, false));
        }
        let start = self.simulation_mut()?.state().clone();
        // The importer's root finder stops on either side of the crossing, within rounding: the
        // regime is that of the state a moment later (events::PROBE), moving as it does in the
        // candidate regime, until the candidate is the regime it moves into.
        let mut candidate = start.regime;
        for _ in 0..4 {
            let sim = self.simulation_mut()?;
            let mut state = start.clone();
            state.regime = candidate;
            sim.set_state(state).map_err(|e| e.to_string())?;
            self.outputs_fresh = false;
            let rates = self.derivatives()?;
            let sim = self.simulation_mut()?;
            let n = sim.model().dof();
            let acceleration = rates[StateVariable::V(n - 1).slot()];
            let next = events::regime_after(sim.model(), &start.x, &start.v, acceleration);
            if next == candidate {
                break;
            }
            candidate = next;
        }
        let mut state = start.clone();
        state.regime = candidate;
        self.simulation_mut()?
            .set_state(state)
            .map_err(|e| e.to_string())?;
        self.outputs_fresh = false;
        Ok((Status::Ok, candidate != start.regime))
    }

    /// The event indicators at the current state ([`events::indicators`]).
    pub(super) fn event_indicators(&mut self) -> Result<[f64; NUMBER_OF_EVENT_INDICATORS], String> {
        let sim = self.ensure_simulation()?;
        let s = sim.state();
        let mut z = [events::INACTIVE; NUMBER_OF_EVENT_INDICATORS];
        events::indicators(sim.model(), &s.x, &s.v, &mut z);
        Ok(z)
    }

    pub(crate) fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::EnterContinuousTimeMode)?;
        self.phase = Phase::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    /// fmi2CompletedIntegratorStep: the step is accepted; returns the status and
    /// (enterEventMode, terminateSimulation), both false.
    ///
    /// A state no motion of a spine reaches (a disc compressed, stretched or moving past
    /// [`crate::model::SpineModel::compression_bounds`]) is the importer's integration diverging, typically an
    /// explicit method at a step longer than the model's stiff modes allow. The step is then
    /// refused with Discard, the state left as it was set, naming the disc, the model's
    /// stiffest rate and the step an explicit method needs: FMI 2.0 section 2.1.3 (fmi2Discard,
    /// for Model Exchange: "perform a smaller step size and evaluate the model equations
    /// again ... because a function is outside of its domain"; if the importer cannot, "the
    /// simulation has to be terminated") and FMI 3.0 section 2.2.4 (fmi3Discard: "signal
    /// numerical problems during model evaluation forcing smaller step sizes"; an importer
    /// that does not try again must treat it as fmi3Error). The check is made on accepted
    /// points only: the trial stages of an adaptive method may pass through such states and be
    /// rejected by its error control.
    pub(crate) fn completed_integrator_step(&mut self) -> Result<(Status, bool, bool), CallError> {
        self.require_interface(true)?;
        self.require(Call::CompletedIntegratorStep)?;
        if let Some(reason) = self.diverged()? {
            let function = match S::VERSION {
                FmiVersion::Fmi2 => "fmi2CompletedIntegratorStep",
                FmiVersion::Fmi3 => "fmi3CompletedIntegratorStep",
            };
            self.logger.log(
                Status::Discard,
                CATEGORY_ERROR,
                &format!("{function} discarded: {reason}"),
            );
            return Ok((Status::Discard, false, false));
        }
        self.commit_dri()?;
        Ok((Status::Ok, false, false))
    }

    /// Why the current state is that of a diverged integration, if it is (see
    /// [`Self::completed_integrator_step`]).
    fn diverged(&mut self) -> Result<Option<String>, String> {
        let sim = self.ensure_simulation()?;
        let model = sim.model();
        let state = sim.state();
        let Some(past) = model.disc_past_bound(&state.x, &state.v) else {
            return Ok(None);
        };
        let (quantity, unit) = if past.rate {
            ("compression rate", "m/s")
        } else {
            ("compression", "m")
        };
        let ExplicitLimit { rate, euler_step } = explicit_limit(model);
        let euler = if euler_step > 0.0 {
            format!("forward Euler is stable only below {euler_step:.1e} s")
        } else {
            "forward Euler is stable at no step, a mode being undamped".to_owned()
        };
        Ok(Some(format!(
            "the {quantity} of {} is {} {unit}, past the {} {unit} no motion of a spine \
             reaches: the importer's integration has diverged. The model's stiffest rate is \
             {rate:.1e} 1/s (the largest eigenvalue of its state matrix); an explicit method \
             needs steps of about 2/rate = {:.1e} s or shorter ({euler}); take shorter steps \
             or use a stiff (implicit) solver such as CVode's BDF",
            DISC_NAMES[past.disc],
            three_digits(past.value),
            three_digits(past.bound),
            2.0 / rate
        )))
    }

    /// FMI 2.0: in Event Mode and Continuous-Time Mode (the table of FMI 2.0 section 3.2.3,
    /// Reference-FMUs' `MASK_fmi2SetTime`): an importer may set the time at an event instant.
    /// FMI 3.0: Continuous-Time Mode only (its Event Mode list, section 2.3.5, has no
    /// fmi3SetTime).
    pub(crate) fn set_time(&mut self, time: f64) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::SetTime)?;
        if !time.is_finite() {
            return Err(format!("time must be finite, got {time:?}").into());
        }
        let start = self.start_time;
        let sim = self.simulation_mut()?;
        let mut state = sim.state().clone();
        state.time = time - start;
        sim.set_state(state).map_err(|e| e.to_string())?;
        self.outputs_fresh = false;
        Ok(Status::Ok)
    }

    pub(super) fn check_state_count(n: usize) -> Result<(), String> {
        if n == STATE_COUNT {
            Ok(())
        } else {
            Err(format!(
                "nx is {n}, the FMU has {STATE_COUNT} continuous states"
            ))
        }
    }

    pub(crate) fn set_continuous_states(&mut self, values: &[f64]) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::SetContinuousStates)?;
        Self::check_state_count(values.len())?;
        if let Some(k) = values.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "state {k} ({}) is not finite ({:?})",
                state_name(k),
                values[k]
            )
            .into());
        }
        let sim = self.simulation_mut()?;
        let mut state: State = sim.state().clone();
        let n = state.x.len();
        for i in 0..n {
            state.x[i] = values[StateVariable::X(i).slot()];
            state.v[i] = values[StateVariable::V(i).slot()];
        }
        // With the rigid seat the Pelvis states are identically 0: values set are ignored.
        state.dri = [
            values[StateVariable::DriX.slot()],
            values[StateVariable::DriV.slot()],
        ];
        sim.set_state(state).map_err(|e| e.to_string())?;
        self.outputs_fresh = false;
        Ok(Status::Ok)
    }

    pub(crate) fn get_continuous_states(&mut self, out: &mut [f64]) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::GetContinuousStates)?;
        self.require_values()?;
        Self::check_state_count(out.len())?;
        out.copy_from_slice(&self.continuous_states()?);
        require_finite(out, state_name)?;
        Ok(Status::Ok)
    }

    pub(crate) fn get_derivatives(&mut self, out: &mut [f64]) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::GetDerivatives)?;
        self.require_values()?;
        Self::check_state_count(out.len())?;
        out.copy_from_slice(&self.derivatives()?);
        require_finite(out, |k| {
            STATE_VECTOR
                .get(k)
                .map_or("?", |s| variable_name(s.derivative))
        })?;
        Ok(Status::Ok)
    }

    pub(crate) fn get_event_indicators(&mut self, out: &mut [f64]) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::GetEventIndicators)?;
        if out.len() != NUMBER_OF_EVENT_INDICATORS {
            return Err(format!(
                "ni is {}, the FMU has {NUMBER_OF_EVENT_INDICATORS} \
                 event indicators",
                out.len()
            )
            .into());
        }
        self.require_values()?;
        let z = self.event_indicators()?;
        require_finite(&z, |k| events::INDICATOR_NAMES[k])?;
        out.copy_from_slice(&z);
        Ok(Status::Ok)
    }

    pub(crate) fn get_nominals(&mut self, out: &mut [f64]) -> CallResult {
        self.require_interface(true)?;
        self.require(Call::GetNominals)?;
        Self::check_state_count(out.len())?;
        for (o, state) in out.iter_mut().zip(STATE_VECTOR.iter()) {
            *o = state.nominal;
        }
        Ok(Status::Ok)
    }

    /// fmi2GetDirectionalDerivative: exact Jacobian–vector products from the model's linear
    /// structure. Knowns: the input, and in Model Exchange the continuous states; unknowns:
    /// outputs, and in Model Exchange the state derivatives. The outputs that are piecewise
    /// linear (the risks, the contact cushion force) are differentiated on the piece the
    /// current state lies on ([`Outputs::linear_part_at`]). `DRI_max` changes like DRI while
    /// the current DRI is its maximum (at the kink where the two are equal too), else not at
    /// all (0); `DRI_injury_probability`, the probability at `DRI_max`, follows it. `risk_max`
    /// is raised only when a point is accepted, so a change of the state or input alone does
    /// not move it: 0.
    pub(crate) fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        self.require(Call::GetDirectionalDerivative)?;
        self.require_values()?;
        let me = self.model_exchange();
        let mut d_state = [0.0; STATE_COUNT];
        let mut d_input = 0.0;
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let b =
                lookup(vr).ok_or_else(|| format!("unknown value reference {vr} in vKnown_ref"))?;
            match b.binding {
                Binding::SeatAcceleration => d_input += dv,
                Binding::State(s) if me => d_state[s.slot()] += dv,
                Binding::State(_) => {
                    return Err(format!(
                        "{} is a continuous state; in Co-Simulation the knowns are the \
                         inputs only",
                        b.variable.name
                    )
                    .into());
                }
                _ => {
                    return Err(format!(
                        "{} is not a known (the knowns are seat_acceleration{})",
                        b.variable.name,
                        if me { " and the continuous states" } else { "" }
                    )
                    .into());
                }
            }
        }
        for &vr in unknowns {
            let b = lookup(vr)
                .ok_or_else(|| format!("unknown value reference {vr} in vUnknown_ref"))?;
            match b.binding {
                Binding::Output(_) => {}
                Binding::Derivative(_) if me => {}
                _ => {
                    return Err(format!(
                        "{} is not an unknown (the unknowns are the outputs{})",
                        b.variable.name,
                        if me { " and the state derivatives" } else { "" }
                    )
                    .into());
                }
            }
        }
        let (dri, dri_max) = {
            let outputs = self.outputs()?;
            (
                outputs[Quantity::Dri.flat_index()],
                outputs[Quantity::DriMax.flat_index()],
            )
        };
        let sim = self.ensure_simulation()?;
        let model = sim.model();
        let n = model.dof();
        let dx: Vec<f64> = (0..n)
            .map(|i| d_state[StateVariable::X(i).slot()])
            .collect();
        let dv: Vec<f64> = (0..n)
            .map(|i| d_state[StateVariable::V(i).slot()])
            .collect();
        let d_dri = [
            d_state[StateVariable::DriX.slot()],
            d_state[StateVariable::DriV.slot()],
        ];
        let s = sim.state();
        let linear = Outputs::linear_part_at(model, &s.x, &s.v, &dx, &dv, d_input, d_dri[0]);
        let mut d_acceleration = vec![0.0; n];
        model.acceleration(&dx, &dv, d_input, &mut d_acceleration);
        let regime = sim.state().regime;
        events::correct_acceleration(model, &dx, &dv, regime, false, &mut d_acceleration);
        let d_dri_rate = dri_derivative(d_dri, d_input);
        // DRI_max moves with DRI where the current DRI is the maximum reported.
        let dri_max_active = dri >= dri_max;
        // Into a buffer of our own: the caller's is written only on success.
        let mut result = vec![0.0; out.len()];
        for (o, &vr) in result.iter_mut().zip(unknowns) {
            *o = match lookup(vr).map(|b| b.binding) {
                Some(Binding::Output(crate::outputs::Quantity::DriMax)) if dri_max_active => {
                    linear.dri
                }
                Some(Binding::Output(crate::outputs::Quantity::DriMax)) => 0.0,
                // The probability of the DRI_max reported: it moves with it.
                Some(Binding::Output(crate::outputs::Quantity::DriInjuryProbability))
                    if dri_max_active =>
                {
                    injury_probability_slope(dri_max) * linear.dri
                }
                Some(Binding::Output(crate::outputs::Quantity::DriInjuryProbability)) => 0.0,
                Some(Binding::Output(q)) => linear.get(q),
                Some(Binding::Derivative(StateVariable::X(i))) => dv.get(i).copied().unwrap_or(0.0),
                Some(Binding::Derivative(StateVariable::V(i))) => {
                    d_acceleration.get(i).copied().unwrap_or(0.0)
                }
                Some(Binding::Derivative(StateVariable::DriX)) => d_dri_rate[0],
                Some(Binding::Derivative(StateVariable::DriV)) => d_dri_rate[1],
                _ => 0.0, // not an unknown: refused above
            };
        }
        require_finite(&result, |k| variable_name(unknowns[k]))?;
        out.copy_from_slice(&result);
        Ok(Status::Ok)
    }

    /// Adjoint derivatives (FMI 3.0): `out[j] = Σᵢ seed[i] ∂unknownᵢ/∂knownⱼ`, one directional
    /// derivative per known (the model is linear, so each is exact).
    pub(crate) fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> CallResult {
        // Checks every unknown (and the phase) before anything is sized by their count.
        self.directional_derivative(unknowns, &[], &[], &mut [])?;
        let mut column = vec![0.0; unknowns.len()];
        // Into a buffer of our own: the caller's is written only on success.
        let mut result = vec![0.0; out.len()];
        for (o, &known) in result.iter_mut().zip(knowns) {
            self.directional_derivative(unknowns, &[known], &[1.0], &mut column)?;
            *o = column.iter().zip(seed).map(|(c, s)| c * s).sum();
        }
        require_finite(&result, |j| variable_name(knowns[j]))?;
        out.copy_from_slice(&result);
        Ok(Status::Ok)
    }

    /// fmi2GetRealOutputDerivatives (order 1): the exact time derivative of each output at the
    /// end of the last step, with the input changing at the slope of that step.
    pub(crate) fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        self.require_interface(false)?;
        self.require(Call::GetOutputDerivatives)?;
        self.require_values()?;
        for (&vr, &order) in vrs.iter().zip(orders) {
            let b = self.bound(vr, &[Kind::Real])?;
            let Binding::Output(_) = b.binding else {
                return Err(format!("{} is not an output", b.variable.name).into());
            };
            if order != 1 {
                return Err(format!(
                    "derivative order {order} of {} is not provided \
                     (maxOutputDerivativeOrder=\"1\")",
                    b.variable.name
                )
                .into());
            }
        }
        let (input, rate) = (self.input, self.last_step_input_rate);
        let sim = self.ensure_simulation()?;
        let s = sim.state();
        let rates = Outputs::rates(sim.model(), &s.x, &s.v, input, rate, s.dri, s.dri_max);
        for (o, &vr) in out.iter_mut().zip(vrs) {
            if let Some(Binding::Output(q)) = lookup(vr).map(|b| b.binding) {
                *o = rates.get(q);
            }
        }
        require_finite(out, |k| variable_name(vrs[k]))?;
        Ok(Status::Ok)
    }
}
