//! Every exported function of both FMI versions in every state of both interfaces, against the
//! standards' tables (tests/fmi_tables): one cell per function × interface × state, the error
//! state included (FMI 2.0's Error; FMI 3.0's Terminated entered by an error, section 2.3.1).
//!
//! Each cell brings a fresh instance to its state, makes the call with valid arguments and
//! asserts the exact status: where the standard forbids the call, fmi2Error/fmi3Error with a
//! logged message naming the function; where it allows it, the status the standard gives for
//! this FMU (fmi2Discard for a status the FMU cannot give, FMI 2.0 section 4.2.3; FMI 2.0: an
//! error for a type the FMU has no variable of, since no value reference of it is valid; FMI
//! 3.0 calls those with no value reference, which must succeed), and then the
//! instance must be in the state the call leads to and carry on from there to a terminated run
//! without an error. Each cell is its own test, named `fmi2::<interface>::<state>::<function>`
//! or `fmi3::<interface>::<state>::<function>`: `cargo test --release --test fmi_state_machine
//! fmi3::ModelExchange::EventMode` runs one column, `-- --list` names them all.

mod fmi_support;
mod fmi_tables;

use std::ffi::{CStr, CString, c_char};

use libtest_mimic::{Arguments, Failed, Trial};

use fmi_support::{Fmu, vr};
use spine_ejection::fmi2::interface::{GUID, STATE_COUNT, Start, by_name};

const H: f64 = 1e-3;
/// The Boolean parameters of the contact cushion: the Model Exchange columns run once more
/// with all of them on (`...WithContact`), where fmi2NewDiscreteStates /
/// fmi3UpdateDiscreteStates and the event indicators have a regime to update.
const CONTACT: [&str; 3] = ["cushion", "cushion.separation", "cushion.bottoming"];
/// A value reference no variable has.
const UNKNOWN_VR: u32 = 1_000_000;

/// What a call with valid arguments returns where the standard allows it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Expect {
    Ok,
    /// FMI 2.0's status functions for a status the FMU cannot give.
    Discard,
    /// No valid value reference exists: the FMU has no variable of the type.
    Refused,
}

/// The cells checked and the ones that failed.
#[derive(Default)]
struct Cells {
    checked: usize,
    failures: Vec<String>,
}

impl Cells {
    /// One cell's verdict.
    fn verdict(self) -> Result<(), Failed> {
        if self.failures.is_empty() {
            Ok(())
        } else {
            Err(self.failures.join("\n").into())
        }
    }
}

/// The start value of a Real parameter.
fn real_start(name: &str) -> f64 {
    match by_name(name).and_then(|v| v.start) {
        Some(Start::Real(x)) => x,
        other => panic!("{name} has no Real start value: {other:?}"),
    }
}

fn is(got: *const c_char, expected: &CStr) -> bool {
    !got.is_null() && unsafe { CStr::from_ptr(got) } == expected
}

// ------------------------------------------------------------------------------------------
// FMI 2.0

mod v2 {
    use super::*;
    use crate::fmi_tables::fmi2::Interface::*;
    use crate::fmi_tables::fmi2::State::*;
    use crate::fmi_tables::fmi2::{EVERY, F, Interface, State, TABLE, allowed, reachable};
    use spine_ejection::fmi2::*;

    fn when_allowed(f: F) -> Expect {
        match f {
            F::GetStatus | F::GetIntegerStatus | F::GetStringStatus => Expect::Discard,
            F::GetString | F::SetString => Expect::Refused,
            _ => Expect::Ok,
        }
    }

    /// An instance in a state of the table, with a live FMU state saved on the way (in
    /// `saved_in`) and its serialised form.
    struct Session {
        fmu: Fmu,
        interface: Interface,
        state: State,
        time: f64,
        saved: fmi2FMUstate,
        saved_in: State,
        bytes: Vec<u8>,
    }

