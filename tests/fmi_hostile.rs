//! Hostile but legal parameters, step sizes, times, continuous states, FMU states and arguments
//! (an importer's worst legal inputs), each of which must be refused cleanly, with an
//! error naming what is wrong, or complete correctly (finite values under OK) within a second;
//! a refused instance must then come back with a reset (FMI 2.0's Error state and FMI 3.0's
//! Terminated both allow it) and run correctly.
//! Every case that both FMI versions can express is written once, generic over [`Version`],
//! and run through the FMI 2.0 and the FMI 3.0 functions.
//!
//! Each case is its own test, `fmi2::<case>` or `fmi3::<case>` (`cargo test --release --test
//! fmi_hostile fmi3::step_h_nan`; `-- --list` names them), and runs in a child process (this
//! test binary again, with `SPINE_CHILD_CASE` set), so that a hang is ended (the child is killed
//! after `KILL_AFTER`), an abort is reported as a failure of its case, and the library's stderr
//! is seen (it must stay empty).

// The FMI status constants keep their C names, also in patterns.
#![allow(non_upper_case_globals)]

mod fmi_support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use libtest_mimic::{Arguments, Trial};

use fmi_support::fmi3::{Fmu3, Instantiation};
use fmi_support::*;
use spine_ejection::fmi2::interface::{GUID, STATE_COUNT, TIME};
use spine_ejection::fmi2::*;
use spine_ejection::fmi3::*;
use spine_ejection::subject::{BODY_COUNT, BODY_NAMES, DISC_COUNT, DISC_NAMES};

/// What a case must do within: 1 s in an optimized build; an unoptimized one (a plain `cargo
/// test`) runs the same code about ten times slower and is given ten times as long.
const WITHIN: Duration = Duration::from_secs(if cfg!(debug_assertions) { 10 } else { 1 });
/// When a case's child is given up on and killed.
const KILL_AFTER: Duration = Duration::from_secs(if cfg!(debug_assertions) { 40 } else { 4 });

/// Each case once for each FMI version: `name => function(arguments);`, the function generic
/// over [`Version`].
macro_rules! both_versions {
    ($($name:literal => $case:ident($($arg:expr),*);)*) => {
        vec![$(
            (concat!("FMI 2.0: ", $name), (|| $case::<Fmu>($($arg),*)) as fn() -> Verdict),
            (concat!("FMI 3.0: ", $name), || $case::<Fmu3>($($arg),*)),
        )*]
    };
}

/// The cases, by name.
fn cases() -> Vec<Case> {
    let mut cases = both_versions! {
        "step h = 10 s reaches the quasi-static state" => long_step(10.0, false);
        "step h = 1000 s" => long_step(1e3, false);
        "step h = 1000 s up to stopTime" => long_step(1e3, true);
        "step h = 1e6 s" => long_step(1e6, false);
        "step h = 1e6 s up to stopTime" => long_step(1e6, true);
        "step h = 1e17 s" => long_step(1e17, false);
        "step h = 1e17 s up to stopTime" => long_step(1e17, true);
        "newmark: step h = 1e-300" => newmark_step(1e-300, false);
        "newmark: step h = 5e-324" => newmark_step(5e-324, false);
        "newmark: step h = 1e-200" => newmark_step(1e-200, false);
        "newmark: step h = 1e300" => newmark_step(1e300, false);
        "newmark, cushion: step h = 1e-300" => newmark_step(1e-300, true);
        "newmark, cushion: step h = 5e-324" => newmark_step(5e-324, true);
        "newmark, cushion: step h = 1e-200" => newmark_step(1e-200, true);
        "newmark, cushion: step h = 1e300" => newmark_step(1e300, true);
        "cushion bottomed: step h = 1e6 s, seat falling away" =>
            bottomed_long_step(1e6, -2.0 * 9.80665);
        "step h = NaN" => bad_step(f64::NAN);
        "step h = inf" => bad_step(f64::INFINITY);
        "step h = -1e-3" => bad_step(-1e-3);
        "step h = 0" => bad_step(0.0);
        "newmark.step = 1e-300" =>
            parameter_case(&[("newmark.step", 1e-300)], Some(2), "newmark.step");
        "alpha = 1e60" => parameter_case(&[("alpha", 1e60)], None, "alpha");
        "alpha = NaN" => parameter_case(&[("alpha", f64::NAN)], None, "alpha");
        "cushion.k = 1e100" => cushion_case("cushion.k");
        "cushion.c = 1e100" => cushion_case("cushion.c");
        "contact: bottom_out and k_bottom at their minima" => contact_case(1.0e-3, 1.0e3);
        "contact: bottom_out at its minimum, k_bottom at its maximum" =>
            contact_case(1.0e-3, 1.0e9);
        "contact: bottom_out at its maximum, k_bottom at its minimum" =>
            contact_case(0.2, 1.0e3);
        "contact: bottom_out and k_bottom at their maxima" => contact_case(0.2, 1.0e9);
        "contact: k_bottom = 1e100" => contact_case(0.03, 1e100);
        "Head.m = 1e-39" => parameter_case(&[("Head.m", 1e-39)], None, "Head.m");
        "Head.m = 1e-300" => parameter_case(&[("Head.m", 1e-300)], None, "Head.m");
        "Head.m = -inf" => parameter_case(&[("Head.m", f64::NEG_INFINITY)], None, "Head.m");
        "L5_S1.k = 1e100" => parameter_case(&[("L5_S1.k", 1e100)], None, "L5_S1.k");
        "beta = 1e100" => parameter_case(&[("beta", 1e100)], None, "beta");
        "gravity = 1.79e308 (1.8e308 overflows to inf)" =>
            parameter_case(&[("gravity", 1.79e308)], None, "gravity");
        "seat_acceleration = 1e4 (past its range: warned, used)" => seat_acceleration(1e4);
        "seat_acceleration = NaN" => seat_acceleration(f64::NAN);
        "seat_acceleration = -inf" => seat_acceleration(f64::NEG_INFINITY);
        "Head_C1.k = 1e12 with Head.m = 1e-6" => stiff_head();
        "startTime 1.7e9, communication point 0.5 s off" => late_start_offset();
        "startTime 1e15, points start + k·h, time advances" => late_start(false);
        "startTime 1e15, points from the FMU's time, time advances" => late_start(true);
        "startTime NaN" => bad_experiment(f64::NAN, None, "startTime");
        "startTime inf" => bad_experiment(f64::INFINITY, None, "startTime");
        "stopTime before startTime" => bad_experiment(1.0, Some(0.5), "stopTime");
        "stopTime NaN" => bad_experiment(0.0, Some(f64::NAN), "stopTime");
        "whitespace-only instanceName" => bad_instantiation(c" \t ", Some(GUID), "instanceName");
        "another FMU's GUID / instantiationToken" => bad_instantiation(
            c"spine", Some("{00000000-0000-0000-0000-000000000000}"), "");
        "NULL GUID / instantiationToken" => bad_instantiation(c"spine", None, "");
        "unknown value reference" => unknown_value_reference();
        "unknown log category: a warning" => unknown_log_category();
        "non-UTF-8 resource location: a warning" => non_utf8_resources();
        "logger frees the instance in its error callback" => logger_frees_instance();
        "SetDebugLogging nCategories = 2^34" => huge_categories();
        "output derivatives nvr = 2^34" => huge_output_derivatives();
        "GetDirectionalDerivative nUnknown = 2^30" => huge_directional();
        "Model Exchange: time = NaN" => bad_time(f64::NAN);
        "Model Exchange: time = -inf" => bad_time(f64::NEG_INFINITY);
        "Model Exchange: a continuous state NaN" => states_case(f64::NAN, STATE_COUNT);
        "Model Exchange: continuous states 1e300" => states_case(1e300, STATE_COUNT);
        "Model Exchange: one continuous state too many" => states_case(0.0, STATE_COUNT + 1);
        "Model Exchange: body states 1e305 at CompletedIntegratorStep" => diverged_body_states();
        "Model Exchange: forward Euler at 1 ms is stopped within 5 steps" =>
            forward_euler_diverges(false);
        "Model Exchange: forward Euler at 1 ms on the cushion is stopped within 6 steps" =>
            forward_euler_diverges(true);
        "Model Exchange: forward Euler within its limit runs, airborne too" =>
            forward_euler_within_limit();
        "Model Exchange: one continuous state too few" => states_case(0.0, STATE_COUNT - 1);
        "SetFMUState(NULL)" => null_fmu_state();
        "a truncated serialized FMU state" => bad_blob(Corruption::Truncate);
        "a serialized FMU state with a flipped bit" => bad_blob(Corruption::FlipBit);
        "a serialized FMU state with a byte appended" => bad_blob(Corruption::Append);
    };
    cases.extend_from_slice(&[
        (
            "FMI 2.0: NULL allocateMemory/freeMemory",
            null_memory_functions as fn() -> Verdict,
        ),
        ("FMI 3.0: eventModeUsed = true", event_mode_used),
        (
            "FMI 3.0: nRequiredIntermediateVariables = 1",
            required_intermediate,
        ),
        (
            "FMI 3.0: fmi3InstantiateScheduledExecution",
            scheduled_execution,
        ),
        (
            "FMI 3.0: nValues other than nValueReferences",
            value_count_mismatch,
        ),
        ("FMI 3.0: nSeed other than nKnowns", seed_count_mismatch),
    ]);
    cases
}

