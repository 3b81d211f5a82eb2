//! `<aerodynamics>`: the six axes as sums of compiled functions, evaluated at an [`AirState`]
//! with given inputs into body-axis forces, moments about the CG and coefficients — as
//! JSBSim's FGAerodynamics::Run does:
//!
//! - force axes DRAG/SIDE/LIFT (wind axes: F_w = (−D, Y, −L), F_b = T_w→b F_w with the
//!   standard α–β rotation), X/Y/Z (body) or AXIAL/SIDE/NORMAL (F_b = (−A, Y, −N));
//! - moment axes ROLL/PITCH/YAW (body axes, about the aerodynamic reference point), then
//!   transferred to the CG: M_cg = M + r_rp × F_b with r_rp the AERORP from the CG in body
//!   axes;
//! - `aero/cl-squared` is CL² of the current state (JSBSim uses the value of the previous
//!   step, i.e. the same value once the state is steady): the LIFT axis is evaluated first.
//! - `aero/stall-hyst-norm` is 1 when α exceeds the `<hysteresis_limits>` maximum, else 0
//!   (JSBSim's hysteresis approached from the unstalled side); `aero/stall-warn-norm` is
//!   JSBSim's 10 (α/α_max − 0.85) above 0.85 α_max of `<alphalimits>`.
//!
//! Coefficients: CX = F_x/(q̄S), CY, CZ likewise; Cl = L/(q̄Sb), Cm = M/(q̄Sc̄),
//! Cn = N/(q̄Sb) about the CG; CL, CD, CY_w the wind-axis lift, drag and side force over q̄S.

use super::compile::InputInfo;
use super::expr::{Env, Node};
use super::properties::{Form, Var, N_VARS};
use crate::error::{Error, Result};
use crate::units::{M_PER_FT, N_PER_LBF, PA_PER_PSF};

/// The flight state the aerodynamics is evaluated at (SI, radians). No wind: air-relative
/// rates equal body rates.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AirState {
    /// True airspeed V, m/s (> 0).
    pub airspeed: f64,
    /// Angle of attack α = atan2(w, u), rad.
    pub alpha: f64,
    /// Sideslip β = asin(v / V), rad.
    pub beta: f64,
    /// α̇, rad/s.
    pub alpha_dot: f64,
    /// β̇, rad/s.
    pub beta_dot: f64,
    /// Body roll rate p, rad/s.
    pub p: f64,
    /// Body pitch rate q, rad/s.
    pub q: f64,
    /// Body yaw rate r, rad/s.
    pub r: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure q̄ = ½ρV², Pa.
    pub dynamic_pressure: f64,
    /// Height of the wing above ground divided by the span (JSBSim `aero/h_b-mac-ft`);
    /// [`OUT_OF_GROUND_EFFECT`] by default.
    pub height_over_span: f64,
}

/// Default height/span: far out of ground effect (JSBSim ground-effect tables end near 1.1).
pub const OUT_OF_GROUND_EFFECT: f64 = 100.0;

impl AirState {
    /// State at ISA geopotential altitude `altitude` (m), airspeed `airspeed` (m/s), α and β
    /// (rad); rates zero, out of ground effect. Mach and q̄ from [`crate::atmosphere::isa`].
    pub fn at_isa_altitude(altitude: f64, airspeed: f64, alpha: f64, beta: f64) -> Result<Self> {
        let atm = crate::atmosphere::isa(altitude)?;
        Ok(AirState {
            airspeed,
            alpha,
            beta,
            alpha_dot: 0.0,
            beta_dot: 0.0,
            p: 0.0,
            q: 0.0,
            r: 0.0,
            mach: atm.mach_from_speed(airspeed),
            dynamic_pressure: atm.dynamic_pressure(airspeed),
            height_over_span: OUT_OF_GROUND_EFFECT,
        })
    }

