//! Adapter from a JSBSim model to aerostab's nonlinear [`Aircraft`] (the Stevens & Lewis
//! table build-up of [`crate::model::AeroTables`]), so that `--model aircraft.xml` works in
//! every command that takes a model (trim, linearize, envelope, simulate).
//!
//! `Aircraft` is a concrete struct holding S&L-form tables, not a trait, so the JSBSim
//! functions are **sampled** onto that form (a cleaner design: make the trim / EOM / linearise
//! code generic over a trait with `coefficients(&AeroState)`, geometry, mass and thrust, and
//! implement it for [`JsbsimModel`] directly). What the sampling keeps and loses:
//!
//! - kept exactly at the grid nodes: CX(α, δe), CZ(α), Cm(α, δe), Cl(α, β), Cn(α, β) at zero
//!   rates and the other controls neutral; aileron and rudder increments DLDA, DLDR, DNDA,
//!   DNDR(α, β) for a deflection equal to the normalisation (exact if the file is linear in
//!   the surface, as the f16, c172x and 737 are); rate damping CXq … Cnp(α) by central
//!   differences;
//! - fitted (least squares over the α grid): CZ per elevator, CY per β, per aileron, per
//!   rudder — the S&L form has constants there;
//! - lost: Mach dependence (frozen at [`AdapterOptions::mach`]), the CZ–β coupling (βref set to
//!   1e6°), α̇ terms (CLα̇, Cmα̇), cross terms not in the S&L form (e.g. CX(β)), the thrust line
//!   (thrust acts along body x through the CG in the S&L equations) and the engine model (a
//!   notional engine with thrust linear in power up to [`AdapterOptions::max_thrust`]).
//!
//! Sign conventions: the controls are the JSBSim surface positions in radians, with the file's
//! own signs. The moment reference: the data are sampled about the JSBSim CG; the AERORP is
//! taken as 0.25 c̄, so `xcg_ref = xcg = 0.25 + (x_cg − x_rp)/c̄` (structural x aft) and
//! changing `xcg` moves the CG as in the S&L build-up.

use super::aero::AirState;
use super::expr::Node;
use super::properties::Var;
use super::JsbsimModel;
use crate::error::{Error, Result};
use crate::model::table::{ColumnSymmetry, Table1, Table2};
use crate::model::{
    AeroTables, Aircraft, AtmosphereModel, ControlLimits, DataPolicy, Engine, InertiaConstants,
};
use std::path::Path;

/// Mach number the data are frozen at when no flight condition is known
/// ([`AdapterOptions::defaults`], [`aircraft_from_xml`]).
pub const DEFAULT_MACH: f64 = 0.4;

/// How to sample a JSBSim model into an [`Aircraft`].
#[derive(Debug, Clone)]
pub struct AdapterOptions {
    /// Mach number the Mach-dependent data are frozen at.
    pub mach: f64,
    /// Input values held fixed (flaps, gear, leading-edge flaps, …); surfaces are overwritten.
    pub inputs: Vec<f64>,
    /// Input used as elevator.
    pub elevator: Option<String>,
    /// Input used as aileron.
    pub aileron: Option<String>,
    /// Input used as rudder.
    pub rudder: Option<String>,
    /// Control limits (elevator, aileron, rudder), rad; also the normalisations.
    pub limits: [f64; 3],
    /// α grid (lowest, highest, step), degrees.
    pub alpha_deg: (f64, f64, f64),
    /// Largest |β| of the grid, degrees (step 1°).
    pub beta_max_deg: f64,
    /// Maximum thrust of the notional engine, N.
    pub max_thrust: f64,
}

