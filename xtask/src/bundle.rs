//! `cargo xtask bundle`: build the release binaries and lay out and zip
//! each archive into `target/fmu/<ID>.fmu`. `modelDescription.xml` is
//! produced by the binary itself from the archive's resources (the
//! `fmiexport_model_description` entry point), so the XML is the table the
//! binary serves.

use crate::verify::{check_loops, Loop};
use crate::{cargo, root, run};
use flexjoint_control::{DefaultValue, Defaults, RobotDesign, Severity};
use flexjoint_dynamics::RobotFile;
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

/// A robot file or its URDF, refused over `limit` bytes (as the plant
/// refuses it at fmi2Instantiate).
fn read(path: &Path, limit: u64) -> Result<String, String> {
    model_description::bounded::read_to_string(path, limit)
}

/// The plant archive for a robot file, the identifier written into it. A
/// spatial arm's URDF (`urdf = "..."`, relative to the file) goes beside it
/// under `resources/`, and `urdf` then names it there.
pub fn plant_archive(robot_file: &Path, id: &str) -> Result<Archive, String> {
    let text = read(robot_file, fmi_export::MAX_RESOURCE_BYTES)?;
    let mut table: toml::Table = text
        .parse()
        .map_err(|e| format!("{}: {e}", robot_file.display()))?;
    table.insert("model_identifier".into(), toml::Value::String(id.into()));
    let mut resources = Vec::new();
    if let Some(urdf) = table.get("urdf") {
        let rel = urdf
            .as_str()
            .ok_or_else(|| format!("{}: urdf must be a file name", robot_file.display()))?;
        let path = robot_file.parent().unwrap_or(Path::new(".")).join(rel);
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .filter(|n| *n != "robot.toml")
            .ok_or_else(|| {
                format!(
                    "{}: urdf = {rel:?} names no usable file",
                    robot_file.display()
                )
            })?
            .to_string();
        let urdf_text = read(&path, flexjoint_dynamics::spatial::MAX_URDF_BYTES as u64)?;
        table.insert("urdf".into(), toml::Value::String(name.clone()));
        resources.push((name, urdf_text));
    }
    resources.insert(0, ("robot.toml".into(), toml::to_string(&table).unwrap()));
    Ok(Archive {
        id: id.into(),
        package: "fmu-plant",
        resources,
    })
}

/// A controller archive: `law` is "rnn-dsc" or "composite". `defaults` (a
/// `[defaults]` table of parameter start values) replaces the controller's
/// built-in defaults; the default archives have none. With `robot` (a plant
/// archive) the controller carries that plant's robot file (and URDF) as its
/// nominal arm (`robot = "robot.toml"` in `controller.toml`).
pub fn controller_archive(
    id: &str,
    law: &str,
    n: usize,
    defaults: Option<toml::Table>,
    robot: Option<&Archive>,
) -> Archive {
    let mut t = toml::Table::new();
    t.insert("model_identifier".into(), id.into());
    t.insert("law".into(), law.into());
    t.insert("n".into(), (n as i64).into());
    let mut robot_resources = Vec::new();
    if let Some(plant) = robot {
        t.insert("robot".into(), plant.resources[0].0.clone().into());
        robot_resources.clone_from(&plant.resources);
    }
    if let Some(d) = defaults {
        t.insert("defaults".into(), toml::Value::Table(d));
    }
    let mut resources = vec![("controller.toml".into(), toml::to_string(&t).unwrap())];
    resources.extend(robot_resources);
    Archive {
        id: id.into(),
        package: "fmu-controller",
        resources,
    }
}

/// A sensors archive (`JointSensors*`, `ID_Sensors`) for n joints.
pub fn sensors_archive(id: &str, n: usize) -> Archive {
    let mut t = toml::Table::new();
    t.insert("model_identifier".into(), id.into());
    t.insert("n".into(), (n as i64).into());
    Archive {
        id: id.into(),
        package: "fmu-sensors",
        resources: vec![("sensors.toml".into(), toml::to_string(&t).unwrap())],
    }
}

fn floats(v: &[f64]) -> toml::Value {
    toml::Value::Array(v.iter().map(|x| (*x).into()).collect())
}

