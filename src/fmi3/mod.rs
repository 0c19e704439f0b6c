//! The FMI 3.0 front end of the `SpineEjection` FMU (Co-Simulation and Model Exchange): every
//! function of fmi3Functions.h, exported from the same library as the FMI 2.0 ones. Each checks
//! its pointers, turns them into slices and makes one call of the version-neutral
//! [`crate::interface`] layer, so both versions share one behaviour: the same variables (plus
//! FMI 3.0's `time`), ranges, state machine, errors and FMU-state format.

#![allow(non_snake_case, non_upper_case_globals)]

pub mod types;

use std::ffi::{CStr, c_char};
use std::path::PathBuf;

use crate::ffi::{self, slice, slice_mut, write};
use crate::interface::description::NUMBER_OF_EVENT_INDICATORS;
use crate::interface::logger::{CATEGORY_ERROR, c_string};
use crate::interface::phase::Call;
use crate::interface::variables::{Kind, STATE_COUNT, TIME, lookup};
use crate::interface::{CallResult, FmiVersion, Instance, InterfaceType, LogSink, Status};
pub use types::*;

/// The `<ModelExchange>` flags of fmi3/modelDescription.xml after modelIdentifier: what this
/// front end implements.
pub const MODEL_EXCHANGE_CAPABILITIES: &[(&str, &str)] = &[
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "true"),
    ("providesAdjointDerivatives", "true"),
    ("needsCompletedIntegratorStep", "true"),
    ("providesEvaluateDiscreteStates", "false"),
];

/// The `<CoSimulation>` flags of fmi3/modelDescription.xml after modelIdentifier.
pub const CO_SIMULATION_CAPABILITIES: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "true"),
    ("providesAdjointDerivatives", "true"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("maxOutputDerivativeOrder", "1"),
    ("providesIntermediateUpdate", "false"),
    ("canReturnEarlyAfterIntermediateUpdate", "false"),
    ("hasEventMode", "false"),
    ("providesEvaluateDiscreteStates", "false"),
];

/// The importer's log callback and environment.
#[derive(Clone, Copy)]
pub struct Fmi3Logger {
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
}

impl LogSink for Fmi3Logger {
    const MAGIC: u64 = 0x5350_494e_4546_4d33;
    const VERSION: FmiVersion = FmiVersion::Fmi3;

    fn emit(&self, _instance_name: &CStr, status: Status, category: &str, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        let (category, message) = (c_string(category), c_string(message));
        // SAFETY: the importer gave a callback with the fmi3LogMessageCallback signature; both
        // strings are NUL-terminated and live across the call.
        unsafe {
            callback(
                self.environment,
                status_code(status),
                category.as_ptr(),
                message.as_ptr(),
            )
        };
    }
}

type Fmi3Instance = ffi::Handle<Fmi3Logger>;

fn status_code(status: Status) -> fmi3Status {
    match status {
        Status::Ok => fmi3OK,
        Status::Warning => fmi3Warning,
        Status::Discard => fmi3Discard,
        Status::Error => fmi3Error,
        Status::Fatal => fmi3Fatal,
    }
}

/// An exported function on an instance: [`ffi::on_instance`] with this front end's types.
macro_rules! on_instance {
    ($($item:tt)*) => {
        ffi::on_instance! { "FMI 3.0", Fmi3Logger, fmi3Status, status_code; $($item)* }
    };
}

/// Every variable is a scalar, so FMI 3.0's value count must equal the reference count.
fn scalars(n_references: usize, n_values: usize) -> Result<(), String> {
    if n_references == n_values {
        Ok(())
    } else {
        Err(format!(
            "nValues is {n_values} for {n_references} value references; every variable is a \
             scalar"
        ))
    }
}

/// A call on a type the FMU has no variable of: fine for no value reference, else refused.
fn none_of_type(type_name: &str, vrs: &[u32]) -> CallResult {
    match vrs.first().map(|&vr| (vr, lookup(vr))) {
        None => Ok(Status::Ok),
        Some((vr, Some(b))) => Err(format!(
            "value reference {vr} is {} of type {:?}, not {type_name}",
            b.variable.name, b.variable.kind
        )
        .into()),
        Some((vr, None)) if vr == TIME.value_reference => {
            Err(format!("value reference {vr} is time, a Float64, not {type_name}").into())
        }
        Some((vr, None)) => Err(format!(
            "unknown value reference {vr} (this FMU has no {type_name} variables)"
        )
        .into()),
    }
}

