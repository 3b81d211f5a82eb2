//! `<piston_engine>`: JSBSim's FGPiston (FGPiston.cpp), the shaft power at a given engine rpm
//! with the manifold pressure at its steady value (the `<man-press-lag>` settled), running,
//! both magnetos on, no supercharger.
//!
//! With N the engine rpm, δ the throttle, μ the mixture lever, p and T ambient, p_t the pitot
//! total pressure (FGPiston::Calculate and its do* steps):
//!
//! - ram pressure p_ram = (p_t − p)·k_ram + p; mean piston speed c_m = N·stroke/360 (ft/s,
//!   stroke in inches);
//! - manifold pressure (doMAP): Z_e = c_peak/c_m, Z_t = (1 − δ)² Z_throttle,
//!   MAP = p_ram·Z_e/(Z_e + Z_airbox + Z_t), with Z_airbox = p_std Z_e,rated/MAP_max − Z_e,rated
//!   (unless given) and Z_throttle = (c_peak/c_m,idle)(p_std/MAP_min − 1) − Z_airbox,
//!   p_std = 101320.73 Pa;
//! - air flow (doAirFlow, Taylor, "The Internal Combustion Engine", eq. 6-10): r = p/MAP ≤ CR,
//!   η_v' = η_v((γ−1)/γ + (CR − r)/(γ(CR − 1))), γ = 1.3, ṁ_air = V_d (N/60)/2 · η_v' · MAP/(R T),
//!   R = 287.3 J/(kg K);
//! - fuel (doFuelFlow): φ = 1.3 μ · 101325/p, ṁ_fuel = ṁ_air φ/14.7;
//! - power (doEnginePower): P_i = ṁ_fuel[lb/h]/BSFC · η_mix(ṁ_fuel/ṁ_air) − P_friction (hp),
//!   FMEP = −(FMEP_dyn c_m[m/s] + FMEP_static), PMEP = (MAP − p) η_v,
//!   P = P_i + (PMEP + FMEP) V_d N/(cycles·22371) (hp), and P ≥ 0 when N ≤ 0.1.
//!
//! The engine runs above 0.8 × idle rpm with fuel; below, P_i = −P_friction and FMEP = 0
//! (no starter). BSFC defaults to FGPiston's estimate from the rated power when `<bsfc>` is
//! absent. JSBSim's own unit constants are kept where its equations carry them (22371,
//! 3386.38 Pa/inHg for `<minmp>`/`<maxmp>`, 2.2046 lb/kg); EGT, CHT, oil and fuel-flow outputs
//! are not computed (they do not feed back into the power). JSBSim stops a running engine when
//! P_i < 0.125 hp and restarts it the next step; that flicker is not modelled.

use super::propeller::Propeller;
use super::{internal_table, opt_num, opt_plain, pitot_total_pressure, EngineInput};
use crate::error::{Error, Result};
use crate::jsbsim::table::Table2;
use crate::jsbsim::units::to_si;
use crate::jsbsim::xml::{Ctx, Quantity};
use crate::units::{M_PER_FT, N_PER_LBF, PA_PER_PSF};
use roxmltree::Node as X;
use std::path::PathBuf;

/// Watts per horsepower as JSBSim converts engine power for the propeller (550 ft·lbf/s).
const W_PER_HP: f64 = 550.0 * M_PER_FT * N_PER_LBF;
/// JSBSim's inHg → Pa for manifold pressures (FGJSBBase::inhgtopa).
const PA_PER_INHG: f64 = 3386.38;
/// FGPiston's standard pressure for the intake impedances, Pa.
const STANDARD_PRESSURE: f64 = 101_320.73;
/// FGPiston's gas constant of air, J/(kg·K).
const R_AIR_PISTON: f64 = 287.3;
/// JSBSim's psf → Pa (FGJSBBase::psftopa = 47.88; the exact factor is 47.880259). FGPiston
/// works in these pascals: the ambient pressure is re-expressed in them so that FGPiston's
/// constants (101325, 101320.73 Pa, 3386.38 Pa/inHg) meet the same numbers as in JSBSim.
const JSBSIM_PA_PER_PA: f64 = 47.88 / PA_PER_PSF;
/// m³ per in³ (FGJSBBase::in3tom3).
const M3_PER_IN3: f64 = 0.0254 * 0.0254 * 0.0254;

