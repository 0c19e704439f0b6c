//! The exported FMI 2.0 C functions: every function of fmi2Functions.h, Co-Simulation and Model
//! Exchange (an importer may load every symbol). Each one checks its pointers and makes one call
//! of the instance through [`ffi::call`], which catches panics and logs a failure through the
//! importer's logger; a function of one interface called on an instance of the other is refused
//! with a reason.

#![allow(non_snake_case, non_upper_case_globals)]

use std::ffi::{CStr, c_char};
use std::path::PathBuf;

use super::types::*;
use crate::ffi::{self, slice, slice_mut, write};
use crate::interface::logger::{CATEGORY_ERROR, c_string};
use crate::interface::phase::Call;
use crate::interface::variables::{Kind, lookup};
use crate::interface::{CallResult, FmiVersion, Instance, InterfaceType, LogSink, Status};

/// The importer's callbacks: messages go to its logger with a `"%s"` format.
#[derive(Clone, Copy)]
pub struct Fmi2Logger(fmi2CallbackFunctions);

impl LogSink for Fmi2Logger {
    const MAGIC: u64 = 0x5350_494e_4546_4d32;
    const VERSION: FmiVersion = FmiVersion::Fmi2;

    fn emit(&self, instance_name: &CStr, status: Status, category: &str, message: &str) {
        let Some(logger) = self.0.logger else {
            return;
        };
        let (category, message) = (c_string(category), c_string(message));
        // SAFETY: the importer promised a logger with the fmi2CallbackLogger signature; every
        // pointer passed is a valid NUL-terminated string living across the call, and the
        // format "%s" consumes exactly the one string argument given.
        unsafe {
            logger(
                self.0.componentEnvironment,
                instance_name.as_ptr(),
                status_code(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

type Fmi2Instance = ffi::Handle<Fmi2Logger>;

fn status_code(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2OK,
        Status::Warning => fmi2Warning,
        Status::Discard => fmi2Discard,
        Status::Error => fmi2Error,
        Status::Fatal => fmi2Fatal,
    }
}

/// An exported function on an instance: [`ffi::on_instance`] with this front end's types.
macro_rules! on_instance {
    ($($item:tt)*) => {
        ffi::on_instance! { "FMI 2.0", Fmi2Logger, fmi2Status, status_code; $($item)* }
    };
}

// ------------------------------------------------------------------------------------------
// Inquire platform and version, logging

#[unsafe(no_mangle)]
/// fmi2GetTypesPlatform: the types platform the FMU was built for, `"default"`.
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
/// fmi2GetVersion: the FMI version of the headers, `"2.0"`.
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

on_instance! {
    fn fmi2SetDebugLogging(
        c: fmi2Component,
        loggingOn: fmi2Boolean,
        nCategories: usize,
        categories: *const fmi2String,
    ) |inst| {
        inst.require(Call::Any)?;
        // SAFETY: `categories` is NULL or holds `nCategories` elements by the FMI contract, and
        // `slice` refuses NULL unless `nCategories` is 0.
        let pointers = unsafe { slice(categories, nCategories, "categories") }?;
        if let Some(k) = pointers.iter().position(|p| p.is_null()) {
            return Err(format!("category {k} is NULL").into());
        }
        // SAFETY: the loop above refused any NULL element, and by the FMI contract each non-NULL
        // category is a NUL-terminated string that outlives this call.
        let names = pointers.iter().map(|&p| unsafe { CStr::from_ptr(p) });
        inst.set_debug_logging(loggingOn != fmi2False, names)
    }
}

// ------------------------------------------------------------------------------------------
// Creation and destruction

/// The local path of an FMI resource URI (`file:///p`, `file:/p`, `file://localhost/p`,
/// percent-encoded), or `None` when it is not a `file:` URI or is malformed.
pub fn resource_path_from_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // An authority: empty or localhost only.
        let slash = after.find('/')?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let bytes = path.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            decoded.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(decoded).ok()?))
}

/// The resource directory an instance is given: a `file:` URI, or a warning when it is unusable.
fn resource_path(
    location: Option<Result<&str, std::str::Utf8Error>>,
) -> Result<Option<PathBuf>, String> {
    match location {
        None | Some(Ok("")) => Ok(None),
        Some(Err(_)) => Err("fmuResourceLocation is not valid UTF-8; ignored".into()),
        Some(Ok(uri)) => resource_path_from_uri(uri)
            .map(Some)
            .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" is not a file URI; ignored")),
    }
}

