//! One FMU instance as the harness drives it: the callbacks (a logger that
//! records every message, per instance), typed helpers for the common
//! calls, and the raw API for everything else.

use crate::fmi::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

/// fmi2ModelExchange / fmi2CoSimulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    ModelExchange,
    CoSimulation,
}

impl Kind {
    pub fn fmi_type(self) -> c_int {
        match self {
            Kind::ModelExchange => 0,
            Kind::CoSimulation => 1,
        }
    }
    pub fn short(self) -> &'static str {
        match self {
            Kind::ModelExchange => "ME",
            Kind::CoSimulation => "CS",
        }
    }
}

/// One logger call.
#[derive(Debug, Clone)]
pub struct Record {
    pub instance: String,
    pub status: Status,
    pub category: String,
    /// As passed (printf-escaped).
    pub raw: String,
    /// As a printf-style logger shows it (`%%` -> `%`).
    pub message: String,
    /// Every `%` of the raw message is an escaped `%%`, and `snprintf`
    /// of it (no variadic arguments) gives `message`.
    pub printf_safe: bool,
}

/// The messages of one instance (its componentEnvironment).
#[derive(Default)]
pub struct LogSink {
    pub records: Mutex<Vec<Record>>,
}

impl LogSink {
    pub fn take(&self) -> Vec<Record> {
        std::mem::take(&mut *self.records.lock().unwrap_or_else(|e| e.into_inner()))
    }
    pub fn all(&self) -> Vec<Record> {
        self.records
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }
    pub fn clear(&self) {
        self.records
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clear();
    }
    pub fn text(&self) -> String {
        self.all()
            .iter()
            .map(|r| format!("[{} {}] {}", status_name(r.status), r.category, r.message))
            .collect::<Vec<_>>()
            .join("\n")
    }
}

extern "C" {
    fn snprintf(s: *mut c_char, n: usize, format: *const c_char, ...) -> c_int;
}

/// Whether `raw` is safe as a printf format with no arguments, and what
/// printf makes of it.
fn printf_render(raw: &CStr) -> (bool, String) {
    let b = raw.to_bytes();
    let mut i = 0;
    let mut unescaped = Vec::with_capacity(b.len());
    while i < b.len() {
        if b[i] == b'%' {
            if b.get(i + 1) != Some(&b'%') {
                return (false, String::from_utf8_lossy(b).into_owned());
            }
            i += 2;
            unescaped.push(b'%');
        } else {
            unescaped.push(b[i]);
            i += 1;
        }
    }
    let mut buf = vec![0u8; b.len() + 1];
    // SAFETY: the format has no conversion but %%, so no argument is read.
    let n = unsafe { snprintf(buf.as_mut_ptr() as *mut c_char, buf.len(), raw.as_ptr()) };
    let printed = &buf[..(n.max(0) as usize).min(b.len())];
    (
        printed == unescaped.as_slice(),
        String::from_utf8_lossy(&unescaped).into_owned(),
    )
}

unsafe fn text(p: *const c_char) -> String {
    fmi2_sys::logged_text(p).unwrap_or_else(|| "(NULL)".into())
}

/// The harness's `fmi2CallbackLogger` (the five fixed arguments only).
///
/// # Safety
/// Called by the FMU with its componentEnvironment: a `LogSink` or NULL.
pub unsafe extern "C" fn record_logger(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    let (printf_safe, rendered) = if message.is_null() {
        (false, "(NULL)".into())
    } else {
        printf_render(CStr::from_ptr(message))
    };
    let r = Record {
        instance: text(instance),
        status,
        category: text(category),
        raw: text(message),
        message: rendered,
        printf_safe,
    };
    if env.is_null() {
        NULL_ENV.lock().unwrap_or_else(|e| e.into_inner()).push(r);
    } else {
        let sink = &*(env as *const LogSink);
        sink.records
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(r);
    }
}

/// Messages logged with a NULL componentEnvironment.
pub static NULL_ENV: Mutex<Vec<Record>> = Mutex::new(Vec::new());

/// Callbacks whose environment is `sink`.
pub fn callbacks(sink: &LogSink) -> CallbackFunctions {
    CallbackFunctions {
        logger: Some(fmi2_sys::variadic_logger(record_logger)),
        allocate_memory: Some(fmi2_sys::libc_calloc),
        free_memory: Some(fmi2_sys::libc_free),
        step_finished: None,
        component_environment: sink as *const LogSink as *mut c_void,
    }
}