/// A JSBSim piston engine (FGPiston), naturally aspirated.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Piston {
    /// The `name` attribute of `<piston_engine>`.
    pub name: String,
    /// The file read.
    pub file: PathBuf,
    /// Idle rpm (`<idlerpm>`, default 600).
    pub idle_rpm: f64,
    /// Rated rpm (`<maxrpm>`, default 2800).
    pub max_rpm: f64,
    /// Rated power, W (`<maxhp>`, default 200 hp).
    pub max_power: f64,
    /// Displacement, m³ (`<displacement>`, default 360 in³).
    pub displacement: f64,
    /// Strokes per cycle (`<cycles>`, default 4).
    pub cycles: f64,
    /// Minimum (idle) and maximum manifold pressure, Pa (`<minmp>`, `<maxmp>`: 6.5, 28.5 inHg;
    /// the maximum is capped at 29.9 inHg as in JSBSim).
    pub map_range: (f64, f64),
    /// Brake-specific fuel consumption, lb/(hp·h) (`<bsfc>`, or FGPiston's estimate).
    pub bsfc: f64,
    /// Volumetric efficiency (default 0.85).
    pub volumetric_efficiency: f64,
    /// Compression ratio (default 8.5).
    pub compression_ratio: f64,
    /// Stroke, m (default 4.375 in).
    pub stroke: f64,
    /// Static friction power, hp (default 1.5).
    pub static_friction_hp: f64,
    /// Ram-air factor (default 1).
    pub ram_air_factor: f64,
    /// Peak mean piston speed, ft/s (default 100).
    pub peak_piston_speed_fps: f64,
    /// Dynamic friction mean effective pressure, Pa per m/s of mean piston speed (18400).
    pub fmep_dynamic: f64,
    /// Static friction mean effective pressure, Pa (46500).
    pub fmep_static: f64,
    /// Intake impedance (`<air-intake-impedance-factor>` or FGPiston's estimate).
    pub z_airbox: f64,
    /// Throttle impedance constant (FGPiston's Z_throttle).
    pub z_throttle: f64,
    mixture_efficiency: Table2,
}

