//! Review item 1 (P0): `aerostab trim --model 737.xml` — the path every `--model X.xml`
//! command takes, `load::aircraft_at_mach` with the Mach of the flight condition — must
//! give the same level trim as the direct trim of the JSBSim model
//! (`aerostab::jsbsim::trim::trim_level`, thrust pitching moment off, since the sampled model
//! has its thrust along body x through the CG), at three conditions: 136 m/s / 3000 m (where a
//! post-stall α = 22.6° trim was reported), 180 m/s / 3000 m and 228.6 m/s / 9144 m (both
//! reported "untrimmable: throttle limit"). Tolerances: alpha within 0.1°, elevator within
//! 0.2° (issue 7's trim tolerance).
//!
//! Needs the aircraft XML of the `jsbsim` Python package (GPL data, not copied into the repo);
//! skips with a message when it is missing, unless AEROSTAB_REQUIRE_PYREF=1.

use aerostab::jsbsim::trim::LevelSpec as JLevelSpec;
use aerostab::jsbsim::JsbsimModel;
use aerostab::model::Aircraft;
use std::path::PathBuf;

#[path = "support/jsbsim_dir.rs"]
mod jsbsim_dir;

fn aircraft_dir() -> Option<PathBuf> {
    jsbsim_dir::aircraft_dir("jsbsim_model_trim")
}

#[test]
fn model_xml_trims_match_direct_trim() {
    let Some(dir) = aircraft_dir() else { return };
    let path = dir.join("737/737.xml");
    let m = JsbsimModel::load(&path).unwrap();
    for (h, v) in [(3000.0, 136.0), (3000.0, 180.0), (9144.0, 228.6)] {
        let mut spec = JLevelSpec::at_isa(&m, h, v).unwrap();
        spec.thrust_moment = false;
        let direct = aerostab::jsbsim::trim::trim_level(&m, &spec).unwrap();
        let mach = aerostab::atmosphere::isa(h).unwrap().mach_from_speed(v);
        assert!((mach - spec.mach).abs() < 1e-9);
        let ac = aerostab::load::aircraft_at_mach(&path, Some(mach)).unwrap();
        assert!(aerostab::jsbsim::adapter::is_sampled(&ac));
        let out = aerostab::trim::trim_level(
            &ac,
            &aerostab::trim::LevelSpec {
                speed: v,
                altitude: h,
                ..Default::default()
            },
            None,
        );
        let t = out
            .trim()
            .unwrap_or_else(|| panic!("{h} m / {v} m/s: untrimmable: {out:?}"));
        let da = (t.alpha - direct.alpha).to_degrees();
        let de = (t.controls.elevator - direct.elevator).to_degrees();
        eprintln!(
            "737 {h} m {v} m/s (Mach {mach:.3}): --model trim alpha {:.4} deg, elevator {:.4} deg; direct {:.4} deg, {:.4} deg",
            t.alpha.to_degrees(),
            t.controls.elevator.to_degrees(),
            direct.alpha.to_degrees(),
            direct.elevator.to_degrees(),
        );
        assert!(da.abs() < 0.1, "{h} m / {v} m/s: alpha differs by {da} deg");
        assert!(
            de.abs() < 0.2,
            "{h} m / {v} m/s: elevator differs by {de} deg"
        );
    }
}

/// The sampling Mach reaches the data: the 737's Mach-dependent drag makes CX at α = 2°
/// differ between Mach 0.4 and Mach 0.95 (CDmach rises from 0 above Mach 0.79), and the model name states the Mach.
#[test]
fn sampling_mach_is_used() {
    let Some(dir) = aircraft_dir() else { return };
    let path = dir.join("737/737.xml");
    let lo = aerostab::load::aircraft_at_mach(&path, Some(0.4)).unwrap();
    let hi = aerostab::load::aircraft_at_mach(&path, Some(0.95)).unwrap();
    assert!(hi.name.contains("Mach 0.950"), "{}", hi.name);
    assert!(aerostab::load::aircraft(&path).unwrap() == lo);
    let s = aerostab::model::AeroState {
        alpha: 2f64.to_radians(),
        speed: 200.0,
        ..Default::default()
    };
    let (a, b) = (lo.coefficients(&s).cx, hi.coefficients(&s).cx);
    assert!((a - b).abs() > 5e-3, "CX at Mach 0.4 {a}, at 0.95 {b}");
    assert!(aerostab::load::aircraft_at_mach(&path, Some(f64::NAN)).is_err());
}

/// Review item 11 / brief item 4: the model file `import-jsbsim` writes
/// (`jsbsim::export::write_model`, TOML + CSV) loads with `Aircraft::from_file` — what
/// `--model DIR/737.toml` calls — is still recognised as a sampled JSBSim model with its
/// sampling Mach, and trims like the in-memory sampled model (alpha within 1e-6 deg).
#[test]
fn imported_model_file_loads_and_trims() {
    let Some(dir) = aircraft_dir() else { return };
    let path = dir.join("737/737.xml");
    let ac = aerostab::load::aircraft_at_mach(&path, Some(0.548)).unwrap();
    let out = std::env::temp_dir().join(format!("aerostab_jsbsim_import_{}", std::process::id()));
    let (files, _) = aerostab::jsbsim::export::write_model(&ac, &out, "737", "test").unwrap();
    let back = Aircraft::from_file(&files[0]);
    let _ = std::fs::remove_dir_all(&out);
    let back = back.unwrap();
    assert!(
        aerostab::jsbsim::adapter::is_sampled(&back),
        "{}",
        back.source
    );
    assert_eq!(aerostab::jsbsim::adapter::sampled_mach(&back), Some(0.548));
    let spec = aerostab::trim::LevelSpec {
        speed: 180.0,
        altitude: 3000.0,
        ..Default::default()
    };
    let a = aerostab::trim::trim_level(&ac, &spec, None)
        .trim()
        .unwrap()
        .alpha;
    let b = aerostab::trim::trim_level(&back, &spec, None)
        .trim()
        .unwrap()
        .alpha;
    assert!((a - b).to_degrees().abs() < 1e-6, "{a} {b}");
}