// ------------------------------------------------------------------------------------------
// The two versions

/// The status codes both versions share (fmi2Status and fmi3Status).
const OK: u32 = fmi2OK;
const WARNING: u32 = fmi2Warning;
const ERROR: u32 = fmi2Error;
const _: () = assert!(
    fmi2OK == fmi3OK
        && fmi2Warning == fmi3Warning
        && fmi2Discard == fmi3Discard
        && fmi2Error == fmi3Error
        && fmi2Fatal == fmi3Fatal
);

/// The calls the cases make, through one FMI version's functions (a Co-Simulation instance).
trait Version: Sized {
    /// The prefix of the function names: "fmi2" or "fmi3".
    const PREFIX: &str;
    /// An instance with valid arguments.
    fn co_simulation() -> Self;
    /// An instance, or the messages logged when it is refused.
    fn instantiate(
        name: &CStr,
        guid: Option<&CStr>,
        resources: Option<&CStr>,
    ) -> Result<Self, Vec<(u32, String)>>;
    /// FMI 2.0's fmi2SetupExperiment and fmi2EnterInitializationMode; FMI 3.0's
    /// fmi3EnterInitializationMode.
    fn enter_init(&self, start: f64, stop: Option<f64>) -> u32;
    fn exit_init(&self) -> u32;
    fn reset(&self) -> u32;
    fn set_real(&self, name: &str, value: f64) -> u32;
    fn set_raw(&self, vr: u32, value: f64) -> u32;
    fn set_solver(&self, solver: i32) -> u32;
    fn set_cushion(&self, on: bool) -> u32;
    /// Sets the Boolean parameter `name`.
    fn set_flag(&self, name: &str, on: bool) -> u32;
    fn do_step(&self, t: f64, h: f64) -> u32;
    /// The values, asserting the call succeeds.
    fn get_reals(&self, vrs: &[u32]) -> Vec<f64>;
    fn last_successful_time(&self) -> f64;
    fn messages(&self) -> Vec<(u32, String)>;
    unsafe fn set_debug_logging(&self, on: bool, n: usize, categories: *const *const c_char)
    -> u32;
    unsafe fn output_derivatives(
        &self,
        vrs: *const u32,
        n: usize,
        orders: *const i32,
        values: *mut f64,
    ) -> u32;
    unsafe fn directional(
        &self,
        unknowns: *const u32,
        n: usize,
        known: &u32,
        seed: &f64,
        results: *mut f64,
    ) -> u32;
    /// An instance whose logger frees it on its first error (the logger's environment is
    /// `freeing`, which it reads the instance from).
    fn with_freeing_logger(freeing: &Freeing) -> *mut c_void;
    /// fmi2FreeInstance or fmi3FreeInstance.
    unsafe fn free(c: *mut c_void);
    /// Sets an unknown value reference on a raw instance: an error.
    unsafe fn set_unknown(c: *mut c_void) -> u32;

    /// A Model Exchange instance with valid arguments.
    fn model_exchange() -> Self;
    /// Initializes a Model Exchange instance and enters Continuous-Time Mode, asserting success.
    fn to_continuous_time_mode(&self);
    fn set_time(&self, t: f64) -> u32;
    fn set_states(&self, x: &[f64]) -> u32;
    /// The continuous states, asserting the call succeeds.
    fn states(&self) -> Vec<f64>;
    /// The derivatives, asserting the call succeeds.
    fn derivatives(&self) -> Vec<f64>;
    /// CompletedIntegratorStep; its status.
    fn completed_step(&self) -> u32;
    /// The event indicators, asserting the call succeeds.
    fn event_indicators(&self) -> Vec<f64>;
    /// Event Mode, event iteration until the regime settles, Continuous-Time Mode again,
    /// asserting success.
    fn handle_event(&self);
    /// A new FMU state, asserting success.
    fn get_state(&self) -> *mut c_void;
    fn set_state(&self, state: *mut c_void) -> u32;
    /// Its serialised form, asserting success.
    fn serialize(&self, state: *mut c_void) -> Vec<u8>;
    /// A new FMU state from `bytes`, or the status.
    fn deserialize(&self, bytes: &[u8]) -> Result<*mut c_void, u32>;

    fn get_real(&self, name: &str) -> f64 {
        self.get_reals(&[vr(name)])[0]
    }

    /// Forgets the messages so far.
    fn clear(&self);

    fn errors(&self) -> Vec<String> {
        let messages = self.messages();
        messages
            .into_iter()
            .filter(|m| m.0 == ERROR)
            .map(|m| m.1)
            .collect()
    }

    fn initialize(&self) {
        assert_eq!(self.enter_init(0.0, None), OK, "{:?}", self.errors());
        assert_eq!(self.exit_init(), OK, "{:?}", self.errors());
    }
}

impl Version for Fmu {
    const PREFIX: &str = "fmi2";
    fn co_simulation() -> Self {
        Fmu::new(false)
    }
    fn instantiate(
        name: &CStr,
        guid: Option<&CStr>,
        resources: Option<&CStr>,
    ) -> Result<Self, Vec<(u32, String)>> {
        let (fmu, recorder) =
            Fmu::try_new_raw(name, fmi2CoSimulation, guid, resources, false, |_| {});
        fmu.ok_or_else(|| {
            let messages = recorder.messages.lock().unwrap();
            messages
                .iter()
                .map(|m| (m.status, m.text.clone()))
                .collect()
        })
    }
    fn enter_init(&self, start: f64, stop: Option<f64>) -> u32 {
        match self.setup(start, stop) {
            fmi2OK => Fmu::enter_init(self),
            refused => refused,
        }
    }
    fn exit_init(&self) -> u32 {
        Fmu::exit_init(self)
    }
    fn reset(&self) -> u32 {
        Fmu::reset(self)
    }
    fn set_real(&self, name: &str, value: f64) -> u32 {
        Fmu::set_real(self, name, value)
    }
    fn set_raw(&self, vr: u32, value: f64) -> u32 {
        unsafe { fmi2SetReal(self.c, &vr, 1, &value) }
    }
    fn set_solver(&self, solver: i32) -> u32 {
        self.set_integer("solver", solver)
    }
    fn set_cushion(&self, on: bool) -> u32 {
        self.set_boolean("cushion", on)
    }
    fn set_flag(&self, name: &str, on: bool) -> u32 {
        self.set_boolean(name, on)
    }
    fn do_step(&self, t: f64, h: f64) -> u32 {
        Fmu::do_step(self, t, h)
    }
    fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        Fmu::get_reals(self, vrs)
    }
    fn last_successful_time(&self) -> f64 {
        let mut time = f64::NAN;
        let status = unsafe { fmi2GetRealStatus(self.c, fmi2LastSuccessfulTime, &mut time) };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
        time
    }
    fn messages(&self) -> Vec<(u32, String)> {
        let messages = Fmu::messages(self);
        messages.into_iter().map(|m| (m.status, m.text)).collect()
    }
    unsafe fn set_debug_logging(
        &self,
        on: bool,
        n: usize,
        categories: *const *const c_char,
    ) -> u32 {
        unsafe { fmi2SetDebugLogging(self.c, on as fmi2Boolean, n, categories) }
    }
    unsafe fn output_derivatives(
        &self,
        vrs: *const u32,
        n: usize,
        orders: *const i32,
        values: *mut f64,
    ) -> u32 {
        unsafe { fmi2GetRealOutputDerivatives(self.c, vrs, n, orders, values) }
    }
    unsafe fn directional(
        &self,
        unknowns: *const u32,
        n: usize,
        known: &u32,
        seed: &f64,
        results: *mut f64,
    ) -> u32 {
        unsafe { fmi2GetDirectionalDerivative(self.c, unknowns, n, known, 1, seed, results) }
    }
    fn with_freeing_logger(freeing: &Freeing) -> *mut c_void {
        unsafe extern "C" fn logger(
            env: fmi2ComponentEnvironment,
            _instance: fmi2String,
            status: fmi2Status,
            _category: fmi2String,
            _format: fmi2String,
            _argument: *const c_char,
        ) {
            unsafe { free_on_error(env, status) }
        }
        let recorder = Recorder::default();
        let mut callbacks = callbacks(&recorder);
        callbacks.logger = Some(fmi_support::variadic(logger));
        callbacks.componentEnvironment = freeing as *const Freeing as *mut c_void;
        let guid = CString::new(GUID).unwrap();
        unsafe {
            fmi2Instantiate(
                c"spine".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                fmi2False,
                fmi2False,
            )
        }
    }
    unsafe fn free(c: *mut c_void) {
        unsafe { fmi2FreeInstance(c) }
    }
    unsafe fn set_unknown(c: *mut c_void) -> u32 {
        let (bad, v) = (1_000_000u32, 0.0);
        unsafe { fmi2SetReal(c, &bad, 1, &v) }
    }
    fn clear(&self) {
        self.clear_messages()
    }
    fn model_exchange() -> Self {
        Fmu::try_new("spine", fmi2ModelExchange, GUID, None, false, |_| {})
            .0
            .expect("instantiation succeeds")
    }
    fn to_continuous_time_mode(&self) {
        Version::initialize(self);
        let mut info = fmi2EventInfo::default();
        assert_eq!(unsafe { fmi2NewDiscreteStates(self.c, &mut info) }, fmi2OK);
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, fmi2OK);
    }
    fn set_time(&self, t: f64) -> u32 {
        unsafe { fmi2SetTime(self.c, t) }
    }
    fn set_states(&self, x: &[f64]) -> u32 {
        unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) }
    }
    fn derivatives(&self) -> Vec<f64> {
        let mut dx = vec![f64::NAN; STATE_COUNT];
        let status = unsafe { fmi2GetDerivatives(self.c, dx.as_mut_ptr(), dx.len()) };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
        dx
    }
    fn states(&self) -> Vec<f64> {
        Fmu::states(self)
    }
    fn completed_step(&self) -> u32 {
        let (mut event, mut terminate) = (fmi2True, fmi2True);
        unsafe { fmi2CompletedIntegratorStep(self.c, fmi2True, &mut event, &mut terminate) }
    }
    fn event_indicators(&self) -> Vec<f64> {
        let mut z = vec![f64::NAN; 3];
        let status = unsafe { fmi2GetEventIndicators(self.c, z.as_mut_ptr(), z.len()) };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
        z
    }
    fn handle_event(&self) {
        assert_eq!(unsafe { fmi2EnterEventMode(self.c) }, fmi2OK);
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2True,
            ..Default::default()
        };
        while info.newDiscreteStatesNeeded == fmi2True {
            assert_eq!(unsafe { fmi2NewDiscreteStates(self.c, &mut info) }, fmi2OK);
        }
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, fmi2OK);
    }
    fn get_state(&self) -> *mut c_void {
        Fmu::get_state(self)
    }
    fn set_state(&self, state: *mut c_void) -> u32 {
        Fmu::set_state(self, state)
    }
    fn serialize(&self, state: *mut c_void) -> Vec<u8> {
        Fmu::serialize(self, state)
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<*mut c_void, u32> {
        Fmu::deserialize(self, bytes)
    }
}

