//! Boeing 747-100 FC9 (NASA CR-2144, Heffley & Jewell 1972, Tables IX-5, IX-9, IX-10) through
//! the WFM pipeline: the derivative table `aircraft/boeing747-fc9-table.toml` (built from the
//! CR-2144 data by `aircraft/boeing747-fc9-table.py`) at its single point must reproduce the
//! published bare-airframe modes, and the certified strategy must find verified Lyapunov
//! certificates for both motions while explaining why constant weights cannot.

use aerostab::eigen::eigenvalues;
use aerostab::units::{M_PER_FT, RAD_PER_DEG};
use aerostab::wfm::analysis::identify_modes;
use aerostab::wfm::case::{case_model, FlightCase, LateralControl};
use aerostab::wfm::lyapunov::{certify, constant_weight_obstruction, Certification};
use aerostab::wfm::{DerivativeTable, Motion};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn published() -> toml::Table {
    let p = root().join("tests/data/wfm/boeing747_fc9.toml");
    let t: toml::Table = std::fs::read_to_string(p).unwrap().parse().unwrap();
    t["fc9"]["published_modes"].as_table().unwrap().clone()
}

fn fc9() -> aerostab::wfm::CaseModel {
    let table = DerivativeTable::from_file(&root().join("../../aircraft/boeing747-fc9-table.toml"))
        .unwrap();
    let case = FlightCase {
        mach: 0.8,
        altitude: 40_000.0 * M_PER_FT,
        alpha: 4.6 * RAD_PER_DEG,
    };
    case_model(&table, &case, LateralControl::Aileron).unwrap()
}

fn check(name: &str, got: f64, want: f64, rel: f64) {
    let e = (got - want).abs() / want.abs();
    eprintln!("{name}: aerostab {got:.5}, published {want:.5}, rel. error {e:.4} (tol {rel})");
    assert!(
        e <= rel,
        "{name}: got {got:.5}, published {want:.5}, rel. error {e:.4} > {rel}"
    );
}

/// Published modes vs this pipeline. Tolerances: 2 % on every ωn and on the short-period ζ
/// (the ISA q̄ at 40,000 ft / M 0.8 is 175.5 psf against the tabulated 177, and the coefficient
/// form drops the small α̇ cross terms of the axis rotation); 3 % on the phugoid ζ (0.0489) and
/// on the roll and spiral inverse time constants (the spiral root, 0.0073 1/s, is a small
/// difference of large terms); 5 % on the lightly damped Dutch roll ζ (0.0349).
#[test]
fn fc9_table_reproduces_published_modes() {
    let m = fc9();
    let p = published();
    let g = |k: &str| p[k].as_float().unwrap();
    // Level flight at the tabulated condition: the implied load factor is q̄_ISA/q̄_table ≈ 0.99.
    assert!((m.load_factor - 1.0).abs() < 0.02, "n = {}", m.load_factor);

    let ev = eigenvalues(&m.longitudinal.state_matrix()).unwrap();
    let modes = identify_modes(Motion::Longitudinal, &m.longitudinal.state_matrix(), &ev);
    let sp = modes.iter().find(|x| x.name == "short_period").unwrap();
    let ph = modes.iter().find(|x| x.name == "phugoid").unwrap();
    check("short-period wn", sp.wn, g("short_period_wn"), 0.02);
    check("short-period zeta", sp.zeta, g("short_period_zeta"), 0.02);
    check("phugoid wn", ph.wn, g("phugoid_wn"), 0.02);
    check("phugoid zeta", ph.zeta, g("phugoid_zeta"), 0.03);

    let ev = eigenvalues(&m.lateral.state_matrix()).unwrap();
    let modes = identify_modes(Motion::Lateral, &m.lateral.state_matrix(), &ev);
    let dr = modes.iter().find(|x| x.name == "dutch_roll").unwrap();
    let roll = modes.iter().find(|x| x.name == "roll").unwrap();
    let spiral = modes.iter().find(|x| x.name == "spiral").unwrap();
    check("Dutch roll wn", dr.wn, g("dutch_roll_wn"), 0.02);
    check("Dutch roll zeta", dr.zeta, g("dutch_roll_zeta"), 0.05);
    check("roll 1/T", -roll.eigenvalue[0], g("roll_inv_T"), 0.03);
    check("spiral 1/T", -spiral.eigenvalue[0], g("spiral_inv_T"), 0.03);
}

