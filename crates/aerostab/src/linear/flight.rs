//! A stability-derivative model as a [`FlightModel`]: linear aerodynamics about the reference
//! condition of a [`LinearModel`] (a linear model file, or `aerostab derivatives` of a
//! geometry), so trim, linearise, simulate and the envelope run on it.
//!
//! The concise dimensional derivatives (NASA CR-2144 form, stability axes at α0) are turned
//! into **coefficient** derivatives about the reference, so forces scale with the dynamic
//! pressure of each condition (stability axes, ref. q̄0, V0, S, b, c̄; Etkin & Reid ch. 4):
//!
//! ```text
//! CX = CX0 + CX_u (V/V0 − 1) + CX_α Δα + CX_q q̂ + CX_α̇ α̇ĉ + Σ CX_δ δ     Δα = α − α0
//! CZ = CZ0 + CZ_u (V/V0 − 1) + CZ_α Δα + CZ_q q̂ + CZ_α̇ α̇ĉ + Σ CZ_δ δ     q̂ = q c̄/2V
//! Cm =       Cm_u (V/V0 − 1) + Cm_α Δα + Cm_q q̂ + Cm_α̇ α̇ĉ + Σ Cm_δ δ     α̇ĉ = α̇ c̄/2V
//! CY = CY_β β + CY_p p̂ + CY_r r̂ + Σ CY_δ δ,  Cl, Cn likewise              p̂ = p b/2V
//! CX0 = m g sin γ0/(q̄0 S),  CZ0 = −m g cos γ0/(q̄0 S)   (trim at the reference)
//! CX_u = (m X_u V0 − 2 q̄0 S CX0)/(q̄0 S)  (the ∂q̄/∂u part of X_u taken out), likewise CZ_u
//! CX_α = m X_w V0/(q̄0 S),  CX_q = 2 V0 m X_q/(c̄ q̄0 S),  CX_α̇ = 2 V0² m X_ẇ/(c̄ q̄0 S)
//! Cl_β = Ixx L_β/(q̄0 S b) with L, N the unprimed moment derivatives (CR-2144 prime rule)
//! ```
//!
//! Forces and moments are rotated from stability to body axes by α0. Thrust is lumped into
//! X (as in the derivatives) and scales with q̄; a notional `thrust` control adds ΔT (N)
//! along body x so trims away from the reference can balance drag. Validity: the data is one
//! linearisation — α0 ± 10°, |β| ≤ 10°, Mach M0 ± 0.15 — stated in every result.

use super::model::unprime;
use super::LinearModel;
use crate::error::{Error, Result};
use crate::flight_model::{
    AirData, ControlInput, ControlRole, FlightCondition, FlightModel, ForcesMoments,
    MassProperties, ReferenceGeometry, Validity,
};

/// Coefficient derivatives of one force or moment (stability axes, per unit and per rad).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct CoefficientDerivatives {
    /// Value at the reference.
    pub zero: f64,
    /// Per V/V0 − 1.
    pub speed: f64,
    /// Per rad of α − α0.
    pub alpha: f64,
    /// Per rad of β.
    pub beta: f64,
    /// Per p̂ = p b/2V.
    pub p: f64,
    /// Per q̂ = q c̄/2V.
    pub q: f64,
    /// Per r̂ = r b/2V.
    pub r: f64,
    /// Per α̇ c̄/2V.
    pub alpha_dot: f64,
}

/// A linear-aerodynamics flight model about a reference condition.
#[derive(Debug, Clone)]
pub struct DerivativeModel {
    /// The linear model it was built from.
    pub linear: LinearModel,
    /// CX, CY, CZ, Cl, Cm, Cn (stability axes).
    pub coefficients: [CoefficientDerivatives; 6],
    /// Control derivatives [CX, CY, CZ, Cl, Cm, Cn] per rad (or per unit) of each control.
    pub control_derivatives: Vec<[f64; 6]>,
    controls: Vec<ControlInput>,
    body_mass: MassProperties,
    source: String,
}

