//! `<propeller>`: JSBSim's FGPropeller for a fixed-pitch propeller (`<minpitch>` =
//! `<maxpitch>`), SI.
//!
//! With n the propeller speed (rev/s), D the diameter, V the axial inflow, ρ the density, a the
//! speed of sound (FGPropeller::Calculate and GetPowerRequired, FGPropeller.cpp):
//!
//! - advance ratio J = V/(n D) (J = V/D when n ≤ 0.01 rev/s), helical tip Mach
//!   M_tip = √((π n D)² + V²)/a;
//! - C_T = C_THRUST(J)·ct_factor·CT_MACH(M_tip), thrust T = C_T ρ n² D⁴;
//! - C_P = C_POWER(J)·cp_factor·CP_MACH(M_tip), power absorbed P_req = C_P ρ n'³ D⁵,
//!   n' = max(n, 0.01);
//! - induced velocity (momentum theory, McCormick, "Aerodynamics, Aeronautics and Flight
//!   Mechanics", eq. 6.15, sign-extended as JSBSim): s = V|V| + 2T/(ρA), A = πD²/4,
//!   v_i = (−V + √s)/2 for s > 0, (−V − √−s)/2 otherwise;
//! - reaction torque on the airframe about the shaft (FGPropeller's vTorque): Q = −sense·P/
//!   max(0.01, ω), ω = 2πn, P the engine power delivered;
//! - rpm dynamics: dn/dt = ((P − P_req)/ω)/(2π I_xx) (ω replaced by 1 rad/s when ω ≤ 0.01),
//!   i.e. d(rpm)/dt = 60·dn/dt; the rpm does not go negative.
//!
//! P-factor: JSBSim applies it when the aircraft's `<thruster>` gives `<p_factor>` (the c172x
//! does, 10): it shifts the thrust's point of application in proportion to the angle between
//! the shaft and the local flow — a moment, zero for axial inflow. It is read
//! ([`Propeller::p_factor`]) but not applied: [`super::EngineInput`] is axial inflow. The
//! gyroscopic moment (ω × I_xx ω) needs body rates and is not computed either.

use super::{internal_table, opt_num, opt_plain, sound_speed, EngineInput, EngineOutput};
use crate::error::Result;
use crate::jsbsim::table::Table2;
use crate::jsbsim::units::to_si;
use crate::jsbsim::xml::{Ctx, Quantity};
use crate::units::KGM2_PER_SLUGFT2;
use roxmltree::Node as X;
use std::f64::consts::PI;
use std::path::PathBuf;

/// A fixed-pitch JSBSim propeller (FGPropeller), SI.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Propeller {
    /// The `name` attribute of `<propeller>`.
    pub name: String,
    /// The file read.
    pub file: PathBuf,
    /// Diameter, m.
    pub diameter: f64,
    /// Polar moment of inertia of propeller and drive, kg·m² (JSBSim: at least 1e-6 slug·ft²).
    pub ixx: f64,
    /// Number of blades (informative).
    pub blades: u32,
    /// Engine rpm / propeller rpm (`<gearratio>`, default 1).
    pub gear_ratio: f64,
    /// Blade pitch, deg (fixed).
    pub pitch: f64,
    /// Scale on C_T (`<ct_factor>`, default 1).
    pub ct_factor: f64,
    /// Scale on C_P (`<cp_factor>`, default 1).
    pub cp_factor: f64,
    /// Rotation sense: +1 clockwise seen from behind, −1 counter-clockwise (`<sense>` of the
    /// aircraft's `<thruster>`).
    pub sense: f64,
    /// P-factor (`<p_factor>` of the aircraft's `<thruster>`, default 0); not applied.
    pub p_factor: f64,
    c_thrust: Table2,
    c_power: Table2,
    ct_mach: Option<Table2>,
    cp_mach: Option<Table2>,
}