/// Certified strategy on FC9: verified certificates for both motions (P > 0 by Cholesky,
/// −(AᵀP + PA) > 0 recomputed), checked here independently: the residual of the Lyapunov
/// equation recomputed from the reported P (tolerance 1e-9 relative to ‖P‖‖A‖), and the
/// certified decay rate must not exceed the true margin −max Re λ. Constant weights are
/// obstructed by the kinematic rows θ' = q (index 3) and φ' = p (index 3).
#[test]
fn fc9_certified_for_both_motions() {
    let m = fc9();
    for (motion, a) in [
        (Motion::Longitudinal, m.longitudinal.state_matrix()),
        (Motion::Lateral, m.lateral.state_matrix()),
    ] {
        let Certification::Certified(c) = certify(&a) else {
            panic!("{motion:?}: no certificate");
        };
        let p = nalgebra::Matrix4::from_fn(|i, j| c.p[i][j]);
        let r = a.transpose() * p + p * a + nalgebra::Matrix4::identity();
        assert!(
            r.norm() < 1e-9 * p.norm() * a.norm(),
            "{motion:?} residual {}",
            r.norm()
        );
        assert!(p.cholesky().is_some());
        let max_re = eigenvalues(&a).unwrap()[0].re;
        assert!(max_re < 0.0);
        assert!(c.decay_rate_bound > 0.0 && c.decay_rate_bound <= -max_re);
        assert_eq!(
            constant_weight_obstruction(&a),
            Some((3, 0.0)),
            "{motion:?}"
        );
    }
}

/// Independent reference: SciPy's `solve_continuous_lyapunov` (Bartels–Stewart) on the same
/// FC9 matrices must give the same P to 1e-8 relative. Skips with a message when python3/scipy
/// is missing, unless AEROSTAB_REQUIRE_PYREF=1 (then it fails).
#[test]
fn fc9_lyapunov_matches_scipy() {
    let m = fc9();
    let require = std::env::var("AEROSTAB_REQUIRE_PYREF").as_deref() == Ok("1");
    let script = "import sys, json\n\
        try:\n    import numpy as np, scipy.linalg as sl\n\
        except ImportError:\n    print('MISSING'); sys.exit(0)\n\
        out = []\n\
        for a in json.load(sys.stdin):\n    a = np.array(a)\n    \
        out.append(sl.solve_continuous_lyapunov(a.T, -np.eye(4)).tolist())\n\
        print(json.dumps(out))\n";
    let mats: Vec<[[f64; 4]; 4]> = [m.longitudinal.state_matrix(), m.lateral.state_matrix()]
        .iter()
        .map(|a| std::array::from_fn(|i| std::array::from_fn(|j| a[(i, j)])))
        .collect();
    let child = std::process::Command::new("python3")
        .arg("-c")
        .arg(script)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn();
    let Ok(mut child) = child else {
        assert!(
            !require,
            "python3 not available but AEROSTAB_REQUIRE_PYREF=1"
        );
        eprintln!("SKIP fc9_lyapunov_matches_scipy: python3 not available");
        return;
    };
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        stdin
            .write_all(serde_json::to_string(&mats).unwrap().as_bytes())
            .unwrap();
    }
    let out = child.wait_with_output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    if text.trim() == "MISSING" || !out.status.success() {
        assert!(!require, "scipy not available but AEROSTAB_REQUIRE_PYREF=1");
        eprintln!("SKIP fc9_lyapunov_matches_scipy: scipy not installed");
        return;
    }
    let refs: Vec<[[f64; 4]; 4]> = serde_json::from_str(text.trim()).unwrap();
    for (a, pref) in mats.iter().zip(refs) {
        let a = nalgebra::Matrix4::from_fn(|i, j| a[i][j]);
        let Certification::Certified(c) = certify(&a) else {
            panic!("no certificate");
        };
        let p = nalgebra::Matrix4::from_fn(|i, j| c.p[i][j]);
        let pr = nalgebra::Matrix4::from_fn(|i, j| pref[i][j]);
        let e = (p - pr).norm() / pr.norm();
        eprintln!("P vs scipy: relative difference {e:.2e}");
        assert!(e < 1e-8, "P differs from scipy by {e}");
    }
}

/// The single-point linear model file `aircraft/boeing747-fc9.toml` (the linear core's format,
/// CR-2144 body-axis dimensional data) read as a WFM model gives the same coefficients as the
/// linear core itself (1e-9 relative: nondimensional round trip), hence the same modes.
#[test]
fn linear_model_file_round_trips_through_the_table_path() {
    let path = root().join("../../aircraft/boeing747-fc9.toml");
    let lm = aerostab::linear::LinearModel::from_file(&path).unwrap();
    let table = DerivativeTable::from_model_file(&path).unwrap();
    let (alt, mach) = table.default_condition.unwrap();
    let case = FlightCase {
        mach: mach.unwrap(),
        altitude: alt.unwrap(),
        alpha: lm.flight.alpha0,
    };
    let m = case_model(&table, &case, LateralControl::Aileron).unwrap();
    let direct_long = lm.longitudinal_coefficients(Some("elevator")).unwrap();
    let direct_lat = lm.lateral_coefficients(Some("aileron")).unwrap();
    for ((n, a), (_, b)) in m
        .longitudinal
        .named()
        .iter()
        .zip(direct_long.named().iter())
    {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-6), "{n}: {a} vs {b}");
    }
    for ((n, a), (_, b)) in m.lateral.named().iter().zip(direct_lat.named().iter()) {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-6), "{n}: {a} vs {b}");
    }
}
