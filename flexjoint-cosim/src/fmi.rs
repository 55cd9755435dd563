//! Loading an FMI 2.0 Co-Simulation archive and calling its C functions.
//!
//! [`Fmu::load`] unpacks the archive into a private temporary folder,
//! reads `modelDescription.xml`, opens `binaries/linux64/<id>.so` with
//! libloading and resolves the fmi2 functions once; [`Fmu::instantiate`]
//! gives an [`Instance`] whose methods are thin wrappers over those
//! function pointers (no allocation, no lookup on the step path).

use crate::md::{ModelDescription, VarType};
use crate::temp_dir::TempDir;
use fmi2_sys::*;
use std::ffi::{c_char, c_void, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub use fmi2_sys::Status;

/// An fmi2 call that did not return fmi2OK / fmi2Warning, with what the
/// FMU logged.
#[derive(Debug, Clone)]
pub struct FmiError {
    pub function: &'static str,
    pub status: Status,
    pub instance: String,
    pub messages: Vec<String>,
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {} returned {:?}",
            self.instance, self.function, self.status
        )?;
        if let Some(m) = self.messages.last() {
            write!(f, ": {m}")?;
        }
        Ok(())
    }
}

impl std::error::Error for FmiError {}

/// Where an instance's log messages go.
#[derive(Debug, Default)]
pub struct LogSink {
    /// (status, category, message), the newest last; at most [`LOG_KEEP`].
    pub messages: Mutex<Vec<(Status, String, String)>>,
    /// Also print each message to stderr.
    pub echo: bool,
}

/// How many log messages an instance keeps.
pub const LOG_KEEP: usize = 1000;

unsafe extern "C" fn logger_cb(
    env: *mut c_void,
    name: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let sink = &*(env as *const LogSink);
    let text = |p: *const c_char| logged_text(p).unwrap_or_default();
    // The message is a printf format; the project's FMUs escape '%'.
    let msg = text(message).replace("%%", "%");
    let cat = text(category);
    let status = Status::from_raw(status);
    if sink.echo {
        eprintln!("[{}] {status:?} {cat}: {msg}", text(name));
    }
    if let Ok(mut m) = sink.messages.lock() {
        if m.len() >= LOG_KEEP {
            m.remove(0);
        }
        m.push((status, cat, msg));
    }
}

/// The fmi2 functions this master calls, resolved once.
struct Functions {
    instantiate: fmi2InstantiateTYPE,
    free_instance: fmi2FreeInstanceTYPE,
    setup_experiment: fmi2SetupExperimentTYPE,
    enter_initialization_mode: fmi2EnterInitializationModeTYPE,
    exit_initialization_mode: fmi2ExitInitializationModeTYPE,
    terminate: fmi2TerminateTYPE,
    reset: fmi2ResetTYPE,
    get_real: fmi2GetRealTYPE,
    set_real: fmi2SetRealTYPE,
    get_integer: fmi2GetIntegerTYPE,
    set_integer: fmi2SetIntegerTYPE,
    get_boolean: fmi2GetBooleanTYPE,
    set_boolean: fmi2SetBooleanTYPE,
    do_step: fmi2DoStepTYPE,
}

struct Loaded {
    functions: Functions,
    // Declared after `functions`, dropped after them; the folder last.
    _lib: libloading::Library,
    _dir: TempDir,
}

/// A loaded archive: its model description and binary.
pub struct Fmu {
    pub path: PathBuf,
    pub md: Arc<ModelDescription>,
    /// Connectors, units and direct feedthrough (for ordering a system).
    pub interface: ssp::fmu::Interface,
    /// `file://` URI of the unpacked `resources/` folder.
    resource_uri: CString,
    guid: CString,
    loaded: Arc<Loaded>,
}