    /// A fresh instance brought to `state`; with `contact`, the cushion with separation and
    /// bottoming on (set while Instantiated), so that the event functions have events to
    /// handle.
    fn reach(interface: Interface, state: State, contact: bool) -> Session {
        let fmu = Fmu::try_new("table", interface.fmu_type(), GUID, None, false, |_| {})
            .0
            .expect("instantiates");
        let c = fmu.c;
        if contact {
            for name in CONTACT {
                assert_eq!(fmu.set_boolean(name, true), fmi2OK, "{name}");
            }
        }
        let ok =
            |s: fmi2Status, what: &str| assert_eq!(s, fmi2OK, "{what} on the way to {state:?}");
        unsafe {
            if !matches!(state, Instantiated | Error) {
                ok(fmu.setup(0.0, None), "fmi2SetupExperiment");
                ok(
                    fmi2EnterInitializationMode(c),
                    "fmi2EnterInitializationMode",
                );
            }
            if !matches!(state, Instantiated | InitializationMode | Error) {
                ok(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
            }
            if state == ContinuousTimeMode {
                let mut info = fmi2EventInfo::default();
                ok(fmi2NewDiscreteStates(c, &mut info), "fmi2NewDiscreteStates");
                ok(
                    fmi2EnterContinuousTimeMode(c),
                    "fmi2EnterContinuousTimeMode",
                );
            }
            if state == Terminated {
                ok(fmi2Terminate(c), "fmi2Terminate");
            }
        }
        let saved = fmu.get_state();
        let bytes = fmu.serialize(saved);
        let saved_in = if state == Error { Instantiated } else { state };
        if state == Error {
            // An unknown value reference is an error in every state.
            let v = 0.0;
            assert_eq!(unsafe { fmi2SetReal(c, &UNKNOWN_VR, 1, &v) }, fmi2Error);
        }
        fmu.clear_messages();
        Session {
            fmu,
            interface,
            state,
            time: 0.0,
            saved,
            saved_in,
            bytes,
        }
    }

    /// `f` with valid arguments for the session's state.
    fn call(s: &mut Session, f: F) -> fmi2Status {
        let c = s.fmu.c;
        let output = vr("L5_S1.compression");
        let input = vr("seat_acceleration");
        let settable = matches!(s.state, Instantiated | InitializationMode);
        // Integer and Boolean variables are fixed parameters: readable after initialization,
        // but not outputs or initial unknowns (FMI 2.0 section 3.2.3, note 2), and settable
        // before it only.
        // The variable, or none where no variable of its type qualifies.
        let discrete = |name: &str, qualifies: bool| -> Vec<u32> {
            if qualifies { vec![vr(name)] } else { vec![] }
        };
        let readable = s.state != InitializationMode;
        let mut x = [0.0; STATE_COUNT];
        let mut z = [0.0; 3];
        let status = |ok: bool| if ok { fmi2OK } else { fmi2Error };
        unsafe {
            match f {
                F::GetTypesPlatform => status(is(fmi2GetTypesPlatform(), c"default")),
                F::GetVersion => status(is(fmi2GetVersion(), c"2.0")),
                F::SetDebugLogging => fmi2SetDebugLogging(c, fmi2False, 0, std::ptr::null()),
                F::Instantiate => {
                    let (other, _) =
                        Fmu::try_new("other", s.interface.fmu_type(), GUID, None, false, |_| {});
                    status(other.is_some())
                }
                F::FreeInstance => {
                    fmi2FreeInstance(c);
                    // Freed: the drop must not free it again; the messages stay readable.
                    s.fmu.c = std::ptr::null_mut();
                    fmi2OK
                }
                F::SetupExperiment => fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                F::EnterInitializationMode => fmi2EnterInitializationMode(c),
                F::ExitInitializationMode => fmi2ExitInitializationMode(c),
                F::Terminate => fmi2Terminate(c),
                F::Reset => fmi2Reset(c),
                F::GetReal => {
                    let mut v = f64::NAN;
                    fmi2GetReal(c, &output, 1, &mut v)
                }
                F::GetInteger => {
                    let vrs = discrete("solver", readable);
                    let mut v = [0; 1];
                    fmi2GetInteger(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
                }
                F::GetBoolean => {
                    let vrs = discrete("cushion", readable);
                    let mut v = [0; 1];
                    fmi2GetBoolean(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
                }
                F::GetString => {
                    let mut v: fmi2String = std::ptr::null();
                    fmi2GetString(c, &input, 1, &mut v)
                }
                F::SetReal => {
                    // Before initialization a parameter (inputs have no initial attribute, note
                    // 1), after it the input.
                    let (vr, v) = if settable {
                        (vr("gravity"), real_start("gravity"))
                    } else {
                        (input, 1.0)
                    };
                    fmi2SetReal(c, &vr, 1, &v)
                }
                F::SetInteger => {
                    let vrs = discrete("solver", settable);
                    fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), [1].as_ptr())
                }
                F::SetBoolean => {
                    let vrs = discrete("cushion", settable);
                    fmi2SetBoolean(c, vrs.as_ptr(), vrs.len(), [fmi2False].as_ptr())
                }
                F::SetString => fmi2SetString(c, &input, 1, [c"text".as_ptr()].as_ptr()),
                F::GetFMUstate => {
                    let mut state: fmi2FMUstate = std::ptr::null_mut();
                    fmi2GetFMUstate(c, &mut state)
                }
                F::SetFMUstate => fmi2SetFMUstate(c, s.saved),
                F::FreeFMUstate => fmi2FreeFMUstate(c, &mut s.saved),
                F::SerializedFMUstateSize => {
                    let mut size = 0;
                    fmi2SerializedFMUstateSize(c, s.saved, &mut size)
                }
                F::SerializeFMUstate => {
                    let mut bytes = vec![0 as fmi2Byte; s.bytes.len()];
                    fmi2SerializeFMUstate(c, s.saved, bytes.as_mut_ptr(), bytes.len())
                }
                F::DeSerializeFMUstate => {
                    let mut state: fmi2FMUstate = std::ptr::null_mut();
                    let bytes = s.bytes.as_ptr() as *const fmi2Byte;
                    fmi2DeSerializeFMUstate(c, bytes, s.bytes.len(), &mut state)
                }
                F::GetDirectionalDerivative => {
                    let mut d = f64::NAN;
                    fmi2GetDirectionalDerivative(c, &output, 1, &input, 1, &1.0, &mut d)
                }
                F::EnterEventMode => fmi2EnterEventMode(c),
                F::NewDiscreteStates => {
                    let mut info = fmi2EventInfo::default();
                    fmi2NewDiscreteStates(c, &mut info)
                }
                F::EnterContinuousTimeMode => fmi2EnterContinuousTimeMode(c),
                F::CompletedIntegratorStep => {
                    let (mut event, mut terminate) = (fmi2True, fmi2True);
                    fmi2CompletedIntegratorStep(c, fmi2True, &mut event, &mut terminate)
                }
                F::SetTime => fmi2SetTime(c, s.time),
                F::SetContinuousStates => fmi2SetContinuousStates(c, x.as_ptr(), x.len()),
                F::GetDerivatives => fmi2GetDerivatives(c, x.as_mut_ptr(), x.len()),
                F::GetEventIndicators => fmi2GetEventIndicators(c, z.as_mut_ptr(), z.len()),
                F::GetContinuousStates => fmi2GetContinuousStates(c, x.as_mut_ptr(), x.len()),
                F::GetNominalsOfContinuousStates => {
                    fmi2GetNominalsOfContinuousStates(c, x.as_mut_ptr(), x.len())
                }
                F::SetRealInputDerivatives => fmi2SetRealInputDerivatives(c, &input, 1, &1, &0.0),
                F::GetRealOutputDerivatives => {
                    let mut d = f64::NAN;
                    fmi2GetRealOutputDerivatives(c, &output, 1, &1, &mut d)
                }
                F::DoStep => fmi2DoStep(c, s.time, H, fmi2True),
                F::CancelStep => fmi2CancelStep(c),
                F::GetStatus => {
                    let mut v = fmi2OK;
                    fmi2GetStatus(c, fmi2DoStepStatus, &mut v)
                }
                F::GetRealStatus => {
                    let mut v = f64::NAN;
                    fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut v)
                }
                F::GetIntegerStatus => {
                    let mut v = 0;
                    fmi2GetIntegerStatus(c, fmi2DoStepStatus, &mut v)
                }
                F::GetBooleanStatus => {
                    let mut v = fmi2True;
                    fmi2GetBooleanStatus(c, fmi2Terminated, &mut v)
                }
                F::GetStringStatus => {
                    let mut v: fmi2String = std::ptr::null();
                    fmi2GetStringStatus(c, fmi2PendingStatus, &mut v)
                }
            }
        }
    }

