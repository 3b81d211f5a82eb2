//! Mode naming on coupled 8-state linearisations of the F-16 (Stevens & Lewis): at every
//! trimmable point of an α–β grid (steady sideslip, paper 000; α 0…45° and β 0…20° by 2.5°)
//! and on level trims from 130 to 900 ft/s at xcg 0.25, 0.30 and 0.35 (where the short period
//! splits), the names of [`linearise::stability`] (what the envelope's `critical_mode` column
//! shows) must be well formed:
//! - they are the names [`modes::identify_coupled`] gives (`aerostab modes` / `linearize`);
//! - both members of a complex pair carry the same name, and a pair is never called `roll` or
//!   `spiral` (real-root modes);
//! - no mode has more roots than it can: two for short period, phugoid, Dutch roll and the
//!   roll–spiral oscillation, one for roll and spiral;
//! - at most 5 % of the roots are left unnamed (`…_other`; measured 30 of 1232, 2.4 %), and at
//!   α 0°, β 5° (bank 35°) the modes continue those of β = 0: a split short period with the
//!   unstable root (0.545 → 0.815 /s), a phugoid pair, Dutch roll, roll and spiral.
//!
//! Before the two implementations were merged, an earlier fast path named 262 of 1232 roots
//! differently from the general rules, among them complex pairs called `spiral` (α 17.5–27.5°).

use aerostab::eigen::C64;
use aerostab::linearise::{self, Linearisation};
use aerostab::model::Aircraft;
use aerostab::modes;
use aerostab::trim::{self, LevelSpec, SideslipOutcome, SideslipSpec};
use aerostab::units::M_PER_FT;
use std::collections::BTreeMap;

/// Names of the eigenvalues of `lin` from both implementations: (fast path, general rules,
/// eigenvalue), one entry per eigenvalue.
fn both_names(lin: &Linearisation) -> Vec<(String, String, C64)> {
    let st = linearise::stability(lin).expect("eigenvalues");
    let coupled = st.coupled_eigenvalues();
    let (lon, lat) = modes::identify_coupled(&coupled);
    let general: Vec<&modes::Mode> = lon.iter().chain(lat.iter()).collect();
    st.modes
        .iter()
        .map(|m| {
            let lam = m.eigenvalue;
            let name = general
                .iter()
                .find(|g| {
                    g.eigenvalues
                        .iter()
                        .any(|e| (C64::new(e[0], e[1]) - lam).norm() <= 1e-9 * (1.0 + lam.norm()))
                })
                .map(|g| g.name.as_str().to_string())
                .unwrap_or_else(|| "(none)".into());
            (m.mode.name().to_string(), name, lam)
        })
        .collect()
}

#[test]
fn coupled_mode_names_are_well_formed() {
    let mut cases: Vec<(String, Linearisation)> = Vec::new();
    let ac = Aircraft::f16();
    for ia in 0..=18 {
        for ib in 0..=8 {
            let (alpha_deg, beta_deg) = (2.5 * ia as f64, 2.5 * ib as f64);
            let spec = SideslipSpec {
                alpha: alpha_deg.to_radians(),
                beta: beta_deg.to_radians(),
                theta: 0.0,
                altitude: 3000.0,
                weight: None,
            };
            if let SideslipOutcome::Trimmed(t) = trim::trim_sideslip(&ac, &spec, None) {
                cases.push((
                    format!("sideslip α {alpha_deg}° β {beta_deg}°"),
                    linearise::linearise(&ac, &t),
                ));
            }
        }
    }
    for xcg in [0.25, 0.30, 0.35] {
        let mut ac = Aircraft::f16();
        ac.xcg = xcg;
        for v_fts in (130..=900).step_by(30) {
            let t = trim::trim_level(
                &ac,
                &LevelSpec {
                    speed: v_fts as f64 * M_PER_FT,
                    ..Default::default()
                },
                None,
            );
            if let Some(t) = t.trim() {
                cases.push((
                    format!("level {v_fts} ft/s xcg {xcg}"),
                    linearise::linearise(&ac, t),
                ));
            }
        }
    }
    assert!(cases.len() > 150, "only {} trimmable cases", cases.len());
    let mut problems = Vec::new();
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    for (what, lin) in &cases {
        let names = both_names(lin);
        let mut per_mode: BTreeMap<&str, usize> = BTreeMap::new();
        for (fast, general, lam) in &names {
            *counts.entry(fast.clone()).or_default() += 1;
            *per_mode.entry(fast.as_str()).or_default() += 1;
            if fast != general {
                problems.push(format!(
                    "{what}: {lam:.5}: stability() {fast}, rules {general}"
                ));
            }
            if lam.im.abs() > 1e-9 {
                if fast == "roll" || fast == "spiral" {
                    problems.push(format!("{what}: complex {lam:.5} named {fast}"));
                }
                let partner = names
                    .iter()
                    .find(|(_, _, l)| (*l - lam.conj()).norm() <= 1e-9 * (1.0 + lam.norm()));
                if partner.map(|p| &p.0) != Some(fast) {
                    problems.push(format!("{what}: {lam:.5} and its conjugate named apart"));
                }
            }
        }
        for (mode, n) in per_mode {
            let max = match mode {
                "roll" | "spiral" => 1,
                "longitudinal_other" | "lateral_other" => 8,
                _ => 2,
            };
            if n > max {
                problems.push(format!("{what}: {n} roots named {mode}"));
            }
        }
    }
    println!("{} cases; roots per name: {counts:?}", cases.len());
    let total: usize = counts.values().sum();
    let other =
        counts.get("lateral_other").unwrap_or(&0) + counts.get("longitudinal_other").unwrap_or(&0);
    if other * 20 > total {
        problems.push(format!("{other} of {total} roots unnamed (more than 5 %)"));
    }
    let (_, at_0_5) = cases
        .iter()
        .find(|(w, _)| w == "sideslip α 0° β 5°")
        .expect("α 0°, β 5° trims");
    let mut names: Vec<(String, C64)> = both_names(at_0_5)
        .into_iter()
        .map(|(n, _, l)| (n, l))
        .collect();
    names.sort_by(|a, b| a.0.cmp(&b.0));
    let of = |m: &str| {
        names
            .iter()
            .filter(|(n, _)| n == m)
            .map(|x| x.1)
            .collect::<Vec<_>>()
    };
    let sp = of("short_period");
    if !(sp.len() == 2 && sp.iter().all(|l| l.im == 0.0) && sp.iter().any(|l| l.re > 0.5)) {
        problems.push(format!("α 0°, β 5°: short period {sp:?}"));
    }
    for (m, n, complex) in [
        ("phugoid", 2, true),
        ("dutch_roll", 2, true),
        ("roll", 1, false),
        ("spiral", 1, false),
    ] {
        let r = of(m);
        if r.len() != n || r.iter().any(|l| (l.im != 0.0) != complex) {
            problems.push(format!("α 0°, β 5°: {m} {r:?}"));
        }
    }
    for p in problems.iter().take(20) {
        println!("  {p}");
    }
    assert!(problems.is_empty(), "{} problems", problems.len());
}