/// fmi2Instantiate of `fmu` as `kind` with the archive's resources, `guid`
/// and the callbacks `cb` (which must outlive the component); the
/// component, null where the FMU refuses.
pub fn instantiate(
    fmu: &Fmu,
    kind: Kind,
    name: &str,
    guid: &str,
    cb: &CallbackFunctions,
    logging_on: bool,
) -> Component {
    let cname = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    let res = CString::new(fmu.resource_uri()).unwrap();
    // SAFETY: valid strings; the callbacks outlive the component (the caller's promise).
    unsafe {
        (fmu.api.fmi2Instantiate)(
            cname.as_ptr(),
            kind.fmi_type(),
            guid.as_ptr(),
            res.as_ptr(),
            cb,
            0,
            logging_on as Boolean,
        )
    }
}

/// A live instance; freed on drop.
pub struct Instance {
    pub fmu: &'static Fmu,
    pub kind: Kind,
    pub c: Component,
    pub name: String,
    pub log: Box<LogSink>,
    _callbacks: Box<CallbackFunctions>,
}

// The instance is used from one thread at a time, which FMI 2.0 allows.
unsafe impl Send for Instance {}

// FMU-state handles are opaque to the harness: it passes them (valid or
// deliberately not) to the FMU and never dereferences them.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
impl Instance {
    /// fmi2Instantiate with valid arguments.
    pub fn new(fmu: &'static Fmu, kind: Kind, name: &str) -> Instance {
        Instance::with_logging(fmu, kind, name, false)
    }

    pub fn with_logging(fmu: &'static Fmu, kind: Kind, name: &str, logging_on: bool) -> Instance {
        let log = Box::<LogSink>::default();
        let cb = Box::new(callbacks(&log));
        let c = instantiate(fmu, kind, name, &fmu.md.doc.guid, &cb, logging_on);
        assert!(
            !c.is_null(),
            "{} {}: fmi2Instantiate failed: {}",
            fmu.id,
            kind.short(),
            log.text()
        );
        Instance {
            fmu,
            kind,
            c,
            name: name.to_string(),
            log,
            _callbacks: cb,
        }
    }

    pub fn api(&self) -> &Api {
        &self.fmu.api
    }

    /// Frees the instance now (further calls are the caller's bug).
    pub fn free(&mut self) {
        if !self.c.is_null() {
            unsafe { (self.fmu.api.fmi2FreeInstance)(self.c) };
            self.c = std::ptr::null_mut();
        }
    }

