//! A seeded, bounded random-call-sequence fuzzer over the FMI 2.0 and FMI 3.0 C ABIs, each
//! checked against its standard's state table (tests/fmi_tables, which
//! tests/fmi_state_machine.rs checks cell by cell); the FMI 3.0 side is in fmi_fuzz/v3.rs.
//!
//! The fuzzer runs in a child process (this test binary again, `fuzz_child`), so that a crash
//! is reported as a failure with the seed instead of killing the test run, and so that anything
//! the library prints on stderr (a caught panic's message, for instance) is seen: the child's
//! stderr must stay empty. Every call runs under a watchdog: one that does not return within
//! `SPINE_FUZZ_CALL_SECONDS` (default 2 s; a hang detector, not a performance limit) fails.
//!
//! Budget: `SPINE_FUZZ_CALLS` calls (default 100000, a few seconds; half through each version)
//! from seed `SPINE_FUZZ_SEED` (ChaCha8, tests/fuzz_rng; decimal or 0x hex)
//! (default fixed); `SPINE_FUZZ_MAX_STEP` leaves out larger communication steps (to look past a
//! known hang).
//!
//! Soundness: every pointer handed to the FMU points to a buffer of at least the count passed
//! with it, or is NULL. Huge counts (2^30 and more) go only with NULL pointers; the FMU must
//! refuse them without allocating (tests/fmi_hostile.rs backs such counts with real, lazily
//! committed buffers). States passed back are always live states of the same
//! instance; no freed or foreign pointer is ever passed (the FMU could not tell them apart
//! without dereferencing, which the C contract rules out as the caller's fault).

// The FMI status constants keep their C names, also in patterns.
#![allow(non_upper_case_globals)]

mod fmi_support;
mod fmi_tables;
mod fuzz_rng;
#[path = "fmi_fuzz/v3.rs"]
mod v3;

use std::collections::BTreeMap;
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use fmi_support::*;
use fmi_tables::fmi2::Interface::*;
use fmi_tables::fmi2::State::*;
use fmi_tables::fmi2::{F, Interface, State, TABLE, allowed};
use fuzz_rng::Rng;
use spine_ejection::fmi2::interface::{Causality, GUID, Kind, STATE_COUNT, VARIABLES};
use spine_ejection::fmi2::*;
use spine_ejection::interface::description::LOG_CATEGORIES;

// ------------------------------------------------------------------------------------------
// Arguments

const HOSTILE_REALS: &[f64] = &[
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e308,
    -1e308,
    f64::MAX,
    1e-300,
    -1e-300,
    5e-324,
    0.0,
    -0.0,
    1e20,
    1e15,
    1e6,
    -1.0,
    1.0,
    192.0,
    1e100,
    1e-39,
];
const STEP_SIZES: &[f64] = &[
    1e-3,
    1e-4,
    5e-4,
    2.5e-3,
    0.01,
    0.1,
    1.0,
    10.0,
    1e3,
    1e6,
    1e17,
    1e20,
    1e-12,
    1e-300,
    5e-324,
    0.0,
    -1e-3,
    f64::NAN,
    f64::INFINITY,
];
const START_TIMES: &[f64] = &[
    0.0,
    1.0,
    -10.0,
    1e3,
    1.7e9,
    1e15,
    1e300,
    f64::NAN,
    f64::INFINITY,
];
/// Instance names: valid, empty, white space only, format directives, not UTF-8.
const INSTANCE_NAMES: &[&CStr] = &[
    c"fuzz",
    c"fuzz",
    c"two words",
    c"%s%s%n",
    c"",
    c" \t\n",
    c"fu\xffzz",
    c"fuzz",
];
/// Resource locations (FMI 2.0 URIs, FMI 3.0 paths): none read by the FMU.
const RESOURCES: &[Option<&CStr>] = &[
    None,
    None,
    Some(c""),
    Some(c"file:///tmp/resources"),
    Some(c"file:///tmp/with%20space/"),
    Some(c"http://example.invalid/resources"),
    Some(c"file:///tmp/\xff\xfe"),
    Some(c"not a uri"),
];
/// Counts no caller can back with memory: always passed with NULL pointers.
const HUGE_COUNTS: &[usize] = &[1 << 30, 1 << 34, 1 << 40, usize::MAX / 8, usize::MAX];

/// Argument choices: canonical valid ones (`valid`), or random hostile ones.
struct Gen {
    rng: Rng,
    valid: bool,
}

/// A count and, for each array argument, whether its pointer is NULL; non-NULL arrays are
/// allocated with exactly `n` elements (at least one, so the pointer is never dangling).
struct Shape {
    n: usize,
    null: Vec<bool>,
}

impl Shape {
    fn huge(&self) -> bool {
        self.n > 1 << 20
    }
}

impl Gen {
    fn real(&mut self) -> f64 {
        if self.rng.chance(0.5) {
            self.rng.pick(HOSTILE_REALS)
        } else {
            let e = self.rng.uniform(-8.0, 8.0);
            self.rng.uniform(-1.0, 1.0) * 10f64.powf(e)
        }
    }

    /// A random value reference: usually a declared one of any type, sometimes an unknown one.
    fn any_vr(&mut self) -> u32 {
        if self.rng.chance(0.85) {
            VARIABLES[self.rng.below(VARIABLES.len())].value_reference
        } else {
            self.rng
                .pick(&[VARIABLES.len() as u32 + 7, 5000, u32::MAX, 1 << 31])
        }
    }

    fn shape(&mut self, arrays: usize, natural: usize) -> Shape {
        let n;
        let mut null = vec![false; arrays];
        match self.rng.below(8) {
            0 => {
                n = 0;
                null.iter_mut().for_each(|p| *p = self.rng.chance(0.5));
            }
            1 => {
                n = self.rng.pick(HUGE_COUNTS);
                null.iter_mut().for_each(|p| *p = true);
            }
            2 => {
                n = 1 + self.rng.below(natural.max(1));
                let k = self.rng.below(arrays);
                null[k] = true;
            }
            _ => n = 1 + self.rng.below(natural.max(1)),
        }
        Shape { n, null }
    }
}

/// Arguments that both versions' functions take alike.
impl Gen {
    /// SetDebugLogging's loggingOn, nCategories and categories.
    fn debug_logging(&mut self) -> (bool, usize, Buf<*const c_char>) {
        let on = self.rng.chance(0.5);
        if self.valid {
            let names: Vec<*const c_char> = LOG_CATEGORIES
                .iter()
                .filter(|_| self.rng.chance(0.5))
                .map(|(n, _)| category(n).as_ptr())
                .collect();
            (on, names.len(), Buf::of(names))
        } else {
            let shape = self.shape(1, 5);
            let choices: [Option<&CStr>; 6] = [
                Some(c"logAll"),
                Some(c"logStatusError"),
                Some(c"logNonsense"),
                Some(c""),
                Some(c"log\xffAll"),
                None,
            ];
            let names = Buf::new(&shape, 0, || self.rng.pick(&choices));
            let ptrs: Vec<*const c_char> = names
                .data
                .iter()
                .map(|n| n.map_or(std::ptr::null(), |n| n.as_ptr()))
                .collect();
            let ptrs = Buf {
                data: ptrs,
                null: names.null,
            };
            (on, shape.n, ptrs)
        }
    }

