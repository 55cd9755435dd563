//! The SSP archives of `cargo xtask bundle`: the closed loops of the
//! contract as SSP 1.0 systems (`target/ssp/<NAME>.ssp`), each one entry of
//! [`default_systems`] (or [`robot_loop`] for a `--robot` build).
//!
//! An archive holds `SystemStructure.ssd`, the FMUs under `resources/` and
//! one parameter set `resources/<component>.ssv` per component with the
//! values that differ from its FMU's defaults (empty where there are none). Connectors (kind, type, unit)
//! and the unit definitions come from the FMUs' own model descriptions (all
//! outputs, the inputs that connections drive);
//! connections are declared per signal and expanded per joint.

use crate::root;
use ssp::fmu::Interface;
use ssp::{
    Component, Connection, Connector, Connectors, DefaultExperiment, Parameter, ParameterBinding,
    ParameterBindings, ParameterSet, ParameterValue, SystemStructure, FMU_TYPE, SSV_TYPE,
};
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

/// Signals from one component to another: (output stem, input stem), each
/// connected for joints 1..=n as `stem[i]`, and scalar (output, input) pairs.
pub struct Link {
    pub from: &'static str,
    pub to: &'static str,
    pub signals: &'static [(&'static str, &'static str)],
    pub scalars: &'static [(&'static str, &'static str)],
}

