//! The `[defaults]` table of `resources/controller.toml` (written by
//! `cargo xtask bundle --robot`): parsing, application, validation with the key named.

use super::*;

/// Loads a controller from `text` as its `resources/controller.toml`.
fn load(text: &str) -> Result<Controller, String> {
    let dir = std::env::temp_dir().join(format!(
        "fmu-controller-defaults-{}-{:x}",
        std::process::id(),
        text.len() * 7919 + text.bytes().map(usize::from).sum::<usize>()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(RESOURCE_FILE), text).unwrap();
    let r = Controller::load(&dir).map(|(c, _)| c);
    let _ = std::fs::remove_dir_all(&dir);
    r
}

const COMPOSITE3: &str = r#"
model_identifier = "X_Composite"
law = "composite"
n = 3
[defaults]
inertia = [1.6, 0.44, 0.1067]
mgl = [20.6, 4.9, 0.49]
damping = [2.5, 1.9, 1.2]
omega_n = [10.2, 16.7, 46.4]
K_v = [10.2, 10, 9]
ref_amplitude = [0.5, 0.5, 0.5]
"#;

#[test]
fn defaults_are_parsed_and_applied() {
    let c = load(COMPOSITE3).unwrap();
    assert_eq!(c.params.joints("inertia"), [1.6, 0.44, 0.1067]);
    assert_eq!(c.params.joints("K_v"), [10.2, 10.0, 9.0]); // integers accepted for Reals
    assert_eq!(c.params.joints("ref_amplitude"), [0.5; 3]);
    // Untouched parameters keep the built-in defaults.
    assert_eq!(c.params.joints("zeta"), [1.0; 3]);
    let p = c.params.composite().unwrap();
    assert_eq!(p.slow.mgl, [20.6, 4.9, 0.49]);
    // The file round-trips through the serde struct.
    let f: ControllerFile = toml::from_str(COMPOSITE3).unwrap();
    let back: ControllerFile = toml::from_str(&toml::to_string(&f).unwrap()).unwrap();
    assert_eq!(f, back);
    // Scalars, Integers and Booleans of the RnnDsc law, with k_nom alongside.
    let c = load(
        r#"
model_identifier = "X"
law = "rnn-dsc"
n = 2
k_nom = [90.0, 150.0]
[defaults]
gamma = 0.3
hidden = 12
command_filtered = false
"#,
    )
    .unwrap();
    assert_eq!(c.params.get("gamma"), 0.3);
    assert_eq!(c.params.get("hidden"), 12.0);
    assert_eq!(c.params.joints("K_nom"), [90.0, 150.0]);
}

#[test]
fn the_start_values_in_the_description_are_the_defaults() {
    let c = load(COMPOSITE3).unwrap();
    let xml = model_description::to_xml(&variables::table("X_Composite", &c.params).description);
    let at = xml.find("name=\"inertia[3]\"").expect("inertia[3]");
    let var = &xml[at..at + xml[at..].find("</ScalarVariable>").unwrap()];
    assert!(var.contains("start=\"0.1067\""), "{var}");
}

#[test]
fn no_defaults_table_leaves_the_archives_bit_identical() {
    for (law, n, text) in [
        (
            Law::RnnDsc,
            1,
            "model_identifier = \"RnnDscController\"\nlaw = \"rnn-dsc\"\nn = 1\n",
        ),
        (
            Law::RnnDsc,
            2,
            "model_identifier = \"RnnDscController2\"\nlaw = \"rnn-dsc\"\nn = 2\n",
        ),
        (
            Law::Composite,
            1,
            "model_identifier = \"CompositeController\"\nlaw = \"composite\"\nn = 1\n",
        ),
    ] {
        let c = load(text).unwrap();
        let d = ParamValues::defaults(law, n);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&c.params.values()), bits(&d.values()), "{text}");
    }
}

fn err(defaults: &str) -> String {
    let text =
        format!("model_identifier = \"X\"\nlaw = \"composite\"\nn = 3\n[defaults]\n{defaults}\n");
    match load(&text) {
        Ok(_) => panic!("accepted: {defaults}"),
        Err(e) => e,
    }
}

#[test]
fn invalid_defaults_name_the_key() {
    // Each line: the bad [defaults] entry, and what the message must say.
    let cases: [(&str, &[&str]); 9] = [
        ("inertia = [1.0, 2.0]", &["defaults.inertia", "3 values"]),
        ("inertia = 1.0", &["defaults.inertia", "array"]),
        (
            "inertia = [1.0, \"x\", 2.0]",
            &["defaults.inertia[2]", "number"],
        ),
        ("gamma = 0.2", &["defaults.gamma", "composite"]),
        ("law = 1.5", &["defaults.law", "whole number"]),
        (
            "external_reference = 1",
            &["defaults.external_reference", "true or false"],
        ),
        ("mgl = [1.0, nan, 1.0]", &["defaults.mgl"]),
        // Values of the right shape but outside the law's range: the variable is named.
        ("inertia = [1.0, -2.0, 1.0]", &["[defaults]", "inertia"]),
        ("ref_amplitude = [0.5, inf, 0.5]", &["ref_amplitude[2]"]),
    ];
    for (entry, said) in cases {
        let e = err(entry);
        assert!(said.iter().all(|s| e.contains(s)), "{entry}: {e}");
    }
    // An unknown top-level key is still refused (deny_unknown_fields).
    let Err(e) = load("model_identifier = \"X\"\nlaw = \"composite\"\nn = 1\ndefault = 1\n") else {
        panic!("accepted an unknown key")
    };
    assert!(e.contains("default"), "{e}");
}
