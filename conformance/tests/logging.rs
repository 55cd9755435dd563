//! Item 5 of the robustness issue: the standard log categories declared in
//! <LogCategories>, filtered by loggingOn and fmi2SetDebugLogging, and
//! messages escaped for the printf-style logger.

use fmi_conformance::cases::Cases;
use fmi_conformance::drive::{drive, force_discard};
use fmi_conformance::fmi::{DISCARD, ERROR, FATAL, OK};
use fmi_conformance::oracle::STANDARD_LOG_CATEGORIES;
use fmi_conformance::*;

const STANDARD: [&str; 6] = STANDARD_LOG_CATEGORIES;

fn provoke_error(inst: &Instance) -> i32 {
    // Not allowed in any state but Instantiated / after initialization.
    inst.do_step(123.0, -1.0).max(inst.set_time(f64::NAN))
}

#[test]
fn categories_filtering_and_escaping() {
    let mut cases = Cases::default();
    for (fmu, kind) in targets() {
        let id = format!("{} {}", fmu.id, kind.short());
        cases.check(
            &format!("{id}: <LogCategories> are the standard ones"),
            fmu.md.log_categories == STANDARD,
            || format!("{:?}", fmu.md.log_categories),
        );
        let mut all = Vec::new();
        // loggingOn = false: no events, errors still reported.
        let quiet = Instance::with_logging(fmu, kind, "quiet", false);
        quiet.initialize(0.0).unwrap();
        let r = quiet.log.take();
        cases.check(
            &format!("{id}: loggingOn=false logs no events"),
            r.iter().all(|r| r.category != "logEvents"),
            || format!("{r:?}"),
        );
        all.extend(r);
        provoke_error(&quiet);
        let r = quiet.log.take();
        cases.check(
            &format!("{id}: loggingOn=false still reports errors"),
            r.iter()
                .any(|r| r.status == ERROR && r.category == "logStatusError"),
            || format!("{r:?}"),
        );
        all.extend(r);
        // loggingOn = true: events with status fmi2OK and category logEvents.
        let loud = Instance::with_logging(fmu, kind, "loud", true);
        loud.initialize(0.0).unwrap();
        let r = loud.log.take();
        cases.check(
            &format!("{id}: loggingOn=true logs events"),
            r.iter().any(|r| {
                r.status == OK && r.category == "logEvents" && r.message.contains("instantiated")
            }),
            || format!("{r:?}"),
        );
        all.extend(r);
        // fmi2SetDebugLogging by category.
        let inst = Instance::new(fmu, kind, "filter");
        cases.check(
            &format!("{id}: enable logEvents"),
            inst.set_debug_logging(true, &["logEvents"]) == OK,
            String::new,
        );
        inst.reset();
        let r = inst.log.take();
        cases.check(
            &format!("{id}: logEvents enabled by name"),
            r.iter().any(|r| r.category == "logEvents"),
            || format!("{r:?}"),
        );
        all.extend(r);
        inst.set_debug_logging(false, &["logStatusError"]);
        provoke_error(&inst);
        inst.reset();
        let r = inst.log.take();
        cases.check(
            &format!("{id}: logStatusError disabled by name"),
            r.iter().all(|r| r.status != ERROR) && r.iter().any(|r| r.category == "logEvents"),
            || format!("{r:?}"),
        );
        all.extend(r);
        inst.set_debug_logging(false, &[]);
        provoke_error(&inst);
        inst.reset();
        let r = inst.log.take();
        cases.check(&format!("{id}: all categories off"), r.is_empty(), || {
            format!("{r:?}")
        });
        inst.set_debug_logging(true, &["logAll"]);
        provoke_error(&inst);
        inst.reset();
        let r = inst.log.take();
        cases.check(
            &format!("{id}: logAll brings everything back"),
            r.iter().any(|r| r.status == ERROR) && r.iter().any(|r| r.category == "logEvents"),
            || format!("{r:?}"),
        );
        all.extend(r);
        inst.set_debug_logging(false, &[]);
        inst.set_debug_logging(true, &["logStatusError"]);
        // A refused call changes nothing.
        let s = inst.set_debug_logging(true, &["logEvents", "noSuchCategory"]);
        let r = inst.log.take();
        cases.check(
            &format!("{id}: unknown category refused, naming it"),
            s == ERROR && r.iter().any(|r| r.message.contains("noSuchCategory")),
            || format!("{s} {r:?}"),
        );
        all.extend(r);
        inst.reset();
        let r = inst.log.take();
        cases.check(
            &format!("{id}: a refused fmi2SetDebugLogging changed nothing"),
            r.iter().all(|r| r.category != "logEvents"),
            || format!("{r:?}"),
        );
        // Escaping: text from the master with printf conversions.
        let nasty = "%s%n%x%%%";
        let s = inst.set_debug_logging(true, &[nasty]);
        let r = inst.log.take();
        let shown = r.iter().find(|r| r.status == ERROR);
        cases.check(
            &format!("{id}: '%' in a message is escaped for printf"),
            s == ERROR && shown.is_some_and(|r| r.printf_safe && r.message.contains(nasty)),
            || format!("{r:?}"),
        );
        all.extend(r);
        let odd = Instance::with_logging(fmu, kind, "name with %s and ünïcode", true);
        odd.initialize(0.0).unwrap();
        let r = odd.log.take();
        cases.check(
            &format!("{id}: the instance name is passed through"),
            !r.is_empty() && r.iter().all(|r| r.instance == "name with %s and ünïcode"),
            || format!("{r:?}"),
        );
        all.extend(r);
        // Discard and Fatal carry their categories.
        if kind == Kind::CoSimulation {
            let (inst, t) = drive(fmu, kind, St::StepComplete, "discard").unwrap();
            inst.log.clear();
            let _ = force_discard(&inst, t);
            let r = inst.log.take();
            cases.check(
                &format!("{id}: fmi2Discard logged as logStatusDiscard"),
                r.iter()
                    .any(|r| r.status == DISCARD && r.category == "logStatusDiscard"),
                || format!("{r:?}"),
            );
            all.extend(r);
        }
        let (inst, _) = drive(fmu, kind, St::Fatal, "fatal").unwrap();
        let r = inst.log.take();
        cases.check(
            &format!("{id}: fmi2Fatal logged as logStatusFatal"),
            r.iter()
                .any(|r| r.status == FATAL && r.category == "logStatusFatal"),
            || format!("{r:?}"),
        );
        all.extend(r);
        let problems = check_records(fmu, &all);
        cases.check(
            &format!(
                "{id}: {} messages, all in declared categories and printf-safe",
                all.len()
            ),
            problems.is_empty(),
            || problems.join("\n"),
        );
    }
    cases.finish("logging", "categories, loggingOn, fmi2SetDebugLogging by name/all/none, escaping, instance names, Discard/Fatal categories");
}
