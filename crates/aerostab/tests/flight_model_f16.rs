//! The generic flight-model path ([`aerostab::flight_model`], [`aerostab::trim::general`],
//! [`aerostab::linearise::general`]) on the embedded F-16 against the published numbers the
//! F-16-specific path is checked against (Stevens, Lewis & Johnson, 3rd ed.):
//! - Table 3.6-3 nominal trim (V = 502 ft/s, h = 0, xcg 0.35): α 0.03691 rad (tol 5e-5),
//!   throttle 0.1385 (tol 1e-4), elevator −0.7588° (tol 5e-4°) — the public test's tolerances;
//! - Example 3.6-2 coordinated turn (ψ̇ = 0.3 rad/s): α, β, φ, θ of the book's state (1e-5 rad);
//! - longitudinal modes at xcg 0.30 (tests/data/f16/published_results.toml): phugoid
//!   −0.0087 ± 0.0739i, short period −1.2039 ± 1.4922i, 1 % in real and imaginary parts; the
//!   full linearisation shows the engine power lag −1.0 (published, 1e-6).

use aerostab::eigen;
use aerostab::flight_model::FlightModel;
use aerostab::linearise::general::{linearise_full, linearise_stability};
use aerostab::model::TabulatedModel;
use aerostab::trim::general::{trim_model, TrimSpec};
use aerostab::units::M_PER_FT;

fn f16(xcg: f64) -> TabulatedModel {
    let mut m = TabulatedModel::f16();
    m.aircraft.xcg = xcg;
    m
}

fn published() -> toml::Table {
    include_str!("data/f16/published_results.toml")
        .parse()
        .unwrap()
}

#[test]
fn generic_trim_table_3_6_3_nominal() {
    let m = f16(0.35);
    let spec = TrimSpec {
        speed: 502.0 * M_PER_FT,
        ..Default::default()
    };
    let out = trim_model(&m, &spec, None);
    let t = out.trim().unwrap_or_else(|| panic!("{out:?}"));
    let el = m.control_by_name("elevator").unwrap();
    let th = m.control_by_name("throttle").unwrap();
    eprintln!("{t:?}");
    assert!((t.alpha() - 0.03691).abs() < 5e-5, "alpha {}", t.alpha());
    assert!(
        (t.controls[th] - 0.1385).abs() < 1e-4,
        "throttle {}",
        t.controls[th]
    );
    assert!(
        (t.controls[el].to_degrees() - (-0.7588)).abs() < 5e-4,
        "elevator {}",
        t.controls[el].to_degrees()
    );
}

#[test]
fn generic_trim_example_3_6_2_turn() {
    let p = published();
    let case = p["example_3_6_2_coordinated_turn_state"]
        .as_table()
        .unwrap();
    let s: Vec<f64> = case["state"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_float().unwrap())
        .collect();
    let m = f16(case["xcg"].as_float().unwrap());
    let spec = TrimSpec {
        speed: 502.0 * M_PER_FT,
        turn_rate: 0.3,
        ..Default::default()
    };
    let out = trim_model(&m, &spec, None);
    let t = out.trim().unwrap_or_else(|| panic!("{out:?}"));
    for (k, name) in [(1, "alpha"), (2, "beta"), (3, "phi"), (4, "theta")] {
        assert!(
            (t.state[k] - s[k]).abs() < 1e-5,
            "{name} {} vs {}",
            t.state[k],
            s[k]
        );
    }
}

#[test]
fn generic_linearisation_published_longitudinal_modes() {
    let p = published();
    let modes = p["longitudinal_modes_level_502"].as_table().unwrap();
    let m = f16(0.30);
    let spec = TrimSpec {
        speed: 502.0 * M_PER_FT,
        ..Default::default()
    };
    let t = trim_model(&m, &spec, None);
    let t = t.trim().expect("trims");
    let lin = linearise_stability(&m, t).unwrap();
    let a8 = nalgebra::SMatrix::<f64, 8, 8>::from_fn(|i, j| lin.a[(i, j)]);
    let ev = eigen::eigenvalues(&a8).unwrap();
    eprintln!("{ev:?}");
    for name in ["phugoid", "short_period"] {
        let t = modes[name].as_table().unwrap();
        let (re, im) = (t["re"].as_float().unwrap(), t["im"].as_float().unwrap());
        assert!(
            ev.iter()
                .any(|e| (e.re - re).abs() <= 0.01 * re.abs() && (e.im - im).abs() <= 0.01 * im),
            "{name}: {re} ± {im}i not among {ev:?}"
        );
    }
    let full = linearise_full(&m, t).unwrap();
    assert_eq!(full.state_names.len(), 13);
    assert_eq!(full.state_names[12], "power");
    let ev = eigen::eigenvalues_dyn(&full.a).unwrap();
    assert!(
        ev.iter()
            .any(|e| (e.re + 1.0).abs() < 1e-6 && e.im.abs() < 1e-9),
        "power lag -1: {ev:?}"
    );
}
