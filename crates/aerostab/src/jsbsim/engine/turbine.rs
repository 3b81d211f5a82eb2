//! `<turbine_engine>`: JSBSim's FGTurbine in its "Run" phase, steady state, with the spool
//! speed N2 as the held state.
//!
//! Thrust (FGTurbine::Run, FGTurbine.cpp), with T_mil the `<milthrust>`, T_max the
//! `<maxthrust>`, the tables f_idle = IdleThrust(M, h_ρ), f_mil = MilThrust(M, h_ρ),
//! f_aug = AugThrust(M, h_ρ) of Mach and density altitude:
//!
//! - T_idle = T_mil·f_idle, ΔT_mil = (T_mil − T_idle)·f_mil;
//! - N2norm = (N2 − N2_idle)/(N2_max − N2_idle), T = T_idle + ΔT_mil·N2norm²;
//! - not augmenting: T ← T·(1 − bleed);
//! - `<augmethod>` 1 (`<augmented>` 1): augmenting when throttle > 0.99 and N2 > 97 %, then
//!   T = T_max·f_aug;
//! - `<augmethod>` 2: throttle δ > 1 commands the afterburner a = δ − 1 (FGTurbine::Calculate
//!   splits it off), T ← T + (T_max·f_aug − T)·min(a, 1);
//! - `<augmethod>` 0 (augmentation switched by a property) is not modelled: no afterburner.
//!
//! N2 seeks N2_idle + δ·(N2_max − N2_idle) at a constant rate (FGTurbine::Seek): up at
//! FGSpoolUp's r = k·90/(BPR + 3)/(1 + 3(1 − n)³ + (1 − σ)), n = min(1, N2norm + 0.1), σ the
//! density ratio, k = 1 spooling up and 3 down (or the file's `N2SpoolUp`/`N2SpoolDown`
//! functions). Water injection is not modelled (off unless commanded by a property).

use super::{named_function, opt_num, opt_plain, EngineFn, EngineInput, EngineOutput};
use crate::error::Result;
use crate::jsbsim::xml::Ctx;
use crate::units::N_PER_LBF;
use roxmltree::Node as X;
use std::path::PathBuf;

/// A JSBSim turbine engine (FGTurbine), SI (thrust in N, spool speeds in %).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Turbine {
    /// The `name` attribute of `<turbine_engine>`.
    pub name: String,
    /// The file read.
    pub file: PathBuf,
    /// Maximum unaugmented static sea-level thrust `<milthrust>`, N (JSBSim default 10000 lbf).
    pub mil_thrust: f64,
    /// Maximum augmented thrust `<maxthrust>`, N (default 10000 lbf).
    pub max_thrust: f64,
    /// Bypass ratio (sets the spool rates).
    pub bypass_ratio: f64,
    /// Bleed fraction of thrust lost when not augmenting.
    pub bleed: f64,
    /// N1 at idle, % (default 30).
    pub idle_n1: f64,
    /// N2 at idle, % (default 60).
    pub idle_n2: f64,
    /// Maximum N1, % (default 100).
    pub max_n1: f64,
    /// Maximum N2, % (default 100).
    pub max_n2: f64,
    /// An afterburner is installed (`<augmented>` 1).
    pub augmented: bool,
    /// How it is commanded (`<augmethod>`: 0 property, 1 full throttle, 2 throttle above 1).
    pub aug_method: i32,
    idle_fn: EngineFn,
    mil_fn: EngineFn,
    aug_fn: Option<EngineFn>,
    spool_up: Spool,
    spool_down: Spool,
}

#[derive(Debug, Clone, serde::Serialize)]
enum Spool {
    /// FGSpoolUp with its inverse spool time `delay` = k·90/(BPR + 3), %/s.
    Default {
        delay: f64,
    },
    Function(EngineFn),
}

