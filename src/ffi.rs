//! What the FMI 2.0 and FMI 3.0 front ends share at the C boundary: the [`Handle`] an importer
//! holds (the instance with the state only the boundary needs: its magic number and its live FMU
//! states), running a call with panics caught (and kept off stderr) and its failure logged,
//! checked slices and strings, and the FMU-state functions. With `crate::fmi2` and
//! `crate::fmi3` the only `unsafe` code of the crate.

use std::cell::Cell;
use std::collections::HashSet;
use std::ffi::{CStr, c_void};
use std::panic::{AssertUnwindSafe, UnwindSafe};
use std::sync::Once;

use crate::interface::logger::CATEGORY_ERROR;
use crate::interface::phase::Call;
use crate::interface::{CallError, CallResult, Instance, LogSink, Snapshot, Status};

thread_local! {
    /// Whether this thread is inside an exported function, where a panic is caught and logged
    /// through the importer's callback: then nothing may be printed on the importer's stderr.
    static INSIDE_FMI_CALL: Cell<bool> = const { Cell::new(false) };
}

/// `f` with panics caught, and kept off stderr. The panic hook is process-wide: the one installed
/// here stays silent inside exported functions only and hands every other panic to the hook it
/// replaced (the shipped cdylib has its own copy of std, so that is only its own).
pub(crate) fn catch_unwind<R>(f: impl FnOnce() -> R + UnwindSafe) -> std::thread::Result<R> {
    static QUIET_HOOK: Once = Once::new();
    QUIET_HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !INSIDE_FMI_CALL.with(Cell::get) {
                previous(info);
            }
        }));
    });
    let outer = INSIDE_FMI_CALL.with(|inside| inside.replace(true));
    let result = std::panic::catch_unwind(f);
    INSIDE_FMI_CALL.with(|inside| inside.set(outer));
    result
}

/// The text of a caught panic.
fn panic_text(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_default()
}

/// What a call run under [`catch_unwind`] gave: its value, or why it failed (a caught panic is
/// an internal error).
#[inline]
pub(crate) fn caught<T, E: Into<CallError>>(
    result: std::thread::Result<Result<T, E>>,
) -> Result<T, CallError> {
    match result {
        Ok(outcome) => outcome.map_err(Into::into),
        Err(panic) => Err(CallError::Internal(panic_text(&*panic))),
    }
}

/// An exported FMI function that runs `body` on its instance through [`call`]: the instance
/// handle checked, panics caught, a failure logged and the status converted to the front end's C
/// code. Each front end binds its types once, in a one-line `on_instance!` of its own:
/// `$version` (as "FMI 2.0"), the `LogSink`, the C status type and the function converting a
/// [`Status`] to it. The signature stays written out at each use (tests/fmi_signatures.rs pins
/// it against the official header).
macro_rules! on_instance {
    ($version:literal, $sink:ty, $status:ty, $status_code:path;
     $(#[$doc:meta])* fn $name:ident($c:ident: $handle:ty $(, $arg:ident: $ty:ty)* $(,)?)
        |$inst:ident| $body:block) => {
        $(#[$doc])*
        /// # Safety
        #[doc = concat!($version, " contract: `", stringify!($c), "` from the front end's \
            instantiate function and not freed; each pointer NULL or valid for the element \
            count given with it.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($c: $handle $(, $arg: $ty)*) -> $status {
            let body = |$inst: &mut $crate::ffi::Handle<$sink>|
                -> $crate::interface::CallResult { $body };
            // SAFETY: the handle is as the contract above says (`call` checks NULL and the
            // magic number before using it); the body's own `unsafe` blocks use the other
            // pointers within it.
            $status_code(unsafe { $crate::ffi::call::<$sink>($c, stringify!($name), body) })
        }
    };
}
pub(crate) use on_instance;

/// What an importer's instance pointer points to: the [`Instance`] and the state only the C
/// boundary needs, the magic number that recognises the handle and the FMU states handed out.
/// It dereferences to the instance, so an exported function's body calls the interface on it.
pub(crate) struct Handle<S> {
    /// [`LogSink::MAGIC`] of the front end while the handle is live, 0 once freed.
    magic: u64,
    /// The FMU states handed out by Get FMU state / Deserialize FMU state and not yet freed:
    /// addresses of `Box<Snapshot>`s, so that a pointer from the importer is used only if it is
    /// one of them.
    states: HashSet<usize>,
    instance: Instance<S>,
}

impl<S> std::ops::Deref for Handle<S> {
    type Target = Instance<S>;
    fn deref(&self) -> &Instance<S> {
        &self.instance
    }
}

impl<S> std::ops::DerefMut for Handle<S> {
    fn deref_mut(&mut self) -> &mut Instance<S> {
        &mut self.instance
    }
}

/// The handle behind `c`, if it is one of ours (of this front end).
///
/// # Safety
/// `c` must be NULL or a pointer returned by [`into_handle`] and not yet freed.
pub(crate) unsafe fn handle<'a, S: LogSink>(c: *mut c_void) -> Option<&'a mut Handle<S>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the caller's contract, a non-NULL `c` came from Box::into_raw in
    // `into_handle`; the magic number catches the commonest misuse (a foreign pointer, or an
    // instance of the other FMI version).
    let handle = unsafe { &mut *(c as *mut Handle<S>) };
    (handle.magic == S::MAGIC).then_some(handle)
}

/// The handle an importer holds for `instance`.
pub(crate) fn into_handle<S: LogSink>(instance: Instance<S>) -> *mut c_void {
    let handle = Handle {
        magic: S::MAGIC,
        states: HashSet::new(),
        instance,
    };
    Box::into_raw(Box::new(handle)) as *mut c_void
}

/// Frees the instance behind `c` and the FMU states it handed out.
///
/// # Safety
/// As for [`handle`]; `c` is not used afterwards.
pub(crate) unsafe fn free_instance<S: LogSink>(c: *mut c_void) {
    // SAFETY: this function's contract on `c` is the one `handle` requires.
    let Some(inst) = (unsafe { handle::<S>(c) }) else {
        return;
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        for &state in &inst.states {
            // SAFETY: every address in `states` came from Box::into_raw of a Snapshot.
            drop(unsafe { Box::from_raw(state as *mut Snapshot) });
        }
        inst.states.clear();
        inst.magic = 0;
        // SAFETY: `c` came from Box::into_raw in `into_handle`.
        drop(unsafe { Box::from_raw(c as *mut Handle<S>) });
    }));
}

