//! Co-Simulation's step: the input's derivative, fmi2DoStep / fmi3DoStep and the time of the
//! last step taken. Model Exchange is in `model_exchange.rs`.

use crate::limits::SEAT_ACCELERATION;
use crate::parameter::Parameter;

use super::instance::Instance;
use super::parameters;
use super::phase::{Call, Phase};
use super::variables::{Binding, Kind};
use super::{CallResult, FmiVersion, LogSink, Status};

/// How far a communication point may lie from the FMU's time: a few ulps of the time (whatever
/// the start time) plus a part in 10⁹ of the time elapsed since the start, for the rounding an
/// importer accumulates when it adds its step sizes up.
pub(super) fn time_tolerance(time: f64, elapsed: f64, h: f64) -> f64 {
    let ulp = |x: f64| {
        let x = x.abs();
        f64::from_bits(x.to_bits() + 1) - x
    };
    16.0 * ulp(time) + 1e-9 * elapsed.abs().max(h)
}

impl<S: LogSink> Instance<S> {
    pub(crate) fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        self.require_interface(false)?;
        self.require(Call::SetInputDerivatives)?;
        for (&vr, &order) in vrs.iter().zip(orders) {
            let b = self.bound(vr, &[Kind::Real])?;
            if b.binding != Binding::SeatAcceleration {
                return Err(format!("{} is not an input", b.variable.name).into());
            }
            if order != 1 {
                return Err(format!(
                    "derivative order {order} of {} is not \
                     supported (only order 1: the input is interpolated linearly)",
                    b.variable.name
                )
                .into());
            }
        }
        if let Some(&rate) = values.last() {
            // The only input: the last value given for it counts.
            if !rate.is_finite() {
                return Err(format!(
                    "the derivative of seat_acceleration must be \
                     finite, got {rate:?}"
                )
                .into());
            }
            self.input_derivative = Some(rate);
        }
        Ok(Status::Ok)
    }

    pub(crate) fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        self.require_interface(false)?;
        self.require(Call::DoStep)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(
                format!("communicationStepSize must be finite and positive, got {h:?}").into(),
            );
        }
        let (start_time, stop_time) = (self.start_time, self.stop_time);
        let (a_start, input_rate) = (self.input, self.input_derivative);
        let sim = self.simulation_mut()?;
        let elapsed = sim.time();
        let expected = start_time + elapsed;
        if !(current.is_finite()
            && (current - expected).abs() <= time_tolerance(expected, elapsed, h))
        {
            return Err(format!(
                "currentCommunicationPoint {current:?} is not the FMU's time {expected:?}"
            )
            .into());
        }
        if let Some(stop) = stop_time
            && expected + h > stop + time_tolerance(stop, elapsed + h, h)
        {
            return Err(
                format!("a step of {h:?} from {expected:?} passes stopTime {stop:?}").into(),
            );
        }
        let a_end = a_start + h * input_rate.unwrap_or(0.0);
        // An input the derivative takes past its declared range by the step's end is used, as
        // one set past it is, with a warning; a non-finite one is refused.
        if !a_end.is_finite() {
            return Err(format!(
                "seat_acceleration would reach {a_end:?} by the step's end: not finite"
            )
            .into());
        }
        let implausible = !SEAT_ACCELERATION.contains(a_end) && SEAT_ACCELERATION.contains(a_start);
        // Steps continue on the modes; a restored state brings its modal coordinates along.
        if let Err(e) = sim.advance_continuing_unbounded(h, a_start, a_end) {
            // The contact cushion switching more often in one step than it may (chattering,
            // Zeno contact) is not a failure of the instance: the step is discarded with the
            // state unchanged (the step's state is committed only on success), and the
            // importer may retry with shorter steps (FMI 2.0 section 4.2.2 and FMI 3.0 section
            // 4.2.1: fmi2Discard / fmi3Discard for a step not taken). FMI 2.0 then is in its
            // stepFailed state, from which an FMU state may be restored.
            if let Some(reason) = super::events::discarded_step(&e) {
                let function = match S::VERSION {
                    FmiVersion::Fmi2 => "fmi2DoStep",
                    FmiVersion::Fmi3 => "fmi3DoStep",
                };
                self.logger.log(
                    Status::Discard,
                    super::logger::CATEGORY_ERROR,
                    &format!("{function} discarded: {reason}"),
                );
                if S::VERSION == FmiVersion::Fmi2 {
                    self.phase = Phase::StepFailed;
                }
                return Ok(Status::Discard);
            }
            return Err(e.to_string().into());
        }
        let now = start_time + sim.time();
        self.input = a_end;
        self.last_step_input_rate = input_rate.unwrap_or(0.0);
        self.input_derivative = None;
        self.last_successful_time = now;
        self.outputs_fresh = false;
        if implausible {
            let message = Parameter::SeatAcceleration
                .check(a_end)
                .err()
                .map_or_else(String::new, |e| parameters::message(&e.into()));
            return Ok(self.input_warning(&format!("by the step's end, {message}")));
        }
        Ok(Status::Ok)
    }

    pub(crate) fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }
}
