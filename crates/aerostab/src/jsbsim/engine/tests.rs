//! Loading and evaluation checks that need no JSBSim installation (the comparison with
//! JSBSim itself is `tests/jsbsim_engine_pyref.rs`).

use super::*;
use std::fs;

const TURBINE: &str = r#"<turbine_engine name="T">
  <milthrust unit="LBS"> MIL </milthrust>
  <bypassratio> 1.0 </bypassratio>
  <function name="IdleThrust"><table>
    <independentVar lookup="row">velocities/mach</independentVar>
    <independentVar lookup="column">atmosphere/density-altitude</independentVar>
    <tableData>
          0     40000
      0.0 0.05  0.10
      1.0 0.00  0.05
    </tableData></table></function>
  <function name="MilThrust"><table>
    <independentVar lookup="row">velocities/mach</independentVar>
    <independentVar lookup="column">atmosphere/density-altitude</independentVar>
    <tableData>
          0     40000
      0.0 1.0   0.3
      1.0 1.2   0.4
    </tableData></table></function>
</turbine_engine>"#;

const PISTON: &str = r#"<piston_engine name="P">
  <minmp unit="INHG"> 10.0 </minmp> <maxmp unit="INHG"> 28.5 </maxmp>
  <displacement unit="IN3"> 320.0 </displacement> <maxhp> 160.0 </maxhp>
  <bsfc> 0.32 </bsfc> <cycles> 4.0 </cycles> <idlerpm> 550.0 </idlerpm>
  <maxrpm> 2700.0 </maxrpm>
</piston_engine>"#;

const PROP: &str = r#"<propeller name="Prop">
  <ixx> 1.67 </ixx> <diameter unit="IN"> 75.0 </diameter> <numblades> 2 </numblades>
  <minpitch> 22 </minpitch> <maxpitch> 22 </maxpitch>
  <table name="C_THRUST" type="internal"><tableData>
    0.0 0.073
    1.0 0.024
    2.0 -0.069
  </tableData></table>
  <table name="C_POWER" type="internal"><tableData>
    0.0 0.066
    1.0 0.0282
    2.0 0.0525
  </tableData></table>
</propeller>"#;

fn aircraft(engines: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<fdm_config name="x">
  <propulsion>
{engines}
  </propulsion>
</fdm_config>"#
    )
}

/// A JSBSim-style data tree <tmp>/aircraft/x/x.xml, <tmp>/engine/*.xml; returns the aircraft
/// file path.
fn tree(tag: &str, aircraft_xml: &str, files: &[(&str, &str)]) -> PathBuf {
    let root = std::env::temp_dir().join(format!("aerostab_engine_{tag}_{}", std::process::id()));
    let _ = fs::remove_dir_all(&root);
    for (rel, text) in files {
        let p = root.join(rel);
        fs::create_dir_all(p.parent().unwrap()).unwrap();
        fs::write(p, text).unwrap();
    }
    let a = root.join("aircraft/x/x.xml");
    fs::create_dir_all(a.parent().unwrap()).unwrap();
    fs::write(&a, aircraft_xml).unwrap();
    a
}

fn point(throttle: f64) -> EngineInput {
    EngineInput {
        pressure: 101_325.0,
        temperature: 288.15,
        density: sl_density(),
        mach: 0.3,
        airspeed: 102.0,
        altitude: 0.0,
        throttle,
        mixture: 1.0,
    }
}

const TURBINE_ENGINE: &str = r#"<engine file="t"><thruster file="direct"><location unit="IN"><x>0</x></location></thruster></engine>"#;

#[test]
fn aircraft_engines_dir_comes_before_the_engine_dir() {
    let direct = r#"<direct name="d"/>"#;
    let a = tree(
        "lookup",
        &aircraft(TURBINE_ENGINE),
        &[
            ("engine/t.xml", &TURBINE.replace("MIL", "1000")),
            ("engine/direct.xml", direct),
            ("aircraft/x/Engines/t.xml", &TURBINE.replace("MIL", "2000")),
        ],
    );
    let pp = load_powerplant(&a).unwrap();
    let Engine::Turbine(t) = &pp.engines[0] else {
        panic!("a turbine")
    };
    assert!((t.mil_thrust - 2000.0 * crate::units::N_PER_LBF).abs() < 1e-9);
    assert!(t.file.ends_with("aircraft/x/Engines/t.xml"), "{:?}", t.file);
    let _ = fs::remove_dir_all(a.parent().unwrap().parent().unwrap().parent().unwrap());
}