// ------------------------------------------------------------------------------------------
// Inquire version, logging

#[unsafe(no_mangle)]
/// fmi3GetVersion: the FMI version of the headers, `"3.0"`.
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

on_instance! {
    fn fmi3SetDebugLogging(
        instance: fmi3Instance,
        loggingOn: fmi3Boolean,
        nCategories: usize,
        categories: *const fmi3String,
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
        inst.set_debug_logging(loggingOn, names)
    }
}

// ------------------------------------------------------------------------------------------
// Creation and destruction

/// Creates an instance of `interface`, or logs why not and returns NULL.
///
/// # Safety
/// Strings NUL-terminated or NULL.
#[allow(clippy::too_many_arguments)] // the instantiate functions' own arguments, passed on
unsafe fn instantiate(
    function: &str,
    interface: InterfaceType,
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    sink: Fmi3Logger,
    check: impl FnOnce() -> Result<(), String>,
) -> fmi3Instance {
    let result = ffi::catch_unwind(std::panic::AssertUnwindSafe(|| {
        check()?;
        // SAFETY: `instanceName` is NULL or a NUL-terminated string by the FMI contract, and
        // `ffi::string` checks NULL before reading it.
        let name = unsafe { ffi::string(instanceName, "instanceName") }?;
        let name = name.ok_or("instanceName is NULL")?;
        // SAFETY: `instantiationToken` is NULL or a NUL-terminated string by the FMI contract, and
        // `ffi::string` checks NULL before reading it.
        let token = unsafe { ffi::string(instantiationToken, "instantiationToken") }?
            .ok_or("instantiationToken is NULL")?;
        // FMI 3.0 passes a directory path; the FMU reads no resources, so an unusable one is
        // only warned about.
        // SAFETY: `resourcePath` is NULL or a NUL-terminated string by the FMI contract, and
        // `ffi::string` checks NULL before reading it.
        let resources = match unsafe { ffi::string(resourcePath, "resourcePath") } {
            Ok(path) => Ok(path.filter(|p| !p.is_empty()).map(PathBuf::from)),
            Err(e) => Err(format!("{e}; ignored")),
        };
        let mut instance = Instance::new(name, interface, token, resources, sink, loggingOn)?;
        instance.declare_time_variable(&TIME);
        Ok::<_, String>(instance)
    }));
    let error = match ffi::caught(result) {
        Ok(instance) => return ffi::into_handle(instance),
        Err(error) => error,
    };
    let name = c_string("");
    sink.emit(
        &name,
        Status::Error,
        CATEGORY_ERROR,
        &error.logged(function),
    );
    std::ptr::null_mut()
}

/// # Safety
/// FMI 3.0 contract: strings NUL-terminated or NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let sink = Fmi3Logger {
        callback: logMessage,
        environment: instanceEnvironment,
    };
    // SAFETY: the strings are NULL or NUL-terminated by the FMI contract of this function,
    // which is the contract `instantiate` requires.
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            InterfaceType::ModelExchange,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            sink,
            || Ok(()),
        )
    }
}

/// # Safety
/// FMI 3.0 contract: strings NUL-terminated or NULL, `requiredIntermediateVariables` holding
/// `nRequiredIntermediateVariables` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let sink = Fmi3Logger {
        callback: logMessage,
        environment: instanceEnvironment,
    };
    let check = || {
        if eventModeUsed {
            return Err(
                "eventModeUsed is true, but the FMU declares hasEventMode=\"false\"".into(),
            );
        }
        if nRequiredIntermediateVariables != 0 {
            return Err(
                "the FMU provides no intermediate update, so no intermediate variables \
                        can be required"
                    .into(),
            );
        }
        Ok(())
    };
    // SAFETY: the strings are NULL or NUL-terminated by the FMI contract of this function,
    // which is the contract `instantiate` requires.
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            InterfaceType::CoSimulation,
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            sink,
            check,
        )
    }
}

/// Scheduled Execution is not provided: always NULL, with the reason logged.
///
/// # Safety
/// FMI 3.0 contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let sink = Fmi3Logger {
        callback: logMessage,
        environment: instanceEnvironment,
    };
    sink.emit(
        &c_string(""),
        Status::Error,
        CATEGORY_ERROR,
        "fmi3InstantiateScheduledExecution: the FMU does not provide Scheduled Execution",
    );
    std::ptr::null_mut()
}

