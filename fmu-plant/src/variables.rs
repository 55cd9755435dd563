//! The plant's variable table, built from a robot file: what the binary
//! serves and what `modelDescription.xml` declares.

use crate::config::RobotFile;
use fmi_export::{ModelInfo, Table, TableBuilder, GENERATION_TOOL};
use model_description::{
    Capabilities, Causality, DefaultExperiment, Initial, ModelStructure, Unknown, VarType,
    Variability,
};

/// A per-link parameter of the contract's table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinkParam {
    M,
    L,
    Lc,
    I,
    K,
    J,
    B,
    Fv,
    Fc,
}

/// Which plant quantity a value reference designates. Indices are 0-based
/// joint numbers; `State(k)` indexes x = [q, dq, qf, dqf].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlantVar {
    State(usize),
    Derivative(usize),
    U(usize),
    TauL(usize),
    TauE(usize),
    Link(LinkParam, usize),
    G,
    CoulombVelocity,
    MaxStep,
}

/// Default maximum internal RK4 step of the Co-Simulation interface (s).
pub const DEFAULT_MAX_STEP: f64 = 1e-4;

const STATES: [(&str, &str, &str, &str); 4] = [
    (
        "q",
        "rad",
        "rad/s",
        "link angle (q = 0: hanging straight down)",
    ),
    ("dq", "rad/s", "rad/s2", "link velocity"),
    (
        "qf",
        "rad",
        "rad/s",
        "motor angle reflected to the link side",
    ),
    ("dqf", "rad/s", "rad/s2", "motor velocity"),
];

const LINK_PARAMS: [(LinkParam, &str, &str, &str); 9] = [
    (LinkParam::M, "m", "kg", "link mass"),
    (LinkParam::L, "l", "m", "link length, joint i to joint i+1"),
    (
        LinkParam::Lc,
        "lc",
        "m",
        "joint i to the link's centre of mass",
    ),
    (
        LinkParam::I,
        "I",
        "kg.m2",
        "link inertia about its centre of mass",
    ),
    (LinkParam::K, "K", "N.m/rad", "joint stiffness"),
    (LinkParam::J, "J", "kg.m2", "motor inertia (link side)"),
    (LinkParam::B, "B", "N.m.s/rad", "motor-side viscous damping"),
    (
        LinkParam::Fv,
        "Fv",
        "N.m.s/rad",
        "link-side viscous friction",
    ),
    (
        LinkParam::Fc,
        "Fc",
        "N.m",
        "link-side Coulomb friction (smoothed by tanh(dq/coulomb_velocity))",
    ),
];

fn link_value(file: &RobotFile, p: LinkParam, i: usize) -> f64 {
    let l = &file.link[i];
    match p {
        LinkParam::M => l.m,
        LinkParam::L => l.l,
        LinkParam::Lc => l.lc,
        LinkParam::I => l.I,
        LinkParam::K => l.K,
        LinkParam::J => l.J,
        LinkParam::B => l.B,
        LinkParam::Fv => l.Fv,
        LinkParam::Fc => l.Fc,
    }
}