impl Version for Fmu3 {
    const PREFIX: &str = "fmi3";
    fn co_simulation() -> Self {
        Fmu3::new(false)
    }
    fn instantiate(
        name: &CStr,
        guid: Option<&CStr>,
        resources: Option<&CStr>,
    ) -> Result<Self, Vec<(u32, String)>> {
        let args = Instantiation {
            name,
            token: guid,
            resources,
            ..Instantiation::default()
        };
        Fmu3::try_new(&args).map_err(|recorder| {
            let messages = recorder.messages.lock().unwrap();
            messages
                .iter()
                .map(|m| (m.status, m.text.clone()))
                .collect()
        })
    }
    fn enter_init(&self, start: f64, stop: Option<f64>) -> u32 {
        Fmu3::enter_init(self, start, stop)
    }
    fn exit_init(&self) -> u32 {
        Fmu3::exit_init(self)
    }
    fn reset(&self) -> u32 {
        unsafe { fmi3Reset(self.instance) }
    }
    fn set_real(&self, name: &str, value: f64) -> u32 {
        self.set(vr(name), value)
    }
    fn set_raw(&self, vr: u32, value: f64) -> u32 {
        self.set(vr, value)
    }
    fn set_solver(&self, solver: i32) -> u32 {
        unsafe { fmi3SetInt64(self.instance, &vr("solver"), 1, &(solver as i64), 1) }
    }
    fn set_flag(&self, name: &str, on: bool) -> u32 {
        unsafe { fmi3SetBoolean(self.instance, &vr(name), 1, &on, 1) }
    }
    fn set_cushion(&self, on: bool) -> u32 {
        unsafe { fmi3SetBoolean(self.instance, &vr("cushion"), 1, &on, 1) }
    }
    fn do_step(&self, t: f64, h: f64) -> u32 {
        self.step(t, h).0
    }
    fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        self.get(vrs)
    }
    fn last_successful_time(&self) -> f64 {
        self.get(&[TIME.value_reference])[0]
    }
    fn messages(&self) -> Vec<(u32, String)> {
        let messages = Fmu3::messages(self);
        messages.into_iter().map(|m| (m.status, m.text)).collect()
    }
    unsafe fn set_debug_logging(
        &self,
        on: bool,
        n: usize,
        categories: *const *const c_char,
    ) -> u32 {
        unsafe { fmi3SetDebugLogging(self.instance, on, n, categories) }
    }
    unsafe fn output_derivatives(
        &self,
        vrs: *const u32,
        n: usize,
        orders: *const i32,
        values: *mut f64,
    ) -> u32 {
        unsafe { fmi3GetOutputDerivatives(self.instance, vrs, n, orders, values, n) }
    }
    unsafe fn directional(
        &self,
        unknowns: *const u32,
        n: usize,
        known: &u32,
        seed: &f64,
        results: *mut f64,
    ) -> u32 {
        unsafe {
            fmi3GetDirectionalDerivative(self.instance, unknowns, n, known, 1, seed, 1, results, n)
        }
    }
    fn with_freeing_logger(freeing: &Freeing) -> *mut c_void {
        unsafe extern "C" fn logger(
            env: fmi3InstanceEnvironment,
            status: fmi3Status,
            _category: fmi3String,
            _message: fmi3String,
        ) {
            unsafe { free_on_error(env, status) }
        }
        let guid = CString::new(GUID).unwrap();
        unsafe {
            fmi3InstantiateCoSimulation(
                c"spine".as_ptr(),
                guid.as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                freeing as *const Freeing as *mut c_void,
                Some(logger),
                None,
            )
        }
    }
    unsafe fn free(c: *mut c_void) {
        unsafe { fmi3FreeInstance(c) }
    }
    unsafe fn set_unknown(c: *mut c_void) -> u32 {
        let (bad, v) = (1_000_000u32, 0.0);
        unsafe { fmi3SetFloat64(c, &bad, 1, &v, 1) }
    }
    fn clear(&self) {
        self.clear_messages()
    }
    fn model_exchange() -> Self {
        Fmu3::new(true)
    }
    fn to_continuous_time_mode(&self) {
        Version::initialize(self);
        assert_eq!(
            unsafe { fmi3EnterContinuousTimeMode(self.instance) },
            fmi3OK
        );
    }
    fn set_time(&self, t: f64) -> u32 {
        unsafe { fmi3SetTime(self.instance, t) }
    }
    fn set_states(&self, x: &[f64]) -> u32 {
        unsafe { fmi3SetContinuousStates(self.instance, x.as_ptr(), x.len()) }
    }
    fn derivatives(&self) -> Vec<f64> {
        let mut dx = vec![f64::NAN; STATE_COUNT];
        let status =
            unsafe { fmi3GetContinuousStateDerivatives(self.instance, dx.as_mut_ptr(), dx.len()) };
        assert_eq!(status, fmi3OK, "{:?}", self.errors());
        dx
    }
    fn states(&self) -> Vec<f64> {
        let mut x = vec![f64::NAN; STATE_COUNT];
        let status = unsafe { fmi3GetContinuousStates(self.instance, x.as_mut_ptr(), x.len()) };
        assert_eq!(status, fmi3OK, "{:?}", self.errors());
        x
    }
    fn completed_step(&self) -> u32 {
        let (mut event, mut terminate) = (true, true);
        unsafe { fmi3CompletedIntegratorStep(self.instance, true, &mut event, &mut terminate) }
    }
    fn event_indicators(&self) -> Vec<f64> {
        let mut z = vec![f64::NAN; 3];
        let status = unsafe { fmi3GetEventIndicators(self.instance, z.as_mut_ptr(), z.len()) };
        assert_eq!(status, fmi3OK, "{:?}", self.errors());
        z
    }
    fn handle_event(&self) {
        assert_eq!(unsafe { fmi3EnterEventMode(self.instance) }, fmi3OK);
        let mut needed = true;
        while needed {
            let (mut terminate, mut nominals, mut values, mut defined) = (true, true, true, true);
            let mut next = f64::NAN;
            let status = unsafe {
                fmi3UpdateDiscreteStates(
                    self.instance,
                    &mut needed,
                    &mut terminate,
                    &mut nominals,
                    &mut values,
                    &mut defined,
                    &mut next,
                )
            };
            assert_eq!(status, fmi3OK, "{:?}", self.errors());
        }
        assert_eq!(
            unsafe { fmi3EnterContinuousTimeMode(self.instance) },
            fmi3OK
        );
    }
    fn get_state(&self) -> *mut c_void {
        let mut state = std::ptr::null_mut();
        assert_eq!(
            unsafe { fmi3GetFMUState(self.instance, &mut state) },
            fmi3OK
        );
        state
    }
    fn set_state(&self, state: *mut c_void) -> u32 {
        unsafe { fmi3SetFMUState(self.instance, state) }
    }
    fn serialize(&self, state: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        let s = unsafe { fmi3SerializedFMUStateSize(self.instance, state, &mut size) };
        assert_eq!(s, fmi3OK);
        let mut bytes = vec![0; size];
        let s = unsafe { fmi3SerializeFMUState(self.instance, state, bytes.as_mut_ptr(), size) };
        assert_eq!(s, fmi3OK);
        bytes
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<*mut c_void, u32> {
        let mut state = std::ptr::null_mut();
        let s = unsafe {
            fmi3DeserializeFMUState(self.instance, bytes.as_ptr(), bytes.len(), &mut state)
        };
        if s == fmi3OK { Ok(state) } else { Err(s) }
    }
}