/// # Safety
/// FMI 3.0 contract: `instance` from an fmi3Instantiate function, not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: by the FMI contract `instance` is NULL or from an fmi3Instantiate function and
    // not used afterwards; `free_instance` checks NULL and the magic number before freeing it.
    unsafe { ffi::free_instance::<Fmi3Logger>(instance) }
}

// ------------------------------------------------------------------------------------------
// Initialization, termination, reset

on_instance! {
    fn fmi3EnterInitializationMode(
        instance: fmi3Instance,
        toleranceDefined: fmi3Boolean,
        tolerance: fmi3Float64,
        startTime: fmi3Float64,
        stopTimeDefined: fmi3Boolean,
        stopTime: fmi3Float64,
    ) |inst| {
        let setup = inst.setup_experiment(
            toleranceDefined.then_some(tolerance),
            startTime,
            stopTimeDefined.then_some(stopTime),
        )?;
        let entered = inst.enter_initialization_mode()?;
        // A warning about the experiment outlives the successful entry.
        Ok(if setup == Status::Warning { setup } else { entered })
    }
}

on_instance! { fn fmi3ExitInitializationMode(instance: fmi3Instance) |inst| { inst.exit_initialization_mode() } }
on_instance! { fn fmi3EnterEventMode(instance: fmi3Instance) |inst| { inst.enter_event_mode() } }
on_instance! { fn fmi3Terminate(instance: fmi3Instance) |inst| { inst.terminate() } }
on_instance! { fn fmi3Reset(instance: fmi3Instance) |inst| { inst.reset() } }

// ------------------------------------------------------------------------------------------
// Getting and setting values

