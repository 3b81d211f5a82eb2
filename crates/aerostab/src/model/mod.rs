//! Nonlinear aircraft models: geometry, mass and inertia (with Ixz), centre of gravity,
//! control limits, aerodynamic coefficient tables with rate damping, engine and atmosphere.
//!
//! The aerodynamic build-up is the one of Stevens, Lewis & Johnson, *Aircraft Control and
//! Simulation* (3rd ed., 2015), Appendix A (F-16, NASA TP-1538 data), with its constants made
//! parameters of the model file so a user can supply another aircraft in the same form
//! (see `docs/nonlinear-model-format.md`). Angles inside the tables are in degrees (as in the
//! data); everything crossing this module's API is SI and radians.
//!
//! * [`Aircraft`] — the model, [`Aircraft::f16`] the embedded F-16, [`Aircraft::from_file`]
//!   a user model ([`crate::load::aircraft`] also reads JSBSim XML).
//! * [`Aircraft::coefficients`] — body-axis force and moment coefficients at an [`AeroState`].

pub mod air;
pub mod csv;
pub mod engine;
pub mod f16;
pub mod file;
pub mod flight;
pub mod table;

pub use air::{Air, AtmosphereModel};
pub use engine::Engine;
pub use flight::TabulatedModel;
use table::{Table1, Table2};

use crate::mass::MassProperties;
use crate::reference::ReferenceGeometry;
use crate::units::RAD_PER_DEG;

/// Control settings: surfaces in radians (S&L sign convention: positive elevator is trailing
/// edge down, positive aileron and rudder give negative rolling / yawing moment), throttle 0…1.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Controls {
    /// Elevator deflection, rad.
    pub elevator: f64,
    /// Aileron deflection, rad.
    pub aileron: f64,
    /// Rudder deflection, rad.
    pub rudder: f64,
    /// Throttle setting, 0…1.
    pub throttle: f64,
}

/// The aerodynamic state at which coefficients are evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroState {
    /// Angle of attack, rad.
    pub alpha: f64,
    /// Sideslip angle, rad.
    pub beta: f64,
    /// True airspeed, m/s (scales the rate-damping terms by b/2V, c̄/2V).
    pub speed: f64,
    /// Body roll rate, rad/s.
    pub p: f64,
    /// Body pitch rate, rad/s.
    pub q: f64,
    /// Body yaw rate, rad/s.
    pub r: f64,
    /// Control settings.
    pub controls: Controls,
}

/// Body-axis aerodynamic coefficients (dimensionless), moments about the actual centre of
/// gravity: X = q̄S·cx, Y = q̄S·cy, Z = q̄S·cz, L = q̄Sb·cl, M = q̄Sc̄·cm, N = q̄Sb·cn.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct AeroCoefficients {
    /// Axial force coefficient (body x, forward).
    pub cx: f64,
    /// Side force coefficient (body y, right).
    pub cy: f64,
    /// Normal force coefficient (body z, down).
    pub cz: f64,
    /// Rolling moment coefficient.
    pub cl: f64,
    /// Pitching moment coefficient.
    pub cm: f64,
    /// Yawing moment coefficient.
    pub cn: f64,
    /// True when any table was evaluated outside its data (linear extrapolation used).
    pub out_of_data: bool,
}

/// The nine inertia combinations c1…c9 of Stevens & Lewis eq. (1.7-19)/(2.5-19) in SI
/// (Γ = Ixx Izz − Ixz²): c1 = ((Iyy − Izz) Izz − Ixz²)/Γ, c2 = (Ixx − Iyy + Izz) Ixz/Γ,
/// c3 = Izz/Γ, c4 = Ixz/Γ, c5 = (Izz − Ixx)/Iyy, c6 = Ixz/Iyy, c7 = 1/Iyy,
/// c8 = (Ixx (Ixx − Iyy) + Ixz²)/Γ, c9 = Ixx/Γ.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct InertiaConstants(pub [f64; 9]);

impl InertiaConstants {
    /// Exact constants from the inertias (body axes).
    pub fn from_inertia(m: &MassProperties) -> Self {
        InertiaConstants(m.inertia_constants())
    }
}

/// Control limits (symmetric, rad) and throttle range.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ControlLimits {
    /// Maximum |elevator|, rad.
    pub elevator: f64,
    /// Maximum |aileron|, rad.
    pub aileron: f64,
    /// Maximum |rudder|, rad.
    pub rudder: f64,
}

/// What the library does with a point outside the aerodynamic data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DataPolicy {
    /// Out-of-data points are rejected (trim reports `OutsideData`).
    Strict,
    /// Stevens & Lewis-compatible: extrapolate linearly from the end intervals (as the
    /// book's Fortran does) and only flag the result.
    Extrapolate,
}

