//! The controllers' parameters as FMU variables: one definition list per
//! control law, from which the variable table, the stored values and the
//! math crate's parameter structs are all derived.

use rnn_dsc::{CfRnnDscParams, CompositeLimits, NominalJoint, StartParams};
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
    real("u_max", "N.m", true, "torque limit: |u| <= u_max at every instant (INF: no limit). RnnDsc with command_filtered = false and the composite law without K_i clip the command; the command-filtered law saturates inside its chain (the limit is its last filter); the composite's integrator has back-calculation anti-windup"),
    ParamDef {
        name: "start_shaping",
        description: "shaped start (default true for the single-joint RnnDsc, false for the composite law and n >= 2; used when every u_max is finite, the built-in reference is in use and, for RnnDsc, command_filtered = true): the law tracks q_cmd, the nominal model's best start from the measured state at the first sample under |u| <= start_margin u_max, joined to q_d by t0 + 1.2 start_time; q_d and e stay the requested trajectory",
        kind: Kind::Boolean,
        per_joint: false,
    },
    real("start_time", "s", false, "time after the first sample within which the planned start joins q_d (then a quintic fade of the small residual over start_time / 5)"),
    number("start_margin", false, "fraction of u_max the start plan may use on the nominal model (0 < start_margin <= 1)"),
    real("start_piece", "s", false, "length of the start plan's constant-torque pieces (start_time / start_piece a whole number <= 2000)"),
    number("start_smoothing", false, "weight rho of the torque rate in the plan's cost int (q - q_d)^2 dt + rho int (du/dt)^2 dt, in rad2.s2/(N.m)2 (0: the bang-bang bounded least-squares optimum)"),
    real("nom_I", "kg.m2", true, "nominal model: link inertia about the joint (start plan; the command-filtered law's compensating signal xi2 uses G1 = 1/nom_I)"),
    real("nom_J", "kg.m2", true, "nominal model: motor inertia (start plan; the command-filtered law's xi4 uses G2 = K_nom/nom_J)"),
    real("nom_K", "N.m/rad", true, "nominal model: joint stiffness (start plan)"),
    real("nom_Mgl", "N.m", true, "nominal model: gravity coefficient m g lc (start plan; linearised at the start angle)"),
    real("nom_Fv", "N.m.s/rad", true, "nominal model: link-side viscous friction (start plan)"),
    real("nom_B", "N.m.s/rad", true, "nominal model: motor-side viscous damping (start plan)"),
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
        description: "false: the paper's DSC with first-order filters (tau2..tau4, Gamma1, Gamma2; u is clipped to u_max); true: the command-filtered variant (Farrell et al. 2009): second-order command filters (cf_omega, cf_zeta), compensating signals xi, the limit u_max as the last filter, the networks adapting on the compensated errors with cf_Gamma1, cf_Gamma2, and the shaped start",
        kind: Kind::Boolean,
        per_joint: false,
    },
    real("cf_omega", "rad/s", false, "command-filtered variant: natural frequency of the three second-order command filters"),
    number("cf_zeta", false, "command-filtered variant: damping ratio of the command filters"),
    real("cf_kappa", "1/s", false, "command-filtered variant: decay rate of the compensating signals xi (the rate at which the error caused by the filters and the limit is removed); the virtual controls use -c v_i - cf_kappa xi_i"),
    number("cf_Gamma1", false, "command-filtered variant: adaptation gain of network 1 (replaces Gamma1; gain_* multipliers, projections and initial weights are shared)"),
    number("cf_Gamma2", false, "command-filtered variant: adaptation gain of network 2 (replaces Gamma2)"),
    number("cf_gain_vartheta", false, "command-filtered variant: multiplier of cf_Gamma_i on the input-to-hidden weights (replaces gain_vartheta; 0: the hidden layers keep their initial weights)"),
    number("cf_gain_alpha", false, "command-filtered variant: multiplier of cf_Gamma_i on the self-feedback weights (replaces gain_alpha)"),
    number("cf_rate4", false, "command-filtered variant: rate limit |x4c'| <= cf_rate4 of the last command filter (N.m/rad.rad/s2, K_nom times the motor acceleration; INF: none)"),
    ParamDef {
        name: "cf_adapt_compensated",
        description: "command-filtered variant: true (the design) adapts the networks on the compensated errors v2, v4; false on the raw z2, z4 (for studies: it winds up under saturation)",
        kind: Kind::Boolean,
        per_joint: false,
    },
    real("K_nom", "N.m/rad", true, "nominal joint stiffness of the state map x3 = K_nom qf, x4 = K_nom dqf"),
    number("gain_s2", true, "multiplier of the H-infinity gain c on the s2 surface of this joint, v2 = -c gain_s2 s2 - s1 (1 = the paper's law; robot-file builds lower it where G2/G1 < 10, math/control/STUDY.md I6)"),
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
    number(
        "K_i",
        true,
        "integral gain of the slow loop, u_I' = inertia K_i e + (u - u_unsat) / T_t (0: no integrator, the law is static)",
    ),
    real(
        "T_t",
        "s",
        true,
        "back-calculation (anti-windup) time constant of the integral term",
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
        let sp = StartParams::default();
        // The composite law's rigid-model feedforward cannot follow the planned start,
        // and on a coupled arm the per-joint plan misleads the command-filtered law
        // (STUDY.md, H): on by default only for the single-link RnnDsc.
        p.set_all(
            "start_shaping",
            if law == Law::RnnDsc && n == 1 {
                1.0
            } else {
                0.0
            },
        );
        p.set_all("start_time", sp.time);
        p.set_all("start_margin", sp.margin);
        p.set_all("start_piece", sp.piece);
        p.set_all("start_smoothing", sp.smoothing);
        for (i, nj) in NominalJoint::for_joints(n).iter().enumerate() {
            for (name, v) in [
                ("nom_I", nj.inertia),
                ("nom_J", nj.j),
                ("nom_K", nj.k),
                ("nom_Mgl", nj.mgl),
                ("nom_Fv", nj.fv),
                ("nom_B", nj.b),
            ] {
                *p.slot_mut(name, i) = v;
            }
        }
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
                p.set_all("gain_s2", 1.0);
                let cf = CfRnnDscParams::for_joints(n, 100.0, f64::INFINITY);
                for (name, v) in [
                    ("cf_omega", cf.omega),
                    ("cf_zeta", cf.zeta),
                    ("cf_kappa", cf.kappa),
                    ("cf_Gamma1", cf.base.gamma1),
                    ("cf_Gamma2", cf.base.gamma2),
                    ("cf_gain_vartheta", cf.base.gain_vartheta),
                    ("cf_gain_alpha", cf.base.gain_alpha),
                    ("cf_rate4", cf.rate4),
                    (
                        "cf_adapt_compensated",
                        f64::from(u8::from(cf.adapt_compensated)),
                    ),
                ] {
                    p.set_all(name, v);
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
                let l = CompositeLimits::none(1);
                p.set_all("K_i", l.k_i[0]);
                p.set_all("T_t", l.t_t[0]);
            }
        }
        p
    }

    /// Applies the `[defaults]` table of `controller.toml`: every key must be a
    /// parameter of this law, per-joint ones an array of `n` values. The result is then
    /// validated like at initialization, so a bad value fails at instantiation with the
    /// key named (`defaults.KEY: ...`).
    pub fn apply_defaults(&mut self, table: &toml::Table) -> Result<(), String> {
        let n = self.n;
        for (key, value) in table {
            let Some(def) = self.defs().find(|d| d.name == key) else {
                return Err(format!(
                    "defaults.{key}: not a parameter of the {} law",
                    match self.law {
                        Law::RnnDsc => "rnn-dsc",
                        Law::Composite => "composite",
                    }
                ));
            };
            let one = |v: &toml::Value| -> Result<f64, String> {
                match (def.kind, v) {
                    (Kind::Boolean, toml::Value::Boolean(b)) => Ok(f64::from(u8::from(*b))),
                    (Kind::Boolean, _) => Err("must be true or false".into()),
                    (Kind::Integer, toml::Value::Integer(i)) => Ok(*i as f64),
                    (Kind::Integer, _) => Err("must be a whole number".into()),
                    (Kind::Real(_), toml::Value::Float(x)) => Ok(*x),
                    (Kind::Real(_), toml::Value::Integer(i)) => Ok(*i as f64),
                    (Kind::Real(_), _) => Err("must be a number".into()),
                }
            };
            let values: Vec<f64> = if def.per_joint {
                let Some(a) = value.as_array() else {
                    return Err(format!(
                        "defaults.{key}: needs an array of {n} values (one per joint)"
                    ));
                };
                if a.len() != n {
                    return Err(format!(
                        "defaults.{key}: needs {n} values (one per joint), got {}",
                        a.len()
                    ));
                }
                a.iter()
                    .enumerate()
                    .map(|(i, v)| one(v).map_err(|e| format!("defaults.{key}[{}]: {e}", i + 1)))
                    .collect::<Result<_, _>>()?
            } else {
                vec![one(value).map_err(|e| format!("defaults.{key}: {e}"))?]
            };
            if let Some(v) = values.iter().find(|v| v.is_nan()) {
                return Err(format!("defaults.{key}: must not be {v}"));
            }
            let (o, _) = self.index_of(key);
            self.values[o..o + values.len()].copy_from_slice(&values);
        }
        let checked = self.validate_common().and_then(|()| match self.law {
            Law::RnnDsc => self.rnn_dsc().and_then(|p| p.validate()),
            Law::Composite => self.composite().and_then(|p| p.validate()),
        });
        checked.map_err(|e| format!("[defaults] gives an invalid parameter set: {e}"))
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
        for (name, strict) in [
            ("nom_I", true),
            ("nom_J", true),
            ("nom_K", true),
            ("nom_Mgl", false),
            ("nom_Fv", false),
            ("nom_B", false),
        ] {
            for (i, v) in self.joints(name).iter().enumerate() {
                if !v.is_finite() || *v < 0.0 || (strict && *v == 0.0) {
                    let want = if strict { "> 0" } else { ">= 0" };
                    return Err(param_error(
                        format!("{name}[{}]", i + 1),
                        format!("must be finite and {want}, got {v}"),
                    ));
                }
            }
        }
        self.start_params().validate()?;
        Ok(())
    }

    /// The paper's DSC parameters (command_filtered = false).
    pub fn rnn_dsc(&self) -> Result<RnnDscParams, ParamError> {
        self.rnn_dsc_base()
    }

    fn rnn_dsc_base(&self) -> Result<RnnDscParams, ParamError> {
        let int = |name: &str| -> Result<i64, ParamError> { Ok(self.get(name) as i64) };
        let hidden = int("hidden")?;
        if !(1..=1000).contains(&hidden) {
            return Err(param_error(
                "hidden",
                format!("must be in 1..=1000, got {hidden}"),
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
            gain_s2: self.joints("gain_s2"),
        })
    }

    /// The command-filtered variant's parameters (when `command_filtered`).
    pub fn cf_rnn_dsc(&self) -> Result<CfRnnDscParams, ParamError> {
        let mut base = self.rnn_dsc_base()?;
        base.gamma1 = self.get("cf_Gamma1");
        base.gamma2 = self.get("cf_Gamma2");
        base.gain_vartheta = self.get("cf_gain_vartheta");
        base.gain_alpha = self.get("cf_gain_alpha");
        let nom = self.nominal();
        Ok(CfRnnDscParams {
            omega: self.get("cf_omega"),
            zeta: self.get("cf_zeta"),
            kappa: self.get("cf_kappa"),
            rate4: self.get("cf_rate4"),
            u_max: self.joints("u_max"),
            g1: nom.iter().map(|j| 1.0 / j.inertia).collect(),
            g2: nom.iter().zip(&base.k_nom).map(|(j, k)| k / j.j).collect(),
            adapt_compensated: self.flag("cf_adapt_compensated"),
            gain_s3: 1.0,
            gain_s4: 1.0,
            base,
        })
    }

    /// The nominal single-joint models of the start plan.
    pub fn nominal(&self) -> Vec<NominalJoint> {
        (0..self.n)
            .map(|i| NominalJoint {
                inertia: self.values[self.slot("nom_I", i)],
                j: self.values[self.slot("nom_J", i)],
                k: self.values[self.slot("nom_K", i)],
                mgl: self.values[self.slot("nom_Mgl", i)],
                fv: self.values[self.slot("nom_Fv", i)],
                b: self.values[self.slot("nom_B", i)],
            })
            .collect()
    }

    /// The start plan's settings.
    pub fn start_params(&self) -> StartParams {
        StartParams {
            time: self.get("start_time"),
            margin: self.get("start_margin"),
            piece: self.get("start_piece"),
            smoothing: self.get("start_smoothing"),
        }
    }

    /// Whether the law tracks a planned start instead of q_d: start_shaping, every
    /// u_max finite, the built-in reference, and (RnnDsc) command_filtered.
    pub fn start_shaping(&self) -> bool {
        self.flag("start_shaping")
            && !self.flag("external_reference")
            && self.joints("u_max").iter().all(|u| u.is_finite())
            && match self.law {
                Law::RnnDsc => self.flag("command_filtered"),
                Law::Composite => true,
            }
    }

    /// Limit and anti-windup of the composite law.
    pub fn composite_limits(&self) -> CompositeLimits {
        CompositeLimits {
            u_max: self.joints("u_max"),
            k_i: self.joints("K_i"),
            t_t: self.joints("T_t"),
        }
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