impl Propeller {
    /// Reads `<propeller>` `node` (in `ctx`'s file) and the `<sense>`, `<p_factor>` of the
    /// aircraft's `<thruster>` element `thruster` (in `actx`'s file).
    pub(super) fn read(ctx: &Ctx, node: X, actx: &Ctx, thruster: X) -> Result<Propeller> {
        let length = |u: &str| to_si(Quantity::Length, u);
        let inertia = |u: &str| to_si(Quantity::Inertia, u);
        let diameter = opt_num(ctx, node, "diameter", "FT", &length)?
            .ok_or_else(|| ctx.err(node, "diameter", "a propeller needs a <diameter>"))?;
        let ixx = opt_num(ctx, node, "ixx", "SLUG*FT2", &inertia)?
            .ok_or_else(|| ctx.err(node, "ixx", "a propeller needs an <ixx>"))?;
        let min_pitch = opt_plain(ctx, node, "minpitch")?.unwrap_or(0.0);
        let max_pitch = opt_plain(ctx, node, "maxpitch")?.unwrap_or(0.0);
        if min_pitch != max_pitch {
            return Err(ctx.err(
                node,
                "maxpitch",
                format!("variable-pitch propellers (minpitch {min_pitch} ≠ maxpitch {max_pitch}) are not supported"),
            ));
        }
        let c_thrust = internal_table(ctx, node, "C_THRUST")?.ok_or_else(|| {
            ctx.err(
                node,
                "C_THRUST",
                "a propeller needs C_THRUST and C_POWER tables",
            )
        })?;
        let c_power = internal_table(ctx, node, "C_POWER")?.ok_or_else(|| {
            ctx.err(
                node,
                "C_POWER",
                "a propeller needs C_THRUST and C_POWER tables",
            )
        })?;
        let sense = match Ctx::child(thruster, "sense") {
            Some(s) => {
                if actx.number(s)? >= 0.0 {
                    1.0
                } else {
                    -1.0
                }
            }
            None => 1.0,
        };
        let p_factor = match Ctx::child(thruster, "p_factor") {
            Some(p) => {
                let v = actx.number(p)?;
                if v < 0.0 {
                    return Err(actx.err(p, "p_factor", "the P-factor must not be negative"));
                }
                v
            }
            None => 0.0,
        };
        Ok(Propeller {
            name: node.attribute("name").unwrap_or("").to_string(),
            file: ctx.path.clone(),
            diameter: diameter.max(0.001 * crate::units::M_PER_FT),
            ixx: ixx.max(1e-6 * KGM2_PER_SLUGFT2),
            blades: opt_plain(ctx, node, "numblades")?.unwrap_or(0.0) as u32,
            gear_ratio: opt_plain(ctx, node, "gearratio")?.unwrap_or(1.0).max(0.001),
            pitch: min_pitch,
            ct_factor: opt_plain(ctx, node, "ct_factor")?.unwrap_or(1.0),
            cp_factor: opt_plain(ctx, node, "cp_factor")?.unwrap_or(1.0),
            sense,
            p_factor,
            c_thrust,
            c_power,
            ct_mach: internal_table(ctx, node, "CT_MACH")?,
            cp_mach: internal_table(ctx, node, "CP_MACH")?,
        })
    }

    /// Helical tip Mach and advance ratio at propeller speed `rps` (rev/s).
    fn j_mtip(&self, input: &EngineInput, rps: f64) -> (f64, f64) {
        let d = self.diameter;
        let v = input.airspeed;
        let vtip = rps * d * PI;
        let mtip = (vtip * vtip + v * v).sqrt() / sound_speed(input.temperature);
        let j = if rps > 0.01 { v / (d * rps) } else { v / d };
        (j, mtip)
    }

    /// Power the propeller absorbs at `rpm` (propeller rev/min), W: C_P ρ n'³ D⁵.
    pub fn power_required(&self, input: &EngineInput, rpm: f64) -> f64 {
        let rps = rpm / 60.0;
        let (j, mtip) = self.j_mtip(input, rps);
        let mut cp = self.c_power.value(j, 0.0) * self.cp_factor;
        if let Some(t) = &self.cp_mach {
            cp *= t.value(mtip, 0.0);
        }
        let n = rps.max(0.01);
        cp * n * n * n * self.diameter.powi(5) * input.density
    }

    /// Thrust, reaction torque, induced velocity and d(rpm)/dt (rev/min/s) at propeller
    /// speed `rpm` (rev/min) with engine power `power` (W) delivered to the shaft.
    pub fn output(&self, input: &EngineInput, rpm: f64, power: f64) -> EngineOutput {
        let rps = rpm / 60.0;
        let rho = input.density;
        let d = self.diameter;
        let v = input.airspeed;
        let (j, mtip) = self.j_mtip(input, rps);
        let mut ct = self.c_thrust.value(j, 0.0) * self.ct_factor;
        if let Some(t) = &self.ct_mach {
            ct *= t.value(mtip, 0.0);
        }
        let thrust = ct * rps * rps * d.powi(4) * rho;
        let area = 0.25 * PI * d * d;
        let s = v * v.abs() + 2.0 * thrust / (rho * area);
        let induced_velocity = if s > 0.0 {
            0.5 * (-v + s.sqrt())
        } else {
            0.5 * (-v - (-s).sqrt())
        };
        let omega = 2.0 * PI * rps;
        let torque = -self.sense * power / omega.max(0.01);
        let available = power - self.power_required(input, rpm);
        let excess = if omega > 0.01 {
            available / omega
        } else {
            available
        };
        let mut held_rate = 60.0 * excess / self.ixx / (2.0 * PI);
        if rpm <= 0.0 && held_rate < 0.0 {
            held_rate = 0.0;
        }
        EngineOutput {
            thrust,
            torque,
            induced_velocity,
            held_rate,
        }
    }
}
