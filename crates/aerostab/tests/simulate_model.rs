//! The generic simulation ([`aerostab::simulate::general::simulate_model`]: RK4 on the 12
//! rigid-body states of [`aerostab::dynamics`] plus the model's held states) against
//! independent results:
//!
//! (a) embedded F-16, Stevens, Lewis & Johnson Table 3.6-3 point (502 ft/s, sea level,
//!     xcg 0.35), β + 1°, 10 s: matches the F-16-specific path
//!     (`simulate::simulate_from_trim`, the 13-state S&L subroutine F) within the tolerances
//!     of [`F16_TOL`] (measured: 9.5e-5 m/s in V, 9.1e-6 rad in the angles, 2.7e-5 rad/s in
//!     the rates against a peak yaw rate of 0.040 rad/s, 1.4e-3 m in altitude). The two differ in two known ways: the F-16 file carries S&L's rounded
//!     inertia constants c1…c9 (the book's Table 2.5-1 values, 4–5 digits) where the generic
//!     dynamics compute them exactly from the inertias, and each path starts from its own
//!     trim (measured: started from the generic trim's state, the F-16 path gives the same
//!     differences to the printed digits, so the trims' share is negligible). With the F-16's constants
//!     replaced by the exact ones and both paths started from the same state, they agree to
//!     round-off (measured: 0 m/s in V, 1e-17 rad in the angles; asserted 1e-12 V and
//!     1e-13 rad, rad/s), which shows that power as a held state with the model's
//!     PDOT rate is the same engine lag as the F-16 path's 13th state.
//! (b) unperturbed runs from a generic trim stay at the trim, |ΔV| < 1e-6 V over 10 s (F-16,
//!     and the JSBSim 737 when available): the trim is an equilibrium of an independent
//!     integrator with the air following the altitude.
//! (c) JSBSim 737 (`JsbsimAircraft::load(737.xml)`, 30000 ft, 750 ft/s, α + 0.5°): the
//!     short-period damped frequency fitted to the pitch-rate history (variable projection:
//!     q(t) − q0 = e^{σt}(a cos ωt + b sin ωt) + c0 + c1 t over the first 3 periods, the
//!     polynomial absorbing the phugoid) matches Im λ of the short-period eigenvalue of
//!     `linearise_stability` within 3 %. Needs the `jsbsim` Python package's aircraft XML;
//!     SKIPPED on stderr when missing, a failure when AEROSTAB_REQUIRE_PYREF=1.
//! (d) the CSV writer's header and atomic write, the stop reasons, input errors, and the
//!     control schedules on the Boeing 747 derivative model.

use aerostab::eom::{self, State};
use aerostab::flight_model::FlightModel;
use aerostab::jsbsim::JsbsimAircraft;
use aerostab::linearise::general::{linearise_stability, to_linearisation};
use aerostab::linearise::{stability, Mode};
use aerostab::model::{InertiaConstants, TabulatedModel};
use aerostab::simulate::general::{
    simulate_model, write_csv, ControlSchedule, CsvUnits, ModelSimulationOptions, ModelTimeHistory,
    Perturbation, StopReason,
};
use aerostab::simulate::{self, SimulationOptions};
use aerostab::trim::general::{trim_model, ModelTrim, TrimSpec};
use aerostab::trim::{self as f16trim, LevelSpec};
use aerostab::units::M_PER_FT;

#[path = "support/jsbsim_dir.rs"]
mod jsbsim_dir;

/// Tolerances of (a), generic vs F-16 path over 10 s from a 1° sideslip: V (m/s), angles
/// (rad: α, β, φ, θ, ψ), rates (rad/s), altitude (m), power (%).
const F16_TOL: [(&str, f64); 5] = [
    ("V", 1e-3),
    ("angles", 2e-5),
    ("rates", 5e-5),
    ("altitude", 1e-2),
    ("power", 1e-6),
];

fn f16_model() -> TabulatedModel {
    let mut m = TabulatedModel::f16();
    m.aircraft.xcg = 0.35;
    m
}

fn trim_of<M: FlightModel>(m: &M, speed: f64, altitude: f64) -> ModelTrim {
    let spec = TrimSpec {
        speed,
        altitude,
        ..Default::default()
    };
    let out = trim_model(m, &spec, None);
    out.trim()
        .unwrap_or_else(|| panic!("{} untrimmable: {out:?}", m.name()))
        .clone()
}