/// One system to write.
pub struct SystemSpec {
    /// Archive name (`<name>.ssp`) and the SSD's system name.
    pub name: String,
    /// Component name and archive id under target/fmu/, in the SSD's order.
    pub components: Vec<(&'static str, String)>,
    pub links: &'static [Link],
    /// Values that differ from the FMUs' defaults, per component.
    pub parameters: Vec<(&'static str, &'static str, ParameterValue)>,
}

const STATES: &[(&str, &str)] = &[("q", "q"), ("dq", "dq"), ("qf", "qf"), ("dqf", "dqf")];

/// The contract's loop: plant outputs -> controller inputs, u -> plant.
pub const PLANT_CONTROLLER: &[Link] = &[
    Link {
        from: "plant",
        to: "controller",
        signals: STATES,
        scalars: &[],
    },
    Link {
        from: "controller",
        to: "plant",
        signals: &[("u", "u")],
        scalars: &[],
    },
];

/// Plant -> JointSensors -> controller -> plant (the sensor FMU's
/// measured outputs carry the plant's names with the suffix `_meas`).
pub const PLANT_SENSORS_CONTROLLER: &[Link] = &[
    Link {
        from: "plant",
        to: "sensors",
        signals: STATES,
        scalars: &[],
    },
    Link {
        from: "sensors",
        to: "controller",
        signals: &[
            ("q_meas", "q"),
            ("dq_meas", "dq"),
            ("qf_meas", "qf"),
            ("dqf_meas", "dqf"),
        ],
        // The measurement's time: the controller knows its age in any
        // master's orchestration.
        scalars: &[("t_meas", "t_meas")],
    },
    Link {
        from: "controller",
        to: "plant",
        signals: &[("u", "u")],
        scalars: &[],
    },
];

fn loop_of(name: &str, controller: &str, plant: &str) -> SystemSpec {
    SystemSpec {
        name: name.into(),
        components: vec![("controller", controller.into()), ("plant", plant.into())],
        links: PLANT_CONTROLLER,
        parameters: Vec::new(),
    }
}

/// The systems of the default bundle whose FMUs are among `available`
/// (archive ids just written).
pub fn default_systems(available: &[String]) -> Vec<SystemSpec> {
    let mut v = vec![
        loop_of("FlexJointLoop", "RnnDscController", "FlexJointPlant"),
        loop_of(
            "FlexJointLoopComposite",
            "CompositeController",
            "FlexJointPlant",
        ),
        loop_of("FlexJointLoop2", "RnnDscController2", "FlexJointPlant2"),
        robot_loop(crate::bundle::THREE_LINK_ID),
        robot_loop_composite(crate::bundle::THREE_LINK_ID),
        robot_loop(crate::bundle::ARM7_ID),
        robot_loop_composite(crate::bundle::ARM7_ID),
        robot_loop_sensors(crate::bundle::THREE_LINK_ID, false),
        robot_loop_sensors(crate::bundle::THREE_LINK_ID, true),
        robot_loop_sensors(crate::bundle::ARM7_ID, false),
        robot_loop_sensors(crate::bundle::ARM7_ID, true),
        SystemSpec {
            name: "FlexJointLoopSensors".into(),
            components: vec![
                ("controller", "RnnDscController".into()),
                ("sensors", "JointSensors".into()),
                ("plant", "FlexJointPlant".into()),
            ],
            links: PLANT_SENSORS_CONTROLLER,
            parameters: Vec::new(),
        },
    ];
    v.retain(|s| s.components.iter().all(|(_, id)| available.contains(id)));
    v
}

/// `<ID>_Loop`: the RNN-DSC controller of a robot-file build on its plant.
pub fn robot_loop(id: &str) -> SystemSpec {
    loop_of(&format!("{id}_Loop"), &format!("{id}_RnnDsc"), id)
}

/// `<ID>_Loop_Composite`: the composite controller of a robot-file build on its plant.
pub fn robot_loop_composite(id: &str) -> SystemSpec {
    loop_of(
        &format!("{id}_Loop_Composite"),
        &format!("{id}_Composite"),
        id,
    )
}

/// `<ID>_Loop_Sensors` (`<ID>_Loop_Composite_Sensors` for the composite):
/// a robot-file build's controller behind its `<ID>_Sensors` archive (the
/// sensors' defaults: 2^18 counts, noise), the measurement's time wired.
pub fn robot_loop_sensors(id: &str, composite: bool) -> SystemSpec {
    let (name, controller) = if composite {
        (
            format!("{id}_Loop_Composite_Sensors"),
            format!("{id}_Composite"),
        )
    } else {
        (format!("{id}_Loop_Sensors"), format!("{id}_RnnDsc"))
    };
    SystemSpec {
        name,
        components: vec![
            ("controller", controller),
            ("sensors", format!("{id}_Sensors")),
            ("plant", id.into()),
        ],
        links: PLANT_SENSORS_CONTROLLER,
        parameters: Vec::new(),
    }
}

/// The systems of a robot-file build: both controllers on the plant, and
/// both behind the build's sensors.
pub fn robot_loops(id: &str) -> Vec<SystemSpec> {
    vec![
        robot_loop(id),
        robot_loop_composite(id),
        robot_loop_sensors(id, false),
        robot_loop_sensors(id, true),
    ]
}

/// `modelDescription.xml` of an archive.
pub(crate) fn model_description(fmu: &Path) -> Result<String, String> {
    let shown = fmu.display();
    let file = fs::File::open(fmu).map_err(|e| format!("{shown}: {e}"))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{shown}: {e}"))?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{shown}: modelDescription.xml: {e}"))?;
    let mut text = String::new();
    entry
        .read_to_string(&mut text)
        .map_err(|e| format!("{shown}: {e}"))?;
    Ok(text)
}

/// The number of joints of a component: its `u[i]` or `q[i]` connectors.
fn joints(connectors: &[Connector]) -> usize {
    let count = |stem: &str| {
        (1..)
            .take_while(|i| {
                let name = format!("{stem}[{i}]");
                connectors.iter().any(|c| c.name == name)
            })
            .count()
    };
    count("u").max(count("q"))
}