    /// The experiment: toleranceDefined, tolerance, startTime, stopTime if defined, and the
    /// stopTime passed when it is not.
    fn experiment(&mut self) -> (bool, f64, f64, Option<f64>, f64) {
        let (start, stop) = if self.valid {
            let start = self.rng.pick(&[0.0, 0.0, 1.0, 100.0]);
            (start, self.rng.chance(0.3).then_some(start + 0.5))
        } else {
            let start = self.rng.pick(START_TIMES);
            let stop = self.rng.chance(0.5).then(|| {
                if self.rng.chance(0.5) {
                    start + self.rng.pick(STEP_SIZES)
                } else {
                    self.real()
                }
            });
            (start, stop)
        };
        *ARGUMENTS.lock().unwrap() = format!("startTime {start:e}, stopTime {stop:?}");
        let tolerance_defined = self.rng.chance(0.5);
        let tolerance = self.real();
        let undefined_stop = self.real();
        (
            tolerance_defined,
            tolerance,
            start,
            stop,
            stop.unwrap_or(undefined_stop),
        )
    }

    /// The value references of a getter of variables of `kind` (None: a type the FMU has no
    /// variable of), with the shape of the call.
    fn get_vrs(&mut self, kind: Option<Kind>) -> (Shape, Buf<u32>) {
        let shape = if self.valid {
            Shape {
                n: if kind.is_some() { 3 } else { 0 },
                null: vec![false, false],
            }
        } else {
            self.shape(2, 6)
        };
        // Enumerations are read with the Integer functions.
        let integer = |k: Kind| matches!(k, Kind::Integer | Kind::Enumeration);
        let valid_vrs = kind.map_or(Vec::new(), |k| {
            vrs_of(|v| v.kind == k || (integer(k) && integer(v.kind)))
        });
        let vrs = Buf::new(&shape, 0, || {
            if self.valid && !valid_vrs.is_empty() {
                self.rng.pick(&valid_vrs)
            } else {
                self.any_vr()
            }
        });
        (shape, vrs)
    }

    /// Like [`Self::get_vrs`], but valid value references only of `kind` itself (FMI 3.0 reads
    /// Integer and Enumeration variables with different functions).
    fn get_vrs_exactly(&mut self, kind: Kind) -> (Shape, Buf<u32>) {
        let (shape, mut vrs) = self.get_vrs(Some(kind));
        if self.valid {
            let valid_vrs = vrs_of(|v| v.kind == kind);
            vrs = Buf::new(&shape, 0, || self.rng.pick(&valid_vrs));
        }
        (shape, vrs)
    }

    /// SetReal / SetFloat64: value references, values and their count.
    fn set_reals(&mut self, settable: bool) -> (Buf<u32>, Buf<f64>, usize) {
        if self.valid {
            let mut vrs = vec![vr("seat_acceleration")];
            let mut values = vec![self.rng.uniform(-100.0, 100.0)];
            if settable && self.rng.chance(0.5) {
                let (p, start) = self.rng.pick(&parameters_real());
                vrs.push(p);
                values.push(clamp_to_range(p, start * self.rng.uniform(0.95, 1.05)));
            }
            let n = vrs.len();
            (Buf::of(vrs), Buf::of(values), n)
        } else {
            let shape = self.shape(2, 4);
            let vrs = Buf::new(&shape, 0, || self.any_vr());
            // Hostile values, or the edges of the variable's declared range: the bounds
            // (legal) and the next values outside them.
            let mut k = 0;
            let values = Buf::new(&shape, 1, || {
                let vr = vrs.data.get(k).copied();
                k += 1;
                match vr.and_then(range_of) {
                    Some((lo, hi)) if self.rng.chance(0.4) => self.rng.pick(&[
                        lo,
                        hi,
                        lo - lo.abs() * 1e-12 - f64::MIN_POSITIVE,
                        hi + hi.abs() * 1e-12,
                    ]),
                    _ => self.real(),
                }
            });
            (vrs, values, shape.n)
        }
    }

    /// SetInteger / SetInt64 on the solver (settable only before initialization).
    fn set_integers(&mut self, settable: bool) -> (Buf<u32>, Buf<i32>, usize) {
        if self.valid {
            let n = settable as usize;
            (
                Buf::of(vec![vr("solver")]),
                Buf::of(vec![self.rng.pick(&[1, 2])]),
                n,
            )
        } else {
            let shape = self.shape(2, 3);
            let vrs = Buf::new(&shape, 0, || self.any_vr());
            let values = Buf::new(&shape, 1, || {
                self.rng.pick(&[0, 1, 2, 3, -1, i32::MAX, i32::MIN])
            });
            (vrs, values, shape.n)
        }
    }

    /// SetBoolean on one Boolean parameter (the cushion, its separation or its bottoming;
    /// settable only before initialization); `hostile` are the values the version's Boolean
    /// type can hold.
    fn set_booleans<T: Copy>(
        &mut self,
        settable: bool,
        valid: [T; 2],
        hostile: &[T],
    ) -> (Buf<u32>, Buf<T>, usize) {
        if self.valid {
            let n = settable as usize;
            (
                Buf::of(vec![self.rng.pick(&parameters_boolean())]),
                Buf::of(vec![valid[self.rng.below(2)]]),
                n,
            )
        } else {
            let shape = self.shape(2, 3);
            let vrs = Buf::new(&shape, 0, || self.any_vr());
            let values = Buf::new(&shape, 1, || self.rng.pick(hostile));
            (vrs, values, shape.n)
        }
    }

    /// GetDirectionalDerivative: the shapes of the unknowns and the knowns, and the unknowns,
    /// knowns, seeds and results.
    #[allow(clippy::type_complexity)]
    fn directional(&mut self) -> (Shape, Shape, Buf<u32>, Buf<u32>, Buf<f64>, Buf<f64>) {
        let (su, sk) = if self.valid {
            let shape = |n| Shape {
                n,
                null: vec![false, false],
            };
            (shape(2), shape(1))
        } else {
            (self.shape(2, 4), self.shape(2, 4))
        };
        let valid_unknowns = [vr("Head_C1.compression"), vr("head_acceleration")];
        let mut k = 0;
        let unknowns = Buf::new(&su, 0, || {
            k += 1;
            if self.valid {
                valid_unknowns[k - 1]
            } else {
                self.any_vr()
            }
        });
        let knowns = Buf::new(&sk, 0, || {
            if self.valid {
                vr("seat_acceleration")
            } else {
                self.any_vr()
            }
        });
        // The seeds and the results share the shapes of their references.
        let seeds = Buf::new(&sk, 1, || if self.valid { 1.0 } else { self.real() });
        let results = Buf::new(&su, 1, || f64::NAN);
        (su, sk, unknowns, knowns, seeds, results)
    }

    /// SetTime: the FMU's time, a little ahead in Continuous-Time Mode, or a hostile time.
    fn time(&mut self, now: f64, continuous_time_mode: bool) -> f64 {
        if self.valid {
            let ahead = if continuous_time_mode {
                self.rng.pick(&[0.0, 1e-4, 1e-3])
            } else {
                0.0
            };
            now + ahead
        } else if self.rng.chance(0.5) {
            now + self.rng.pick(STEP_SIZES)
        } else {
            self.rng.pick(START_TIMES)
        }
    }

    /// SetContinuousStates: the shape and the states.
    fn continuous_states(&mut self) -> (Shape, Buf<f64>) {
        let shape = if self.valid {
            Shape {
                n: STATE_COUNT,
                null: vec![false],
            }
        } else {
            self.shape(1, STATE_COUNT + 2)
        };
        let x = Buf::new(&shape, 0, || {
            if self.valid {
                self.rng.uniform(-1e-3, 1e-3)
            } else if self.rng.chance(0.9) {
                self.rng.uniform(-1e-2, 1e-2)
            } else {
                self.real()
            }
        });
        (shape, x)
    }