    /// The state an accepted call of `f` leads to; `None` when the instance is gone.
    fn next(s: &Session, f: F) -> Option<State> {
        Some(match f {
            F::FreeInstance => return None,
            F::EnterInitializationMode => InitializationMode,
            F::ExitInitializationMode if s.interface == CoSimulation => StepComplete,
            F::ExitInitializationMode => EventMode,
            F::Terminate => Terminated,
            F::Reset => Instantiated,
            F::EnterEventMode => EventMode,
            F::EnterContinuousTimeMode => ContinuousTimeMode,
            F::SetFMUstate => s.saved_in,
            _ => s.state,
        })
    }

    /// From `state` on to a terminated run: every call must succeed.
    fn carry_on(s: &mut Session, state: State) -> Result<(), String> {
        let c = s.fmu.c;
        let output = vr("L5_S1.compression");
        let ok = |status: fmi2Status, what: &str| {
            if status == fmi2OK {
                Ok(())
            } else {
                Err(format!("then {what} from {state:?}: {:?}", s.fmu.errors()))
            }
        };
        let mut y = f64::NAN;
        unsafe {
            match state {
                Instantiated => {
                    ok(s.fmu.setup(0.0, None), "fmi2SetupExperiment")?;
                    ok(
                        fmi2EnterInitializationMode(c),
                        "fmi2EnterInitializationMode",
                    )?;
                    s.time = 0.0;
                    carry_on(s, InitializationMode)
                }
                InitializationMode => {
                    ok(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode")?;
                    let initialized = next(s, F::ExitInitializationMode).expect("alive");
                    carry_on(s, initialized)
                }
                EventMode => {
                    let mut info = fmi2EventInfo::default();
                    ok(fmi2NewDiscreteStates(c, &mut info), "fmi2NewDiscreteStates")?;
                    ok(
                        fmi2EnterContinuousTimeMode(c),
                        "fmi2EnterContinuousTimeMode",
                    )?;
                    carry_on(s, ContinuousTimeMode)
                }
                ContinuousTimeMode => {
                    let mut x = [f64::NAN; STATE_COUNT];
                    let mut dx = [f64::NAN; STATE_COUNT];
                    ok(fmi2SetTime(c, s.time + H), "fmi2SetTime")?;
                    ok(
                        fmi2GetContinuousStates(c, x.as_mut_ptr(), x.len()),
                        "fmi2GetContinuousStates",
                    )?;
                    ok(
                        fmi2GetDerivatives(c, dx.as_mut_ptr(), dx.len()),
                        "fmi2GetDerivatives",
                    )?;
                    ok(
                        fmi2SetContinuousStates(c, x.as_ptr(), x.len()),
                        "fmi2SetContinuousStates",
                    )?;
                    let (mut event, mut terminate) = (fmi2True, fmi2True);
                    ok(
                        fmi2CompletedIntegratorStep(c, fmi2True, &mut event, &mut terminate),
                        "fmi2CompletedIntegratorStep",
                    )?;
                    ok(fmi2GetReal(c, &output, 1, &mut y), "fmi2GetReal")?;
                    ok(fmi2Terminate(c), "fmi2Terminate")
                }
                StepComplete => {
                    ok(fmi2DoStep(c, s.time, H, fmi2True), "fmi2DoStep")?;
                    ok(fmi2GetReal(c, &output, 1, &mut y), "fmi2GetReal")?;
                    ok(fmi2Terminate(c), "fmi2Terminate")
                }
                Terminated | Error => {
                    ok(fmi2GetReal(c, &output, 1, &mut y), "fmi2GetReal")?;
                    ok(fmi2Reset(c), "fmi2Reset")?;
                    carry_on(s, Instantiated)
                }
                StepInProgress | StepFailed | StepCanceled => unreachable!("never entered"),
            }
        }
    }

    fn check(interface: Interface, state: State, f: F, contact: bool, cells: &mut Cells) {
        let mut s = reach(interface, state, contact);
        let name = format!("fmi2{f:?}");
        let at = format!("{name} on {interface:?} in {state:?}");
        let expected = if allowed(f, interface, state) {
            when_allowed(f)
        } else {
            Expect::Refused
        };
        let status = call(&mut s, f);
        if f == F::DoStep && status == fmi2OK {
            s.time += H;
        }
        cells.checked += 1;
        let errors = s.fmu.errors();
        let wanted = match expected {
            Expect::Ok => fmi2OK,
            Expect::Discard => fmi2Discard,
            Expect::Refused => fmi2Error,
        };
        if status != wanted {
            cells
                .failures
                .push(format!("{at}: {status}, not {wanted} ({errors:?})"));
            return;
        }
        if expected == Expect::Refused {
            if !errors.iter().any(|e| e.starts_with(&name)) {
                cells.failures.push(format!(
                    "{at}: refused without a message naming it: {errors:?}"
                ));
            }
            return;
        }
        if !errors.is_empty() {
            cells
                .failures
                .push(format!("{at}: errors logged: {errors:?}"));
            return;
        }
        if let Some(state) = next(&s, f)
            && let Err(e) = carry_on(&mut s, state)
        {
            cells.failures.push(format!("{at}: {e}"));
        }
        s.fmu.assert_messages_well_formed();
    }

    /// One test per cell, and one that the table covers every function and state.
    pub(super) fn trials() -> Vec<Trial> {
        let mut trials = Vec::new();
        let mut cells = 0;
        for (interface, contact) in [
            (CoSimulation, false),
            (ModelExchange, false),
            (ModelExchange, true),
        ] {
            let with = if contact { "WithContact" } else { "" };
            for &state in reachable(interface) {
                for &(f, _, _) in TABLE {
                    let name = format!("fmi2::{interface:?}{with}::{state:?}::{f:?}");
                    trials.push(Trial::test(name, move || {
                        let mut cells = Cells::default();
                        check(interface, state, f, contact, &mut cells);
                        assert_eq!(cells.checked, 1);
                        cells.verdict()
                    }));
                    cells += usize::from(!contact);
                }
            }
        }
        trials.push(Trial::test(
            "fmi2::the_table_has_every_function_and_state",
            move || {
                // The states of the table a synchronous FMU never enters.
                let unreachable: Vec<State> = EVERY
                    .iter()
                    .copied()
                    .filter(|s| {
                        ![CoSimulation, ModelExchange]
                            .iter()
                            .any(|&i| reachable(i).contains(s))
                    })
                    .collect();
                assert_eq!(unreachable, [StepInProgress, StepFailed, StepCanceled]);
                // Every function of fmi2Functions.h, once; (Co-Simulation + Model Exchange) states.
                assert_eq!(TABLE.len(), 44);
                assert_eq!(cells, 44 * (5 + 6), "FMI 2.0 cells");
                Ok(())
            },
        ));
        trials
    }
}

// ------------------------------------------------------------------------------------------
// FMI 3.0

mod v3 {
    use super::*;
    use crate::fmi_support::fmi3::{Instantiation, Recorder, record};
    use crate::fmi_tables::fmi3::State::*;
    use crate::fmi_tables::fmi3::{F, State, TABLE, allowed, states};
    use spine_ejection::fmi3::*;

