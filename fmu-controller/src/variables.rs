//! The controllers' variable table: the inputs and outputs of the contract
//! and the parameters of [`crate::params`].

use crate::params::ArchiveKind;
use flexjoint_control::{ControllerParams, N_SIGNALS, SIGNALS};
use fmi_export::{ModelInfo, ParamTable, Table, TableBuilder};
use model_description::{
    Capabilities, Causality, Initial, ModelStructure, Unknown, VarType, Variability,
};

/// Which controller quantity a value reference designates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CtrlVar {
    /// Index into the inputs q, dq, qf, dqf, q_ref, dq_ref, ddq_ref (n each).
    Input(usize),
    /// `t_meas`, the time the measured inputs were taken.
    Stamp,
    U(usize),
    QD(usize),
    E(usize),
    /// The reference the law tracks (the shaped start, else q_d).
    QCmd(usize),
    /// The count of samples with a held measurement (Integer).
    Dropouts,
    /// Slot in the parameter table.
    Param(usize),
}

/// The table of an archive of `kind` with the parameters' start values of `s`.
pub fn table(
    model_identifier: &str,
    kind: ArchiveKind,
    params: &ParamTable<ControllerParams>,
    s: &ControllerParams,
) -> Table<CtrlVar> {
    let n = s.n;
    let mut b = TableBuilder::default();
    let mut input_index = vec![0; N_SIGNALS * n];
    for (k, (name, unit, what)) in SIGNALS.iter().enumerate() {
        for i in 0..n {
            let index = b.add(
                format!("{name}[{}]", i + 1),
                format!(
                    "{what}, joint {}; NaN or INF: a dropout (dropout_policy)",
                    i + 1
                ),
                Causality::Input,
                Variability::Continuous,
                None,
                VarType::real_displayed(unit, Some(0.0)),
                CtrlVar::Input(k * n + i),
            );
            b.admit_non_finite(index);
            input_index[k * n + i] = index;
        }
    }
    let stamp_index = b.add(
        "t_meas",
        "time the measured inputs were taken (JointSensors' t_meas): the prediction starts there; a value outside the last 32 communication steps (the default -INF, an unconnected input) means taken at the communication point they are set at",
        Causality::Input,
        Variability::Continuous,
        None,
        VarType::real(Some("s"), Some(f64::NEG_INFINITY)),
        CtrlVar::Stamp,
    );
    b.admit_non_finite(stamp_index);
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
            "motor torque command until the next communication point (output_timing: sampled, from the inputs set before the last step; feedthrough, from the inputs set at this point)",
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
    let dropouts_index = b.add(
        "dropouts",
        "communication points so far at which a measured input was not finite and its last valid value was used",
        Causality::Output,
        Variability::Discrete,
        Some(Initial::Calculated),
        VarType::Integer {
            start: None,
            min: None,
            max: None,
        },
        CtrlVar::Dropouts,
    );
    params.declare(&mut b, s, CtrlVar::Param);

    let mut knowns = input_index.clone();
    knowns.push(stamp_index);
    let q = |i: usize| input_index[i];
    let q_ref = |i: usize| input_index[4 * n + i];
    let mut outputs = Vec::new();
    // u: the dependencies of the feedthrough timing (the paper's law, or
    // output_timing = 2); with the sampled timing u depends on no input at
    // the same point, which this upper bound covers.
    for &u in &u_index {
        outputs.push(Unknown::on(u, knowns.clone()));
    }
    for (i, &d) in qd_index.iter().enumerate() {
        outputs.push(Unknown::on(d, vec![q_ref(i)]));
    }
    for (i, &e) in e_index.iter().enumerate() {
        outputs.push(Unknown::on(e, vec![q(i), q_ref(i)]));
    }
    for &c in &qcmd_index {
        // The plan starts from the measured state at the first sample.
        outputs.push(Unknown::on(c, knowns.clone()));
    }
    outputs.push(Unknown::on(dropouts_index, input_index.clone()));
    let initial_unknowns = u_index
        .iter()
        .chain(&qd_index)
        .chain(&e_index)
        .chain(&qcmd_index)
        .chain([&dropouts_index])
        .map(|&i| Unknown::on_all(i))
        .collect();
    let description = match kind {
        ArchiveKind::RnnDsc => format!(
            "RNN-based dynamic surface controller with embedded H-infinity term for {n} flexible joint(s): law 1 (default) the singular-perturbation RNN-DSC for a real loop, law 2 the paper's (two recurrent networks, DSC steps (22)-(34), robust term (39), adaptive laws (37)-(38))"
        ),
        ArchiveKind::Composite => format!(
            "Composite (singular-perturbation) controller u = u_s + K_v (dq - dqf) for {n} flexible joint(s), slow law PD + gravity or computed torque"
        ),
    };
    let info = ModelInfo::adapter(
        model_identifier,
        description,
        Capabilities::CO_SIMULATION,
        1e-3,
    );
    let derivatives = vec![];
    b.finish(
        info,
        ModelStructure {
            outputs,
            derivatives,
            initial_unknowns,
        },
    )
}
