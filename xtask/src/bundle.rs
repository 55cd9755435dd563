//! `cargo xtask bundle`: build the release binaries and lay out and zip
//! each archive into `target/fmu/<ID>.fmu`. `modelDescription.xml` is
//! produced by the binary itself from the archive's resources (the
//! `fmiexport_model_description` entry point), so the XML is the table the
//! binary serves.

use crate::{cargo, root, run};
use std::ffi::{c_char, CStr, CString};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// One archive to build.
pub struct Archive {
    /// modelIdentifier: archive and binary name.
    pub id: String,
    /// Cargo package whose cdylib is the binary.
    pub package: &'static str,
    /// Files under `resources/`.
    pub resources: Vec<(String, String)>,
}

fn read(path: &Path) -> Result<String, String> {
    fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The plant archive for a robot file, the identifier written into it.
pub fn plant_archive(robot_file: &Path, id: &str) -> Result<Archive, String> {
    let text = read(robot_file)?;
    let mut table: toml::Table = text
        .parse()
        .map_err(|e| format!("{}: {e}", robot_file.display()))?;
    table.insert("model_identifier".into(), toml::Value::String(id.into()));
    Ok(Archive {
        id: id.into(),
        package: "fmu-plant",
        resources: vec![("robot.toml".into(), toml::to_string(&table).unwrap())],
    })
}

/// A controller archive: `law` is "rnn-dsc" or "composite".
pub fn controller_archive(id: &str, law: &str, n: usize, k_nom: Option<Vec<f64>>) -> Archive {
    let mut t = toml::Table::new();
    t.insert("model_identifier".into(), id.into());
    t.insert("law".into(), law.into());
    t.insert("n".into(), (n as i64).into());
    if let Some(k) = k_nom {
        t.insert(
            "k_nom".into(),
            toml::Value::Array(k.into_iter().map(Into::into).collect()),
        );
    }
    Archive {
        id: id.into(),
        package: "fmu-controller",
        resources: vec![("controller.toml".into(), toml::to_string(&t).unwrap())],
    }
}

fn default_archives() -> Result<Vec<Archive>, String> {
    let r = root().join("robots");
    Ok(vec![
        plant_archive(&r.join("paper-single-link.toml"), "FlexJointPlant")?,
        plant_archive(&r.join("two-link.toml"), "FlexJointPlant2")?,
        controller_archive("RnnDscController", "rnn-dsc", 1, None),
        controller_archive("RnnDscController2", "rnn-dsc", 2, None),
        controller_archive("CompositeController", "composite", 1, None),
    ])
}

/// The plant of a robot file plus both controllers for its joints:
/// `ID`, `ID_RnnDsc`, `ID_Composite`.
fn robot_archives(file: &Path, id: &str) -> Result<Vec<Archive>, String> {
    let plant = plant_archive(file, id)?;
    let table: toml::Table = plant.resources[0].1.parse().map_err(|e| format!("{e}"))?;
    let links = table
        .get("link")
        .and_then(|l| l.as_array())
        .ok_or_else(|| format!("{}: no [[link]] tables", file.display()))?;
    let k_nom = links
        .iter()
        .map(|l| {
            l.get("K")
                .and_then(|k| k.as_float().or(k.as_integer().map(|i| i as f64)))
        })
        .collect::<Option<Vec<f64>>>()
        .ok_or_else(|| format!("{}: every [[link]] needs a numeric K", file.display()))?;
    let n = links.len();
    Ok(vec![
        plant,
        controller_archive(&format!("{id}_RnnDsc"), "rnn-dsc", n, Some(k_nom)),
        controller_archive(&format!("{id}_Composite"), "composite", n, None),
    ])
}

fn valid_identifier(id: &str) -> bool {
    let mut c = id.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_')
        && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
}

/// Parses the command line and builds; returns the archives written.
pub fn bundle_cli(args: &[String]) -> Result<Vec<PathBuf>, String> {
    let mut robot = None;
    let mut name = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--robot" => robot = Some(it.next().ok_or("--robot needs a file")?.clone()),
            "--name" => name = Some(it.next().ok_or("--name needs an identifier")?.clone()),
            other => return Err(format!("bundle: unknown argument {other}")),
        }
    }
    let archives = match (robot, name) {
        (None, None) => default_archives()?,
        (Some(file), Some(id)) => {
            if !valid_identifier(&id) {
                return Err(format!(
                    "--name {id}: must be a C identifier (letters, digits, _)"
                ));
            }
            robot_archives(Path::new(&file), &id)?
        }
        _ => return Err("bundle: --robot and --name go together".into()),
    };
    build(&archives)
}