    /// Every allowed call succeeds: the getters and setters of the types the FMU has no
    /// variables of are called with no value reference.
    fn when_allowed(_: F) -> Expect {
        Expect::Ok
    }

    unsafe fn instantiate(model_exchange: bool, recorder: &Recorder) -> fmi3Instance {
        let args = Instantiation {
            name: c"table",
            model_exchange,
            ..Instantiation::default()
        };
        fmi_support::fmi3::instantiate(&args, recorder)
    }

    /// A column of the table: a state, reached by ordinary calls or (Terminated) by an error.
    #[derive(Debug, Clone, Copy, PartialEq)]
    struct Column {
        state: State,
        by_error: bool,
    }

    fn columns(model_exchange: bool) -> Vec<Column> {
        let mut columns: Vec<Column> = states(model_exchange)
            .iter()
            .map(|&state| Column {
                state,
                by_error: false,
            })
            .collect();
        columns.push(Column {
            state: Terminated,
            by_error: true,
        });
        columns
    }

    struct Session {
        instance: fmi3Instance,
        recorder: Box<Recorder>,
        model_exchange: bool,
        state: State,
        time: f64,
        saved: fmi3FMUState,
        saved_in: State,
        bytes: Vec<u8>,
    }

    impl Drop for Session {
        fn drop(&mut self) {
            unsafe { fmi3FreeInstance(self.instance) };
        }
    }