    /// A getter of a vector of `natural` elements (states, derivatives, nominals, event
    /// indicators): the shape and the buffer.
    fn vector(&mut self, natural: usize) -> (Shape, Buf<f64>) {
        let shape = if self.valid || self.rng.chance(0.5) {
            Shape {
                n: natural,
                null: vec![false],
            }
        } else {
            self.shape(1, STATE_COUNT + 2)
        };
        let values = Buf::new(&shape, 0, || f64::NAN);
        (shape, values)
    }

    /// GetRealOutputDerivatives / GetOutputDerivatives: the shape, the value references, the
    /// orders and the results.
    fn output_derivatives(&mut self) -> (Shape, Buf<u32>, Buf<i32>, Buf<f64>) {
        let shape = if self.valid {
            Shape {
                n: 2,
                null: vec![false; 3],
            }
        } else {
            self.shape(3, 4)
        };
        let outputs = output_vrs();
        let vrs = Buf::new(&shape, 0, || {
            if self.valid || self.rng.chance(0.5) {
                self.rng.pick(&outputs)
            } else {
                self.any_vr()
            }
        });
        let orders = Buf::new(&shape, 1, || {
            if self.valid {
                1
            } else {
                self.rng.pick(&[1, 1, 2, 0, -1])
            }
        });
        let values = Buf::new(&shape, 2, || f64::NAN);
        (shape, vrs, orders, values)
    }

    /// DoStep: the communication point and the step size.
    fn step(&mut self, now: f64) -> (f64, f64) {
        let (t, h) = if self.valid {
            (now, self.rng.pick(&[1e-3, 1e-3, 5e-4, 2.5e-3, 0.01]))
        } else {
            let t = match self.rng.below(4) {
                0 => self.rng.pick(START_TIMES),
                1 => now + self.rng.pick(&[1e-9, -1e-9, 0.5, 1e-3]),
                _ => now,
            };
            let largest = env_number("SPINE_FUZZ_MAX_STEP", f64::INFINITY);
            let sizes: Vec<f64> = STEP_SIZES
                .iter()
                .copied()
                .filter(|h| h.is_nan() || *h <= largest)
                .collect();
            (t, self.rng.pick(&sizes))
        };
        *ARGUMENTS.lock().unwrap() = format!("t = {t:e}, h = {h:e}");
        (t, h)
    }
}

/// A buffer for a C array argument: NULL or `n` (at least 1) elements.
struct Buf<T> {
    data: Vec<T>,
    null: bool,
}

impl<T: Clone> Buf<T> {
    fn new(shape: &Shape, k: usize, fill: impl FnMut() -> T) -> Buf<T> {
        let null = shape.null[k];
        let len = if null || shape.huge() {
            0
        } else {
            shape.n.max(1)
        };
        let mut fill = fill;
        Buf {
            data: (0..len).map(|_| fill()).collect(),
            null,
        }
    }
    fn of(data: Vec<T>) -> Buf<T> {
        Buf { data, null: false }
    }
    /// The first `n` elements (what a call with count `n` wrote).
    fn written(&self, n: usize) -> &[T] {
        &self.data[..n.min(self.data.len())]
    }
    fn ptr(&self) -> *const T {
        if self.null || self.data.is_empty() {
            std::ptr::null()
        } else {
            self.data.as_ptr()
        }
    }
    fn mut_ptr(&mut self) -> *mut T {
        if self.null || self.data.is_empty() {
            std::ptr::null_mut()
        } else {
            self.data.as_mut_ptr()
        }
    }
}

fn vrs_of(pred: impl Fn(&spine_ejection::fmi2::interface::Variable) -> bool) -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| pred(v))
        .map(|v| v.value_reference)
        .collect()
}

// ------------------------------------------------------------------------------------------
// FMU states: the same six functions in both versions

/// A saved FMU state and what it was saved from (`S`: the version's state of the table).
#[derive(Clone, Copy)]
struct Saved<S> {
    state: S,
    time: f64,
    tainted: bool,
    /// Restoring it may be refused (FMI 2.0: a state saved in the Error state, where what is
    /// read is "for debugging only").
    refusable: bool,
}

/// One version's FMU-state functions (`B`: its byte type).
struct StateAbi<B> {
    get: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> u32,
    set: unsafe extern "C" fn(*mut c_void, *mut c_void) -> u32,
    free: unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> u32,
    size: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut usize) -> u32,
    serialize: unsafe extern "C" fn(*mut c_void, *mut c_void, *mut B, usize) -> u32,
    deserialize: unsafe extern "C" fn(*mut c_void, *const B, usize, *mut *mut c_void) -> u32,
}

/// The FMU states of a session: the live ones and the serialised ones, each with what it was
/// saved from.
struct States<S> {
    live: Vec<(*mut c_void, Saved<S>)>,
    blobs: Vec<(Vec<u8>, Saved<S>)>,
}

/// The result of one FMU-state call.
struct StateOutcome<S> {
    status: u32,
    /// What fmi*SetFMUState restored.
    restored: Option<Saved<S>>,
    /// A corrupted or foreign state blob that was accepted.
    accepted_bad_blob: bool,
    /// Valid arguments were asked for but could not be made (no live state, no blob), or the
    /// state used may be refused.
    no_valid_arguments: bool,
}

/// The FMU-state functions, in the order of [`StateAbi`]'s fields.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum StateCall {
    Get,
    Set,
    Free,
    Size,
    Serialize,
    Deserialize,
}

impl<S: Copy> States<S> {
    fn new() -> States<S> {
        States {
            live: Vec::new(),
            blobs: Vec::new(),
        }
    }

    /// `call` on instance `c`, which is now as `now` says.
    unsafe fn call<B>(
        &mut self,
        call: StateCall,
        c: *mut c_void,
        abi: &StateAbi<B>,
        g: &mut Gen,
        now: Saved<S>,
    ) -> StateOutcome<S> {
        let mut out = StateOutcome {
            status: 0,
            restored: None,
            accepted_bad_blob: false,
            no_valid_arguments: false,
        };
        out.status = unsafe {
            match call {
                StateCall::Get => self.get(c, abi, g, now),
                StateCall::Set => {
                    out.no_valid_arguments = self.live.is_empty();
                    if self.live.is_empty() || (!g.valid && g.rng.chance(0.3)) {
                        (abi.set)(c, std::ptr::null_mut())
                    } else {
                        let (state, saved) = self.live[g.rng.below(self.live.len())];
                        // A state saved after a hostile value was accepted may be refused.
                        out.no_valid_arguments |= saved.tainted || saved.refusable;
                        out.restored = Some(saved);
                        (abi.set)(c, state)
                    }
                }
                StateCall::Free => self.free(c, abi, g),
                StateCall::Size => {
                    out.no_valid_arguments = self.live.is_empty();
                    let state = self.some_live(g);
                    let mut size = 0usize;
                    let p = if !g.valid && g.rng.chance(0.3) {
                        std::ptr::null_mut()
                    } else {
                        &mut size as *mut usize
                    };
                    (abi.size)(c, state, p)
                }
                StateCall::Serialize => {
                    out.no_valid_arguments = self.live.is_empty();
                    self.serialize(c, abi, g)
                }
                StateCall::Deserialize => {
                    out.no_valid_arguments = self.blobs.is_empty();
                    let (s, bad, refusable) = self.deserialize(c, abi, g, now);
                    out.accepted_bad_blob = bad;
                    out.no_valid_arguments |= refusable;
                    s
                }
            }
        };
        out
    }