impl AdapterOptions {
    /// Defaults for `model`: Mach 0.4, inputs 0, elevator `fcs/elevator-pos-rad`, the first
    /// input named like an aileron, `fcs/rudder-pos-rad`, limits 25°/21.5°/30°, α and β grids
    /// covering the model's α/β tables (α within −20…60°, |β| ≤ 30°), thrust up to half the
    /// weight.
    pub fn defaults(model: &JsbsimModel) -> AdapterOptions {
        let find = |pred: &dyn Fn(&str) -> bool| {
            model
                .aero
                .inputs
                .iter()
                .find(|i| pred(&i.name))
                .map(|i| i.name.clone())
        };
        let (alo, ahi) = key_range(model, &[Var::AlphaRad, Var::AlphaDeg]).unwrap_or((-10.0, 30.0));
        let (blo, bhi) = key_range(model, &[Var::BetaRad, Var::BetaDeg]).unwrap_or((-20.0, 20.0));
        AdapterOptions {
            mach: DEFAULT_MACH,
            inputs: model.aero.default_inputs(),
            elevator: find(&|n| n == "fcs/elevator-pos-rad"),
            aileron: find(&|n| n.contains("aileron")),
            rudder: find(&|n| n == "fcs/rudder-pos-rad"),
            limits: [25f64.to_radians(), 21.5f64.to_radians(), 30f64.to_radians()],
            alpha_deg: (alo.max(-20.0).floor(), ahi.min(60.0).ceil(), 1.0),
            beta_max_deg: blo.abs().max(bhi.abs()).clamp(1.0, 30.0).ceil(),
            max_thrust: 0.5 * model.mass.mass * crate::units::G0,
        }
    }
}

/// Union (degrees) of the breakpoint ranges of every table keyed by one of `vars`.
fn key_range(model: &JsbsimModel, vars: &[Var]) -> Option<(f64, f64)> {
    let mut out: Option<(f64, f64)> = None;
    for n in &model.aero.nodes {
        n.visit(&mut |node| {
            if let Node::Table(t, keys) = node {
                for (k, key) in keys.iter().enumerate() {
                    let var = match key {
                        Node::Var(v) => Some(*v),
                        _ => None,
                    };
                    if let Some(v) = var {
                        if vars.contains(&v) {
                            let (lo, hi) = t.ranges()[k];
                            let f = if matches!(v, Var::AlphaRad | Var::BetaRad) {
                                1f64.to_degrees()
                            } else {
                                1.0
                            };
                            let (lo, hi) = (lo * f, hi * f);
                            out = Some(match out {
                                None => (lo, hi),
                                Some((a, b)) => (a.min(lo), b.max(hi)),
                            });
                        }
                    }
                }
            }
        });
    }
    out
}

/// Reads the JSBSim file `path` and samples it into an [`Aircraft`] with
/// [`AdapterOptions::defaults`] (used by [`crate::load::aircraft`] for `.xml` files).
pub fn aircraft_from_xml(path: &Path) -> Result<Aircraft> {
    let m = JsbsimModel::load(path)?;
    let opt = AdapterOptions::defaults(&m);
    to_aircraft(&m, &opt)
}

/// As [`aircraft_from_xml`], with the Mach-dependent data frozen at `mach` instead of the
/// default 0.4 — use the Mach of the flight condition being analysed (trim, linearise,
/// simulate at one speed and altitude), so that the sampled data are the file's at that Mach.
pub fn aircraft_from_xml_at_mach(path: &Path, mach: f64) -> Result<Aircraft> {
    if !mach.is_finite() || mach < 0.0 {
        return Err(Error::invalid(
            "mach",
            format!("sampling Mach {mach}: must be finite and non-negative"),
        ));
    }
    let m = JsbsimModel::load(path)?;
    let mut opt = AdapterOptions::defaults(&m);
    opt.mach = mach;
    to_aircraft(&m, &opt)
}

/// True when `ac` was produced by [`to_aircraft`] (a sampled JSBSim model): its engine is
/// the notional one and throttle/thrust outputs are not the file's engine.
pub fn is_sampled(ac: &Aircraft) -> bool {
    ac.source.contains("aerostab::jsbsim::adapter")
}

