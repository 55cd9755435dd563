//! The FMU archives under `target/fmu/`, extracted as a master would, and
//! the parts of their `modelDescription.xml` the harness needs.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::fs;
use std::path::{Path, PathBuf};

/// The archives of `cargo xtask bundle`: the contract's seven FMUs and the
/// robot-file example (three links; its controllers carry a `[defaults]`
/// table read at fmi2Instantiate).
pub const ARCHIVES: [&str; 11] = [
    "FlexJointPlant",
    "FlexJointPlant2",
    "RnnDscController",
    "RnnDscController2",
    "CompositeController",
    "JointSensors",
    "JointSensors2",
    "FlexJointPlant3",
    "FlexJointPlant3_RnnDsc",
    "FlexJointPlant3_Composite",
    "FlexJointPlant3_Sensors",
];

pub const MISSING_HINT: &str = "run cargo xtask bundle first";

/// The workspace root (this crate lives in `conformance/`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("conformance/ is inside the workspace")
        .to_path_buf()
}

/// Where the harness writes (extracted archives, case counts).
pub fn work_dir() -> PathBuf {
    workspace_root().join("target").join("conformance")
}

/// `target/fmu/<id>.fmu`, or an error telling how to build it.
pub fn archive_path(id: &str) -> Result<PathBuf, String> {
    let p = workspace_root()
        .join("target/fmu")
        .join(format!("{id}.fmu"));
    if p.is_file() {
        Ok(p)
    } else {
        Err(format!("{} is missing: {MISSING_HINT}", p.display()))
    }
}

/// Extracts `archive` into `dest` (emptied first).
pub fn extract(archive: &Path, dest: &Path) -> Result<(), String> {
    let _ = fs::remove_dir_all(dest);
    fs::create_dir_all(dest).map_err(|e| format!("{}: {e}", dest.display()))?;
    let file = fs::File::open(archive).map_err(|e| format!("{}: {e}", archive.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", archive.display()))?;
    zip.extract(dest)
        .map_err(|e| format!("extracting {}: {e}", archive.display()))
}

/// A file URI for a local absolute path, percent-encoding what is not
/// unreserved (as masters do).
pub fn file_uri(path: &Path) -> String {
    let mut s = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub ty: BaseType,
    pub start: Option<String>,
}

impl Variable {
    /// `initial`, or its default from causality and variability (FMI 2.0,
    /// table of 2.2.7).
    pub fn effective_initial(&self) -> Option<&str> {
        if let Some(i) = &self.initial {
            return Some(i);
        }
        match self.causality.as_str() {
            "parameter" => Some("exact"),
            "output" | "local" | "calculatedParameter" => Some(if self.variability == "constant" {
                "exact"
            } else {
                "calculated"
            }),
            _ => None,
        }
    }

    pub fn start_f64(&self) -> Option<f64> {
        match self.ty {
            BaseType::Boolean => self
                .start
                .as_deref()
                .map(|s| (s == "true" || s == "1") as i32 as f64),
            _ => self.start.as_deref().and_then(|s| s.parse().ok()),
        }
    }
}

/// What the harness reads from `modelDescription.xml`.
#[derive(Debug, Clone, Default)]
pub struct ModelDescription {
    pub model_name: String,
    pub guid: String,
    /// modelIdentifier of `<ModelExchange>`, if present.
    pub model_exchange: Option<String>,
    /// modelIdentifier of `<CoSimulation>`, if present.
    pub co_simulation: Option<String>,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable>,
    /// Number of `<Derivatives>` unknowns: the continuous states.
    pub n_states: usize,
    pub n_event_indicators: usize,
}

fn attr(e: &BytesStart, key: &str) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.as_ref() == key.as_bytes())
        .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let mut md = ModelDescription::default();
        let mut reader = Reader::from_str(xml);
        let mut in_derivatives = false;
        loop {
            let ev = reader
                .read_event()
                .map_err(|e| format!("modelDescription.xml: {e}"))?;
            let (e, is_empty) = match &ev {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    if e.name().as_ref() == b"Derivatives" {
                        in_derivatives = false;
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            match e.name().as_ref() {
                b"fmiModelDescription" => {
                    md.model_name = attr(e, "modelName").unwrap_or_default();
                    md.guid = attr(e, "guid").ok_or("no guid")?;
                    md.n_event_indicators = attr(e, "numberOfEventIndicators")
                        .and_then(|s| s.parse().ok())
                        .unwrap_or(0);
                }
                b"ModelExchange" => md.model_exchange = attr(e, "modelIdentifier"),
                b"CoSimulation" => md.co_simulation = attr(e, "modelIdentifier"),
                b"Category" => md.log_categories.push(attr(e, "name").unwrap_or_default()),
                b"ScalarVariable" => md.variables.push(Variable {
                    name: attr(e, "name").ok_or("variable without name")?,
                    vr: attr(e, "valueReference")
                        .and_then(|s| s.parse().ok())
                        .ok_or("variable without valueReference")?,
                    causality: attr(e, "causality").unwrap_or_else(|| "local".into()),
                    variability: attr(e, "variability").unwrap_or_else(|| "continuous".into()),
                    initial: attr(e, "initial"),
                    ty: BaseType::Real,
                    start: None,
                }),
                t @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                    if let Some(v) = md.variables.last_mut() {
                        v.ty = match t {
                            b"Real" => BaseType::Real,
                            b"Integer" => BaseType::Integer,
                            b"Boolean" => BaseType::Boolean,
                            b"String" => BaseType::String,
                            _ => BaseType::Enumeration,
                        };
                        v.start = attr(e, "start");
                    }
                }
                b"Derivatives" if !is_empty => in_derivatives = true,
                b"Unknown" if in_derivatives => md.n_states += 1,
                _ => {}
            }
        }
        Ok(md)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.by_name(name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.model_name))
            .vr
    }

    pub fn filter<'a>(
        &'a self,
        f: impl Fn(&Variable) -> bool + 'a,
    ) -> impl Iterator<Item = &'a Variable> + 'a {
        self.variables.iter().filter(move |v| f(v))
    }
}
