//! `aerostab envelope --model f16.xml` evaluates the JSBSim file directly
//! (`ModelSolver<JsbsimAircraft>`), not through the Mach-sampled adapter: on α 0…30° by 5°,
//! β 0…10° by 5° at 3000 m with the SAS static margin 0.10,
//! - the run succeeds and prints no "sampled" warning;
//! - every trimmed row's speed is consistent with its own dynamic pressure at the altitude:
//!   q̄ = ½ρV² to 1e-12 with ρ of ISA 1976 at the geopotential altitude of 3000 m (computed
//!   here), and its Mach V/a differs from row to row (each point at its own Mach; the sampled
//!   adapter froze one Mach for all);
//! - `summary.json` records the direct evaluation and the counts equal the CSV's tallies;
//! - every trimmed row has an eigenvalue verdict and criteria (no method failed).
//!
//! Needs the aircraft XML of the `jsbsim` Python package (only to locate it); skips with a
//! message when it is missing, unless AEROSTAB_REQUIRE_PYREF=1.

use serde_json::Value;
use std::collections::HashMap;

#[path = "support/cli.rs"]
mod cli;
use cli::run_code as run;

#[path = "../../aerostab/tests/support/jsbsim_dir.rs"]
mod jsbsim_dir;

fn read_csv(text: &str) -> Vec<HashMap<String, String>> {
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            assert_eq!(cells.len(), header.len(), "row `{l}`");
            header
                .iter()
                .cloned()
                .zip(cells.iter().map(|c| c.to_string()))
                .collect()
        })
        .collect()
}

fn num(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key]
        .parse()
        .unwrap_or_else(|_| panic!("{key} = `{}` is not a number", row[key]))
}

