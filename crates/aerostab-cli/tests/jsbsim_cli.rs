//! `aerostab trim --model X.xml` end to end (review item 1, P0): the 737 trims like the direct
//! JSBSim trim that `import-jsbsim --trim-*` prints (thrust pitching moment included there; the
//! sampled model has thrust along body x, which moves alpha by < 0.03° and the elevator by
//! < 0.07° for the 737), alpha within 0.1° and elevator within 0.2°, at 136 m/s / 3000 m
//! (was a post-stall alpha = 22.58°), 180 m/s / 3000 m and 228.6 m/s / 9144 m (both were
//! "UNTRIMMABLE: throttle limit"); the warning block of the sampling losses is printed on
//! stderr and the JSON flags the notional engine. Also (brief item 4): the model file
//! `import-jsbsim` writes loads with `--model`.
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

fn aircraft_dir() -> Option<PathBuf> {
    jsbsim_dir::aircraft_dir("jsbsim_cli")
}

/// Value after `key` on the line starting with it in import-jsbsim's trim printout.
fn printed(text: &str, key: &str) -> f64 {
    text.lines()
        .find_map(|l| l.trim().strip_prefix(key))
        .and_then(|r| r.split_whitespace().next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no {key} in {text}"))
}

#[test]
fn trim_model_xml_matches_direct_trim() {
    let Some(dir) = aircraft_dir() else { return };
    let xml = dir.join("737/737.xml");
    let xml = xml.to_str().unwrap();
    let tmp = std::env::temp_dir().join(format!("aerostab_jsbsim_cli_{}", std::process::id()));
    let out_dir = tmp.to_str().unwrap();
    for (h, v) in [("3000", "136"), ("3000", "180"), ("9144", "228.6")] {
        let (ok, direct, err) = run(&[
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
        let (a0, e0) = (
            printed(&direct, "alpha_deg"),
            printed(&direct, "elevator_deg"),
        );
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
            err.contains("WARNING: JSBSim model sampled") && err.contains("NOTIONAL engine"),
            "{err}"
        );
        let j: Value = serde_json::from_str(&out).unwrap();
        assert_eq!(j["notional_engine"], true);
        let (a, e) = (
            j["alpha_deg"].as_f64().unwrap(),
            j["elevator_deg"].as_f64().unwrap(),
        );
        eprintln!(
            "737 {h} m {v} m/s: trim --model alpha {a:.4} elevator {e:.4}; direct {a0:.4} {e0:.4}"
        );
        assert!((a - a0).abs() < 0.1, "{h} m {v} m/s: alpha {a} vs {a0}");
        assert!((e - e0).abs() < 0.2, "{h} m {v} m/s: elevator {e} vs {e0}");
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
