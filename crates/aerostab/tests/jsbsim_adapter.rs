//! The JSBSim → nonlinear `Aircraft` adapter (aerostab::jsbsim::adapter), checked against the
//! JSBSim model it samples:
//! - at grid nodes (α, δe on the grid, β = 0, rates 0) CX and Cm are the JSBSim values
//!   (1e-9 absolute: pure sampling, no approximation there);
//! - a level trim of the sampled c172x and 737 with aerostab's own trim (`aerostab::trim`,
//!   S&L equations, thrust along body x through the CG) agrees with the direct trim of the
//!   JSBSim model (`aerostab::jsbsim::trim`, thrust pitching moment switched off to match):
//!   alpha within 0.1°, elevator within 0.2° (the tolerance of issue 7 for trims).
//!
//! Needs the aircraft XML of the `jsbsim` Python package (GPL data, not copied into the repo);
//! skips with a message when it is missing, unless AEROSTAB_REQUIRE_PYREF=1.

use aerostab::jsbsim::adapter::{to_aircraft, AdapterOptions};
use aerostab::jsbsim::trim::LevelSpec as JLevelSpec;
use aerostab::jsbsim::{AirState, JsbsimModel};
use aerostab::model::{AeroState, Controls};
use std::path::PathBuf;

#[path = "support/jsbsim_dir.rs"]
mod jsbsim_dir;

fn aircraft_dir() -> Option<PathBuf> {
    jsbsim_dir::aircraft_dir("jsbsim_adapter")
}

#[test]
fn grid_nodes_are_sampled_exactly() {
    let Some(dir) = aircraft_dir() else { return };
    for name in ["f16", "c172x", "737"] {
        let path = dir.join(name).join(format!("{name}.xml"));
        let m = JsbsimModel::load(&path).unwrap();
        let opt = AdapterOptions::defaults(&m);
        let ac = to_aircraft(&m, &opt).unwrap();
        // `load::aircraft` on a .xml file (what every `--model` option calls) is this
        // same adapter with its defaults.
        assert!(aerostab::load::aircraft(&path).unwrap() == ac, "{name}");
        let k_el = m.aero.input_index("fcs/elevator-pos-rad").unwrap().0;
        for a_deg in [-4.0, 0.0, 3.0, 8.0] {
            for e_deg in [-10.0, 0.0, 5.0] {
                let (a, e) = (a_deg * 1f64.to_radians(), e_deg * 1f64.to_radians());
                let c = ac.coefficients(&AeroState {
                    alpha: a,
                    speed: 100.0,
                    controls: Controls {
                        elevator: e,
                        ..Default::default()
                    },
                    ..Default::default()
                });
                let mut u = opt.inputs.clone();
                u[k_el] = e;
                let s = AirState {
                    mach: opt.mach,
                    ..AirState::at_isa_altitude(0.0, 100.0, a, 0.0).unwrap()
                };
                let j = m.evaluate(&s, &u).unwrap().coefficients;
                assert!(
                    (c.cx - j.cx).abs() < 1e-9,
                    "{name} CX at {a_deg}, {e_deg}: {} vs {}",
                    c.cx,
                    j.cx
                );
                assert!(
                    (c.cm - j.cm).abs() < 1e-9,
                    "{name} Cm at {a_deg}, {e_deg}: {} vs {}",
                    c.cm,
                    j.cm
                );
            }
        }
        // Off the grid, with sideslip, all three surfaces and rates: the sampling error
        // (interpolation + the fitted constants), printed for docs/jsbsim.md (not asserted:
        // it is a property of each model, not of the code).
        let mut worst = [0.0f64; 6];
        let ka = opt
            .aileron
            .as_ref()
            .map(|n| m.aero.input_index(n).unwrap().0);
        let kr = opt
            .rudder
            .as_ref()
            .map(|n| m.aero.input_index(n).unwrap().0);
        for k in 0..100 {
            let x = |i: usize| ((k * 7919 + i * 104729) % 1000) as f64 / 1000.0;
            let (a, b) = (
                (-4.0 + 16.0 * x(1)).to_radians(),
                (-8.0 + 16.0 * x(2)).to_radians(),
            );
            let (e, da, dr) = (
                (-10.0 + 20.0 * x(3)).to_radians(),
                (-10.0 + 20.0 * x(4)).to_radians(),
                (-10.0 + 20.0 * x(5)).to_radians(),
            );
            let (p, q, r) = (0.2 * (x(6) - 0.5), 0.1 * (x(7) - 0.5), 0.1 * (x(8) - 0.5));
            let c = ac.coefficients(&AeroState {
                alpha: a,
                beta: b,
                speed: 100.0,
                p,
                q,
                r,
                controls: Controls {
                    elevator: e,
                    aileron: da,
                    rudder: dr,
                    throttle: 0.0,
                },
            });
            let mut u = opt.inputs.clone();
            u[k_el] = e;
            if let Some(i) = ka {
                u[i] = da;
            }
            if let Some(i) = kr {
                u[i] = dr;
            }
            let s = AirState {
                mach: opt.mach,
                p,
                q,
                r,
                ..AirState::at_isa_altitude(0.0, 100.0, a, b).unwrap()
            };
            let j = m.evaluate(&s, &u).unwrap().coefficients;
            for (w, d) in worst.iter_mut().zip([
                c.cx - j.cx,
                c.cy - j.cy,
                c.cz - j.cz,
                c.cl - j.cl,
                c.cm - j.cm,
                c.cn - j.cn,
            ]) {
                *w = w.max(d.abs());
            }
        }
        eprintln!(
            "{name}: sampled vs JSBSim, 100 off-grid states (alpha -4..12, beta -8..8, surfaces ±10 deg, rates): max |dCX| {:.1e} |dCY| {:.1e} |dCZ| {:.1e} |dCl| {:.1e} |dCm| {:.1e} |dCn| {:.1e}",
            worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]
        );
    }
}

