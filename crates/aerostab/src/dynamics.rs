//! Rigid-body dynamics on forces and moments, for any [`FlightModel`].
//!
//! Flat earth, body axes, constant mass; Stevens, Lewis & Johnson, *Aircraft Control and
//! Simulation* (3rd ed.), eqs. (2.5-x) in the wind-angle form of their subroutine F:
//!
//! ```text
//! u̇ = r v − q w − g sinθ + X/m        (X, Y, Z: body forces incl. thrust, N)
//! v̇ = p w − r u + g cosθ sinφ + Y/m
//! ẇ = q u − p v + g cosθ cosφ + Z/m
//! V̇ = (u u̇ + v v̇ + w ẇ)/V,  α̇ = (u ẇ − w u̇)/(u² + w²),  β̇ = (V v̇ − v V̇) cosβ/(u² + w²)
//! ṗ = (c1 r + c2 p + c4 h_x) q + c3 L + c4 N
//! q̇ = (c5 p − c7 h_x) r − c6 (p² − r²) + c7 M
//! ṙ = (c8 p − c2 r + c9 h_x) q + c4 L + c9 N
//! φ̇ = p + tanθ (q sinφ + r cosφ),  θ̇ = q cosφ − r sinφ,  ψ̇ = (q sinφ + r cosφ)/cosθ
//! ```
//! with c1…c9 of S&L eq. (1.7-19) from [`MassProperties`] (Γ = Ixx Izz − Ixz²).
//!
//! Models whose forces depend on α̇ and β̇ (JSBSim's `aero/alphadot-rad_sec` terms) make the
//! equations implicit, ẋ = f(x, ẋ). [`state_rates`] solves that fixed point (the α̇ terms
//! are small: the iteration contracts by ≈ q̄ S c̄ CL_α̇ /(2 m V²) ≪ 1), so a finite-difference
//! Jacobian of [`state_rates`] is the explicit A = (I − ∂f/∂ẋ)⁻¹ ∂f/∂x of the descriptor
//! system — the linearisation of the implicit equations (Stevens & Lewis §2.6, the "α̇
//! derivatives" of eq. 2.6-x).

use crate::error::{Error, Result};
use crate::flight_model::{
    AirData, FlightCondition, FlightModel, ForcesMoments, MassProperties, MAX_HELD,
};
use nalgebra::SVector;

/// Names of the 12 rigid-body states, in order.
pub const STATE_NAMES: [&str; 12] = [
    "V", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "north", "east", "altitude",
];
/// Units of the 12 rigid-body states.
pub const STATE_UNITS: [&str; 12] = [
    "m/s", "rad", "rad", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s", "m", "m", "m",
];

/// Index constants into [`RigidState`].
pub mod ix {
    /// True airspeed V, m/s.
    pub const V: usize = 0;
    /// Angle of attack, rad.
    pub const ALPHA: usize = 1;
    /// Sideslip, rad.
    pub const BETA: usize = 2;
    /// Bank angle, rad.
    pub const PHI: usize = 3;
    /// Pitch angle, rad.
    pub const THETA: usize = 4;
    /// Heading, rad.
    pub const PSI: usize = 5;
    /// Roll rate, rad/s.
    pub const P: usize = 6;
    /// Pitch rate, rad/s.
    pub const Q: usize = 7;
    /// Yaw rate, rad/s.
    pub const R: usize = 8;
    /// North position, m.
    pub const NORTH: usize = 9;
    /// East position, m.
    pub const EAST: usize = 10;
    /// Altitude, m (up).
    pub const ALT: usize = 11;
}

/// The rigid-body state (SI, see [`STATE_NAMES`]).
pub type RigidState = SVector<f64, 12>;

/// The inertia combinations c1…c9 of Stevens & Lewis eq. (1.7-19)
/// ([`MassProperties::inertia_constants`]).
pub fn inertia_constants(m: &MassProperties) -> [f64; 9] {
    m.inertia_constants()
}