/// # Safety
/// FMI 2.0 contract: strings NUL-terminated or NULL, `functions` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: `functions` was checked non-NULL above, and by the FMI contract it points to a
    // valid fmi2CallbackFunctions, which is plain data (`Copy`) read once here.
    let sink = Fmi2Logger(unsafe { *functions });
    if sink.0.logger.is_none() {
        // Nowhere to say why: the spec requires a logger.
        return std::ptr::null_mut();
    }
    let result = ffi::catch_unwind(|| {
        // SAFETY: `instanceName` is NULL or a NUL-terminated string by the FMI contract, and
        // `ffi::string` checks NULL before reading it.
        let name = unsafe { ffi::string(instanceName, "instanceName") }?;
        let name = name.ok_or("instanceName is NULL")?;
        // SAFETY: `fmuGUID` is NULL or a NUL-terminated string by the FMI contract, and
        // `ffi::string` checks NULL before reading it.
        let guid = unsafe { ffi::string(fmuGUID, "fmuGUID") }?.ok_or("fmuGUID is NULL")?;
        let interface = match fmuType {
            fmi2ModelExchange => InterfaceType::ModelExchange,
            fmi2CoSimulation => InterfaceType::CoSimulation,
            other => {
                return Err(format!(
                    "fmuType {other} is neither fmi2ModelExchange nor fmi2CoSimulation"
                ));
            }
        };
        // The FMU reads no resources: a location that is not UTF-8 is only warned about.
        let location = (!fmuResourceLocation.is_null())
            // SAFETY: `then` runs this only when `fmuResourceLocation` is non-NULL, and by the FMI
            // contract a non-NULL location is a NUL-terminated string.
            .then(|| unsafe { CStr::from_ptr(fmuResourceLocation) }.to_str());
        // allocateMemory and freeMemory may be NULL: the FMU declares
        // canNotUseMemoryManagementFunctions="true" and never calls them.
        Instance::new(
            name,
            interface,
            guid,
            resource_path(location),
            sink,
            loggingOn != fmi2False,
        )
    });
    let error = match ffi::caught(result) {
        Ok(instance) => return ffi::into_handle(instance),
        Err(error) => error,
    };
    // SAFETY: `instanceName` is NULL or a NUL-terminated string by the FMI contract, and
    // `ffi::string` checks NULL; a name that is not UTF-8 is reported as empty.
    let name = unsafe { ffi::string(instanceName, "") }
        .ok()
        .flatten()
        .unwrap_or("");
    sink.emit(
        &c_string(name),
        Status::Error,
        CATEGORY_ERROR,
        &error.logged("fmi2Instantiate"),
    );
    std::ptr::null_mut()
}

/// # Safety
/// FMI 2.0 contract: `c` from fmi2Instantiate, not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: by the FMI contract `c` is NULL or from fmi2Instantiate and not used afterwards;
    // `free_instance` checks NULL and the magic number before freeing it.
    unsafe { ffi::free_instance::<Fmi2Logger>(c) }
}

// ------------------------------------------------------------------------------------------
// Initialization, termination, reset

on_instance! {
    fn fmi2SetupExperiment(
        c: fmi2Component,
        toleranceDefined: fmi2Boolean,
        tolerance: fmi2Real,
        startTime: fmi2Real,
        stopTimeDefined: fmi2Boolean,
        stopTime: fmi2Real,
    ) |inst| {
        inst.setup_experiment(
            (toleranceDefined != fmi2False).then_some(tolerance),
            startTime,
            (stopTimeDefined != fmi2False).then_some(stopTime),
        )
    }
}

on_instance! { fn fmi2EnterInitializationMode(c: fmi2Component) |inst| { inst.enter_initialization_mode() } }
on_instance! { fn fmi2ExitInitializationMode(c: fmi2Component) |inst| { inst.exit_initialization_mode() } }
on_instance! { fn fmi2Terminate(c: fmi2Component) |inst| { inst.terminate() } }
on_instance! { fn fmi2Reset(c: fmi2Component) |inst| { inst.reset() } }

// ------------------------------------------------------------------------------------------
// Getting and setting values

