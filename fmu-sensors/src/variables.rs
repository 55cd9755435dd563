//! The sensors' variable table: inputs named as the plant's outputs, the
//! measured values as `<name>_meas[i]`, the measurement parameters of
//! [`crate::params`].

use flexjoint_sensors::{SensorParams, SIGNALS};
use fmi_export::{ModelInfo, ParamTable, Table, TableBuilder};
use model_description::{
    Capabilities, Causality, Initial, ModelStructure, Unknown, VarType, Variability,
};

/// Which sensor quantity a value reference designates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SensorVar {
    /// True signal k of `[q, dq, qf, dqf]`.
    Input(usize),
    /// Measured signal k of `[q, dq, qf, dqf]`.
    Output(usize),
    /// Slot in the parameter table.
    Param(usize),
    /// `t_meas`: when the inputs the outputs measure were set.
    Stamp,
}

/// Suffix of the measured outputs: `q[i]` in, `q_meas[i]` out.
pub const MEASURED_SUFFIX: &str = "_meas";

const WHAT: [&str; 4] = [
    "link angle",
    "link velocity",
    "motor angle (link side)",
    "motor velocity",
];

/// The unit of signal block `block` (its display unit is `deg` or `deg/s`).
fn unit(block: usize) -> &'static str {
    if block.is_multiple_of(2) {
        "rad"
    } else {
        "rad/s"
    }
}

/// The table of `n = p.n` joints with the parameters' start values of `p`.
pub fn table(
    model_identifier: &str,
    params: &ParamTable<SensorParams>,
    p: &SensorParams,
) -> Table<SensorVar> {
    let n = p.n;
    let mut b = TableBuilder::default();
    let inputs: Vec<usize> = (0..4 * n)
        .map(|k| {
            let (block, i) = (k / n, k % n + 1);
            b.add(
                format!("{}[{i}]", SIGNALS[block]),
                format!("true {} of joint {i} (the plant's output)", WHAT[block]),
                Causality::Input,
                Variability::Continuous,
                None,
                VarType::real_displayed(unit(block), Some(0.0)),
                SensorVar::Input(k),
            )
        })
        .collect();
    let outputs: Vec<usize> = (0..4 * n)
        .map(|k| {
            let (block, i) = (k / n, k % n + 1);
            let how = match block {
                0 | 2 => "encoder count (quantized, noisy, biased), delayed by delay_samples",
                _ => "velocity_source 1: the input with bias and noise; 2: the difference of the measured positions over the last communication step; delayed by delay_samples",
            };
            b.add(
                format!("{}{MEASURED_SUFFIX}[{i}]", SIGNALS[block]),
                format!("measured {} of joint {i}: {how}", WHAT[block]),
                Causality::Output,
                Variability::Continuous,
                Some(Initial::Calculated),
                VarType::real_displayed(unit(block), None),
                SensorVar::Output(k),
            )
        })
        .collect();
    let stamp = b.add(
        "t_meas",
        "time the measured outputs were taken: the communication point at which the inputs they measure were set (with delay_samples = d, those of d steps before); wire it to the controller's t_meas, which then knows the measurement's age in any master's orchestration",
        Causality::Output,
        Variability::Continuous,
        Some(Initial::Calculated),
        VarType::real(Some("s"), None),
        SensorVar::Stamp,
    );
    params.declare(&mut b, p, SensorVar::Param);

    // A measured position depends on its own input; a measured velocity on
    // its velocity input (velocity_source 1) or its position input (2). The
    // XML cannot depend on parameters: this is the union, and with
    // delay_samples >= 1 the outputs depend on no current input at all.
    let deps = |k: usize| -> Vec<usize> {
        if (k / n).is_multiple_of(2) {
            vec![inputs[k]]
        } else {
            vec![inputs[k - n], inputs[k]]
        }
    };
    let mut structure = ModelStructure {
        outputs: outputs
            .iter()
            .enumerate()
            .map(|(k, &index)| Unknown::on(index, deps(k)))
            .collect(),
        derivatives: vec![],
        initial_unknowns: outputs
            .iter()
            .chain([&stamp])
            .map(|&i| Unknown::on_all(i))
            .collect(),
    };
    // The stamp follows the time at which inputs are set, not their values.
    structure.outputs.push(Unknown::on(stamp, vec![]));
    let description = format!(
        "Joint sensors for {n} flexible joint(s): encoder quantization, white noise, bias and a delay of whole communication steps on q, dq, qf, dqf; velocities measured or differenced from the encoder positions"
    );
    let info = ModelInfo::adapter(
        model_identifier,
        description,
        Capabilities::CO_SIMULATION,
        1e-4,
    );
    b.finish(info, structure)
}
