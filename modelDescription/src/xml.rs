//! Serialization of a [`ModelDescription`] to FMI 2.0 XML with serde and
//! quick-xml. The serde structs mirror the schema's element order.

use crate::{
    Causality, Initial, ModelDescription, ScalarVariable, Unit, Unknown, VarType, Variability,
};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct XmlRoot<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: &'a str,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    model_exchange: Option<XmlMe<'a>>,
    #[serde(rename = "CoSimulation", skip_serializing_if = "Option::is_none")]
    co_simulation: Option<XmlCs<'a>>,
    #[serde(rename = "UnitDefinitions")]
    units: XmlUnits,
    #[serde(rename = "LogCategories")]
    log_categories: XmlLogCategories,
    #[serde(rename = "DefaultExperiment", skip_serializing_if = "Option::is_none")]
    default_experiment: Option<XmlDefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    variables: XmlVariables,
    #[serde(rename = "ModelStructure")]
    structure: XmlStructure,
}

#[derive(Serialize)]
struct XmlMe<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_management: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct XmlCs<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_management: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct XmlUnits {
    #[serde(rename = "Unit")]
    units: Vec<XmlUnit>,
}

#[derive(Serialize)]
struct XmlUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: XmlBaseUnit,
    #[serde(rename = "DisplayUnit")]
    display: Vec<XmlDisplayUnit>,
}

#[derive(Serialize)]
struct XmlBaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@A", skip_serializing_if = "is_zero")]
    a: i32,
    #[serde(rename = "@K", skip_serializing_if = "is_zero")]
    k: i32,
    #[serde(rename = "@mol", skip_serializing_if = "is_zero")]
    mol: i32,
    #[serde(rename = "@cd", skip_serializing_if = "is_zero")]
    cd: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
    #[serde(rename = "@factor", skip_serializing_if = "is_one")]
    factor: XmlReal,
    #[serde(rename = "@offset", skip_serializing_if = "is_zero_real")]
    offset: XmlReal,
}

#[derive(Serialize)]
struct XmlDisplayUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: XmlReal,
    #[serde(rename = "@offset", skip_serializing_if = "is_zero_real")]
    offset: XmlReal,
}

#[derive(Serialize)]
struct XmlLogCategories {
    #[serde(rename = "Category")]
    categories: Vec<XmlCategory>,
}

#[derive(Serialize)]
struct XmlCategory {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct XmlDefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: XmlReal,
    #[serde(rename = "@stopTime")]
    stop_time: XmlReal,
    #[serde(rename = "@tolerance", skip_serializing_if = "Option::is_none")]
    tolerance: Option<XmlReal>,
    #[serde(rename = "@stepSize")]
    step_size: XmlReal,
}

#[derive(Serialize)]
struct XmlVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<XmlScalarVariable>,
}

#[derive(Serialize)]
struct XmlScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    kind: XmlType,
}

#[derive(Serialize)]
enum XmlType {
    Real {
        #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
        unit: Option<&'static str>,
        #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
        display_unit: Option<&'static str>,
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
        min: Option<XmlReal>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
        max: Option<XmlReal>,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<XmlReal>,
        #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
        derivative: Option<usize>,
    },
    Integer {
        #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
        min: Option<i32>,
        #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
        max: Option<i32>,
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<i32>,
    },
    Boolean {
        #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
        start: Option<bool>,
    },
}

#[derive(Serialize)]
struct XmlStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "XmlUnknowns::is_empty")]
    outputs: XmlUnknowns,
    #[serde(rename = "Derivatives", skip_serializing_if = "XmlUnknowns::is_empty")]
    derivatives: XmlUnknowns,
    #[serde(
        rename = "InitialUnknowns",
        skip_serializing_if = "XmlUnknowns::is_empty"
    )]
    initial_unknowns: XmlUnknowns,
}

#[derive(Serialize)]
struct XmlUnknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<XmlUnknown>,
}

impl XmlUnknowns {
    fn is_empty(&self) -> bool {
        self.unknowns.is_empty()
    }
}

#[derive(Serialize)]
struct XmlUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// A real number written so that it reads back to the same f64 (shortest
/// round-trip form) and with the XML Schema spelling of infinities.
#[derive(Clone, Copy)]
struct XmlReal(f64);

