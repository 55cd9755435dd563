//! The part of an FMU's `modelDescription.xml` that a system structure
//! needs: the inputs and outputs with their types and units (the
//! components' connectors), the unit definitions, and which outputs depend
//! directly on inputs (ModelStructure/Outputs), which a master needs to
//! order the components.

use crate::{BaseUnit, Connector, ConnectorType, Kind, Unit, XmlError};
use serde::Deserialize;

/// What [`Interface::parse`] reads.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Interface {
    pub model_name: String,
    pub variables: Vec<Variable>,
    pub units: Vec<Unit>,
    /// One entry per `<Outputs><Unknown>`: the 1-based index of the output
    /// in ModelVariables and the indices it depends on (`None`: the
    /// attribute is absent, i.e. it may depend on every input).
    pub outputs: Vec<(usize, Option<Vec<usize>>)>,
}

/// A ScalarVariable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    /// As written; FMI's default `local` when absent.
    pub causality: String,
    pub var_type: ConnectorType,
}

#[derive(Deserialize)]
struct XmlMd {
    #[serde(rename = "@modelName", default)]
    model_name: String,
    #[serde(rename = "UnitDefinitions", default)]
    units: Option<XmlUnits>,
    #[serde(rename = "ModelVariables")]
    variables: XmlVariables,
    #[serde(rename = "ModelStructure", default)]
    structure: Option<XmlStructure>,
}

#[derive(Deserialize)]
struct XmlUnits {
    #[serde(rename = "Unit", default)]
    units: Vec<XmlUnit>,
}

#[derive(Deserialize)]
struct XmlUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit", default)]
    base_unit: Option<BaseUnit>,
}

#[derive(Deserialize)]
struct XmlVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<XmlVariable>,
}

#[derive(Deserialize)]
struct XmlVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@causality", default)]
    causality: Option<String>,
    #[serde(rename = "Real", default)]
    real: Option<XmlReal>,
    #[serde(rename = "Integer", default)]
    integer: Option<Empty>,
    #[serde(rename = "Enumeration", default)]
    enumeration: Option<Empty>,
    #[serde(rename = "Boolean", default)]
    boolean: Option<Empty>,
    #[serde(rename = "String", default)]
    string: Option<Empty>,
}

#[derive(Deserialize)]
struct XmlReal {
    #[serde(rename = "@unit", default)]
    unit: Option<String>,
}

#[derive(Deserialize)]
struct Empty {}

#[derive(Deserialize)]
struct XmlStructure {
    #[serde(rename = "Outputs", default)]
    outputs: Option<XmlUnknowns>,
}

#[derive(Deserialize)]
struct XmlUnknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<XmlUnknown>,
}

#[derive(Deserialize)]
struct XmlUnknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", default)]
    dependencies: Option<String>,
}

impl Interface {
    /// Reads the text of `modelDescription.xml`; `what` names it in errors.
    pub fn parse(xml: &str, what: &str) -> Result<Interface, XmlError> {
        let md: XmlMd = crate::xml::read(xml, what)?;
        let mut variables = Vec::with_capacity(md.variables.variables.len());
        for v in md.variables.variables {
            let var_type = if let Some(r) = v.real {
                ConnectorType::Real { unit: r.unit }
            } else if v.integer.is_some() || v.enumeration.is_some() {
                ConnectorType::Integer {}
            } else if v.boolean.is_some() {
                ConnectorType::Boolean {}
            } else if v.string.is_some() {
                ConnectorType::String {}
            } else {
                return Err(XmlError(format!("{what}: {}: no type element", v.name)));
            };
            variables.push(Variable {
                name: v.name,
                causality: v.causality.unwrap_or_else(|| "local".into()),
                var_type,
            });
        }
        let mut outputs = Vec::new();
        for u in md
            .structure
            .and_then(|s| s.outputs)
            .map(|o| o.unknowns)
            .unwrap_or_default()
        {
            let deps = match u.dependencies {
                None => None,
                Some(d) => Some(
                    d.split_whitespace()
                        .map(|x| x.parse::<usize>())
                        .collect::<Result<Vec<_>, _>>()
                        .map_err(|e| {
                            XmlError(format!(
                                "{what}: Unknown index={}: dependencies: {e}",
                                u.index
                            ))
                        })?,
                ),
            };
            if u.index == 0 || u.index > variables.len() {
                return Err(XmlError(format!(
                    "{what}: Outputs/Unknown index={} is not a variable",
                    u.index
                )));
            }
            outputs.push((u.index, deps));
        }
        let units = md
            .units
            .map(|u| u.units)
            .unwrap_or_default()
            .into_iter()
            .map(|u| Unit {
                name: u.name,
                base_unit: u.base_unit.unwrap_or_default(),
            })
            .collect();
        Ok(Interface {
            model_name: md.model_name,
            variables,
            units,
            outputs,
        })
    }

    /// The inputs and outputs as SSD connectors, in ModelVariables order.
    pub fn connectors(&self) -> Vec<Connector> {
        self.variables
            .iter()
            .filter_map(|v| {
                let kind = match v.causality.as_str() {
                    "input" => Kind::Input,
                    "output" => Kind::Output,
                    _ => return None,
                };
                Some(Connector {
                    name: v.name.clone(),
                    kind,
                    connector_type: Some(v.var_type.clone()),
                })
            })
            .collect()
    }

    /// Whether the output `name` depends directly on an input (direct
    /// feedthrough): listed in ModelStructure/Outputs with a dependency on
    /// a variable of causality input, or with no dependency list (which
    /// FMI 2.0 reads as "depends on all inputs"). An output missing from
    /// the list is taken to have feedthrough too (the safe side).
    pub fn has_feedthrough(&self, name: &str) -> bool {
        let Some(index) = self.variables.iter().position(|v| v.name == name) else {
            return false;
        };
        match self.outputs.iter().find(|(i, _)| *i == index + 1) {
            None | Some((_, None)) => true,
            Some((_, Some(deps))) => deps.iter().any(|&d| {
                d.checked_sub(1)
                    .and_then(|i| self.variables.get(i))
                    .is_some_and(|v| v.causality == "input")
            }),
        }
    }
}