/// Runs `f` on the instance with panics caught; a failure is logged, naming `function`, and puts
/// the instance in the state FMI prescribes after an error.
///
/// # Safety
/// As for [`handle`].
pub(crate) unsafe fn call<S: LogSink>(
    c: *mut c_void,
    function: &str,
    f: impl FnOnce(&mut Handle<S>) -> CallResult,
) -> Status {
    // SAFETY: this function's contract on `c` is the one `handle` requires.
    let Some(inst) = (unsafe { handle::<S>(c) }) else {
        return Status::Error;
    };
    let message = match caught(catch_unwind(AssertUnwindSafe(|| f(&mut *inst)))) {
        Ok(status) => return status,
        Err(error) => error.logged(function),
    };
    // The state first, the message last: the logger may re-enter, or even free the instance.
    inst.phase = Instance::<S>::phase_after_error();
    // The first error is kept, so that a call refused later can name it.
    if inst.failure.is_none() {
        inst.failure = Some(message.clone());
    }
    inst.logger.log(Status::Error, CATEGORY_ERROR, &message);
    Status::Error
}

/// The `n` elements at `p`; an empty slice when `n` is 0 (whatever `p`), an error when `p` is
/// NULL otherwise.
///
/// # Safety
/// A non-NULL `p` must point to `n` valid elements.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with {n} elements"));
    }
    // SAFETY: `p` is non-NULL (checked above) and, by the caller's contract, points to `n` valid
    // elements; `n` > 0 here.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// As for [`slice`], for writing.
pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL with {n} elements"));
    }
    // SAFETY: `p` is non-NULL (checked above) and, by the caller's contract, valid for writing
    // `n` elements that nothing else borrows during the call; `n` > 0 here.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// # Safety
/// A non-NULL `p` must be a NUL-terminated string.
pub(crate) unsafe fn string<'a>(p: *const i8, what: &str) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: `p` is non-NULL (checked above) and, by the caller's contract, NUL-terminated.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(Some)
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

/// Writes a value through an out-pointer, refusing NULL.
///
/// # Safety
/// A non-NULL `p` must be valid for writing.
pub(crate) unsafe fn write<T>(p: *mut T, value: T, what: &str) -> Result<(), String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: `p` is non-NULL (checked above) and, by the caller's contract, valid for writing.
    unsafe { *p = value };
    Ok(())
}

/// Get FMU state: the instance's snapshot stored in `*slot`.
///
/// # Safety
/// `slot` is NULL or valid for reads and writes.
pub(crate) unsafe fn get_state<S: LogSink>(
    inst: &mut Handle<S>,
    slot: *mut *mut c_void,
) -> CallResult {
    inst.require(Call::Any)?;
    let snapshot = inst.snapshot();
    // SAFETY: this function's contract on `slot` is the one `store_state` requires.
    unsafe { store_state(inst, slot, snapshot) }
}

/// Set FMU state: the instance restored from its live state `state`.
pub(crate) fn set_state<S: LogSink>(inst: &mut Handle<S>, state: *mut c_void) -> CallResult {
    inst.require(Call::Any)?;
    let snapshot = state_of(inst, state)?.clone();
    inst.restore(&snapshot)
}

