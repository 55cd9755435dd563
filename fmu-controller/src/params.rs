//! The controllers' parameters as FMU variables: one definition list per
//! control law, from which the variable table, the stored values and the
//! math crate's parameter structs are all derived.

use rnn_dsc::{CompositeParams, InitScales, RnnDscParams, SineReference, SlowLaw};
use rnn_dsc::{FilterInit, ParamError};

/// FMI base type of a parameter; values are stored as f64 (exact for
/// the i32 and Boolean values FMI carries).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real(Option<&'static str>),
    Integer,
    Boolean,
}

/// One parameter (per joint if `per_joint`: `name[1]` ... `name[n]`).
pub struct ParamDef {
    pub name: &'static str,
    pub description: &'static str,
    pub kind: Kind,
    pub per_joint: bool,
}

const fn real(
    name: &'static str,
    unit: &'static str,
    per_joint: bool,
    description: &'static str,
) -> ParamDef {
    ParamDef {
        name,
        description,
        kind: Kind::Real(Some(unit)),
        per_joint,
    }
}

const fn number(name: &'static str, per_joint: bool, description: &'static str) -> ParamDef {
    ParamDef {
        name,
        description,
        kind: Kind::Real(None),
        per_joint,
    }
}

/// Parameters every controller has: the built-in reference and the limit.
pub const COMMON: &[ParamDef] = &[
    ParamDef {
        name: "external_reference",
        description: "false: built-in q_d = ref_offset + ref_amplitude sin(ref_omega t + ref_phase); true: q_ref, dq_ref, ddq_ref inputs",
        kind: Kind::Boolean,
        per_joint: false,
    },
    real("ref_amplitude", "rad", true, "amplitude of the built-in reference"),
    real("ref_omega", "rad/s", true, "angular frequency of the built-in reference"),
    real("ref_phase", "rad", true, "phase of the built-in reference"),
    real("ref_offset", "rad", true, "offset of the built-in reference"),
    real("u_max", "N.m", true, "torque limit: |u| <= u_max at every instant (the command is clipped; INF: no limit)"),
];

/// Default torque limit: none (the paper's law is unlimited).
pub const DEFAULT_U_MAX: f64 = f64::INFINITY;

/// Parameters of the RNN-based DSC (names as in the contract).
pub const RNN_DSC: &[ParamDef] = &[
    number("gamma", false, "H-infinity attenuation level; v = -(1/2 + 1/(2 gamma^2) + Lambda) s, eq. (39)"),
    real("tau2", "s", false, "time constant of the first DSC filter, eq. (24)"),
    real("tau3", "s", false, "time constant of the second DSC filter, eq. (28)"),
    real("tau4", "s", false, "time constant of the third DSC filter, eq. (31)"),
    number("Gamma1", false, "adaptation gain of network 1, eq. (37)"),
    number("Gamma2", false, "adaptation gain of network 2, eq. (38)"),
    number("gain_omega", false, "multiplier of Gamma_i on the output-layer weights omega (1 = as printed)"),
    number("gain_vartheta", false, "multiplier of Gamma_i on the input-to-hidden weights vartheta (1 = as printed)"),
    number("gain_alpha", false, "multiplier of Gamma_i on the self-feedback weights alpha (1 = as printed)"),
    number("alpha_max", false, "projection bound |alpha_j| <= alpha_max on the self-feedback weights (INF: none)"),
    number("omega_max", false, "projection bound on the norm of each output's weight vector (INF: none)"),
    number("init_omega", false, "initial output weights uniform in [-init_omega, init_omega]"),
    number("init_vartheta", false, "initial input-to-hidden weights uniform in [-init_vartheta, init_vartheta]"),
    number("init_alpha", false, "initial self-feedback weights uniform in [-init_alpha, init_alpha]"),
    ParamDef {
        name: "hidden",
        description: "hidden neurons per network (n2)",
        kind: Kind::Integer,
        per_joint: false,
    },
    ParamDef {
        name: "seed",
        description: "seed of the random initial weights (SplitMix64)",
        kind: Kind::Integer,
        per_joint: false,
    },
    ParamDef {
        name: "filter_init",
        description: "DSC filter start: 1 = x_id(0) = x_bar_i(0) as in the paper, 2 = the measured state",
        kind: Kind::Integer,
        per_joint: false,
    },
    ParamDef {
        name: "command_filtered",
        description: "false: the paper's DSC with first-order filters; true: command-filtered variant (not in this version)",
        kind: Kind::Boolean,
        per_joint: false,
    },
    real("K_nom", "N.m/rad", true, "nominal joint stiffness of the state map x3 = K_nom qf, x4 = K_nom dqf"),
];