/// The getter and setter of a type the FMU has variables of: scalars only, so the value count
/// must equal the reference count; `$get` and `$set` are the instance's methods for the type.
macro_rules! scalar_get_set {
    ($(#[$doc:meta])* $get_fn:ident, $set_fn:ident, $ty:ty, $get:expr, $set:expr) => {
        on_instance! {
            $(#[$doc])*
            fn $get_fn(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut $ty,
                nValues: usize,
            ) |inst| {
                scalars(nValueReferences, nValues)?;
                // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the
                // FMI contract, and `slice` refuses NULL unless `nValueReferences` is 0.
                let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
                // SAFETY: `values` is NULL or writable for `nValues` elements by the FMI contract,
                // and `slice_mut` refuses NULL unless `nValues` is 0.
                $get(inst, vrs, unsafe { slice_mut(values, nValues, "values") }?)
            }
        }
        on_instance! {
            fn $set_fn(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const $ty,
                nValues: usize,
            ) |inst| {
                scalars(nValueReferences, nValues)?;
                // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the
                // FMI contract, and `slice` refuses NULL unless `nValueReferences` is 0.
                let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
                // SAFETY: `values` is NULL or holds `nValues` elements by the FMI contract, and
                // `slice` refuses NULL unless `nValues` is 0.
                $set(inst, vrs, unsafe { slice(values, nValues, "values") }?)
            }
        }
    };
}

scalar_get_set!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    fmi3Float64,
    |inst: &mut Fmi3Instance, vrs, values| inst.get_real(vrs, values),
    |inst: &mut Fmi3Instance, vrs, values| inst.set_real(vrs, values)
);
scalar_get_set!(
    /// Enumerations (the solver) are read and written as Int64 in FMI 3.0.
    fmi3GetInt64,
    fmi3SetInt64,
    fmi3Int64,
    |inst: &mut Fmi3Instance, vrs, values| inst.get_integer(vrs, values, &[Kind::Enumeration]),
    |inst: &mut Fmi3Instance, vrs, values| inst.set_integer(vrs, values, &[Kind::Enumeration])
);
// Booleans are read and written as bytes, never as a Rust `bool` in the importer's memory: a
// `bool` holding anything but 0 or 1 is undefined behaviour, and a C importer's array (or a
// `uint8_t` buffer passed for it) may hold any byte. Any non-zero byte is true, as FMI 2.0 reads a
// non-zero `int`; the FMU writes 0 or 1 only. (`fmi3Boolean` stays `bool` in the signatures, as
// bindgen writes the header's type; only the elements behind the pointers are read as bytes.)
on_instance! {
    fn fmi3GetBoolean(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *mut fmi3Boolean,
        nValues: usize,
    ) |inst| {
        scalars(nValueReferences, nValues)?;
        // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the FMI
        // contract, and `slice` refuses NULL unless `nValueReferences` is 0.
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        // SAFETY: `values` is NULL or writable for `nValues` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nValues` is 0.
        let bytes = unsafe { slice_mut(values.cast::<u8>(), nValues, "values") }?;
        inst.get_boolean(vrs, bytes)
    }
}
on_instance! {
    fn fmi3SetBoolean(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        values: *const fmi3Boolean,
        nValues: usize,
    ) |inst| {
        scalars(nValueReferences, nValues)?;
        // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the FMI
        // contract, and `slice` refuses NULL unless `nValueReferences` is 0.
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        // SAFETY: `values` is NULL or holds `nValues` elements by the FMI contract, and `slice`
        // refuses NULL unless `nValues` is 0.
        let bytes = unsafe { slice(values.cast::<u8>(), nValues, "values") }?;
        inst.set_boolean(vrs, bytes)
    }
}

/// The getter and setter of a type the FMU has no variable of; the setter is allowed where
/// `$set_call` says (the discrete types not in Continuous-Time Mode, FMI 3.0 section 3.2.1).
macro_rules! no_variables_of_type {
    ($get:ident, $set:ident, $ty:ty, $set_call:expr) => {
        on_instance! {
            fn $get(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut $ty,
                nValues: usize,
            ) |inst| {
                inst.require(Call::GetValues)?;
                // SAFETY: `values` is NULL or writable for `nValues` elements by the FMI contract,
                // and `slice_mut` refuses NULL unless `nValues` is 0.
                unsafe { slice_mut(values, nValues, "values") }?;
                // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the
                // FMI contract, and `slice` refuses NULL unless `nValueReferences` is 0.
                let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
                none_of_type(stringify!($ty), vrs)
            }
        }
        on_instance! {
            fn $set(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const $ty,
                nValues: usize,
            ) |inst| {
                inst.require($set_call)?;
                // SAFETY: `values` is NULL or holds `nValues` elements by the FMI contract, and
                // `slice` refuses NULL unless `nValues` is 0.
                unsafe { slice(values, nValues, "values") }?;
                // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the
                // FMI contract, and `slice` refuses NULL unless `nValueReferences` is 0.
                let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
                none_of_type(stringify!($ty), vrs)
            }
        }
    };
}

no_variables_of_type!(
    fmi3GetFloat32,
    fmi3SetFloat32,
    fmi3Float32,
    Call::SetContinuousValues
);
no_variables_of_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, Call::SetDiscreteValues);
no_variables_of_type!(
    fmi3GetUInt8,
    fmi3SetUInt8,
    fmi3UInt8,
    Call::SetDiscreteValues
);
no_variables_of_type!(
    fmi3GetInt16,
    fmi3SetInt16,
    fmi3Int16,
    Call::SetDiscreteValues
);
no_variables_of_type!(
    fmi3GetUInt16,
    fmi3SetUInt16,
    fmi3UInt16,
    Call::SetDiscreteValues
);
no_variables_of_type!(
    fmi3GetInt32,
    fmi3SetInt32,
    fmi3Int32,
    Call::SetDiscreteValues
);
no_variables_of_type!(
    fmi3GetUInt32,
    fmi3SetUInt32,
    fmi3UInt32,
    Call::SetDiscreteValues
);
no_variables_of_type!(
    fmi3GetUInt64,
    fmi3SetUInt64,
    fmi3UInt64,
    Call::SetDiscreteValues
);
no_variables_of_type!(
    fmi3GetString,
    fmi3SetString,
    fmi3String,
    Call::SetDiscreteValues
);

on_instance! {
    fn fmi3GetBinary(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        _valueSizes: *mut usize,
        _values: *mut fmi3Binary,
        _nValues: usize,
    ) |inst| {
        inst.require(Call::GetValues)?;
        // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the FMI
        // contract, and `slice` refuses NULL unless `nValueReferences` is 0.
        none_of_type("fmi3Binary", unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?)
    }
}