on_instance! {
    fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real)
    |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or writable for `nvr` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nvr` is 0.
        inst.get_real(vrs, unsafe { slice_mut(value, nvr, "value") }?)
    }
}

on_instance! {
    fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer)
    |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or writable for `nvr` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nvr` is 0.
        let values = unsafe { slice_mut(value, nvr, "value") }?;
        inst.get_integer(vrs, values, &[Kind::Integer, Kind::Enumeration])
    }
}

on_instance! {
    fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean)
    |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or writable for `nvr` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nvr` is 0.
        inst.get_boolean(vrs, unsafe { slice_mut(value, nvr, "value") }?)
    }
}

on_instance! {
    /// There are no String variables: any value reference is refused.
    fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String)
    |inst| {
        inst.require(Call::GetValues)?;
        // SAFETY: `value` is NULL or writable for `nvr` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nvr` is 0.
        unsafe { slice_mut(value, nvr, "value") }?;
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        no_string(unsafe { slice(vr, nvr, "vr") }?)
    }
}

fn no_string(vrs: &[u32]) -> CallResult {
    match vrs.first().map(|&vr| (vr, lookup(vr))) {
        None => Ok(Status::Ok),
        Some((vr, Some(b))) => Err(format!(
            "value reference {vr} is {} of type {:?}, not String",
            b.variable.name, b.variable.kind
        )
        .into()),
        Some((vr, None)) => {
            Err(format!("unknown value reference {vr} (this FMU has no String variables)").into())
        }
    }
}

on_instance! {
    fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real)
    |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or holds `nvr` elements by the FMI contract, and `slice`
        // refuses NULL unless `nvr` is 0.
        inst.set_real(vrs, unsafe { slice(value, nvr, "value") }?)
    }
}

on_instance! {
    fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer)
    |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or holds `nvr` elements by the FMI contract, and `slice`
        // refuses NULL unless `nvr` is 0.
        let values = unsafe { slice(value, nvr, "value") }?;
        inst.set_integer(vrs, values, &[Kind::Integer, Kind::Enumeration])
    }
}

on_instance! {
    fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean)
    |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or holds `nvr` elements by the FMI contract, and `slice`
        // refuses NULL unless `nvr` is 0.
        inst.set_boolean(vrs, unsafe { slice(value, nvr, "value") }?)
    }
}

on_instance! {
    fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String)
    |inst| {
        inst.require(Call::SetDiscreteValues)?;
        // SAFETY: `value` is NULL or holds `nvr` elements by the FMI contract, and `slice`
        // refuses NULL unless `nvr` is 0.
        unsafe { slice(value, nvr, "value") }?;
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        no_string(unsafe { slice(vr, nvr, "vr") }?)
    }
}

// ------------------------------------------------------------------------------------------
// FMU state

on_instance! {
    fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) |inst| {
        // SAFETY: `FMUstate` is NULL or valid for reads and writes by the FMI contract; `get_state`
        // checks NULL and only dereferences `*FMUstate` as a state found in this instance's live
        // set.
        unsafe { ffi::get_state(inst, FMUstate) }
    }
}

on_instance! {
    fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) |inst| {
        ffi::set_state(inst, FMUstate)
    }
}

on_instance! {
    fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) |inst| {
        // SAFETY: `FMUstate` is NULL or valid for reads and writes by the FMI contract;
        // `free_state` checks NULL and only dereferences `*FMUstate` as a state found in this
        // instance's live set.
        unsafe { ffi::free_state(inst, FMUstate) }
    }
}

on_instance! {
    fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize)
    |inst| {
        // SAFETY: `size` is NULL or valid for writing by the FMI contract, and `write` refuses
        // NULL; `FMUstate` is used only once found in this instance's live set.
        unsafe { ffi::serialized_state_size(inst, FMUstate, size) }
    }
}

on_instance! {
    fn fmi2SerializeFMUstate(
        c: fmi2Component,
        FMUstate: fmi2FMUstate,
        serializedState: *mut fmi2Byte,
        size: usize,
    ) |inst| {
        // SAFETY: `serializedState` is NULL or holds `size` bytes by the FMI contract (`fmi*Byte`
        // is a byte, so the cast keeps the length), and `slice_mut` refuses NULL; `FMUstate` is
        // used only once found in this instance's live set.
        unsafe { ffi::serialize_state(inst, FMUstate, serializedState as *mut u8, size) }
    }
}