/// The rate of every rigid-body state for forces and moments `fm` (module equations).
/// `c` are the inertia constants of [`inertia_constants`], `mass` in kg, `g` in m/s².
#[inline]
pub fn rigid_body_rates(
    mass: f64,
    c: &[f64; 9],
    g: f64,
    x: &RigidState,
    fm: &ForcesMoments,
) -> RigidState {
    let (vt, alpha, beta) = (x[ix::V], x[ix::ALPHA], x[ix::BETA]);
    let (phi, theta, psi) = (x[ix::PHI], x[ix::THETA], x[ix::PSI]);
    let (p, q, r) = (x[ix::P], x[ix::Q], x[ix::R]);
    let (sa, ca) = alpha.sin_cos();
    let (sb, cb) = beta.sin_cos();
    let uu = vt * ca * cb;
    let vv = vt * sb;
    let ww = vt * sa * cb;
    let (sth, cth) = theta.sin_cos();
    let (sph, cph) = phi.sin_cos();
    let (spsi, cpsi) = psi.sin_cos();
    let [fx, fy, fz] = fm.force;
    let udot = r * vv - q * ww - g * sth + fx / mass;
    let vdot = p * ww - r * uu + g * cth * sph + fy / mass;
    let wdot = q * uu - p * vv + g * cth * cph + fz / mass;
    let dum = uu * uu + ww * ww;
    let vt_dot = (uu * udot + vv * vdot + ww * wdot) / vt;
    let alpha_dot = (uu * wdot - ww * udot) / dum;
    let beta_dot = (vt * vdot - vv * vt_dot) * cb / dum;

    let qsph = q * sph;
    let phi_dot = p + (sth / cth) * (qsph + r * cph);
    let theta_dot = q * cph - r * sph;
    let psi_dot = (qsph + r * cph) / cth;

    let [l, m, n] = fm.moment;
    let [hx, hy, hz] = fm.engine_momentum;
    // Gyroscopic moment −ω × h of the spinning parts (S&L eq. 1.7-21 with h along x reduces to
    // the c4 h_x, c7 h_x, c9 h_x terms of subroutine F).
    let gl = -(q * hz - r * hy);
    let gm = -(r * hx - p * hz);
    let gn = -(p * hy - q * hx);
    let (l, m, n) = (l + gl, m + gm, n + gn);
    let p_dot = (c[0] * r + c[1] * p) * q + c[2] * l + c[3] * n;
    let q_dot = c[4] * p * r - c[5] * (p * p - r * r) + c[6] * m;
    let r_dot = (c[7] * p - c[1] * r) * q + c[3] * l + c[8] * n;

    let t1 = sph * cpsi;
    let t2 = cph * sth;
    let t3 = sph * spsi;
    let s1 = cth * cpsi;
    let s2 = cth * spsi;
    let s3 = t1 * sth - cph * spsi;
    let s4 = t3 * sth + cph * cpsi;
    let s5 = sph * cth;
    let s6 = t2 * cpsi + t3;
    let s7 = t2 * spsi - t1;
    let s8 = cph * cth;
    let north_dot = uu * s1 + vv * s3 + ww * s6;
    let east_dot = uu * s2 + vv * s4 + ww * s7;
    let alt_dot = uu * sth - vv * s5 - ww * s8;
    RigidState::from([
        vt_dot, alpha_dot, beta_dot, phi_dot, theta_dot, psi_dot, p_dot, q_dot, r_dot, north_dot,
        east_dot, alt_dot,
    ])
}

/// Result of [`state_rates`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rates {
    /// Rates of the rigid-body states.
    pub rigid: RigidState,
    /// Rates of the held states (first `held_states().len()` used).
    pub held: [f64; MAX_HELD],
    /// Forces and moments at the solution (α̇, β̇ consistent).
    pub forces: ForcesMoments,
}

/// The state rates of `model` at rigid state `x`, controls `controls` and held states `held`.
/// `air`: frozen air data (the linearisation's and the envelope's density frozen at trim,
/// paper 000 §2), or `None` for the model's atmosphere at the state's altitude. α̇ and β̇
/// are solved consistently (module docs). Errors name what is not finite.
pub fn state_rates<M: FlightModel + ?Sized>(
    model: &M,
    x: &RigidState,
    controls: &[f64],
    held: &[f64],
    air: Option<&AirData>,
) -> Result<Rates> {
    let air = match air {
        Some(a) => *a,
        None => model.air(x[ix::ALT])?,
    };
    let mp = model.mass_properties();
    let c = inertia_constants(&mp);
    let g = model.gravity();
    let mut cond = FlightCondition::steady(air, x[ix::V], x[ix::ALPHA], x[ix::BETA]);
    cond.p = x[ix::P];
    cond.q = x[ix::Q];
    cond.r = x[ix::R];
    let mut fm = model.evaluate(&cond, controls, held)?;
    let mut rates = rigid_body_rates(mp.mass, &c, g, x, &fm);
    // Fixed point on (α̇, β̇): converges in a few passes when the forces depend on them,
    // and stops after the first pass when they do not.
    for _ in 0..30 {
        let (ad, bd) = (rates[ix::ALPHA], rates[ix::BETA]);
        if ad == cond.alpha_dot && bd == cond.beta_dot {
            break;
        }
        let change = (ad - cond.alpha_dot).abs().max((bd - cond.beta_dot).abs());
        cond.alpha_dot = ad;
        cond.beta_dot = bd;
        let next = model.evaluate(&cond, controls, held)?;
        let next_rates = rigid_body_rates(mp.mass, &c, g, x, &next);
        let same = next.force == fm.force && next.moment == fm.moment;
        fm = next;
        rates = next_rates;
        if same || change <= 1e-15 * (1.0 + ad.abs().max(bd.abs())) {
            break;
        }
    }
    if !fm.is_finite() || !rates.iter().all(|v| v.is_finite()) {
        return Err(Error::Numerical {
            what: "state rates".into(),
            message: format!(
                "{}: forces, moments or state rates are not finite at V = {} m/s, alpha = {} rad, beta = {} rad",
                model.name(),
                x[ix::V],
                x[ix::ALPHA],
                x[ix::BETA]
            ),
        });
    }
    Ok(Rates {
        rigid: rates,
        held: fm.held_rates,
        forces: fm,
    })
}
