//! The layer with a toy model, through the same `abi` functions the C
//! symbols forward to. The real FMUs are driven as a master would by the
//! `fmi-conformance` crate; this covers what they cannot show: a panic
//! inside `fmi2Instantiate` (the model's `load`) and in a model method.

use crate::abi;
use crate::types::*;
use crate::{Model, ModelInfo, StateReader, StateWriter, StepOutcome, Table, TableBuilder};
use model_description::{Capabilities, ModelStructure};
use std::ffi::{c_char, c_int, c_void, CStr};
use std::path::Path;
use std::sync::Mutex;

#[derive(Clone)]
struct Toy {
    x: f64,
    u: f64,
}

impl Model for Toy {
    type Tag = usize;

    fn load(resources: &Path) -> Result<(Self, Table<usize>), String> {
        if resources.ends_with("panic") {
            panic!("toy: load panics");
        }
        let mut b = TableBuilder::default();
        b.input("u", "input", None, 0.0, 0);
        b.parameter("x0", "start", None, 0.0, 1);
        let info = ModelInfo {
            model_name: "Toy".into(),
            model_identifier: "Toy".into(),
            description: String::new(),
            capabilities: Capabilities {
                model_exchange: false,
                co_simulation: true,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                can_handle_variable_communication_step_size: true,
            },
            default_experiment: None,
        };
        let table = b.finish(info, ModelStructure::default(), "test");
        Ok((Toy { x: 0.0, u: 0.0 }, table))
    }
    fn get_real(&mut self, tag: usize) -> f64 {
        [self.u, self.x][tag]
    }
    fn set_real(&mut self, tag: usize, v: f64) {
        *[&mut self.u, &mut self.x][tag] = v;
    }
    fn exit_initialization(&mut self, _t: f64) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64) -> StepOutcome {
        if self.u == 13.0 {
            panic!("toy: do_step panics");
        }
        self.x += h * self.u;
        StepOutcome::Ok
    }
    fn save(&self, w: &mut StateWriter) {
        w.f64(self.x);
        w.f64(self.u);
    }
    fn restore(&mut self, r: &mut StateReader) -> Result<(), String> {
        self.x = r.f64()?;
        self.u = r.f64()?;
        Ok(())
    }
}

static LOG: Mutex<Vec<(i32, String, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    _env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let c = CStr::from_ptr(category).to_string_lossy().into_owned();
    let m = CStr::from_ptr(message).to_string_lossy().into_owned();
    LOG.lock().unwrap().push((status, c, m));
}

fn callbacks() -> CallbackFunctions {
    // SAFETY: on x86_64 SysV (and aarch64) a callee that ignores the
    // variadic part is called like one with the fixed arguments only.
    let logger: Logger = unsafe { std::mem::transmute(logger as *const ()) };
    CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

fn messages_with(text: &str) -> Vec<(i32, String, String)> {
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|r| r.2.contains(text))
        .cloned()
        .collect()
}

fn toy_guid() -> String {
    Toy::load(Path::new("/ok")).unwrap().1.description.guid()
}

unsafe fn instantiate(resources: &str, name: &CStr) -> fmi2Component {
    let guid = std::ffi::CString::new(toy_guid()).unwrap();
    let res = std::ffi::CString::new(resources).unwrap();
    let cb = callbacks();
    abi::instantiate::<Toy>(name.as_ptr(), 1, guid.as_ptr(), res.as_ptr(), &cb, 0, 0)
}

#[test]
fn a_panic_in_instantiate_is_null_and_logged() {
    unsafe {
        let c = instantiate("file:///tmp/panic", c"toy-load-panic");
        assert!(c.is_null());
    }
    let m = messages_with("toy: load panics");
    assert_eq!(m.len(), 1, "{m:?}");
    assert_eq!(m[0].0, Status::Fatal as i32);
    assert_eq!(m[0].1, "logStatusFatal");
    assert!(m[0]
        .2
        .starts_with("fmi2Instantiate: internal error (panic)"));
}

#[test]
fn a_panic_in_the_model_is_fatal_and_contained() {
    unsafe {
        let c = instantiate("file:///tmp/ok", c"toy-step-panic");
        assert!(!c.is_null());
        assert_eq!(
            abi::setup_experiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0),
            Status::Ok
        );
        assert_eq!(abi::enter_initialization_mode::<Toy>(c), Status::Ok);
        assert_eq!(abi::exit_initialization_mode::<Toy>(c), Status::Ok);
        let vr = [0u32];
        assert_eq!(
            abi::set_real::<Toy>(c, vr.as_ptr(), 1, [13.0].as_ptr()),
            Status::Ok
        );
        assert_eq!(abi::do_step::<Toy>(c, 0.0, 0.1, 1), Status::Fatal);
        // Only fmi2FreeInstance is possible now.
        assert_eq!(abi::reset::<Toy>(c), Status::Fatal);
        let mut v = [0.0];
        assert_eq!(
            abi::get_real::<Toy>(c, vr.as_ptr(), 1, v.as_mut_ptr()),
            Status::Fatal
        );
        abi::free_instance::<Toy>(c);
    }
    assert_eq!(messages_with("toy: do_step panics").len(), 1);
    assert_eq!(messages_with("only fmi2FreeInstance is possible").len(), 2);
}

#[test]
fn states_not_freed_by_the_master_are_freed_with_the_instance() {
    unsafe {
        let c = instantiate("file:///tmp/ok", c"toy-states");
        let inst = &*(c as *const crate::Instance<Toy>);
        let mut a: fmi2FMUstate = std::ptr::null_mut();
        let mut b: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(abi::get_fmu_state::<Toy>(c, &mut a), Status::Ok);
        assert_eq!(abi::get_fmu_state::<Toy>(c, &mut b), Status::Ok);
        assert_eq!(inst.live_states(), 2);
        assert_eq!(abi::free_fmu_state::<Toy>(c, &mut a), Status::Ok);
        assert!(a.is_null());
        assert_eq!(inst.live_states(), 1);
        // A stale pointer is refused without being dereferenced.
        let mut stale = 0x10 as fmi2FMUstate;
        assert_eq!(abi::free_fmu_state::<Toy>(c, &mut stale), Status::Error);
        assert_eq!(abi::set_fmu_state::<Toy>(c, b), Status::Ok);
        abi::free_instance::<Toy>(c); // frees b
    }
}

#[test]
fn computing_past_the_stop_time_is_an_error() {
    unsafe {
        let c = instantiate("file:///tmp/ok", c"toy-stop");
        assert_eq!(
            abi::setup_experiment::<Toy>(c, 0, 0.0, 0.0, 1, 1.0),
            Status::Ok
        );
        assert_eq!(abi::enter_initialization_mode::<Toy>(c), Status::Ok);
        assert_eq!(abi::exit_initialization_mode::<Toy>(c), Status::Ok);
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(abi::do_step::<Toy>(c, t, 0.1, 1), Status::Ok);
            t += 0.1; // 0.1 * 10 rounds to 0.9999999999999999
        }
        assert_eq!(abi::do_step::<Toy>(c, t, 0.1, 1), Status::Error);
        abi::free_instance::<Toy>(c);
    }
    assert_eq!(messages_with("past the stopTime 1").len(), 1);
}
