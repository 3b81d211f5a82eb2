//! The README's main job, `aerostab envelope --sas-static-margin 0.10`, end to end on a coarse
//! grid (α 0…30° by 10°, β 0…10° by 5°: 12 points), checked for what a user opens:
//! - `envelope.csv`: the documented columns, one row per point in grid order (α slowest);
//!   every trimmed row's verdicts recomputed from its own columns with paper 000's formulas
//!   (Cn_β,dyn = Cn_β cos α − (Izz/Ixx) Cl_β sin α with the inertias of `summary.json`, to
//!   1e-9; Kalviste's X = N_β,dyn − M_α,dyn, Y = N_α,dyn M_β,dyn − N_β,dyn M_α,dyn, stable iff
//!   X > 0, Y > 0, X² > 4Y, to 1e-9; eigenvalue verdict = max Re λ < 0 (`max_real_eig_per_s`));
//! - the (α, β) = (0, 0) point against the other trim algorithm: `aerostab trim` (level
//!   flight, Levenberg–Marquardt) at the envelope's speed returns α = 0 and the same elevator
//!   to 1e-6 deg (the envelope solves paper 000's eqs 1–13 by Newton);
//! - `summary.json` counts equal the CSV's tallies; maps are real PNG and SVG files;
//! - bad input (reversed grid, unknown unit, missing model file) exits 2 naming the flag or
//!   file, and writes no output folder.

use serde_json::Value;
use std::collections::HashMap;
use std::path::Path;

#[path = "support/cli.rs"]
mod cli;
use cli::run_code as run;

/// CSV rows as column-name → text maps.
fn read_csv(path: &Path) -> (Vec<String>, Vec<HashMap<String, String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            assert_eq!(cells.len(), header.len(), "row `{l}`");
            header
                .iter()
                .cloned()
                .zip(cells.iter().map(|c| c.to_string()))
                .collect()
        })
        .collect();
    (header, rows)
}