    impl Session {
        fn errors(&self) -> Vec<String> {
            self.recorder.errors()
        }
    }

    /// A fresh instance brought to the column's state; with `contact`, the cushion with
    /// separation and bottoming on (set while Instantiated).
    fn reach(model_exchange: bool, column: Column, contact: bool) -> Session {
        let recorder = Box::<Recorder>::default();
        let i = unsafe { instantiate(model_exchange, &recorder) };
        assert!(!i.is_null(), "{:?}", recorder.messages.lock().unwrap());
        if contact {
            for name in CONTACT {
                let r = vr(name);
                assert_eq!(
                    unsafe { fmi3SetBoolean(i, &r, 1, &true, 1) },
                    fmi3OK,
                    "{name}"
                );
            }
        }
        let state = column.state;
        let ok =
            |s: fmi3Status, what: &str| assert_eq!(s, fmi3OK, "{what} on the way to {column:?}");
        unsafe {
            if state != Instantiated && !column.by_error {
                ok(
                    fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
                    "fmi3EnterInitializationMode",
                );
                if state != InitializationMode {
                    ok(fmi3ExitInitializationMode(i), "fmi3ExitInitializationMode");
                }
                if state == ContinuousTimeMode {
                    ok(
                        fmi3EnterContinuousTimeMode(i),
                        "fmi3EnterContinuousTimeMode",
                    );
                }
                if state == Terminated {
                    ok(fmi3Terminate(i), "fmi3Terminate");
                }
            }
        }
        let mut saved: fmi3FMUState = std::ptr::null_mut();
        let mut size = 0;
        let bytes = unsafe {
            ok(fmi3GetFMUState(i, &mut saved), "fmi3GetFMUState");
            ok(
                fmi3SerializedFMUStateSize(i, saved, &mut size),
                "fmi3SerializedFMUStateSize",
            );
            let mut bytes = vec![0u8; size];
            ok(
                fmi3SerializeFMUState(i, saved, bytes.as_mut_ptr(), size),
                "fmi3SerializeFMUState",
            );
            bytes
        };
        let saved_in = if column.by_error { Instantiated } else { state };
        if column.by_error {
            let v = 0.0;
            assert_eq!(
                unsafe { fmi3SetFloat64(i, &UNKNOWN_VR, 1, &v, 1) },
                fmi3Error
            );
        }
        recorder.messages.lock().unwrap().clear();
        Session {
            instance: i,
            recorder,
            model_exchange,
            state,
            time: 0.0,
            saved,
            saved_in,
            bytes,
        }
    }

