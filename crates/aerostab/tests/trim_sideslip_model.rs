//! Paper 000's steady-sideslip trim (eqs. 1–13) on any `FlightModel`
//! (`aerostab::trim::sideslip_model::trim_sideslip_model`):
//! - on `TabulatedModel::f16()` it reproduces the independent `trim::trim_sideslip` on
//!   `Aircraft::f16()` (same published method, separate code) at α 10°/β 5°, α 20°/β 0°,
//!   α 30°/β 10° (h 3000 m, θ 0) and α 15°/β 5° at θ 5°, to 1e-9 relative in the three
//!   controls, φ and V (1e-9 absolute for angles near zero), C_T to 1e-9 and the throttle to
//!   1e-6 (solved by a different root finder); untrimmable reasons agree at a point beyond
//!   the rudder's reach;
//! - at every one of those trims, the nonlinear 6-DOF equations (`dynamics::state_rates` of
//!   the model with the trim's controls, held states and thrust) give accelerations
//!   V̇/V, α̇, β̇, ṗ, q̇, ṙ below 1e-8 — the force equations, not only what Newton drove to zero;
//! - on the F-16 with a Prandtl–Glauert factor on its side and normal forces and moments
//!   (coefficients depending on Mach), the eq. 12 speed fixed point takes several passes and
//!   ends at a 6-DOF equilibrium (1e-8) whose W = q̄ S C_W holds at its own q̄ (2e-9);
//! - on the JSBSim f16.xml (evaluated directly, Mach- and q̄-dependent) points at 3000 m
//!   converge through the eq. 12 speed fixed point and satisfy the same 6-DOF check to 1e-8.
//!
//! The JSBSim part needs the aircraft XML of the `jsbsim` Python package (GPL data, not in
//! the repository): skipped with a message when it is missing, unless AEROSTAB_REQUIRE_PYREF=1.

use aerostab::dynamics::{self, ix};
use aerostab::flight_model::FlightModel;
use aerostab::model::{Aircraft, TabulatedModel};
use aerostab::trim::sideslip_model::{
    trim_sideslip_model, ModelSideslipOutcome, ModelSideslipTrim,
};
use aerostab::trim::{trim_sideslip, SideslipOutcome, SideslipSpec};

#[path = "support/jsbsim_dir.rs"]
mod jsbsim_dir;