    /// Into a new slot, over a live state, or (hostile) through NULL.
    unsafe fn get<B>(
        &mut self,
        c: *mut c_void,
        abi: &StateAbi<B>,
        g: &mut Gen,
        now: Saved<S>,
    ) -> u32 {
        let over = !self.live.is_empty() && g.rng.chance(0.3);
        let k = if over {
            g.rng.below(self.live.len())
        } else {
            0
        };
        let mut slot = if over {
            self.live[k].0
        } else {
            std::ptr::null_mut()
        };
        let through_null = !g.valid && g.rng.chance(0.3);
        let p = if through_null {
            std::ptr::null_mut()
        } else {
            &mut slot as *mut *mut c_void
        };
        let s = unsafe { (abi.get)(c, p) };
        if s <= WARNING && !through_null {
            if over {
                self.live[k].1 = now;
            } else {
                self.live.push((slot, now));
            }
        }
        s
    }

    unsafe fn free<B>(&mut self, c: *mut c_void, abi: &StateAbi<B>, g: &mut Gen) -> u32 {
        if !g.valid && g.rng.chance(0.3) {
            unsafe { (abi.free)(c, std::ptr::null_mut()) }
        } else if self.live.is_empty() || g.rng.chance(0.2) {
            let mut none = std::ptr::null_mut();
            unsafe { (abi.free)(c, &mut none) }
        } else {
            let k = g.rng.below(self.live.len());
            let mut slot = self.live[k].0;
            let s = unsafe { (abi.free)(c, &mut slot) };
            if s <= WARNING {
                self.live.swap_remove(k);
            }
            s
        }
    }

    /// Frees every live state (at the end of a sequence).
    unsafe fn free_all<B>(&mut self, c: *mut c_void, abi: &StateAbi<B>) {
        for (state, _) in std::mem::take(&mut self.live) {
            let mut slot = state;
            unsafe { (abi.free)(c, &mut slot) };
        }
    }

    fn some_live(&self, g: &mut Gen) -> *mut c_void {
        if self.live.is_empty() || (!g.valid && g.rng.chance(0.2)) {
            std::ptr::null_mut()
        } else {
            self.live[g.rng.below(self.live.len())].0
        }
    }

    unsafe fn serialize<B>(&mut self, c: *mut c_void, abi: &StateAbi<B>, g: &mut Gen) -> u32 {
        let state = self.some_live(g);
        let mut size = 0usize;
        let s = unsafe { (abi.size)(c, state, &mut size) };
        if s > WARNING {
            // Refused (no live state): still ask with a buffer, which must be refused too.
            let mut buffer = [0u8; 16];
            return unsafe { (abi.serialize)(c, state, buffer.as_mut_ptr().cast(), buffer.len()) };
        }
        if size > 1 << 20 {
            return s;
        }
        // The right size, a smaller buffer passed with its own (smaller) size, or NULL.
        let (len, pass_null) = if g.valid {
            (size, false)
        } else {
            match g.rng.below(4) {
                0 => (size.saturating_sub(1 + g.rng.below(size.max(1))), false),
                1 => (size, true),
                _ => (size, false),
            }
        };
        let mut buffer = vec![0u8; len.max(1)];
        let p = if pass_null {
            std::ptr::null_mut()
        } else {
            buffer.as_mut_ptr()
        };
        let status = unsafe { (abi.serialize)(c, state, p.cast(), len) };
        if status == OK && !pass_null && len == size {
            let saved = self
                .live
                .iter()
                .find(|(p, _)| *p == state)
                .map(|(_, saved)| *saved);
            if let Some(saved) = saved {
                self.blobs.push((buffer, saved));
                if self.blobs.len() > 8 {
                    self.blobs.remove(0);
                }
            }
        }
        status
    }

    /// Returns the status, whether a blob that must be refused was accepted, and whether the
    /// blob may be refused (saved after a hostile value was accepted, or refusable).
    unsafe fn deserialize<B>(
        &mut self,
        c: *mut c_void,
        abi: &StateAbi<B>,
        g: &mut Gen,
        now: Saved<S>,
    ) -> (u32, bool, bool) {
        let mut slot = std::ptr::null_mut();
        let valid_blob = !self.blobs.is_empty() && (g.valid || g.rng.chance(0.5));
        if valid_blob {
            let (bytes, saved) = self.blobs[g.rng.below(self.blobs.len())].clone();
            let refusable = saved.tainted || saved.refusable;
            let s = unsafe { (abi.deserialize)(c, bytes.as_ptr().cast(), bytes.len(), &mut slot) };
            if s <= WARNING {
                self.live.push((slot, saved));
            }
            return (s, false, refusable);
        }
        // Bytes that are no state: random, a truncated or bit-flipped real one, or NULL.
        let mut bytes: Vec<u8> = match self.blobs.first() {
            Some((b, _)) if g.rng.chance(0.6) => {
                let mut b = b.clone();
                if g.rng.chance(0.5) {
                    b.truncate(g.rng.below(b.len()));
                } else {
                    let k = g.rng.below(b.len());
                    b[k] ^= 1 << g.rng.below(8);
                }
                b
            }
            _ => (0..g.rng.below(64)).map(|_| g.rng.next() as u8).collect(),
        };
        let null = g.rng.chance(0.2);
        let size = if null {
            g.rng.pick(&[0, 16, 1 << 34])
        } else {
            bytes.len()
        };
        bytes.push(0);
        let p = if null {
            std::ptr::null()
        } else {
            bytes.as_ptr()
        };
        let s = unsafe { (abi.deserialize)(c, p.cast(), size, &mut slot) };
        if s <= WARNING {
            // Track it so it is freed; it was accepted, which is the failure reported.
            self.live.push((
                slot,
                Saved {
                    tainted: true,
                    ..now
                },
            ));
        }
        (s, s <= WARNING && !(null && size == 0), false)
    }
}

/// The status codes both versions share (fmi2Status and fmi3Status).
const OK: u32 = fmi2OK;
const WARNING: u32 = fmi2Warning;
const ERROR: u32 = fmi2Error;
const _: () = assert!(
    fmi2OK == spine_ejection::fmi3::fmi3OK
        && fmi2Warning == spine_ejection::fmi3::fmi3Warning
        && fmi2Error == spine_ejection::fmi3::fmi3Error
);

const FMI2_STATES: StateAbi<fmi2Byte> = StateAbi {
    get: fmi2GetFMUstate,
    set: fmi2SetFMUstate,
    free: fmi2FreeFMUstate,
    size: fmi2SerializedFMUstateSize,
    serialize: fmi2SerializeFMUstate,
    deserialize: fmi2DeSerializeFMUstate,
};

// ------------------------------------------------------------------------------------------
// A session: one instance, the state the standard says it is in, and what the test tracks

struct Session {
    fmu: Fmu,
    interface: Interface,
    state: State,
    /// The FMU's time as the test knows it (start time, then each accepted step).
    time: f64,
    states: States<State>,
    /// A hostile value was accepted since instantiation or reset (say a parameter of -0 that
    /// only fmi2ExitInitializationMode checks): later valid calls may then be refused.
    tainted: bool,
}

/// The result of one call, with what it restored when it was SetFMUstate (`S`: the version's
/// state of the table).
struct Outcome<S> {
    status: u32,
    /// Non-finite reals written under fmi2OK, with the name of what they were.
    non_finite: Option<String>,
    restored: Option<Saved<S>>,
    /// A corrupted or foreign state blob that was accepted.
    accepted_bad_blob: bool,
    /// Valid arguments were asked for but could not be made (no live state, no blob).
    no_valid_arguments: bool,
}