#[test]
fn jsbsim_f16_envelope_is_evaluated_directly() {
    let Some(dir) = jsbsim_dir::aircraft_dir("envelope_jsbsim_cli") else {
        return;
    };
    let xml = dir.join("f16/f16.xml");
    let out = std::env::temp_dir().join(format!(
        "aerostab-envelope-jsbsim-cli-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&out);
    let (code, stdout, stderr) = run(&[
        "envelope",
        "--model",
        xml.to_str().unwrap(),
        "--alpha",
        "0:30:5",
        "--beta",
        "0:10:5",
        "--altitude",
        "3000m",
        "--sas-static-margin",
        "0.10",
        "--no-maps",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        !stderr.to_lowercase().contains("sampled"),
        "a sampling warning was printed: {stderr}"
    );
    assert!(stdout.contains("21 points"), "{stdout}");
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert!(
        summary["model"]["evaluation"]
            .as_str()
            .unwrap()
            .contains("evaluated directly"),
        "{}",
        summary["model"]
    );
    // ISA 1976 at the geopotential altitude of 3000 m geometric (JSBSim's convention).
    let r0 = 6_356_766.0;
    let h = r0 * 3000.0 / (r0 + 3000.0);
    let t = 288.15 - 0.0065 * h;
    let p = 101_325.0 * (t / 288.15f64).powf(9.80665 / (287.05287 * 0.0065));
    let rho = p / (287.05287 * t);
    let a = (1.4 * 287.05287 * t).sqrt();
    let rho_summary = summary["model"]["density_kg_m3"].as_f64().unwrap();
    assert!(
        (rho_summary - rho).abs() < 1e-6 * rho,
        "{rho_summary} vs {rho}"
    );

    let rows = read_csv(&std::fs::read_to_string(out.join("envelope.csv")).unwrap());
    assert_eq!(rows.len(), 21);
    let mut machs = Vec::new();
    let mut trimmed = 0;
    for row in &rows {
        if row["status"] != "trimmed" {
            assert_eq!(row["status"], "untrimmable");
            assert!(!row["reason"].is_empty());
            continue;
        }
        trimmed += 1;
        let v = num(row, "speed_m_s");
        let qbar = num(row, "qbar_pa");
        assert!(
            (qbar - 0.5 * rho_summary * v * v).abs() <= 1e-12 * qbar,
            "α {} β {}: q̄ {qbar} vs ½ρV² {}",
            row["alpha_deg"],
            row["beta_deg"],
            0.5 * rho_summary * v * v
        );
        assert!((qbar - 0.5 * rho * v * v).abs() <= 1e-6 * qbar);
        assert!(!row["max_real_eig_per_s"].is_empty(), "{row:?}");
        assert!(!row["kalviste_x"].is_empty(), "{row:?}");
        assert!(!row["detail"].contains("linearisation:"), "{row:?}");
        machs.push(v / a);
    }
    eprintln!(
        "JSBSim F-16 envelope: {trimmed} of 21 trimmed, Mach {:.4}…{:.4}\n{stdout}",
        machs.iter().copied().fold(f64::INFINITY, f64::min),
        machs.iter().copied().fold(0.0, f64::max)
    );
    assert!(trimmed >= 10, "{trimmed} trimmed");
    let distinct = {
        let mut m = machs.clone();
        m.sort_by(|x, y| x.total_cmp(y));
        m.dedup_by(|x, y| (*x - *y).abs() < 1e-6);
        m.len()
    };
    assert!(distinct >= 5, "Mach values {machs:?}");
    assert_eq!(
        summary["counts"]["trimmed"].as_u64().unwrap() as usize,
        trimmed
    );
}

/// `aerostab envelope --geometry` (paper 001's Hawker 800XP from its geometry, through paper
/// 000's analysis): derivatives estimated at Mach 0.4, 3000 m in level flight and flown as
/// linear aerodynamics. Checks: the validity range (α0 ± 10°, |β| ≤ 10°, Mach ± 0.15) is
/// written to summary.json and no trimmed row lies outside it; every trimmed row's q̄ is ½ρV²
/// of ISA 1976 at 3000 m (1e-9); and every trimmed point is stable by eigenvalues — paper 001
/// reports the aircraft stable at Mach 0.4, 3000 m (its Table of cases).
#[test]
fn hawker_envelope_from_geometry() {
    let out = std::env::temp_dir().join(format!("aerostab-envelope-hawker-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let geom = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/hawker800xp.toml"
    );
    let (code, stdout, stderr) = run(&[
        "envelope",
        "--geometry",
        geom,
        "--geometry-mach",
        "0.4",
        "--alpha",
        "0:12:2",
        "--beta",
        "0:8:4",
        "--altitude",
        "3000",
        "--no-maps",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains("linear aerodynamics"),
        "validity note printed: {stderr}"
    );
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let v = &summary["model"]["validity"];
    let (alo, ahi) = (
        v["alpha_deg"][0].as_f64().unwrap(),
        v["alpha_deg"][1].as_f64().unwrap(),
    );
    assert!((ahi - alo - 20.0).abs() < 1e-9, "{v}");
    let t = 288.15 - 0.0065 * 3000.0;
    let rho = 101_325.0 * (t / 288.15f64).powf(9.80665 / (287.05287 * 0.0065)) / (287.05287 * t);
    let rows = read_csv(&std::fs::read_to_string(out.join("envelope.csv")).unwrap());
    let mut trimmed = 0;
    for row in &rows {
        if row["status"] != "trimmed" {
            continue;
        }
        trimmed += 1;
        let a = num(row, "alpha_deg");
        assert!(
            a >= alo - 1e-9 && a <= ahi + 1e-9,
            "trimmed outside validity: {row:?}"
        );
        let (vv, q) = (num(row, "speed_m_s"), num(row, "qbar_pa"));
        assert!((q - 0.5 * rho * vv * vv).abs() <= 1e-9 * q, "{row:?}");
        assert_eq!(
            row["eig_stable"], "true",
            "paper 001: stable at Mach 0.4, 3 km: {row:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&out);
    eprintln!("{stdout}");
    assert!(trimmed >= 10, "{trimmed} trimmed of {}", rows.len());
}
