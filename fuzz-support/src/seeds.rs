//! The seed corpora, made from the built archives (`cargo xtask fuzz
//! --seed-corpus`, after `cargo xtask bundle`): real serialized states of
//! every archive (each controller law, the sensors' delay line and
//! differencing), each archive's resource file and modelDescription.xml,
//! the URDF, the SSP systems with their `.ssd` and `.ssv` files. The
//! states follow whatever layout the binaries have, so a change of a
//! model's state layout is followed by running the command again.

use crate::archives::{archive, workspace_root, Adapter, Archive};
use crate::fmi::{instantiate, Component, Loaded};
use crate::state::slots;
use fmi2_sys::{FmuType, Status};
use model_description::xml::TypeElement;
use std::io::{Read, Write};

/// One seed: its file name (without the `seed-` prefix) and bytes.
pub type Seed = (String, Vec<u8>);

/// Parameter settings before initialization, per variant of an archive.
fn variants(adapter: Adapter, a: &Archive) -> Vec<(&'static str, Vec<(&'static str, f64)>)> {
    let mut v = vec![("default", vec![])];
    let has = |n: &str| a.md.variable(n).is_some();
    match adapter {
        Adapter::Plant => {}
        Adapter::Controller => {
            // The RnnDsc archives' default is the singular-perturbation
            // law (`law = 1`); the paper's law is `law = 2`.
            if has("law") {
                v.push(("paper", vec![("law", 2.0)]));
            }
            if has("velocity_estimation") {
                v.push(("estimated", vec![("velocity_estimation", 1.0)]));
            }
        }
        Adapter::Sensors => {
            v.push(("delay", vec![("delay_samples", 3.0)]));
            v.push(("differenced", vec![("velocity_source", 2.0)]));
        }
    }
    v
}

/// Sets `name` to `value` through the setter of its type.
fn set(a: &Archive, c: &Component, name: &str, value: f64) -> Status {
    let Some(v) = a.md.variable(name) else {
        return Status::Error;
    };
    match v.var_type {
        TypeElement::Real => c.set_real(v.value_reference, value),
        TypeElement::Integer | TypeElement::Enumeration => {
            c.set_integer(v.value_reference, value as i32)
        }
        TypeElement::Boolean => c.set_boolean(v.value_reference, value != 0.0),
        TypeElement::String => Status::Error,
    }
}

/// The serialized current state of `c`.
fn snapshot(c: &Component) -> Result<Vec<u8>, String> {
    let (s, st) = c.get_state();
    if s != Status::Ok {
        return Err(format!("fmi2GetFMUstate: {}", c.last_message()));
    }
    let bytes = c.serialize(st).map_err(|_| c.last_message());
    c.free_state(st);
    bytes
}

/// Serialized states of every archive of `adapter`: per interface and
/// variant, at instantiation, after initialization and after ten steps
/// (Co-Simulation) with non-zero inputs.
pub fn states(adapter: Adapter) -> Result<Vec<Seed>, String> {
    let mut out = Vec::new();
    for (k, (id, fmu_type)) in slots(adapter).into_iter().enumerate() {
        let a = archive(id, true)?;
        let so = a.dir.join("binaries/linux64").join(format!("{id}.so"));
        let lib = Loaded::open(&so)?;
        let tag = match fmu_type {
            FmuType::CoSimulation => "cs",
            FmuType::ModelExchange => "me",
        };
        for (variant, settings) in variants(adapter, &a) {
            let c = instantiate(lib.fns, fmu_type, a.guid(), &a.resource_uri())?;
            let mut push = |stage: &str, bytes: Vec<u8>| {
                let mut data = vec![k as u8];
                data.extend(bytes);
                out.push((format!("{id}-{tag}-{variant}-{stage}"), data));
            };
            if variant == "default" {
                push("instantiated", snapshot(&c)?);
            }
            for (name, value) in &settings {
                if set(&a, &c, name, *value) != Status::Ok {
                    return Err(format!(
                        "{id}: setting {name} = {value}: {}",
                        c.last_message()
                    ));
                }
            }
            if c.initialize() != Status::Ok {
                return Err(format!(
                    "{id} ({variant}): initialization: {}",
                    c.last_message()
                ));
            }
            push("initialized", snapshot(&c)?);
            if fmu_type == FmuType::CoSimulation {
                for (i, v) in a.md.variables.iter().enumerate() {
                    if v.causality == "input" && v.var_type == TypeElement::Real {
                        c.set_real(v.value_reference, 0.05 * (1 + i % 5) as f64);
                    }
                }
                // A controller may warn (a restart from a sample that is not
                // where its prediction had the robot, as these fixed inputs
                // are); the step still completes.
                for step in 0..10 {
                    let s = c.do_step(step as f64 * 1e-3, 1e-3);
                    if !matches!(s, Status::Ok | Status::Warning) {
                        return Err(format!(
                            "{id} ({variant}): step {step}: {}",
                            c.last_message()
                        ));
                    }
                }
                push("stepped", snapshot(&c)?);
            }
        }
    }
    Ok(out)
}

