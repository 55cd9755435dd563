use super::*;

fn sample() -> ModelDescription {
    ModelDescription {
        model_name: "Sample".into(),
        model_identifier: "Sample".into(),
        description: "a state x with x' = -k x + u".into(),
        generation_tool: "test".into(),
        capabilities: Capabilities {
            model_exchange: true,
            co_simulation: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            can_handle_variable_communication_step_size: true,
            provides_directional_derivative: false,
        },
        units: standard_units(),
        log_categories: LOG_CATEGORIES.to_vec(),
        default_experiment: Some(DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: None,
            step_size: 1e-4,
        }),
        variables: vec![
            ScalarVariable {
                name: "x".into(),
                value_reference: 0,
                description: "state <&>".into(),
                causality: Causality::Output,
                variability: Variability::Continuous,
                initial: Some(Initial::Exact),
                kind: VarType::Real {
                    unit: Some("rad"),
                    display_unit: Some("deg"),
                    start: Some(0.1),
                    min: None,
                    max: Some(f64::INFINITY),
                    derivative: None,
                },
            },
            ScalarVariable {
                name: "der(x)".into(),
                value_reference: 1,
                description: "".into(),
                causality: Causality::Local,
                variability: Variability::Continuous,
                initial: None,
                kind: VarType::Real {
                    unit: Some("rad/s"),
                    display_unit: None,
                    start: None,
                    min: None,
                    max: None,
                    derivative: Some(1),
                },
            },
            ScalarVariable {
                name: "n".into(),
                value_reference: 2,
                description: "".into(),
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: Some(Initial::Exact),
                kind: VarType::Integer {
                    start: Some(3),
                    min: None,
                    max: None,
                },
            },
        ],
        structure: ModelStructure {
            outputs: vec![Unknown {
                index: 1,
                dependencies: Some(vec![1]),
            }],
            derivatives: vec![Unknown {
                index: 2,
                dependencies: Some(vec![1]),
            }],
            initial_unknowns: vec![Unknown {
                index: 2,
                dependencies: None,
            }],
        },
    }
}

#[test]
fn xml_has_schema_order_and_escapes() {
    let xml = to_xml(&sample());
    let order = [
        "<fmiModelDescription",
        "<ModelExchange",
        "<CoSimulation",
        "<UnitDefinitions",
        "<LogCategories",
        "<DefaultExperiment",
        "<ModelVariables",
        "<ModelStructure",
    ];
    let pos: Vec<usize> = order.iter().map(|t| xml.find(t).expect(t)).collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]), "{xml}");
    assert!(xml.contains("state &lt;&amp;&gt;"), "{xml}");
    assert!(xml.contains(r#"max="INF""#), "{xml}");
    assert!(
        xml.contains(r#"<Unknown index="2" dependencies="1"/>"#),
        "{xml}"
    );
    assert!(xml.contains(r#"<Unknown index="2"/>"#), "{xml}");
    assert!(xml.contains(r#"canRunAsynchronuously="false""#));
    assert!(xml.contains(r#"<Integer start="3"/>"#), "{xml}");
}

#[test]
fn reals_round_trip_exactly() {
    let xml = to_xml(&sample());
    assert!(xml.contains(r#"start="0.1""#), "{xml}");
    assert!(xml.contains(r#"stepSize="0.0001""#), "{xml}");
}

#[test]
fn guid_changes_with_interface_and_is_stable() {
    let a = sample();
    let mut b = sample();
    assert_eq!(a.guid(), b.guid());
    b.variables[0].kind = VarType::real(Some("rad"), Some(0.2));
    assert_ne!(a.guid(), b.guid());
    let g = a.guid();
    assert_eq!(g.len(), 38);
    assert!(to_xml(&a).contains(&format!("guid=\"{g}\"")));
}

#[test]
fn check_catches_table_mistakes() {
    assert!(sample().check().is_ok());
    let mut bad = sample();
    bad.variables[1].value_reference = 7;
    assert!(bad.check().unwrap_err().contains("value reference"));
    let mut bad = sample();
    bad.variables[1].name = "x".into();
    assert!(bad.check().unwrap_err().contains("duplicate"));
    let mut bad = sample();
    bad.structure.outputs[0].index = 9;
    assert!(bad.check().is_err());
}
