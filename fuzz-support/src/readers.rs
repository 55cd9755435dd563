//! The reader targets: a URDF through the robot-file reader, an SSP
//! archive through the runner, `SystemStructure.ssd` and `.ssv` through
//! the `ssp` crate, `modelDescription.xml` through the read-side model
//! description. Each input is the bytes of one file. A refusal is a pass
//! when it is an error with a message; whatever is accepted is used as its
//! callers use it, and a panic is a finding.

use crate::archives::work_dir;
use flexjoint_dynamics::spatial::{
    arm_from_urdf, spatial_derivatives, Drive, Payload, SpatialRobot, SpatialWorkspace,
};
use flexjoint_dynamics::{Inputs, JointNominals, DEFAULT_COULOMB_VELOCITY};
use std::sync::OnceLock;

/// The text of an input: files are UTF-8, anything else is refused before
/// a reader sees it, as `read_to_string` refuses it.
fn text(data: &[u8]) -> Option<&str> {
    std::str::from_utf8(data).ok()
}

/// A URDF as `cargo xtask bundle --robot` and the plant read it: the
/// kinematics and inertias of the chain, then the arm with a drive per
/// joint is validated, and an accepted arm gives its nominal joint
/// inertias at q = 0 and its state derivatives at rest.
pub fn urdf(data: &[u8]) {
    let Some(text) = text(data) else { return };
    let arm = match arm_from_urdf(text) {
        Ok(a) => a,
        Err(e) => {
            assert!(!e.is_empty(), "a refused URDF says why");
            return;
        }
    };
    let n = arm.joints.len();
    assert!(n >= 1 && arm.links.len() == n, "one inertial per joint");
    let drive = Drive {
        k: 100.0,
        j: 1.0,
        b: 1.0,
        fv: 1.0,
        fc: 0.0,
    };
    let robot = SpatialRobot {
        joints: arm.joints,
        links: arm.links,
        drives: vec![drive; n],
        payload: Payload::default(),
        g: 9.81,
        coulomb_velocity: DEFAULT_COULOMB_VELOCITY,
    };
    if let Err(e) = robot.validate() {
        assert!(!e.to_string().is_empty(), "a refused arm says why");
        return;
    }
    let q0 = vec![0.0; n];
    let nominal = JointNominals::spatial_at(&robot, &q0);
    assert!(nominal.m_eff.iter().all(|m| *m > 0.0 || m.is_nan()));
    let mut ws = SpatialWorkspace::new(n);
    let x = vec![0.0; 4 * n];
    let zero = vec![0.0; n];
    let mut dx = vec![0.0; 4 * n];
    let inp = Inputs {
        u: &zero,
        tau_l: &zero,
        tau_e: &zero,
    };
    spatial_derivatives(&robot, &mut ws, &x, &inp, &mut dx);
}

/// `SystemStructure.ssd` as the runner reads it.
pub fn ssd(data: &[u8]) {
    read_back(
        "SSD",
        data,
        ssp::SystemStructure::from_xml,
        ssp::SystemStructure::to_xml,
        |s| {
            // What the runner reads of it: components, their bindings,
            // connections by name, the experiment.
            for c in &s.system.elements.components {
                let _ = s.component(&c.name);
            }
            let _ = s.default_experiment.map(|d| d.stop_time - d.start_time);
        },
    );
}

/// A `.ssv` parameter set as the runner reads it.
pub fn ssv(data: &[u8]) {
    read_back(
        ".ssv",
        data,
        |text| ssp::ParameterSet::from_xml(text, "fuzz.ssv"),
        ssp::ParameterSet::to_xml,
        |_| {},
    );
}

/// An SSP file of kind `what` through its reader `read`: a refusal says
/// why; what is read is `used` as the runner uses it, then written with
/// `write` and read again, which must succeed.
fn read_back<T: std::fmt::Debug>(
    what: &str,
    data: &[u8],
    read: impl Fn(&str) -> Result<T, ssp::XmlError>,
    write: impl Fn(&T) -> String,
    used: impl FnOnce(&T),
) {
    let Some(text) = text(data) else { return };
    match read(text) {
        Ok(file) => {
            used(&file);
            let again = read(&write(&file));
            assert!(
                again.is_ok(),
                "a read {what} written again is refused: {again:?}"
            );
        }
        Err(e) => assert!(!e.0.is_empty(), "a refused {what} says why"),
    }
}

/// `modelDescription.xml` as a master reads it: the read-side model
/// description, then the interface the SSP writer and the runner take
/// from it, and what the runner asks of it.
pub fn model_description(data: &[u8]) {
    let Some(text) = text(data) else { return };
    let md = match model_description::ReadModelDescription::parse(text) {
        Ok(md) => md,
        Err(e) => {
            assert!(!e.is_empty(), "a refused model description says why");
            return;
        }
    };
    let _ = (md.co_simulation(), md.model_exchange(), md.n_states());
    let _ = md.provides_directional_derivative();
    let _ = md.log_categories();
    for v in md.variables.iter().take(64) {
        assert!(md.variable(&v.name).is_some());
    }
    let _ = md.count_indexed("q");
    if let Ok(i) = ssp::fmu::Interface::of(&md, "fuzz") {
        let _ = i.connectors();
        for v in i.variables.iter().take(64) {
            let _ = i.has_feedthrough(&v.name);
        }
    }
}

/// An SSP archive (`.ssp`, a zip) through the runner's reader: unpacked,
/// its SSD and parameter sets read, its FMUs loaded, the system built.
pub fn ssp_archive(data: &[u8]) {
    static DIR: OnceLock<std::path::PathBuf> = OnceLock::new();
    let dir = DIR.get_or_init(|| {
        let d = work_dir().join("ssp");
        std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display()));
        d
    });
    let path = dir.join("input.ssp");
    std::fs::write(&path, data).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    match flexjoint_cosim::ssp_file::SspArchive::load(&path) {
        Ok(a) => {
            let _ = a.duration();
            if let Ok(system) = a.system() {
                let _ = system.components.len();
            }
        }
        Err(e) => assert!(!e.is_empty(), "a refused SSP says why"),
    }
}