    /// `f` with valid arguments for the session's state.
    fn call(s: &mut Session, f: F) -> fmi3Status {
        let i = s.instance;
        let output = vr("L5_S1.compression");
        let input = vr("seat_acceleration");
        let settable = matches!(s.state, Instantiated | InitializationMode);
        // The Int64 (enumeration) and Boolean variables are fixed parameters: settable before
        // initialization only.
        let parameter = |name: &str| -> Vec<u32> { if settable { vec![vr(name)] } else { vec![] } };
        let (solver, cushion) = (vr("solver"), vr("cushion"));
        let mut x = [0.0; STATE_COUNT];
        let mut z = [0.0; 3];
        let (mut d, mut n) = (f64::NAN, 0usize);
        let (mut flag, mut flag2, mut flag3, mut flag4) = (true, true, true, true);
        let status = |ok: bool| if ok { fmi3OK } else { fmi3Error };
        // The types the FMU has no variables of: with no value reference, the one valid call.
        macro_rules! get_none {
            ($get:ident, $zero:expr) => {{
                let mut v = [$zero];
                $get(i, &input, 0, v.as_mut_ptr(), 0)
            }};
        }
        macro_rules! set_none {
            ($set:ident, $value:expr) => {{ $set(i, &input, 0, [$value].as_ptr(), 0) }};
        }
        unsafe {
            match f {
                F::GetVersion => status(is(fmi3GetVersion(), c"3.0")),
                F::SetDebugLogging => fmi3SetDebugLogging(i, false, 0, std::ptr::null()),
                F::InstantiateModelExchange | F::InstantiateCoSimulation => {
                    let recorder = Recorder::default();
                    let other = instantiate(f == F::InstantiateModelExchange, &recorder);
                    fmi3FreeInstance(other);
                    status(!other.is_null())
                }
                F::InstantiateScheduledExecution => {
                    let token = CString::new(GUID).unwrap();
                    let other = fmi3InstantiateScheduledExecution(
                        c"table".as_ptr(),
                        token.as_ptr(),
                        std::ptr::null(),
                        false,
                        false,
                        s.recorder.environment(),
                        Some(record),
                        None,
                        None,
                        None,
                    );
                    fmi3FreeInstance(other);
                    status(!other.is_null())
                }
                F::FreeInstance => {
                    fmi3FreeInstance(i);
                    s.instance = std::ptr::null_mut();
                    fmi3OK
                }
                F::EnterInitializationMode => {
                    fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0)
                }
                F::ExitInitializationMode => fmi3ExitInitializationMode(i),
                F::EnterEventMode => fmi3EnterEventMode(i),
                F::Terminate => fmi3Terminate(i),
                F::Reset => fmi3Reset(i),
                F::GetFloat64 => {
                    // Before initialization a parameter's start value, after it an output.
                    let vr = if s.state == Instantiated {
                        vr("gravity")
                    } else {
                        output
                    };
                    fmi3GetFloat64(i, &vr, 1, &mut d, 1)
                }
                F::GetInt64 => {
                    let mut v = 0i64;
                    fmi3GetInt64(i, &solver, 1, &mut v, 1)
                }
                F::GetBoolean => {
                    let mut v = true;
                    fmi3GetBoolean(i, &cushion, 1, &mut v, 1)
                }
                F::GetFloat32 => get_none!(fmi3GetFloat32, 0.0f32),
                F::GetInt8 => get_none!(fmi3GetInt8, 0i8),
                F::GetUInt8 => get_none!(fmi3GetUInt8, 0u8),
                F::GetInt16 => get_none!(fmi3GetInt16, 0i16),
                F::GetUInt16 => get_none!(fmi3GetUInt16, 0u16),
                F::GetInt32 => get_none!(fmi3GetInt32, 0i32),
                F::GetUInt32 => get_none!(fmi3GetUInt32, 0u32),
                F::GetUInt64 => get_none!(fmi3GetUInt64, 0u64),
                F::GetString => get_none!(fmi3GetString, std::ptr::null()),
                F::GetBinary => {
                    let (mut size, mut v) = (0usize, std::ptr::null());
                    fmi3GetBinary(i, &input, 0, &mut size, &mut v, 0)
                }
                F::GetClock => {
                    let mut v = false;
                    fmi3GetClock(i, &input, 0, &mut v)
                }
                F::SetFloat64 => {
                    let (vr, v) = if settable {
                        (vr("gravity"), real_start("gravity"))
                    } else {
                        (input, 1.0)
                    };
                    fmi3SetFloat64(i, &vr, 1, &v, 1)
                }
                F::SetInt64 => {
                    let vrs = parameter("solver");
                    fmi3SetInt64(i, vrs.as_ptr(), vrs.len(), [1i64].as_ptr(), vrs.len())
                }
                F::SetBoolean => {
                    let vrs = parameter("cushion");
                    fmi3SetBoolean(i, vrs.as_ptr(), vrs.len(), [false].as_ptr(), vrs.len())
                }
                F::SetFloat32 => set_none!(fmi3SetFloat32, 0.0f32),
                F::SetInt8 => set_none!(fmi3SetInt8, 0i8),
                F::SetUInt8 => set_none!(fmi3SetUInt8, 0u8),
                F::SetInt16 => set_none!(fmi3SetInt16, 0i16),
                F::SetUInt16 => set_none!(fmi3SetUInt16, 0u16),
                F::SetInt32 => set_none!(fmi3SetInt32, 0i32),
                F::SetUInt32 => set_none!(fmi3SetUInt32, 0u32),
                F::SetUInt64 => set_none!(fmi3SetUInt64, 0u64),
                F::SetString => set_none!(fmi3SetString, c"text".as_ptr()),
                F::SetBinary => {
                    let byte = 0u8;
                    fmi3SetBinary(i, &input, 0, &1, [&byte as *const u8].as_ptr(), 0)
                }
                F::SetClock => fmi3SetClock(i, &input, 0, &true),
                F::GetNumberOfVariableDependencies => {
                    fmi3GetNumberOfVariableDependencies(i, output, &mut n)
                }
                F::GetVariableDependencies => {
                    let (mut element, mut independent, mut index) = (0usize, 0u32, 0usize);
                    let mut kind: fmi3DependencyKind = 0;
                    fmi3GetVariableDependencies(
                        i,
                        output,
                        &mut element,
                        &mut independent,
                        &mut index,
                        &mut kind,
                        1,
                    )
                }
                F::GetFMUState => {
                    let mut state: fmi3FMUState = std::ptr::null_mut();
                    fmi3GetFMUState(i, &mut state)
                }
                F::SetFMUState => fmi3SetFMUState(i, s.saved),
                F::FreeFMUState => fmi3FreeFMUState(i, &mut s.saved),
                F::SerializedFMUStateSize => {
                    let mut size = 0;
                    fmi3SerializedFMUStateSize(i, s.saved, &mut size)
                }
                F::SerializeFMUState => {
                    let mut bytes = vec![0u8; s.bytes.len()];
                    fmi3SerializeFMUState(i, s.saved, bytes.as_mut_ptr(), bytes.len())
                }
                F::DeserializeFMUState => {
                    let mut state: fmi3FMUState = std::ptr::null_mut();
                    fmi3DeserializeFMUState(i, s.bytes.as_ptr(), s.bytes.len(), &mut state)
                }
                F::GetDirectionalDerivative => {
                    fmi3GetDirectionalDerivative(i, &output, 1, &input, 1, &1.0, 1, &mut d, 1)
                }
                F::GetAdjointDerivative => {
                    fmi3GetAdjointDerivative(i, &output, 1, &input, 1, &1.0, 1, &mut d, 1)
                }
                F::EnterConfigurationMode => fmi3EnterConfigurationMode(i),
                F::ExitConfigurationMode => fmi3ExitConfigurationMode(i),
                F::GetIntervalDecimal => {
                    let mut qualifier: fmi3IntervalQualifier = 0;
                    fmi3GetIntervalDecimal(i, &input, 1, &mut d, &mut qualifier)
                }
                F::GetIntervalFraction => {
                    let (mut counter, mut resolution) = (0u64, 0u64);
                    let mut qualifier: fmi3IntervalQualifier = 0;
                    fmi3GetIntervalFraction(
                        i,
                        &input,
                        1,
                        &mut counter,
                        &mut resolution,
                        &mut qualifier,
                    )
                }
                F::GetShiftDecimal => fmi3GetShiftDecimal(i, &input, 1, &mut d),
                F::GetShiftFraction => {
                    let (mut counter, mut resolution) = (0u64, 0u64);
                    fmi3GetShiftFraction(i, &input, 1, &mut counter, &mut resolution)
                }
                F::SetIntervalDecimal => fmi3SetIntervalDecimal(i, &input, 1, &1.0),
                F::SetIntervalFraction => fmi3SetIntervalFraction(i, &input, 1, &1, &1000),
                F::SetShiftDecimal => fmi3SetShiftDecimal(i, &input, 1, &0.0),
                F::SetShiftFraction => fmi3SetShiftFraction(i, &input, 1, &0, &1000),
                F::EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(i),
                F::UpdateDiscreteStates => fmi3UpdateDiscreteStates(
                    i, &mut flag, &mut flag2, &mut flag3, &mut flag4, &mut true, &mut d,
                ),
                F::EnterContinuousTimeMode => fmi3EnterContinuousTimeMode(i),
                F::CompletedIntegratorStep => {
                    fmi3CompletedIntegratorStep(i, true, &mut flag, &mut flag2)
                }
                F::SetTime => fmi3SetTime(i, s.time),
                F::SetContinuousStates => fmi3SetContinuousStates(i, x.as_ptr(), x.len()),
                F::GetContinuousStateDerivatives => {
                    fmi3GetContinuousStateDerivatives(i, x.as_mut_ptr(), x.len())
                }
                F::GetEventIndicators => fmi3GetEventIndicators(i, z.as_mut_ptr(), z.len()),
                F::GetContinuousStates => fmi3GetContinuousStates(i, x.as_mut_ptr(), x.len()),
                F::GetNominalsOfContinuousStates => {
                    fmi3GetNominalsOfContinuousStates(i, x.as_mut_ptr(), x.len())
                }
                F::GetNumberOfEventIndicators => {
                    n = usize::MAX;
                    let s = fmi3GetNumberOfEventIndicators(i, &mut n);
                    if s == fmi3OK { status(n == 3) } else { s }
                }
                F::GetNumberOfContinuousStates => {
                    let s = fmi3GetNumberOfContinuousStates(i, &mut n);
                    if s == fmi3OK {
                        status(n == STATE_COUNT)
                    } else {
                        s
                    }
                }
                F::EnterStepMode => fmi3EnterStepMode(i),
                F::GetOutputDerivatives => fmi3GetOutputDerivatives(i, &output, 1, &1, &mut d, 1),
                F::DoStep => {
                    let mut last = f64::NAN;
                    fmi3DoStep(
                        i, s.time, H, true, &mut flag, &mut flag2, &mut flag3, &mut last,
                    )
                }
                F::ActivateModelPartition => fmi3ActivateModelPartition(i, input, 0.0),
            }
        }
    }