fn opts(duration: f64) -> ModelSimulationOptions {
    ModelSimulationOptions {
        dt: 0.01,
        duration,
        record_every: 10,
        freeze_air: false,
        stop_out_of_data: true,
    }
}

/// Largest deviation, per group of [`F16_TOL`], between a generic history and a 13-state one
/// recorded at the same times.
fn max_differences(g: &ModelTimeHistory, t: &[f64], x: &[State]) -> [f64; 5] {
    assert_eq!(g.t.len(), t.len());
    let mut d = [0.0f64; 5];
    for ((tg, row), (tf, xf)) in g.t.iter().zip(&g.states).zip(t.iter().zip(x)) {
        assert!((tg - tf).abs() < 1e-9);
        let e = |k: usize| (row[k] - xf[k]).abs();
        d[0] = d[0].max(e(0));
        for k in 1..6 {
            d[1] = d[1].max(e(k));
        }
        for k in 6..9 {
            d[2] = d[2].max(e(k));
        }
        d[3] = d[3].max(e(11));
        d[4] = d[4].max((row[12] - xf[eom::ix::POW]).abs());
    }
    d
}

#[test]
fn f16_generic_matches_f16_path_with_sideslip() {
    let beta = 1f64.to_radians();
    let v = 502.0 * M_PER_FT;
    // F-16 path: its own trim, its own 13-state integrator.
    let ac = f16_model().aircraft;
    let ft = *f16trim::trim_level(
        &ac,
        &LevelSpec {
            speed: v,
            ..Default::default()
        },
        None,
    )
    .trim()
    .expect("F-16 trims");
    let mut delta = State::zeros();
    delta[eom::ix::BETA] = beta;
    let o = SimulationOptions {
        dt: 0.01,
        duration: 10.0,
        record_every: 10,
        freeze_air: false,
    };
    let fh = simulate::simulate_from_trim(&ac, &ft, &delta, &o).unwrap();
    assert!(fh.stopped.is_none());
    // Generic path: generic trim, generic integrator.
    let m = f16_model();
    let gt = trim_of(&m, v, 0.0);
    let p = Perturbation::by_name(&m, &[("beta", beta)]).unwrap();
    let gh = simulate_model(&m, &gt, &p, &ControlSchedule::Trim, &opts(10.0)).unwrap();
    assert!(gh.stopped.is_none(), "{:?}", gh.stopped);
    assert_eq!(gh.state_names.len(), 13);
    assert_eq!(gh.state_names[12], "power");
    let beta_end = gh.series("beta").unwrap();
    let r_peak = gh
        .series("r")
        .unwrap()
        .iter()
        .fold(0.0f64, |a, b| a.max(b.abs()));
    eprintln!(
        "response: beta(10 s) = {:.5} deg, peak |r| = {:.5} deg/s",
        beta_end.last().unwrap().to_degrees(),
        r_peak.to_degrees()
    );
    let d = max_differences(&gh, &fh.t, &fh.x);
    eprintln!(
        "generic vs F-16 path over 10 s: |dV| {:.3e} m/s, angles {:.3e} rad, rates {:.3e} rad/s, altitude {:.3e} m, power {:.3e} %",
        d[0], d[1], d[2], d[3], d[4]
    );
    for (k, (name, t)) in F16_TOL.iter().enumerate() {
        assert!(d[k] <= *t, "{name}: difference {} above {t}", d[k]);
    }

    // The explanation: exact inertia constants in the F-16 path and the same initial state
    // and controls ⇒ the two integrators agree to round-off.
    let mut exact = ac.clone();
    exact.inertia_constants = InertiaConstants::from_inertia(&exact.mass);
    let mut x0 = State::zeros();
    for k in 0..12 {
        x0[k] = gt.state[k];
    }
    x0[eom::ix::POW] = gt.held[0];
    x0[eom::ix::BETA] += beta;
    let c = |name: &str| gt.controls[m.control_by_name(name).unwrap()];
    let u = aerostab::model::Controls {
        elevator: c("elevator"),
        aileron: c("aileron"),
        rudder: c("rudder"),
        throttle: c("throttle"),
    };
    let eh = simulate::simulate(&exact, ac.mass.mass, &x0, &u, None, &o).unwrap();
    let e = max_differences(&gh, &eh.t, &eh.x);
    eprintln!(
        "same start, exact constants: |dV| {:.3e} m/s, angles {:.3e} rad, rates {:.3e} rad/s, altitude {:.3e} m, power {:.3e} %",
        e[0], e[1], e[2], e[3], e[4]
    );
    assert!(e[0] < 1e-12 * v, "V {}", e[0]);
    assert!(
        e[1] < 1e-13 && e[2] < 1e-13,
        "angles {} rates {}",
        e[1],
        e[2]
    );
    assert!(
        e[3] < 1e-9 && e[4] < 1e-12,
        "altitude {} power {}",
        e[3],
        e[4]
    );
    // and the state spread caused by the rounded constants alone (same start):
    let rh = simulate::simulate(&ac, ac.mass.mass, &x0, &u, None, &o).unwrap();
    let r = max_differences(&gh, &rh.t, &rh.x);
    eprintln!(
        "same start, rounded constants: |dV| {:.3e} m/s, angles {:.3e} rad, rates {:.3e} rad/s",
        r[0], r[1], r[2]
    );
}