fn first_non_finite(what: &str, values: &[f64]) -> Option<String> {
    values
        .iter()
        .position(|v| !v.is_finite())
        .map(|k| format!("{what}[{k}] = {}", values[k]))
}

impl Session {
    fn of(fmu: Fmu, interface: Interface) -> Session {
        Session {
            fmu,
            interface,
            state: Instantiated,
            time: 0.0,
            states: States::new(),
            tainted: false,
        }
    }

    fn c(&self) -> fmi2Component {
        self.fmu.c
    }

    /// Calls `f` with arguments from `g`.
    fn call(&mut self, f: F, g: &mut Gen) -> Outcome<State> {
        let c = self.c();
        let mut out = Outcome {
            status: fmi2OK,
            non_finite: None,
            restored: None,
            accepted_bad_blob: false,
            no_valid_arguments: false,
        };
        let settable = |s: State| matches!(s, Instantiated | InitializationMode);
        out.status = unsafe {
            match f {
                F::GetTypesPlatform => answer(fmi2GetTypesPlatform(), c"default"),
                F::GetVersion => answer(fmi2GetVersion(), c"2.0"),
                F::Instantiate | F::FreeInstance => {
                    unreachable!("the start and the end of every sequence")
                }
                F::SetDebugLogging => {
                    let (on, n, categories) = g.debug_logging();
                    fmi2SetDebugLogging(c, on as fmi2Boolean, n, categories.ptr())
                }
                F::SetupExperiment => {
                    let (tolerance_defined, tolerance, start, stop, stop_value) = g.experiment();
                    let s = fmi2SetupExperiment(
                        c,
                        tolerance_defined as fmi2Boolean,
                        tolerance,
                        start,
                        stop.is_some() as fmi2Boolean,
                        stop_value,
                    );
                    if s <= fmi2Warning {
                        self.time = start;
                    }
                    s
                }
                F::EnterInitializationMode => fmi2EnterInitializationMode(c),
                F::ExitInitializationMode => fmi2ExitInitializationMode(c),
                F::Terminate => fmi2Terminate(c),
                F::Reset => {
                    let s = fmi2Reset(c);
                    if s <= fmi2Warning {
                        self.time = 0.0;
                    }
                    s
                }
                F::GetReal | F::GetInteger | F::GetBoolean | F::GetString => {
                    let kind = match f {
                        F::GetReal => Some(Kind::Real),
                        F::GetInteger => Some(Kind::Enumeration),
                        F::GetBoolean => Some(Kind::Boolean),
                        _ => None,
                    };
                    let (shape, vrs) = g.get_vrs(kind);
                    let n = shape.n;
                    match f {
                        F::GetReal => {
                            let mut values = Buf::new(&shape, 1, || f64::NAN);
                            let s = fmi2GetReal(c, vrs.ptr(), n, values.mut_ptr());
                            if s == fmi2OK {
                                out.non_finite = first_non_finite("fmi2GetReal", values.written(n));
                            }
                            s
                        }
                        F::GetInteger => {
                            let mut values = Buf::new(&shape, 1, || 0);
                            fmi2GetInteger(c, vrs.ptr(), n, values.mut_ptr())
                        }
                        F::GetBoolean => {
                            let mut values = Buf::new(&shape, 1, || 0);
                            fmi2GetBoolean(c, vrs.ptr(), n, values.mut_ptr())
                        }
                        _ => {
                            let mut values = Buf::new(&shape, 1, std::ptr::null);
                            fmi2GetString(c, vrs.ptr(), n, values.mut_ptr())
                        }
                    }
                }
                F::SetReal => {
                    let (vrs, values, n) = g.set_reals(settable(self.state));
                    fmi2SetReal(c, vrs.ptr(), n, values.ptr())
                }
                F::SetInteger => {
                    let (vrs, values, n) = g.set_integers(settable(self.state));
                    fmi2SetInteger(c, vrs.ptr(), n, values.ptr())
                }
                F::SetBoolean => {
                    let (vrs, values, n) =
                        g.set_booleans(settable(self.state), [0, 1], &[0, 1, 2, -1]);
                    fmi2SetBoolean(c, vrs.ptr(), n, values.ptr())
                }
                F::SetString => {
                    let shape = if g.valid {
                        Shape {
                            n: 0,
                            null: vec![false, false],
                        }
                    } else {
                        g.shape(2, 2)
                    };
                    let vrs = Buf::new(&shape, 0, || g.any_vr());
                    let values = Buf::new(&shape, 1, || c"text".as_ptr());
                    fmi2SetString(c, vrs.ptr(), shape.n, values.ptr())
                }
                F::GetFMUstate
                | F::SetFMUstate
                | F::FreeFMUstate
                | F::SerializedFMUstateSize
                | F::SerializeFMUstate
                | F::DeSerializeFMUstate => {
                    let call = match f {
                        F::GetFMUstate => StateCall::Get,
                        F::SetFMUstate => StateCall::Set,
                        F::FreeFMUstate => StateCall::Free,
                        F::SerializedFMUstateSize => StateCall::Size,
                        F::SerializeFMUstate => StateCall::Serialize,
                        _ => StateCall::Deserialize,
                    };
                    let now = Saved {
                        state: self.state,
                        time: self.time,
                        tainted: self.tainted,
                        refusable: self.state == Error,
                    };
                    let done = self.states.call(call, c, &FMI2_STATES, g, now);
                    out.restored = done.restored;
                    out.accepted_bad_blob = done.accepted_bad_blob;
                    out.no_valid_arguments = done.no_valid_arguments;
                    done.status
                }
                F::GetDirectionalDerivative => {
                    let (su, sk, unknowns, knowns, seeds, mut results) = g.directional();
                    let s = fmi2GetDirectionalDerivative(
                        c,
                        unknowns.ptr(),
                        su.n,
                        knowns.ptr(),
                        sk.n,
                        seeds.ptr(),
                        results.mut_ptr(),
                    );
                    let finite_seeds = seeds.data.iter().all(|v| v.is_finite());
                    if s == fmi2OK && finite_seeds {
                        out.non_finite = first_non_finite(
                            "fmi2GetDirectionalDerivative dvUnknown",
                            results.written(su.n),
                        );
                    }
                    s
                }
                F::EnterEventMode => fmi2EnterEventMode(c),
                F::NewDiscreteStates => {
                    let mut info = fmi2EventInfo::default();
                    let p = if !g.valid && g.rng.chance(0.3) {
                        std::ptr::null_mut()
                    } else {
                        &mut info as *mut fmi2EventInfo
                    };
                    fmi2NewDiscreteStates(c, p)
                }
                F::EnterContinuousTimeMode => fmi2EnterContinuousTimeMode(c),
                F::CompletedIntegratorStep => {
                    let (mut event, mut terminate) = (0, 0);
                    let null = !g.valid && g.rng.chance(0.3);
                    let p = |x: &mut fmi2Boolean| {
                        if null {
                            std::ptr::null_mut()
                        } else {
                            x as *mut fmi2Boolean
                        }
                    };
                    fmi2CompletedIntegratorStep(c, fmi2True, p(&mut event), p(&mut terminate))
                }
                F::SetTime => {
                    let t = g.time(self.time, self.state == ContinuousTimeMode);
                    let s = fmi2SetTime(c, t);
                    if s <= fmi2Warning {
                        self.time = t;
                    }
                    if s == fmi2OK {
                        out.non_finite = self.non_finite_derivatives("after fmi2SetTime");
                    }
                    s
                }
                F::SetContinuousStates => {
                    let (shape, x) = g.continuous_states();
                    let s = fmi2SetContinuousStates(c, x.ptr(), shape.n);
                    if s == fmi2OK {
                        out.non_finite =
                            self.non_finite_derivatives("after fmi2SetContinuousStates");
                    }
                    s
                }
                F::GetDerivatives
                | F::GetEventIndicators
                | F::GetContinuousStates
                | F::GetNominalsOfContinuousStates => {
                    let natural = if f == F::GetEventIndicators {
                        3
                    } else {
                        STATE_COUNT
                    };
                    let (shape, mut values) = g.vector(natural);
                    let (p, n) = (values.mut_ptr(), shape.n);
                    let s = match f {
                        F::GetDerivatives => fmi2GetDerivatives(c, p, n),
                        F::GetEventIndicators => fmi2GetEventIndicators(c, p, n),
                        F::GetContinuousStates => fmi2GetContinuousStates(c, p, n),
                        _ => fmi2GetNominalsOfContinuousStates(c, p, n),
                    };
                    if s == fmi2OK {
                        out.non_finite = first_non_finite(&format!("fmi2{f:?}"), values.written(n));
                    }
                    s
                }
                F::SetRealInputDerivatives => {
                    let (vrs, orders, values, n) = if g.valid {
                        (
                            Buf::of(vec![vr("seat_acceleration")]),
                            Buf::of(vec![1]),
                            Buf::of(vec![g.rng.uniform(-1e3, 1e3)]),
                            1,
                        )
                    } else {
                        let shape = g.shape(3, 3);
                        let vrs = Buf::new(&shape, 0, || g.any_vr());
                        let orders = Buf::new(&shape, 1, || g.rng.pick(&[1, 1, 2, 0, -1, 99]));
                        let values = Buf::new(&shape, 2, || g.real());
                        (vrs, orders, values, shape.n)
                    };
                    fmi2SetRealInputDerivatives(c, vrs.ptr(), n, orders.ptr(), values.ptr())
                }
                F::GetRealOutputDerivatives => {
                    let (shape, vrs, orders, mut values) = g.output_derivatives();
                    let s = fmi2GetRealOutputDerivatives(
                        c,
                        vrs.ptr(),
                        shape.n,
                        orders.ptr(),
                        values.mut_ptr(),
                    );
                    if s == fmi2OK {
                        out.non_finite = first_non_finite(
                            "fmi2GetRealOutputDerivatives",
                            values.written(shape.n),
                        );
                    }
                    s
                }
                F::DoStep => {
                    let (t, h) = g.step(self.time);
                    let s = fmi2DoStep(c, t, h, fmi2True);
                    if s <= fmi2Warning {
                        self.time = t + h;
                    }
                    if s == fmi2OK {
                        out.non_finite = self.non_finite_reals("after fmi2DoStep");
                    }
                    s
                }
                F::CancelStep => fmi2CancelStep(c),
                F::GetStatus
                | F::GetRealStatus
                | F::GetIntegerStatus
                | F::GetBooleanStatus
                | F::GetStringStatus => {
                    let kind = if g.valid {
                        match f {
                            F::GetRealStatus => fmi2LastSuccessfulTime,
                            F::GetBooleanStatus => fmi2Terminated,
                            F::GetStringStatus => fmi2PendingStatus,
                            _ => fmi2DoStepStatus,
                        }
                    } else {
                        g.rng.pick(&[0, 1, 2, 3, 99])
                    };
                    let null = !g.valid && g.rng.chance(0.3);
                    let mut real = f64::NAN;
                    let mut int = 0;
                    let mut string: fmi2String = std::ptr::null();
                    macro_rules! p {
                        ($x:expr) => {
                            if null { std::ptr::null_mut() } else { $x }
                        };
                    }
                    let s = match f {
                        F::GetStatus => {
                            let mut st: fmi2Status = 0;
                            fmi2GetStatus(c, kind, p!(&mut st))
                        }
                        F::GetRealStatus => fmi2GetRealStatus(c, kind, p!(&mut real)),
                        F::GetIntegerStatus => fmi2GetIntegerStatus(c, kind, p!(&mut int)),
                        F::GetBooleanStatus => fmi2GetBooleanStatus(c, kind, p!(&mut int)),
                        _ => fmi2GetStringStatus(c, kind, p!(&mut string)),
                    };
                    if s == fmi2OK && f == F::GetRealStatus && !null {
                        out.non_finite = first_non_finite("fmi2GetRealStatus", &[real]);
                    }
                    s
                }
            }
        };
        out
    }

