//! Reading an SSP archive (`.ssp`: `SystemStructure.ssd`, FMUs, parameter
//! sets) into a [`System`] the master runs.
//!
//! The SSD is read through the `ssp` crate's types (the ones `cargo xtask
//! bundle` writes it with). Components must be FMUs
//! (`application/x-fmu-sharedlibrary`, or no type); their parameter
//! bindings (`.ssv` files in the archive) become settings of the run, set
//! before the command line's `--set`s; the DefaultExperiment's interval is
//! the run's default stop time.

use crate::cosim::Target;
use crate::fmi::{Fmu, Value};
use crate::system::{Element, System, Wire};
use crate::temp_dir::TempDir;
use ssp::{ParameterSet, ParameterValue, SystemStructure, FMU_TYPE};
use std::path::{Path, PathBuf};

/// A loaded SSP archive: the structure, one loaded FMU per distinct
/// source, and the parameter values of its bindings.
pub struct SspArchive {
    pub path: PathBuf,
    pub structure: SystemStructure,
    /// (component name, index into `fmus`), in the SSD's order.
    components: Vec<(String, usize)>,
    fmus: Vec<Fmu>,
    /// `component.NAME` settings from the parameter bindings, in order.
    pub parameters: Vec<(Target, String, Value)>,
    _dir: TempDir,
}

fn value(v: &ParameterValue) -> Value {
    match v {
        ParameterValue::Real { value, .. } => Value::Number(*value),
        ParameterValue::Integer { value } => Value::Number(*value as f64),
        ParameterValue::Boolean { value } => Value::Bool(*value),
        ParameterValue::String { value } => Value::Text(value.clone()),
    }
}

/// A path inside the archive, refused if it leaves it.
fn inside(root: &Path, uri: &str, what: &str) -> Result<PathBuf, String> {
    let rel = uri.strip_prefix("./").unwrap_or(uri);
    if rel.starts_with('/') || rel.split('/').any(|p| p == "..") || rel.contains(':') {
        return Err(format!(
            "{what} {uri:?}: only paths inside the archive are supported"
        ));
    }
    Ok(root.join(rel))
}

impl SspArchive {
    /// Unpacks `path`, reads its SSD and parameter sets, loads the FMUs.
    pub fn load(path: impl AsRef<Path>) -> Result<SspArchive, String> {
        let path = path.as_ref().to_path_buf();
        let shown = path.display().to_string();
        let dir = TempDir::unpack(&path, "flexjoint-ssp")?;
        let text = dir.read_bounded("SystemStructure.ssd", ssp::MAX_SSD_BYTES as u64, &shown)?;
        let structure = SystemStructure::from_xml(&text).map_err(|e| format!("{shown}: {e}"))?;
        let mut fmus: Vec<Fmu> = Vec::new();
        let mut sources: Vec<String> = Vec::new();
        let mut components = Vec::new();
        let mut parameters = Vec::new();
        for c in &structure.system.elements.components {
            if let Some(t) = &c.component_type {
                if t != FMU_TYPE {
                    return Err(format!(
                        "{shown}: component {}: type {t} (this master runs FMUs, {FMU_TYPE})",
                        c.name
                    ));
                }
            }
            if components.iter().any(|(n, _)| n == &c.name) {
                return Err(format!("{shown}: two components are called {}", c.name));
            }
            let k = match sources.iter().position(|s| s == &c.source) {
                Some(k) => k,
                None => {
                    let p = inside(
                        dir.path(),
                        &c.source,
                        &format!("component {}: source", c.name),
                    )?;
                    let f = Fmu::load(&p).map_err(|e| {
                        format!("{shown}: component {} ({}): {e}", c.name, c.source)
                    })?;
                    fmus.push(f);
                    sources.push(c.source.clone());
                    fmus.len() - 1
                }
            };
            components.push((c.name.clone(), k));
            for b in &c.parameter_bindings.bindings {
                let what = format!("component {}: parameter binding", c.name);
                let p = inside(dir.path(), &b.source, &what)?;
                let text =
                    model_description::bounded::read_to_string(&p, ssp::MAX_SSV_BYTES as u64)
                        .map_err(|e| format!("{shown}: {what} {}: {e}", b.source))?;
                let set = ParameterSet::from_xml(&text, &b.source)
                    .map_err(|e| format!("{shown}: {e}"))?;
                for prm in set.parameters.parameters {
                    parameters.push((
                        Target::Either,
                        format!("{}.{}", c.name, prm.name),
                        value(&prm.value),
                    ));
                }
            }
        }
        Ok(SspArchive {
            path,
            structure,
            components,
            fmus,
            parameters,
            _dir: dir,
        })
    }

    /// The DefaultExperiment's duration, if the SSD has one.
    pub fn duration(&self) -> Option<f64> {
        self.structure
            .default_experiment
            .map(|d| d.stop_time - d.start_time)
    }

    /// The system to run: components and connections as declared.
    pub fn system(&self) -> Result<System<'_>, String> {
        let index = |name: &str| {
            self.components
                .iter()
                .position(|(n, _)| n == name)
                .ok_or_else(|| {
                    format!(
                        "{}: a connection names the component {name}, which the system does not have",
                        self.path.display()
                    )
                })
        };
        let mut wires = Vec::new();
        for c in &self.structure.system.connections.connections {
            wires.push(Wire {
                from: index(&c.start_element)?,
                start: c.start_connector.clone(),
                to: index(&c.end_element)?,
                end: c.end_connector.clone(),
            });
        }
        Ok(System {
            components: self
                .components
                .iter()
                .map(|(name, k)| Element {
                    name: name.clone(),
                    fmu: &self.fmus[*k],
                })
                .collect(),
            wires,
        })
    }
}