/// Every value of `h` is finite, its rows have the named columns, and V stays within
/// `rel` of the trim's.
fn assert_stays_at_trim(h: &ModelTimeHistory, v0: f64, rel: f64) {
    assert!(h.stopped.is_none(), "{:?}", h.stopped);
    assert!((h.end_time() - 10.0).abs() < 1e-9);
    let mut worst = [0.0f64; 4];
    for row in &h.states {
        assert_eq!(row.len(), h.state_names.len());
        assert!(row.iter().all(|x| x.is_finite()));
        worst[0] = worst[0].max((row[0] - v0).abs());
        worst[1] = worst[1].max((row[1] - h.trim[1]).abs());
        worst[2] = worst[2].max((row[7] - h.trim[7]).abs());
        worst[3] = worst[3].max((row[11] - h.trim[11]).abs());
    }
    eprintln!(
        "{}: unperturbed 10 s: |dV|/V {:.3e}, |d alpha| {:.3e} rad, |dq| {:.3e} rad/s, |dh| {:.3e} m",
        h.model,
        worst[0] / v0,
        worst[1],
        worst[2],
        worst[3]
    );
    assert!(worst[0] < rel * v0, "|dV| {} m/s", worst[0]);
}

#[test]
fn f16_unperturbed_run_stays_at_trim() {
    let m = f16_model();
    let v = 502.0 * M_PER_FT;
    let t = trim_of(&m, v, 0.0);
    let h = simulate_model(
        &m,
        &t,
        &Perturbation::none(),
        &ControlSchedule::Trim,
        &opts(10.0),
    )
    .unwrap();
    assert_stays_at_trim(&h, v, 1e-6);
    // also at altitude, where the air follows the altitude of each stage
    let t = trim_of(&m, 600.0 * M_PER_FT, 10000.0 * M_PER_FT);
    let h = simulate_model(
        &m,
        &t,
        &Perturbation::none(),
        &ControlSchedule::Trim,
        &opts(10.0),
    )
    .unwrap();
    assert_stays_at_trim(&h, 600.0 * M_PER_FT, 1e-6);
}

fn b737() -> Option<(JsbsimAircraft, ModelTrim)> {
    let dir = jsbsim_dir::aircraft_dir("simulate_model (JSBSim 737)")?;
    let m = JsbsimAircraft::load(dir.join("737/737.xml")).unwrap();
    let t = trim_of(&m, 750.0 * M_PER_FT, 30000.0 * M_PER_FT);
    Some((m, t))
}

#[test]
fn b737_unperturbed_run_stays_at_trim() {
    let Some((m, t)) = b737() else { return };
    let h = simulate_model(
        &m,
        &t,
        &Perturbation::none(),
        &ControlSchedule::Trim,
        &opts(10.0),
    )
    .unwrap();
    assert_stays_at_trim(&h, 750.0 * M_PER_FT, 1e-6);
}

/// Least-squares fit of y(t) = e^{σt}(a cos ωt + b sin ωt) + c0 + c1 t: the residual sum of
/// squares at (σ, ω), the linear coefficients solved by SVD.
fn fit_residual(t: &[f64], y: &[f64], sigma: f64, omega: f64) -> f64 {
    let n = t.len();
    let a = nalgebra::DMatrix::from_fn(n, 4, |i, j| {
        let e = (sigma * t[i]).exp();
        match j {
            0 => e * (omega * t[i]).cos(),
            1 => e * (omega * t[i]).sin(),
            2 => 1.0,
            _ => t[i],
        }
    });
    let b = nalgebra::DVector::from_column_slice(y);
    let svd = a.clone().svd(true, true);
    let c = svd.solve(&b, 1e-14).unwrap();
    (a * c - b).norm_squared()
}