on_instance! {
    fn fmi2DeSerializeFMUstate(
        c: fmi2Component,
        serializedState: *const fmi2Byte,
        size: usize,
        FMUstate: *mut fmi2FMUstate,
    ) |inst| {
        // SAFETY: `serializedState` is NULL or holds `size` bytes and `FMUstate` is NULL or valid
        // for reads and writes, by the FMI contract; both are checked for NULL before use.
        unsafe { ffi::deserialize_state(inst, serializedState as *const u8, size, FMUstate) }
    }
}

// ------------------------------------------------------------------------------------------
// Directional derivatives

on_instance! {
    fn fmi2GetDirectionalDerivative(
        c: fmi2Component,
        vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize,
        vKnown_ref: *const fmi2ValueReference,
        nKnown: usize,
        dvKnown: *const fmi2Real,
        dvUnknown: *mut fmi2Real,
    ) |inst| {
        // SAFETY: `vUnknown_ref` is NULL or holds `nUnknown` elements by the FMI contract, and
        // `slice` refuses NULL unless `nUnknown` is 0.
        let unknowns = unsafe { slice(vUnknown_ref, nUnknown, "vUnknown_ref") }?;
        // SAFETY: `vKnown_ref` is NULL or holds `nKnown` elements by the FMI contract, and
        // `slice` refuses NULL unless `nKnown` is 0.
        let knowns = unsafe { slice(vKnown_ref, nKnown, "vKnown_ref") }?;
        // SAFETY: `dvKnown` is NULL or holds `nKnown` elements by the FMI contract, and `slice`
        // refuses NULL unless `nKnown` is 0.
        let seed = unsafe { slice(dvKnown, nKnown, "dvKnown") }?;
        // SAFETY: `dvUnknown` is NULL or writable for `nUnknown` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nUnknown` is 0.
        let out = unsafe { slice_mut(dvUnknown, nUnknown, "dvUnknown") }?;
        inst.directional_derivative(unknowns, knowns, seed, out)
    }
}

// ------------------------------------------------------------------------------------------
// Co-Simulation

on_instance! {
    fn fmi2SetRealInputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *const fmi2Real,
    ) |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `order` is NULL or holds `nvr` elements by the FMI contract, and `slice`
        // refuses NULL unless `nvr` is 0.
        let orders = unsafe { slice(order, nvr, "order") }?;
        // SAFETY: `value` is NULL or holds `nvr` elements by the FMI contract, and `slice`
        // refuses NULL unless `nvr` is 0.
        inst.set_real_input_derivatives(vrs, orders, unsafe { slice(value, nvr, "value") }?)
    }
}

on_instance! {
    fn fmi2GetRealOutputDerivatives(
        c: fmi2Component,
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *mut fmi2Real,
    ) |inst| {
        // SAFETY: `vr` is NULL or holds `nvr` elements by the FMI contract, and `slice` refuses
        // NULL unless `nvr` is 0.
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `order` is NULL or holds `nvr` elements by the FMI contract, and `slice`
        // refuses NULL unless `nvr` is 0.
        let orders = unsafe { slice(order, nvr, "order") }?;
        // SAFETY: `value` is NULL or writable for `nvr` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nvr` is 0.
        inst.output_derivatives(vrs, orders, unsafe { slice_mut(value, nvr, "value") }?)
    }
}

on_instance! {
    fn fmi2DoStep(
        c: fmi2Component,
        currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real,
        _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    ) |inst| {
        inst.do_step(currentCommunicationPoint, communicationStepSize)
    }
}

on_instance! {
    fn fmi2CancelStep(c: fmi2Component) |inst| {
        inst.require_interface(false)?;
        Err("fmi2DoStep is synchronous: there is never a step in progress to cancel".into())
    }
}

/// The status functions: `value` gets what `f` gives, Discard when it gives nothing (there is
/// no asynchronous step whose status could be asked for).
fn status_of<T>(
    inst: &Fmi2Instance,
    value: *mut T,
    f: impl FnOnce(&Fmi2Instance) -> Option<T>,
) -> CallResult {
    inst.require_interface(false)?;
    inst.require(Call::GetStatus)?;
    if value.is_null() {
        return Err("value is NULL".into());
    }
    match f(inst) {
        Some(v) => {
            // SAFETY: `value` was checked non-NULL above, and by the FMI contract it is valid for
            // writing one value.
            unsafe { *value = v };
            Ok(Status::Ok)
        }
        None => Ok(Status::Discard),
    }
}

