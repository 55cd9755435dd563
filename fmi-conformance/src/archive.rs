//! The FMU archives under `target/fmu/`, extracted as a master would, and
//! the parts of their `modelDescription.xml` the harness needs (read by the
//! `model-description` crate, through the structs the XML is written
//! with).

use std::fs;
use std::path::{Path, PathBuf};

/// The archives of `cargo xtask bundle`: the contract's seven FMUs, the
/// two-link composite, the robot-file example (three links; its controllers
/// and CompositeController2 carry a `[defaults]` table read at
/// fmi2Instantiate) and the 7-joint URDF arm.
pub const ARCHIVES: [&str; 16] = [
    "FlexJointPlant",
    "FlexJointPlant2",
    "RnnDscController",
    "RnnDscController2",
    "CompositeController",
    "CompositeController2",
    "JointSensors",
    "JointSensors2",
    "FlexJointPlant3",
    "FlexJointPlant3_RnnDsc",
    "FlexJointPlant3_Composite",
    "FlexJointPlant3_Sensors",
    "FlexJointArm7",
    "FlexJointArm7_RnnDsc",
    "FlexJointArm7_Composite",
    "FlexJointArm7_Sensors",
];

pub const MISSING_HINT: &str = "run cargo xtask bundle first";

/// Whether the archive's measured inputs ride over a non-finite value (a
/// sensor dropout): the controllers' contract says such a value is held
/// and the next fmi2DoStep returns fmi2Warning; every other FMU refuses it.
pub fn takes_dropouts(id: &str) -> bool {
    id.contains("Controller") || id.ends_with("_RnnDsc") || id.ends_with("_Composite")
}

/// The workspace root (this crate lives in `fmi-conformance/`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmi-conformance/ is inside the workspace")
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

/// The `file://` URI of a local path, as a master passes it (fmi2-sys).
pub use fmi2_sys::file_uri;

/// Which type element a variable has.
pub use model_description::xml::TypeElement as BaseType;

/// One `<ScalarVariable>`.
pub use model_description::xml::ReadVariable as Variable;

/// What the harness derives from a variable's attributes.
pub trait VariableExt {
    /// `initial`, or its default from causality and variability (FMI 2.0,
    /// table of 2.2.7).
    fn effective_initial(&self) -> Option<&str>;
    /// The start value as a number (Booleans as 0 or 1).
    fn start_f64(&self) -> Option<f64>;
}

impl VariableExt for Variable {
    fn effective_initial(&self) -> Option<&str> {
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

    fn start_f64(&self) -> Option<f64> {
        match self.var_type {
            BaseType::Boolean => self
                .start
                .as_deref()
                .map(|s| (s == "true" || s == "1") as i32 as f64),
            _ => self.start.as_deref().and_then(|s| s.parse().ok()),
        }
    }
}

/// An archive's `modelDescription.xml`: the document and its variables.
pub use model_description::ReadModelDescription as ModelDescription;

/// The value references of the Real variables of `causality`, in the
/// file's order.
pub fn reals(md: &ModelDescription, causality: &str) -> Vec<u32> {
    let wanted = |v: &&Variable| v.causality == causality && v.var_type == BaseType::Real;
    md.variables
        .iter()
        .filter(wanted)
        .map(|v| v.value_reference)
        .collect()
}