/// The Mach number a sampled model's data are frozen at, read from the name the adapter gives
/// it ("… (JSBSim, sampled at Mach M)", kept by `import-jsbsim`'s model files); `None` for
/// other models.
pub fn sampled_mach(ac: &Aircraft) -> Option<f64> {
    if !is_sampled(ac) {
        return None;
    }
    let key = "sampled at Mach ";
    let rest = &ac.name[ac.name.find(key)? + key.len()..];
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
        .unwrap_or(rest.len());
    rest[..end].parse().ok()
}

/// The warning block printed on every `--model FILE.xml` run: what the sampling onto the
/// Stevens & Lewis build-up loses (module docs), for data frozen at `mach`.
pub fn sampling_warning(mach: f64) -> String {
    format!(
        "WARNING: JSBSim model sampled onto the Stevens & Lewis build-up (docs/jsbsim.md). Lost:\n\
         \x20 - Mach dependence: all data frozen at Mach {mach:.3}\n\
         \x20 - alpha-dot terms (CL_alphadot, Cm_alphadot) and the beta-dot terms\n\
         \x20 - cross terms the S&L form has no place for (CZ-beta coupling, CD(beta), CX(beta), ...);\n\
         \x20   CZ per elevator and CY per beta/aileron/rudder are fitted constants\n\
         \x20 - the thrust line: thrust acts along body x through the CG (no thrust pitching moment)\n\
         \x20 - the engine: a NOTIONAL engine (thrust linear in throttle up to 0.5 W); throttle,\n\
         \x20   power and thrust outputs are NOT the file's engine\n\
         \x20 For a level trim with the file's thrust line use `aerostab import-jsbsim FILE.xml\n\
         \x20 --trim-altitude-m H --trim-speed-mps V` (direct, unsampled)."
    )
}

fn grid(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).round().max(1.0) as usize;
    (0..=n).map(|i| lo + step * i as f64).collect()
}

