//! The FMI 3.0 side of the shared test support: an instance driven through the raw C ABI (the
//! fmi3* functions the rlib exports), with a logger that records every message.

use std::ffi::{CStr, CString, c_char};
use std::sync::{LazyLock, Mutex};

use spine_ejection::fmi2::interface::GUID;
use spine_ejection::fmi3::*;
use spine_ejection::interface::description::LOG_CATEGORIES;

/// One message received by the logger.
#[derive(Debug, Clone)]
pub struct Message {
    pub status: fmi3Status,
    pub category: String,
    pub text: String,
}

/// What the logger records; its address is the instanceEnvironment.
#[derive(Default)]
pub struct Recorder {
    pub messages: Mutex<Vec<Message>>,
    /// Set when a call arrived with a NULL category or message.
    pub violations: Mutex<Vec<String>>,
}

impl Recorder {
    /// The instanceEnvironment that makes [`record`] record here.
    pub fn environment(&self) -> fmi3InstanceEnvironment {
        self as *const Recorder as fmi3InstanceEnvironment
    }

    /// The text of the error messages.
    pub fn errors(&self) -> Vec<String> {
        let messages = self.messages.lock().unwrap();
        messages
            .iter()
            .filter(|m| m.status == fmi3Error)
            .map(|m| m.text.clone())
            .collect()
    }
}

/// The fmi3LogMessageCallback; `environment` is a [`Recorder`].
pub unsafe extern "C" fn record(
    environment: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let recorder = unsafe { &*(environment as *const Recorder) };
    let text = |p: *const c_char, what: &str| {
        if p.is_null() {
            let mut violations = recorder.violations.lock().unwrap();
            violations.push(format!("{what} is NULL"));
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let message = Message {
        status,
        category: text(category, "category"),
        text: text(message, "message"),
    };
    recorder.messages.lock().unwrap().push(message);
}

/// The FMU's instantiationToken.
pub static TOKEN: LazyLock<CString> = LazyLock::new(|| CString::new(GUID).unwrap());

/// The arguments of an instantiation; [`Instantiation::default`] is a valid one.
#[derive(Clone)]
pub struct Instantiation<'a> {
    pub name: &'a CStr,
    pub model_exchange: bool,
    /// NULL when None.
    pub token: Option<&'a CStr>,
    pub resources: Option<&'a CStr>,
    pub logging_on: bool,
    /// Co-Simulation only.
    pub event_mode_used: bool,
    /// Co-Simulation only: the value references passed as requiredIntermediateVariables.
    pub required_intermediate: &'a [fmi3ValueReference],
}

impl Default for Instantiation<'_> {
    fn default() -> Self {
        Instantiation {
            name: c"spine3",
            model_exchange: false,
            token: Some(&TOKEN),
            resources: None,
            logging_on: false,
            event_mode_used: false,
            required_intermediate: &[],
        }
    }
}

/// fmi3InstantiateModelExchange or fmi3InstantiateCoSimulation with `args`, logging to
/// `recorder`.
pub fn instantiate(args: &Instantiation, recorder: &Recorder) -> fmi3Instance {
    let token = args.token.map_or(std::ptr::null(), |t| t.as_ptr());
    let resources = args.resources.map_or(std::ptr::null(), |r| r.as_ptr());
    let required = if args.required_intermediate.is_empty() {
        std::ptr::null()
    } else {
        args.required_intermediate.as_ptr()
    };
    unsafe {
        if args.model_exchange {
            fmi3InstantiateModelExchange(
                args.name.as_ptr(),
                token,
                resources,
                false,
                args.logging_on,
                recorder.environment(),
                Some(record),
            )
        } else {
            fmi3InstantiateCoSimulation(
                args.name.as_ptr(),
                token,
                resources,
                false,
                args.logging_on,
                args.event_mode_used,
                false,
                required,
                args.required_intermediate.len(),
                recorder.environment(),
                Some(record),
                None,
            )
        }
    }
}

/// An FMI 3.0 instance through the C ABI; freed on drop.
pub struct Fmu3 {
    pub instance: fmi3Instance,
    pub recorder: Box<Recorder>,
    pub model_exchange: bool,
}

// The instance is used from one thread at a time, which is what FMI allows.
unsafe impl Send for Fmu3 {}

impl Fmu3 {
    /// The instance, or None and the recorder that heard why not.
    pub fn try_new(args: &Instantiation) -> Result<Fmu3, Box<Recorder>> {
        let recorder = Box::<Recorder>::default();
        let instance = instantiate(args, &recorder);
        if instance.is_null() {
            return Err(recorder);
        }
        Ok(Fmu3 {
            instance,
            recorder,
            model_exchange: args.model_exchange,
        })
    }

    /// A Co-Simulation (or Model Exchange) instance with valid arguments.
    pub fn new(model_exchange: bool) -> Fmu3 {
        Self::try_new(&Instantiation {
            model_exchange,
            ..Instantiation::default()
        })
        .unwrap_or_else(|r| panic!("instantiation fails: {:?}", r.messages.lock().unwrap()))
    }

    /// fmi3FreeInstance now (instead of on drop).
    pub fn free(mut self) {
        unsafe { fmi3FreeInstance(self.instance) };
        // fmi3FreeInstance(NULL) on drop is a no-op.
        self.instance = std::ptr::null_mut();
    }

    pub fn messages(&self) -> Vec<Message> {
        self.recorder.messages.lock().unwrap().clone()
    }

    pub fn clear_messages(&self) {
        self.recorder.messages.lock().unwrap().clear();
    }

    /// The text of the error messages since the last clear.
    pub fn errors(&self) -> Vec<String> {
        self.recorder.errors()
    }

    pub fn enter_init(&self, start: f64, stop: Option<f64>) -> fmi3Status {
        unsafe {
            fmi3EnterInitializationMode(
                self.instance,
                false,
                0.0,
                start,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn exit_init(&self) -> fmi3Status {
        unsafe { fmi3ExitInitializationMode(self.instance) }
    }

    /// Enters and exits initialization mode at t = 0, asserting success.
    pub fn initialize(&self) {
        assert_eq!(self.enter_init(0.0, None), fmi3OK, "{:?}", self.errors());
        assert_eq!(self.exit_init(), fmi3OK, "{:?}", self.errors());
    }

    pub fn get(&self, vrs: &[fmi3ValueReference]) -> Vec<f64> {
        let mut values = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            fmi3GetFloat64(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
                values.len(),
            )
        };
        assert_eq!(s, fmi3OK, "{:?}", self.errors());
        values
    }

    pub fn set(&self, vr: fmi3ValueReference, value: f64) -> fmi3Status {
        unsafe { fmi3SetFloat64(self.instance, &vr, 1, &value, 1) }
    }

    /// fmi3DoStep: the status and lastSuccessfulTime; none of the event flags may be set.
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, f64) {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe {
            fmi3DoStep(
                self.instance,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if s <= fmi3Discard {
            assert!(!(event || terminate || early), "fmi3DoStep raised a flag");
            assert!(last.is_finite(), "lastSuccessfulTime {last}");
        }
        (s, last)
    }

    /// Asserts every message so far came with a category the FMU declares, and no NULL string.
    pub fn assert_messages_well_formed(&self) {
        let violations = self.recorder.violations.lock().unwrap();
        assert!(violations.is_empty(), "{violations:?}");
        for m in self.messages() {
            assert!(
                LOG_CATEGORIES.iter().any(|(c, _)| *c == m.category),
                "{m:?}"
            );
        }
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.instance) };
    }
}