/// Parameters of the composite (singular-perturbation) baseline.
pub const COMPOSITE: &[ParamDef] = &[
    ParamDef {
        name: "law",
        description: "slow law: 1 = PD plus gravity compensation, 2 = computed torque",
        kind: Kind::Integer,
        per_joint: false,
    },
    real(
        "inertia",
        "kg.m2",
        true,
        "nominal rigid inertia I + J of the slow model",
    ),
    real(
        "mgl",
        "N.m",
        true,
        "nominal gravity coefficient Mgl of the slow model",
    ),
    real(
        "damping",
        "N.m.s/rad",
        true,
        "nominal viscous damping Fv + B of the slow model",
    ),
    real("omega_n", "1/s", true, "slow-loop natural frequency"),
    number("zeta", true, "slow-loop damping ratio"),
    real(
        "K_v",
        "N.m.s/rad",
        true,
        "fast-loop gain of u = u_s + K_v (dq - dqf)",
    ),
];

/// Which control law an FMU carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    RnnDsc,
    Composite,
}

impl Law {
    pub fn defs(self) -> &'static [ParamDef] {
        match self {
            Law::RnnDsc => RNN_DSC,
            Law::Composite => COMPOSITE,
        }
    }
}

/// Parameter values, stored flat: `COMMON` then the law's list, per-joint
/// entries expanded.
#[derive(Debug, Clone)]
pub struct ParamValues {
    pub n: usize,
    pub law: Law,
    pub values: Vec<f64>,
    /// Start of each definition's values (COMMON then the law's).
    offsets: Vec<usize>,
}

impl ParamValues {
    /// The defaults of the math crate for `n` joints.
    pub fn defaults(law: Law, n: usize) -> ParamValues {
        let defs = COMMON.iter().chain(law.defs());
        let mut offsets = Vec::new();
        let mut len = 0;
        for d in defs {
            offsets.push(len);
            len += if d.per_joint { n } else { 1 };
        }
        let mut p = ParamValues {
            n,
            law,
            values: vec![0.0; len],
            offsets,
        };
        let r = SineReference::default();
        p.set_all("ref_amplitude", r.amplitude);
        p.set_all("ref_omega", r.omega);
        p.set_all("ref_phase", r.phase);
        p.set_all("ref_offset", r.offset);
        p.set_all("u_max", DEFAULT_U_MAX);
        match law {
            Law::RnnDsc => {
                let d = RnnDscParams::for_joints(n, 100.0);
                for (name, v) in [
                    ("gamma", d.gamma),
                    ("tau2", d.tau2),
                    ("tau3", d.tau3),
                    ("tau4", d.tau4),
                    ("Gamma1", d.gamma1),
                    ("Gamma2", d.gamma2),
                    ("gain_omega", d.gain_omega),
                    ("gain_vartheta", d.gain_vartheta),
                    ("gain_alpha", d.gain_alpha),
                    ("alpha_max", d.alpha_max),
                    ("omega_max", d.omega_max),
                    ("init_omega", d.init.omega),
                    ("init_vartheta", d.init.vartheta),
                    ("init_alpha", d.init.alpha),
                    ("hidden", d.hidden as f64),
                    ("seed", d.seed as f64),
                    ("filter_init", d.filter_init.code() as f64),
                ] {
                    p.set_all(name, v);
                }
                for (i, k) in d.k_nom.iter().enumerate() {
                    *p.slot_mut("K_nom", i) = *k;
                }
            }
            Law::Composite => {
                let d = CompositeParams::single_link(SlowLaw::ComputedTorque);
                p.set_all("law", d.law.code() as f64);
                for (name, v) in [
                    ("inertia", d.inertia[0]),
                    ("mgl", d.mgl[0]),
                    ("damping", d.damping[0]),
                    ("omega_n", d.omega_n[0]),
                    ("zeta", d.zeta[0]),
                    ("K_v", d.k_v[0]),
                ] {
                    p.set_all(name, v);
                }
            }
        }
        p
    }

