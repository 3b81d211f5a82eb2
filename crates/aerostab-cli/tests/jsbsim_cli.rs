//! `aerostab trim --model X.xml` end to end: the 737 file evaluated directly (engines, thrust
//! lines, gear down as JSBSim starts) trims like JSBSim 1.3.3's own FULL trim of the same file
//! (PyPI `jsbsim`, run by crates/aerostab/tests/data/jsbsim/linearize_reference.py), alpha
//! within 0.1° and elevator within 0.2°, at 136 m/s / 3000 m, 180 m/s / 3000 m and
//! 228.6 m/s / 9144 m, with no sampling warning. Also: the model file `import-jsbsim` writes
//! (an export onto the S&L build-up) loads with `--model`.
//!
//! Needs the aircraft XML of the `jsbsim` Python package; skips with a message when it is
//! missing, unless AEROSTAB_REQUIRE_PYREF=1.

use serde_json::Value;
use std::path::PathBuf;

#[path = "support/cli.rs"]
mod cli;
use cli::run;

#[path = "../../aerostab/tests/support/jsbsim_dir.rs"]
mod jsbsim_dir;
#[path = "../../aerostab/tests/support/pyref.rs"]
mod pyref;

fn aircraft_dir() -> Option<PathBuf> {
    jsbsim_dir::aircraft_dir("jsbsim_cli")
}

/// JSBSim's own FULL trim of `name` at (altitude ft, speed ft/s) cases, from
/// `crates/aerostab/tests/data/jsbsim/linearize_reference.py`.
fn jsbsim_trims(cases: &[(f64, f64)]) -> Vec<Value> {
    let mut args = vec!["--no-defaults".to_string()];
    for (h, v) in cases {
        args.push("--case".into());
        args.push(format!("737,{h},{v}"));
    }
    pyref::jsbsim_linearisations(&args)
}

#[test]
fn trim_model_xml_matches_direct_trim() {
    let Some(dir) = aircraft_dir() else { return };
    let xml = dir.join("737/737.xml");
    let xml = xml.to_str().unwrap();
    let tmp = std::env::temp_dir().join(format!("aerostab_jsbsim_cli_{}", std::process::id()));
    let out_dir = tmp.to_str().unwrap();
    let cases = [("3000", "136"), ("3000", "180"), ("9144", "228.6")];
    let ft = |x: &str| x.parse::<f64>().unwrap() / 0.3048;
    let refs = jsbsim_trims(&cases.map(|(h, v)| (ft(h), ft(v))));
    for ((h, v), r) in cases.iter().zip(&refs) {
        let (ok, _, err) = run(&[
            "import-jsbsim",
            xml,
            "--out",
            out_dir,
            "--trim-altitude-m",
            h,
            "--trim-speed-mps",
            v,
        ]);
        assert!(ok, "{err}");
        let (ok, out, err) = run(&[
            "trim",
            "--model",
            xml,
            "--speed",
            v,
            "--altitude",
            h,
            "--json",
        ]);
        assert!(ok, "{h} m {v} m/s: {out} {err}");
        assert!(
            !err.contains("sampled"),
            "evaluated directly, not sampled: {err}"
        );
        let j: Value = serde_json::from_str(&out).unwrap();
        let t = &j["trim"];
        let a = t["alpha_deg"].as_f64().unwrap();
        let e = t["controls"]["fcs/elevator-pos-rad"]["value"]
            .as_f64()
            .unwrap();
        let a0 = r["trim"]["alpha_rad"].as_f64().unwrap().to_degrees();
        let e0 = r["trim"]["surfaces_rad"]["elevator"]
            .as_f64()
            .unwrap()
            .to_degrees();
        eprintln!(
            "737 {h} m {v} m/s: trim --model alpha {a:.4} elevator {e:.4}; JSBSim {a0:.4} {e0:.4}"
        );
        assert!(
            (a - a0).abs() < 0.1,
            "{h} m {v} m/s: alpha {a} vs JSBSim {a0}"
        );
        assert!(
            (e - e0).abs() < 0.2,
            "{h} m {v} m/s: elevator {e} vs JSBSim {e0}"
        );
    }
    // The imported model file (written by the last import) loads with --model.
    let toml = tmp.join("737.toml");
    let (ok, out, err) = run(&[
        "trim",
        "--model",
        toml.to_str().unwrap(),
        "--speed",
        "228.6",
        "--altitude",
        "9144",
    ]);
    let _ = std::fs::remove_dir_all(&tmp);
    assert!(ok, "{out} {err}");
    assert!(err.contains("frozen at Mach 0.754"), "{err}");
    assert!(out.contains("NOTIONAL engine"), "{out}");
}

/// `--set` holds a named input of the JSBSim file at a value: the 737 with the gear up
/// (`--set gear/gear-pos-norm=0`) trims like JSBSim 1.3.3's FULL trim with
/// `gear/gear-cmd-norm = 0` at 30000 ft, 750 ft/s: α within 0.1°, elevator within 0.2°, throttle
/// within 0.01 (JSBSim: 0.766 gear up against 0.929 gear down, so the gear's drag is in).
/// `--sideslip` on the same file is paper 000's steady sideslip evaluated directly: it
/// converges at α 10°, β 3° on the JSBSim F-16, with no sampling warning.
#[test]
fn set_holds_an_input_and_sideslip_is_direct() {
    let Some(dir) = aircraft_dir() else { return };
    let xml = dir.join("737/737.xml");
    let refs = pyref::jsbsim_linearisations(&[
        "--no-defaults".into(),
        "--case".into(),
        "737,30000,750".into(),
        "--set".into(),
        "gear/gear-cmd-norm=0".into(),
    ]);
    let r = &refs[0]["trim"];
    let (ok, out, err) = run(&[
        "trim",
        "--model",
        xml.to_str().unwrap(),
        "--speed",
        "750",
        "--altitude",
        "30000",
        "--units",
        "imperial",
        "--set",
        "gear/gear-pos-norm=0",
        "--json",
    ]);
    assert!(ok, "{err}");
    let t = &serde_json::from_str::<Value>(&out).unwrap()["trim"];
    let a = t["alpha_deg"].as_f64().unwrap();
    let e = t["controls"]["fcs/elevator-pos-rad"]["value"]
        .as_f64()
        .unwrap();
    let th = t["controls"]["fcs/throttle-pos-norm[0]"]["value"]
        .as_f64()
        .unwrap();
    let a0 = r["alpha_rad"].as_f64().unwrap().to_degrees();
    let e0 = r["surfaces_rad"]["elevator"].as_f64().unwrap().to_degrees();
    let th0 = r["engines"][0]["throttle_pos_norm"].as_f64().unwrap();
    eprintln!("737 gear up: alpha {a:.4} vs {a0:.4}, elevator {e:.4} vs {e0:.4}, throttle {th:.4} vs {th0:.4}");
    assert!((a - a0).abs() < 0.1 && (e - e0).abs() < 0.2 && (th - th0).abs() < 0.01);

    let f16 = dir.join("f16/f16.xml");
    let (ok, out, err) = run(&[
        "trim",
        "--sideslip",
        "--alpha",
        "10",
        "--beta",
        "3",
        "--altitude",
        "3000",
        "--model",
        f16.to_str().unwrap(),
        "--json",
    ]);
    assert!(ok, "{err}");
    assert!(!err.contains("sampled"), "{err}");
    let t = &serde_json::from_str::<Value>(&out).unwrap()["trim"];
    assert_eq!(t["converged"], true);
    assert!(
        t["paper_000_steady_sideslip"]["weight_coefficient"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}