// ------------------------------------------------------------------------------------------
// Helpers

/// What a call did: went through (OK), or was refused with an error naming `name`.
enum Went {
    Through,
    Refused,
}

fn expect<V: Version>(fmu: &V, status: u32, call: &str, name: &str) -> Result<Went, String> {
    expect_then(fmu, status, call, name, recovers)
}

/// As [`expect`], with `recover` the check that a refused instance comes back.
fn expect_then<V: Version>(
    fmu: &V,
    status: u32,
    call: &str,
    name: &str,
    recover: fn(&V) -> Verdict,
) -> Result<Went, String> {
    let call = format!("{}{call}", V::PREFIX);
    match status {
        OK => Ok(Went::Through),
        ERROR => {
            let errors = fmu.errors();
            if !errors.iter().any(|e| e.contains(name)) {
                return Err(format!("{call} refused without naming {name}: {errors:?}"));
            }
            recover(fmu).map_err(|e| format!("after {call} was refused: {e}"))?;
            Ok(Went::Refused)
        }
        s => Err(format!("{call} returned status {s}: {:?}", fmu.messages())),
    }
}

/// After an error: a reset brings the instance back to its start values, and it runs.
fn recovers<V: Version>(fmu: &V) -> Verdict {
    let status = fmu.reset();
    if status != OK {
        return Err(format!("reset: status {status}: {:?}", fmu.errors()));
    }
    let ran = [
        fmu.enter_init(0.0, None),
        fmu.exit_init(),
        fmu.set_real("seat_acceleration", 50.0),
        fmu.do_step(0.0, 1e-3),
    ];
    if ran.iter().any(|&s| s != OK) {
        return Err(format!(
            "after a reset, a step at the start values: statuses {ran:?}: {:?}",
            fmu.errors()
        ));
    }
    all_finite(fmu, "after a reset and a step")
}

/// Propagates a refusal as the (passing) end of the case.
macro_rules! go {
    ($fmu:expr, $status:expr, $call:expr, $name:expr) => {
        if let Went::Refused = expect(&$fmu, $status, $call, $name)? {
            return Ok(());
        }
    };
}

fn all_finite<V: Version>(fmu: &V, when: &str) -> Verdict {
    let vrs: Vec<u32> = variables()
        .iter()
        .filter(|v| v.kind == spine_ejection::fmi2::interface::Kind::Real)
        .map(|v| v.value_reference)
        .collect();
    let values = fmu.get_reals(&vrs);
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(k) => Err(format!(
            "{when}: {} = {} under OK",
            variables()
                .iter()
                .find(|v| v.value_reference == vrs[k])
                .unwrap()
                .name,
            values[k]
        )),
    }
}

fn close(what: &str, got: f64, want: f64, rtol: f64) -> Verdict {
    if (got - want).abs() <= rtol * want.abs() {
        Ok(())
    } else {
        Err(format!(
            "{what} = {got:e}, expected {want:e} (rtol {rtol:e})"
        ))
    }
}

/// Masses above disc `j` (disc j joins body j and body j + 1, counted from the head).
fn mass_above(j: usize) -> f64 {
    (0..=j).map(|i| start_of(&mass_name(i))).sum()
}

fn mass_name(i: usize) -> String {
    format!("{}.m", spine_ejection::subject::BODY_NAMES[i])
}

fn start_of(name: &str) -> f64 {
    match variables().iter().find(|v| v.name == name).unwrap().start {
        Some(spine_ejection::fmi2::interface::Start::Real(x)) => x,
        _ => panic!("{name} has no Real start value"),
    }
}

/// A held seat acceleration and one step of `h`: refused naming the step, or the quasi-static
/// state (disc j carries the inertia of everything above it; the head moves with the seat).
fn long_step<V: Version>(h: f64, stop_time: bool) -> Verdict {
    let fmu = V::co_simulation();
    assert_eq!(fmu.enter_init(0.0, stop_time.then_some(h)), OK);
    assert_eq!(fmu.exit_init(), OK);
    let a = 50.0;
    assert_eq!(fmu.set_real("seat_acceleration", a), OK);
    go!(fmu, fmu.do_step(0.0, h), "DoStep", "communicationStepSize");
    all_finite(&fmu, "after the step")?;
    for (j, disc) in spine_ejection::subject::DISC_NAMES.iter().enumerate() {
        let k = start_of(&format!("{disc}.k"));
        close(
            &format!("{disc}.compression"),
            fmu.get_real(&format!("{disc}.compression")),
            a * mass_above(j) / k,
            1e-6,
        )?;
    }
    close(
        "head_acceleration",
        fmu.get_real("head_acceleration"),
        a,
        1e-6,
    )?;
    close("DRI", fmu.get_real("DRI"), a / 9.80665, 1e-6)
}

/// A Newmark step of a size far from any the solver can take (or takes on one step): every
/// message logged is short and shows the step in its shortest form (`1e-300`, not 300 digits).
fn newmark_step<V: Version>(h: f64, cushion: bool) -> Verdict {
    let fmu = V::co_simulation();
    assert_eq!(fmu.set_solver(2), OK);
    assert_eq!(fmu.set_cushion(cushion), OK);
    fmu.initialize();
    assert_eq!(fmu.set_real("seat_acceleration", 50.0), OK);
    let status = fmu.do_step(0.0, h);
    let messages = fmu.messages();
    let shortest = format!("{h:?}");
    if status == OK {
        return all_finite(&fmu, "after the step");
    }
    if messages.is_empty() {
        return Err(format!("status {status} without a message"));
    }
    for (_, text) in &messages {
        if text.len() >= 200 || !text.contains(&shortest) {
            return Err(format!(
                "a message of {} characters, which should be short and show h as {shortest}: \
                 {text}",
                text.len()
            ));
        }
    }
    Ok(())
}

/// A long step from a bottomed cushion (under gravity, its rest compression past a 1 mm
/// bottom_out), with the seat acceleration `a` held: finite, or discarded or refused naming
/// the regime the state was in.
fn bottomed_long_step<V: Version>(h: f64, a: f64) -> Verdict {
    let fmu = V::co_simulation();
    assert_eq!(fmu.set_cushion(true), OK);
    assert_eq!(fmu.set_flag("cushion.separation", true), OK);
    assert_eq!(fmu.set_flag("cushion.bottoming", true), OK);
    assert_eq!(fmu.set_real("cushion.bottom_out", 1e-3), OK);
    assert_eq!(fmu.set_real("gravity", 9.80665), OK);
    fmu.initialize();
    let (compression, bottom_out) = (fmu.get_real("cushion.compression"), 1e-3);
    if compression <= bottom_out {
        return Err(format!(
            "at rest the cushion is not bottomed ({compression} m)"
        ));
    }
    assert_eq!(fmu.set_real("seat_acceleration", a), OK);
    let status = fmu.do_step(0.0, h);
    if status == OK {
        return all_finite(&fmu, "after the step");
    }
    // Discarded (status 2 in both versions: the step too long to screen, the state unchanged)
    // or failed, logged with that status and naming the regime.
    let logged: Vec<String> = fmu
        .messages()
        .into_iter()
        .filter(|(s, _)| *s == status)
        .map(|(_, text)| text)
        .collect();
    if !logged.iter().any(|e| e.contains("Bottomed")) {
        return Err(format!(
            "status {status}, not naming the regime it was in: {logged:?}"
        ));
    }
    Ok(())
}