    /// All definitions in storage order.
    pub fn defs(&self) -> impl Iterator<Item = &'static ParamDef> {
        COMMON.iter().chain(self.law.defs())
    }

    fn index_of(&self, name: &str) -> (usize, &'static ParamDef) {
        self.defs()
            .enumerate()
            .find(|(_, d)| d.name == name)
            .map(|(i, d)| (self.offsets[i], d))
            .unwrap_or_else(|| panic!("no parameter {name}"))
    }

    /// Slot of `name` (joint `i` if per joint).
    pub fn slot(&self, name: &str, i: usize) -> usize {
        let (o, d) = self.index_of(name);
        if d.per_joint {
            o + i
        } else {
            o
        }
    }

    fn slot_mut(&mut self, name: &str, i: usize) -> &mut f64 {
        let s = self.slot(name, i);
        &mut self.values[s]
    }

    fn set_all(&mut self, name: &str, v: f64) {
        let (o, d) = self.index_of(name);
        let len = if d.per_joint { self.n } else { 1 };
        self.values[o..o + len].fill(v);
    }

    pub fn get(&self, name: &str) -> f64 {
        self.values[self.slot(name, 0)]
    }

    pub fn joints(&self, name: &str) -> Vec<f64> {
        let (o, _) = self.index_of(name);
        self.values[o..o + self.n].to_vec()
    }

    pub fn flag(&self, name: &str) -> bool {
        self.get(name) != 0.0
    }

    pub fn references(&self) -> Vec<SineReference> {
        (0..self.n)
            .map(|i| SineReference {
                amplitude: self.values[self.slot("ref_amplitude", i)],
                omega: self.values[self.slot("ref_omega", i)],
                phase: self.values[self.slot("ref_phase", i)],
                offset: self.values[self.slot("ref_offset", i)],
            })
            .collect()
    }

    /// Checks the common parameters; names the variable.
    pub fn validate_common(&self) -> Result<(), ParamError> {
        for name in ["ref_amplitude", "ref_omega", "ref_phase", "ref_offset"] {
            for (i, v) in self.joints(name).iter().enumerate() {
                if !v.is_finite() {
                    return Err(param_error(
                        format!("{name}[{}]", i + 1),
                        format!("must be finite, got {v}"),
                    ));
                }
            }
        }
        for (i, v) in self.joints("u_max").iter().enumerate() {
            if v.is_nan() || *v <= 0.0 {
                return Err(param_error(
                    format!("u_max[{}]", i + 1),
                    format!("must be > 0 (INF: no limit), got {v}"),
                ));
            }
        }
        Ok(())
    }

    pub fn rnn_dsc(&self) -> Result<RnnDscParams, ParamError> {
        let int = |name: &str| -> Result<i64, ParamError> { Ok(self.get(name) as i64) };
        let hidden = int("hidden")?;
        if !(1..=1000).contains(&hidden) {
            return Err(param_error(
                "hidden",
                format!("must be in 1..=1000, got {hidden}"),
            ));
        }
        if self.flag("command_filtered") {
            return Err(param_error(
                "command_filtered",
                "the command-filtered variant is not available in this version; set it to false",
            ));
        }
        Ok(RnnDscParams {
            n: self.n,
            k_nom: self.joints("K_nom"),
            gamma: self.get("gamma"),
            tau2: self.get("tau2"),
            tau3: self.get("tau3"),
            tau4: self.get("tau4"),
            hidden: hidden as usize,
            gamma1: self.get("Gamma1"),
            gamma2: self.get("Gamma2"),
            gain_omega: self.get("gain_omega"),
            gain_vartheta: self.get("gain_vartheta"),
            gain_alpha: self.get("gain_alpha"),
            alpha_max: self.get("alpha_max"),
            omega_max: self.get("omega_max"),
            init: InitScales {
                omega: self.get("init_omega"),
                vartheta: self.get("init_vartheta"),
                alpha: self.get("init_alpha"),
            },
            seed: self.get("seed") as i64 as u64,
            filter_init: FilterInit::from_code(int("filter_init")? as i32)?,
        })
    }

    pub fn composite(&self) -> Result<CompositeParams, ParamError> {
        Ok(CompositeParams {
            n: self.n,
            law: SlowLaw::from_code(self.get("law") as i32)?,
            inertia: self.joints("inertia"),
            mgl: self.joints("mgl"),
            damping: self.joints("damping"),
            omega_n: self.joints("omega_n"),
            zeta: self.joints("zeta"),
            k_v: self.joints("K_v"),
        })
    }
}

fn param_error(variable: impl Into<String>, reason: impl Into<String>) -> ParamError {
    ParamError {
        variable: variable.into(),
        reason: reason.into(),
    }
}