#[test]
fn sampled_level_trim_matches_direct_trim() {
    let Some(dir) = aircraft_dir() else { return };
    // (aircraft, altitude m, speed m/s): the c172x cruise case of jsbsim_pyref.rs and the 737
    // at 8000 m and at 9144 m (the latter was "untrimmable" until the trim's initial guess took
    // the lowest-|alpha| lift root; more 737 conditions in jsbsim_model_trim.rs).
    for (name, h, v) in [
        ("c172x", 1219.2, 54.864),
        ("737", 8000.0, 228.6),
        ("737", 9144.0, 228.6),
    ] {
        let m = JsbsimModel::load(dir.join(name).join(format!("{name}.xml"))).unwrap();
        let mut spec = JLevelSpec::at_isa(&m, h, v).unwrap();
        spec.thrust_moment = false;
        let direct = aerostab::jsbsim::trim::trim_level(&m, &spec).unwrap();
        let mut opt = AdapterOptions::defaults(&m);
        opt.mach = spec.mach;
        let ac = to_aircraft(&m, &opt).unwrap();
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
            .unwrap_or_else(|| panic!("{name}: sampled model untrimmable: {out:?}"));
        let da = (t.alpha - direct.alpha).to_degrees();
        let de = (t.controls.elevator - direct.elevator).to_degrees();
        eprintln!(
            "{name}: sampled-model trim alpha {:.4} deg, elevator {:.4} deg, thrust {:.1} N; direct {:.4} deg, {:.4} deg, {:.1} N",
            t.alpha.to_degrees(),
            t.controls.elevator.to_degrees(),
            t.thrust,
            direct.alpha.to_degrees(),
            direct.elevator.to_degrees(),
            direct.thrust
        );
        assert!(da.abs() < 0.1, "{name}: alpha differs by {da} deg");
        assert!(de.abs() < 0.2, "{name}: elevator differs by {de} deg");
    }
}

/// The sampled 737 written in aerostab's model-file format (TOML + CSV) and read back with
/// `Aircraft::from_file` gives the same coefficients as the in-memory adapter (1e-12: the
/// numbers round-trip exactly; the 737 is symmetric, so no even part of Cl/Cn is dropped).
#[test]
fn written_model_files_read_back_identically() {
    let Some(dir) = aircraft_dir() else { return };
    let m = JsbsimModel::load(dir.join("737/737.xml")).unwrap();
    let ac = to_aircraft(&m, &AdapterOptions::defaults(&m)).unwrap();
    let out = std::env::temp_dir().join(format!("aerostab_jsbsim_export_{}", std::process::id()));
    let (files, even) =
        aerostab::jsbsim::export::write_model(&ac, &out, "b737", "test export").unwrap();
    assert!(even < 1e-12, "even part {even}");
    let back = aerostab::model::Aircraft::from_file(&files[0]).unwrap();
    let _ = std::fs::remove_dir_all(&out);
    let mut worst = 0.0f64;
    for k in 0..200 {
        // Deterministic pseudo-random points inside the grid.
        let x = |i: u32| ((k * 7919 + i as usize * 104729) % 1000) as f64 / 1000.0;
        let s = AeroState {
            alpha: (-10.0 + 40.0 * x(1)).to_radians(),
            beta: (-15.0 + 30.0 * x(2)).to_radians(),
            speed: 150.0,
            p: 0.2 * (x(3) - 0.5),
            q: 0.2 * (x(4) - 0.5),
            r: 0.2 * (x(5) - 0.5),
            controls: Controls {
                elevator: (-20.0 + 40.0 * x(6)).to_radians(),
                aileron: (-15.0 + 30.0 * x(7)).to_radians(),
                rudder: (-20.0 + 40.0 * x(8)).to_radians(),
                throttle: 0.5,
            },
        };
        let (a, b) = (ac.coefficients(&s), back.coefficients(&s));
        for (u, v) in [
            (a.cx, b.cx),
            (a.cy, b.cy),
            (a.cz, b.cz),
            (a.cl, b.cl),
            (a.cm, b.cm),
            (a.cn, b.cn),
        ] {
            worst = worst.max((u - v).abs());
        }
    }
    assert!(worst < 1e-12, "written model differs by {worst}");
    assert_eq!(back.mass.mass, ac.mass.mass);
}
