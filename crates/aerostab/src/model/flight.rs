//! The tabulated model (the embedded F-16 and user TOML + CSV files) as a [`FlightModel`].
//!
//! Forces and moments from the Stevens & Lewis build-up of [`Aircraft::coefficients`]:
//! X = q̄S·CX + T, Y = q̄S·CY, Z = q̄S·CZ, L = q̄Sb·Cl, M = q̄Sc̄·Cm, N = q̄Sb·Cn, the thrust T
//! along body x (S&L Appendix A, subroutine F). The engine's power (S&L's 13th state, %) is the
//! model's held state, its rate the first-order lag of S&L's `PDOT` towards the command
//! gearing(throttle); the engine's angular momentum h_x enters the gyroscopic terms.

use super::engine::{power_rate, throttle_gearing};
use super::{AeroState, Aircraft, Controls, DataPolicy};
use crate::error::{Error, Result};
// Out-of-data evaluations are flagged, never refused here: the trims refuse them under the
// strict data policy (the iteration may cross a table edge on its way to a solution).
use crate::flight_model::{
    AirData, ControlInput, ControlRole, FlightCondition, FlightModel, ForcesMoments, HeldState,
    MassProperties, ReferenceGeometry, Validity, MAX_HELD,
};

/// A tabulated [`Aircraft`] with its control and held-state descriptions: an owned
/// [`FlightModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedModel {
    /// The aircraft data.
    pub aircraft: Aircraft,
    controls: Vec<ControlInput>,
    held: Vec<HeldState>,
}

impl TabulatedModel {
    /// Wraps `aircraft`: controls elevator, aileron, rudder (rad, within the model's limits)
    /// and throttle (0…1); held state the engine power (%, 0…100).
    pub fn new(aircraft: Aircraft) -> TabulatedModel {
        let l = aircraft.limits;
        let surface = |name: &str, lim: f64, role| ControlInput {
            name: name.into(),
            unit: "rad".into(),
            min: -lim,
            max: lim,
            default: 0.0,
            role,
        };
        let controls = vec![
            surface("elevator", l.elevator, ControlRole::Elevator),
            surface("aileron", l.aileron, ControlRole::Aileron),
            surface("rudder", l.rudder, ControlRole::Rudder),
            ControlInput {
                name: "throttle".into(),
                unit: "1".into(),
                min: 0.0,
                max: 1.0,
                default: 0.5,
                role: ControlRole::Throttle,
            },
        ];
        let held = vec![HeldState {
            name: "power".into(),
            unit: "%".into(),
            min: 0.0,
            max: 100.0,
        }];
        TabulatedModel {
            aircraft,
            controls,
            held,
        }
    }

    /// The embedded Stevens & Lewis F-16.
    pub fn f16() -> TabulatedModel {
        TabulatedModel::new(Aircraft::f16())
    }
}

impl FlightModel for TabulatedModel {
    fn name(&self) -> &str {
        &self.aircraft.name
    }
    fn source(&self) -> &str {
        &self.aircraft.source
    }
    fn mass_properties(&self) -> MassProperties {
        self.aircraft.mass
    }
    fn reference(&self) -> ReferenceGeometry {
        self.aircraft.geometry
    }
    fn gravity(&self) -> f64 {
        self.aircraft.gravity
    }
    fn air(&self, altitude: f64) -> Result<AirData> {
        let a = self.aircraft.atmosphere.air(altitude)?;
        // Temperature from the speed of sound (a² = γ R T), pressure from the gas law.
        let t = a.speed_of_sound * a.speed_of_sound
            / (crate::atmosphere::GAMMA_AIR * crate::atmosphere::R_AIR);
        Ok(AirData {
            altitude,
            density: a.density,
            speed_of_sound: a.speed_of_sound,
            pressure: a.density * crate::atmosphere::R_AIR * t,
            temperature: t,
        })
    }
    fn controls(&self) -> &[ControlInput] {
        &self.controls
    }
    fn held_states(&self) -> &[HeldState] {
        &self.held
    }
    fn steady_held(&self, _c: &FlightCondition, controls: &[f64]) -> [f64; MAX_HELD] {
        let mut h = [0.0; MAX_HELD];
        h[0] = throttle_gearing(controls.get(3).copied().unwrap_or(0.0));
        h
    }
    fn validity(&self) -> Validity {
        let [a, b, _] = self.aircraft.data_ranges();
        Validity {
            alpha: a,
            beta: b,
            mach: None,
            notes: match self.aircraft.data_policy {
                DataPolicy::Strict => vec![],
                DataPolicy::Extrapolate => {
                    vec!["data extrapolated linearly beyond its tables (flagged)".into()]
                }
            },
        }
    }
    #[inline]
    fn evaluate(
        &self,
        c: &FlightCondition,
        controls: &[f64],
        held: &[f64],
    ) -> Result<ForcesMoments> {
        let ac = &self.aircraft;
        let [elevator, aileron, rudder, throttle] = match controls {
            [e, a, r, t] => [*e, *a, *r, *t],
            _ => {
                return Err(Error::invalid(
                    "controls",
                    format!(
                        "{} values given, the model has 4 (elevator, aileron, rudder, throttle)",
                        controls.len()
                    ),
                ))
            }
        };
        let power = held
            .first()
            .copied()
            .unwrap_or_else(|| throttle_gearing(throttle));
        let co = ac.coefficients(&AeroState {
            alpha: c.alpha,
            beta: c.beta,
            speed: c.airspeed,
            p: c.p,
            q: c.q,
            r: c.r,
            controls: Controls {
                elevator,
                aileron,
                rudder,
                throttle,
            },
        });
        let (thrust, t_out) = ac.thrust(power, c.air.altitude, c.mach);
        let g = &ac.geometry;
        let qs = c.dynamic_pressure * g.area;
        let mut held_rates = [0.0; MAX_HELD];
        held_rates[0] = power_rate(power, throttle_gearing(throttle));
        Ok(ForcesMoments {
            force: [qs * co.cx + thrust, qs * co.cy, qs * co.cz],
            moment: [
                qs * g.span * co.cl,
                qs * g.chord * co.cm,
                qs * g.span * co.cn,
            ],
            engine_momentum: [ac.engine_momentum, 0.0, 0.0],
            held_rates,
            thrust,
            out_of_data: co.out_of_data || t_out,
        })
    }
}
