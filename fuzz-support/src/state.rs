//! The FMU-state targets: a serialized state handed to
//! fmi2DeSerializeFMUstate and fmi2SetFMUstate of one archive, as a master
//! does when it loads a state saved to disk.
//!
//! An input is one selector byte (which archive and interface of the
//! adapter, modulo their number) followed by the bytes of the state. A
//! refused state is a pass when the refusal is fmi2Error with a message. An
//! accepted one must behave as a state the FMU made itself: it serializes,
//! fmi2SetFMUstate takes it, fmi2GetFMUstate gives back the same bytes,
//! those bytes deserialize again to the same bytes (serialization is stable
//! after one pass), and the instance answers fmi2GetReal of its outputs
//! and one step (Co-Simulation) or its derivatives (Model Exchange)
//! without a fatal error. A panic anywhere, fmi2Fatal included, is a
//! finding.

use crate::archives::{archive, Adapter, Archive};
use crate::fmi::{instantiate, Component, Functions};
use fmi2_sys::{FmuType, Status};
use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::Arc;

/// The communication step of the one step after a state is set.
pub const STEP: f64 = 1e-3;

/// A plant steps only when `STEP / max_step` is at most this: the work of
/// a step grows with it by design (ceil(h / max_step) RK4 steps), which is
/// the FMU's documented cost, not a reader's.
pub const MAX_SUBSTEPS: f64 = 1000.0;

/// The (archive, interface) pairs a selector byte picks from.
pub fn slots(adapter: Adapter) -> Vec<(&'static str, FmuType)> {
    let mut v = Vec::new();
    for &id in adapter.archives() {
        v.push((id, FmuType::CoSimulation));
        if adapter == Adapter::Plant {
            v.push((id, FmuType::ModelExchange));
        }
    }
    v
}

thread_local! {
    /// One instance per slot, kept across inputs (fmi2Reset between them):
    /// instantiation is the resource target's subject, not this one's.
    static INSTANCES: RefCell<HashMap<usize, (Arc<Archive>, Component)>> = RefCell::new(HashMap::new());
}

/// Runs one input of the FMU-state target of `adapter`.
pub fn run(fns: Functions, adapter: Adapter, data: &[u8]) {
    let Some((&sel, blob)) = data.split_first() else {
        return;
    };
    let slots = slots(adapter);
    let k = sel as usize % slots.len();
    let (id, fmu_type) = slots[k];
    INSTANCES.with(|m| {
        let mut m = m.borrow_mut();
        let (a, c) = &*m.entry(k).or_insert_with(|| {
            let a = archive(id, false).unwrap_or_else(|e| panic!("fuzz set-up: {e}"));
            let c = instantiate(fns, fmu_type, a.guid(), &a.resource_uri())
                .unwrap_or_else(|e| panic!("fuzz set-up: {id} does not instantiate: {e}"));
            (a, c)
        });
        assert_eq!(c.reset(), Status::Ok, "{id}: fmi2Reset");
        c.clear_messages();
        one_state(a, c, fmu_type, blob);
    });
}

fn one_state(a: &Archive, c: &Component, fmu_type: FmuType, blob: &[u8]) {
    let id = &a.id;
    let (s, st) = c.deserialize(blob);
    if s != Status::Ok {
        assert_eq!(s, Status::Error, "{id}: a refused state is fmi2Error");
        let msg = c.last_message();
        assert!(
            msg.starts_with("fmi2DeSerializeFMUstate: ") && msg.len() > 26,
            "{id}: a refused state names the cause, got {msg:?}"
        );
        return;
    }
    let first = c.serialize(st).unwrap_or_else(|s| {
        panic!(
            "{id}: an accepted state does not serialize ({s:?}): {}",
            c.last_message()
        )
    });
    let s = c.set_state(st);
    c.assert_ok(s, &format!("{id}: fmi2SetFMUstate of an accepted state"));
    let (s, got) = c.get_state();
    c.assert_ok(s, &format!("{id}: fmi2GetFMUstate after set"));
    let again = c.serialize(got).expect("a state just taken serializes");
    assert!(
        first == again,
        "{id}: fmi2SetFMUstate + fmi2GetFMUstate changed the state's bytes"
    );
    let (s, st2) = c.deserialize(&first);
    c.assert_ok(s, &format!("{id}: a state this FMU serialized is refused"));
    let second = c.serialize(st2).expect("a deserialized state serializes");
    assert!(
        first == second,
        "{id}: serialization is not stable after one pass"
    );
    exercise(a, c, fmu_type);
    for st in [st, got, st2] {
        assert_eq!(c.free_state(st), Status::Ok, "{id}: fmi2FreeFMUstate");
    }
}

/// Reads every output, then one step (CS) or the states and derivatives
/// (ME): statuses may be errors (the state may be in a mode where the
/// call is refused), never fatal.
fn exercise(a: &Archive, c: &Component, fmu_type: FmuType) {
    for v in &a.md.variables {
        if v.causality == "output" && v.var_type == model_description::xml::TypeElement::Real {
            let (s, x) = c.get_real(v.value_reference);
            if s == Status::Ok {
                assert!(x.is_finite(), "{}: output {} is {x}", a.id, v.name);
            }
        }
    }
    match fmu_type {
        FmuType::ModelExchange => {
            c.states_and_derivatives(a.md.n_states());
        }
        FmuType::CoSimulation => {
            if let Some(vr) = a.vr("max_step") {
                let (s, max_step) = c.get_real(vr);
                let ratio = STEP / max_step;
                if s != Status::Ok || ratio.is_nan() || ratio > MAX_SUBSTEPS {
                    return;
                }
            }
            let (s, t) = c.last_successful_time();
            if s == Status::Ok && t.is_finite() {
                c.do_step(t, STEP);
            }
        }
    }
}