/// The resource file of every archive of `adapter`.
pub fn resources(adapter: Adapter) -> Result<Vec<Seed>, String> {
    let mut out = Vec::new();
    for &id in adapter.archives() {
        let a = archive(id, false)?;
        let p = a.dir.join("resources").join(adapter.resource_file());
        let bytes = std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        out.push((format!("{id}.toml"), bytes));
    }
    Ok(out)
}

/// Every archive's modelDescription.xml.
pub fn model_descriptions() -> Result<Vec<Seed>, String> {
    let mut out = Vec::new();
    for adapter in [Adapter::Plant, Adapter::Controller, Adapter::Sensors] {
        for &id in adapter.archives() {
            let a = archive(id, false)?;
            let p = a.dir.join("modelDescription.xml");
            let bytes = std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?;
            out.push((format!("{id}.xml"), bytes));
        }
    }
    Ok(out)
}

/// The robot files' URDFs (`robots/*.urdf`).
pub fn urdfs() -> Result<Vec<Seed>, String> {
    let dir = workspace_root().join("robots");
    let mut out = Vec::new();
    let rd = std::fs::read_dir(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for e in rd.flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "urdf") {
            let bytes = std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))?;
            out.push((p.file_name().unwrap().to_string_lossy().into_owned(), bytes));
        }
    }
    out.sort();
    Ok(out)
}

/// The seeds of the SSP targets: archives, `.ssd`, `.ssv`.
pub struct SspSeeds {
    pub archives: Vec<Seed>,
    pub ssds: Vec<Seed>,
    pub ssvs: Vec<Seed>,
}

/// The SSP systems of `target/ssp/` (`cargo xtask bundle`): each archive
/// with every FMU in it cut down to its modelDescription.xml (the seeds
/// stay small; the runner then reads the system and each FMU's model
/// description and refuses the FMU for its missing binary), and their
/// `SystemStructure.ssd` and `.ssv` files.
pub fn ssp() -> Result<SspSeeds, String> {
    let dir = workspace_root().join("target/ssp");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e} (run cargo xtask bundle first)", dir.display()))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "ssp"))
        .collect();
    paths.sort();
    let (mut archives, mut ssds, mut ssvs) = (Vec::new(), Vec::new(), Vec::new());
    for p in paths {
        let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
        let file = std::fs::File::open(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", p.display()))?;
        let mut small = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        for i in 0..zip.len() {
            let mut entry = zip.by_index(i).map_err(|e| e.to_string())?;
            let name = entry.name().to_string();
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).map_err(|e| e.to_string())?;
            if name.ends_with(".fmu") {
                bytes = model_description_only(&bytes)?;
            } else if name == "SystemStructure.ssd" {
                ssds.push((format!("{stem}.ssd"), bytes.clone()));
            } else if name.ends_with(".ssv") {
                let base = name.rsplit('/').next().unwrap_or(&name);
                ssvs.push((format!("{stem}-{base}"), bytes.clone()));
            }
            small.start_file(name, opts).map_err(|e| e.to_string())?;
            small.write_all(&bytes).map_err(|e| e.to_string())?;
        }
        let bytes = small.finish().map_err(|e| e.to_string())?.into_inner();
        archives.push((format!("{stem}.ssp"), bytes));
    }
    Ok(SspSeeds {
        archives,
        ssds,
        ssvs,
    })
}

/// An FMU archive with only its modelDescription.xml.
fn model_description_only(fmu: &[u8]) -> Result<Vec<u8>, String> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(fmu)).map_err(|e| e.to_string())?;
    let mut xml = Vec::new();
    zip.by_name("modelDescription.xml")
        .map_err(|e| e.to_string())?
        .read_to_end(&mut xml)
        .map_err(|e| e.to_string())?;
    let mut small = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    small
        .start_file("modelDescription.xml", opts)
        .map_err(|e| e.to_string())?;
    small.write_all(&xml).map_err(|e| e.to_string())?;
    Ok(small.finish().map_err(|e| e.to_string())?.into_inner())
}

/// Every seed of every target, by target name.
pub fn all() -> Result<Vec<(&'static str, Vec<Seed>)>, String> {
    let SspSeeds {
        archives,
        ssds,
        ssvs,
    } = ssp()?;
    Ok(vec![
        ("fmu_state_plant", states(Adapter::Plant)?),
        ("fmu_state_controller", states(Adapter::Controller)?),
        ("fmu_state_sensors", states(Adapter::Sensors)?),
        ("resource_plant", resources(Adapter::Plant)?),
        ("resource_controller", resources(Adapter::Controller)?),
        ("resource_sensors", resources(Adapter::Sensors)?),
        ("urdf", urdfs()?),
        ("ssp_archive", archives),
        ("ssd", ssds),
        ("ssv", ssvs),
        ("model_description", model_descriptions()?),
    ])
}
