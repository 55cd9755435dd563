//! The part of `modelDescription.xml` a master needs: GUID, model
//! identifiers and, per variable, name -> value reference, type,
//! causality, variability and start value.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::HashMap;

/// FMI 2.0 base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    /// As written (`parameter`, `input`, `output`, `local`, ...); FMI's
    /// default `local` when absent.
    pub causality: String,
    /// As written; FMI's default `continuous` when absent.
    pub variability: String,
    pub start: Option<String>,
}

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
        let mut reader = Reader::from_str(xml);
        let mut md = ModelDescription::default();
        let mut current: Option<Variable> = None;
        let mut seen_root = false;
        loop {
            let ev = reader
                .read_event()
                .map_err(|e| format!("modelDescription.xml: {e}"))?;
            match ev {
                Event::Start(ref e) | Event::Empty(ref e) => {
                    let empty = matches!(ev, Event::Empty(_));
                    let a = attributes(e)?;
                    match e.name().as_ref() {
                        b"fmiModelDescription" => {
                            seen_root = true;
                            md.fmi_version = a.get("fmiVersion").cloned().unwrap_or_default();
                            md.model_name = a.get("modelName").cloned().unwrap_or_default();
                            md.guid = a
                                .get("guid")
                                .cloned()
                                .ok_or("modelDescription.xml: no guid attribute")?;
                        }
                        b"CoSimulation" => md.co_simulation = a.get("modelIdentifier").cloned(),
                        b"ModelExchange" => md.model_exchange = a.get("modelIdentifier").cloned(),
                        b"ScalarVariable" => {
                            let name = a
                                .get("name")
                                .cloned()
                                .ok_or("a ScalarVariable has no name")?;
                            let vr = a
                                .get("valueReference")
                                .ok_or_else(|| format!("{name}: no valueReference"))?
                                .parse::<u32>()
                                .map_err(|e| format!("{name}: valueReference: {e}"))?;
                            let v = Variable {
                                var_type: VarType::Real,
                                value_reference: vr,
                                causality: a
                                    .get("causality")
                                    .cloned()
                                    .unwrap_or_else(|| "local".into()),
                                variability: a
                                    .get("variability")
                                    .cloned()
                                    .unwrap_or_else(|| "continuous".into()),
                                start: None,
                                name,
                            };
                            if empty {
                                return Err(format!("{}: ScalarVariable without a type", v.name));
                            }
                            current = Some(v);
                        }
                        tag @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                            if let Some(v) = current.as_mut() {
                                v.var_type = match tag {
                                    b"Real" => VarType::Real,
                                    b"Integer" => VarType::Integer,
                                    b"Boolean" => VarType::Boolean,
                                    b"String" => VarType::String,
                                    _ => VarType::Enumeration,
                                };
                                v.start = a.get("start").cloned();
                            }
                        }
                        _ => {}
                    }
                }
                Event::End(ref e) if e.name().as_ref() == b"ScalarVariable" => {
                    if let Some(v) = current.take() {
                        md.variables.push(v);
                    }
                }
                Event::Eof => break,
                _ => {}
            }
        }
        if !seen_root {
            return Err("modelDescription.xml: no <fmiModelDescription> element".into());
        }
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

fn attributes(e: &BytesStart) -> Result<HashMap<String, String>, String> {
    let mut m = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|err| format!("modelDescription.xml: {err}"))?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a
            .unescape_value()
            .map_err(|err| format!("modelDescription.xml: {err}"))?
            .into_owned();
        m.insert(key, value);
    }
    Ok(m)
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
