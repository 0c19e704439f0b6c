//! Shared by the tests/fmi_*.rs tests: an FMU instance driven through the raw C ABI (the
//! functions the rlib exports), with a logger that records every message; the FMI 2.0 side
//! here, the FMI 3.0 side in [`fmi3`].

#![allow(dead_code)]

pub mod fmi3;

use std::ffi::{CStr, CString, c_char, c_void};
use std::process::{Child, Command, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use spine_ejection::fmi2::interface::{GUID, STATE_VECTOR, VARIABLES, by_name};
use spine_ejection::fmi2::*;
use spine_ejection::interface::description::LOG_CATEGORIES;
use spine_ejection::{Pulse, Quantity, Solver, SpineModel, simulate};

/// One message received by the logger.
#[derive(Debug, Clone)]
pub struct Message {
    pub instance: String,
    pub status: fmi2Status,
    pub category: String,
    pub format: String,
    pub text: String,
}

/// What the logger records; its address is the componentEnvironment.
#[derive(Default)]
pub struct Recorder {
    pub messages: Mutex<Vec<Message>>,
    /// Set when a call arrived with another componentEnvironment or a NULL pointer.
    pub violations: Mutex<Vec<String>>,
}

unsafe extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn release(p: *mut c_void) {
    unsafe { free(p) }
}

/// The logger, defined with the one argument the FMU passes after the format ("%s", message).
/// Stable Rust cannot define a C-variadic function; on the x86-64 and AArch64 Linux ABIs a
/// variadic call with pointer arguments reaches such a function with the same registers.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    argument: *const c_char,
) {
    let recorder = unsafe { &*(env as *const Recorder) };
    let text = |p: *const c_char, what: &str| {
        if p.is_null() {
            recorder
                .violations
                .lock()
                .unwrap()
                .push(format!("{what} is NULL"));
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let message = Message {
        instance: text(instance, "instanceName"),
        status,
        category: text(category, "category"),
        format: text(format, "message"),
        text: text(argument, "the %s argument"),
    };
    recorder.messages.lock().unwrap().push(message);
}

/// A logger that reads one pointer argument after the format, as FMI 2.0's variadic logger
/// type (the FMU passes exactly one, a `%s` string).
pub type FixedLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

/// `logger` as the variadic callback type the FMU is given.
pub fn variadic(
    logger: FixedLogger,
) -> unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
) {
    // SAFETY: see `record`: the FMU calls its logger with exactly one pointer argument after
    // the format, which a fixed signature with that argument reads correctly on this ABI.
    unsafe { std::mem::transmute(logger) }
}

pub fn callbacks(recorder: &Recorder) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(variadic(record)),
        allocateMemory: Some(allocate),
        freeMemory: Some(release),
        stepFinished: None,
        componentEnvironment: recorder as *const Recorder as *mut c_void,
    }
}

/// An FMU instance through the C ABI; freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub recorder: Box<Recorder>,
    /// Kept alive for the instance (FMI does not require it, but it costs nothing).
    callbacks: Box<fmi2CallbackFunctions>,
    name: CString,
}

// The instance is used from one thread at a time, which is what FMI allows.
unsafe impl Send for Fmu {}

pub fn vr(name: &str) -> fmi2ValueReference {
    by_name(name)
        .unwrap_or_else(|| panic!("{name} is not in modelDescription.xml"))
        .value_reference
}

impl Fmu {
    pub fn try_new(
        name: &str,
        fmu_type: fmi2Type,
        guid: &str,
        resources: Option<&str>,
        logging_on: bool,
        edit: impl FnOnce(&mut fmi2CallbackFunctions),
    ) -> (Option<Fmu>, Box<Recorder>) {
        let resources = resources.map(|r| CString::new(r).unwrap());
        Self::try_new_raw(
            &CString::new(name).unwrap(),
            fmu_type,
            Some(&CString::new(guid).unwrap()),
            resources.as_deref(),
            logging_on,
            edit,
        )
    }