impl DerivativeModel {
    /// Builds the model from `linear` (module equations).
    pub fn new(linear: LinearModel) -> Result<DerivativeModel> {
        let f = &linear.flight;
        let r = &linear.reference;
        let ms = &linear.mass;
        let m = ms.mass;
        let g = crate::units::G0;
        let (v0, q0) = (f.speed, f.dynamic_pressure);
        let qs = q0 * r.area;
        if !(qs > 0.0 && v0 > 0.0) {
            return Err(Error::invalid(
                "flight",
                "reference speed and dynamic pressure must be positive",
            ));
        }
        let lo = &linear.derivatives.longitudinal;
        let la = &linear.derivatives.lateral;
        let cx0 = m * g * f.gamma0.sin() / qs;
        let cz0 = -m * g * f.gamma0.cos() / qs;
        let kq = 2.0 * v0 / r.chord;
        let cx = CoefficientDerivatives {
            zero: cx0,
            speed: (m * lo.xu * v0 - 2.0 * qs * cx0) / qs,
            alpha: m * lo.xw * v0 / qs,
            q: kq * m * lo.xq / qs,
            alpha_dot: kq * v0 * m * lo.xwdot / qs,
            ..Default::default()
        };
        let cz = CoefficientDerivatives {
            zero: cz0,
            speed: (m * lo.zu * v0 - 2.0 * qs * cz0) / qs,
            alpha: m * lo.zw * v0 / qs,
            q: kq * m * lo.zq / qs,
            alpha_dot: kq * v0 * m * lo.zwdot / qs,
            ..Default::default()
        };
        let qsc = qs * r.chord;
        let cm = CoefficientDerivatives {
            speed: ms.iyy * lo.mu * v0 / qsc,
            alpha: ms.iyy * lo.mw * v0 / qsc,
            q: kq * ms.iyy * lo.mq / qsc,
            alpha_dot: kq * v0 * ms.iyy * lo.mwdot / qsc,
            ..Default::default()
        };
        let kp = 2.0 * v0 / r.span;
        let qsb = qs * r.span;
        let cy = CoefficientDerivatives {
            beta: m * la.yv * v0 / qs,
            p: kp * m * la.yp / qs,
            r: kp * m * la.yr / qs,
            ..Default::default()
        };
        let ([lb, lp, lr], [nb, np, nr]) = unprime(
            &[la.l_beta, la.l_p, la.l_r],
            &[la.n_beta, la.n_p, la.n_r],
            ms.ixx,
            ms.izz,
            ms.ixz,
        );
        let cl = CoefficientDerivatives {
            beta: ms.ixx * lb / qsb,
            p: kp * ms.ixx * lp / qsb,
            r: kp * ms.ixx * lr / qsb,
            ..Default::default()
        };
        let cn = CoefficientDerivatives {
            beta: ms.izz * nb / qsb,
            p: kp * ms.izz * np / qsb,
            r: kp * ms.izz * nr / qsb,
            ..Default::default()
        };
        let mut controls = Vec::new();
        let mut control_derivatives = Vec::new();
        for (name, c) in &linear.derivatives.controls {
            let ([l], [n]) = unprime(&[c.l], &[c.n], ms.ixx, ms.izz, ms.ixz);
            control_derivatives.push([
                m * c.x / qs,
                m * c.y / qs,
                m * c.z / qs,
                ms.ixx * l / qsb,
                ms.iyy * c.m / qsc,
                ms.izz * n / qsb,
            ]);
            let lname = name.to_ascii_lowercase();
            let role = if lname.starts_with("elev") || lname == "de" {
                ControlRole::Elevator
            } else if lname.starts_with("ail") || lname == "da" {
                ControlRole::Aileron
            } else if lname.starts_with("rud") || lname == "dr" {
                ControlRole::Rudder
            } else {
                ControlRole::Other
            };
            controls.push(ControlInput {
                name: name.clone(),
                unit: "rad".into(),
                min: -30f64.to_radians(),
                max: 30f64.to_radians(),
                default: 0.0,
                role,
            });
        }
        let weight = m * g;
        controls.push(ControlInput {
            name: "thrust".into(),
            unit: "N".into(),
            min: -weight,
            max: weight,
            default: 0.0,
            role: ControlRole::Throttle,
        });
        control_derivatives.push([0.0; 6]);
        let body_mass = ms.body_to_stability(-f.alpha0);
        let source = format!(
            "linear aerodynamics of {} about Mach {:.3}, {:.0} m, alpha0 {:.2} deg",
            linear.name,
            f.mach,
            f.altitude,
            f.alpha0.to_degrees()
        );
        Ok(DerivativeModel {
            coefficients: [cx, cy, cz, cl, cm, cn],
            control_derivatives,
            controls,
            body_mass,
            source,
            linear,
        })
    }
}