impl Piston {
    pub(super) fn read(ctx: &Ctx, node: X) -> Result<Piston> {
        if let Some(b) = Ctx::child(node, "numboostspeeds") {
            if ctx.number(b)? > 0.0 {
                return Err(ctx.err(
                    b,
                    "numboostspeeds",
                    "supercharged or turbocharged piston engines are not supported",
                ));
            }
        }
        let plain = |name: &str, default: f64| -> Result<f64> {
            Ok(opt_plain(ctx, node, name)?.unwrap_or(default))
        };
        let inhg = |u: &str| match u {
            "INHG" => Some(1.0),
            "PA" => Some(1.0 / 3386.0),
            "PSI" => Some(2.036_254_37),
            "ATM" => Some(29.924_689_9),
            _ => None,
        };
        let in3 = |u: &str| match u {
            "IN3" => Some(1.0),
            "CC" => Some(1.0 / 16.387_064),
            "LTR" => Some(61.023_744_1),
            _ => None,
        };
        let hp = |u: &str| match u {
            "HP" => Some(1.0),
            "WATTS" => Some(0.001_341_022),
            _ => None,
        };
        let inch = |u: &str| to_si(Quantity::Length, u).map(|f| f / 0.0254);
        let pa = |u: &str| match u {
            "PA" => Some(1.0),
            "INHG" => Some(3386.0),
            _ => None,
        };
        let min_mp = opt_num(ctx, node, "minmp", "INHG", &inhg)?.unwrap_or(6.5);
        let mut max_mp = opt_num(ctx, node, "maxmp", "INHG", &inhg)?.unwrap_or(28.5);
        let displacement_in3 = opt_num(ctx, node, "displacement", "IN3", &in3)?.unwrap_or(360.0);
        let max_hp = opt_num(ctx, node, "maxhp", "HP", &hp)?.unwrap_or(200.0);
        let friction = opt_num(ctx, node, "static-friction", "HP", &hp)?.unwrap_or(1.5);
        let cycles = plain("cycles", 4.0)?;
        let idle_rpm = plain("idlerpm", 600.0)?;
        let max_rpm = plain("maxrpm", 2800.0)?;
        let ve = plain("volumetric-efficiency", 0.85)?;
        let cr = plain("compression-ratio", 8.5)?;
        let stroke_in = opt_num(ctx, node, "stroke", "IN", &inch)?.unwrap_or(4.375);
        let z_airbox_given = plain("air-intake-impedance-factor", -999.0)?;
        let ram = plain("ram-air-factor", 1.0)?;
        let fmep_dyn = opt_num(ctx, node, "dynamic-fmep", "PA", &pa)?.unwrap_or(18_400.0);
        let fmep_static = opt_num(ctx, node, "static-fmep", "PA", &pa)?.unwrap_or(46_500.0);
        let peak = plain("peak-piston-speed", 100.0)?;
        let bsfc = match Ctx::child(node, "bsfc") {
            Some(b) => {
                let unit = b.attribute("unit").unwrap_or("LBS/HP*HR");
                if unit != "LBS/HP*HR" {
                    return Err(ctx.err(
                        b,
                        "bsfc",
                        format!("unit {unit:?} is not supported (LBS/HP*HR)"),
                    ));
                }
                Some(ctx.number(b)?)
            }
            None => None,
        };
        for (name, v) in [
            ("idlerpm", idle_rpm),
            ("maxrpm", max_rpm),
            ("cycles", cycles),
            ("minmp", min_mp),
            ("maxmp", max_mp),
            ("stroke", stroke_in),
            ("displacement", displacement_in3),
        ] {
            if v <= 0.0 {
                let el = Ctx::child(node, name).unwrap_or(node);
                return Err(ctx.err(el, name, format!("must be positive, found {v}")));
            }
        }
        if cr <= 1.0 {
            let el = Ctx::child(node, "compression-ratio").unwrap_or(node);
            return Err(ctx.err(el, "compression-ratio", "must exceed 1"));
        }
        let displacement = displacement_in3 * M3_PER_IN3;
        let rated_mps = max_rpm * stroke_in / 360.0;
        let bsfc = match bsfc {
            Some(b) => b,
            None => {
                // FGPiston's estimate, FGPiston.cpp (constructor).
                let pmep = (29.92 - max_mp) * PA_PER_INHG * ve;
                let fmep = fmep_dyn * rated_mps * M_PER_FT + fmep_static;
                let hp_loss = (pmep + fmep) * displacement * max_rpm / (cycles * 22371.0);
                (1.1 * displacement_in3 * max_rpm * ve * (max_mp / 29.92))
                    / (9411.0 * (max_hp + hp_loss - friction))
            }
        };
        if bsfc <= 0.0 {
            return Err(ctx.err(node, "bsfc", format!("must be positive, found {bsfc}")));
        }
        if max_mp > 29.9 {
            max_mp = 29.9;
        }
        let min_map = min_mp * PA_PER_INHG;
        let max_map = max_mp * PA_PER_INHG;
        let z_airbox = if z_airbox_given < 0.0 {
            let ze = peak / rated_mps;
            STANDARD_PRESSURE * ze / max_map - ze
        } else {
            z_airbox_given
        };
        let z_throttle = (peak / (idle_rpm * stroke_in / 360.0))
            * (STANDARD_PRESSURE / min_map - 1.0)
            - z_airbox;
        let mixture_efficiency = match internal_table(ctx, node, "MIXTURE")? {
            Some(t) => t,
            None => default_mixture_table(),
        };
        Ok(Piston {
            name: node.attribute("name").unwrap_or("").to_string(),
            file: ctx.path.clone(),
            idle_rpm,
            max_rpm,
            max_power: max_hp * W_PER_HP,
            displacement,
            cycles,
            map_range: (min_map, max_map),
            bsfc,
            volumetric_efficiency: ve,
            compression_ratio: cr,
            stroke: stroke_in * 0.0254,
            static_friction_hp: friction,
            ram_air_factor: ram,
            peak_piston_speed_fps: peak,
            fmep_dynamic: fmep_dyn,
            fmep_static,
            z_airbox,
            z_throttle,
            mixture_efficiency,
        })
    }

    /// Steady manifold pressure (Pa) at `input` and engine rpm `rpm` (doMAP, lag settled).
    pub fn manifold_pressure(&self, input: &EngineInput, rpm: f64) -> f64 {
        self.map_jsbsim(input, rpm) / JSBSIM_PA_PER_PA
    }

    /// Manifold pressure in JSBSim's pascals (see [`JSBSIM_PA_PER_PA`]).
    fn map_jsbsim(&self, input: &EngineInput, rpm: f64) -> f64 {
        let p = input.pressure * JSBSIM_PA_PER_PA;
        let p_ram = (pitot_total_pressure(input.mach, p) - p) * self.ram_air_factor + p;
        let mps = rpm * (self.stroke / 0.0254) / 360.0;
        let zt = (1.0 - input.throttle).powi(2) * self.z_throttle;
        let ze = if mps > 0.0 {
            self.peak_piston_speed_fps / mps
        } else {
            999_999.0
        };
        p_ram * ze / (ze + self.z_airbox + zt)
    }