on_instance! {
    fn fmi3SetBinary(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        _valueSizes: *const usize,
        _values: *const fmi3Binary,
        _nValues: usize,
    ) |inst| {
        inst.require(Call::SetDiscreteValues)?;
        // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the FMI
        // contract, and `slice` refuses NULL unless `nValueReferences` is 0.
        none_of_type("fmi3Binary", unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?)
    }
}

on_instance! {
    /// The FMU has no clocks, so no call is allowed in any state (not even one without value
    /// references).
    fn fmi3GetClock(
        instance: fmi3Instance,
        _valueReferences: *const fmi3ValueReference,
        _nValueReferences: usize,
        _values: *mut fmi3Clock,
    ) |inst| {
        inst.require(Call::Any)?;
        Err("the FMU has no clocks".into())
    }
}

on_instance! {
    /// As fmi3GetClock.
    fn fmi3SetClock(
        instance: fmi3Instance,
        _valueReferences: *const fmi3ValueReference,
        _nValueReferences: usize,
        _values: *const fmi3Clock,
    ) |inst| {
        inst.require(Call::Any)?;
        Err("the FMU has no clocks".into())
    }
}

// ------------------------------------------------------------------------------------------
// Variable dependencies: declared in the model description; not offered at run time

on_instance! {
    fn fmi3GetNumberOfVariableDependencies(
        instance: fmi3Instance,
        _valueReference: fmi3ValueReference,
        _nDependencies: *mut usize,
    ) |inst| {
        inst.require(Call::Any)?;
        Err("not provided: the dependencies are declared in the model description's \
             ModelStructure".into())
    }
}

on_instance! {
    fn fmi3GetVariableDependencies(
        instance: fmi3Instance,
        _dependent: fmi3ValueReference,
        _elementIndicesOfDependent: *mut usize,
        _independents: *mut fmi3ValueReference,
        _elementIndicesOfIndependents: *mut usize,
        _dependencyKinds: *mut fmi3DependencyKind,
        _nDependencies: usize,
    ) |inst| {
        inst.require(Call::Any)?;
        Err("not provided: the dependencies are declared in the model description's \
             ModelStructure".into())
    }
}

// ------------------------------------------------------------------------------------------
// FMU state

on_instance! {
    fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) |inst| {
        // SAFETY: `FMUState` is NULL or valid for reads and writes by the FMI contract; `get_state`
        // checks NULL and only dereferences `*FMUState` as a state found in this instance's live
        // set.
        unsafe { ffi::get_state(inst, FMUState) }
    }
}

on_instance! {
    fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) |inst| {
        ffi::set_state(inst, FMUState)
    }
}

on_instance! {
    fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) |inst| {
        // SAFETY: `FMUState` is NULL or valid for reads and writes by the FMI contract;
        // `free_state` checks NULL and only dereferences `*FMUState` as a state found in this
        // instance's live set.
        unsafe { ffi::free_state(inst, FMUState) }
    }
}

on_instance! {
    fn fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize)
    |inst| {
        // SAFETY: `size` is NULL or valid for writing by the FMI contract, and `write` refuses
        // NULL; `FMUState` is used only once found in this instance's live set.
        unsafe { ffi::serialized_state_size(inst, FMUState, size) }
    }
}

on_instance! {
    fn fmi3SerializeFMUState(
        instance: fmi3Instance,
        FMUState: fmi3FMUState,
        serializedState: *mut fmi3Byte,
        size: usize,
    ) |inst| {
        // SAFETY: `serializedState` is NULL or holds `size` bytes by the FMI contract, and
        // `slice_mut` refuses NULL; `FMUState` is used only once found in this instance's live set.
        unsafe { ffi::serialize_state(inst, FMUState, serializedState, size) }
    }
}

on_instance! {
    fn fmi3DeserializeFMUState(
        instance: fmi3Instance,
        serializedState: *const fmi3Byte,
        size: usize,
        FMUState: *mut fmi3FMUState,
    ) |inst| {
        // SAFETY: `serializedState` is NULL or holds `size` bytes and `FMUState` is NULL or valid
        // for reads and writes, by the FMI contract; both are checked for NULL before use.
        unsafe { ffi::deserialize_state(inst, serializedState, size, FMUState) }
    }
}

// ------------------------------------------------------------------------------------------
// Directional and adjoint derivatives