impl FlightModel for DerivativeModel {
    fn name(&self) -> &str {
        &self.linear.name
    }
    fn source(&self) -> &str {
        &self.source
    }
    fn mass_properties(&self) -> MassProperties {
        self.body_mass
    }
    fn reference(&self) -> ReferenceGeometry {
        self.linear.reference
    }
    fn gravity(&self) -> f64 {
        crate::units::G0
    }
    fn air(&self, altitude: f64) -> Result<AirData> {
        let s = crate::atmosphere::isa(altitude)?;
        Ok(AirData {
            altitude,
            density: s.density,
            speed_of_sound: s.speed_of_sound,
            pressure: s.pressure,
            temperature: s.temperature,
        })
    }
    fn controls(&self) -> &[ControlInput] {
        &self.controls
    }
    fn validity(&self) -> Validity {
        let f = &self.linear.flight;
        let ten = 10f64.to_radians();
        Validity {
            alpha: (f.alpha0 - ten, f.alpha0 + ten),
            beta: (-ten, ten),
            mach: Some(((f.mach - 0.15).max(0.0), f.mach + 0.15)),
            notes: vec![format!(
                "{}: linear aerodynamics about the reference (valid near alpha0 {:.2} deg ± 10 deg, |beta| ≤ 10 deg, Mach {:.2} ± 0.15); thrust lumped into X and scaled with dynamic pressure; the thrust control is notional",
                self.linear.name,
                f.alpha0.to_degrees(),
                f.mach
            )],
        }
    }
    fn evaluate(
        &self,
        c: &FlightCondition,
        controls: &[f64],
        _held: &[f64],
    ) -> Result<ForcesMoments> {
        if controls.len() != self.controls.len() {
            return Err(Error::invalid(
                "controls",
                format!(
                    "{} values given, {} has {}",
                    controls.len(),
                    self.linear.name,
                    self.controls.len()
                ),
            ));
        }
        let f = &self.linear.flight;
        let r = &self.linear.reference;
        let v = c.airspeed;
        let da = c.alpha - f.alpha0;
        let (a0s, a0c) = f.alpha0.sin_cos();
        // Body rates to stability axes (rotation by α0 about y).
        let ps = c.p * a0c + c.r * a0s;
        let rs = -c.p * a0s + c.r * a0c;
        let (ph, qh, rh) = (
            ps * r.span / (2.0 * v),
            c.q * r.chord / (2.0 * v),
            rs * r.span / (2.0 * v),
        );
        let adh = c.alpha_dot * r.chord / (2.0 * v);
        let du = v / f.speed - 1.0;
        let mut co = [0.0; 6];
        for (k, d) in self.coefficients.iter().enumerate() {
            co[k] = d.zero
                + d.speed * du
                + d.alpha * da
                + d.beta * c.beta
                + d.p * ph
                + d.q * qh
                + d.r * rh
                + d.alpha_dot * adh;
        }
        for (u, d) in controls.iter().zip(&self.control_derivatives) {
            for k in 0..6 {
                co[k] += d[k] * u;
            }
        }
        let qs = c.dynamic_pressure * r.area;
        let fs = [qs * co[0], qs * co[1], qs * co[2]];
        let ms = [
            qs * r.span * co[3],
            qs * r.chord * co[4],
            qs * r.span * co[5],
        ];
        let thrust = controls.last().copied().unwrap_or(0.0);
        // Stability to body axes: x_b = x_s cos α0 − z_s sin α0, z_b = x_s sin α0 + z_s cos α0.
        let force = [
            fs[0] * a0c - fs[2] * a0s + thrust,
            fs[1],
            fs[0] * a0s + fs[2] * a0c,
        ];
        let moment = [ms[0] * a0c - ms[2] * a0s, ms[1], ms[0] * a0s + ms[2] * a0c];
        let ten = 10f64.to_radians();
        let inside = (c.alpha - f.alpha0).abs() <= ten
            && c.beta.abs() <= ten
            && (c.mach - f.mach).abs() <= 0.15;
        Ok(ForcesMoments {
            force,
            moment,
            thrust,
            out_of_data: !inside,
            ..Default::default()
        })
    }
}