/// The SSD and the parameter sets of a system (file name, text), from the
/// archives in `fmu_dir`.
pub fn structure(
    spec: &SystemSpec,
    fmu_dir: &Path,
) -> Result<(SystemStructure, Vec<(String, String)>), String> {
    let mut ssd = SystemStructure::new(&spec.name);
    ssd.default_experiment = Some(DefaultExperiment {
        start_time: 0.0,
        stop_time: 10.0,
    });
    let mut interfaces = Vec::new();
    let mut files = Vec::new();
    for (name, id) in &spec.components {
        let path = fmu_dir.join(format!("{id}.fmu"));
        let md = Interface::parse(&model_description(&path)?, &path.display().to_string())
            .map_err(|e| e.to_string())?;
        for u in &md.units {
            if !ssd.units.units.iter().any(|x| x.name == u.name) {
                ssd.units.units.push(u.clone());
            }
        }
        let params: Vec<Parameter> = spec
            .parameters
            .iter()
            .filter(|(c, _, _)| c == name)
            .map(|(_, n, v)| Parameter {
                name: n.to_string(),
                value: v.clone(),
            })
            .collect();
        // Every component gets its parameter set, empty where the loop
        // runs at the FMU's defaults: the file a user edits.
        let file = format!("resources/{name}.ssv");
        files.push((file.clone(), ParameterSet::new(name, params).to_xml()));
        let bindings = ParameterBindings {
            bindings: vec![ParameterBinding {
                binding_type: Some(SSV_TYPE.into()),
                source: file,
            }],
        };
        let connectors = md.connectors();
        ssd.system.elements.components.push(Component {
            name: name.to_string(),
            component_type: Some(FMU_TYPE.into()),
            source: format!("resources/{id}.fmu"),
            connectors: Connectors {
                connectors: connectors.clone(),
            },
            parameter_bindings: bindings,
        });
        interfaces.push((*name, connectors));
    }
    let find = |name: &str| {
        interfaces
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, c)| c)
            .ok_or_else(|| format!("{}: no component {name}", spec.name))
    };
    let n = joints(find("plant")?);
    for link in spec.links {
        let (from, to) = (find(link.from)?, find(link.to)?);
        let per_joint = link.signals.iter().flat_map(|(out, inp)| {
            (1..=n).map(move |i| (format!("{out}[{i}]"), format!("{inp}[{i}]")))
        });
        let scalars = link
            .scalars
            .iter()
            .map(|(out, inp)| (out.to_string(), inp.to_string()));
        for (a, b) in per_joint.chain(scalars) {
            {
                let has = |cs: &[Connector], name: &str, kind| {
                    cs.iter().any(|c| c.name == name && c.kind == kind)
                };
                if !has(from, &a, ssp::Kind::Output) || !has(to, &b, ssp::Kind::Input) {
                    return Err(format!(
                        "{}: {}.{a} -> {}.{b}: not an output and an input of the FMUs",
                        spec.name, link.from, link.to
                    ));
                }
                ssd.system.connections.connections.push(Connection {
                    start_element: link.from.into(),
                    start_connector: a,
                    end_element: link.to.into(),
                    end_connector: b,
                });
            }
        }
    }
    // Only the inputs the system drives are declared: fmpy 0.3.32's
    // `get_connections` (fmpy/ssp/ssd.py) connects a declared input that no
    // connection drives to the start of the previous connection found (the
    // loop variable is not reset), which fed u into the plant's tau_L and
    // tau_E. Every output stays declared, for masters to record.
    let driven = ssd.system.connections.connections.clone();
    for c in &mut ssd.system.elements.components {
        c.connectors.connectors.retain(|k| {
            k.kind != ssp::Kind::Input
                || driven
                    .iter()
                    .any(|d| d.end_element == c.name && d.end_connector == k.name)
        });
    }
    Ok((ssd, files))
}

/// Writes `target/ssp/<name>.ssp` for each system; returns the paths.
pub fn write_all(specs: &[SystemSpec]) -> Result<Vec<PathBuf>, String> {
    let fmu_dir = root().join("target/fmu");
    let out_dir = root().join("target/ssp");
    fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mut written = Vec::new();
    for spec in specs {
        let (ssd, files) = structure(spec, &fmu_dir)?;
        let path = out_dir.join(format!("{}.ssp", spec.name));
        crate::bundle::write_zip(&path, |add| {
            add("SystemStructure.ssd", ssd.to_xml().as_bytes())?;
            for (name, text) in &files {
                add(name, text.as_bytes())?;
            }
            let mut sources: Vec<&str> =
                spec.components.iter().map(|(_, id)| id.as_str()).collect();
            sources.sort_unstable();
            sources.dedup();
            for id in sources {
                let fmu = fmu_dir.join(format!("{id}.fmu"));
                let data = fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
                add(&format!("resources/{id}.fmu"), &data)?;
            }
            Ok(())
        })?;
        eprintln!("xtask: wrote {}", path.display());
        written.push(path);
    }
    Ok(written)
}
