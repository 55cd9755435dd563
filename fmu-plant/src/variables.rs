//! The plant's variable table, built from a robot file: what the binary
//! serves and what `modelDescription.xml` declares.

use crate::params::{self, Stepping};
use flexjoint_dynamics::spatial::SpatialRobot;
use flexjoint_dynamics::RobotFile;
use fmi_export::{ModelInfo, Table, TableBuilder};
use model_description::{
    display_unit, Capabilities, Causality, Initial, ModelStructure, Unknown, VarType, Variability,
};

/// Which plant quantity a value reference designates. Indices are 0-based
/// joint numbers; `State(k)` indexes x = [q, dq, qf, dqf].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlantVar {
    State(usize),
    Derivative(usize),
    U(usize),
    TauL(usize),
    TauE(usize),
    /// Slot in the robot's parameter table ([`params::planar`], [`params::spatial`]).
    Robot(usize),
    /// Slot in the Co-Simulation settings' table ([`params::stepping`]).
    Stepping(usize),
}

impl PlantVar {
    /// The knowns of the directional derivative of `n` joints in the
    /// Jacobian's column order: the 4n states, then u, tau_L, tau_E.
    pub fn knowns(n: usize) -> Vec<PlantVar> {
        (0..4 * n)
            .map(PlantVar::State)
            .chain((0..n).map(PlantVar::U))
            .chain((0..n).map(PlantVar::TauL))
            .chain((0..n).map(PlantVar::TauE))
            .collect()
    }

    /// The 4n state derivatives, in the states' order.
    pub fn derivatives(n: usize) -> Vec<PlantVar> {
        (0..4 * n).map(PlantVar::Derivative).collect()
    }
}

const STATES: [(&str, &str, &str, &str); 4] = [
    ("q", "rad", "rad/s", "link angle"),
    ("dq", "rad/s", "rad/s2", "link velocity"),
    (
        "qf",
        "rad",
        "rad/s",
        "motor angle reflected to the link side",
    ),
    ("dqf", "rad/s", "rad/s2", "motor velocity"),
];

/// The value references of the states, derivatives and inputs.
struct Indices {
    state: Vec<usize>,
    der: Vec<usize>,
    u: Vec<usize>,
    tau_l: Vec<usize>,
    tau_e: Vec<usize>,
}

/// The variable table of the planar chain described by `file`.
pub fn table(file: &RobotFile) -> Table<PlantVar> {
    let n = file.link.len();
    let robot = file.robot();
    let mut b = TableBuilder::default();
    let ix = states_and_inputs(&mut b, n, "link angle (q = 0: hanging straight down)", &[]);
    params::planar(n).declare(&mut b, &robot, PlantVar::Robot);
    let default = format!("{n}-link planar flexible-joint robot, M(q)q'' + V q' + G + F + K q + tau_L = K qf, J qf'' + B qf' + K(qf - q) + tau_E = u");
    finish(b, file, &ix, default)
}

/// The variable table of the spatial arm `robot` described by `file`.
pub fn spatial_table(file: &RobotFile, robot: &SpatialRobot) -> Table<PlantVar> {
    let n = robot.n();
    let mut b = TableBuilder::default();
    let ix = states_and_inputs(
        &mut b,
        n,
        "joint angle (0: the URDF's zero position)",
        &file.start_angles(),
    );
    params::spatial(n).declare(&mut b, robot, PlantVar::Robot);
    let default = format!("{n}-joint spatial flexible-joint arm from URDF, M(q)q'' + C q' + G + F + K q + tau_L = K qf, J qf'' + B qf' + K(qf - q) + tau_E = u");
    finish(b, file, &ix, default)
}

