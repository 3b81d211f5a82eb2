//! `aerostab linearize --model X.xml` (the JSBSim file evaluated directly: function trees at
//! the trim's own Mach and q̄, with the α̇ and β̇ terms) against JSBSim's own linearisation
//! (PyPI `jsbsim` 1.3.3: `FGLinearization` about its FULL trim, computed at test time by
//! `crates/aerostab/tests/data/jsbsim/linearize_reference.py`; the aircraft XML is read from
//! the installed package). Cases and tolerances (issue 11):
//! - c172x at 4000 ft, 180 ft/s; 737 at 30000 ft, 750 ft/s;
//! - short period of the [Vt, α, θ, q] block: ωn within 2 %, ζ within 0.02, both aircraft;
//! - 737 phugoid: ωn within 3 %, ζ within 0.02;
//! - c172x Dutch roll of the [β, p, r, φ] block: ωn within 3 %, ζ within 0.02; roll root
//!   within 3 %.
//!
//! (The 737's Dutch roll is not compared: JSBSim's matrix includes the 737 file's yaw damper,
//! which acts through its flight-control system; aerostab analyses the bare airframe.)
//! Skips with a message when the package is missing, unless `AEROSTAB_REQUIRE_PYREF=1`.

#[path = "support/cli.rs"]
mod cli;
#[path = "../../aerostab/tests/support/jsbsim_dir.rs"]
mod jsbsim_dir;
#[path = "../../aerostab/tests/support/pyref.rs"]
mod pyref;

use serde_json::Value;

fn reference() -> Vec<Value> {
    pyref::jsbsim_linearisations(&[])
}

/// (ωn, ζ) of a named mode of JSBSim's block `block` ("longitudinal" or "lateral").
fn jsbsim_mode(case: &Value, block: &str, name: &str) -> (f64, f64) {
    let m = &case["modes"][block]["named"][name];
    (
        m["wn"].as_f64().expect("wn"),
        m["zeta"].as_f64().expect("zeta"),
    )
}

/// (ωn, ζ) of a named mode of aerostab's `linearize --json`.
fn ours(v: &Value, group: &str, name: &str) -> (f64, f64) {
    let modes = v["modes"][group]["modes"].as_array().expect("modes");
    let m = modes
        .iter()
        .find(|m| m["name"] == name)
        .unwrap_or_else(|| panic!("no {name} among {modes:?}"));
    match m.get("wn") {
        Some(wn) => (wn.as_f64().unwrap(), m["zeta"].as_f64().unwrap()),
        None => {
            let re = m["eigenvalues"][0][0].as_f64().unwrap();
            (re.abs(), 1.0)
        }
    }
}

#[test]
fn linearize_matches_jsbsim_fglinearization() {
    let Some(dir) = jsbsim_dir::aircraft_dir("jsbsim_linearize_pyref") else {
        return;
    };
    let refs = reference();
    let mut failures = Vec::new();
    for case in &refs {
        let name = case["aircraft"].as_str().unwrap();
        let c = &case["condition"];
        let (alt, vt) = (
            c["altitude_ft"].as_f64().unwrap(),
            c["vt_fps"].as_f64().unwrap(),
        );
        let xml = dir.join(name).join(format!("{name}.xml"));
        let (ok, out, err) = cli::run(&[
            "linearize",
            "--model",
            xml.to_str().unwrap(),
            "--speed",
            &vt.to_string(),
            "--altitude",
            &alt.to_string(),
            "--units",
            "imperial",
            "--json",
        ]);
        assert!(ok, "{name}: {err}");
        assert!(
            !err.contains("sampled"),
            "{name}: direct evaluation, no sampling: {err}"
        );
        let v: Value = serde_json::from_str(&out).expect("JSON");
        let mut checks = vec![("longitudinal", "short_period", 0.02, 0.02)];
        if name == "737" {
            checks.push(("longitudinal", "phugoid", 0.03, 0.02));
        }
        if name == "c172x" {
            checks.push(("lateral", "dutch_roll", 0.03, 0.02));
            checks.push(("lateral", "roll", 0.03, f64::NAN));
        }
        for (block, mode, wn_tol, zeta_tol) in checks {
            let (wn_j, z_j) = jsbsim_mode(case, block, mode);
            let (wn, z) = ours(&v, block, mode);
            let dwn = (wn - wn_j) / wn_j;
            eprintln!(
                "{name} {mode}: wn {wn:.5} vs JSBSim {wn_j:.5} ({:+.2} %, tol {:.0} %), zeta {z:.4} vs {z_j:.4} (tol {zeta_tol})",
                100.0 * dwn,
                100.0 * wn_tol
            );
            if dwn.abs() > wn_tol || (zeta_tol.is_finite() && (z - z_j).abs() > zeta_tol) {
                failures.push(format!(
                    "{name} {mode}: wn {wn} vs {wn_j}, zeta {z} vs {z_j}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "outside tolerance: {failures:?}");
}

/// `linearize --geometry` flies the geometry's derivatives as linear aerodynamics
/// (`linear::DerivativeModel`) through the generic trim and linearisation; at the derivatives'
/// own reference condition it must give back the modes of the linear model itself
/// (`modes --geometry`, the small-perturbation equations of CR-2144 form): the Hawker 800XP at
/// Mach 0.4, 3000 m, each eigenvalue within 0.5 % of |λ| (the nonlinear rigid-body equations
/// keep small terms the linear form drops).
#[test]
fn linearize_geometry_matches_the_linear_model() {
    let root = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/hawker800xp.toml"
    );
    let (ok, out, err) = cli::run(&[
        "modes",
        "--geometry",
        root,
        "--mach",
        "0.4",
        "--altitude",
        "3000",
        "--json",
    ]);
    assert!(ok, "{err}");
    let lin: Value = serde_json::from_str(&out).unwrap();
    let speed = aerostab::atmosphere::isa(3000.0)
        .unwrap()
        .speed_from_mach(0.4);
    let (ok, out, err) = cli::run(&[
        "linearize",
        "--geometry",
        root,
        "--speed",
        &speed.to_string(),
        "--altitude",
        "3000",
        "--json",
    ]);
    assert!(ok, "{err}");
    let non: Value = serde_json::from_str(&out).unwrap();
    let ev = |v: &Value, path: &[&str]| -> Vec<(f64, f64)> {
        let mut x = v;
        for p in path {
            x = &x[*p];
        }
        x.as_array()
            .unwrap_or_else(|| panic!("no {path:?}"))
            .iter()
            .map(|e| (e[0].as_f64().unwrap(), e[1].as_f64().unwrap()))
            .collect()
    };
    let ours = ev(&non, &["eigenvalues"]);
    let mut expected = ev(&lin, &["longitudinal", "eigenvalues"]);
    expected.extend(ev(&lin, &["lateral", "eigenvalues"]));
    for (re, im) in expected {
        let mag = re.hypot(im);
        assert!(
            ours.iter()
                .any(|(a, b)| (a - re).hypot(b - im) <= 5e-3 * mag),
            "{re} {im}i not among {ours:?}"
        );
    }
}