on_instance! {
    fn fmi3GetDirectionalDerivative(
        instance: fmi3Instance,
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    ) |inst| {
        scalars(nKnowns, nSeed)?;
        scalars(nUnknowns, nSensitivity)?;
        // SAFETY: `unknowns` is NULL or holds `nUnknowns` elements by the FMI contract, and
        // `slice` refuses NULL unless `nUnknowns` is 0.
        let unknowns = unsafe { slice(unknowns, nUnknowns, "unknowns") }?;
        // SAFETY: `knowns` is NULL or holds `nKnowns` elements by the FMI contract, and `slice`
        // refuses NULL unless `nKnowns` is 0.
        let knowns = unsafe { slice(knowns, nKnowns, "knowns") }?;
        // SAFETY: `seed` is NULL or holds `nSeed` elements by the FMI contract, and `slice`
        // refuses NULL unless `nSeed` is 0.
        let seed = unsafe { slice(seed, nSeed, "seed") }?;
        // SAFETY: `sensitivity` is NULL or writable for `nSensitivity` elements by the FMI
        // contract, and `slice_mut` refuses NULL unless `nSensitivity` is 0.
        let out = unsafe { slice_mut(sensitivity, nSensitivity, "sensitivity") }?;
        inst.directional_derivative(unknowns, knowns, seed, out)
    }
}

on_instance! {
    fn fmi3GetAdjointDerivative(
        instance: fmi3Instance,
        unknowns: *const fmi3ValueReference,
        nUnknowns: usize,
        knowns: *const fmi3ValueReference,
        nKnowns: usize,
        seed: *const fmi3Float64,
        nSeed: usize,
        sensitivity: *mut fmi3Float64,
        nSensitivity: usize,
    ) |inst| {
        scalars(nUnknowns, nSeed)?;
        scalars(nKnowns, nSensitivity)?;
        // SAFETY: `unknowns` is NULL or holds `nUnknowns` elements by the FMI contract, and
        // `slice` refuses NULL unless `nUnknowns` is 0.
        let unknowns = unsafe { slice(unknowns, nUnknowns, "unknowns") }?;
        // SAFETY: `knowns` is NULL or holds `nKnowns` elements by the FMI contract, and `slice`
        // refuses NULL unless `nKnowns` is 0.
        let knowns = unsafe { slice(knowns, nKnowns, "knowns") }?;
        // SAFETY: `seed` is NULL or holds `nSeed` elements by the FMI contract, and `slice`
        // refuses NULL unless `nSeed` is 0.
        let seed = unsafe { slice(seed, nSeed, "seed") }?;
        // SAFETY: `sensitivity` is NULL or writable for `nSensitivity` elements by the FMI
        // contract, and `slice_mut` refuses NULL unless `nSensitivity` is 0.
        let out = unsafe { slice_mut(sensitivity, nSensitivity, "sensitivity") }?;
        inst.adjoint_derivative(unknowns, knowns, seed, out)
    }
}

// ------------------------------------------------------------------------------------------
// Configuration mode, clocks, discrete states: the FMU has no structural parameters, no clocks
// and no events

/// A function of a capability the FMU does not declare.
macro_rules! not_provided {
    ($name:ident($($arg:ident: $ty:ty),*), $why:literal) => {
        on_instance! {
            fn $name(instance: fmi3Instance $(, $arg: $ty)*) |inst| {
                inst.require(Call::Any)?;
                Err($why.into())
            }
        }
    };
}

not_provided!(
    fmi3EnterConfigurationMode(),
    "the FMU has no structural parameters"
);
not_provided!(
    fmi3ExitConfigurationMode(),
    "the FMU has no structural parameters"
);
not_provided!(
    fmi3GetIntervalDecimal(_vr: *const fmi3ValueReference, _n: usize, _intervals: *mut fmi3Float64,
        _qualifiers: *mut fmi3IntervalQualifier),
    "the FMU has no clocks"
);
not_provided!(
    fmi3GetIntervalFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64,
        _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier),
    "the FMU has no clocks"
);
not_provided!(
    fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _shifts: *mut fmi3Float64),
    "the FMU has no clocks"
);
not_provided!(
    fmi3GetShiftFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64,
        _resolutions: *mut fmi3UInt64),
    "the FMU has no clocks"
);
not_provided!(
    fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference, _n: usize, _intervals: *const fmi3Float64),
    "the FMU has no clocks"
);
not_provided!(
    fmi3SetIntervalFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64,
        _resolutions: *const fmi3UInt64),
    "the FMU has no clocks"
);
not_provided!(
    fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _shifts: *const fmi3Float64),
    "the FMU has no clocks"
);
not_provided!(
    fmi3SetShiftFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64,
        _resolutions: *const fmi3UInt64),
    "the FMU has no clocks"
);
not_provided!(
    fmi3EvaluateDiscreteStates(),
    "the FMU has no discrete states"
);
not_provided!(
    fmi3ActivateModelPartition(_clockReference: fmi3ValueReference, _activationTime: fmi3Float64),
    "the FMU does not provide Scheduled Execution"
);