impl Serialize for XmlReal {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let x = self.0;
        let text = if x == f64::INFINITY {
            "INF".to_string()
        } else if x == f64::NEG_INFINITY {
            "-INF".to_string()
        } else if x.is_nan() {
            "NaN".to_string()
        } else {
            format!("{x:?}")
        };
        s.serialize_str(&text)
    }
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}
fn is_one(x: &XmlReal) -> bool {
    x.0 == 1.0
}
fn is_zero_real(x: &XmlReal) -> bool {
    x.0 == 0.0
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn unit(u: &Unit) -> XmlUnit {
    let b = &u.base;
    XmlUnit {
        name: u.name,
        base: XmlBaseUnit {
            kg: b.kg,
            m: b.m,
            s: b.s,
            a: b.a,
            k: b.k,
            mol: b.mol,
            cd: b.cd,
            rad: b.rad,
            factor: XmlReal(b.factor),
            offset: XmlReal(b.offset),
        },
        display: u
            .display
            .iter()
            .map(|d| XmlDisplayUnit {
                name: d.name,
                factor: XmlReal(d.factor),
                offset: XmlReal(d.offset),
            })
            .collect(),
    }
}

fn variable(v: &ScalarVariable) -> XmlScalarVariable {
    let kind = match v.kind {
        VarType::Real {
            unit,
            display_unit,
            start,
            min,
            max,
            derivative,
        } => XmlType::Real {
            unit,
            display_unit,
            min: min.map(XmlReal),
            max: max.map(XmlReal),
            start: start.map(XmlReal),
            derivative,
        },
        VarType::Integer { start, min, max } => XmlType::Integer { min, max, start },
        VarType::Boolean { start } => XmlType::Boolean { start },
    };
    XmlScalarVariable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        description: v.description.clone(),
        causality: causality(v.causality),
        variability: variability(v.variability),
        initial: v.initial.map(initial),
        kind,
    }
}

fn unknowns(list: &[Unknown]) -> XmlUnknowns {
    XmlUnknowns {
        unknowns: list
            .iter()
            .map(|u| XmlUnknown {
                index: u.index,
                dependencies: u.dependencies.as_ref().map(|d| {
                    d.iter()
                        .map(|i| i.to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                }),
            })
            .collect(),
    }
}

/// The complete `modelDescription.xml` text, GUID included.
pub fn to_xml(md: &ModelDescription) -> String {
    to_xml_with_guid(md, &md.guid())
}

pub(crate) fn to_xml_with_guid(md: &ModelDescription, guid: &str) -> String {
    let caps = &md.capabilities;
    let root = XmlRoot {
        fmi_version: "2.0",
        model_name: &md.model_name,
        guid,
        description: &md.description,
        generation_tool: &md.generation_tool,
        naming: "structured",
        event_indicators: 0,
        model_exchange: caps.model_exchange.then_some(XmlMe {
            model_identifier: &md.model_identifier,
            needs_execution_tool: false,
            completed_integrator_step_not_needed: true,
            once_per_process: false,
            no_memory_management: true,
            get_set_state: caps.can_get_and_set_fmu_state,
            serialize_state: caps.can_serialize_fmu_state,
            directional_derivative: caps.provides_directional_derivative,
        }),
        co_simulation: caps.co_simulation.then_some(XmlCs {
            model_identifier: &md.model_identifier,
            needs_execution_tool: false,
            variable_step: caps.can_handle_variable_communication_step_size,
            interpolate_inputs: false,
            max_output_derivative_order: 0,
            asynchronous: false,
            once_per_process: false,
            no_memory_management: true,
            get_set_state: caps.can_get_and_set_fmu_state,
            serialize_state: caps.can_serialize_fmu_state,
            directional_derivative: caps.provides_directional_derivative,
        }),
        units: XmlUnits {
            units: md.units.iter().map(unit).collect(),
        },
        log_categories: XmlLogCategories {
            categories: md
                .log_categories
                .iter()
                .map(|&(name, description)| XmlCategory { name, description })
                .collect(),
        },
        default_experiment: md
            .default_experiment
            .as_ref()
            .map(|d| XmlDefaultExperiment {
                start_time: XmlReal(d.start_time),
                stop_time: XmlReal(d.stop_time),
                tolerance: d.tolerance.map(XmlReal),
                step_size: XmlReal(d.step_size),
            }),
        variables: XmlVariables {
            variables: md.variables.iter().map(variable).collect(),
        },
        structure: XmlStructure {
            outputs: unknowns(&md.structure.outputs),
            derivatives: unknowns(&md.structure.derivatives),
            initial_unknowns: unknowns(&md.structure.initial_unknowns),
        },
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    root.serialize(ser)
        .expect("the model description is always serializable");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}
