//! The archives of `target/fmu/` (built by `cargo xtask bundle`) the FMU
//! targets instantiate: their `modelDescription.xml` and `resources/`,
//! unpacked once per process.

use model_description::ReadModelDescription;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

/// Which adapter an archive's binary is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Adapter {
    Plant,
    Controller,
    Sensors,
}

impl Adapter {
    /// The archives of this adapter that `cargo xtask bundle` writes.
    pub fn archives(self) -> &'static [&'static str] {
        match self {
            Adapter::Plant => &[
                "FlexJointPlant",
                "FlexJointPlant2",
                "FlexJointPlant3",
                "FlexJointArm7",
            ],
            Adapter::Controller => &[
                "RnnDscController",
                "RnnDscController2",
                "CompositeController",
                "CompositeController2",
                "FlexJointPlant3_RnnDsc",
                "FlexJointPlant3_Composite",
                "FlexJointArm7_RnnDsc",
                "FlexJointArm7_Composite",
            ],
            Adapter::Sensors => &[
                "JointSensors",
                "JointSensors2",
                "FlexJointPlant3_Sensors",
                "FlexJointArm7_Sensors",
            ],
        }
    }

    /// The adapter's name in its targets' names (`fmu_state_plant`,
    /// `resource_controller`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Adapter::Plant => "plant",
            Adapter::Controller => "controller",
            Adapter::Sensors => "sensors",
        }
    }

    /// The name of the resource file the binary reads at fmi2Instantiate.
    pub fn resource_file(self) -> &'static str {
        match self {
            Adapter::Plant => "robot.toml",
            Adapter::Controller => "controller.toml",
            Adapter::Sensors => "sensors.toml",
        }
    }
}

/// The workspace root (this crate lives in `fuzz-support/`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fuzz-support/ is inside the workspace")
        .to_path_buf()
}

/// This process's scratch folder, `target/fuzz-work/<pid>/`. The first
/// call removes the folders of processes that no longer run.
pub fn work_dir() -> PathBuf {
    static SWEPT: OnceLock<()> = OnceLock::new();
    let all = workspace_root().join("target/fuzz-work");
    SWEPT.get_or_init(|| {
        for e in std::fs::read_dir(&all).into_iter().flatten().flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            let gone = name.parse::<u32>().is_ok_and(|pid| {
                pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists()
            });
            if gone {
                let _ = std::fs::remove_dir_all(e.path());
            }
        }
    });
    all.join(std::process::id().to_string())
}

/// One unpacked archive.
pub struct Archive {
    pub id: String,
    /// The unpacked archive (modelDescription.xml, resources/, and
    /// binaries/ when asked for).
    pub dir: PathBuf,
    pub md: ReadModelDescription,
}

impl Archive {
    /// The GUID of its modelDescription.xml.
    pub fn guid(&self) -> &str {
        &self.md.doc.guid
    }

    /// The `file://` URI of its resources/ folder.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.dir.join("resources"))
    }

    /// The value reference of the variable `name`.
    pub fn vr(&self, name: &str) -> Option<u32> {
        self.md.variable(name).map(|v| v.value_reference)
    }
}

pub use fmi2_sys::file_uri;

/// The unpacked archives of this process, by (id, with binaries).
type Cache = Mutex<HashMap<(String, bool), Arc<Archive>>>;

/// `target/fmu/<id>.fmu`, unpacked (without its binaries unless
/// `binaries`), once per process.
pub fn archive(id: &str, binaries: bool) -> Result<Arc<Archive>, String> {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    let key = (id.to_string(), binaries);
    // Held while unpacking: two threads must not unpack into one folder.
    let mut cache = cache.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(a) = cache.get(&key) {
        return Ok(a.clone());
    }
    let a = Arc::new(unpack(id, binaries)?);
    cache.insert(key, a.clone());
    Ok(a)
}

fn unpack(id: &str, binaries: bool) -> Result<Archive, String> {
    let path = workspace_root()
        .join("target/fmu")
        .join(format!("{id}.fmu"));
    let file = std::fs::File::open(&path)
        .map_err(|e| format!("{}: {e} (run cargo xtask bundle first)", path.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", path.display()))?;
    let dir = work_dir().join(if binaries {
        format!("{id}-bin")
    } else {
        id.into()
    });
    let _ = std::fs::remove_dir_all(&dir);
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| e.to_string())?;
        let Some(name) = entry.enclosed_name() else {
            continue;
        };
        if entry.is_dir() || (!binaries && name.starts_with("binaries")) {
            continue;
        }
        let out = dir.join(name);
        std::fs::create_dir_all(out.parent().unwrap()).map_err(|e| e.to_string())?;
        let mut f = std::fs::File::create(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        std::io::copy(&mut entry, &mut f).map_err(|e| format!("{}: {e}", out.display()))?;
    }
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
        .map_err(|e| format!("{id}: modelDescription.xml: {e}"))?;
    let md = ReadModelDescription::parse(&xml).map_err(|e| format!("{id}: {e}"))?;
    Ok(Archive {
        id: id.into(),
        dir,
        md,
    })
}