/// A step size that is no step: refused, naming it.
fn bad_step<V: Version>(h: f64) -> Verdict {
    let fmu = V::co_simulation();
    fmu.initialize();
    let status = fmu.do_step(0.0, h);
    if status != ERROR {
        return Err(format!("DoStep with h = {h}: status {status}, not refused"));
    }
    expect(&fmu, status, "DoStep", "communicationStepSize").map(|_| ())
}

/// Sets parameters (and the solver), initialises and runs the paper's pulse for 20 ms on 1 ms
/// steps: refused naming `name`, or finite and, for the exact solver, matching the core.
fn parameter_case<V: Version>(reals: &[(&str, f64)], solver: Option<i32>, name: &str) -> Verdict {
    let fmu = V::co_simulation();
    if let Some(s) = solver {
        assert_eq!(fmu.set_solver(s), OK);
    }
    for &(p, v) in reals {
        go!(fmu, fmu.set_real(p, v), "SetReal", name);
    }
    run_pulse(&fmu, name)
}

fn cushion_case<V: Version>(name: &str) -> Verdict {
    let fmu = V::co_simulation();
    assert_eq!(fmu.set_cushion(true), OK);
    go!(fmu, fmu.set_real(name, 1e100), "SetReal", name);
    run_pulse(&fmu, name)
}

/// The cushion with separation and bottoming at `bottom_out` (m) and `k_bottom` (N/m): inside
/// the ranges a run is finite, past them the value is refused with its name.
fn contact_case<V: Version>(bottom_out: f64, k_bottom: f64) -> Verdict {
    let fmu = V::co_simulation();
    assert_eq!(fmu.set_cushion(true), OK);
    assert_eq!(fmu.set_flag("cushion.separation", true), OK);
    assert_eq!(fmu.set_flag("cushion.bottoming", true), OK);
    assert_eq!(fmu.set_real("cushion.bottom_out", bottom_out), OK);
    go!(
        fmu,
        fmu.set_real("cushion.k_bottom", k_bottom),
        "SetReal",
        "cushion.k_bottom"
    );
    run_pulse(&fmu, "cushion.k_bottom")
}

fn run_pulse<V: Version>(fmu: &V, name: &str) -> Verdict {
    assert_eq!(fmu.enter_init(0.0, None), OK);
    go!(*fmu, fmu.exit_init(), "ExitInitializationMode", name);
    let pulse = paper_pulse();
    let h = 1e-3;
    for k in 0..20 {
        let t = k as f64 * h;
        go!(
            *fmu,
            fmu.set_real("seat_acceleration", pulse.right_value(t)),
            "SetReal",
            name
        );
        go!(*fmu, fmu.do_step(t, h), "DoStep", name);
        all_finite(fmu, &format!("step {k}"))?;
    }
    Ok(())
}

fn seat_acceleration<V: Version>(a: f64) -> Verdict {
    let fmu = V::co_simulation();
    fmu.initialize();
    let name = "seat_acceleration";
    let status = fmu.set_real(name, a);
    // A finite input past its range is a plausibility warning: used, not refused.
    if !(a.is_finite() && status == WARNING) {
        go!(fmu, status, "SetReal", name);
    }
    go!(fmu, fmu.do_step(0.0, 1e-3), "DoStep", name);
    all_finite(&fmu, "after the step")
}

/// A stiff, light head: the head's disc carries the head's own inertia (momentum balance of
/// the head, Head.force = Head_C1.force), whatever h, and its compression is the quasi-static
/// m·a/k once the transient of the 1 GHz mode has died out.
fn stiff_head<V: Version>() -> Verdict {
    let mut compressions = Vec::new();
    for h in [1e-3f64, 5e-4] {
        let fmu = V::co_simulation();
        let name = "Head_C1.k";
        go!(fmu, fmu.set_real("Head_C1.k", 1e12), "SetReal", name);
        go!(fmu, fmu.set_real("Head.m", 1e-6), "SetReal", "Head.m");
        assert_eq!(fmu.enter_init(0.0, None), OK);
        go!(fmu, fmu.exit_init(), "ExitInitializationMode", "Head");
        let steps = (0.1 / h).round() as usize;
        for k in 0..steps {
            assert_eq!(fmu.set_real("seat_acceleration", 100.0), OK);
            go!(fmu, fmu.do_step(k as f64 * h, h), "DoStep", "Head");
        }
        all_finite(&fmu, "at 0.1 s")?;
        let quasi_static = 1e-6 * fmu.get_real("head_acceleration") / 1e12;
        let compression = fmu.get_real("Head_C1.compression");
        close(
            &format!("Head_C1.compression (h = {h})"),
            compression,
            quasi_static,
            1e-3,
        )?;
        compressions.push(compression);
    }
    close(
        "Head_C1.compression at h = 5e-4 against h = 1e-3",
        compressions[1],
        compressions[0],
        1e-6,
    )
}

fn late_start_offset<V: Version>() -> Verdict {
    let fmu = V::co_simulation();
    let start = 1.7e9;
    assert_eq!(fmu.enter_init(start, None), OK);
    assert_eq!(fmu.exit_init(), OK);
    let status = fmu.do_step(start + 0.5, 1e-3);
    if status != ERROR {
        return Err(format!(
            "DoStep at {} while the FMU is at {start}: status {status}, not refused",
            start + 0.5
        ));
    }
    expect(&fmu, status, "DoStep", "currentCommunicationPoint").map(|_| ())
}

/// At startTime 1e15 (one ulp is 0.125 s) a 1 ms step does not change a time of 1e15 + t: the
/// FMU must keep its elapsed time apart from the start time, so that its time advances (to
/// within an ulp of start + elapsed) and the physics is that of startTime 0, whether the
/// importer computes its communication points as start + k·h (FMPy) or takes them from the
/// FMU's last successful time (FMI 3.0: its `time` variable).
fn late_start<V: Version>(from_fmu_time: bool) -> Verdict {
    const STEPS: usize = 1000;
    let h = 1e-3;
    let run = |start: f64| -> Result<Vec<Vec<f64>>, String> {
        let fmu = V::co_simulation();
        assert_eq!(fmu.enter_init(start, None), OK);
        assert_eq!(fmu.exit_init(), OK);
        let pulse = paper_pulse();
        let mut history = Vec::new();
        for k in 0..STEPS {
            let elapsed = k as f64 * h;
            assert_eq!(
                fmu.set_real("seat_acceleration", pulse.right_value(elapsed)),
                OK
            );
            let t = if from_fmu_time {
                fmu.last_successful_time()
            } else {
                start + elapsed
            };
            let status = fmu.do_step(t, h);
            if status != OK {
                return Err(format!(
                    "DoStep({t}, {h}) at step {k}: status {status}: {:?}",
                    fmu.errors()
                ));
            }
            history.push(fmu.get_reals(&output_vrs()));
        }
        let time = fmu.last_successful_time();
        let expected = start + STEPS as f64 * h;
        let ulp = f64::from_bits(expected.to_bits() + 1) - expected;
        if (time - expected).abs() > 2.0 * ulp + 1e-12 {
            return Err(format!(
                "after {STEPS} steps of {h} s from {start}: lastSuccessfulTime {time}, \
                 expected {expected}"
            ));
        }
        Ok(history)
    };
    let reference = run(0.0)?;
    let late = run(1e15)?;
    let d = relative_difference(&late, &reference);
    if d < 1e-9 {
        Ok(())
    } else {
        Err(format!(
            "at startTime 1e15 the outputs differ from startTime 0 by {d:e} (relative)"
        ))
    }
}

/// A start or stop time that is no time: refused by the call that takes it, naming it.
fn bad_experiment<V: Version>(start: f64, stop: Option<f64>, name: &str) -> Verdict {
    let fmu = V::co_simulation();
    let status = fmu.enter_init(start, stop);
    if status != ERROR {
        return Err(format!(
            "startTime {start}, stopTime {stop:?}: status {status}, not refused"
        ));
    }
    let call = if V::PREFIX == "fmi2" {
        "SetupExperiment"
    } else {
        "EnterInitializationMode"
    };
    expect(&fmu, status, call, name).map(|_| ())
}