/// Aerodynamic data in the Stevens & Lewis build-up (Appendix A). Table angles in degrees.
///
/// ```text
/// CX = CX(α,δe) + (c̄/2V) q CXq(α)
/// CY = cyβ·β° + cyδa·δa/na + cyδr·δr/nr + (b/2V)(CYr(α) r + CYp(α) p)
/// CZ = CZ(α)(1 − (β°/βref)²) + czδe·δe/ne + (c̄/2V) q CZq(α)
/// Cl = CL(α,β) + DLDA(α,β) δa/na + DLDR(α,β) δr/nr + (b/2V)(Clr(α) r + Clp(α) p)
/// Cm = CM(α,δe) + (c̄/2V) q Cmq(α) + CZ (xcg_ref − xcg)
/// Cn = CN(α,β) + DNDA(α,β) δa/na + DNDR(α,β) δr/nr + (b/2V)(Cnr(α) r + Cnp(α) p)
///      − CY (xcg_ref − xcg) c̄/b
/// ```
/// (F-16: cyβ = −0.02/deg, cyδa = 0.021, cyδr = 0.086, βref = 57.3°, czδe = −0.19,
/// ne = 25°, na = 20°, nr = 30°.)
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTables {
    /// CX(α°, δe°).
    pub cx: Table2,
    /// CZ(α°) base table.
    pub cz: Table1,
    /// CM(α°, δe°) about xcg_ref.
    pub cm: Table2,
    /// CL(α°, β°) rolling moment (odd in β).
    pub cl: Table2,
    /// CN(α°, β°) yawing moment (odd in β).
    pub cn: Table2,
    /// Rolling moment per normalised aileron, (α°, β°).
    pub dlda: Table2,
    /// Rolling moment per normalised rudder, (α°, β°).
    pub dldr: Table2,
    /// Yawing moment per normalised aileron, (α°, β°).
    pub dnda: Table2,
    /// Yawing moment per normalised rudder, (α°, β°).
    pub dndr: Table2,
    /// Damping tables over α°: CXq, CYr, CYp, CZq, Clr, Clp, Cmq, Cnr, Cnp (per rad).
    pub damping: [Table1; 9],
    /// Side force per degree of sideslip.
    pub cy_beta: f64,
    /// Side force per normalised aileron.
    pub cy_aileron: f64,
    /// Side force per normalised rudder.
    pub cy_rudder: f64,
    /// Reference sideslip (deg) of the CZ reduction factor 1 − (β/βref)².
    pub cz_beta_ref: f64,
    /// Normal force per normalised elevator.
    pub cz_elevator: f64,
    /// Elevator normalisation, deg (CZ term only).
    pub elevator_norm: f64,
    /// Aileron normalisation, deg.
    pub aileron_norm: f64,
    /// Rudder normalisation, deg.
    pub rudder_norm: f64,
    /// Moment reference point of the tables (the c.g. position the CM and CN data are given
    /// about), fraction of c̄; [`Aircraft::coefficients`] transfers the moments to
    /// [`Aircraft::xcg`] (the CZ and CY terms of the build-up above).
    pub xcg_ref: f64,
    /// True when every α-indexed table has the same α breakpoints (then α is located once
    /// per evaluation). Set by [`AeroTables::with_shared_alpha`].
    pub shared_alpha: bool,
}

impl AeroTables {
    /// Sets [`AeroTables::shared_alpha`] from the tables' breakpoints.
    pub fn with_shared_alpha(mut self) -> Self {
        let x = &self.cx.x;
        let same2 = [
            &self.cm, &self.cl, &self.cn, &self.dlda, &self.dldr, &self.dnda, &self.dndr,
        ]
        .iter()
        .all(|t| &t.x == x);
        self.shared_alpha = same2 && &self.cz.x == x && self.damping.iter().all(|d| &d.x == x);
        self
    }
}

/// A nonlinear rigid-aircraft model (all SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Aircraft {
    /// Human-readable name.
    pub name: String,
    /// Data source (provenance), from the model file.
    pub source: String,
    /// Reference geometry (S, b, c̄) of the coefficients.
    pub geometry: ReferenceGeometry,
    /// Mass and inertias, body axes.
    pub mass: MassProperties,
    /// Engine angular momentum along body x, kg m²/s (the gyroscopic term of S&L eq.
    /// (2.5-19); 0 when the model file gives none).
    pub engine_momentum: f64,
    /// Inertia combinations used by the rotational equations (exact unless the model file
    /// gives rounded ones, as the S&L code does).
    pub inertia_constants: InertiaConstants,
    /// Centre of gravity, fraction of c̄ (a parameter: change it freely).
    pub xcg: f64,
    /// Control limits.
    pub limits: ControlLimits,
    /// Aerodynamic tables.
    pub aero: AeroTables,
    /// Engine.
    pub engine: Engine,
    /// Atmosphere model.
    pub atmosphere: AtmosphereModel,
    /// Gravitational acceleration, m/s² (S&L use 32.17 ft/s²).
    pub gravity: f64,
    /// Behaviour outside the data.
    pub data_policy: DataPolicy,
}

const DEG_PER_RAD: f64 = 1.0 / RAD_PER_DEG;

impl Aircraft {
    /// The embedded Stevens & Lewis F-16 (see [`f16::stevens_lewis`]).
    pub fn f16() -> Aircraft {
        f16::stevens_lewis()
    }