    /// Every Real variable read at once: the first non-finite one under fmi2OK.
    fn non_finite_reals(&self, when: &str) -> Option<String> {
        let vrs = vrs_of(|v| v.kind == Kind::Real);
        let mut values = vec![f64::NAN; vrs.len()];
        let status = unsafe { fmi2GetReal(self.c(), vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        let k = values.iter().position(|v| !v.is_finite())?;
        (status == fmi2OK).then(|| {
            let name = VARIABLES
                .iter()
                .find(|v| v.value_reference == vrs[k])
                .unwrap()
                .name
                .clone();
            format!("{when}: {name} = {}", values[k])
        })
    }

    /// The derivatives of a Model Exchange instance: the first non-finite one under fmi2OK.
    fn non_finite_derivatives(&self, when: &str) -> Option<String> {
        let mut dx = [f64::NAN; STATE_COUNT];
        let status = unsafe { fmi2GetDerivatives(self.c(), dx.as_mut_ptr(), dx.len()) };
        let k = dx.iter().position(|v| !v.is_finite())?;
        (status == fmi2OK).then(|| format!("{when}: derivative {k} = {}", dx[k]))
    }
}

/// fmi2OK when a function without an instance answers `expected`.
fn answer(got: *const std::ffi::c_char, expected: &CStr) -> fmi2Status {
    if unsafe { CStr::from_ptr(got) } == expected {
        fmi2OK
    } else {
        fmi2Error
    }
}

fn category(name: &str) -> &'static CStr {
    match name {
        "logEvents" => c"logEvents",
        "logStatusWarning" => c"logStatusWarning",
        "logStatusError" => c"logStatusError",
        _ => c"logAll",
    }
}

/// Every Real parameter with its start value, but newmark.gamma: with gamma at its start (0.5),
/// every newmark.beta in range meets the joint condition beta >= gamma / 2.
fn parameters_real() -> Vec<(u32, f64)> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.kind == Kind::Real)
        .filter(|v| v.name != "newmark.gamma")
        .filter_map(|v| match v.start {
            Some(spine_ejection::fmi2::interface::Start::Real(x)) => Some((v.value_reference, x)),
            _ => None,
        })
        .collect()
}

/// Every Boolean parameter's value reference.
fn parameters_boolean() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.kind == Kind::Boolean)
        .map(|v| v.value_reference)
        .collect()
}

/// The declared range of a value reference, if it has one.
fn range_of(vr: u32) -> Option<(f64, f64)> {
    VARIABLES
        .iter()
        .find(|v| v.value_reference == vr)
        .and_then(|v| v.range)
        .map(|r| (r.min, r.max))
}

/// `x` moved into the declared range of `vr`.
fn clamp_to_range(vr: u32, x: f64) -> f64 {
    range_of(vr).map_or(x, |(lo, hi)| x.clamp(lo, hi))
}

// ------------------------------------------------------------------------------------------
// Checking one call against the standard