/// The example robot file that `cargo xtask bundle` also builds (FlexJointPlant3*).
pub const THREE_LINK_FILE: &str = "robots/three-link-coulomb.toml";
/// The archive id of that build.
pub const THREE_LINK_ID: &str = "FlexJointPlant3";

/// The 7-joint spatial arm preset (FlexJointArm7*).
pub const ARM7_FILE: &str = "robots/arm7.toml";
/// The archive id of that build.
pub const ARM7_ID: &str = "FlexJointArm7";

/// The ids of the archives `cargo xtask bundle` writes by default, in its order.
pub fn default_archive_ids() -> Result<Vec<String>, String> {
    Ok(default_archives()?.into_iter().map(|a| a.id).collect())
}

fn default_archives() -> Result<Vec<Archive>, String> {
    let r = root().join("robots");
    let mut v = vec![
        plant_archive(&r.join("paper-single-link.toml"), "FlexJointPlant")?,
        plant_archive(&r.join("two-link.toml"), "FlexJointPlant2")?,
        controller_archive("RnnDscController", "rnn-dsc", 1, None, None),
        controller_archive("CompositeController", "composite", 1, None, None),
        sensors_archive("JointSensors", 1),
        sensors_archive("JointSensors2", 2),
    ];
    v.extend(preset_controllers(
        &r.join("two-link.toml"),
        "FlexJointPlant2",
        "RnnDscController2",
        "CompositeController2",
    )?);
    // The robot-file example, so that its closed loop is tested on every build
    // (flexjoint-cosim/tests/robot_file.rs).
    v.extend(robot_archives(
        &root().join(THREE_LINK_FILE),
        THREE_LINK_ID,
    )?);
    v.extend(robot_archives(&root().join(ARM7_FILE), ARM7_ID)?);
    Ok(v)
}

/// The `[defaults]` of a design as the archive's TOML.
pub fn defaults_table(d: &Defaults) -> toml::Table {
    d.iter()
        .map(|(k, v)| {
            let v = match v {
                DefaultValue::Real(x) => toml::Value::Float(*x),
                DefaultValue::PerJoint(x) => floats(x),
                DefaultValue::Bool(b) => toml::Value::Boolean(*b),
                DefaultValue::Integer(i) => toml::Value::Integer(*i),
            };
            (k.to_string(), v)
        })
        .collect()
}

/// The design rule's view of a robot file (`text`, relative paths from
/// `file`'s folder): parsed and checked by the plant's own reader, so a bad
/// file fails here with the variable named. Returns the plant's URDF text too.
pub fn robot_design(file: &Path, text: &str, urdf: Option<&str>) -> Result<RobotDesign, String> {
    let at = |e: String| format!("{}: {e}", file.display());
    let parsed = RobotFile::parse(text).map_err(at)?;
    if parsed.is_spatial() {
        let urdf = urdf.ok_or_else(|| at("a spatial robot file needs its URDF".into()))?;
        let robot = parsed.spatial(urdf).map_err(at)?;
        robot.validate().map_err(|e| at(e.to_string()))?;
        let u_max: Option<Vec<f64>> = parsed.joint.iter().map(|j| j.u_max).collect();
        Ok(RobotDesign::spatial(&robot, &parsed.start_angles(), u_max))
    } else {
        let robot = parsed.robot();
        robot.validate().map_err(|e| at(e.to_string()))?;
        Ok(RobotDesign::planar(&robot))
    }
}

/// The rule's findings on a design ([`RobotDesign::findings`]): a quantity
/// the derived controllers cannot work with refuses the build, naming the
/// joint and the quantity; one outside the region the rule was validated on
/// is printed as a warning. Returns the warnings.
pub fn check_design(d: &RobotDesign, file: &Path, id: &str) -> Result<Vec<String>, String> {
    let mut warnings = Vec::new();
    let mut refused = Vec::new();
    for f in d.findings() {
        match f.severity {
            Severity::Refuse => refused.push(format!("{f}")),
            Severity::Warn => {
                let w = format!("{id}: {f}");
                eprintln!("warning: {w}");
                warnings.push(w);
            }
        }
    }
    if refused.is_empty() {
        Ok(warnings)
    } else {
        Err(format!(
            "{}: the derived controllers of {id} would not hold: {}",
            file.display(),
            refused.join("; ")
        ))
    }
}