    /// Reads a model file (TOML with CSV tables beside it), see [`file`](mod@file). A JSBSim
    /// `.xml` file is refused with an error pointing to [`crate::load::aircraft`], which reads
    /// every kind of model file (this module does not depend on [`crate::jsbsim`], which builds
    /// an [`Aircraft`]).
    pub fn from_file(path: impl AsRef<std::path::Path>) -> crate::Result<Aircraft> {
        let path = path.as_ref();
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("xml"))
        {
            return Err(crate::Error::input(
                path,
                None,
                "file",
                "a JSBSim XML model: read it with aerostab::load::aircraft (the --model option does)",
            ));
        }
        file::from_path(path)
    }

    /// Weight m·g, N.
    pub fn weight(&self) -> f64 {
        self.mass.mass * self.gravity
    }

    /// Body-axis aerodynamic coefficients at `s` (S&L Appendix A build-up, see
    /// [`AeroTables`]), moments about the centre of gravity `self.xcg`. No allocation.
    /// At zero or negative speed the damping terms are dropped and the result is flagged.
    #[inline]
    pub fn coefficients(&self, s: &AeroState) -> AeroCoefficients {
        let t = &self.aero;
        let a = s.alpha * DEG_PER_RAD;
        let b = s.beta * DEG_PER_RAD;
        let el = s.controls.elevator * DEG_PER_RAD;
        let dail = s.controls.aileron * DEG_PER_RAD / t.aileron_norm;
        let drdr = s.controls.rudder * DEG_PER_RAD / t.rudder_norm;

        let la = table::locate(&t.cx.x, a);
        let loc = |x: &[f64]| {
            if t.shared_alpha {
                la
            } else {
                table::locate(x, a)
            }
        };
        let (cx0, o1) = t.cx.eval_located(la, el);
        let (cz_a, o2) = t.cz.eval_located(loc(&t.cz.x));
        let cz0 =
            cz_a * (1.0 - (b / t.cz_beta_ref).powi(2)) + t.cz_elevator * (el / t.elevator_norm);
        let (cm0, o3) = t.cm.eval_located(loc(&t.cm.x), el);
        let (cl_ab, o4) = t.cl.eval_located(loc(&t.cl.x), b);
        let (cn_ab, o5) = t.cn.eval_located(loc(&t.cn.x), b);
        let (dlda, o6) = t.dlda.eval_located(loc(&t.dlda.x), b);
        let (dldr, o7) = t.dldr.eval_located(loc(&t.dldr.x), b);
        let (dnda, o8) = t.dnda.eval_located(loc(&t.dnda.x), b);
        let (dndr, o9) = t.dndr.eval_located(loc(&t.dndr.x), b);
        let mut out = o1 || o2 || o3 || o4 || o5 || o6 || o7 || o8 || o9;

        let mut cx = cx0;
        let mut cy = t.cy_beta * b + t.cy_aileron * dail + t.cy_rudder * drdr;
        let mut cz = cz0;
        let mut cl = cl_ab + dlda * dail + dldr * drdr;
        let mut cm = cm0;
        let mut cn = cn_ab + dnda * dail + dndr * drdr;

        if s.speed > 0.0 {
            let d = &t.damping;
            let mut dv = [0.0; 9];
            for (k, tab) in d.iter().enumerate() {
                let (v, o) = tab.eval_located(loc(&tab.x));
                dv[k] = v;
                out |= o;
            }
            let [cxq, cyr, cyp, czq, clr, clp, cmq, cnr, cnp] = dv;
            let cq = self.geometry.chord / (2.0 * s.speed) * s.q;
            let b2v = self.geometry.span / (2.0 * s.speed);
            cx += cq * cxq;
            cy += b2v * (cyr * s.r + cyp * s.p);
            cz += cq * czq;
            cl += b2v * (clr * s.r + clp * s.p);
            cm += cq * cmq;
            cn += b2v * (cnr * s.r + cnp * s.p);
        } else if s.p != 0.0 || s.q != 0.0 || s.r != 0.0 {
            out = true;
        }
        let dx = self.aero.xcg_ref - self.xcg;
        cm += cz * dx;
        cn -= cy * dx * self.geometry.chord / self.geometry.span;
        AeroCoefficients {
            cx,
            cy,
            cz,
            cl,
            cm,
            cn,
            out_of_data: out,
        }
    }

    /// Ranges of the aerodynamic data (rad): (alpha, beta, elevator), each (min, max).
    pub fn data_ranges(&self) -> [(f64, f64); 3] {
        let r = |(lo, hi): (f64, f64)| (lo * RAD_PER_DEG, hi * RAD_PER_DEG);
        [
            r(self.aero.cx.x_range()),
            r(self.aero.cl.y_range()),
            r(self.aero.cx.y_range()),
        ]
    }

    /// Thrust (N) at power `power` (%), altitude (m) and Mach, with the out-of-data flag.
    #[inline]
    pub fn thrust(&self, power: f64, altitude: f64, mach: f64) -> (f64, bool) {
        self.engine.thrust(power, altitude, mach)
    }
}