/// States (outputs; `q` and `qf` start at `q0`, else 0), their derivatives, inputs.
fn states_and_inputs(
    b: &mut TableBuilder<PlantVar>,
    n: usize,
    q_what: &str,
    q0: &[f64],
) -> Indices {
    let mut state_index = vec![0; 4 * n];
    for (block, (name, unit, _, what)) in STATES.iter().enumerate() {
        let what = if block == 0 { q_what } else { what };
        for i in 0..n {
            let k = block * n + i;
            let start = if block == 0 || block == 2 {
                q0.get(i).copied().unwrap_or(0.0)
            } else {
                0.0
            };
            state_index[k] = b.add(
                format!("{name}[{}]", i + 1),
                format!("{what}, joint {}", i + 1),
                Causality::Output,
                Variability::Continuous,
                Some(Initial::Exact),
                VarType::real_displayed(unit, Some(start)),
                PlantVar::State(k),
            );
        }
    }
    let mut der_index = vec![0; 4 * n];
    for (block, (name, _, dunit, what)) in STATES.iter().enumerate() {
        let what = if block == 0 { q_what } else { what };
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
                    display_unit: display_unit(dunit),
                    start: None,
                    min: None,
                    max: None,
                    derivative: Some(state_index[k]),
                },
                PlantVar::Derivative(k),
            );
        }
    }
    let mut inputs = |name: &str, what: &str, tag: fn(usize) -> PlantVar| -> Vec<usize> {
        (0..n)
            .map(|i| {
                b.add(
                    format!("{name}[{}]", i + 1),
                    format!("{what}, joint {}", i + 1),
                    Causality::Input,
                    Variability::Continuous,
                    None,
                    VarType::real(Some("N.m"), Some(0.0)),
                    tag(i),
                )
            })
            .collect()
    };
    let u_index = inputs("u", "motor torque", PlantVar::U);
    let tau_l_index = inputs("tau_L", "link-side disturbance torque", PlantVar::TauL);
    let tau_e_index = inputs("tau_E", "motor-side disturbance torque", PlantVar::TauE);
    Indices {
        state: state_index,
        der: der_index,
        u: u_index,
        tau_l: tau_l_index,
        tau_e: tau_e_index,
    }
}

/// The common tail: the Co-Simulation settings, the model structure.
fn finish(
    mut b: TableBuilder<PlantVar>,
    file: &RobotFile,
    ix: &Indices,
    default_description: String,
) -> Table<PlantVar> {
    let n = ix.u.len();
    let (state_index, der_index, u_index, tau_l_index, tau_e_index) =
        (&ix.state, &ix.der, &ix.u, &ix.tau_l, &ix.tau_e);
    params::stepping().declare(&mut b, &Stepping::default(), PlantVar::Stepping);

    // Dependencies in continuous-time mode (knowns: states and inputs).
    let q = |i: usize| state_index[i];
    let dq = |i: usize| state_index[n + i];
    let qf = |i: usize| state_index[2 * n + i];
    let dqf = |i: usize| state_index[3 * n + i];
    let outputs = state_index
        .iter()
        .map(|&s| Unknown::on(s, vec![s]))
        .collect();
    let mut derivatives: Vec<Unknown> = (0..n)
        .map(|i| Unknown::on(der_index[i], vec![dq(i)]))
        .collect();
    // Link accelerations couple through M(q)^-1: every q, dq, qf, tau_L.
    let mut coupled: Vec<usize> = (0..n).flat_map(|j| [q(j), dq(j), qf(j)]).collect();
    coupled.extend(tau_l_index.iter().copied());
    coupled.sort_unstable();
    for i in 0..n {
        derivatives.push(Unknown::on(der_index[n + i], coupled.clone()));
    }
    for i in 0..n {
        derivatives.push(Unknown::on(der_index[2 * n + i], vec![dqf(i)]));
    }
    for i in 0..n {
        let mut d = vec![q(i), qf(i), dqf(i), u_index[i], tau_e_index[i]];
        d.sort_unstable();
        derivatives.push(Unknown::on(der_index[3 * n + i], d));
    }
    // At initialization the derivatives also depend on the parameters:
    // no dependencies attribute = depends on all knowns.
    let initial_unknowns = der_index.iter().map(|&i| Unknown::on_all(i)).collect();

    let model_identifier = file
        .model_identifier
        .clone()
        .unwrap_or_else(|| "FlexJointPlant".to_string());
    let description = file.description.clone().unwrap_or(default_description);
    let info = ModelInfo::adapter(&model_identifier, description, Capabilities::ALL, 1e-3);
    b.finish(
        info,
        ModelStructure {
            outputs,
            derivatives,
            initial_unknowns,
        },
    )
}