fn spec(alpha_deg: f64, beta_deg: f64, theta_deg: f64) -> SideslipSpec {
    SideslipSpec {
        alpha: alpha_deg.to_radians(),
        beta: beta_deg.to_radians(),
        theta: theta_deg.to_radians(),
        altitude: 3000.0,
        weight: None,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

/// Largest of |V̇/V|, |α̇|, |β̇|, |ṗ|, |q̇|, |ṙ| of the nonlinear equations at the trim.
fn worst_acceleration<M: FlightModel>(model: &M, t: &ModelSideslipTrim) -> f64 {
    let applied = t.with_thrust(model);
    let r = dynamics::state_rates(
        &applied,
        &t.rigid_state(),
        &t.controls,
        &t.held,
        Some(&t.air),
    )
    .unwrap();
    let d = r.rigid;
    let mut worst = [
        d[ix::V] / t.speed,
        d[ix::ALPHA],
        d[ix::BETA],
        d[ix::P],
        d[ix::Q],
        d[ix::R],
    ]
    .iter()
    .fold(0.0f64, |a, b| a.max(b.abs()));
    for (k, h) in model.held_states().iter().enumerate() {
        worst = worst.max((r.held[k] / (h.max - h.min)).abs());
    }
    worst
}

#[test]
fn f16_matches_trim_sideslip() {
    let ac = Aircraft::f16();
    let model = TabulatedModel::f16();
    for (a, b, th) in [
        (10.0, 5.0, 0.0),
        (20.0, 0.0, 0.0),
        (30.0, 10.0, 0.0),
        (15.0, 5.0, 5.0),
    ] {
        let s = spec(a, b, th);
        let SideslipOutcome::Trimmed(reference) = trim_sideslip(&ac, &s, None) else {
            panic!("reference untrimmable at {a}/{b}");
        };
        let ModelSideslipOutcome::Trimmed(t) = trim_sideslip_model(&model, &s, None) else {
            panic!("generic untrimmable at {a}/{b}");
        };
        eprintln!(
            "F-16 α {a}° β {b}° θ {th}°: δe {:.6}° δa {:.6}° δr {:.6}° φ {:.6}° V {:.6} m/s C_T {:.6} throttle {:?} (reference {:?}); {} speed passes; worst acceleration {:.2e}",
            t.elevator.to_degrees(),
            t.aileron.to_degrees(),
            t.rudder.to_degrees(),
            t.phi.to_degrees(),
            t.speed,
            t.thrust_coefficient,
            t.throttle,
            reference.throttle,
            t.speed_iterations,
            worst_acceleration(&model, &t)
        );
        for (name, x, y) in [
            ("elevator", t.elevator, reference.elevator),
            ("aileron", t.aileron, reference.aileron),
            ("rudder", t.rudder, reference.rudder),
            ("phi", t.phi, reference.phi),
            ("speed", t.speed, reference.speed),
            (
                "thrust coefficient",
                t.thrust_coefficient,
                reference.thrust_coefficient,
            ),
            (
                "weight coefficient",
                t.weight_coefficient,
                reference.weight_coefficient,
            ),
        ] {
            assert!(rel(x, y) < 1e-9, "{a}/{b}/{th}: {name} {x} vs {y}");
        }
        assert_eq!(t.thrust_exceeds_max, reference.thrust_exceeds_max);
        assert_eq!(t.thrust_below_idle, reference.thrust_below_idle);
        match (t.throttle, reference.throttle) {
            (Some(x), Some(y)) => assert!((x - y).abs() < 1e-6, "throttle {x} vs {y}"),
            (None, None) => {}
            other => panic!("throttle {other:?}"),
        }
        assert!(worst_acceleration(&model, &t) < 1e-8);
    }
}

#[test]
fn f16_untrimmable_reason_matches() {
    let ac = Aircraft::f16();
    let model = TabulatedModel::f16();
    // Far beyond the rudder's reach and outside the data.
    for (a, b) in [(10.0, 28.0), (60.0, 0.0)] {
        let s = spec(a, b, 0.0);
        let r = trim_sideslip(&ac, &s, None);
        let g = trim_sideslip_model(&model, &s, None);
        let (
            SideslipOutcome::Untrimmable { reason: r, .. },
            ModelSideslipOutcome::Untrimmable { reason: g, .. },
        ) = (&r, &g)
        else {
            // Both trimmed is fine too, as long as they agree.
            assert_eq!(
                r.trim().is_some(),
                g.trim().is_some(),
                "{a}/{b}: {r:?} vs {g:?}"
            );
            continue;
        };
        eprintln!("F-16 α {a}° β {b}°: reference `{r}`, generic `{g}`");
        assert_eq!(r.code(), g.code(), "{a}/{b}");
    }
}

#[test]
fn jsbsim_f16_converges_and_is_an_equilibrium() {
    let Some(dir) = jsbsim_dir::aircraft_dir("trim_sideslip_model") else {
        return;
    };
    let model = aerostab::jsbsim::JsbsimAircraft::load(dir.join("f16/f16.xml")).unwrap();
    let mut warm: Option<ModelSideslipTrim> = None;
    let mut trimmed = 0;
    for (a, b) in [(5.0, 0.0), (10.0, 5.0), (15.0, 2.0), (20.0, 0.0)] {
        let s = spec(a, b, 0.0);
        match trim_sideslip_model(&model, &s, warm.as_ref()) {
            ModelSideslipOutcome::Trimmed(t) => {
                let w = worst_acceleration(&model, &t);
                eprintln!(
                    "JSBSim F-16 α {a}° β {b}°: δe {:.4}° δa {:.4}° δr {:.4}° φ {:.4}° V {:.4} m/s Mach {:.4} q̄ {:.1} Pa C_T {:.5} T {:.0} N (throttle {:?}); {} speed passes, {} Newton; worst acceleration {w:.2e}",
                    t.elevator.to_degrees(),
                    t.aileron.to_degrees(),
                    t.rudder.to_degrees(),
                    t.phi.to_degrees(),
                    t.speed,
                    t.mach,
                    t.dynamic_pressure,
                    t.thrust_coefficient,
                    t.thrust,
                    t.throttle,
                    t.speed_iterations,
                    t.iterations
                );
                assert!(w < 1e-8, "{a}/{b}: worst acceleration {w:e}");
                assert!((t.mach - t.speed / t.air.speed_of_sound).abs() < 1e-12);
                assert!(rel(t.dynamic_pressure, 0.5 * t.air.density * t.speed * t.speed) < 1e-12);
                trimmed += 1;
                warm = Some(t);
            }
            ModelSideslipOutcome::Untrimmable { reason, .. } => {
                eprintln!("JSBSim F-16 α {a}° β {b}°: untrimmable: {reason}");
            }
        }
    }
    assert!(trimmed >= 3, "only {trimmed} of 4 points trimmed");
}

/// The F-16 with Prandtl–Glauert compressibility on its side force, normal force and
/// moments (× 1/√(1 − M²)): a model whose coefficients depend on the speed, so eq. 12 is a
/// genuine fixed point.
struct Compressible(TabulatedModel);

impl FlightModel for Compressible {
    fn name(&self) -> &str {
        "F-16 with Prandtl-Glauert factor (test)"
    }
    fn source(&self) -> &str {
        "test"
    }
    fn mass_properties(&self) -> aerostab::flight_model::MassProperties {
        self.0.mass_properties()
    }
    fn reference(&self) -> aerostab::flight_model::ReferenceGeometry {
        self.0.reference()
    }
    fn gravity(&self) -> f64 {
        self.0.gravity()
    }
    fn air(&self, altitude: f64) -> aerostab::Result<aerostab::flight_model::AirData> {
        self.0.air(altitude)
    }
    fn controls(&self) -> &[aerostab::flight_model::ControlInput] {
        self.0.controls()
    }
    fn held_states(&self) -> &[aerostab::flight_model::HeldState] {
        self.0.held_states()
    }
    fn steady_held(
        &self,
        c: &aerostab::flight_model::FlightCondition,
        u: &[f64],
    ) -> [f64; aerostab::flight_model::MAX_HELD] {
        self.0.steady_held(c, u)
    }
    fn validity(&self) -> aerostab::flight_model::Validity {
        self.0.validity()
    }
    fn evaluate(
        &self,
        c: &aerostab::flight_model::FlightCondition,
        u: &[f64],
        h: &[f64],
    ) -> aerostab::Result<aerostab::flight_model::ForcesMoments> {
        let mut fm = self.0.evaluate(c, u, h)?;
        let k = 1.0 / (1.0 - c.mach * c.mach).max(0.05).sqrt();
        fm.force[1] *= k;
        fm.force[2] *= k;
        for m in &mut fm.moment {
            *m *= k;
        }
        Ok(fm)
    }
}

#[test]
fn speed_dependent_coefficients_iterate_eq12_to_an_equilibrium() {
    let model = Compressible(TabulatedModel::f16());
    for (a, b) in [(3.0, 0.0), (5.0, 3.0), (10.0, 5.0)] {
        let s = spec(a, b, 0.0);
        let ModelSideslipOutcome::Trimmed(t) = trim_sideslip_model(&model, &s, None) else {
            panic!("untrimmable at {a}/{b}");
        };
        let w = worst_acceleration(&model, &t);
        // Eq. 12 at the solution's own Mach: W = q̄ S C_W with C_W from the forces there.
        let cw = t.weight / (t.dynamic_pressure * model.reference().area);
        eprintln!(
            "compressible F-16 α {a}° β {b}°: V {:.6} m/s Mach {:.4}, {} speed passes, C_W {cw:.6} vs {:.6}, worst acceleration {w:.2e}",
            t.speed, t.mach, t.speed_iterations, t.weight_coefficient
        );
        assert!(t.speed_iterations > 3, "{} passes", t.speed_iterations);
        assert!(rel(cw, t.weight_coefficient) < 2e-9);
        assert!(w < 1e-8, "{a}/{b}: worst acceleration {w:e}");
    }
}