    fn validate(&self) -> Result<()> {
        let fields = [
            ("airspeed", self.airspeed),
            ("alpha", self.alpha),
            ("beta", self.beta),
            ("alpha_dot", self.alpha_dot),
            ("beta_dot", self.beta_dot),
            ("p", self.p),
            ("q", self.q),
            ("r", self.r),
            ("mach", self.mach),
            ("dynamic_pressure", self.dynamic_pressure),
            ("height_over_span", self.height_over_span),
        ];
        for (k, v) in fields {
            if !v.is_finite() {
                return Err(Error::invalid(k, format!("{v} is not a finite number")));
            }
        }
        if self.airspeed <= 0.0 || self.dynamic_pressure <= 0.0 {
            return Err(Error::invalid(
                "airspeed",
                "airspeed and dynamic pressure must be positive (the rate terms divide by V)",
            ));
        }
        Ok(())
    }
}

/// Which axes the force functions are written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum ForceFrame {
    /// DRAG, SIDE, LIFT (wind axes).
    LiftDrag,
    /// X, Y, Z (body axes).
    Body,
    /// AXIAL, SIDE, NORMAL (body axes, X and Z reversed).
    AxialNormal,
}

/// One named function of the aerodynamics.
#[derive(Debug, Clone, serde::Serialize)]
pub struct FunctionInfo {
    /// Property name (e.g. `aero/coefficient/CLalpha`).
    pub name: String,
    /// The axis it is summed into (`DRAG`, …, `YAW`), or `None` for a helper function.
    pub axis: Option<String>,
    /// Line in the file.
    pub line: usize,
}

/// Forces, moments and coefficients at one state.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AeroResult {
    /// Aerodynamic force, body axes (x fwd, y right, z down), N.
    pub force: [f64; 3],
    /// Aerodynamic moment about the CG, body axes (L, M, N), N·m.
    pub moment: [f64; 3],
    /// Non-dimensional coefficients (see module docs).
    pub coefficients: Coefficients,
}

/// Aerodynamic coefficients, body axes about the CG, plus wind-axis lift, drag, side force.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Coefficients {
    /// CX = F_x / (q̄ S).
    pub cx: f64,
    /// CY = F_y / (q̄ S).
    pub cy: f64,
    /// CZ = F_z / (q̄ S).
    pub cz: f64,
    /// Rolling moment Cl = L / (q̄ S b).
    pub cl: f64,
    /// Pitching moment Cm = M / (q̄ S c̄).
    pub cm: f64,
    /// Yawing moment Cn = N / (q̄ S b).
    pub cn: f64,
    /// Lift coefficient CL (wind axes, positive up).
    pub c_lift: f64,
    /// Drag coefficient CD (wind axes, positive aft).
    pub c_drag: f64,
    /// Wind-axis side-force coefficient.
    pub c_side: f64,
}

/// The compiled aerodynamics of a JSBSim model.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Aerodynamics {
    /// Frame of the force axes.
    pub frame: ForceFrame,
    /// Named functions (helpers and axis terms), in file order.
    pub functions: Vec<FunctionInfo>,
    /// The compiled expression of each function (same order as `functions`).
    #[serde(rename = "expressions")]
    pub(crate) nodes: Vec<Node>,
    /// Function indices summed into each axis: forces (native order: DRAG/X/AXIAL, SIDE/Y,
    /// LIFT/Z/NORMAL) then moments (ROLL, PITCH, YAW).
    pub axes: [Vec<usize>; 6],
    /// The inputs (controls, gear, FCS outputs) the functions read.
    pub inputs: Vec<InputInfo>,
    /// `<alphalimits>` max (rad), 0 when absent.
    pub alpha_cl_max: f64,
    /// `<hysteresis_limits>` (min, max) in rad, when given.
    pub hysteresis: Option<(f64, f64)>,
    /// Wing incidence, rad (for `aero/alpha-wing-rad`).
    pub(crate) wing_incidence: f64,
    /// S (ft²), b (ft), c̄ (ft) as JSBSim uses them.
    pub(crate) ref_ft: [f64; 3],
    /// AERORP from the CG, body axes, ft.
    pub(crate) rp_ft: [f64; 3],
}