impl Fmu {
    /// Unpacks and loads a Co-Simulation archive.
    pub fn load(path: impl AsRef<Path>) -> Result<Fmu, String> {
        let path = path.as_ref().to_path_buf();
        let shown = path.display().to_string();
        let dir = TempDir::unpack(&path, "flexjoint-cosim")?;
        let xml = dir.read_bounded(
            "modelDescription.xml",
            model_description::MAX_MODEL_DESCRIPTION_BYTES as u64,
            &shown,
        )?;
        let md = ModelDescription::parse(&xml).map_err(|e| format!("{shown}: {e}"))?;
        let interface = ssp::fmu::Interface::of(&md, &shown).map_err(|e| e.to_string())?;
        if md.doc.fmi_version != "2.0" {
            return Err(format!(
                "{shown}: fmiVersion {:?}, this master runs FMI 2.0",
                md.doc.fmi_version
            ));
        }
        let id = md
            .co_simulation()
            .map(str::to_string)
            .ok_or_else(|| format!("{shown}: the FMU has no Co-Simulation interface"))?;
        let so = dir
            .path()
            .join("binaries")
            .join(platform_folder())
            .join(format!("{id}.{}", std::env::consts::DLL_EXTENSION));
        if !so.exists() {
            return Err(format!(
                "{shown}: no binary {} for this platform",
                so.strip_prefix(dir.path()).unwrap_or(&so).display()
            ));
        }
        // SAFETY: loading a shared library runs its initializers; an FMU
        // binary is trusted code by the nature of FMI.
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| format!("{shown}: cannot load {}: {e}", so.display()))?;
        let functions = unsafe { resolve(&lib) }.map_err(|e| format!("{shown}: {e}"))?;
        let resource_uri = CString::new(file_uri(&dir.path().join("resources"))).unwrap();
        let guid =
            CString::new(md.doc.guid.as_bytes()).map_err(|e| format!("{shown}: guid: {e}"))?;
        Ok(Fmu {
            path,
            md: Arc::new(md),
            interface,
            resource_uri,
            guid,
            loaded: Arc::new(Loaded {
                functions,
                _lib: lib,
                _dir: dir,
            }),
        })
    }

    /// fmi2Instantiate (Co-Simulation, not visible, logging off).
    pub fn instantiate(&self, name: &str, echo_log: bool) -> Result<Instance, String> {
        let sink = Box::new(LogSink {
            messages: Mutex::new(Vec::new()),
            echo: echo_log,
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(variadic_logger(logger_cb)),
            allocate_memory: Some(libc_calloc),
            free_memory: Some(libc_free),
            step_finished: None,
            component_environment: &*sink as *const LogSink as *mut c_void,
        });
        let cname = CString::new(name).map_err(|e| format!("instance name: {e}"))?;
        let f = &self.loaded.functions;
        // SAFETY: every pointer is valid for the call; `callbacks` and
        // `sink` live as long as the instance.
        let c = unsafe {
            (f.instantiate)(
                cname.as_ptr(),
                fmi2CoSimulation,
                self.guid.as_ptr(),
                self.resource_uri.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            let m = sink.messages.lock().map(|m| m.clone()).unwrap_or_default();
            let last = m.last().map(|(_, _, s)| s.as_str()).unwrap_or("no message");
            return Err(format!(
                "{}: fmi2Instantiate failed: {last}",
                self.path.display()
            ));
        }
        Ok(Instance {
            c,
            name: name.to_string(),
            md: self.md.clone(),
            loaded: self.loaded.clone(),
            _callbacks: callbacks,
            sink,
        })
    }
}

fn platform_folder() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86") => "linux32",
        ("macos", _) => "darwin64",
        ("windows", "x86_64") => "win64",
        ("windows", _) => "win32",
        _ => "linux64",
    }
}

unsafe fn resolve(lib: &libloading::Library) -> Result<Functions, String> {
    macro_rules! sym {
        ($name:literal) => {
            *lib.get($name)
                .map_err(|e| format!("{}: {e}", String::from_utf8_lossy($name)))?
        };
    }
    Ok(Functions {
        instantiate: sym!(b"fmi2Instantiate"),
        free_instance: sym!(b"fmi2FreeInstance"),
        setup_experiment: sym!(b"fmi2SetupExperiment"),
        enter_initialization_mode: sym!(b"fmi2EnterInitializationMode"),
        exit_initialization_mode: sym!(b"fmi2ExitInitializationMode"),
        terminate: sym!(b"fmi2Terminate"),
        reset: sym!(b"fmi2Reset"),
        get_real: sym!(b"fmi2GetReal"),
        set_real: sym!(b"fmi2SetReal"),
        get_integer: sym!(b"fmi2GetInteger"),
        set_integer: sym!(b"fmi2SetInteger"),
        get_boolean: sym!(b"fmi2GetBoolean"),
        set_boolean: sym!(b"fmi2SetBoolean"),
        do_step: sym!(b"fmi2DoStep"),
    })
}