on_instance! {
    fn fmi2GetStatus(c: fmi2Component, _s: fmi2StatusKind, value: *mut fmi2Status) |inst| {
        status_of(inst, value, |_| None)
    }
}

on_instance! {
    fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) |inst| {
        status_of(inst, value, |inst| {
            (s == fmi2LastSuccessfulTime).then(|| inst.last_successful_time())
        })
    }
}

on_instance! {
    fn fmi2GetIntegerStatus(c: fmi2Component, _s: fmi2StatusKind, value: *mut fmi2Integer) |inst| {
        status_of(inst, value, |_| None)
    }
}

on_instance! {
    fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) |inst| {
        // The FMU never asks to end the simulation.
        status_of(inst, value, |_| (s == fmi2Terminated).then_some(fmi2False))
    }
}

on_instance! {
    fn fmi2GetStringStatus(c: fmi2Component, _s: fmi2StatusKind, value: *mut fmi2String) |inst| {
        status_of(inst, value, |_| None)
    }
}

// ------------------------------------------------------------------------------------------
// Model Exchange

on_instance! { fn fmi2EnterEventMode(c: fmi2Component) |inst| { inst.enter_event_mode() } }

on_instance! {
    /// There are no discrete states and no events.
    fn fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) |inst| {
        let (status, needed) = inst.new_discrete_states()?;
        let info = fmi2EventInfo {
            newDiscreteStatesNeeded: needed as fmi2Boolean,
            ..fmi2EventInfo::default()
        };
        // SAFETY: `fmi2eventInfo` is NULL or valid for writing one fmi2EventInfo by the FMI
        // contract, and `write` refuses NULL.
        unsafe { write(fmi2eventInfo, info, "fmi2eventInfo") }?;
        Ok(status)
    }
}

on_instance! { fn fmi2EnterContinuousTimeMode(c: fmi2Component) |inst| { inst.enter_continuous_time_mode() } }

on_instance! {
    fn fmi2CompletedIntegratorStep(
        c: fmi2Component,
        _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
        enterEventMode: *mut fmi2Boolean,
        terminateSimulation: *mut fmi2Boolean,
    ) |inst| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return Err("enterEventMode or terminateSimulation is NULL".into());
        }
        let (status, event, terminate) = inst.completed_integrator_step()?;
        // SAFETY: both out-pointers were checked non-NULL above, and by the FMI contract each is
        // valid for writing one Boolean.
        unsafe { write(enterEventMode, event as fmi2Boolean, "enterEventMode") }?;
        // SAFETY: as for `enterEventMode`: checked non-NULL above, valid by the FMI contract.
        unsafe { write(terminateSimulation, terminate as fmi2Boolean, "terminateSimulation") }?;
        Ok(status)
    }
}

on_instance! { fn fmi2SetTime(c: fmi2Component, time: fmi2Real) |inst| { inst.set_time(time) } }

on_instance! {
    fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) |inst| {
        // SAFETY: `x` is NULL or holds `nx` elements by the FMI contract, and `slice` refuses
        // NULL unless `nx` is 0.
        inst.set_continuous_states(unsafe { slice(x, nx, "x") }?)
    }
}

on_instance! {
    fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) |inst| {
        // SAFETY: `derivatives` is NULL or writable for `nx` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nx` is 0.
        inst.get_derivatives(unsafe { slice_mut(derivatives, nx, "derivatives") }?)
    }
}

on_instance! {
    fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) |inst| {
        // SAFETY: `eventIndicators` is NULL or writable for `ni` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `ni` is 0.
        inst.get_event_indicators(unsafe { slice_mut(eventIndicators, ni, "eventIndicators") }?)
    }
}

on_instance! {
    fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) |inst| {
        // SAFETY: `x` is NULL or writable for `nx` elements by the FMI contract, and `slice_mut`
        // refuses NULL unless `nx` is 0.
        inst.get_continuous_states(unsafe { slice_mut(x, nx, "x") }?)
    }
}

on_instance! {
    fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) |inst| {
        // SAFETY: `x_nominal` is NULL or writable for `nx` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nx` is 0.
        inst.get_nominals(unsafe { slice_mut(x_nominal, nx, "x_nominal") }?)
    }
}