    /// As [`Fmu::try_new`], with the strings as raw C strings (not necessarily UTF-8) and the
    /// GUID possibly NULL.
    pub fn try_new_raw(
        name: &CStr,
        fmu_type: fmi2Type,
        guid: Option<&CStr>,
        resources: Option<&CStr>,
        logging_on: bool,
        edit: impl FnOnce(&mut fmi2CallbackFunctions),
    ) -> (Option<Fmu>, Box<Recorder>) {
        let recorder = Box::<Recorder>::default();
        let mut callbacks = Box::new(callbacks(&recorder));
        edit(&mut callbacks);
        let name_c = name.to_owned();
        let c = unsafe {
            fmi2Instantiate(
                name_c.as_ptr(),
                fmu_type,
                guid.map_or(std::ptr::null(), |g| g.as_ptr()),
                resources.map_or(std::ptr::null(), |r| r.as_ptr()),
                &*callbacks,
                fmi2False,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            return (None, recorder);
        }
        let fmu = Fmu {
            c,
            recorder,
            callbacks,
            name: name_c,
        };
        let placeholder = Box::<Recorder>::default();
        (Some(fmu), placeholder)
    }

    /// fmi2FreeInstance now (instead of on drop).
    pub fn free(mut self) {
        unsafe { fmi2FreeInstance(self.c) };
        // fmi2FreeInstance(NULL) on drop is a no-op.
        self.c = std::ptr::null_mut();
    }

    pub fn new(logging_on: bool) -> Fmu {
        Self::try_new(
            "spine",
            fmi2CoSimulation,
            GUID,
            Some("file:///tmp/resources"),
            logging_on,
            |_| {},
        )
        .0
        .expect("instantiation succeeds")
    }

    pub fn messages(&self) -> Vec<Message> {
        self.recorder.messages.lock().unwrap().clone()
    }

    pub fn clear_messages(&self) {
        self.recorder.messages.lock().unwrap().clear();
    }

    /// The text of the error messages since the last clear.
    pub fn errors(&self) -> Vec<String> {
        self.messages()
            .into_iter()
            .filter(|m| m.status == fmi2Error)
            .map(|m| m.text)
            .collect()
    }

    /// Asserts the call failed with fmi2Error and an error message containing `needle`.
    pub fn assert_error(&self, status: fmi2Status, needle: &str) {
        assert_eq!(status, fmi2Error, "expected fmi2Error for `{needle}`");
        let errors = self.errors();
        assert!(
            errors.iter().any(|e| e.contains(needle)),
            "no error message containing `{needle}` in {errors:?}"
        );
        self.clear_messages();
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter_init(&self) -> fmi2Status {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit_init(&self) -> fmi2Status {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// Setup at t = 0, enter and exit initialization mode, asserting success.
    pub fn initialize(&self) {
        assert_eq!(self.setup(0.0, None), fmi2OK);
        assert_eq!(self.enter_init(), fmi2OK);
        assert_eq!(self.exit_init(), fmi2OK, "{:?}", self.errors());
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        let vr = vr(name);
        unsafe { fmi2SetReal(self.c, &vr, 1, &value) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        let vr = vr(name);
        unsafe { fmi2SetInteger(self.c, &vr, 1, &value) }
    }

    pub fn set_boolean(&self, name: &str, value: bool) -> fmi2Status {
        let vr = vr(name);
        let v = value as fmi2Boolean;
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &v) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        let vr = vr(name);
        let mut v = f64::NAN;
        let status = unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) };
        assert_eq!(status, fmi2OK, "get {name}: {:?}", self.errors());
        v
    }

    pub fn get_reals(&self, vrs: &[fmi2ValueReference]) -> Vec<f64> {
        let mut values = vec![f64::NAN; vrs.len()];
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
        values
    }

    /// Model Exchange: the continuous states.
    pub fn states(&self) -> Vec<f64> {
        let n = STATE_VECTOR.len();
        let mut x = vec![f64::NAN; n];
        let status = unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), n) };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
        x
    }

    /// Model Exchange: sets the continuous states.
    pub fn set_states(&self, x: &[f64]) {
        let status = unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
    }

    /// Model Exchange: the states' derivatives.
    pub fn derivatives(&self) -> Vec<f64> {
        let n = STATE_VECTOR.len();
        let mut d = vec![f64::NAN; n];
        let status = unsafe { fmi2GetDerivatives(self.c, d.as_mut_ptr(), n) };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
        d
    }

    /// fmi2GetDirectionalDerivative of `unknowns` along `seed` over `knowns`.
    pub fn directional(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Vec<f64> {
        let mut out = vec![f64::NAN; unknowns.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        assert_eq!(status, fmi2OK, "{:?}", self.errors());
        out
    }

    pub fn set_input_derivative(&self, derivative: f64) -> fmi2Status {
        let vr = vr("seat_acceleration");
        let order = 1;
        unsafe { fmi2SetRealInputDerivatives(self.c, &vr, 1, &order, &derivative) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    pub fn reset(&self) -> fmi2Status {
        unsafe { fmi2Reset(self.c) }
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut state) }, fmi2OK);
        assert!(!state.is_null());
        state
    }

    pub fn set_state(&self, state: fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2SetFMUstate(self.c, state) }
    }

    pub fn free_state(&self, mut state: fmi2FMUstate) {
        assert_eq!(unsafe { fmi2FreeFMUstate(self.c, &mut state) }, fmi2OK);
        assert!(state.is_null());
    }

    pub fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) },
            fmi2OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe {
                fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size)
            },
            fmi2OK
        );
        bytes
    }

    /// Deserialises into a new FMU state, or returns the status.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let status = unsafe {
            fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut state,
            )
        };
        if status == fmi2OK {
            Ok(state)
        } else {
            assert!(state.is_null());
            Err(status)
        }
    }

    /// Asserts every message so far came with our componentEnvironment, the instance name, a
    /// declared category and the "%s" format.
    pub fn assert_messages_well_formed(&self) {
        assert!(
            self.recorder.violations.lock().unwrap().is_empty(),
            "{:?}",
            self.recorder.violations.lock().unwrap()
        );
        let name = self.name.to_string_lossy();
        for m in self.messages() {
            assert_eq!(m.format, "%s", "{m:?}");
            assert_eq!(m.instance, name, "{m:?}");
            assert!(
                LOG_CATEGORIES.iter().any(|(c, _)| *c == m.category),
                "{m:?}"
            );
        }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Value references of every output, in canonical core order.
pub fn output_vrs() -> Vec<fmi2ValueReference> {
    Quantity::base(true).iter().map(|q| vr(&q.name())).collect()
}

/// The paper's default scenario: ramp lifting the seat 2 m in t_c = 0.25 s.
pub fn paper_pulse() -> Pulse {
    Pulse::ramp(2.0, 0.25).unwrap()
}

/// Runs the paper's scenario through an initialized instance on steps of `h` to `stop`,
/// supplying the input's derivative when `derivatives`; returns the outputs after each step.
pub fn run_scenario(fmu: &Fmu, h: f64, stop: f64, derivatives: bool) -> Vec<Vec<f64>> {
    run_from(fmu, 0, h, stop, derivatives)
}

/// As [`run_scenario`], from step `first` (the instance being at t = first·h).
pub fn run_from(fmu: &Fmu, first: usize, h: f64, stop: f64, derivatives: bool) -> Vec<Vec<f64>> {
    let pulse = paper_pulse();
    let steps = (stop / h).round() as usize;
    let outputs = output_vrs();
    let mut history = Vec::new();
    for k in first..steps {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let a0 = pulse.right_value(t0);
        assert_eq!(fmu.set_real("seat_acceleration", a0), fmi2OK);
        if derivatives {
            let slope = (pulse.left_value(t1) - a0) / h;
            assert_eq!(fmu.set_input_derivative(slope), fmi2OK);
        }
        assert_eq!(fmu.do_step(t0, h), fmi2OK, "step {k}: {:?}", fmu.errors());
        history.push(fmu.get_reals(&outputs));
    }
    history
}

/// The core's result for the same scenario, in the same layout.
pub fn core_scenario(h: f64, stop: f64) -> Vec<Vec<f64>> {
    let history = simulate(SpineModel::paper(), Solver::Exact, &paper_pulse(), stop, h).unwrap();
    let all = Quantity::base(true);
    history.outputs[1..]
        .iter()
        .map(|o| all.iter().map(|q| o.get(*q)).collect())
        .collect()
}

/// Largest difference relative to each quantity's peak magnitude over the run.
pub fn relative_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    assert_eq!(a.len(), b.len());
    let n = a[0].len();
    let mut worst: f64 = 0.0;
    for q in 0..n {
        let scale = b.iter().map(|row| row[q].abs()).fold(0.0, f64::max);
        for (ra, rb) in a.iter().zip(b) {
            let d = (ra[q] - rb[q]).abs();
            let r = if scale > 0.0 { d / scale } else { d };
            assert!(r.is_finite(), "non-finite difference for output {q}");
            worst = worst.max(r);
        }
    }
    worst
}