    /// The state an accepted call of `f` leads to; `None` when the instance is gone.
    fn next(s: &Session, f: F) -> Option<State> {
        Some(match f {
            F::FreeInstance => return None,
            F::EnterInitializationMode => InitializationMode,
            F::ExitInitializationMode if s.model_exchange => EventMode,
            F::ExitInitializationMode => StepMode,
            F::Terminate => Terminated,
            F::Reset => Instantiated,
            F::EnterEventMode => EventMode,
            F::EnterContinuousTimeMode => ContinuousTimeMode,
            F::SetFMUState => s.saved_in,
            _ => s.state,
        })
    }

    /// From `state` on to a terminated run: every call must succeed.
    fn carry_on(s: &mut Session, state: State) -> Result<(), String> {
        let i = s.instance;
        let output = vr("L5_S1.compression");
        let ok = |status: fmi3Status, what: &str| {
            if status == fmi3OK {
                Ok(())
            } else {
                Err(format!("then {what} from {state:?}: {:?}", s.errors()))
            }
        };
        let mut y = f64::NAN;
        let (mut a, mut b, mut c, mut d) = (true, true, true, true);
        unsafe {
            match state {
                Instantiated => {
                    ok(
                        fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
                        "fmi3EnterInitializationMode",
                    )?;
                    s.time = 0.0;
                    carry_on(s, InitializationMode)
                }
                InitializationMode => {
                    ok(fmi3ExitInitializationMode(i), "fmi3ExitInitializationMode")?;
                    let initialized = next(s, F::ExitInitializationMode).expect("alive");
                    carry_on(s, initialized)
                }
                EventMode => {
                    ok(
                        fmi3UpdateDiscreteStates(
                            i, &mut a, &mut b, &mut c, &mut d, &mut true, &mut y,
                        ),
                        "fmi3UpdateDiscreteStates",
                    )?;
                    ok(
                        fmi3EnterContinuousTimeMode(i),
                        "fmi3EnterContinuousTimeMode",
                    )?;
                    carry_on(s, ContinuousTimeMode)
                }
                ContinuousTimeMode => {
                    let mut x = [f64::NAN; STATE_COUNT];
                    let mut dx = [f64::NAN; STATE_COUNT];
                    ok(fmi3SetTime(i, s.time + H), "fmi3SetTime")?;
                    ok(
                        fmi3GetContinuousStates(i, x.as_mut_ptr(), x.len()),
                        "fmi3GetContinuousStates",
                    )?;
                    ok(
                        fmi3GetContinuousStateDerivatives(i, dx.as_mut_ptr(), dx.len()),
                        "fmi3GetContinuousStateDerivatives",
                    )?;
                    ok(
                        fmi3SetContinuousStates(i, x.as_ptr(), x.len()),
                        "fmi3SetContinuousStates",
                    )?;
                    ok(
                        fmi3CompletedIntegratorStep(i, true, &mut a, &mut b),
                        "fmi3CompletedIntegratorStep",
                    )?;
                    ok(fmi3GetFloat64(i, &output, 1, &mut y, 1), "fmi3GetFloat64")?;
                    ok(fmi3Terminate(i), "fmi3Terminate")
                }
                StepMode => {
                    ok(
                        fmi3DoStep(i, s.time, H, true, &mut a, &mut b, &mut c, &mut y),
                        "fmi3DoStep",
                    )?;
                    ok(fmi3GetFloat64(i, &output, 1, &mut y, 1), "fmi3GetFloat64")?;
                    ok(fmi3Terminate(i), "fmi3Terminate")
                }
                Terminated => {
                    ok(fmi3GetFloat64(i, &output, 1, &mut y, 1), "fmi3GetFloat64")?;
                    ok(fmi3Reset(i), "fmi3Reset")?;
                    carry_on(s, Instantiated)
                }
            }
        }
    }