    // ---- typed helpers (valid arguments) ---------------------------------

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        unsafe {
            (self.api().fmi2SetupExperiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter_init(&self) -> Status {
        unsafe { (self.api().fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit_init(&self) -> Status {
        unsafe { (self.api().fmi2ExitInitializationMode)(self.c) }
    }
    pub fn terminate(&self) -> Status {
        unsafe { (self.api().fmi2Terminate)(self.c) }
    }
    pub fn reset(&self) -> Status {
        unsafe { (self.api().fmi2Reset)(self.c) }
    }
    /// setup(start), enter and exit initialization; ME then enters
    /// continuous-time mode after one event iteration.
    pub fn initialize(&self, start: f64) -> Result<(), String> {
        let s = [self.setup(start, None), self.enter_init(), self.exit_init()];
        if s.iter().any(|&x| x != OK) {
            return Err(format!("initialization: {s:?}: {}", self.log.text()));
        }
        if self.kind == Kind::ModelExchange {
            let mut info = EventInfo::default();
            let a = unsafe { (self.api().fmi2NewDiscreteStates)(self.c, &mut info) };
            let b = unsafe { (self.api().fmi2EnterContinuousTimeMode)(self.c) };
            if a != OK || b != OK {
                return Err(format!("event iteration: {a} {b}: {}", self.log.text()));
            }
        }
        Ok(())
    }
    pub fn set_real(&self, vr: &[Vr], v: &[f64]) -> Status {
        assert_eq!(vr.len(), v.len());
        unsafe { (self.api().fmi2SetReal)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_real(&self, vr: &[Vr]) -> (Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vr.len()];
        let s = unsafe { (self.api().fmi2GetReal)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_integer(&self, vr: &[Vr], v: &[i32]) -> Status {
        unsafe { (self.api().fmi2SetInteger)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_integer(&self, vr: &[Vr]) -> (Status, Vec<i32>) {
        let mut v = vec![0; vr.len()];
        let s =
            unsafe { (self.api().fmi2GetInteger)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_boolean(&self, vr: &[Vr], v: &[Boolean]) -> Status {
        unsafe { (self.api().fmi2SetBoolean)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }
    pub fn get_boolean(&self, vr: &[Vr]) -> (Status, Vec<Boolean>) {
        let mut v = vec![-1; vr.len()];
        let s =
            unsafe { (self.api().fmi2GetBoolean)(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn do_step(&self, t: f64, h: f64) -> Status {
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, 1) }
    }
    pub fn set_time(&self, t: f64) -> Status {
        unsafe { (self.api().fmi2SetTime)(self.c, t) }
    }
    pub fn set_states(&self, x: &[f64]) -> Status {
        unsafe { (self.api().fmi2SetContinuousStates)(self.c, x.as_ptr(), x.len()) }
    }
    pub fn get_states(&self, n: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        let s = unsafe { (self.api().fmi2GetContinuousStates)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }
    pub fn get_derivatives(&self, n: usize) -> (Status, Vec<f64>) {
        let mut x = vec![f64::NAN; n];
        let s = unsafe { (self.api().fmi2GetDerivatives)(self.c, x.as_mut_ptr(), n) };
        (s, x)
    }
    pub fn completed_integrator_step(&self) -> Status {
        let (mut e, mut t) = (0, 0);
        unsafe { (self.api().fmi2CompletedIntegratorStep)(self.c, 1, &mut e, &mut t) }
    }
    pub fn get_fmu_state(&self) -> (Status, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let st = unsafe { (self.api().fmi2GetFMUstate)(self.c, &mut s) };
        (st, s)
    }
    pub fn set_fmu_state(&self, s: FmuState) -> Status {
        unsafe { (self.api().fmi2SetFMUstate)(self.c, s) }
    }
    pub fn free_fmu_state(&self, s: &mut FmuState) -> Status {
        unsafe { (self.api().fmi2FreeFMUstate)(self.c, s) }
    }
    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize(&self, s: FmuState) -> (Status, Vec<u8>) {
        let mut n = 0usize;
        let st = unsafe { (self.api().fmi2SerializedFMUstateSize)(self.c, s, &mut n) };
        if st != OK {
            return (st, Vec::new());
        }
        let mut buf = vec![0u8; n];
        let st = unsafe {
            (self.api().fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr() as *mut c_char, n)
        };
        (st, buf)
    }
    pub fn deserialize(&self, blob: &[u8]) -> (Status, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let st = self.deserialize_into(blob, &mut s);
        (st, s)
    }
    /// fmi2DeSerializeFMUstate into `state` (null: a new state; else the
    /// given one, overwritten in place).
    pub fn deserialize_into(&self, blob: &[u8], state: &mut FmuState) -> Status {
        unsafe {
            (self.api().fmi2DeSerializeFMUstate)(
                self.c,
                blob.as_ptr() as *const c_char,
                blob.len(),
                state,
            )
        }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> Status {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        let p = if ptrs.is_empty() {
            std::ptr::null()
        } else {
            ptrs.as_ptr()
        };
        unsafe { (self.api().fmi2SetDebugLogging)(self.c, on as Boolean, ptrs.len(), p) }
    }
    /// Arms the layer's test hook: the next call of `func` panics.
    pub fn inject_panic(&self, func: &str) -> c_int {
        let f = CString::new(func).unwrap();
        unsafe { (self.api().inject_panic)(self.c, f.as_ptr()) }
    }

    /// The machine state, read from a serialized FMU state (the layer's
    /// format: "FJFS", u32 version, u64-length GUID, u8 interface, u8
    /// state). `None` when the FMU state cannot be taken (fmi2Fatal).
    pub fn probe_state(&self) -> Option<u8> {
        let (st, mut s) = self.get_fmu_state();
        if st != OK {
            return None;
        }
        let (st2, blob) = self.serialize(s);
        self.free_fmu_state(&mut s);
        if st2 != OK {
            return None;
        }
        parse_machine_state(&blob)
    }
}

/// The machine-state byte of a serialized state of the layer's format.
pub fn parse_machine_state(blob: &[u8]) -> Option<u8> {
    if blob.len() < 16 || &blob[..4] != b"FJFS" {
        return None;
    }
    let n = u64::from_le_bytes(blob[8..16].try_into().ok()?) as usize;
    blob.get(16 + n + 1).copied()
}

impl Drop for Instance {
    fn drop(&mut self) {
        self.free();
    }
}