/// The ranges of the table breakpoints of the aerodynamics, by the flight variable a table
/// is indexed with (rad, Mach): beyond the widest, every table is clamped at its edge
/// (FGTable), i.e. the data has ended. `None` for a variable no table is indexed by.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct DataRanges {
    /// Angle of attack, rad (tables keyed by `aero/alpha-rad`, `-deg`, `aero/alpha-wing-*`).
    pub alpha: Option<(f64, f64)>,
    /// Sideslip, rad (`aero/beta-*`; `aero/mag-beta-*` as ±).
    pub beta: Option<(f64, f64)>,
    /// Mach number (`velocities/mach`).
    pub mach: Option<(f64, f64)>,
}

impl Aerodynamics {
    /// Index and form of input `name` (canonical name or one of its aliases).
    pub fn input_index(&self, name: &str) -> Option<(usize, Form)> {
        let (canon, form) = super::properties::canonical_input(name);
        self.inputs
            .iter()
            .position(|i| i.name == canon)
            .map(|k| (k, form))
    }

    /// The breakpoint ranges of the tables, by flight variable ([`DataRanges`]).
    pub fn data_ranges(&self) -> DataRanges {
        use super::expr::Node;
        let mut r = DataRanges::default();
        let widen = |slot: &mut Option<(f64, f64)>, lo: f64, hi: f64| {
            *slot = Some(match *slot {
                Some((a, b)) => (a.min(lo), b.max(hi)),
                None => (lo, hi),
            });
        };
        for n in &self.nodes {
            n.visit(&mut |node| {
                if let Node::Table(t, keys) = node {
                    for (k, (lo, hi)) in keys.iter().zip(t.ranges()) {
                        let Node::Var(v) = k else { continue };
                        let d = std::f64::consts::PI / 180.0;
                        match v {
                            Var::AlphaRad | Var::AlphaWingRad => widen(&mut r.alpha, lo, hi),
                            Var::AlphaDeg | Var::AlphaWingDeg => {
                                widen(&mut r.alpha, lo * d, hi * d)
                            }
                            Var::BetaRad => widen(&mut r.beta, lo, hi),
                            Var::BetaDeg => widen(&mut r.beta, lo * d, hi * d),
                            Var::MagBetaRad => widen(&mut r.beta, -hi, hi),
                            Var::MagBetaDeg => widen(&mut r.beta, -hi * d, hi * d),
                            Var::Mach => widen(&mut r.mach, lo, hi),
                            _ => {}
                        }
                    }
                }
            });
        }
        r
    }

    /// Input values at their defaults (0 — surfaces neutral, flaps and gear up — except the
    /// properties the file declares with a `value`).
    pub fn default_inputs(&self) -> Vec<f64> {
        self.inputs.iter().map(|i| i.default).collect()
    }