/// (σ, ω) minimising [`fit_residual`]: a grid around the guess, then pattern search.
fn fit_damped(t: &[f64], y: &[f64], sigma0: f64, omega0: f64) -> (f64, f64) {
    let mut best = (f64::INFINITY, sigma0, omega0);
    for i in 0..=40 {
        for j in 0..=40 {
            let s = sigma0 * (0.3 + 1.4 * i as f64 / 40.0);
            let w = omega0 * (0.7 + 0.6 * j as f64 / 40.0);
            let r = fit_residual(t, y, s, w);
            if r < best.0 {
                best = (r, s, w);
            }
        }
    }
    let (mut ds, mut dw) = (0.02 * sigma0.abs(), 0.01 * omega0);
    while dw > 1e-9 * omega0 {
        let mut moved = false;
        for (a, b) in [(ds, 0.0), (-ds, 0.0), (0.0, dw), (0.0, -dw)] {
            let r = fit_residual(t, y, best.1 + a, best.2 + b);
            if r < best.0 {
                best = (r, best.1 + a, best.2 + b);
                moved = true;
            }
        }
        if !moved {
            ds /= 2.0;
            dw /= 2.0;
        }
    }
    (best.1, best.2)
}

#[test]
fn b737_short_period_frequency_matches_eigenvalue() {
    let Some((m, t)) = b737() else { return };
    let lin = linearise_stability(&m, &t).unwrap();
    let st = stability(&to_linearisation(&m, &lin).unwrap()).unwrap();
    for md in &st.modes {
        eprintln!("  {:<14} {:.5}", md.mode.name(), md.eigenvalue);
    }
    let sp = st
        .modes
        .iter()
        .find(|md| md.mode == Mode::ShortPeriod && md.eigenvalue.im > 0.0)
        .expect("a short-period pair");
    let lam = sp.eigenvalue;
    let period = 2.0 * std::f64::consts::PI / lam.im;
    let o = ModelSimulationOptions {
        dt: 0.005,
        duration: 3.0 * period,
        record_every: 2,
        freeze_air: false,
        stop_out_of_data: true,
    };
    let p = Perturbation::by_name(&m, &[("alpha", 0.5f64.to_radians())]).unwrap();
    let h = simulate_model(&m, &t, &p, &ControlSchedule::Trim, &o).unwrap();
    assert!(h.stopped.is_none(), "{:?}", h.stopped);
    let q0 = t.state[7];
    let y: Vec<f64> = h.series("q").unwrap().iter().map(|q| q - q0).collect();
    let (sigma, omega) = fit_damped(&h.t, &y, lam.re, lam.im);
    let err = (omega - lam.im).abs() / lam.im;
    eprintln!(
        "737 30000 ft 750 ft/s: short period eigenvalue {:.5} ± {:.5}i; fitted from q(t): sigma {sigma:.5} 1/s, omega {omega:.5} rad/s ({:.2} % off)",
        lam.re,
        lam.im,
        100.0 * err
    );
    assert!(err < 0.03, "omega {omega} vs Im lambda {}", lam.im);
}