/// Every variable of the generated table (for tests that walk all of them).
pub fn variables() -> &'static [spine_ejection::fmi2::interface::Variable] {
    &VARIABLES
}

// ------------------------------------------------------------------------------------------
// Cases run in child processes: a hang is killed, an abort is a failure of its case, and the
// library's stderr is seen.

/// Passes, or fails with the reason.
pub type Verdict = Result<(), String>;
/// A case: its name and what it runs.
pub type Case = (&'static str, fn() -> Verdict);

const CASE_VARIABLE: &str = "SPINE_CHILD_CASE";

/// This test binary again, running only the ignored test `test`.
pub fn spawn_child(test: &str, env: &[(&str, &str)]) -> Child {
    Command::new(std::env::current_exe().unwrap())
        .args([
            test,
            "--exact",
            "--ignored",
            "--nocapture",
            "--test-threads=1",
            "-q",
        ])
        .envs(env.iter().copied())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the test binary runs again")
}

/// The body of the ignored child test: runs the case named by the parent and prints its
/// verdict and duration.
pub fn run_child_case(cases: &[Case]) {
    let name = std::env::var(CASE_VARIABLE).expect("run by run_cases_in_children");
    let (_, case) = cases
        .iter()
        .find(|(n, _)| *n == name)
        .expect("a known case");
    let started = Instant::now();
    let verdict = case();
    let took = started.elapsed().as_secs_f64();
    match verdict {
        Ok(()) => println!("CASE PASS {took:.6}"),
        Err(e) => println!("CASE FAIL {took:.6} {e}"),
    }
}

/// When this process is a case's child (see [`run_case_in_child`]): the case's name.
pub fn child_case() -> Option<String> {
    std::env::var(CASE_VARIABLE).ok()
}

/// Runs the case `name` of `cases` here and prints its verdict and duration: the body of a
/// child process started by [`run_case_in_child`].
pub fn run_named_case(cases: &[Case], name: &str) {
    let (_, case) = cases
        .iter()
        .find(|(n, _)| *n == name)
        .expect("a known case");
    let started = Instant::now();
    let verdict = case();
    let took = started.elapsed().as_secs_f64();
    match verdict {
        Ok(()) => println!("CASE PASS {took:.6}"),
        Err(e) => println!("CASE FAIL {took:.6} {e}"),
    }
}

/// Runs the case `name` in a child process of this test binary (whose `main` calls
/// [`run_named_case`] when [`child_case`] is set): a hang is killed after `kill_after`, an abort
/// is a failure, the case must finish within `within` and write nothing on stderr.
pub fn run_case_in_child(name: &str, within: Duration, kill_after: Duration) -> Verdict {
    let mut child = Command::new(std::env::current_exe().unwrap())
        .env(CASE_VARIABLE, name)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the test binary runs again");
    let since = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if since.elapsed() > kill_after {
            child.kill().unwrap();
            child.wait().unwrap();
            return Err(format!(
                "did not return within {} s (killed)",
                kill_after.as_secs()
            ));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    match judge(name, child, within) {
        None => Ok(()),
        Some(failure) => Err(failure),
    }
}

/// The failure of a finished child, if any.
fn judge(name: &str, child: Child, within: Duration) -> Option<String> {
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let verdict = stdout.lines().find_map(|l| l.strip_prefix("CASE "));
    let failure = match verdict.map(|v| v.splitn(3, ' ').collect::<Vec<_>>()) {
        None => Some(format!("crashed ({}): {}", out.status, stderr.trim())),
        Some(parts) => {
            let took: f64 = parts[1].parse().unwrap();
            if parts[0] == "FAIL" {
                Some(parts.get(2).copied().unwrap_or("").to_owned())
            } else if took > within.as_secs_f64() {
                Some(format!("took {took:.2} s"))
            } else if !stderr.trim().is_empty() {
                Some(format!("wrote on stderr: {}", stderr.trim()))
            } else {
                None
            }
        }
    };
    failure.map(|f| format!("{name}: {f}"))
}

/// Runs every case in its own child process (`child_test` calls [`run_child_case`]), three at
/// a time; a case must finish within `within`, and is killed after `kill_after`. Returns the
/// failures, one line each.
pub fn run_cases_in_children(
    child_test: &str,
    cases: &[Case],
    within: Duration,
    kill_after: Duration,
) -> Vec<String> {
    let mut failures = Vec::new();
    let mut pending: Vec<(&str, Child, Instant)> = Vec::new();
    let mut queue = cases.iter().map(|(n, _)| *n);
    loop {
        while pending.len() < 3 {
            match queue.next() {
                Some(name) => pending.push((
                    name,
                    spawn_child(child_test, &[(CASE_VARIABLE, name)]),
                    Instant::now(),
                )),
                None => break,
            }
        }
        if pending.is_empty() {
            return failures;
        }
        std::thread::sleep(Duration::from_millis(5));
        let mut k = 0;
        while k < pending.len() {
            let (name, child, since) = &mut pending[k];
            if child.try_wait().unwrap().is_some() {
                let (name, child, _) = pending.swap_remove(k);
                failures.extend(judge(name, child, within));
            } else if since.elapsed() > kill_after {
                child.kill().unwrap();
                child.wait().unwrap();
                failures.push(format!(
                    "{name}: did not return within {} s (killed)",
                    kill_after.as_secs()
                ));
                pending.swap_remove(k);
            } else {
                k += 1;
            }
        }
    }
}