fn num(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key]
        .parse()
        .unwrap_or_else(|_| panic!("{key} = `{}` is not a number", row[key]))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn readme_main_job_on_a_coarse_grid() {
    let dir = std::env::temp_dir().join(format!("aerostab-envelope-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let (code, stdout, stderr) = run(&[
        "envelope",
        "--sas-static-margin",
        "0.10",
        "--alpha",
        "0:30:10",
        "--beta",
        "0:10:5",
        "--out",
        d,
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("12 points"), "{stdout}");

    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let (header, rows) = read_csv(&dir.join("envelope.csv"));
    assert_eq!(rows.len(), 12);
    for key in [
        "alpha_deg",
        "beta_deg",
        "status",
        "reason",
        "max_real_eig_per_s",
        "eig_stable",
        "kalviste_stable",
        "cn_beta_dyn",
        "cn_beta_dyn_stable",
    ] {
        assert!(header.iter().any(|h| h == key), "missing column {key}");
    }
    // Every column with a physical unit has it stated in summary.json.
    for key in [
        "speed_m_s",
        "qbar_pa",
        "max_real_eig_per_s",
        "cn_beta_dyn",
        "kalviste_y",
    ] {
        assert!(summary["columns"][key].is_string(), "no unit for {key}");
    }

    let ixx = summary["model"]["ixx_kgm2"].as_f64().unwrap();
    let izz = summary["model"]["izz_kgm2"].as_f64().unwrap();
    let mut tally: HashMap<&str, usize> = HashMap::new();
    let mut level = None;
    for (i, row) in rows.iter().enumerate() {
        // Grid order: α slowest, β fastest.
        assert_eq!(num(row, "alpha_deg"), 10.0 * (i / 3) as f64);
        assert_eq!(num(row, "beta_deg"), 5.0 * (i % 3) as f64);
        if row["status"] != "trimmed" {
            assert_eq!(row["status"], "untrimmable");
            assert!(!row["reason"].is_empty(), "untrimmable without a reason");
            *tally.entry("untrimmable").or_default() += 1;
            continue;
        }
        *tally.entry("trimmed").or_default() += 1;
        let alpha = num(row, "alpha_deg").to_radians();
        let cn_dyn =
            num(row, "cn_beta") * alpha.cos() - izz / ixx * num(row, "cl_beta") * alpha.sin();
        assert!(
            close(num(row, "cn_beta_dyn"), cn_dyn, 1e-9),
            "row {i}: cn_beta_dyn {} vs {cn_dyn}",
            row["cn_beta_dyn"]
        );
        assert_eq!(row["cn_beta_dyn_stable"] == "true", cn_dyn > 0.0, "row {i}");
        let (nb, na, ma, mb) = (
            num(row, "n_beta_dyn"),
            num(row, "n_alpha_dyn"),
            num(row, "m_alpha_dyn"),
            num(row, "m_beta_dyn"),
        );
        let (x, y) = (nb - ma, na * mb - nb * ma);
        assert!(close(num(row, "kalviste_x"), x, 1e-9), "row {i}: X");
        assert!(close(num(row, "kalviste_y"), y, 1e-9), "row {i}: Y");
        assert_eq!(
            row["kalviste_stable"] == "true",
            x > 0.0 && y > 0.0 && x * x > 4.0 * y,
            "row {i}: Kalviste verdict"
        );
        assert_eq!(
            row["eig_stable"] == "true",
            num(row, "max_real_eig_per_s") < 0.0,
            "row {i}: eigenvalue verdict"
        );
        for (col, name) in [
            ("eig_stable", "eigen"),
            ("kalviste_stable", "kalviste"),
            ("cn_beta_dyn_stable", "cn_beta_dyn"),
        ] {
            if row[col] == "true" {
                *tally.entry(name).or_default() += 1;
            }
        }
        if i == 0 {
            level = Some((num(row, "speed_m_s"), num(row, "elevator_deg")));
        }
    }
    let counts = &summary["counts"];
    assert_eq!(counts["points"], 12);
    assert_eq!(
        counts["trimmed"].as_u64().unwrap() as usize,
        tally["trimmed"]
    );
    let untrimmable: u64 = counts["untrimmable"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert_eq!(
        untrimmable as usize,
        tally.get("untrimmable").copied().unwrap_or(0)
    );
    for name in ["eigen", "kalviste", "cn_beta_dyn"] {
        assert_eq!(
            counts[name]["stable"].as_u64().unwrap() as usize,
            tally.get(name).copied().unwrap_or(0),
            "{name} stable count"
        );
    }

    // (0, 0) against the level-flight trim at the same speed.
    let (speed, elevator) = level.expect("the (0, 0) point trims");
    let speed_text = format!("{speed}");
    let (code, out, err) = run(&[
        "trim",
        "--speed",
        &speed_text,
        "--altitude",
        "3000m",
        "--xcg",
        "0.35",
        "--json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let t: Value = serde_json::from_str(&out).unwrap();
    let (a, e) = (
        t["alpha_deg"].as_f64().unwrap(),
        t["elevator_deg"].as_f64().unwrap(),
    );
    println!(
        "level trim at {speed} m/s: alpha {a:e} deg, elevator {e} deg (envelope {elevator} deg)"
    );
    assert!(a.abs() < 1e-6, "alpha {a}");
    assert!((e - elevator).abs() < 1e-6, "elevator {e} vs {elevator}");

    // The maps: every file listed in summary.json exists; PNGs and SVGs are what they say.
    for f in summary["files"].as_array().unwrap() {
        let name = f.as_str().unwrap();
        let bytes = std::fs::read(dir.join(name)).unwrap_or_else(|_| panic!("{name} missing"));
        if name.ends_with(".png") {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{name}");
        } else if name.ends_with(".svg") {
            let s = String::from_utf8(bytes).unwrap();
            assert!(
                s.contains("<svg") && s.trim_end().ends_with("</svg>"),
                "{name}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_names_the_flag_or_file() {
    let dir = std::env::temp_dir().join(format!("aerostab-envelope-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    for (args, expect) in [
        (vec!["--alpha", "30:0:10"], "--alpha"),
        (vec!["--beta", "0:10:0"], "--beta"),
        (vec!["--altitude", "3000yd"], "unknown unit `yd`"),
        (vec!["--weight", "-5kN"], "--weight"),
        (
            vec!["--model", "no/such/aircraft.toml"],
            "no/such/aircraft.toml",
        ),
    ] {
        let mut all = vec!["envelope", "--out", d];
        all.extend(args.iter().copied());
        let (code, _, err) = run(&all);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains(expect),
            "{args:?}: `{err}` should name {expect}"
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(!dir.exists(), "{args:?}: wrote {d} despite the error");
    }
}
