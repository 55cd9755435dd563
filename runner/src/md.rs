//! The part of `modelDescription.xml` a master needs: GUID, model
//! identifiers and, per variable, name -> value reference, type,
//! causality, variability and start value. The XML is read by the
//! `model-description` crate, through the structs the FMUs' XML is written
//! with.

use std::collections::HashMap;

/// FMI 2.0 base type of a variable.
pub use model_description::xml::TypeElement as VarType;

/// One `<ScalarVariable>`.
pub use model_description::xml::ReadVariable as Variable;

/// The scanned model description.
#[derive(Debug, Clone, Default)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// `<CoSimulation modelIdentifier=...>`, if the FMU has that interface.
    pub co_simulation: Option<String>,
    /// `<ModelExchange modelIdentifier=...>`, if the FMU has that interface.
    pub model_exchange: Option<String>,
    pub variables: Vec<Variable>,
    index: HashMap<String, usize>,
}

impl ModelDescription {
    /// Parses the XML text.
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let mut doc = model_description::from_xml(xml)?;
        let variables = doc.take_variables();
        let mut md = ModelDescription {
            fmi_version: doc.fmi_version.into_owned(),
            model_name: doc.model_name.into_owned(),
            guid: doc.guid.into_owned(),
            co_simulation: doc.co_simulation.map(|cs| cs.model_identifier.into_owned()),
            model_exchange: doc
                .model_exchange
                .map(|me| me.model_identifier.into_owned()),
            variables,
            index: HashMap::new(),
        };
        for (i, v) in md.variables.iter().enumerate() {
            if md.index.insert(v.name.clone(), i).is_some() {
                return Err(format!("variable {} is declared twice", v.name));
            }
        }
        Ok(md)
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.index.get(name).map(|&i| &self.variables[i])
    }

    /// Value reference of a variable, or an error naming it.
    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.variable(name)
            .map(|v| v.value_reference)
            .ok_or_else(|| format!("{name} is not a variable of {}", self.model_name))
    }

    /// Number of variables named `prefix[i]` for i = 1, 2, ... (contiguous).
    pub fn count_indexed(&self, prefix: &str) -> usize {
        (1..)
            .take_while(|i| self.index.contains_key(&format!("{prefix}[{i}]")))
            .count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{abc}">
  <CoSimulation modelIdentifier="M_cs"/>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="7" causality="parameter" variability="fixed">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="flag &amp; more" valueReference="8" causality="parameter">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn scans_names_types_and_value_references() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.guid, "{abc}");
        assert_eq!(md.co_simulation.as_deref(), Some("M_cs"));
        assert_eq!(md.model_exchange, None);
        assert_eq!(md.variables.len(), 3);
        let s = md.variable("seed").unwrap();
        assert_eq!((s.value_reference, s.var_type), (7, VarType::Integer));
        assert_eq!(s.start.as_deref(), Some("3"));
        let f = md.variable("flag & more").unwrap();
        assert_eq!(f.var_type, VarType::Boolean);
        assert_eq!(f.variability, "continuous");
        assert_eq!(md.count_indexed("q"), 1);
        assert!(md.vr("nope").unwrap_err().contains("nope"));
    }

    #[test]
    fn refuses_a_document_without_the_root() {
        assert!(ModelDescription::parse("<a/>").is_err());
    }
}