    /// Sets input `name` in `inputs` to `value`, in the unit of the name (`-pos-deg` in
    /// degrees, `-pos-rad` in radians, `-norm` normalised). Unknown names (the model does not
    /// read them) and `mag-` names (derived) are errors.
    pub fn set_input(&self, inputs: &mut [f64], name: &str, value: f64) -> Result<()> {
        let (k, form) = self.input_index(name).ok_or_else(|| {
            Error::invalid(
                "input",
                format!(
                    "{name:?} is not read by this model's aerodynamics; it reads: {}",
                    self.inputs
                        .iter()
                        .map(|i| i.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            )
        })?;
        if !value.is_finite() {
            return Err(Error::invalid(name, format!("{value} is not finite")));
        }
        let slot = inputs
            .get_mut(k)
            .ok_or_else(|| Error::invalid("inputs", "input vector of the wrong length"))?;
        *slot = match form {
            Form::Raw => value,
            Form::Deg => value.to_radians(),
            Form::Abs => {
                return Err(Error::invalid(
                    name,
                    "a magnitude property is derived; set the signed position instead",
                ))
            }
        };
        Ok(())
    }

    fn vars(&self, s: &AirState) -> [f64; N_VARS] {
        let mut v = [0.0; N_VARS];
        let vt = s.airspeed / M_PER_FT;
        let qbar = s.dynamic_pressure / PA_PER_PSF;
        let [area, span, chord] = self.ref_ft;
        let set = |v: &mut [f64; N_VARS], k: Var, x: f64| v[k as usize] = x;
        set(&mut v, Var::AlphaRad, s.alpha);
        set(&mut v, Var::AlphaDeg, s.alpha.to_degrees());
        set(&mut v, Var::BetaRad, s.beta);
        set(&mut v, Var::BetaDeg, s.beta.to_degrees());
        set(&mut v, Var::MagBetaRad, s.beta.abs());
        set(&mut v, Var::MagBetaDeg, s.beta.abs().to_degrees());
        set(&mut v, Var::AlphaDotRadSec, s.alpha_dot);
        set(&mut v, Var::AlphaDotDegSec, s.alpha_dot.to_degrees());
        set(&mut v, Var::BetaDotRadSec, s.beta_dot);
        set(&mut v, Var::BetaDotDegSec, s.beta_dot.to_degrees());
        set(&mut v, Var::QbarPsf, qbar);
        set(&mut v, Var::QbarArea, qbar * area);
        set(&mut v, Var::Bi2Vel, span / (2.0 * vt));
        set(&mut v, Var::Ci2Vel, chord / (2.0 * vt));
        set(&mut v, Var::Mach, s.mach);
        set(&mut v, Var::VtFps, vt);
        set(&mut v, Var::PRadSec, s.p);
        set(&mut v, Var::QRadSec, s.q);
        set(&mut v, Var::RRadSec, s.r);
        set(&mut v, Var::UFps, vt * s.alpha.cos() * s.beta.cos());
        set(&mut v, Var::VFps, vt * s.beta.sin());
        set(&mut v, Var::WFps, vt * s.alpha.sin() * s.beta.cos());
        set(&mut v, Var::AlphaWingRad, s.alpha + self.wing_incidence);
        set(
            &mut v,
            Var::AlphaWingDeg,
            (s.alpha + self.wing_incidence).to_degrees(),
        );
        set(&mut v, Var::RhoSlugFt3, 2.0 * qbar / (vt * vt));
        set(&mut v, Var::HOverBMac, s.height_over_span);
        set(&mut v, Var::HOverBCg, s.height_over_span);
        if let Some((_, hmax)) = self.hysteresis {
            set(
                &mut v,
                Var::StallHyst,
                if s.alpha > hmax { 1.0 } else { 0.0 },
            );
        }
        if self.alpha_cl_max != 0.0 && s.alpha > 0.85 * self.alpha_cl_max {
            set(
                &mut v,
                Var::ImpendingStall,
                10.0 * (s.alpha / self.alpha_cl_max - 0.85),
            );
        }
        v
    }

    fn axis_sum(&self, axis: usize, env: &Env) -> Result<f64> {
        let mut sum = 0.0;
        for &f in &self.axes[axis] {
            let x = self.nodes[f].eval(env);
            if !x.is_finite() {
                return Err(Error::numerical(
                    "JSBSim aerodynamics",
                    format!(
                        "function {} (line {}) evaluated to {x}",
                        self.functions[f].name, self.functions[f].line
                    ),
                ));
            }
            sum += x;
        }
        Ok(sum)
    }

    /// Forces, moments about the CG and coefficients at state `s` with `inputs`
    /// (see [`Aerodynamics::default_inputs`], [`Aerodynamics::set_input`]).
    pub fn evaluate(&self, s: &AirState, inputs: &[f64]) -> Result<AeroResult> {
        s.validate()?;
        if inputs.len() != self.inputs.len() {
            return Err(Error::invalid(
                "inputs",
                format!(
                    "expected {} values, got {}",
                    self.inputs.len(),
                    inputs.len()
                ),
            ));
        }
        let mut vars = self.vars(s);
        let qs = vars[Var::QbarArea as usize];
        let (ca, sa, cb, sb) = (s.alpha.cos(), s.alpha.sin(), s.beta.cos(), s.beta.sin());
        // Body from wind: columns are the wind axes expressed in body axes.
        let w2b = |f: [f64; 3]| -> [f64; 3] {
            [
                ca * cb * f[0] - ca * sb * f[1] - sa * f[2],
                sb * f[0] + cb * f[1],
                sa * cb * f[0] - sa * sb * f[1] + ca * f[2],
            ]
        };
        let b2w = |f: [f64; 3]| -> [f64; 3] {
            [
                ca * cb * f[0] + sb * f[1] + sa * cb * f[2],
                -ca * sb * f[0] + cb * f[1] - sa * sb * f[2],
                -sa * f[0] + ca * f[2],
            ]
        };
        let (fb, fw) = match self.frame {
            ForceFrame::LiftDrag => {
                let lift = {
                    let env = Env {
                        vars: &vars,
                        inputs,
                        funcs: &self.nodes,
                    };
                    self.axis_sum(2, &env)?
                };
                vars[Var::ClSquared as usize] = (lift / qs).powi(2);
                let env = Env {
                    vars: &vars,
                    inputs,
                    funcs: &self.nodes,
                };
                let drag = self.axis_sum(0, &env)?;
                let side = self.axis_sum(1, &env)?;
                let fw = [-drag, side, -lift];
                (w2b(fw), fw)
            }
            ForceFrame::Body | ForceFrame::AxialNormal => {
                let env = Env {
                    vars: &vars,
                    inputs,
                    funcs: &self.nodes,
                };
                let mut f = [
                    self.axis_sum(0, &env)?,
                    self.axis_sum(1, &env)?,
                    self.axis_sum(2, &env)?,
                ];
                if self.frame == ForceFrame::AxialNormal {
                    f[0] = -f[0];
                    f[2] = -f[2];
                }
                (f, b2w(f))
            }
        };
        let env = Env {
            vars: &vars,
            inputs,
            funcs: &self.nodes,
        };
        let r = self.rp_ft;
        let mut m = [
            self.axis_sum(3, &env)?,
            self.axis_sum(4, &env)?,
            self.axis_sum(5, &env)?,
        ];
        m[0] += r[1] * fb[2] - r[2] * fb[1];
        m[1] += r[2] * fb[0] - r[0] * fb[2];
        m[2] += r[0] * fb[1] - r[1] * fb[0];
        let [_, span, chord] = self.ref_ft;
        let coefficients = Coefficients {
            cx: fb[0] / qs,
            cy: fb[1] / qs,
            cz: fb[2] / qs,
            cl: m[0] / (qs * span),
            cm: m[1] / (qs * chord),
            cn: m[2] / (qs * span),
            c_lift: -fw[2] / qs,
            c_drag: -fw[0] / qs,
            c_side: fw[1] / qs,
        };
        let nm = N_PER_LBF * M_PER_FT;
        Ok(AeroResult {
            force: fb.map(|x| x * N_PER_LBF),
            moment: m.map(|x| x * nm),
            coefficients,
        })
    }

    /// Value of every named function at `s` with `inputs`, in JSBSim's units (lbf for force
    /// terms, lbf·ft for moment terms), in the order of [`Aerodynamics::functions`]. For
    /// comparison with JSBSim's `aero/coefficient/*` properties.
    pub fn function_values(&self, s: &AirState, inputs: &[f64]) -> Result<Vec<f64>> {
        let res = self.evaluate(s, inputs)?;
        let mut vars = self.vars(s);
        vars[Var::ClSquared as usize] = res.coefficients.c_lift.powi(2);
        let env = Env {
            vars: &vars,
            inputs,
            funcs: &self.nodes,
        };
        Ok(self.nodes.iter().map(|n| n.eval(&env)).collect())
    }
}