/// A preset plant's controllers built without a robot-file suffix
/// (`RnnDscController2`, `CompositeController2` for FlexJointPlant2): the
/// `[defaults]` the rule derives from the preset's robot file as for a
/// robot-file build ([`RobotDesign`]), with the preset's own built-in
/// reference, so that both controllers of the plant track the same q_d and
/// plan with the same nominal model.
fn preset_controllers(
    file: &Path,
    plant_id: &str,
    rnn_id: &str,
    comp_id: &str,
) -> Result<[Archive; 2], String> {
    let plant = plant_archive(file, plant_id)?;
    let urdf = plant.resources.get(1).map(|r| r.1.as_str());
    let d = robot_design(file, &plant.resources[0].1, urdf)?;
    check_design(&d, file, rnn_id)?;
    let n = d.joints.len();
    let rnn = defaults_table(&d.preset_defaults(d.rnn_dsc_gains()));
    let comp = defaults_table(&d.preset_defaults(d.composite_gains()));
    Ok([
        controller_archive(rnn_id, "rnn-dsc", n, Some(rnn), Some(&plant)),
        controller_archive(comp_id, "composite", n, Some(comp), Some(&plant)),
    ])
}

/// The plant of a robot file plus both controllers and the sensors for its
/// joints: `ID`, `ID_RnnDsc`, `ID_Composite`, `ID_Sensors`, the controllers'
/// defaults derived from the file ([`RobotDesign`]). The file is read by the
/// plant's own parser and checked like at instantiation, so a bad file fails
/// here with the variable named.
pub fn robot_archives(file: &Path, id: &str) -> Result<Vec<Archive>, String> {
    let plant = plant_archive(file, id)?;
    let urdf = plant.resources.get(1).map(|r| r.1.as_str());
    let d = robot_design(file, &plant.resources[0].1, urdf)?;
    check_design(&d, file, id)?;
    let n = d.joints.len();
    let rnn = defaults_table(&d.rnn_dsc_defaults());
    let comp = defaults_table(&d.composite_defaults());
    let rnn = controller_archive(
        &format!("{id}_RnnDsc"),
        "rnn-dsc",
        n,
        Some(rnn),
        Some(&plant),
    );
    let comp = controller_archive(
        &format!("{id}_Composite"),
        "composite",
        n,
        Some(comp),
        Some(&plant),
    );
    Ok(vec![
        plant,
        rnn,
        comp,
        sensors_archive(&format!("{id}_Sensors"), n),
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
    let mut plant_only = false;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--robot" => robot = Some(it.next().ok_or("--robot needs a file")?.clone()),
            "--name" => name = Some(it.next().ok_or("--name needs an identifier")?.clone()),
            "--plant-only" => plant_only = true,
            other => return Err(format!("bundle: unknown argument {other}")),
        }
    }
    if plant_only && robot.is_none() {
        return Err("bundle: --plant-only goes with --robot FILE --name ID".into());
    }
    let (archives, systems, loops) = match (robot, name) {
        (None, None) => {
            let a = default_archives()?;
            let ids: Vec<String> = a.iter().map(|a| a.id.clone()).collect();
            (a, crate::systems::default_systems(&ids), default_loops())
        }
        (Some(file), Some(id)) => {
            if !valid_identifier(&id) {
                return Err(format!(
                    "--name {id}: must be a C identifier (letters, digits, _)"
                ));
            }
            if plant_only {
                (
                    vec![plant_archive(Path::new(&file), &id)?],
                    Vec::new(),
                    Vec::new(),
                )
            } else {
                (
                    robot_archives(Path::new(&file), &id)?,
                    crate::systems::robot_loops(&id),
                    Loop::of_robot(&id).into_iter().collect(),
                )
            }
        }
        _ => return Err("bundle: --robot and --name go together".into()),
    };

    let written = build(&archives)?;
    if let Err(e) = check_loops(&loops, &root().join("target/fmu")) {
        for path in &written {
            let _ = fs::remove_file(path);
        }
        return Err(format!("{e} (its archives are removed)"));
    }
    crate::systems::write_all(&systems)?;
    Ok(written)
}