on_instance! {
    /// Event iteration: the contact cushion's regime moves to where the motion goes (the
    /// interface's `new_discrete_states`); no continuous state changes and no time event is due.
    fn fmi3UpdateDiscreteStates(
        instance: fmi3Instance,
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    ) |inst| {
        let (status, needed) = inst.new_discrete_states()?;
        // SAFETY: each out-pointer is NULL or valid for writing one value by the FMI contract,
        // and `write` refuses NULL (the first NULL one ends the call with an error).
        unsafe {
            write(discreteStatesNeedUpdate, needed, "discreteStatesNeedUpdate")?;
            write(terminateSimulation, false, "terminateSimulation")?;
            write(nominalsOfContinuousStatesChanged, false, "nominalsOfContinuousStatesChanged")?;
            write(valuesOfContinuousStatesChanged, false, "valuesOfContinuousStatesChanged")?;
            write(nextEventTimeDefined, false, "nextEventTimeDefined")?;
            write(nextEventTime, 0.0, "nextEventTime")?;
        }
        Ok(status)
    }
}

// ------------------------------------------------------------------------------------------
// Model Exchange

on_instance! { fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) |inst| { inst.enter_continuous_time_mode() } }

on_instance! {
    fn fmi3CompletedIntegratorStep(
        instance: fmi3Instance,
        _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
    ) |inst| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return Err("enterEventMode or terminateSimulation is NULL".into());
        }
        let (status, event, terminate) = inst.completed_integrator_step()?;
        // SAFETY: both out-pointers were checked non-NULL above, and by the FMI contract each is
        // valid for writing one Boolean.
        unsafe { write(enterEventMode, event, "enterEventMode") }?;
        // SAFETY: as for `enterEventMode`: checked non-NULL above, valid by the FMI contract.
        unsafe { write(terminateSimulation, terminate, "terminateSimulation") }?;
        Ok(status)
    }
}

on_instance! { fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) |inst| { inst.set_time(time) } }

on_instance! {
    fn fmi3SetContinuousStates(
        instance: fmi3Instance,
        continuousStates: *const fmi3Float64,
        nContinuousStates: usize,
    ) |inst| {
        // SAFETY: `continuousStates` is NULL or holds `nContinuousStates` elements by the FMI
        // contract, and `slice` refuses NULL unless `nContinuousStates` is 0.
        inst.set_continuous_states(unsafe { slice(continuousStates, nContinuousStates, "continuousStates") }?)
    }
}

on_instance! {
    fn fmi3GetContinuousStateDerivatives(
        instance: fmi3Instance,
        derivatives: *mut fmi3Float64,
        nContinuousStates: usize,
    ) |inst| {
        // SAFETY: `derivatives` is NULL or writable for `nContinuousStates` elements by the FMI
        // contract, and `slice_mut` refuses NULL unless `nContinuousStates` is 0.
        inst.get_derivatives(unsafe { slice_mut(derivatives, nContinuousStates, "derivatives") }?)
    }
}

on_instance! {
    fn fmi3GetEventIndicators(
        instance: fmi3Instance,
        eventIndicators: *mut fmi3Float64,
        nEventIndicators: usize,
    ) |inst| {
        // SAFETY: `eventIndicators` is NULL or writable for `nEventIndicators` elements by the FMI
        // contract, and `slice_mut` refuses NULL unless `nEventIndicators` is 0.
        inst.get_event_indicators(unsafe { slice_mut(eventIndicators, nEventIndicators, "eventIndicators") }?)
    }
}