/// The variable table of the plant described by `file`.
pub fn table(file: &RobotFile) -> Table<PlantVar> {
    let n = file.link.len();
    let robot = file.robot();
    let mut b = TableBuilder::default();
    let deg = |unit: &str| match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        _ => None,
    };

    // States (outputs), then their derivatives.
    let mut state_index = vec![0; 4 * n];
    for (block, (name, unit, _, what)) in STATES.iter().enumerate() {
        for i in 0..n {
            let k = block * n + i;
            state_index[k] = b.add(
                format!("{name}[{}]", i + 1),
                format!("{what}, joint {}", i + 1),
                Causality::Output,
                Variability::Continuous,
                Some(Initial::Exact),
                VarType::Real {
                    unit: Some(unit),
                    display_unit: deg(unit),
                    start: Some(0.0),
                    min: None,
                    max: None,
                    derivative: None,
                },
                PlantVar::State(k),
            );
        }
    }
    let mut der_index = vec![0; 4 * n];
    for (block, (name, _, dunit, what)) in STATES.iter().enumerate() {
        for i in 0..n {
            let k = block * n + i;
            der_index[k] = b.add(
                format!("der({name}[{}])", i + 1),
                format!("time derivative of the {what}, joint {}", i + 1),
                Causality::Local,
                Variability::Continuous,
                None,
                VarType::Real {
                    unit: Some(dunit),
                    display_unit: deg(dunit),
                    start: None,
                    min: None,
                    max: None,
                    derivative: Some(state_index[k]),
                },
                PlantVar::Derivative(k),
            );
        }
    }
    let u_index: Vec<usize> = (0..n)
        .map(|i| {
            b.input(
                format!("u[{}]", i + 1),
                format!("motor torque, joint {}", i + 1),
                Some("N.m"),
                0.0,
                PlantVar::U(i),
            )
        })
        .collect();
    let tau_l_index: Vec<usize> = (0..n)
        .map(|i| {
            b.input(
                format!("tau_L[{}]", i + 1),
                format!("link-side disturbance torque, joint {}", i + 1),
                Some("N.m"),
                0.0,
                PlantVar::TauL(i),
            )
        })
        .collect();
    let tau_e_index: Vec<usize> = (0..n)
        .map(|i| {
            b.input(
                format!("tau_E[{}]", i + 1),
                format!("motor-side disturbance torque, joint {}", i + 1),
                Some("N.m"),
                0.0,
                PlantVar::TauE(i),
            )
        })
        .collect();
    for (p, name, unit, what) in LINK_PARAMS {
        for i in 0..n {
            b.parameter(
                format!("{name}[{}]", i + 1),
                format!("{what}, link {}", i + 1),
                Some(unit),
                link_value(file, p, i),
                PlantVar::Link(p, i),
            );
        }
    }
    b.parameter("g", "gravity (along -y)", Some("m/s2"), file.g, PlantVar::G);
    b.parameter(
        "coulomb_velocity",
        "velocity scale of the Coulomb friction smoothing Fc tanh(dq/coulomb_velocity)",
        Some("rad/s"),
        robot.coulomb_velocity,
        PlantVar::CoulombVelocity,
    );
    b.parameter(
        "max_step",
        "Co-Simulation: largest internal RK4 step; a communication step h is split into ceil(h/max_step) equal steps",
        Some("s"),
        DEFAULT_MAX_STEP,
        PlantVar::MaxStep,
    );

    // Dependencies in continuous-time mode (knowns: states and inputs).
    let q = |i: usize| state_index[i];
    let dq = |i: usize| state_index[n + i];
    let qf = |i: usize| state_index[2 * n + i];
    let dqf = |i: usize| state_index[3 * n + i];
    let outputs = state_index
        .iter()
        .map(|&s| Unknown {
            index: s,
            dependencies: Some(vec![s]),
        })
        .collect();
    let mut derivatives: Vec<Unknown> = (0..n)
        .map(|i| Unknown {
            index: der_index[i],
            dependencies: Some(vec![dq(i)]),
        })
        .collect();
    // Link accelerations couple through M(q)^-1: every q, dq, qf, tau_L.
    let mut coupled: Vec<usize> = (0..n).flat_map(|j| [q(j), dq(j), qf(j)]).collect();
    coupled.extend(tau_l_index.iter().copied());
    coupled.sort_unstable();
    for i in 0..n {
        derivatives.push(Unknown {
            index: der_index[n + i],
            dependencies: Some(coupled.clone()),
        });
    }
    for i in 0..n {
        derivatives.push(Unknown {
            index: der_index[2 * n + i],
            dependencies: Some(vec![dqf(i)]),
        });
    }
    for i in 0..n {
        let mut d = vec![q(i), qf(i), dqf(i), u_index[i], tau_e_index[i]];
        d.sort_unstable();
        derivatives.push(Unknown {
            index: der_index[3 * n + i],
            dependencies: Some(d),
        });
    }
    // At initialization the derivatives also depend on the parameters:
    // no dependencies attribute = depends on all knowns.
    let initial_unknowns = der_index
        .iter()
        .map(|&d| Unknown {
            index: d,
            dependencies: None,
        })
        .collect();

    let model_identifier = file
        .model_identifier
        .clone()
        .unwrap_or_else(|| "FlexJointPlant".to_string());
    let description = file.description.clone().unwrap_or_else(|| {
        format!("{n}-link planar flexible-joint robot, M(q)q'' + V q' + G + F + K q + tau_L = K qf, J qf'' + B qf' + K(qf - q) + tau_E = u")
    });
    b.finish(
        ModelInfo {
            model_name: model_identifier.clone(),
            model_identifier,
            description,
            capabilities: Capabilities {
                model_exchange: true,
                co_simulation: true,
                can_get_and_set_fmu_state: true,
                can_serialize_fmu_state: true,
                can_handle_variable_communication_step_size: true,
                provides_directional_derivative: false,
            },
            default_experiment: Some(DefaultExperiment {
                start_time: 0.0,
                stop_time: 10.0,
                tolerance: None,
                step_size: 1e-3,
            }),
        },
        ModelStructure {
            outputs,
            derivatives,
            initial_unknowns,
        },
        GENERATION_TOOL,
    )
}
