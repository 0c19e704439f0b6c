//! Getting and setting variable values on an [`Instance`]: every value reference checked before
//! anything is written, the outputs computed once per state and input, and the output-read
//! cache of the hot path.

use crate::fracture::spinal_injury_probability;
use crate::outputs::{OUTPUT_COUNT, OutputSlots};
use crate::parameter::{Parameter, SOLVER_EXACT, SOLVER_NEWMARK, Value};

use super::instance::{Instance, require_finite, variable_name};
use super::logger::CATEGORY_WARNING;
use super::output_cache::{OUTPUT_NAMES, RealSlot, same_references};
use super::parameters;
use super::phase::{Call, Phase};
use super::variables::{Binding, Causality, Kind, Variable, lookup};
use super::{BooleanValue, CallResult, IntegerValue, LogSink, Status};

impl<S: LogSink> Instance<S> {
    /// The outputs now, with the input as currently set, computed once until the state, the
    /// input or a parameter changes.
    /// In initialization mode the parameters may still change, so the simulation is rebuilt
    /// (at rest) whenever they did; after it they are fixed and the simulation is the one run.
    pub(super) fn outputs(&mut self) -> Result<&[f64; OUTPUT_COUNT], String> {
        if !self.outputs_fresh {
            let input = self.input;
            let model_exchange = self.model_exchange();
            self.ensure_simulation()?;
            let Some((_, sim)) = &self.simulation else {
                return Err("the simulation is not set up".into());
            };
            // Evaluated in place, in the order importers read them.
            let mut outputs = OutputSlots::flat(&mut self.flat_outputs);
            // Checked once here, so a read of outputs need not check each value again.
            let finite = sim.outputs_into(input, &mut outputs);
            if model_exchange && *outputs.dri > *outputs.dri_max {
                // The committed maximum over accepted steps, and the DRI now (finite when both
                // are); the injury probability is that of the DRI_max reported.
                *outputs.dri_max = *outputs.dri;
                *outputs.dri_injury_probability = spinal_injury_probability(*outputs.dri);
            }
            if !finite {
                require_finite(&self.flat_outputs, |k| {
                    OUTPUT_NAMES.get(k).map_or("an output", |n| n.as_str())
                })?;
            }
            self.outputs_fresh = true;
        }
        Ok(&self.flat_outputs)
    }