/// The CSV is one header row of `name_unit` columns and the numbers of the history; a
/// failing write leaves no temporary file; a run into an invalid state stops with a reason
/// and finite numbers.
#[test]
fn csv_header_and_stop_reasons() {
    let m = f16_model();
    let t = trim_of(&m, 502.0 * M_PER_FT, 0.0);
    let h = simulate_model(
        &m,
        &t,
        &Perturbation::none(),
        &ControlSchedule::Trim,
        &opts(1.0),
    )
    .unwrap();
    let dir = std::env::temp_dir().join(format!("aerostab_simulate_model_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("h.csv");
    write_csv(
        &h,
        &path,
        CsvUnits {
            imperial: true,
            degrees: true,
        },
    )
    .unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "t_s,V_ft_s,alpha_deg,beta_deg,phi_deg,theta_deg,psi_deg,p_deg_s,q_deg_s,r_deg_s,north_ft,east_ft,altitude_ft,power_pct,elevator_rad,aileron_rad,rudder_rad,throttle_1"
    );
    assert_eq!(text.lines().count(), h.t.len() + 1);
    let v: f64 = text
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    assert!((v - 502.0).abs() < 1e-9, "{v}");
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(left.len(), 1, "only the CSV, no temporary file");
    // a folder that does not exist: an error naming the path, nothing written
    let bad = dir.join("missing").join("h.csv");
    assert!(write_csv(&h, &bad, CsvUnits::default()).is_err());
    let _ = std::fs::remove_dir_all(&dir);
    let json = serde_json::to_value(&h).unwrap();
    assert_eq!(json["state_units"][0], "m/s");

    // Diving from 500 m at 60° nose down: the altitude leaves the atmosphere (below the
    // model's lowest altitude) or the speed the data; the run stops with a reason, finite.
    let t2 = trim_of(&m, 502.0 * M_PER_FT, 500.0);
    let p = Perturbation::by_name(&m, &[("theta", -60f64.to_radians())]).unwrap();
    let h = simulate_model(&m, &t2, &p, &ControlSchedule::Trim, &opts(60.0)).unwrap();
    let stop = h.stopped.as_ref().expect("stops");
    eprintln!(
        "dive stops at {} s: {:?} {}",
        stop.time, stop.reason, stop.message
    );
    assert!(matches!(
        stop.reason,
        StopReason::AltitudeOutsideAtmosphere | StopReason::OutOfData
    ));
    assert!(h.states.iter().flatten().all(|x| x.is_finite()));
    assert!((h.end_time() - stop.time).abs() < 1e-12);
    // bad schedules are input errors
    let bad = ControlSchedule::Fixed {
        values: vec![0.0; 3],
    };
    assert!(simulate_model(&m, &t, &Perturbation::none(), &bad, &opts(1.0)).is_err());
    assert!(Perturbation::by_name(&m, &[("gamma", 0.1)]).is_err());
}

/// The stability-derivative model (Boeing 747 FC9 of NASA CR-2144, aircraft/boeing747-fc9.toml)
/// through the same integrator: unperturbed it stays at its trim (1e-6 V over 10 s); the
/// trim's controls given as a fixed schedule give the identical history; a piecewise-linear
/// elevator step of −1° at 1 s (ramped over 0.1 s) is followed by the recorded controls and
/// pitches the nose up (q > 0 after the step, with the 747's sign convention δe < 0 nose up).
#[test]
fn derivative_model_and_control_schedules() {
    use aerostab::linear::{DerivativeModel, LinearModel};
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../aircraft/boeing747-fc9.toml"
    );
    let lm = LinearModel::from_file(path).unwrap();
    let f = lm.flight;
    let m = DerivativeModel::new(lm).unwrap();
    let spec = TrimSpec {
        speed: f.speed,
        altitude: f.altitude,
        gamma: f.gamma0,
        ..Default::default()
    };
    let out = trim_model(&m, &spec, None);
    let t = out.trim().unwrap_or_else(|| panic!("{out:?}")).clone();
    let none = Perturbation::none();
    let h = simulate_model(&m, &t, &none, &ControlSchedule::Trim, &opts(10.0)).unwrap();
    assert_stays_at_trim(&h, f.speed, 1e-6);
    let fixed = ControlSchedule::Fixed {
        values: t.controls.clone(),
    };
    let hf = simulate_model(&m, &t, &none, &fixed, &opts(10.0)).unwrap();
    assert_eq!(h.states, hf.states);
    let el = m
        .control_index(aerostab::flight_model::ControlRole::Elevator)
        .expect("an elevator");
    let mut stepped = t.controls.clone();
    stepped[el] -= 1f64.to_radians();
    let sched = ControlSchedule::Piecewise {
        times: vec![1.0, 1.1],
        values: vec![t.controls.clone(), stepped.clone()],
    };
    let hs = simulate_model(&m, &t, &none, &sched, &opts(5.0)).unwrap();
    assert!(hs.stopped.is_none(), "{:?}", hs.stopped);
    for (ti, u) in hs.t.iter().zip(&hs.controls) {
        let want = if *ti <= 1.0 {
            t.controls[el]
        } else if *ti >= 1.1 {
            stepped[el]
        } else {
            t.controls[el] + (stepped[el] - t.controls[el]) * (ti - 1.0) / 0.1
        };
        assert!((u[el] - want).abs() < 1e-12, "t {ti}: {} vs {want}", u[el]);
    }
    let q = hs.series("q").unwrap();
    let k2 = hs.t.iter().position(|&x| x >= 2.0).unwrap();
    eprintln!(
        "747 FC9 elevator -1 deg at 1 s: q(1 s) {:.3e}, q(2 s) {:.5} rad/s",
        q[hs.t.iter().position(|&x| x >= 1.0).unwrap()],
        q[k2]
    );
    assert!(q[k2] > 1e-3, "nose up after the step: q(2 s) = {}", q[k2]);
}