#[derive(Default)]
struct Tally {
    calls: u64,
    sequences: u64,
    statuses: BTreeMap<&'static str, u64>,
    /// Distinct failures (by kind) with how often each occurred and the first instance.
    failures: BTreeMap<String, (u64, String)>,
}

impl Tally {
    /// Adds the counts and failures of `other`.
    fn absorb(&mut self, other: Tally) {
        self.calls += other.calls;
        self.sequences += other.sequences;
        for (status, n) in other.statuses {
            *self.statuses.entry(status).or_default() += n;
        }
        for (kind, (n, first)) in other.failures {
            self.failures.entry(kind).or_insert((0, first)).0 += n;
        }
    }

    fn fail(&mut self, kind: String, detail: String) {
        let e = self.failures.entry(kind).or_insert((0, detail));
        e.0 += 1;
    }
}

fn status_name(s: fmi2Status) -> &'static str {
    ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
        .get(s as usize)
        .copied()
        .unwrap_or("invalid status")
}

/// Checks the outcome of `f` against the table and moves the session to the state the
/// standard prescribes. `valid` says the arguments were valid.
/// The checks both versions make of one call: the table's verdict against the status, a
/// logged message with every error, finite values under OK, no corrupted state accepted.
/// `valid` says the arguments were valid (and the instance untainted); `errors` are the
/// errors the call logged.
fn judge<S>(
    tally: &mut Tally,
    at: &str,
    allowed: bool,
    valid: bool,
    out: &Outcome<S>,
    errors: impl Fn() -> Vec<String>,
) {
    let s = out.status;
    *tally.statuses.entry(status_name(s)).or_default() += 1;
    if !allowed && s != ERROR {
        tally.fail(
            format!("{at}: not allowed by the standard, not refused"),
            format!("returned {}", status_name(s)),
        );
    }
    if allowed && valid && s >= ERROR {
        tally.fail(
            format!("{at}: allowed, valid arguments, refused"),
            format!("{:?}", errors()),
        );
    }
    if s > ERROR {
        tally.fail(format!("{at}: returned {}", status_name(s)), String::new());
    }
    if s == ERROR && errors().is_empty() {
        tally.fail(
            format!("{at}: an error without an error message"),
            String::new(),
        );
    }
    if let Some(what) = &out.non_finite {
        tally.fail(format!("{at}: non-finite value under OK"), what.clone());
    }
    if out.accepted_bad_blob {
        tally.fail(
            format!("{at}: a corrupted state blob was accepted"),
            String::new(),
        );
    }
}

/// Checks the outcome of `f` against the table and moves the session to the state the
/// standard prescribes. `valid` says the arguments were valid.
fn check(session: &mut Session, f: F, valid: bool, out: &Outcome<State>, tally: &mut Tally) {
    let (interface, state) = (session.interface, session.state);
    let s = out.status;
    let mut at = format!("fmi2{f:?} on a {interface:?} instance in {state:?}");
    if let Some(saved) = out.restored {
        at += &format!(" (a state saved in {:?})", saved.state);
    }
    let valid = valid && !out.no_valid_arguments && !session.tainted;
    let errors = || session.fmu.errors();
    judge(tally, &at, allowed(f, interface, state), valid, out, errors);
    let setter = matches!(
        f,
        F::SetReal
            | F::SetInteger
            | F::SetBoolean
            | F::SetupExperiment
            | F::SetTime
            | F::SetContinuousStates
            | F::SetRealInputDerivatives
            | F::DoStep
    );
    if setter && !valid && s <= fmi2Warning {
        session.tainted = true;
    }
    if f == F::Reset && s <= fmi2Warning {
        session.tainted = false;
    }
    session.state = match s {
        fmi2Error | fmi2Fatal => Error,
        fmi2Discard if f == F::DoStep => StepFailed,
        fmi2OK | fmi2Warning => match f {
            F::EnterInitializationMode => InitializationMode,
            F::ExitInitializationMode => match interface {
                CoSimulation => StepComplete,
                ModelExchange => EventMode,
            },
            F::Terminate => Terminated,
            F::Reset => Instantiated,
            F::EnterEventMode => EventMode,
            F::EnterContinuousTimeMode => ContinuousTimeMode,
            F::DoStep => StepComplete,
            F::SetFMUstate => {
                let saved = out.restored.expect("a restored state");
                session.time = saved.time;
                session.tainted = saved.tainted;
                saved.state
            }
            _ => state,
        },
        _ => state,
    };
}

fn report(tally: &Tally) -> String {
    tally
        .failures
        .iter()
        .map(|(kind, (n, first))| format!("  {kind} (×{n}) {first}"))
        .collect::<Vec<_>>()
        .join("\n")
}

// ------------------------------------------------------------------------------------------
// The fuzzer

fn env_number<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// What the watchdog sees: when the current call started (ns since the run began, 0 when
/// between calls) and what it is.
struct Watch {
    since: Instant,
    started: AtomicU64,
    current: Mutex<String>,
}

/// The arguments of the call under way, where they tell why it might not return.
static ARGUMENTS: Mutex<String> = Mutex::new(String::new());

impl Watch {
    fn begin(&self, what: impl FnOnce() -> String) {
        ARGUMENTS.lock().unwrap().clear();
        *self.current.lock().unwrap() = what();
        let now = self.since.elapsed().as_nanos() as u64;
        self.started.store(now.max(1), Ordering::SeqCst);
    }
    fn end(&self) {
        self.started.store(0, Ordering::SeqCst);
    }
}

/// fmi2Instantiate with random arguments, checked against what the standard requires: success
/// for valid ones (NULL memory functions included: the FMU declares
/// canNotUseMemoryManagementFunctions), a NULL instance and an error message otherwise; a
/// non-UTF-8 instance name may go either way.
fn instantiate(g: &mut Gen, watch: &Watch, tally: &mut Tally) -> Option<Session> {
    let name = g.rng.pick(INSTANCE_NAMES);
    let interface = g.rng.pick(&[CoSimulation, ModelExchange]);
    let fmu_type = if g.rng.chance(0.05) {
        g.rng.pick(&[2, 7, u32::MAX])
    } else {
        interface.fmu_type()
    };
    let guid_c = CString::new(GUID).unwrap();
    let guid: Option<&CStr> = match g.rng.below(20) {
        0 => None,
        1 => Some(c"{00000000-0000-0000-0000-000000000000}"),
        _ => Some(&guid_c),
    };
    let resources = g.rng.pick(RESOURCES);
    let no_memory_functions = g.rng.chance(0.05);
    let logging_on = g.rng.chance(0.3);
    let blank = name.to_bytes().iter().all(|b| b.is_ascii_whitespace());
    let expected = if blank || guid != Some(&guid_c) || fmu_type > 1 {
        Some(false)
    } else if name.to_str().is_err() {
        None
    } else {
        Some(true)
    };
    let what = format!(
        "fmi2Instantiate({name:?}, {fmu_type}, {guid:?}, {resources:?}, memory functions {})",
        if no_memory_functions { "NULL" } else { "given" }
    );
    watch.begin(|| what.clone());
    let (fmu, recorder) =
        Fmu::try_new_raw(name, fmu_type, guid, resources, logging_on, |callbacks| {
            if no_memory_functions {
                // canNotUseMemoryManagementFunctions="true": the FMU must ignore them.
                callbacks.allocateMemory = None;
                callbacks.freeMemory = None;
            }
        });
    watch.end();
    tally.calls += 1;
    match (&fmu, expected) {
        (Some(_), Some(false)) => tally.fail(format!("{what}: accepted"), String::new()),
        (None, Some(true)) => {
            let messages = recorder.messages.lock().unwrap();
            let errors: Vec<&str> = messages.iter().map(|m| m.text.as_str()).collect();
            tally.fail(format!("{what}: refused"), format!("{errors:?}"))
        }
        _ => {}
    }
    if fmu.is_none()
        && !recorder
            .messages
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.status == fmi2Error)
    {
        tally.fail(
            format!("{what}: refused without an error message"),
            String::new(),
        );
    }
    fmu.map(|fmu| Session::of(fmu, interface))
}

