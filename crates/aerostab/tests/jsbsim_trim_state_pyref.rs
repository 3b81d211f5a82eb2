//! JSBSim's own trim, plugged into aerostab's direct evaluation of the same file: at the state
//! and controls JSBSim 1.3.3 (PyPI `jsbsim`) trims to (FULL trim; c172x 4000 ft / 180 ft/s,
//! 737 30000 ft / 750 ft/s, computed at test time by tests/data/jsbsim/linearize_reference.py),
//! aerostab's forces and moments — aerodynamics, engines (piston + propeller at JSBSim's rpm,
//! turbines at their steady N2 for JSBSim's throttle) and thrust lines — must balance gravity:
//! an independent check of the whole model, not of what aerostab's own trim drove to zero.
//!
//! The one known difference is the gravity model: JSBSim flies on a rotating WGS84 earth
//! (latitude 0 here), whose effective gravity is its reported `accelerations/gravity-ft_sec2`
//! less the centrifugal term ω_E² (R_E + h), ω_E = 7.292115e-5 rad/s, R_E = 20 925 646.3 ft
//! (JSBSim FGInertial); aerostab uses g0 = 9.80665 m/s². The body accelerations aerostab
//! computes at JSBSim's trim must equal that gravity difference projected on body axes,
//! (−Δg sinθ, Δg cosθ sinφ, Δg cosθ cosφ), to 0.05 % of g (Δg is 0.3–0.6 % of g here);
//! angular accelerations below 2e-3 rad/s².
//! Skips with a message when the package is missing, unless `AEROSTAB_REQUIRE_PYREF=1`.

#[path = "support/jsbsim_dir.rs"]
mod jsbsim_dir;
#[path = "support/pyref.rs"]
mod pyref;

use aerostab::dynamics::{self, ix, RigidState};
use aerostab::flight_model::FlightModel;
use aerostab::jsbsim::JsbsimAircraft;
use aerostab::units::M_PER_FT;
use serde_json::Value;

fn reference() -> Vec<Value> {
    pyref::jsbsim_linearisations(&[])
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn jsbsim_trim_is_an_equilibrium_of_the_direct_model() {
    let Some(dir) = jsbsim_dir::aircraft_dir("jsbsim_trim_state_pyref") else {
        return;
    };
    let g0 = aerostab::units::G0;
    for case in reference() {
        let name = case["aircraft"].as_str().unwrap();
        let t = &case["trim"];
        let m = JsbsimAircraft::load(dir.join(name).join(format!("{name}.xml"))).unwrap();
        let mut u = m.default_controls();
        for (k, v) in t["aero_inputs"].as_object().unwrap() {
            if let Ok(i) = m.control_by_name(k) {
                u[i] = f(v);
            }
        }
        let mut held = vec![0.0; m.held_states().len()];
        for (i, e) in t["engines"].as_array().unwrap().iter().enumerate() {
            u[m.control_by_name(&format!("fcs/throttle-pos-norm[{i}]"))
                .unwrap()] = f(&e["throttle_pos_norm"]);
            if let Ok(k) = m.control_by_name(&format!("fcs/mixture-pos-norm[{i}]")) {
                u[k] = f(&e["mixture_cmd_norm"]);
            }
            held[i] = match e.get("rpm") {
                Some(r) => f(r),
                None => f(&e["n2"]),
            };
        }
        let mut x = RigidState::zeros();
        x[ix::V] = f(&t["vt_fps"]) * M_PER_FT;
        x[ix::ALPHA] = f(&t["alpha_rad"]);
        x[ix::BETA] = f(&t["beta_rad"]);
        x[ix::PHI] = f(&t["phi_rad"]);
        x[ix::THETA] = f(&t["theta_rad"]);
        x[ix::ALT] = f(&t["altitude_ft"]) * M_PER_FT;
        let r = dynamics::state_rates(&m, &x, &u, &held, None).unwrap();
        // Body accelerations from the wind-axis rates: u̇ ≈ V̇ cosα − V α̇ sinα, ẇ ≈ V̇ sinα + V α̇ cosα.
        let v = x[ix::V];
        let (sa, ca) = x[ix::ALPHA].sin_cos();
        let vdot = r.rigid[ix::V];
        let adot = r.rigid[ix::ALPHA];
        let acc = [
            vdot * ca - v * adot * sa,
            v * r.rigid[ix::BETA],
            vdot * sa + v * adot * ca,
        ];
        let ang = [r.rigid[ix::P], r.rigid[ix::Q], r.rigid[ix::R]];
        eprintln!(
            "{name}: body accelerations {:?} m/s² ({:.3} % of g), angular {:?} rad/s², thrust {:.1} N",
            acc,
            100.0 * acc.iter().fold(0.0f64, |a, b| a.max(b.abs())) / g0,
            ang,
            r.forces.thrust
        );
        let omega = 7.292115e-5_f64;
        let r_e = 20_925_646.3 * M_PER_FT;
        let g_jsb = f(&t["gravity_ftps2"]) * M_PER_FT - omega * omega * (r_e + x[ix::ALT]);
        let dg = g0 - g_jsb;
        let (st, ct) = x[ix::THETA].sin_cos();
        let (sp, cp) = x[ix::PHI].sin_cos();
        let expected = [-dg * st, dg * ct * sp, dg * ct * cp];
        eprintln!("{name}: gravity difference g0 - g_JSBSim = {dg:.5} m/s², expected {expected:?}");
        for (a, e) in acc.iter().zip(expected) {
            assert!(
                (a - e).abs() < 5e-4 * g0,
                "{name}: acceleration {a} m/s², expected {e} from the gravity models"
            );
        }
        for w in ang {
            assert!(w.abs() < 2e-3, "{name}: angular acceleration {w} rad/s²");
        }
    }
}