/// Refused: a NULL instance and an error logged naming `name`.
fn bad_instantiation<V: Version>(name: &CStr, guid: Option<&str>, needle: &str) -> Verdict {
    let guid = guid.map(|g| CString::new(g).unwrap());
    match V::instantiate(name, guid.as_deref(), None) {
        Ok(_) => Err(format!("instantiated with name {name:?} and GUID {guid:?}")),
        Err(messages)
            if messages
                .iter()
                .any(|m| m.0 == ERROR && m.1.contains(needle)) =>
        {
            Ok(())
        }
        Err(messages) => Err(format!("refused without naming `{needle}`: {messages:?}")),
    }
}

/// Refused, naming the value reference; the instance then comes back with a reset.
fn unknown_value_reference<V: Version>() -> Verdict {
    let fmu = V::co_simulation();
    fmu.initialize();
    let status = fmu.set_raw(1_000_000, 1.0);
    if status != ERROR {
        return Err(format!("status {status}, not refused"));
    }
    expect(&fmu, status, "SetReal", "1000000").map(|_| ())
}

fn unknown_log_category<V: Version>() -> Verdict {
    let fmu = V::co_simulation();
    let names = [c"logNonsense".as_ptr()];
    let status = unsafe { fmu.set_debug_logging(true, 1, names.as_ptr()) };
    if status != WARNING {
        return Err(format!(
            "SetDebugLogging with an unknown category: status {status}, expected a warning: {:?}",
            fmu.messages()
        ));
    }
    if !fmu
        .messages()
        .iter()
        .any(|m| m.0 == WARNING && m.1.contains("logNonsense"))
    {
        return Err(format!(
            "no warning naming the category: {:?}",
            fmu.messages()
        ));
    }
    // Not refused: the instance goes on.
    if fmu.enter_init(0.0, None) != OK {
        return Err(format!(
            "the instance is unusable afterwards: {:?}",
            fmu.errors()
        ));
    }
    Ok(())
}

/// FMI 2.0: with canNotUseMemoryManagementFunctions = "true" the FMU uses its own memory
/// functions only, and the callbacks allocateMemory and freeMemory are ignored, so NULL ones
/// must be accepted.
fn null_memory_functions() -> Verdict {
    let (fmu, recorder) = Fmu::try_new("spine", fmi2CoSimulation, GUID, None, false, |c| {
        c.allocateMemory = None;
        c.freeMemory = None;
    });
    let Some(fmu) = fmu else {
        return Err(format!(
            "refused: {:?}",
            recorder.messages.lock().unwrap().clone()
        ));
    };
    fmu.initialize();
    let through_fmu = run_scenario(&fmu, 1e-3, 0.05, true);
    let d = relative_difference(&through_fmu, &core_scenario(1e-3, 0.05));
    if d < 1e-9 {
        Ok(())
    } else {
        Err(format!("differs from the core by {d:e}"))
    }
}

/// The FMU reads no resources: a location that is not UTF-8 is warned about, not refused.
fn non_utf8_resources<V: Version>() -> Verdict {
    let guid = CString::new(GUID).unwrap();
    let fmu = V::instantiate(
        c"spine",
        Some(&guid),
        Some(c"file:///tmp/\xff\xfe/resources"),
    )
    .map_err(|messages| format!("refused: {messages:?}"))?;
    if !fmu.messages().iter().any(|m| m.0 == WARNING) {
        return Err(format!("no warning: {:?}", fmu.messages()));
    }
    fmu.initialize();
    Ok(())
}

// --- Model Exchange and FMU states ----------------------------------------------------------

/// After an error, a Model Exchange instance: a reset brings it back, and its derivatives in
/// Continuous-Time Mode are finite.
fn recovers_in_model_exchange<V: Version>(fmu: &V) -> Verdict {
    let status = fmu.reset();
    if status != OK {
        return Err(format!("reset: status {status}: {:?}", fmu.errors()));
    }
    fmu.to_continuous_time_mode();
    if fmu.set_time(1e-3) != OK {
        return Err(format!("after a reset, SetTime: {:?}", fmu.errors()));
    }
    match fmu.derivatives().iter().position(|d| !d.is_finite()) {
        None => Ok(()),
        Some(k) => Err(format!("after a reset: derivative {k} is not finite")),
    }
}

/// A time that is no time: refused, naming it.
fn bad_time<V: Version>(t: f64) -> Verdict {
    let fmu = V::model_exchange();
    fmu.to_continuous_time_mode();
    let status = fmu.set_time(t);
    if status != ERROR {
        return Err(format!("SetTime({t}): status {status}, not refused"));
    }
    expect_then(&fmu, status, "SetTime", "time", recovers_in_model_exchange).map(|_| ())
}

/// `n` continuous states of `value` each: refused naming the states or their count, or
/// accepted with finite derivatives.
fn states_case<V: Version>(value: f64, n: usize) -> Verdict {
    let fmu = V::model_exchange();
    fmu.to_continuous_time_mode();
    let x = vec![value; n];
    let status = fmu.set_states(&x);
    let needle = if n == STATE_COUNT {
        "state"
    } else {
        "continuous states"
    };
    if let Went::Refused = expect_then(
        &fmu,
        status,
        "SetContinuousStates",
        needle,
        recovers_in_model_exchange,
    )? {
        return Ok(());
    }
    match fmu.derivatives().iter().position(|d| !d.is_finite()) {
        None => Ok(()),
        Some(k) => Err(format!("derivative {k} is not finite under OK")),
    }
}

/// The body states of a diverged integration (near 1e305, the DRI states finite): refused at
/// the accepted point, naming the body states, not the DRI's.
fn diverged_body_states<V: Version>() -> Verdict {
    let fmu = V::model_exchange();
    fmu.to_continuous_time_mode();
    let mut x = fmu.states();
    for (k, xk) in x.iter_mut().enumerate().take(2 * BODY_COUNT) {
        *xk = if k % 2 == 0 { 1e305 } else { -1e305 };
    }
    if fmu.set_states(&x) != OK {
        return Err(format!("SetContinuousStates: {:?}", fmu.messages()));
    }
    let status = fmu.completed_step();
    let messages = fmu.messages();
    if status == OK {
        return Err("a state near 1e305 m accepted under OK".into());
    }
    let blamed = messages.iter().any(|(_, text)| text.contains("DRI states"));
    let body = BODY_NAMES
        .iter()
        .any(|b| messages.iter().any(|(_, text)| text.contains(b)));
    if blamed || !body {
        return Err(format!(
            "status {status}, not naming the body states: {messages:?}"
        ));
    }
    Ok(())
}

/// The model's stiffest rate (1/s) and forward Euler's longest stable step (s), from its
/// Rayleigh modes: the undamped ω² are the eigenvalues of M^-1/2 K M^-1/2 (start values, rigid
/// seat), each mode's ζ = α/(2ω) + βω/2, and its eigenvalues λ = −ζω ± ω√(ζ² − 1).
fn rayleigh_limits() -> (f64, f64) {
    use nalgebra::{DMatrix, SymmetricEigen};
    let n = DISC_COUNT;
    let m: Vec<f64> = (0..n).map(|i| start_of(&mass_name(i))).collect();
    let k: Vec<f64> = DISC_NAMES
        .iter()
        .map(|d| start_of(&format!("{d}.k")))
        .collect();
    // Disc j joins body j and the one below (the seat for the last).
    let mut stiffness = DMatrix::<f64>::zeros(n, n);
    for j in 0..n {
        stiffness[(j, j)] += k[j];
        if j + 1 < n {
            stiffness[(j + 1, j + 1)] += k[j];
            stiffness[(j, j + 1)] -= k[j];
            stiffness[(j + 1, j)] -= k[j];
        }
    }
    let scaled: DMatrix<f64> =
        DMatrix::from_fn(n, n, |r, c| stiffness[(r, c)] / (m[r] * m[c]).sqrt());
    let (alpha, beta) = (start_of("alpha"), start_of("beta"));
    let (mut rate, mut euler) = (0.0f64, f64::INFINITY);
    for w2 in SymmetricEigen::new(scaled).eigenvalues.iter() {
        let w = w2.sqrt();
        let zeta = alpha / (2.0 * w) + beta * w / 2.0;
        if zeta >= 1.0 {
            let fastest = w * (zeta + (zeta * zeta - 1.0).sqrt());
            let slowest = w * (zeta - (zeta * zeta - 1.0).sqrt());
            rate = rate.max(fastest);
            euler = euler.min(2.0 / fastest).min(2.0 / slowest);
        } else {
            rate = rate.max(w);
            euler = euler.min(2.0 * zeta / w);
        }
    }
    (rate, euler)
}