on_instance! {
    fn fmi3GetContinuousStates(
        instance: fmi3Instance,
        continuousStates: *mut fmi3Float64,
        nContinuousStates: usize,
    ) |inst| {
        // SAFETY: `continuousStates` is NULL or writable for `nContinuousStates` elements by the
        // FMI contract, and `slice_mut` refuses NULL unless `nContinuousStates` is 0.
        inst.get_continuous_states(unsafe { slice_mut(continuousStates, nContinuousStates, "continuousStates") }?)
    }
}

on_instance! {
    fn fmi3GetNominalsOfContinuousStates(
        instance: fmi3Instance,
        nominals: *mut fmi3Float64,
        nContinuousStates: usize,
    ) |inst| {
        // SAFETY: `nominals` is NULL or writable for `nContinuousStates` elements by the FMI
        // contract, and `slice_mut` refuses NULL unless `nContinuousStates` is 0.
        inst.get_nominals(unsafe { slice_mut(nominals, nContinuousStates, "nominals") }?)
    }
}

on_instance! {
    fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut usize) |inst| {
        inst.require_interface(true)?;
        inst.require(Call::GetCounts)?;
        // SAFETY: `nEventIndicators` is NULL or valid for writing one size_t by the FMI contract,
        // and `write` refuses NULL.
        unsafe { write(nEventIndicators, NUMBER_OF_EVENT_INDICATORS, "nEventIndicators") }?;
        Ok(Status::Ok)
    }
}

on_instance! {
    fn fmi3GetNumberOfContinuousStates(instance: fmi3Instance, nContinuousStates: *mut usize) |inst| {
        inst.require_interface(true)?;
        inst.require(Call::GetCounts)?;
        // SAFETY: `nContinuousStates` is NULL or valid for writing one size_t by the FMI contract,
        // and `write` refuses NULL.
        unsafe { write(nContinuousStates, STATE_COUNT, "nContinuousStates") }?;
        Ok(Status::Ok)
    }
}

// ------------------------------------------------------------------------------------------
// Co-Simulation

on_instance! {
    /// Only reachable from Event Mode, which this FMU does not use (hasEventMode="false").
    fn fmi3EnterStepMode(instance: fmi3Instance) |inst| {
        inst.require_interface(false)?;
        inst.require(Call::EnterStepMode)?;
        Ok(Status::Ok)
    }
}

on_instance! {
    fn fmi3GetOutputDerivatives(
        instance: fmi3Instance,
        valueReferences: *const fmi3ValueReference,
        nValueReferences: usize,
        orders: *const fmi3Int32,
        values: *mut fmi3Float64,
        nValues: usize,
    ) |inst| {
        scalars(nValueReferences, nValues)?;
        // SAFETY: `valueReferences` is NULL or holds `nValueReferences` elements by the FMI
        // contract, and `slice` refuses NULL unless `nValueReferences` is 0.
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        // SAFETY: `orders` is NULL or holds `nValueReferences` elements by the FMI contract, and
        // `slice` refuses NULL unless `nValueReferences` is 0.
        let orders = unsafe { slice(orders, nValueReferences, "orders") }?;
        // SAFETY: `values` is NULL or writable for `nValues` elements by the FMI contract, and
        // `slice_mut` refuses NULL unless `nValues` is 0.
        inst.output_derivatives(vrs, orders, unsafe { slice_mut(values, nValues, "values") }?)
    }
}

on_instance! {
    fn fmi3DoStep(
        instance: fmi3Instance,
        currentCommunicationPoint: fmi3Float64,
        communicationStepSize: fmi3Float64,
        _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        eventHandlingNeeded: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        earlyReturn: *mut fmi3Boolean,
        lastSuccessfulTime: *mut fmi3Float64,
    ) |inst| {
        if eventHandlingNeeded.is_null()
            || terminateSimulation.is_null()
            || earlyReturn.is_null()
            || lastSuccessfulTime.is_null()
        {
            return Err("an output argument is NULL".into());
        }
        let status = inst.do_step(currentCommunicationPoint, communicationStepSize)?;
        // SAFETY: the four out-pointers were checked non-NULL above, and by the FMI contract each
        // is valid for writing one value.
        unsafe {
            write(eventHandlingNeeded, false, "eventHandlingNeeded")?;
            write(terminateSimulation, false, "terminateSimulation")?;
            write(earlyReturn, false, "earlyReturn")?;
            write(lastSuccessfulTime, inst.last_successful_time(), "lastSuccessfulTime")?;
        }
        Ok(status)
    }
}