impl Turbine {
    pub(super) fn read(ctx: &Ctx, node: X) -> Result<Turbine> {
        // Thrust: JSBSim's FindElementValueAsNumberConvertTo(..., "LBS"), N → lbf by 0.22482.
        let lbs = |u: &str| match u {
            "LBS" | "" => Some(1.0),
            "N" => Some(0.22482),
            _ => None,
        };
        let num = |name: &str, default: f64| -> Result<f64> {
            Ok(opt_plain(ctx, node, name)?.unwrap_or(default))
        };
        let mil_lbs = opt_num(ctx, node, "milthrust", "LBS", &lbs)?.unwrap_or(10_000.0);
        let max_lbs = opt_num(ctx, node, "maxthrust", "LBS", &lbs)?.unwrap_or(10_000.0);
        let bypass_ratio = num("bypassratio", 0.0)?;
        let augmented = num("augmented", 0.0)? as i32 == 1;
        let aug_method = num("augmethod", 0.0)? as i32;
        let func = |name: &str| -> Result<Option<EngineFn>> {
            named_function(node, name)
                .map(|f| EngineFn::compile(ctx, f))
                .transpose()
        };
        let req = |name: &str| -> Result<EngineFn> {
            func(name)?.ok_or_else(|| {
                ctx.err(
                    node,
                    name,
                    format!("a turbine needs a <function name=\"{name}\"> (JSBSim requires it)"),
                )
            })
        };
        let aug_fn = func("AugThrust")?;
        if augmented && aug_method == 1 && aug_fn.is_none() {
            return Err(ctx.err(
                node,
                "AugThrust",
                "an augmented turbine (augmethod 1) needs a <function name=\"AugThrust\">",
            ));
        }
        let spool = |name: &str, k: f64| -> Result<Spool> {
            Ok(match func(name)? {
                Some(f) => Spool::Function(f),
                None => Spool::Default {
                    delay: k * 90.0 / (bypass_ratio + 3.0),
                },
            })
        };
        Ok(Turbine {
            name: node.attribute("name").unwrap_or("").to_string(),
            file: ctx.path.clone(),
            mil_thrust: mil_lbs * N_PER_LBF,
            max_thrust: max_lbs * N_PER_LBF,
            bypass_ratio,
            bleed: num("bleed", 0.0)?,
            idle_n1: num("idlen1", 30.0)?,
            idle_n2: num("idlen2", 60.0)?,
            max_n1: num("maxn1", 100.0)?,
            max_n2: num("maxn2", 100.0)?,
            augmented,
            aug_method,
            idle_fn: req("IdleThrust")?,
            mil_fn: req("MilThrust")?,
            aug_fn,
            spool_up: spool("N2SpoolUp", 1.0)?,
            spool_down: spool("N2SpoolDown", 3.0)?,
        })
    }

    /// Throttle split as FGTurbine::Calculate: (core throttle ≤ 1, afterburner command ≥ 0).
    fn split(throttle: f64) -> (f64, f64) {
        if throttle > 1.0 {
            (1.0, throttle - 1.0)
        } else {
            (throttle, 0.0)
        }
    }

    /// Steady N2 (%) at `input`: N2_idle + δ·(N2_max − N2_idle) (FGTurbine::Run's Seek target).
    pub fn steady_n2(&self, input: &EngineInput) -> f64 {
        let (t, _) = Self::split(input.throttle);
        self.idle_n2 + t * (self.max_n2 - self.idle_n2)
    }

    /// Steady N1 (%) at `input`: N1_idle + δ·(N1_max − N1_idle) (FGTurbine::Run).
    pub fn steady_n1(&self, input: &EngineInput) -> f64 {
        let (t, _) = Self::split(input.throttle);
        self.idle_n1 + t * (self.max_n1 - self.idle_n1)
    }

    /// Thrust (N) and dN2/dt (%/s) at `input` with spool speed `n2` (%); see the module
    /// documentation for the equations.
    pub(super) fn output(&self, input: &EngineInput, n2: f64) -> EngineOutput {
        let (t, aug_cmd) = Self::split(input.throttle);
        let n2_factor = self.max_n2 - self.idle_n2;
        let idle = self.mil_thrust * self.idle_fn.eval(input);
        let mil = (self.mil_thrust - idle) * self.mil_fn.eval(input);
        let n2norm = (n2 - self.idle_n2) / n2_factor;
        let mut thrust = idle + mil * n2norm * n2norm;
        let augmenting = match self.aug_method {
            1 => t > 0.99 && n2 > 97.0,
            2 => aug_cmd > 0.0 && self.aug_fn.is_some(),
            _ => false,
        };
        if !augmenting {
            thrust *= 1.0 - self.bleed;
        }
        if let (true, Some(f)) = (augmenting, &self.aug_fn) {
            let t_max = self.max_thrust * f.eval(input);
            if self.aug_method == 1 && self.augmented {
                thrust = t_max;
            } else if self.aug_method == 2 {
                thrust += (t_max - thrust) * aug_cmd.min(1.0);
            }
        }
        let target = self.idle_n2 + t * n2_factor;
        let held_rate = if n2 < target {
            self.spool_rate(&self.spool_up, input, n2norm)
        } else if n2 > target {
            -self.spool_rate(&self.spool_down, input, n2norm)
        } else {
            0.0
        };
        EngineOutput {
            thrust,
            torque: 0.0,
            induced_velocity: 0.0,
            held_rate,
        }
    }

    /// FGSpoolUp::GetValue (%/s), or the file's spool function.
    fn spool_rate(&self, s: &Spool, input: &EngineInput, n2norm: f64) -> f64 {
        match s {
            Spool::Default { delay } => {
                let n = (n2norm + 0.1).min(1.0);
                let sigma = input.density / super::sl_density();
                delay / (1.0 + 3.0 * (1.0 - n).powi(3) + (1.0 - sigma))
            }
            Spool::Function(f) => f.eval(input),
        }
    }
}