/// An importer's forward Euler at 1 ms (FMPy's default) under a held 10 g: the model's stiff
/// modes make it diverge, and the FMU refuses an accepted point within 5 steps (6 on the
/// cushion), naming the
/// model's stiffest rate and the step an explicit method needs.
fn forward_euler_diverges<V: Version>(cushion: bool) -> Verdict {
    let fmu = V::model_exchange();
    assert_eq!(fmu.set_cushion(cushion), OK);
    fmu.to_continuous_time_mode();
    assert_eq!(fmu.set_real("seat_acceleration", 98.0665), OK);
    let h = 1e-3;
    let refused = (1..=200).find_map(|step| {
        let (x, d) = (fmu.states(), fmu.derivatives());
        assert_eq!(fmu.set_time(step as f64 * h), OK);
        let next: Vec<f64> = x.iter().zip(&d).map(|(x, d)| x + h * d).collect();
        assert_eq!(fmu.set_states(&next), OK, "{:?}", fmu.messages());
        let status = fmu.completed_step();
        (status != OK).then_some((step, status))
    });
    let Some((step, status)) = refused else {
        return Err("200 diverging forward Euler steps of 1 ms accepted under OK".into());
    };
    let messages = fmu.messages();
    // On the cushion the pelvis moves too, and the first disc's kick is smaller.
    let within = if cushion { 6 } else { 5 };
    if step > within {
        return Err(format!("refused only at step {step}: {messages:?}"));
    }
    if status != fmi2Discard {
        return Err(format!("status {status}, not Discard: {messages:?}"));
    }
    let text = &messages.last().expect("a message").1;
    let mut wanted = vec![
        format!("{}CompletedIntegratorStep", V::PREFIX),
        "diverged".into(),
        "stiffest rate".into(),
        "2/rate".into(),
    ];
    // The rigid seat's rate from its modes (the cushion's pelvis adds a mode of its own).
    if !cushion {
        let (rate, _) = rayleigh_limits();
        wanted.extend([format!("{rate:.1e} 1/s"), format!("{:.1e} s", 2.0 / rate)]);
    }
    match wanted.iter().find(|w| !text.contains(w.as_str())) {
        Some(w) => Err(format!("{w:?} not in {text}")),
        None => Ok(()),
    }
}

/// Forward Euler at a step inside its stability limit, through a 10 g push and then the seat
/// falling away at 1.5 g on the cushion with separation (the occupant airborne, events handled
/// at each indicator's sign change): no accepted point is refused.
fn forward_euler_within_limit<V: Version>() -> Verdict {
    let (_, euler) = rayleigh_limits();
    let fmu = V::model_exchange();
    assert_eq!(fmu.set_cushion(true), OK);
    assert_eq!(fmu.set_flag("cushion.separation", true), OK);
    assert_eq!(fmu.set_real("gravity", 9.80665), OK);
    fmu.to_continuous_time_mode();
    let h = 0.5 * euler;
    let steps = (0.2 / h).ceil() as usize;
    let mut z = fmu.event_indicators();
    let mut airborne = false;
    for step in 1..=steps {
        let t = step as f64 * h;
        let a = if t < 0.05 { 98.0665 } else { -1.5 * 9.80665 };
        assert_eq!(fmu.set_real("seat_acceleration", a), OK);
        let (x, d) = (fmu.states(), fmu.derivatives());
        assert_eq!(fmu.set_time(t), OK);
        let next: Vec<f64> = x.iter().zip(&d).map(|(x, d)| x + h * d).collect();
        assert_eq!(fmu.set_states(&next), OK);
        if fmu.completed_step() != OK {
            return Err(format!(
                "step {step} at {t} s refused: {:?}",
                fmu.messages()
            ));
        }
        let now = fmu.event_indicators();
        if now.iter().zip(&z).any(|(a, b)| (*a > 0.0) != (*b > 0.0)) {
            fmu.handle_event();
        }
        z = fmu.event_indicators();
        airborne |= z[0] < 0.0;
    }
    if !airborne {
        return Err("the occupant never left the cushion".into());
    }
    all_finite(&fmu, "at the end")
}

fn null_fmu_state<V: Version>() -> Verdict {
    let fmu = V::co_simulation();
    fmu.initialize();
    let status = fmu.set_state(std::ptr::null_mut());
    if status != ERROR {
        return Err(format!("status {status}, not refused"));
    }
    expect(&fmu, status, "SetFMUstate", "NULL").map(|_| ())
}

/// How a serialised state is spoilt.
#[derive(Clone, Copy)]
enum Corruption {
    Truncate,
    FlipBit,
    Append,
}

/// A serialised state after a few steps, spoilt: refused with a message, no FMU state made;
/// the instance comes back with a reset.
fn bad_blob<V: Version>(corruption: Corruption) -> Verdict {
    let fmu = V::co_simulation();
    fmu.initialize();
    for k in 0..10 {
        assert_eq!(fmu.set_real("seat_acceleration", 100.0), OK);
        assert_eq!(fmu.do_step(k as f64 * 1e-3, 1e-3), OK);
    }
    let state = fmu.get_state();
    let mut bytes = fmu.serialize(state);
    match corruption {
        Corruption::Truncate => bytes.truncate(bytes.len() / 2),
        Corruption::FlipBit => {
            let middle = bytes.len() / 2;
            bytes[middle] ^= 0x10;
        }
        Corruption::Append => bytes.push(0),
    }
    fmu.clear();
    match fmu.deserialize(&bytes) {
        Ok(_) => Err("accepted".into()),
        Err(status) => expect(&fmu, status, "DeSerializeFMUstate", "serialized state").map(|_| ()),
    }
}

// --- FMI 3.0's own instantiation arguments --------------------------------------------------

/// Refused: a NULL instance and an error logged naming `needle`.
fn refused_instantiation(args: &Instantiation, needle: &str) -> Verdict {
    match Fmu3::try_new(args) {
        Ok(_) => Err("instantiated".into()),
        Err(recorder) if recorder.errors().iter().any(|e| e.contains(needle)) => Ok(()),
        Err(recorder) => Err(format!(
            "refused without naming `{needle}`: {:?}",
            recorder.messages.lock().unwrap()
        )),
    }
}

/// The FMU declares hasEventMode="false".
fn event_mode_used() -> Verdict {
    let args = Instantiation {
        event_mode_used: true,
        ..Instantiation::default()
    };
    refused_instantiation(&args, "eventModeUsed")
}

/// The FMU declares providesIntermediateUpdate="false".
fn required_intermediate() -> Verdict {
    let args = Instantiation {
        required_intermediate: &[vr("L5_S1.force")],
        ..Instantiation::default()
    };
    refused_instantiation(&args, "intermediate")
}

fn scheduled_execution() -> Verdict {
    let recorder = Box::<fmi_support::fmi3::Recorder>::default();
    let guid = CString::new(GUID).unwrap();
    let instance = unsafe {
        fmi3InstantiateScheduledExecution(
            c"spine".as_ptr(),
            guid.as_ptr(),
            std::ptr::null(),
            false,
            false,
            recorder.environment(),
            Some(fmi_support::fmi3::record),
            None,
            None,
            None,
        )
    };
    if !instance.is_null() {
        unsafe { fmi3FreeInstance(instance) };
        return Err("instantiated".into());
    }
    if recorder
        .errors()
        .iter()
        .any(|e| e.contains("Scheduled Execution"))
    {
        Ok(())
    } else {
        Err(format!(
            "refused without a reason: {:?}",
            recorder.messages.lock().unwrap()
        ))
    }
}

/// Every variable is a scalar: a value count other than the reference count is refused by the
/// getter and the setter, and writes nothing.
fn value_count_mismatch() -> Verdict {
    let fmu = Fmu3::new(false);
    fmu.initialize();
    let input = vr("seat_acceleration");
    let values = [1.0, 2.0];
    let status = unsafe { fmi3SetFloat64(fmu.instance, &input, 1, values.as_ptr(), 2) };
    if status != ERROR {
        return Err(format!("fmi3SetFloat64 with nValues 2: status {status}"));
    }
    expect(&fmu, status, "SetFloat64", "nValues")?;
    let fmu = Fmu3::new(false);
    fmu.initialize();
    let mut read = [f64::NAN; 2];
    let status = unsafe { fmi3GetFloat64(fmu.instance, &input, 1, read.as_mut_ptr(), 2) };
    if status != ERROR {
        return Err(format!("fmi3GetFloat64 with nValues 2: status {status}"));
    }
    if read.iter().any(|v| !v.is_nan()) {
        return Err(format!("a refused fmi3GetFloat64 wrote {read:?}"));
    }
    expect(&fmu, status, "GetFloat64", "nValues").map(|_| ())
}