/// The functions a sequence calls between fmi2Instantiate and fmi2FreeInstance.
fn in_sequence() -> impl Iterator<Item = F> {
    TABLE
        .iter()
        .map(|(f, _, _)| *f)
        .filter(|f| !matches!(f, F::Instantiate | F::FreeInstance))
}

/// The functions worth calling next: mostly ones the standard allows now.
fn choose(g: &mut Gen, session: &Session) -> F {
    let allowed_now: Vec<F> = in_sequence()
        .filter(|f| allowed(*f, session.interface, session.state))
        .collect();
    if !allowed_now.is_empty() && g.rng.chance(0.85) {
        // Leave the Error state (fmi2Reset) or move on (fmi2DoStep) often enough to go deep.
        if session.state == Error && g.rng.chance(0.5) {
            return F::Reset;
        }
        if session.state == StepComplete && g.rng.chance(0.3) {
            return F::DoStep;
        }
        if session.state == Instantiated && g.rng.chance(0.3) {
            return g
                .rng
                .pick(&[F::SetupExperiment, F::EnterInitializationMode]);
        }
        if session.state == InitializationMode && g.rng.chance(0.3) {
            return F::ExitInitializationMode;
        }
        if session.state == EventMode && g.rng.chance(0.3) {
            return F::EnterContinuousTimeMode;
        }
        if session.state == ContinuousTimeMode && g.rng.chance(0.4) {
            return g.rng.pick(&[
                F::SetTime,
                F::SetContinuousStates,
                F::GetDerivatives,
                F::CompletedIntegratorStep,
            ]);
        }
        g.rng.pick(&allowed_now)
    } else {
        g.rng.pick(&in_sequence().collect::<Vec<_>>())
    }
}

fn fuzz(seed: u64, budget: u64, watch: &Watch) -> Tally {
    let mut tally = Tally::default();
    let mut g = Gen {
        rng: Rng::new(seed),
        valid: true,
    };
    while tally.calls < budget {
        tally.sequences += 1;
        let Some(mut session) = instantiate(&mut g, watch, &mut tally) else {
            continue;
        };
        let length = 10 + g.rng.below(120);
        for _ in 0..length {
            let f = choose(&mut g, &session);
            g.valid = g.rng.chance(0.6);
            let (interface, state, valid) = (session.interface, session.state, g.valid);
            watch.begin(|| format!("fmi2{f:?} on {interface:?} in {state:?} (valid: {valid})"));
            let out = session.call(f, &mut g);
            watch.end();
            tally.calls += 1;
            check(&mut session, f, valid, &out, &mut tally);
            // The messages are checked as they come, then dropped (long runs stay flat).
            session.fmu.assert_messages_well_formed();
            session.fmu.clear_messages();
        }
        // A NULL instance is refused by every function.
        let null = std::ptr::null_mut();
        unsafe {
            for (f, s) in [
                ("fmi2DoStep", fmi2DoStep(null, 0.0, 1e-3, fmi2True)),
                ("fmi2Reset", fmi2Reset(null)),
                (
                    "fmi2GetDerivatives",
                    fmi2GetDerivatives(null, std::ptr::null_mut(), 0),
                ),
            ] {
                if s != fmi2Error {
                    tally.fail(
                        format!("{f} on a NULL instance: not refused"),
                        String::new(),
                    );
                }
            }
        }
        unsafe { session.states.free_all(session.c(), &FMI2_STATES) };
        watch.begin(|| "fmi2FreeInstance".into());
        session.fmu.free();
        watch.end();
    }
    tally
}

/// The seed when `SPINE_FUZZ_SEED` is unset.
const DEFAULT_SEED: u64 = 0x5eed_2026;

#[test]
#[ignore = "run by random_call_sequences in a child process"]
fn fuzz_child() {
    let seed = fuzz_rng::seed(DEFAULT_SEED);
    let budget = env_number("SPINE_FUZZ_CALLS", 100_000u64);
    let bound = Duration::from_secs_f64(env_number("SPINE_FUZZ_CALL_SECONDS", 2.0));
    let watch = Arc::new(Watch {
        since: Instant::now(),
        started: AtomicU64::new(0),
        current: Mutex::new(String::new()),
    });
    let worker = {
        let watch = Arc::clone(&watch);
        // The budget split between the versions.
        std::thread::spawn(move || {
            let fmi2 = fuzz(seed, budget / 2, &watch);
            let fmi3 = v3::fuzz(seed, budget - budget / 2, &watch);
            (fmi2, fmi3)
        })
    };
    while !worker.is_finished() {
        std::thread::sleep(Duration::from_millis(20));
        let started = watch.started.load(Ordering::SeqCst);
        if started != 0 {
            let running = watch
                .since
                .elapsed()
                .saturating_sub(Duration::from_nanos(started));
            if running > bound {
                println!(
                    "FUZZ HANG seed {seed:#x}: {} ({}) has not returned after {:.1} s",
                    watch.current.lock().unwrap(),
                    ARGUMENTS.lock().unwrap(),
                    running.as_secs_f64()
                );
                // The worker cannot be stopped: end the process.
                std::process::exit(3);
            }
        }
    }
    let (fmi2, fmi3) = worker.join().expect("the fuzzer itself does not panic");
    let mut tally = Tally::default();
    for (version, part) in [("FMI 2.0", fmi2), ("FMI 3.0", fmi3)] {
        let statuses: Vec<String> = part
            .statuses
            .iter()
            .map(|(s, n)| format!("{s} {n}"))
            .collect();
        println!(
            "FUZZ SUMMARY {version} seed {seed:#x}: {} calls in {} sequences; statuses: {}",
            part.calls,
            part.sequences,
            statuses.join(", ")
        );
        tally.absorb(part);
    }
    for line in report(&tally).lines() {
        println!("FUZZ FAILURE {line}");
    }
}

#[test]
fn random_call_sequences() {
    // The child reads the same variable: this is its seed.
    let again = fuzz_rng::reproduce(fuzz_rng::seed(DEFAULT_SEED));
    let child = spawn_child("fuzz_child", &[])
        .wait_with_output()
        .expect("the fuzzer's child ran");
    let stdout = String::from_utf8_lossy(&child.stdout);
    let stderr = String::from_utf8_lossy(&child.stderr);
    let lines: Vec<&str> = stdout.lines().filter(|l| l.starts_with("FUZZ")).collect();
    println!("{}", lines.join("\n"));
    assert!(
        child.status.success()
            && lines
                .iter()
                .filter(|l| l.starts_with("FUZZ SUMMARY"))
                .count()
                == 2,
        "the fuzzer crashed or hung ({}; {again}):\n{}\n{stderr}",
        child.status,
        lines.join("\n")
    );
    assert!(
        stderr.trim().is_empty(),
        "the library wrote on stderr:\n{stderr}"
    );
    let failures: Vec<&&str> = lines
        .iter()
        .filter(|l| l.starts_with("FUZZ FAILURE"))
        .collect();
    assert!(failures.is_empty(), "{again}:\n{}", lines.join("\n"));
}