    /// Shaft power (W) at `input` and engine rpm `rpm`; the equations are in the module
    /// documentation. Allocation-free.
    pub fn power(&self, input: &EngineInput, rpm: f64) -> f64 {
        let p = input.pressure * JSBSIM_PA_PER_PA;
        let t = input.temperature;
        let map = self.map_jsbsim(input, rpm);
        let mps_fps = rpm * (self.stroke / 0.0254) / 360.0;
        let pmep = (map - p) * self.volumetric_efficiency;
        // doAirFlow.
        let gamma = 1.3;
        let cr = self.compression_ratio;
        let mratio = if map < 1.0 { cr } else { (p / map).min(cr) };
        let ve = (gamma - 1.0) / gamma + (cr - mratio) / (gamma * (cr - 1.0));
        let swept = self.displacement * (rpm / 60.0) / 2.0;
        let m_dot_air = swept * self.volumetric_efficiency * ve * map / (R_AIR_PISTON * t);
        // doFuelFlow.
        let equivalence = 1.3 * input.mixture * 101_325.0 / p;
        let m_dot_fuel = m_dot_air * equivalence / 14.7;
        let fuel_pph = m_dot_fuel * 2.2046 * 3600.0;
        // doEngineStartup: spark (magnetos both) and fuel flow, above 0.8 × idle.
        let running = fuel_pph > 0.0 && rpm > 0.8 * self.idle_rpm;
        let (indicated_hp, fmep) = if running {
            let me = self.mixture_efficiency.value(m_dot_fuel / m_dot_air, 0.0);
            let fmep = -self.fmep_dynamic * mps_fps * M_PER_FT - self.fmep_static;
            (fuel_pph / self.bsfc * me - self.static_friction_hp, fmep)
        } else {
            (-self.static_friction_hp, 0.0)
        };
        let pumping_hp = (pmep + fmep) * self.displacement * rpm / (self.cycles * 22371.0);
        let power = (indicated_hp + pumping_hp) * W_PER_HP;
        if rpm <= 0.1 {
            power.max(0.0)
        } else {
            power
        }
    }
}

/// FGPiston's default mixture-efficiency correlation: fuel/air ratio → efficiency.
fn default_mixture_table() -> Table2 {
    let pts = [
        (0.05000, 0.00000),
        (0.05137, 0.00862),
        (0.05179, 0.21552),
        (0.05430, 0.48276),
        (0.05842, 0.70690),
        (0.06312, 0.83621),
        (0.06942, 0.93103),
        (0.07786, 1.00000),
        (0.08845, 1.00000),
        (0.09270, 0.98276),
        (0.10120, 0.93103),
        (0.11455, 0.72414),
        (0.12158, 0.45690),
        (0.12435, 0.23276),
        (0.12500, 0.00000),
    ];
    Table2 {
        rows: pts.iter().map(|p| p.0).collect(),
        cols: vec![0.0],
        data: pts.iter().map(|p| p.1).collect(),
    }
}

/// Steady propeller rpm: the highest rpm in 0 … 3 × rated where the excess power
/// P_engine(N·gear) − P_required(N) changes sign from positive to negative (a stable
/// equilibrium of FGPropeller's rpm equation), by a 600-point scan and bisection to
/// 1e-12 relative.
pub(super) fn steady_rpm(engine: &Piston, prop: &Propeller, input: &EngineInput) -> Result<f64> {
    let g = prop.gear_ratio;
    let excess = |rpm: f64| engine.power(input, rpm * g) - prop.power_required(input, rpm);
    let hi = 3.0 * engine.max_rpm / g;
    let n = 600;
    let mut bracket = None;
    let mut prev = (hi, excess(hi));
    for k in (0..n).rev() {
        let rpm = hi * k as f64 / n as f64;
        let f = excess(rpm);
        if f > 0.0 && prev.1 <= 0.0 {
            bracket = Some(((rpm, f), prev));
            break;
        }
        prev = (rpm, f);
    }
    let Some(((mut a, _), (mut b, _))) = bracket else {
        return Err(Error::numerical(
            "steady propeller rpm",
            format!(
                "{}: the engine's power never exceeds the propeller's between 0 and {hi:.0} rpm at this operating point",
                engine.name
            ),
        ));
    };
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if excess(m) > 0.0 {
            a = m;
        } else {
            b = m;
        }
        if b - a <= 1e-12 * b {
            break;
        }
    }
    Ok(0.5 * (a + b))
}