fn seed_count_mismatch() -> Verdict {
    let fmu = Fmu3::new(false);
    fmu.initialize();
    let (unknown, known) = (vr("L5_S1.force"), vr("seat_acceleration"));
    let seeds = [1.0, 1.0];
    let mut sensitivity = [f64::NAN; 1];
    let status = unsafe {
        fmi3GetDirectionalDerivative(
            fmu.instance,
            &unknown,
            1,
            &known,
            1,
            seeds.as_ptr(),
            2,
            sensitivity.as_mut_ptr(),
            1,
        )
    };
    if status != ERROR {
        return Err(format!("nSeed 2 for one known: status {status}"));
    }
    expect(&fmu, status, "GetDirectionalDerivative", "nValues").map(|_| ())
}

// --- a logger that frees the instance ------------------------------------------------------

/// The environment of a freeing logger: the instance to free on the first error, and how.
struct Freeing {
    instance: Mutex<*mut c_void>,
    free: unsafe fn(*mut c_void),
}

/// The body of both versions' freeing loggers.
///
/// # Safety
/// `env` is a [`Freeing`].
unsafe fn free_on_error(env: *mut c_void, status: u32) {
    let freeing = unsafe { &*(env as *const Freeing) };
    if status == ERROR {
        let c = std::mem::replace(&mut *freeing.instance.lock().unwrap(), std::ptr::null_mut());
        if !c.is_null() {
            unsafe { (freeing.free)(c) };
        }
    }
}

/// The allocator of this test binary (and so of the library linked into it): in quarantine,
/// freed blocks are filled with a pattern and kept, so a write after free shows as a changed
/// byte.
struct Quarantine;

static QUARANTINE_ON: AtomicBool = AtomicBool::new(false);
static QUARANTINED: Mutex<Vec<(usize, usize)>> = Mutex::new(Vec::new());
const POISON: u8 = 0xA5;

unsafe impl GlobalAlloc for Quarantine {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if QUARANTINE_ON.load(Ordering::SeqCst) {
            unsafe { std::ptr::write_bytes(ptr, POISON, layout.size()) };
            // The lock allocates nothing (the vector has its capacity reserved).
            if let Ok(mut q) = QUARANTINED.try_lock()
                && q.len() < q.capacity()
            {
                q.push((ptr as usize, layout.size()));
                return;
            }
        }
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Quarantine = Quarantine;

fn logger_frees_instance<V: Version>() -> Verdict {
    let freeing = Box::new(Freeing {
        instance: Mutex::new(std::ptr::null_mut()),
        free: |c| unsafe { V::free(c) },
    });
    let c = V::with_freeing_logger(&freeing);
    assert!(!c.is_null());
    *freeing.instance.lock().unwrap() = c;
    QUARANTINED.lock().unwrap().reserve(4096);
    QUARANTINE_ON.store(true, Ordering::SeqCst);
    // An unknown value reference: an error, logged, and the logger frees the instance.
    let status = unsafe { V::set_unknown(c) };
    QUARANTINE_ON.store(false, Ordering::SeqCst);
    let quarantined = std::mem::take(&mut *QUARANTINED.lock().unwrap());
    let mut written = Vec::new();
    for &(p, size) in &quarantined {
        let bytes = unsafe { std::slice::from_raw_parts(p as *const u8, size) };
        if let Some(k) = bytes.iter().position(|&b| b != POISON) {
            written.push(format!("byte {k} of a freed block of {size}"));
        }
    }
    if !freeing.instance.lock().unwrap().is_null() {
        return Err(format!("no error was logged (status {status})"));
    }
    if quarantined.is_empty() {
        return Err("the instance was not freed by the logger".into());
    }
    if written.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "written after FreeInstance (use after free): {}",
            written.join(", ")
        ))
    }
}

// --- counts no caller can back with ordinary memory ------------------------------------------

unsafe extern "C" {
    fn mmap(addr: *mut c_void, len: usize, prot: i32, flags: i32, fd: i32, off: i64)
    -> *mut c_void;
    fn munmap(addr: *mut c_void, len: usize) -> i32;
}

/// `n` zeroed elements of T in a lazily committed private mapping: a real buffer of that many
/// elements (so passing the count with it is sound), which costs memory only where touched.
struct Reserved<T> {
    p: *mut T,
    bytes: usize,
}

impl<T> Reserved<T> {
    fn new(n: usize) -> Reserved<T> {
        const PROT_READ_WRITE: i32 = 0x1 | 0x2;
        const MAP_PRIVATE_ANONYMOUS_NORESERVE: i32 = 0x02 | 0x20 | 0x4000;
        let bytes = n * std::mem::size_of::<T>();
        let p = unsafe {
            mmap(
                std::ptr::null_mut(),
                bytes,
                PROT_READ_WRITE,
                MAP_PRIVATE_ANONYMOUS_NORESERVE,
                -1,
                0,
            )
        };
        assert!(
            p as isize != -1,
            "cannot reserve {bytes} bytes of address space (vm.overcommit_memory = 2?)"
        );
        Reserved {
            p: p as *mut T,
            bytes,
        }
    }
}

impl<T> Drop for Reserved<T> {
    fn drop(&mut self) {
        unsafe { munmap(self.p as *mut c_void, self.bytes) };
    }
}

fn resident_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap()
}

/// The call must be refused with a logged error, and use no memory of the order of the count.
fn refused_flat<V: Version>(fmu: &V, call: &str, f: impl FnOnce() -> u32) -> Verdict {
    let before = resident_kib();
    let status = f();
    let grown = resident_kib().saturating_sub(before);
    let call = format!("{}{call}", V::PREFIX);
    if status != ERROR {
        return Err(format!("{call}: status {status}, not refused"));
    }
    if fmu.errors().is_empty() {
        return Err(format!("{call}: refused without an error message"));
    }
    if grown > 64 * 1024 {
        return Err(format!("{call}: resident memory grew by {grown} KiB"));
    }
    Ok(())
}

fn huge_categories<V: Version>() -> Verdict {
    let fmu = V::co_simulation();
    let n = 1usize << 34;
    // 2^34 category pointers, all NULL.
    let categories = Reserved::<*const c_char>::new(n);
    refused_flat(&fmu, "SetDebugLogging", || unsafe {
        fmu.set_debug_logging(true, n, categories.p)
    })
}

fn huge_output_derivatives<V: Version>() -> Verdict {
    let fmu = V::co_simulation();
    fmu.initialize();
    assert_eq!(fmu.do_step(0.0, 1e-3), OK);
    let n = 1usize << 34;
    // Value reference 0 (the input, not an output) and order 0 throughout.
    let vrs = Reserved::<u32>::new(n);
    let orders = Reserved::<i32>::new(n);
    let values = Reserved::<f64>::new(n);
    refused_flat(&fmu, "output derivatives", || unsafe {
        fmu.output_derivatives(vrs.p, n, orders.p, values.p)
    })
}

fn huge_directional<V: Version>() -> Verdict {
    let fmu = V::co_simulation();
    fmu.initialize();
    let n = 1usize << 30;
    // Unknown value reference 0 (the input, which is no unknown) throughout.
    let unknowns = Reserved::<u32>::new(n);
    let results = Reserved::<f64>::new(n);
    let known = vr("seat_acceleration");
    refused_flat(&fmu, "GetDirectionalDerivative", || unsafe {
        fmu.directional(unknowns.p, n, &known, &1.0, results.p)
    })
}

// ------------------------------------------------------------------------------------------
// Running the cases

/// A case's test name: `fmi2::` or `fmi3::` and its words in snake case.
fn test_name(case: &str) -> String {
    let (prefix, rest) = match case.split_once(": ") {
        Some(("FMI 2.0", rest)) => ("fmi2", rest),
        Some(("FMI 3.0", rest)) => ("fmi3", rest),
        _ => panic!("{case}: no FMI version"),
    };
    let words: Vec<String> = rest
        .split(|c: char| !c.is_ascii_alphanumeric() && c != '.' && c != '-')
        .filter(|w| !w.is_empty())
        .map(|w| w.replace(['.', '-'], "_").to_lowercase())
        .collect();
    format!("{prefix}::{}", words.join("_"))
}

/// Each case is its own test (`cargo test --test fmi_hostile <name>`; `-- --list` names them),
/// run in a child process of this binary, which is killed if it hangs.
fn main() {
    let cases = cases();
    if let Some(name) = child_case() {
        run_named_case(&cases, &name);
        return;
    }
    let mut names = std::collections::BTreeSet::new();
    let trials = cases
        .iter()
        .map(|&(case, _)| {
            let name = test_name(case);
            assert!(names.insert(name.clone()), "two cases are named {name}");
            Trial::test(name, move || {
                run_case_in_child(case, WITHIN, KILL_AFTER)
                    .map_err(|e| format!("{case}: {e}").into())
            })
        })
        .collect();
    libtest_mimic::run(&Arguments::from_args(), trials).exit();
}