/// Serialized FMU state size: the byte count of `state`'s serialised form, written to `*size`.
///
/// # Safety
/// `size` is NULL or valid for writing.
pub(crate) unsafe fn serialized_state_size<S: LogSink>(
    inst: &Handle<S>,
    state: *mut c_void,
    size: *mut usize,
) -> CallResult {
    inst.require(Call::Any)?;
    let n = state_of(inst, state)?.serialize().len();
    // SAFETY: `size` is NULL or valid for writing by this function's contract; `write` checks NULL.
    unsafe { write(size, n, "size") }?;
    Ok(Status::Ok)
}

/// A snapshot stored in `*slot`, over the state already there if it is one of ours, else in a
/// new allocation.
///
/// # Safety
/// `slot` is NULL or valid for reads and writes.
unsafe fn store_state<S: LogSink>(
    inst: &mut Handle<S>,
    slot: *mut *mut c_void,
    snapshot: Snapshot,
) -> CallResult {
    if slot.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: `slot` is non-NULL (checked above) and valid for reads by the caller's contract.
    let existing = unsafe { *slot };
    if !existing.is_null() {
        if !inst.states.contains(&(existing as usize)) {
            return Err("*FMUstate is neither NULL nor a state of this instance".into());
        }
        // SAFETY: a live state of ours is a Box<Snapshot>.
        unsafe { *(existing as *mut Snapshot) = snapshot };
        return Ok(Status::Ok);
    }
    let p = Box::into_raw(Box::new(snapshot));
    inst.states.insert(p as usize);
    // SAFETY: `slot` is non-NULL (checked above) and valid for writes by the caller's contract.
    unsafe { *slot = p as *mut c_void };
    Ok(Status::Ok)
}

/// The live state `state` of `inst`.
fn state_of<'a, S>(inst: &Handle<S>, state: *mut c_void) -> Result<&'a Snapshot, String> {
    if state.is_null() {
        return Err("FMUstate is NULL".into());
    }
    if !inst.states.contains(&(state as usize)) {
        return Err("FMUstate is not a live state of this instance".into());
    }
    // SAFETY: a live state of ours is a Box<Snapshot>, freed only by `free_state` or
    // `free_instance`, which remove it from `states` first.
    Ok(unsafe { &*(state as *const Snapshot) })
}

/// Free FMU state: `*slot` freed and set to NULL (nothing to do when it is NULL).
///
/// # Safety
/// `slot` is NULL or valid for reads and writes.
pub(crate) unsafe fn free_state<S: LogSink>(
    inst: &mut Handle<S>,
    slot: *mut *mut c_void,
) -> CallResult {
    inst.require(Call::Any)?;
    if slot.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: `slot` is non-NULL (checked above) and valid for reads by the caller's contract.
    let state = unsafe { *slot };
    if state.is_null() {
        return Ok(Status::Ok);
    }
    if !inst.states.remove(&(state as usize)) {
        return Err("*FMUstate is not a live state of this instance".into());
    }
    // SAFETY: a live state of ours is a Box<Snapshot>, now removed from `states`.
    drop(unsafe { Box::from_raw(state as *mut Snapshot) });
    // SAFETY: `slot` is non-NULL (checked above) and valid for writes by the caller's contract.
    unsafe { *slot = std::ptr::null_mut() };
    Ok(Status::Ok)
}

/// Serialize FMU state into exactly `size` bytes at `out`.
///
/// # Safety
/// `out` is NULL or holds `size` bytes.
pub(crate) unsafe fn serialize_state<S: LogSink>(
    inst: &Handle<S>,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> CallResult {
    inst.require(Call::Any)?;
    let bytes = state_of(inst, state)?.serialize();
    if size != bytes.len() {
        return Err(format!(
            "size is {size}, the state needs {} bytes (the serialized state size)",
            bytes.len()
        )
        .into());
    }
    // SAFETY: `out` is NULL or holds `size` bytes by the caller's contract; `slice_mut` refuses
    // NULL unless `size` is 0.
    let out = unsafe { slice_mut(out, size, "serializedState") }?;
    out.copy_from_slice(&bytes);
    Ok(Status::Ok)
}

/// Deserialize FMU state from `size` bytes at `bytes` into `*slot`.
///
/// # Safety
/// `bytes` is NULL or holds `size` bytes; `slot` as for [`store_state`].
pub(crate) unsafe fn deserialize_state<S: LogSink>(
    inst: &mut Handle<S>,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> CallResult {
    inst.require(Call::Any)?;
    if slot.is_null() {
        return Err("FMUstate is NULL".into());
    }
    // SAFETY: `bytes` is NULL or holds `size` bytes by the caller's contract; `slice` refuses
    // NULL unless `size` is 0.
    let bytes = unsafe { slice(bytes, size, "serializedState") }?;
    let snapshot = Snapshot::deserialize(bytes)?;
    // SAFETY: `slot` is non-NULL (checked above) and, by this function's contract, valid for
    // reads and writes, as `store_state` requires.
    unsafe { store_state(inst, slot, snapshot) }
}
