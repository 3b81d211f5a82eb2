//! The stability-derivative model ([`aerostab::linear::DerivativeModel`]) as a flight model:
//! the Boeing 747-100 cruise case FC9 of NASA CR-2144 (Heffley & Jewell 1972; Mach 0.8,
//! 40 000 ft, aircraft/boeing747-fc9.toml) trimmed by the generic trim at its reference
//! condition and linearised by the generic linearisation must give back CR-2144's published
//! modes (tests/data/boeing747_fc9_modes.toml is not needed: the values are the ones printed by
//! the report and quoted in linear_boeing747.rs): short period −0.3717 ± 0.8871i, phugoid
//! −0.00326 ± 0.0672i, Dutch roll −0.0333 ± 0.9464i, roll −0.562, spiral −0.00728, each to
//! 2 % of |λ| (the nonlinear rigid-body equations add the small terms the linear form drops).

use aerostab::eigen;
use aerostab::flight_model::FlightModel;
use aerostab::linear::{DerivativeModel, LinearModel};
use aerostab::linearise::general::linearise_stability;
use aerostab::trim::general::{trim_model, TrimSpec};

#[test]
fn boeing747_fc9_modes_through_the_flight_model() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/boeing747-fc9.toml"
    );
    let lm = LinearModel::from_file(path).unwrap();
    let f = lm.flight;
    let m = DerivativeModel::new(lm).unwrap();
    let spec = TrimSpec {
        speed: f.speed,
        altitude: f.altitude,
        gamma: f.gamma0,
        ..Default::default()
    };
    let out = trim_model(&m, &spec, None);
    let t = out.trim().unwrap_or_else(|| panic!("{out:?}"));
    eprintln!(
        "alpha {} (alpha0 {}), controls {:?}",
        t.alpha().to_degrees(),
        f.alpha0.to_degrees(),
        t.controls
    );
    assert!(
        (t.alpha() - f.alpha0).abs() < 1e-6,
        "trim alpha at the reference"
    );
    let th = m.control_by_name("thrust").unwrap();
    assert!(
        t.controls[th].abs() < 1e-3 * m.mass_properties().mass,
        "no extra thrust at the reference"
    );
    let lin = linearise_stability(&m, t).unwrap();
    let ev = eigen::eigenvalues_dyn(&lin.a).unwrap();
    eprintln!("{ev:?}");
    for (name, re, im) in [
        ("short period", -0.37173, 0.88708),
        ("phugoid", -0.00326, 0.06719),
        ("dutch roll", -0.03328, 0.94640),
        ("roll", -0.56194, 0.0),
        ("spiral", -0.00728, 0.0),
    ] {
        let mag = f64::hypot(re, im);
        assert!(
            ev.iter()
                .any(|e| ((e.re - re).powi(2) + (e.im - im).powi(2)).sqrt() <= 0.02 * mag),
            "{name} {re} ± {im}i not within 2 % among {ev:?}"
        );
    }
}