    fn check(model_exchange: bool, column: Column, f: F, contact: bool, cells: &mut Cells) {
        let mut s = reach(model_exchange, column, contact);
        let name = format!("fmi3{f:?}");
        let interface = if model_exchange { "ME" } else { "CS" };
        let at = format!("{name} on {interface} in {column:?}");
        let expected = if allowed(f, model_exchange, column.state) {
            when_allowed(f)
        } else {
            Expect::Refused
        };
        let status = call(&mut s, f);
        if f == F::DoStep && status == fmi3OK {
            s.time += H;
        }
        cells.checked += 1;
        let errors = s.errors();
        let wanted = match expected {
            Expect::Ok => fmi3OK,
            Expect::Discard => fmi3Discard,
            Expect::Refused => fmi3Error,
        };
        if status != wanted {
            cells
                .failures
                .push(format!("{at}: {status}, not {wanted} ({errors:?})"));
            return;
        }
        if expected == Expect::Refused {
            if !errors.iter().any(|e| e.starts_with(&name)) {
                cells.failures.push(format!(
                    "{at}: refused without a message naming it: {errors:?}"
                ));
            }
            return;
        }
        if !errors.is_empty() {
            cells
                .failures
                .push(format!("{at}: errors logged: {errors:?}"));
            return;
        }
        if let Some(state) = next(&s, f)
            && let Err(e) = carry_on(&mut s, state)
        {
            cells.failures.push(format!("{at}: {e}"));
        }
    }

    /// One test per cell, and one that the table covers every function and state.
    pub(super) fn trials() -> Vec<Trial> {
        let mut trials = Vec::new();
        let mut cells = 0;
        for (model_exchange, contact) in [(false, false), (true, false), (true, true)] {
            let interface = match (model_exchange, contact) {
                (false, _) => "CoSimulation",
                (true, false) => "ModelExchange",
                (true, true) => "ModelExchangeWithContact",
            };
            for column in columns(model_exchange) {
                let by_error = if column.by_error { "ByError" } else { "" };
                for &(f, _, _) in TABLE {
                    let name = format!("fmi3::{interface}::{:?}{by_error}::{f:?}", column.state);
                    trials.push(Trial::test(name, move || {
                        let mut cells = Cells::default();
                        check(model_exchange, column, f, contact, &mut cells);
                        assert_eq!(cells.checked, 1);
                        cells.verdict()
                    }));
                    cells += usize::from(!contact);
                }
            }
        }
        trials.push(Trial::test(
            "fmi3::the_table_has_every_function_and_state",
            move || {
                // Every function of fmi3Functions.h, once; Co-Simulation: 4 states and Terminated
                // by an error, Model Exchange: 5 and Terminated by an error.
                assert_eq!(TABLE.len(), 75);
                assert_eq!(cells, 75 * (5 + 6), "FMI 3.0 cells");
                Ok(())
            },
        ));
        trials
    }
}

fn main() {
    let arguments = Arguments::from_args();
    let mut trials = v2::trials();
    trials.extend(v3::trials());
    libtest_mimic::run(&arguments, trials).exit();
}
