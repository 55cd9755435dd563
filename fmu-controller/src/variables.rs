//! The controllers' variable table (the contract's names and units).

use crate::params::{Kind, Law, ParamValues, Value};
use crate::N_SIGNALS;
use fmi_export::{ModelInfo, Table, TableBuilder, GENERATION_TOOL};
use model_description::{
    Capabilities, Causality, DefaultExperiment, Initial, ModelStructure, Unknown, VarType,
    Variability,
};

/// Which controller quantity a value reference designates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CtrlVar {
    /// Index into the inputs q, dq, qf, dqf, q_ref, dq_ref, ddq_ref (n each).
    Input(usize),
    U(usize),
    QD(usize),
    E(usize),
    /// The reference the law tracks (the shaped start, else q_d).
    QCmd(usize),
    /// Slot in the parameter values.
    Param(usize),
}

const SIGNALS: [(&str, &str, &str); N_SIGNALS] = [
    ("q", "rad", "measured link angle"),
    ("dq", "rad/s", "measured link velocity"),
    ("qf", "rad", "measured motor angle (link side)"),
    ("dqf", "rad/s", "measured motor velocity"),
    (
        "q_ref",
        "rad",
        "external reference angle (used when external_reference)",
    ),
    (
        "dq_ref",
        "rad/s",
        "external reference velocity (used when external_reference)",
    ),
    (
        "ddq_ref",
        "rad/s2",
        "external reference acceleration (used when external_reference)",
    ),
];

pub fn table(model_identifier: &str, p: &ParamValues) -> Table<CtrlVar> {
    let n = p.n;
    let mut b = TableBuilder::default();
    let mut input_index = vec![0; N_SIGNALS * n];
    for (k, (name, unit, what)) in SIGNALS.iter().enumerate() {
        for i in 0..n {
            input_index[k * n + i] = b.add(
                format!("{name}[{}]", i + 1),
                format!("{what}, joint {}", i + 1),
                Causality::Input,
                Variability::Continuous,
                None,
                VarType::real_displayed(unit, Some(0.0)),
                CtrlVar::Input(k * n + i),
            );
        }
    }
    let output = |b: &mut TableBuilder<CtrlVar>,
                  name: &str,
                  unit: &'static str,
                  what: &str,
                  i: usize,
                  tag| {
        b.add(
            format!("{name}[{}]", i + 1),
            format!("{what}, joint {}", i + 1),
            Causality::Output,
            Variability::Continuous,
            Some(Initial::Calculated),
            VarType::real_displayed(unit, None),
            tag,
        )
    };
    type Tag = fn(usize) -> CtrlVar;
    let outputs: [(&str, &'static str, &str, Tag); 4] = [
        (
            "u",
            "N.m",
            "motor torque command (direct feedthrough)",
            CtrlVar::U,
        ),
        ("q_d", "rad", "reference in use", CtrlVar::QD),
        ("e", "rad", "tracking error q - q_d", CtrlVar::E),
        (
            "q_cmd",
            "rad",
            "reference the law tracks: the shaped start (start_shaping), else q_d",
            CtrlVar::QCmd,
        ),
    ];
    let [u_index, qd_index, e_index, qcmd_index] = outputs.map(|(name, unit, what, tag)| {
        (0..n)
            .map(|i| output(&mut b, name, unit, what, i, tag(i)))
            .collect::<Vec<usize>>()
    });

    for slot in 0..p.len() {
        let (d, i) = p.entry(slot);
        let name = if d.per_joint {
            format!("{}[{}]", d.name, i + 1)
        } else {
            d.name.to_string()
        };
        let kind = match (d.kind(), p.value(slot)) {
            (Kind::Real(unit), Value::Real(v)) => VarType::real(unit, Some(v)),
            (Kind::Integer, Value::Integer(v)) => VarType::Integer {
                start: Some(v),
                min: None,
                max: None,
            },
            (Kind::Boolean, Value::Boolean(v)) => VarType::Boolean { start: Some(v) },
            (k, v) => unreachable!("{}: value {v:?} of a {k:?} parameter", d.name),
        };
        b.add(
            name,
            d.description,
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            kind,
            CtrlVar::Param(slot),
        );
    }

    let q = |i: usize| input_index[i];
    let q_ref = |i: usize| input_index[4 * n + i];
    let mut outputs = Vec::new();
    for &u in &u_index {
        outputs.push(Unknown {
            index: u,
            dependencies: Some(input_index.clone()),
        });
    }
    for (i, &d) in qd_index.iter().enumerate() {
        outputs.push(Unknown {
            index: d,
            dependencies: Some(vec![q_ref(i)]),
        });
    }
    for (i, &e) in e_index.iter().enumerate() {
        outputs.push(Unknown {
            index: e,
            dependencies: Some(vec![q(i), q_ref(i)]),
        });
    }
    for &c in &qcmd_index {
        // The plan starts from the measured state at the first sample.
        outputs.push(Unknown {
            index: c,
            dependencies: Some(input_index.clone()),
        });
    }
    let initial_unknowns = u_index
        .iter()
        .chain(&qd_index)
        .chain(&e_index)
        .chain(&qcmd_index)
        .map(|&index| Unknown {
            index,
            dependencies: None,
        })
        .collect();
    let description = match p.law {
        Law::RnnDsc => format!(
            "RNN-based dynamic surface controller with embedded H-infinity term for {n} flexible joint(s) (two recurrent networks, DSC steps (22)-(34), robust term (39), adaptive laws (37)-(38))"
        ),
        Law::Composite => format!(
            "Composite (singular-perturbation) controller u = u_s + K_v (dq - dqf) for {n} flexible joint(s), slow law PD + gravity or computed torque"
        ),
    };
    b.finish(
        ModelInfo {
            model_name: model_identifier.to_string(),
            model_identifier: model_identifier.to_string(),
            description,
            capabilities: Capabilities::CO_SIMULATION,
            default_experiment: Some(DefaultExperiment::new(10.0, 1e-4)),
        },
        ModelStructure {
            outputs,
            derivatives: vec![],
            initial_unknowns,
        },
        GENERATION_TOOL,
    )
}