#[test]
fn turbine_thrust_spool_rate_and_steady_n2() {
    let a = tree(
        "turbine",
        &aircraft(TURBINE_ENGINE),
        &[
            ("engine/t.xml", &TURBINE.replace("MIL", "10000")),
            ("engine/direct.xml", "<direct/>"),
        ],
    );
    let pp = load_powerplant(&a).unwrap();
    let e = &pp.engines[0];
    let inp = point(0.5);
    let n2 = e.steady_held(&inp).unwrap();
    assert_eq!(n2, 80.0); // 60 + 0.5·(100 − 60)
    let out = e.output(&inp, n2);
    assert_eq!(out.held_rate, 0.0);
    // Mach 0.3, sea level: f_idle = 0.035, f_mil = 1.06; T = T_i + (T_mil − T_i) f_mil · 0.25.
    let ti = 10000.0 * 0.035;
    let want = (ti + (10000.0 - ti) * 1.06 * 0.25) * crate::units::N_PER_LBF;
    assert!(
        (out.thrust - want).abs() < 1e-9 * want,
        "{} vs {want}",
        out.thrust
    );
    assert!(e.output(&inp, 70.0).held_rate > 0.0);
    assert!(e.output(&inp, 90.0).held_rate < 0.0);
    // Spooling down is 3× faster than up at the same N2 (FGSpoolUp factors 1 and 3).
    let up = e.output(&point(1.0), 80.0).held_rate;
    let down = e.output(&point(0.0), 80.0).held_rate;
    assert!((down + 3.0 * up).abs() < 1e-12 * up, "{up} {down}");
    assert_eq!(e.held_state().name, "n2");
    let _ = fs::remove_dir_all(a.parent().unwrap().parent().unwrap().parent().unwrap());
}

#[test]
fn piston_propeller_inline_steady_rpm_balances_power() {
    let inline = format!(
        r#"<engine>{PISTON}<thruster>{PROP}<location unit="IN"><x>0</x></location><sense>-1</sense></thruster></engine>"#
    );
    let a = tree("piston", &aircraft(&inline), &[]);
    let pp = load_powerplant(&a).unwrap();
    let e = &pp.engines[0];
    let Engine::Piston { engine, propeller } = e else {
        panic!("a piston engine")
    };
    assert_eq!(propeller.sense, -1.0);
    let slow = |throttle| EngineInput {
        mach: 0.12,
        airspeed: 40.8,
        ..point(throttle)
    };
    let inp = slow(0.7);
    let rpm = e.steady_held(&inp).unwrap();
    assert!(rpm > engine.idle_rpm && rpm < 1.5 * engine.max_rpm, "{rpm}");
    let out = e.output(&inp, rpm);
    assert!(out.held_rate.abs() < 1e-6, "{}", out.held_rate);
    assert!(out.thrust > 0.0 && out.induced_velocity > 0.0);
    // Counter-clockwise propeller (sense −1): positive reaction torque.
    assert!(out.torque > 0.0);
    // Below the steady rpm the propeller accelerates, above it slows down.
    assert!(e.output(&inp, 0.9 * rpm).held_rate > 0.0);
    assert!(e.output(&inp, 1.1 * rpm).held_rate < 0.0);
    // More throttle, more rpm.
    assert!(e.steady_held(&slow(1.0)).unwrap() > rpm);
    let _ = fs::remove_dir_all(a.parent().unwrap().parent().unwrap().parent().unwrap());
}

#[test]
fn unsupported_types_and_missing_files_are_errors_naming_file_and_element() {
    let rocket = r#"<engine file="r"><thruster file="n"/></engine>"#;
    let a = tree(
        "errors",
        &aircraft(rocket),
        &[
            ("engine/r.xml", "<rocket_engine name=\"r\"/>"),
            ("engine/n.xml", "<nozzle/>"),
        ],
    );
    let msg = load_powerplant(&a).unwrap_err().to_string();
    assert!(
        msg.contains("r.xml") && msg.contains("rocket_engine"),
        "{msg}"
    );
    fs::write(
        &a,
        aircraft(r#"<engine file="nowhere"><thruster file="n"/></engine>"#),
    )
    .unwrap();
    let msg = load_powerplant(&a).unwrap_err().to_string();
    assert!(msg.contains("x.xml:") && msg.contains("nowhere"), "{msg}");
    let t = TURBINE.replace("MIL", "1000");
    fs::create_dir_all(a.parent().unwrap().join("Engines")).unwrap();
    fs::write(a.parent().unwrap().join("Engines/t.xml"), &t).unwrap();
    fs::write(
        &a,
        aircraft(r#"<engine file="t"><thruster file="n"/></engine>"#),
    )
    .unwrap();
    let msg = load_powerplant(&a).unwrap_err().to_string();
    assert!(msg.contains("n.xml") && msg.contains("nozzle"), "{msg}");
    let _ = fs::remove_dir_all(a.parent().unwrap().parent().unwrap().parent().unwrap());
}

#[test]
fn density_altitude_inverts_the_standard_atmosphere() {
    assert!(density_altitude(sl_density()).abs() < 1e-9);
    // ISA density at 11 km geopotential.
    let rho11 = 0.363_918;
    let h = density_altitude(rho11);
    let h11 = 11_000.0 * EARTH_RADIUS / (EARTH_RADIUS - 11_000.0);
    assert!((h - h11).abs() < 5.0, "{h} vs {h11}");
}

#[test]
fn pitot_is_continuous_at_mach_one() {
    let a = pitot_total_pressure(1.0 - 1e-9, 1.0);
    let b = pitot_total_pressure(1.0, 1.0);
    assert!((a - b).abs() < 1e-6, "{a} {b}");
}