/// The closed loops of the default archives checked after they are built:
/// each preset controller on its plant, each robot-file build's.
fn default_loops() -> Vec<Loop> {
    let mut v: Vec<Loop> = Loop::pair("FlexJointPlant", "RnnDscController", "CompositeController")
        .into_iter()
        .chain(Loop::pair(
            "FlexJointPlant2",
            "RnnDscController2",
            "CompositeController2",
        ))
        .collect();
    v.extend(Loop::of_robot(THREE_LINK_ID));
    v.extend(Loop::of_robot(ARM7_ID));
    v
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
    write_archives(archives, &root().join("target/fmu"))
}

/// Writes the archives into `out_dir` from the packages' release cdylibs
/// (built by [`build`]).
pub fn write_archives(archives: &[Archive], out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let mut written = Vec::new();
    for a in archives {
        let lib = root()
            .join("target/release")
            .join(format!("lib{}.so", a.package.replace('-', "_")));
        let path = write_archive(a, &lib, out_dir)?;
        eprintln!("xtask: wrote {}", path.display());
        written.push(path);
    }
    Ok(written)
}

fn write_archive(a: &Archive, lib: &Path, out_dir: &Path) -> Result<PathBuf, String> {
    let stage = out_dir.join(".stage").join(&a.id);
    let _ = fs::remove_dir_all(&stage);
    let res = stage.join("resources");
    let at = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
    fs::create_dir_all(&res).map_err(|e| at(&res, e))?;
    for (name, text) in &a.resources {
        let file = res.join(name);
        fs::write(&file, text).map_err(|e| at(&file, e))?;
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
    write_zip(&path, |add| {
        add("modelDescription.xml", xml.as_bytes())?;
        add(&format!("binaries/linux64/{}.so", a.id), &binary)?;
        for (name, text) in &a.resources {
            add(&format!("resources/{name}"), text.as_bytes())?;
        }
        Ok(())
    })?;
    let staged = stage.join("modelDescription.xml");
    fs::write(&staged, &xml).map_err(|e| at(&staged, e))?;
    Ok(path)
}

/// Adds one entry (name in the archive, contents) to the archive being written.
pub(crate) type AddEntry<'a> = dyn FnMut(&str, &[u8]) -> Result<(), String> + 'a;

/// Writes a zip archive (deflated entries, mode 0644) whose entries `fill`
/// adds, through a temporary file beside `path` renamed at the end, so that
/// `path` is never a half-written archive.
pub(crate) fn write_zip(
    path: &Path,
    fill: impl FnOnce(&mut AddEntry) -> Result<(), String>,
) -> Result<(), String> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    let file = fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    fill(&mut |name: &str, data: &[u8]| {
        zip.start_file(name, opts).map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())
    })?;
    zip.finish().map_err(|e| e.to_string())?;
    fs::rename(&tmp, path).map_err(|e| format!("{} -> {}: {e}", tmp.display(), path.display()))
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

#[cfg(test)]
mod tests {
    use super::*;
    use flexjoint_control::{JointModel, Rule};
    use flexjoint_dynamics::{Link, Robot};

