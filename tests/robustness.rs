//! Bad and extreme input never panics: arbitrary JSON into the scenario parser, arbitrary
//! valid-range vehicles into the analysis (finite results or a clean error), and unstable
//! vehicles reported as such.

use proptest::prelude::*;
use serde_json::{json, Value};
use truckride::analysis::analyze;
use truckride::analysis::scenario::Scenario;
use truckride::model::vehicle::Vehicle;
use truckride::Error;

fn arbitrary_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>().prop_map(|f| json!(f)),
        any::<i64>().prop_map(|i| json!(i)),
        "[a-z_]{0,12}".prop_map(Value::String),
        prop::sample::select(vec![
            "thesis-optimum",
            "concave-test-vehicle",
            "smooth",
            "exact",
            "pade1",
            "log"
        ])
        .prop_map(|s| Value::String(s.into())),
    ];
    leaf.prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::btree_map(
                prop::sample::select(vec![
                    "vehicle",
                    "speed_kmh",
                    "road",
                    "inputs",
                    "frequency",
                    "gravity_m_per_s2",
                    "pade",
                    "min_hz",
                    "max_hz",
                    "points",
                    "spacing",
                    "alpha_per_m",
                    "sigma_m",
                    "x",
                ])
                .prop_map(String::from),
                inner,
                0..6,
            )
            .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

/// The numerical methods of the passive analysis that may report, for an extreme but valid
/// vehicle, that they could not reach their accuracy.
const FALLIBLE_METHODS: [&str; 6] = [
    "eigenvalue solver",
    "real Schur decomposition",
    "Lyapunov solver",
    "matrix exponential (Padé-13 scaling and squaring)",
    "frequency response",
    "exact-delay integration",
];

/// Whether `e` is an error a valid-range vehicle may meet: instability (too little damping or
/// stiffness for a steady state), a static deflection without suspension stiffness, or one of
/// [`FALLIBLE_METHODS`] short of its accuracy. Any other invalid-input error is a defect, since
/// the validator accepted the vehicle.
fn is_allowed(e: &Error) -> bool {
    match e {
        Error::Unstable { reason } => !reason.is_empty(),
        Error::Numerical { method, reason } => {
            FALLIBLE_METHODS.contains(&method.as_str()) && !reason.is_empty()
        }
        Error::Invalid { field, reason } => {
            field.ends_with("suspension_stiffness_n_per_m") && reason.contains("positive stiffness")
        }
    }
}

/// Results of an analysis must be finite wherever the analysis succeeds, and a failure must be
/// one of the errors [`is_allowed`] names.
fn assert_finite_or_clean(scenario: &Scenario) {
    match analyze(scenario) {
        Ok(a) => {
            assert!(a.mean_squares.iter().all(|m| m.is_finite() && *m >= 0.0));
            assert!(a.psd.iter().flatten().all(|p| p.is_finite() && *p >= 0.0));
            assert!(a.modes.iter().all(|m| m.natural_frequency_hz.is_finite()));
            assert!(a.dynamic_load_coefficient.iter().all(|d| d.is_finite()));
        }
        Err(e) => assert!(is_allowed(&e), "unexpected error: {e:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn scenario_parser_never_panics(v in arbitrary_json()) {
        if let Ok(s) = Scenario::from_value(&v) {
            // Anything accepted is a valid scenario that round-trips.
            let again = Scenario::from_json(&serde_json::to_string(&s).unwrap()).unwrap();
            prop_assert_eq!(again, s);
        }
        let _ = Scenario::from_json(&v.to_string());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 60, failure_persistence: None, ..ProptestConfig::default() })]

    /// Any vehicle the validator accepts, over decades of every parameter.
    #[test]
    fn valid_range_vehicles_give_finite_results_or_clean_errors(
        masses in prop::collection::vec(1.0f64..1e5, 9),
        inertias in prop::collection::vec(10.0f64..1e7, 2),
        k in prop::collection::vec(0.0f64..3e6, 5),
        c in prop::collection::vec(0.0f64..2e5, 5),
        kt in prop::collection::vec(1e4f64..1e8, 5),
        kmh in 1.0f64..300.0,
        exact in any::<bool>(),
    ) {
        let mut v = Vehicle::thesis_optimum();
        v.tractor.mass_kg = masses[0];
        v.semitrailer.mass_kg = masses[1];
        v.tractor.pitch_inertia_kgm2 = inertias[0];
        v.semitrailer.pitch_inertia_kgm2 = inertias[1];
        for i in 0..5 {
            let a = &mut v.axles[i];
            a.unsprung_mass_kg = masses[2 + i].min(1e4);
            a.tire_stiffness_n_per_m = kt[i];
            a.suspension_stiffness_n_per_m = k[i];
            a.suspension_damping_ns_per_m = c[i];
        }
        let scenario = Scenario {
            vehicle: v,
            speed_kmh: kmh,
            inputs: if exact { truckride::model::inputs::InputModel::Exact } else { Default::default() },
            frequency: truckride::model::frequency::FrequencyGrid { points: 200, ..Default::default() },
            ..Scenario::default()
        };
        assert_finite_or_clean(&scenario);
    }
}

/// What [`is_allowed`] refuses: an invalid input other than a missing stiffness, or a method
/// that is not part of the passive analysis.
#[test]
fn only_the_named_errors_are_allowed() {
    assert!(!is_allowed(&Error::invalid(
        "speed_kmh",
        "must be positive"
    )));
    assert!(!is_allowed(&Error::numerical(
        "Riccati solver",
        "no convergence"
    )));
    assert!(is_allowed(&Error::numerical(
        "Lyapunov solver",
        "residual too large"
    )));
    let mut v = Vehicle::thesis_optimum();
    v.axles[2].suspension_stiffness_n_per_m = 0.0;
    let e = analyze(&Scenario {
        vehicle: v,
        ..Scenario::default()
    })
    .unwrap_err();
    assert!(is_allowed(&e), "{e:?}");
}

#[test]
fn unstable_vehicles_are_reported_not_computed() {
    let mut no_damping = Vehicle::thesis_optimum();
    for i in 0..5 {
        no_damping.axles[i].suspension_damping_ns_per_m = 0.0;
    }
    no_damping.fifth_wheel.damping_ns_per_m = 0.0;
    let mut no_stiffness = Vehicle::thesis_optimum();
    no_stiffness.set_suspension(&[0, 1, 2, 3, 4], 0.0, 20_000.0);
    for vehicle in [no_damping, no_stiffness] {
        let s = Scenario {
            vehicle,
            ..Scenario::default()
        };
        match analyze(&s) {
            Err(e @ Error::Unstable { .. }) => {
                assert!(is_allowed(&e));
                assert!(e.to_string().contains("eigenvalue"), "{e}");
            }
            other => panic!("expected an unstable-system error, got {other:?}"),
        }
    }
}
