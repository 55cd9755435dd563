//! The part of an FMU's `modelDescription.xml` that a system structure
//! needs: the inputs and outputs with their types and units (the
//! components' connectors), the unit definitions, and which outputs depend
//! directly on inputs (ModelStructure/Outputs), which a master needs to
//! order the components.

use crate::{BaseUnit, Connector, ConnectorType, Kind, Unit, XmlError};
use model_description::xml::{TypeElement, XmlUnit};
use model_description::ReadModelDescription;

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

impl Interface {
    /// Reads the text of `modelDescription.xml` (through the
    /// `model-description` crate's types); `what` names it in errors.
    pub fn parse(xml: &str, what: &str) -> Result<Interface, XmlError> {
        let md = ReadModelDescription::parse(xml).map_err(|e| XmlError(format!("{what}: {e}")))?;
        Interface::of(&md, what)
    }

    /// The interface of a model description already read; `what` names it
    /// in errors.
    pub fn of(md: &ReadModelDescription, what: &str) -> Result<Interface, XmlError> {
        let variables: Vec<Variable> = md
            .variables
            .iter()
            .map(|v| Variable {
                var_type: match v.var_type {
                    TypeElement::Real => ConnectorType::Real {
                        unit: v.unit.clone(),
                    },
                    TypeElement::Integer | TypeElement::Enumeration => ConnectorType::Integer {},
                    TypeElement::Boolean => ConnectorType::Boolean {},
                    TypeElement::String => ConnectorType::String {},
                },
                name: v.name.clone(),
                causality: v.causality.clone(),
            })
            .collect();
        let unknowns = &md.doc.structure.outputs.unknowns;
        let mut outputs = Vec::with_capacity(unknowns.len());
        for u in unknowns {
            let deps = u.dependency_indices().map_err(|e| {
                XmlError(format!(
                    "{what}: Unknown index={}: dependencies: {e}",
                    u.index
                ))
            })?;
            if u.index == 0 || u.index > variables.len() {
                return Err(XmlError(format!(
                    "{what}: Outputs/Unknown index={} is not a variable",
                    u.index
                )));
            }
            outputs.push((u.index, deps));
        }
        Ok(Interface {
            model_name: md.model_name().to_string(),
            variables,
            units: md.doc.units.units.iter().map(unit).collect(),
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

/// A `<Unit>` as SSP writes it: the attributes at the standard's default
/// (exponent 0, factor 1, offset 0) left out.
fn unit(u: &XmlUnit<'_>) -> Unit {
    let b = &u.base;
    let exponent = |x: i32| (x != 0).then_some(x);
    Unit {
        name: u.name.to_string(),
        base_unit: BaseUnit {
            kg: exponent(b.kg),
            m: exponent(b.m),
            s: exponent(b.s),
            a: exponent(b.a),
            k: exponent(b.k),
            mol: exponent(b.mol),
            cd: exponent(b.cd),
            rad: exponent(b.rad),
            factor: (b.factor.0 != 1.0).then_some(b.factor.0),
            offset: (b.offset.0 != 0.0).then_some(b.offset.0),
        },
    }
}