/// Builds the packages' release cdylibs and writes the archives.
pub fn build(archives: &[Archive]) -> Result<Vec<PathBuf>, String> {
    let mut packages: Vec<&str> = archives.iter().map(|a| a.package).collect();
    packages.sort_unstable();
    packages.dedup();
    let mut cmd = cargo();
    cmd.args(["build", "--release", "--quiet"]);
    for p in &packages {
        cmd.args(["-p", p]);
    }
    run(&mut cmd)?;
    let out_dir = root().join("target/fmu");
    fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let mut written = Vec::new();
    for a in archives {
        let lib = root()
            .join("target/release")
            .join(format!("lib{}.so", a.package.replace('-', "_")));
        let path = write_archive(a, &lib, &out_dir)?;
        eprintln!("xtask: wrote {}", path.display());
        written.push(path);
    }
    Ok(written)
}

fn write_archive(a: &Archive, lib: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let stage = out_dir.join(".stage").join(&a.id);
    let _ = fs::remove_dir_all(&stage);
    let res = stage.join("resources");
    fs::create_dir_all(&res).map_err(|e| e.to_string())?;
    for (name, text) in &a.resources {
        fs::write(res.join(name), text).map_err(|e| e.to_string())?;
    }
    let xml = model_description(lib, &res)?;
    let id_attr = format!("modelIdentifier=\"{}\"", a.id);
    if !xml.contains(&id_attr) {
        return Err(format!(
            "{}: the binary's description lacks {id_attr}",
            a.id
        ));
    }
    let binary = fs::read(lib).map_err(|e| format!("{}: {e}", lib.display()))?;

    let path = out_dir.join(format!("{}.fmu", a.id));
    let tmp = out_dir.join(format!(".{}.fmu.tmp", a.id));
    let file = fs::File::create(&tmp).map_err(|e| e.to_string())?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut add = |name: &str, data: &[u8]| -> Result<(), String> {
        zip.start_file(name, opts).map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", xml.as_bytes())?;
    add(&format!("binaries/linux64/{}.so", a.id), &binary)?;
    for (name, text) in &a.resources {
        add(&format!("resources/{name}"), text.as_bytes())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    fs::rename(&tmp, &path).map_err(|e| e.to_string())?;
    fs::write(stage.join("modelDescription.xml"), &xml).map_err(|e| e.to_string())?;
    Ok(path)
}

/// Asks the binary for its modelDescription.xml for `resources`.
fn model_description(lib: &Path, resources: &Path) -> Result<String, String> {
    // SAFETY: the library is one of ours; the entry points have the
    // signatures fmi-export defines.
    unsafe {
        let l = libloading::Library::new(lib).map_err(|e| format!("{}: {e}", lib.display()))?;
        let describe: libloading::Symbol<unsafe extern "C" fn(*const c_char) -> *mut c_char> = l
            .get(b"fmiexport_model_description")
            .map_err(|e| e.to_string())?;
        let free: libloading::Symbol<unsafe extern "C" fn(*mut c_char)> =
            l.get(b"fmiexport_free_string").map_err(|e| e.to_string())?;
        let dir = CString::new(resources.to_string_lossy().as_bytes()).unwrap();
        let p = describe(dir.as_ptr());
        let text = CStr::from_ptr(p).to_string_lossy().into_owned();
        free(p);
        match text.strip_prefix("error: ") {
            Some(e) => Err(format!("{}: {e}", resources.display())),
            None => Ok(text),
        }
    }
}