    /// fmi2GetReal: every value reference is checked before anything is written; the outputs
    /// are computed once per state and input, and only when one is read.
    pub(crate) fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        self.require(Call::GetValues)?;
        self.require_values()?;
        // An importer reads the same outputs every step: the list it read before, known to be
        // outputs only, is a gather from the flat outputs.
        if let Some(k) = self
            .output_reads
            .iter()
            .position(|r| !vrs.is_empty() && same_references(&r.vrs, vrs))
        {
            self.outputs()?;
            let read = &self.output_reads[k];
            let n = values.len().min(read.indices.len());
            if let Some(run) = read
                .consecutive_from
                .and_then(|first| self.flat_outputs.get(first..first + n))
            {
                values[..n].copy_from_slice(run);
                return Ok(Status::Ok);
            }
            for (value, &i) in values.iter_mut().zip(&read.indices) {
                *value = self
                    .flat_outputs
                    .get(usize::from(i))
                    .copied()
                    .unwrap_or(f64::NAN);
            }
            return Ok(Status::Ok);
        }
        let (mut outputs, mut states, mut derivatives) = (false, false, false);
        let mut indicators = false;
        for &vr in vrs {
            match self.real_slots.get(vr as usize) {
                Some(RealSlot::Output(_)) => outputs = true,
                Some(RealSlot::EventIndicator(_)) => indicators = true,
                Some(RealSlot::State(_)) => states = true,
                Some(RealSlot::Derivative(_)) => derivatives = true,
                Some(RealSlot::Input | RealSlot::Parameter) => {}
                // Not a Real of the table: time (FMI 3.0), or an error that names it.
                _ => {
                    self.bound(vr, &[Kind::Real])?;
                }
            }
        }
        if outputs {
            self.outputs()?;
        }
        // The state vector and its derivatives are built only when one of them is read.
        if states {
            self.vector = self.continuous_states()?;
        }
        let derivatives = if derivatives {
            Some(self.derivatives()?)
        } else {
            None
        };
        let indicators = if indicators {
            Some(self.event_indicators()?)
        } else {
            None
        };
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = match self.real_slots.get(vr as usize) {
                Some(&RealSlot::Output(k)) => self.flat_outputs.get(k as usize).copied(),
                Some(RealSlot::Input) => Some(self.input),
                Some(&RealSlot::State(k)) => self.vector.get(k as usize).copied(),
                Some(&RealSlot::Derivative(k)) => {
                    derivatives.and_then(|d| d.get(k as usize).copied())
                }
                Some(RealSlot::Parameter) => match lookup(vr).map(|b| b.binding) {
                    Some(Binding::Parameter(p)) => self.parameters.real(p),
                    _ => None,
                },
                Some(&RealSlot::EventIndicator(k)) => {
                    indicators.and_then(|z| z.get(k as usize).copied())
                }
                // Checked above: only time remains.
                _ => Some(self.time()),
            }
            .unwrap_or(f64::NAN);
        }
        require_finite(values, |k| variable_name(vrs[k]))?;
        if outputs && !states && derivatives.is_none() && indicators.is_none() {
            self.remember_output_read(vrs);
        }
        Ok(Status::Ok)
    }

    /// Keeps `vrs` (when they are all outputs) as one of the two lists read most recently,
    /// reusing the older list's buffers, so the steady state allocates nothing.
    pub(super) fn remember_output_read(&mut self, vrs: &[u32]) {
        let all_outputs = vrs
            .iter()
            .all(|&vr| matches!(self.real_slots.get(vr as usize), Some(RealSlot::Output(_))));
        if !all_outputs {
            return;
        }
        self.output_reads.swap(0, 1);
        let read = &mut self.output_reads[0];
        read.vrs.clear();
        read.vrs.extend_from_slice(vrs);
        read.indices.clear();
        read.indices.extend(
            vrs.iter()
                .map(|&vr| match self.real_slots.get(vr as usize) {
                    Some(&RealSlot::Output(k)) => k,
                    _ => u16::MAX,
                }),
        );
        let first = read.indices.first().map_or(0, |&k| usize::from(k));
        let consecutive = read
            .indices
            .iter()
            .enumerate()
            .all(|(j, &k)| usize::from(k) == first + j);
        read.consecutive_from = consecutive.then_some(first);
    }

    pub(crate) fn get_integer<I: IntegerValue>(
        &mut self,
        vrs: &[u32],
        values: &mut [I],
        kinds: &[Kind],
    ) -> CallResult {
        self.require(Call::GetValues)?;
        self.require_values()?;
        for &vr in vrs {
            self.bound(vr, kinds)?;
        }
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = I::from_i32(match lookup(vr).map(|b| b.binding) {
                Some(Binding::Parameter(p)) => match self.parameters.get(p) {
                    Some(Value::Integer(i)) => i,
                    _ => 0,
                },
                _ => 0,
            });
        }
        Ok(Status::Ok)
    }

    pub(crate) fn get_boolean<B: BooleanValue>(
        &mut self,
        vrs: &[u32],
        values: &mut [B],
    ) -> CallResult {
        self.require(Call::GetValues)?;
        self.require_values()?;
        for &vr in vrs {
            self.bound(vr, &[Kind::Boolean])?;
        }
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = B::from_bool(match lookup(vr).map(|b| b.binding) {
                Some(Binding::Parameter(p)) => self.parameters.get(p) == Some(Value::Boolean(true)),
                _ => false,
            });
        }
        Ok(Status::Ok)
    }

    /// Checks that the variable may be set now.
    pub(super) fn settable(&self, variable: &Variable) -> Result<(), String> {
        match variable.causality {
            Causality::Input => Ok(()),
            Causality::Parameter
                if matches!(self.phase, Phase::Instantiated | Phase::InitializationMode) =>
            {
                Ok(())
            }
            Causality::Parameter => Err(format!(
                "{} is a fixed parameter and cannot be set after initialization",
                variable.name
            )),
            Causality::Output => Err(format!("{} is an output and cannot be set", variable.name)),
            _ => Err(format!(
                "{} is a calculated local variable and cannot be set (continuous \
                 states are set with fmi2SetContinuousStates)",
                variable.name
            )),
        }
    }

    /// fmi2SetReal: every value reference is checked (and the input's range) before any value
    /// is set. Setting the input keeps an input derivative set before it: FMI 2.0 makes the
    /// value and its derivatives independent data of the next step.
    ///
    /// A parameter outside its declared range is refused here, at the call that sets it, with
    /// the variable, the value and the range: min and max are the region the FMU is designed
    /// and verified for (FMI 2.0 section 2.2.7, FMI 3.0 section 2.4.7.4), the run could not
    /// be initialised with it, and fmi2Error/fmi3Error (FMI 2.0 section 2.1.3, FMI 3.0
    /// section 2.2.4) is the status of a call the FMU could not do. Refusing at the call names
    /// the cause where it happened, not at a later fmi2ExitInitializationMode or fmi2GetReal.
    ///
    /// The input is different: its range is a plausibility bound (±500 g), not a numerical
    /// limit, so a finite value past it is used and answered with a warning (fmi2Warning:
    /// "things are not quite right, but the computation can continue"); a non-finite one is
    /// refused.
    pub(crate) fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        self.require(Call::SetContinuousValues)?;
        let mut implausible = None;
        for (&vr, &x) in vrs.iter().zip(values) {
            let b = self.bound(vr, &[Kind::Real])?;
            self.settable(b.variable)?;
            match b.binding {
                Binding::SeatAcceleration if !x.is_finite() => {
                    return Err(format!("{} = {x:?} is not finite", b.variable.name).into());
                }
                Binding::SeatAcceleration => {
                    if let Err(e) = Parameter::SeatAcceleration.check(x) {
                        implausible = Some(parameters::message(&e.into()));
                    }
                }
                // The one range check, named in the interface's terms.
                Binding::Parameter(p) => {
                    if let Some(Err(e)) = p.range().map(|_| p.check(x)) {
                        return Err(parameters::message(&e.into()).into());
                    }
                }
                _ => {}
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            match lookup(vr).map(|b| b.binding) {
                Some(Binding::SeatAcceleration) => self.input = x,
                Some(Binding::Parameter(p)) => {
                    self.parameters.set(p, Value::Real(x));
                }
                _ => {}
            }
        }
        self.outputs_fresh = false;
        Ok(match implausible {
            Some(message) => self.input_warning(&message),
            None => Status::Ok,
        })
    }

    /// Logs that the input lies past its declared range and is used all the same.
    #[cold]
    pub(super) fn input_warning(&self, message: &str) -> Status {
        self.logger.log(
            Status::Warning,
            CATEGORY_WARNING,
            &format!(
                "{message}; the value is used (the range is a plausibility bound, not a \
                 numerical limit)"
            ),
        );
        Status::Warning
    }

    pub(crate) fn set_integer<I: IntegerValue>(
        &mut self,
        vrs: &[u32],
        values: &[I],
        kinds: &[Kind],
    ) -> CallResult {
        self.require(Call::SetDiscreteValues)?;
        for (&vr, &i) in vrs.iter().zip(values) {
            let b = self.bound(vr, kinds)?;
            self.settable(b.variable)?;
            match i.to_i32() {
                None => {
                    return Err(format!(
                        "{} = {} does not fit an Int32",
                        b.variable.name,
                        i.to_i64()
                    )
                    .into());
                }
                // Refused at the call, as a parameter out of its range is (see set_real).
                Some(i)
                    if b.binding == Binding::Parameter(Parameter::Solver)
                        && i != SOLVER_EXACT
                        && i != SOLVER_NEWMARK =>
                {
                    return Err(format!(
                        "{} = {i} is not an item of the enumeration Solver: 1 (exact) or 2 \
                         (newmark)",
                        b.variable.name
                    )
                    .into());
                }
                Some(_) => {}
            }
        }
        let mut status = Status::Ok;
        for (&vr, &i) in vrs.iter().zip(values) {
            if let (Some(Binding::Parameter(p)), Some(i)) =
                (lookup(vr).map(|b| b.binding), i.to_i32())
            {
                self.parameters.set(p, Value::Integer(i));
                // In Model Exchange the importer integrates the states: the solver is unused.
                if p == Parameter::Solver && i == SOLVER_NEWMARK && self.model_exchange() {
                    self.logger.log(
                        Status::Warning,
                        CATEGORY_WARNING,
                        "solver = 2 (newmark) has no effect in Model Exchange: the importer's \
                         integrator advances the continuous states",
                    );
                    status = Status::Warning;
                }
            }
        }
        self.outputs_fresh = false;
        Ok(status)
    }

    pub(crate) fn set_boolean<B: BooleanValue>(&mut self, vrs: &[u32], values: &[B]) -> CallResult {
        self.require(Call::SetDiscreteValues)?;
        for &vr in vrs {
            let b = self.bound(vr, &[Kind::Boolean])?;
            self.settable(b.variable)?;
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            if let Some(Binding::Parameter(p)) = lookup(vr).map(|b| b.binding) {
                self.parameters.set(p, Value::Boolean(v.is_true()));
            }
        }
        self.outputs_fresh = false;
        Ok(Status::Ok)
    }
}