/// A parameter or start value given by name.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Number(f64),
    Bool(bool),
    /// Text, converted by the variable's type ("inf", "1e-3", "true", ...).
    Text(String),
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Number(x) => write!(f, "{x}"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Text(s) => write!(f, "{s}"),
        }
    }
}

fn parse_real(s: &str) -> Option<f64> {
    match s.trim().to_ascii_lowercase().as_str() {
        "inf" | "+inf" | "infinity" => Some(f64::INFINITY),
        "-inf" | "-infinity" => Some(f64::NEG_INFINITY),
        t => t.parse().ok(),
    }
}

/// One FMU instance. Dropping it calls fmi2FreeInstance.
pub struct Instance {
    c: fmi2Component,
    pub name: String,
    pub md: Arc<ModelDescription>,
    loaded: Arc<Loaded>,
    _callbacks: Box<fmi2CallbackFunctions>,
    sink: Box<LogSink>,
}

// An instance is used from one thread at a time (FMI 2.0 allows that).
unsafe impl Send for Instance {}

impl Instance {
    /// Calls `f`, one of the functions that take only the instance.
    fn call(
        &self,
        function: &'static str,
        f: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    ) -> Result<(), FmiError> {
        // SAFETY: `f` is the FMU's entry point of that signature and
        // `self.c` its live instance.
        let s = unsafe { f(self.c) };
        self.check(function, s)
    }

    fn check(&self, function: &'static str, s: fmi2Status) -> Result<(), FmiError> {
        let status = Status::from_raw(s);
        if status.is_ok() {
            Ok(())
        } else {
            Err(FmiError {
                function,
                status,
                instance: self.name.clone(),
                messages: self.messages(),
            })
        }
    }

    /// The messages logged so far (newest last).
    pub fn messages(&self) -> Vec<String> {
        self.sink
            .messages
            .lock()
            .map(|m| m.iter().map(|(_, _, s)| s.clone()).collect())
            .unwrap_or_default()
    }

    /// The newest logged message.
    pub fn last_message(&self) -> Option<String> {
        self.sink
            .messages
            .lock()
            .ok()
            .and_then(|m| m.last().map(|(_, _, s)| s.clone()))
    }