    /// A folder of the test `tag`'s own under the temporary directory
    /// (the process id in its name), created.
    fn scratch_dir(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("xtask-{tag}-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// The text of the shipped file `path` (from the workspace root).
    fn shipped(path: &str) -> String {
        fs::read_to_string(root().join(path)).unwrap()
    }

    fn paper_link() -> Link {
        Robot::paper_single_link().links[0]
    }

    /// The `[defaults]` entry `key` of a design, as numbers.
    fn entry(d: &Defaults, key: &str) -> Vec<f64> {
        match &d
            .iter()
            .find(|(k, _)| *k == key)
            .unwrap_or_else(|| panic!("{key}"))
            .1
        {
            DefaultValue::PerJoint(v) => v.clone(),
            DefaultValue::Real(x) => vec![*x],
            DefaultValue::Bool(b) => vec![f64::from(u8::from(*b))],
            DefaultValue::Integer(i) => vec![*i as f64],
        }
    }

    #[test]
    fn robot_defaults_of_the_paper_robot_are_its_nominal_model() {
        let d = RobotDesign::planar(&Robot::paper_single_link());
        let j = d.joints[0];
        assert!((j.m_diag - 0.1).abs() < 1e-15 && (j.m_eff - 0.1).abs() < 1e-15);
        assert!((j.mgl - 0.98).abs() < 1e-15);
        let rnn = d.rnn_dsc_gains();
        assert!((entry(&rnn, "paper.K_nom")[0] - 100.0).abs() < 1e-9);
        assert_eq!(entry(&rnn, "paper.gain_s2")[0], 1.0);
        let c = d.composite_gains();
        assert!((entry(&c, "inertia")[0] - 1.1).abs() < 1e-12);
        assert!((entry(&c, "damping")[0] - 2.0).abs() < 1e-15);
        // The single link is the fixed point of the rule: its elastic mode is
        // slow enough for the step (w_e h = 0.033) that neither step bound
        // acts, and the gains are its own tuning.
        assert!((entry(&c, "omega_n")[0] - 9.95).abs() < 0.01);
        assert!((entry(&c, "K_v")[0] - 19.9).abs() < 0.01);
        assert!((entry(&rnn, "sp.k1")[0] - 9.95).abs() < 0.01);
        assert!((entry(&rnn, "sp.K_v")[0] - 39.8).abs() < 0.01);
    }

    #[test]
    fn robot_defaults_of_the_two_link_match_the_closed_form() {
        // M(0) of the planar 2R arm (NominalJoint::for_joints(2)).
        let rod = |m: f64, l: f64| Link {
            m,
            l,
            lc: l / 2.0,
            inertia: m * l * l / 12.0,
            ..paper_link()
        };
        let d = RobotDesign::planar(&Robot::new(vec![rod(2.0, 0.35), rod(0.85, 0.31)], 9.8));
        let nom = [
            (2.0 * 0.175 + 0.85 * 0.35 + 0.85 * 0.155) * 9.8,
            0.85 * 0.155 * 9.8,
        ];
        let (i1, i2) = (2.0 * 0.35f64.powi(2) / 12.0, 0.85 * 0.31f64.powi(2) / 12.0);
        let m11 = i1
            + i2
            + 2.0 * 0.175f64.powi(2)
            + 0.85 * (0.35f64.powi(2) + 0.155f64.powi(2) + 2.0 * 0.35 * 0.155);
        let m12 = i2 + 0.85 * (0.155f64.powi(2) + 0.35 * 0.155);
        let m22 = i2 + 0.85 * 0.155f64.powi(2);
        let det = m11 * m22 - m12 * m12;
        for (j, b) in d.joints.iter().zip(nom) {
            assert!((j.mgl - b).abs() < 1e-12, "{} {b}", j.mgl);
        }
        let j = &d.joints;
        assert!((j[0].m_diag - m11).abs() < 1e-12 && (j[1].m_diag - m22).abs() < 1e-12);
        assert!((j[0].m_eff - det / m22).abs() < 1e-12 && (j[1].m_eff - det / m11).abs() < 1e-12);
    }

    /// The closed-form gravity stiffness is the slope of the plant's own
    /// gravity torque G(q) at q = 0 (central differences), for the shipped
    /// three-link example.
    #[test]
    fn gravity_stiffness_is_the_slope_of_the_plants_gravity_torque() {
        let text = shipped(THREE_LINK_FILE);
        let robot = RobotFile::parse(&text).unwrap().robot();
        let d = RobotDesign::planar(&robot);
        let eps = 1e-6;
        for i in 0..robot.n() {
            let mut q = vec![0.0; robot.n()];
            q[i] = eps;
            let gp = flexjoint_dynamics::gravity_vector(&robot, &q)[i];
            q[i] = -eps;
            let gm = flexjoint_dynamics::gravity_vector(&robot, &q)[i];
            let slope = (gp - gm) / (2.0 * eps);
            let mgl = d.joints[i].mgl;
            assert!(
                (slope - mgl).abs() < 1e-7 * mgl,
                "joint {}: {slope} vs {mgl}",
                i + 1
            );
        }
    }

    /// A robot file the plant would refuse is refused by the bundler, naming it.
    #[test]
    fn a_bad_robot_file_is_refused_with_the_variable_named() {
        let dir = scratch_dir("robot");
        let text = shipped(THREE_LINK_FILE);
        let bad = dir.join("bad.toml");
        fs::write(&bad, text.replacen("K = 300.0", "K = -300.0", 1)).unwrap();
        let e = robot_archives(&bad, "Bad").err().unwrap();
        assert!(e.contains("K[2]"), "{e}");
        fs::write(&bad, text.replacen("Fv = 0.4", "Fvv = 0.4", 1)).unwrap();
        let e = robot_archives(&bad, "Bad").err().unwrap();
        assert!(e.contains("Fvv"), "{e}");
        let _ = fs::remove_dir_all(&dir);
    }

    /// A 10 MB URDF is refused from its length, naming the bound, at once.
    #[test]
    fn a_10_mb_urdf_is_refused_unread() {
        let dir = scratch_dir("urdf");
        let arm = shipped(ARM7_FILE);
        fs::write(
            dir.join("arm.toml"),
            arm.replace("urdf = \"arm7.urdf\"", "urdf = \"huge.urdf\""),
        )
        .unwrap();
        let f = fs::File::create(dir.join("huge.urdf")).unwrap();
        f.set_len(10_000_000).unwrap();
        let t0 = std::time::Instant::now();
        let e = robot_archives(&dir.join("arm.toml"), "Huge").err().unwrap();
        assert!(t0.elapsed().as_secs_f64() < 1.0);
        assert!(
            e.ends_with("huge.urdf of 10000000 bytes exceeds the bound of 4194304 bytes"),
            "{e}"
        );
        let _ = fs::remove_dir_all(&dir);
    }

    /// The three-link example: K_nom from the loop-gain rule, capped at K on
    /// joint 3, where gain_s2 takes over; G2 / (10 G1) by hand from M(0).
    #[test]
    fn three_link_rnn_dsc_defaults_keep_the_loop_gain_ratio() {
        let text = shipped(THREE_LINK_FILE);
        let robot = RobotFile::parse(&text).unwrap().robot();
        let d = RobotDesign::planar(&robot);
        let rnn = d.rnn_dsc_gains();
        let (k_nom, g) = (entry(&rnn, "paper.K_nom"), entry(&rnn, "paper.gain_s2"));
        for (i, l) in robot.links.iter().enumerate() {
            let (g1, g2) = (l.k / (d.joints[i].m_eff * k_nom[i]), k_nom[i] / l.j);
            if k_nom[i] < l.k {
                assert!(
                    (g2 / g1 - 10.0).abs() < 1e-9,
                    "joint {}: G2/G1 = {}",
                    i + 1,
                    g2 / g1
                );
                assert_eq!(g[i], 1.0, "joint {}", i + 1);
            } else {
                assert!(
                    (g[i] - g2 / (10.0 * g1)).abs() < 1e-12 && g[i] < 1.0,
                    "joint {}",
                    i + 1
                );
            }
        }
        // Joint 3 of the example is the capped one (K_nom = K = 150).
        assert_eq!(k_nom[2], 150.0);
        assert!((g[2] - 0.446).abs() < 1e-3, "{}", g[2]);
    }

    /// The two-link preset's controllers (RnnDscController2,
    /// CompositeController2) carry the rule's defaults on robots/two-link.toml
    /// and one nominal model, that of the design joints (between M_ii(0),
    /// by hand, and the smallest inertia with the other joint free), keep the
    /// preset's own reference, and give the paper's law the loop inertia
    /// 1 / (M(0)^-1)_ii, by hand.
    #[test]
    fn two_link_preset_controllers_carry_the_rules_defaults() {
        let file = root().join("robots/two-link.toml");
        let [rnn, comp] = preset_controllers(
            &file,
            "FlexJointPlant2",
            "RnnDscController2",
            "CompositeController2",
        )
        .unwrap();
        let d = robot_design(&file, &fs::read_to_string(&file).unwrap(), None).unwrap();
        let (m1, m2, l1, l2) = (2.0, 0.85, 0.35, 0.31);
        let (c1, c2) = (l1 / 2.0, l2 / 2.0);
        let (i1, i2) = (m1 * l1 * l1 / 12.0, m2 * l2 * l2 / 12.0);
        let m11 = i1 + i2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2);
        let m22 = i2 + m2 * c2 * c2;
        let m12 = i2 + m2 * (c2 * c2 + l1 * c2);
        let m_eff = [m11 - m12 * m12 / m22, m22 - m12 * m12 / m11];
        let mut nominal = Vec::new();
        for (a, law, gains) in [
            (&rnn, "rnn-dsc", d.rnn_dsc_gains()),
            (&comp, "composite", d.composite_gains()),
        ] {
            let c: toml::Table = a.resources[0].1.parse().unwrap();
            assert_eq!(
                (c["n"].as_integer(), c["law"].as_str()),
                (Some(2), Some(law))
            );
            let t = c["defaults"].as_table().unwrap();
            assert_eq!(t, &defaults_table(&d.preset_defaults(gains)));
            assert!(!t.contains_key("ref_amplitude"), "the preset's reference");
            nominal.push(reals(t, "nom_I"));
        }
        assert_eq!(nominal[0], nominal[1], "one nominal model");
        let design = d.design_joints();
        for (i, m_ii) in [m11, m22].into_iter().enumerate() {
            assert!((d.joints[i].m_diag - m_ii).abs() < 1e-12, "joint {}", i + 1);
            assert_eq!(nominal[0][i], design[i].m_diag, "joint {}", i + 1);
            assert!(
                nominal[0][i] <= m_ii + 1e-12 && nominal[0][i] >= m_eff[i] - 1e-12,
                "joint {}: nom_I {} outside [{}, {m_ii}]",
                i + 1,
                nominal[0][i],
                m_eff[i]
            );
        }
        let c: toml::Table = rnn.resources[0].1.parse().unwrap();
        let loop_inertia = reals(c["defaults"].as_table().unwrap(), "paper.loop_inertia");
        for i in 0..2 {
            assert!(
                (loop_inertia[i] - m_eff[i]).abs() < 1e-12,
                "{loop_inertia:?}"
            );
        }
    }

    /// The array of numbers `key` of a `[defaults]` table.
    fn reals(defaults: &toml::Table, key: &str) -> Vec<f64> {
        defaults[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_float().unwrap())
            .collect()
    }

    /// A URDF arm's defaults read the inertia at the start pose q0 of the
    /// file (CRBA of the spatial arm) and along the reference's path, centre
    /// the reference on q0 and take u_max from the file; every gain is the
    /// rule's ([`Rule`]) on the joint it designs for, by hand here.
    #[test]
    fn arm7_defaults_come_from_the_inertia_at_the_start_pose() {
        let v = robot_archives(&root().join(ARM7_FILE), "FlexJointArm7").unwrap();
        let file = RobotFile::parse(&v[0].resources[0].1).unwrap();
        let robot = file.spatial(&v[0].resources[1].1).unwrap();
        let q0 = file.start_angles();
        assert!(q0.iter().any(|q| *q != 0.0));
        let m = flexjoint_dynamics::spatial::spatial_mass_matrix(&robot, &q0);
        let d = RobotDesign::spatial(&robot, &q0, None);
        let r: Rule = d.rule;
        let joints: Vec<JointModel> = d.design_joints();
        let t: toml::Table = v[2].resources[0].1.parse().unwrap();
        let c = t["defaults"].as_table().unwrap();
        let t: toml::Table = v[1].resources[0].1.parse().unwrap();
        let s = t["defaults"].as_table().unwrap();
        assert!(!s.contains_key("law"), "the default law, the real-loop one");
        let close = |t: &toml::Table, k: &str, i: usize, want: f64| {
            let got = reals(t, k)[i];
            assert!(
                (got - want).abs() <= 1e-9 * want.abs().max(1e-300),
                "{k}[{}] {got} {want}",
                i + 1
            );
        };
        for i in 0..7 {
            let dr = &robot.drives[i];
            assert_eq!(d.joints[i].m_diag, m[(i, i)]);
            let j = &joints[i];
            assert!(
                j.m_diag <= m[(i, i)] + 1e-15,
                "designed for at most M_ii(q0)"
            );
            let we = (dr.k * (1.0 / j.m_diag + 1.0 / dr.j)).sqrt();
            let ws = (r.slow_fraction * we).min(r.slow_per_step / r.design_step);
            let kv =
                |zeta: f64| (2.0 * zeta * dr.j * we).min(r.fast_loop_gain * dr.j / r.design_step);
            close(c, "inertia", i, j.m_diag + dr.j);
            close(c, "omega_n", i, ws);
            close(c, "K_v", i, kv(r.composite_fast_damping));
            close(c, "K_i", i, r.composite_integral_ratio * ws.powi(3));
            assert_eq!(reals(c, "mgl")[i], 0.0);
            close(s, "sp.k1", i, ws);
            close(s, "sp.k2", i, 0.8 * ws);
            close(s, "sp.K_v", i, kv(r.fast_damping));
            close(s, "sp.K_i", i, r.integral_ratio * ws.powi(3));
            close(s, "nom_I", i, j.m_diag);
            close(s, "nom_J", i, dr.j);
            assert_eq!(reals(s, "nom_Mgl")[i], 0.0);
            for t in [c, s] {
                assert_eq!(reals(t, "ref_offset")[i], q0[i]);
                assert_eq!(reals(t, "u_max")[i], file.joint[i].u_max.unwrap());
            }
        }
        assert_eq!(s["sp.Gamma"].as_float(), Some(r.network_gamma));
        assert_eq!(
            s["sp.motor_loop_gain_max"].as_float(),
            Some(r.fast_loop_gain)
        );
        // M(q0) differs from M(0): the rule does read the start pose.
        let m0 = flexjoint_dynamics::spatial::spatial_mass_matrix(&robot, &[0.0; 7]);
        assert!((m0[(1, 1)] - m[(1, 1)]).abs() > 0.1 * m[(1, 1)]);
    }

    /// `--plant-only` builds a robot file's plant alone: without `--robot`
    /// it is refused before anything is built.
    #[test]
    fn plant_only_goes_with_a_robot_file() {
        let e = bundle_cli(&["--plant-only".to_string()]).unwrap_err();
        assert!(e.contains("--plant-only goes with --robot"), "{e}");
    }

    /// A robot file whose drive cannot hold the arm along the reference (a
    /// torque limit below the gravity torque) is refused, naming the joint
    /// and the quantity; one outside the validated region builds with a
    /// warning naming them; the shipped files build without a refusal.
    #[test]
    fn the_bundler_refuses_or_warns_outside_the_rules_region() {
        let dir = scratch_dir("findings");
        let text = shipped(ARM7_FILE);
        fs::write(dir.join("arm7.urdf"), shipped("robots/arm7.urdf")).unwrap();
        // Joint 4 holds 18.6 N m of gravity at q0 (Gaz et al.'s inertias); 5 N m cannot.
        let weak = dir.join("weak.toml");
        let mut n = 0;
        let edited: String = text
            .lines()
            .map(|l| {
                if l.starts_with("u_max") {
                    n += 1;
                    if n == 4 {
                        return "u_max = 5.0".to_string();
                    }
                }
                l.to_string()
            })
            .collect::<Vec<_>>()
            .join("\n");
        fs::write(&weak, edited).unwrap();
        let e = robot_archives(&weak, "Weak").err().expect("refused");
        assert!(
            e.contains("joint 4") && e.contains("gravity torque") && e.contains("u_max"),
            "{e}"
        );
        // A design step of 1e-2 s puts every elastic mode far past the region.
        let file = root().join(ARM7_FILE);
        let mut d = robot_design(&file, &text, Some(&shipped("robots/arm7.urdf"))).unwrap();
        assert!(check_design(&d, &file, "FlexJointArm7").unwrap().is_empty());
        d.rule.design_step = 1e-2;
        let w = check_design(&d, &file, "FlexJointArm7").unwrap();
        assert!(
            w.iter()
                .any(|w| w.contains("joint 7") && w.contains("h w_e")),
            "{w:?}"
        );
        // The planar presets build, with a warning naming the joint whose
        // slow loop is below the validated w_s (the two-link's joint 1:
        // elastic mode 21 rad/s, w_s = 0.3 w_e = 6.6 rad/s on the design
        // inertia; the three-link's joints 1-3).
        for (f, joint) in [
            (THREE_LINK_FILE, "joint 1"),
            ("robots/two-link.toml", "joint 1"),
        ] {
            let p = root().join(f);
            let d = robot_design(&p, &fs::read_to_string(&p).unwrap(), None).unwrap();
            let w = check_design(&d, &p, "preset").unwrap();
            assert!(
                w.iter().any(|w| w.contains(joint)
                    && w.contains("w_s = ")
                    && w.contains("below 25 rad/s")),
                "{f}: {w:?}"
            );
        }
        let _ = fs::remove_dir_all(&dir);
    }
}