/// Samples `model` into the S&L build-up (see module docs).
pub fn to_aircraft(model: &JsbsimModel, opt: &AdapterOptions) -> Result<Aircraft> {
    let slot = |name: &Option<String>| -> Result<Option<usize>> {
        match name {
            None => Ok(None),
            Some(n) => model
                .aero
                .input_index(n)
                .map(|(k, _)| Some(k))
                .ok_or_else(|| Error::invalid("control", format!("the model does not read {n:?}"))),
        }
    };
    let (k_el, k_ail, k_rud) = (
        slot(&opt.elevator)?,
        slot(&opt.aileron)?,
        slot(&opt.rudder)?,
    );
    if opt.inputs.len() != model.aero.inputs.len() {
        return Err(Error::invalid("inputs", "wrong number of input values"));
    }
    let deg = 1f64.to_radians();
    let c = model.metrics.chord;
    let b = model.metrics.wing_span;
    // Reference airspeed: only b/2V and c̄/2V matter, taken out again below.
    let v = 100.0;
    let eval = |alpha_deg: f64,
                beta_deg: f64,
                el: f64,
                ail: f64,
                rud: f64,
                pqr: [f64; 3]|
     -> Result<super::Coefficients> {
        let mut u = opt.inputs.clone();
        for (k, x) in [(k_el, el), (k_ail, ail), (k_rud, rud)] {
            if let Some(k) = k {
                u[k] = x;
            }
        }
        let s = AirState {
            airspeed: v,
            alpha: alpha_deg * deg,
            beta: beta_deg * deg,
            alpha_dot: 0.0,
            beta_dot: 0.0,
            p: pqr[0],
            q: pqr[1],
            r: pqr[2],
            mach: opt.mach,
            dynamic_pressure: 0.5 * 1.225 * v * v,
            height_over_span: super::OUT_OF_GROUND_EFFECT,
        };
        Ok(model.evaluate(&s, &u)?.coefficients)
    };
    let alphas = grid(opt.alpha_deg.0, opt.alpha_deg.1, opt.alpha_deg.2);
    let betas = grid(-opt.beta_max_deg, opt.beta_max_deg, 1.0);
    let [el_lim, ail_lim, rud_lim] = opt.limits;
    let els = grid(-el_lim / deg, el_lim / deg, 5.0f64.min(el_lim / deg));
    let (na, nr, ne) = (ail_lim / deg, rud_lim / deg, el_lim / deg);
    let zero = [0.0; 3];
    let mut cx = Vec::new();
    let mut cm = Vec::new();
    for &a in &alphas {
        for &e in &els {
            let k = eval(a, 0.0, e * deg, 0.0, 0.0, zero)?;
            cx.push(k.cx);
            cm.push(k.cm);
        }
    }
    let mut cz = Vec::new();
    let mut cz_el = 0.0;
    let mut cy_b = 0.0;
    let mut cy_a = 0.0;
    let mut cy_r = 0.0;
    let mut damping: [Vec<f64>; 9] = Default::default();
    // Rate steps: non-dimensional rate 0.01 (c̄q/2V or bp/2V).
    let (dq, dp) = (0.01 * 2.0 * v / c, 0.01 * 2.0 * v / b);
    for &a in &alphas {
        let k0 = eval(a, 0.0, 0.0, 0.0, 0.0, zero)?;
        cz.push(k0.cz);
        let kep = eval(a, 0.0, el_lim, 0.0, 0.0, zero)?;
        let kem = eval(a, 0.0, -el_lim, 0.0, 0.0, zero)?;
        cz_el += (kep.cz - kem.cz) / 2.0;
        let kbp = eval(a, 5.0, 0.0, 0.0, 0.0, zero)?;
        let kbm = eval(a, -5.0, 0.0, 0.0, 0.0, zero)?;
        cy_b += (kbp.cy - kbm.cy) / 10.0;
        cy_a += eval(a, 0.0, 0.0, ail_lim, 0.0, zero)?.cy - k0.cy;
        cy_r += eval(a, 0.0, 0.0, 0.0, rud_lim, zero)?.cy - k0.cy;
        let d = |pqr_p: [f64; 3],
                 pqr_m: [f64; 3]|
         -> Result<(super::Coefficients, super::Coefficients)> {
            Ok((
                eval(a, 0.0, 0.0, 0.0, 0.0, pqr_p)?,
                eval(a, 0.0, 0.0, 0.0, 0.0, pqr_m)?,
            ))
        };
        let (qp, qm) = d([0.0, dq, 0.0], [0.0, -dq, 0.0])?;
        let (rp, rm) = d([0.0, 0.0, dp], [0.0, 0.0, -dp])?;
        let (pp, pm) = d([dp, 0.0, 0.0], [-dp, 0.0, 0.0])?;
        let h = 0.02;
        // Order of AeroTables::damping: CXq, CYr, CYp, CZq, Clr, Clp, Cmq, Cnr, Cnp.
        let vals = [
            (qp.cx - qm.cx) / h,
            (rp.cy - rm.cy) / h,
            (pp.cy - pm.cy) / h,
            (qp.cz - qm.cz) / h,
            (rp.cl - rm.cl) / h,
            (pp.cl - pm.cl) / h,
            (qp.cm - qm.cm) / h,
            (rp.cn - rm.cn) / h,
            (pp.cn - pm.cn) / h,
        ];
        for (t, x) in damping.iter_mut().zip(vals) {
            t.push(x);
        }
    }
    let n = alphas.len() as f64;
    let tab = |f: &dyn Fn(&super::Coefficients, &super::Coefficients) -> f64,
               ail: f64,
               rud: f64|
     -> Result<Vec<f64>> {
        let mut out = Vec::with_capacity(alphas.len() * betas.len());
        for &a in &alphas {
            for &bb in &betas {
                let k0 = eval(a, bb, 0.0, 0.0, 0.0, zero)?;
                let k1 = if ail != 0.0 || rud != 0.0 {
                    eval(a, bb, 0.0, ail, rud, zero)?
                } else {
                    k0
                };
                out.push(f(&k0, &k1));
            }
        }
        Ok(out)
    };
    let cl_ab = tab(&|k0, _| k0.cl, 0.0, 0.0)?;
    let cn_ab = tab(&|k0, _| k0.cn, 0.0, 0.0)?;
    let dlda = tab(&|k0, k1| k1.cl - k0.cl, ail_lim, 0.0)?;
    let dnda = tab(&|k0, k1| k1.cn - k0.cn, ail_lim, 0.0)?;
    let dldr = tab(&|k0, k1| k1.cl - k0.cl, 0.0, rud_lim)?;
    let dndr = tab(&|k0, k1| k1.cn - k0.cn, 0.0, rud_lim)?;
    let t2 = |x: &Vec<f64>, y: &Vec<f64>, v: Vec<f64>| {
        Table2::new(x.clone(), y.clone(), v, ColumnSymmetry::None)
    };
    let t1 = |v: Vec<f64>| Table1::new(alphas.clone(), v);
    let [d0, d1, d2, d3, d4, d5, d6, d7, d8] = damping;
    let mp = &model.mass;
    let xcg = 0.25 + (mp.cg[0] - model.metrics.aero_rp[0]) / c;
    let aero = AeroTables {
        cx: t2(&alphas, &els, cx)?,
        cz: t1(cz)?,
        cm: t2(&alphas, &els, cm)?,
        cl: t2(&alphas, &betas, cl_ab)?,
        cn: t2(&alphas, &betas, cn_ab)?,
        dlda: t2(&alphas, &betas, dlda)?,
        dldr: t2(&alphas, &betas, dldr)?,
        dnda: t2(&alphas, &betas, dnda)?,
        dndr: t2(&alphas, &betas, dndr)?,
        damping: [
            t1(d0)?,
            t1(d1)?,
            t1(d2)?,
            t1(d3)?,
            t1(d4)?,
            t1(d5)?,
            t1(d6)?,
            t1(d7)?,
            t1(d8)?,
        ],
        cy_beta: cy_b / n,
        cy_aileron: cy_a / n,
        cy_rudder: cy_r / n,
        cz_beta_ref: 1e6,
        cz_elevator: cz_el / n,
        elevator_norm: ne,
        aileron_norm: na,
        rudder_norm: nr,
        xcg_ref: xcg,
        shared_alpha: false,
    }
    .with_shared_alpha();
    let mass = mp.mass_properties();
    let flat = |t: f64| {
        Table2::new(
            vec![
                crate::atmosphere::MIN_ALTITUDE,
                crate::atmosphere::MAX_ALTITUDE,
            ],
            vec![0.0, 5.0],
            vec![t; 4],
            ColumnSymmetry::None,
        )
    };
    Ok(Aircraft {
        name: format!("{} (JSBSim, sampled at Mach {:.3})", model.name, opt.mach),
        source: format!(
            "{} read by aerostab::jsbsim and sampled onto the Stevens & Lewis build-up (aerostab::jsbsim::adapter)",
            model.path.display()
        ),
        geometry: model.metrics.reference_geometry(),
        inertia_constants: InertiaConstants::from_inertia(&mass),
        mass,
        engine_momentum: 0.0,
        xcg,
        limits: ControlLimits {
            elevator: el_lim,
            aileron: ail_lim,
            rudder: rud_lim,
        },
        aero,
        engine: Engine {
            idle: flat(0.0)?,
            military: flat(0.5 * opt.max_thrust)?,
            maximum: flat(opt.max_thrust)?,
        },
        atmosphere: AtmosphereModel::Isa,
        gravity: crate::units::G0,
        data_policy: DataPolicy::Strict,
    })
}