    /// fmi2SetupExperiment without tolerance and stop time.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), FmiError> {
        let s =
            unsafe { (self.loaded.functions.setup_experiment)(self.c, 0, 0.0, start_time, 0, 0.0) };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.call(
            "fmi2EnterInitializationMode",
            self.loaded.functions.enter_initialization_mode,
        )
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        self.call(
            "fmi2ExitInitializationMode",
            self.loaded.functions.exit_initialization_mode,
        )
    }

    pub fn terminate(&mut self) -> Result<(), FmiError> {
        self.call("fmi2Terminate", self.loaded.functions.terminate)
    }

    /// fmi2Reset: back to the instantiated state (set-up again with
    /// `setup_experiment` and the initialization calls).
    pub fn reset(&mut self) -> Result<(), FmiError> {
        self.call("fmi2Reset", self.loaded.functions.reset)
    }

    /// fmi2GetReal; the status as returned (the hot path does no more).
    #[inline]
    pub fn get_real_raw(&mut self, vr: &[u32], out: &mut [f64]) -> Status {
        assert_eq!(vr.len(), out.len());
        Status::from_raw(unsafe {
            (self.loaded.functions.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        })
    }

    /// fmi2SetReal; the status as returned.
    #[inline]
    pub fn set_real_raw(&mut self, vr: &[u32], values: &[f64]) -> Status {
        assert_eq!(vr.len(), values.len());
        Status::from_raw(unsafe {
            (self.loaded.functions.set_real)(self.c, vr.as_ptr(), vr.len(), values.as_ptr())
        })
    }

    /// fmi2DoStep (noSetFMUStatePriorToCurrentPoint = true); the status as returned.
    #[inline]
    pub fn do_step_raw(&mut self, t: f64, h: f64) -> Status {
        Status::from_raw(unsafe { (self.loaded.functions.do_step)(self.c, t, h, fmi2True) })
    }

    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<(), FmiError> {
        let s = self.get_real_raw(vr, out);
        self.check("fmi2GetReal", s.raw())
    }

    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<(), FmiError> {
        let s = self.set_real_raw(vr, values);
        self.check("fmi2SetReal", s.raw())
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        let s = self.do_step_raw(t, h);
        self.check("fmi2DoStep", s.raw())
    }

    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<(), FmiError> {
        assert_eq!(vr.len(), out.len());
        let s = unsafe {
            (self.loaded.functions.get_integer)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetInteger", s)
    }

    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<(), FmiError> {
        assert_eq!(vr.len(), values.len());
        let s = unsafe {
            (self.loaded.functions.set_integer)(self.c, vr.as_ptr(), vr.len(), values.as_ptr())
        };
        self.check("fmi2SetInteger", s)
    }

    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<(), FmiError> {
        assert_eq!(vr.len(), out.len());
        let mut raw = vec![fmi2False; vr.len()];
        let s = unsafe {
            (self.loaded.functions.get_boolean)(self.c, vr.as_ptr(), vr.len(), raw.as_mut_ptr())
        };
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        self.check("fmi2GetBoolean", s)
    }

    pub fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<(), FmiError> {
        assert_eq!(vr.len(), values.len());
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        let s = unsafe {
            (self.loaded.functions.set_boolean)(self.c, vr.as_ptr(), vr.len(), raw.as_ptr())
        };
        self.check("fmi2SetBoolean", s)
    }

    /// Value references of `names`, in order.
    pub fn vrs<S: AsRef<str>>(&self, names: &[S]) -> Result<Vec<u32>, String> {
        names.iter().map(|n| self.md.vr(n.as_ref())).collect()
    }

    /// Sets a variable by name, converting `value` to its type.
    pub fn set_by_name(&mut self, name: &str, value: &Value) -> Result<(), String> {
        let v = self.md.require(name)?.clone();
        let bad = || format!("{name} ({:?}): cannot use {value}", v.var_type);
        let vr = [v.value_reference];
        let r = match v.var_type {
            VarType::Real => {
                let x = match value {
                    Value::Number(x) => *x,
                    Value::Bool(b) => *b as i32 as f64,
                    Value::Text(s) => parse_real(s).ok_or_else(bad)?,
                };
                self.set_real(&vr, &[x])
            }
            VarType::Integer | VarType::Enumeration => {
                let i = match value {
                    Value::Number(x) if x.fract() == 0.0 && x.abs() <= i32::MAX as f64 => *x as i32,
                    Value::Text(s) => s.trim().parse::<i32>().map_err(|_| bad())?,
                    _ => return Err(bad()),
                };
                self.set_integer(&vr, &[i])
            }
            VarType::Boolean => {
                let b = match value {
                    Value::Bool(b) => *b,
                    Value::Number(x) if *x == 0.0 || *x == 1.0 => *x == 1.0,
                    Value::Text(s) => match s.trim().to_ascii_lowercase().as_str() {
                        "true" | "1" => true,
                        "false" | "0" => false,
                        _ => return Err(bad()),
                    },
                    _ => return Err(bad()),
                };
                self.set_boolean(&vr, &[b])
            }
            VarType::String => return Err(format!("{name}: String variables are not supported")),
        };
        r.map_err(|e| e.to_string())
    }

    /// Reads a Real, Integer or Boolean variable by name, as f64.
    pub fn get_by_name(&mut self, name: &str) -> Result<f64, String> {
        let v = self.md.require(name)?.clone();
        let vr = [v.value_reference];
        match v.var_type {
            VarType::Real => {
                let mut x = [0.0];
                self.get_real(&vr, &mut x).map_err(|e| e.to_string())?;
                Ok(x[0])
            }
            VarType::Integer | VarType::Enumeration => {
                let mut x = [0];
                self.get_integer(&vr, &mut x).map_err(|e| e.to_string())?;
                Ok(x[0] as f64)
            }
            VarType::Boolean => {
                let mut x = [false];
                self.get_boolean(&vr, &mut x).map_err(|e| e.to_string())?;
                Ok(x[0] as i32 as f64)
            }
            VarType::String => Err(format!("{name}: String variables are not supported")),
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: `c` came from fmi2Instantiate of this library and is freed once.
        unsafe { (self.loaded.functions.free_instance)(self.c) };
    }
}
