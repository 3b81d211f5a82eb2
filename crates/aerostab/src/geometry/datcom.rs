//! DATCOM-type semi-empirical build-up of the stability derivatives (USAF Stability and Control
//! DATCOM; Roskam, "Airplane Design" Part VI (RVI); Nelson, "Flight Stability and Automatic
//! Control", 2nd ed. (N); Raymer, "Aircraft Design" (R)). Every value is labelled with the
//! method that produced it (see [`Datcom::evaluate`]'s `sources`).
//!
//! The same module provides the fuselage, wing–body, drag and α̇ increments that the vortex
//! lattice cannot produce ([`Datcom::fuselage_increments`]).
//!
//! All angles in radians, derivatives per radian, rates w.r.t. p b/2V, q c̄/2V, r b/2V, α̇ c̄/2V,
//! stability axes, moments about the reference point (x aft, z up in the geometry).

use std::collections::BTreeMap;

use super::lattice::{self, Strip};
use super::planform::Planform;
use super::{Geometry, SurfaceRole, Table};
use crate::error::{Error, Result};

const PI: f64 = std::f64::consts::PI;

/// Lift-curve slope of a wing (per rad), DATCOM 4.1.3.2 / Helmbold–Polhamus:
/// CLα = 2πA / (2 + √(A²β²/κ² (1 + tan²Λc/2 / β²) + 4)), β = √(1 − M²), κ = c_lα/(2π).
pub fn lift_slope(aspect: f64, sweep_c2: f64, mach: f64, kappa: f64) -> f64 {
    let b2 = 1.0 - mach * mach;
    let t = sweep_c2.tan();
    2.0 * PI * aspect
        / (2.0 + (aspect * aspect * b2 / (kappa * kappa) * (1.0 + t * t / b2) + 4.0).sqrt())
}

/// Thin-airfoil flap effectiveness τ = dα0/dδ for a plain flap hinged at chord fraction `x_hinge`:
/// τ = 1 − (θh − sin θh)/π, x_hinge = (1 − cos θh)/2 (Glauert; Anderson eq. 4.61).
pub fn flap_effectiveness(x_hinge: f64) -> f64 {
    let th = (1.0 - 2.0 * x_hinge.clamp(0.0, 1.0)).acos();
    1.0 - (th - th.sin()) / PI
}

/// Apparent-mass factor k2 − k1 of a prolate spheroid of fineness ratio `f` = l/d (Lamb,
/// "Hydrodynamics" §373; Munk's body factor, N fig. 2.20).
pub fn munk_k2_minus_k1(f: f64) -> f64 {
    if f <= 1.0 {
        return 0.0;
    }
    let e = (1.0 - 1.0 / (f * f)).sqrt();
    let l = ((1.0 + e) / (1.0 - e)).ln();
    let a0 = 2.0 * (1.0 - e * e) / (e * e * e) * (0.5 * l - e);
    let b0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e * e * e) * l;
    let k1 = a0 / (2.0 - a0);
    let k2 = b0 / (2.0 - b0);
    k2 - k1
}

/// Sutherland's law for the dynamic viscosity of air, Pa s (ISA 1976 constants).
pub fn viscosity(temperature: f64) -> f64 {
    1.458e-6 * temperature.powf(1.5) / (temperature + 110.4)
}

/// Turbulent flat-plate skin friction with compressibility (R eq. 12.27):
/// Cf = 0.455 / (log10 Re)^2.58 / (1 + 0.144 M²)^0.65.
pub fn skin_friction(re: f64, mach: f64) -> f64 {
    0.455 / re.max(1e3).log10().powf(2.58) / (1.0 + 0.144 * mach * mach).powf(0.65)
}

/// Fuselage summary (from the stations, elliptic cross-sections).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Length, m.
    pub length: f64,
    /// Nose x, m.
    pub x_nose: f64,
    /// Equivalent maximum diameter √(w h), m.
    pub d_max: f64,
    /// Maximum height, m.
    pub h_max: f64,
    /// Wetted area, m².
    pub wetted: f64,
    /// Volume, m³.
    pub volume: f64,
    /// z of the centre line at maximum section, m.
    pub z_centre: f64,
    /// Cross-section area at DATCOM's x0 station (body side force), m².
    pub s0: f64,
}

fn body_of(st: &[[f64; 4]]) -> Body {
    let n = st.len();
    let x_nose = st[0][0];
    let length = st[n - 1][0] - x_nose;
    let area = |s: &[f64; 4]| PI / 4.0 * s[2] * s[3];
    let mut wetted = 0.0;
    let mut volume = 0.0;
    for w in st.windows(2) {
        let dx = w[1][0] - w[0][0];
        let per = |s: &[f64; 4]| PI * 0.5 * (s[2] + s[3]); // ellipse perimeter, first-order
        wetted += 0.5 * (per(&w[0]) + per(&w[1])) * dx;
        volume += 0.5 * (area(&w[0]) + area(&w[1])) * dx;
    }
    let imax = (0..n)
        .max_by(|&a, &b| area(&st[a]).total_cmp(&area(&st[b])))
        .unwrap_or(0);
    // DATCOM 4.2.1.1: x1 = station where dS/dx is most negative; x0/l = 0.378 + 0.527 x1/l.
    let mut x1 = st[n - 1][0];
    let mut best = 0.0;
    for w in st.windows(2) {
        let d = (area(&w[1]) - area(&w[0])) / (w[1][0] - w[0][0]);
        if d < best {
            best = d;
            x1 = 0.5 * (w[0][0] + w[1][0]);
        }
    }
    let x0 = x_nose + length * (0.378 + 0.527 * (x1 - x_nose) / length.max(1e-12));
    let s0 = interp_area(st, x0);
    Body {
        length,
        x_nose,
        d_max: (st[imax][2] * st[imax][3]).sqrt(),
        h_max: st.iter().map(|s| s[3]).fold(0.0, f64::max),
        wetted,
        volume,
        z_centre: st[imax][1],
        s0,
    }
}

fn interp_area(st: &[[f64; 4]], x: f64) -> f64 {
    let xs: Vec<f64> = st.iter().map(|s| s[0]).collect();
    let a: Vec<f64> = st.iter().map(|s| PI / 4.0 * s[2] * s[3]).collect();
    super::airfoil::interp(&xs, &a, x)
}

/// Pre-computed semi-empirical model of one geometry.
#[derive(Debug, Clone)]
pub struct Datcom {
    geom: Geometry,
    wing: Planform,
    htail: Option<Planform>,
    vtails: Vec<Planform>,
    bodies: Vec<(Body, Vec<[f64; 4]>)>,
    strips: Vec<Strip>,
    controls: Vec<String>,
    planforms: Vec<Planform>,
}

/// Labels of the methods, by derivative key (for the `sources` map).
pub type Sources = BTreeMap<String, String>;

impl Datcom {
    /// Prepares the build-up: needs a surface with role `wing` (or a guessed one).
    pub fn new(geom: &Geometry) -> Result<Datcom> {
        let pf: Vec<Planform> = geom.surfaces.iter().map(Planform::of).collect();
        let wing = pf
            .iter()
            .find(|p| p.role == SurfaceRole::Wing)
            .copied()
            .ok_or_else(|| {
                Error::input(
                    &geom.source,
                    None,
                    "role",
                    "the semi-empirical method needs a surface with role = \"wing\"",
                )
            })?;
        let htail = pf.iter().find(|p| p.role == SurfaceRole::Htail).copied();
        let vtails = pf
            .iter()
            .filter(|p| p.role == SurfaceRole::Vtail)
            .copied()
            .collect();
        let bodies = geom
            .fuselages
            .iter()
            .map(|f| (body_of(&f.stations), f.stations.clone()))
            .collect();
        // Strip-theory integrals want each strip's chord at its mid-span (mid-point rule).
        let (_, strips, controls) = lattice::panelize_with(geom, lattice::Placement::QuarterChord)?;
        Ok(Datcom {
            geom: geom.clone(),
            wing,
            htail,
            vtails,
            bodies,
            strips,
            controls,
            planforms: pf,
        })
    }

    fn wing_slope(&self, mach: f64) -> f64 {
        lift_slope(self.wing.aspect, self.wing.sweep_c2, mach, 1.0)
    }

    /// Effective aspect ratio of a fin: 1.55 A for a T-tail (tailplane at the top, end-plate
    /// effect), 1.3 A otherwise (fuselage end plate) — RVI fig. 10.14 typical values.
    fn fin_aspect(&self, v: &Planform) -> f64 {
        let t_tail = self
            .htail
            .is_some_and(|h| h.z_mean > v.z_mean + 0.3 * v.span);
        v.aspect * if t_tail { 1.55 } else { 1.3 }
    }

    /// Downwash gradient at the tail, DATCOM 4.4.1: dε/dα = 4.44 [K_A K_λ K_H √cos Λc/4]^1.19
    /// × CLα(M)/CLα(0), with K_A = 1/A − 1/(1 + A^1.7), K_λ = (10 − 3λ)/7,
    /// K_H = (1 − |h_H/b|)/∛(2 l_H/b).
    pub fn downwash_gradient(&self, mach: f64) -> f64 {
        let Some(h) = self.htail else { return 0.0 };
        let w = &self.wing;
        let a = w.aspect;
        let ka = 1.0 / a - 1.0 / (1.0 + a.powf(1.7));
        let kl = (10.0 - 3.0 * w.taper) / 7.0;
        let lh = (h.x_ac() - w.x_ac()).max(1e-3);
        let hh = (h.z_mean - w.z_mean).abs();
        let kh = (1.0 - hh / w.span).max(0.0) / (2.0 * lh / w.span).cbrt();
        4.44 * (ka * kl * kh * w.sweep_c4.cos().sqrt()).powf(1.19) * self.wing_slope(mach)
            / self.wing_slope(0.0)
    }

    /// Tail efficiency η_H = q_H/q: 0.9 (RVI §8.1, conventional tail), 1.0 for a T-tail.
    fn eta_h(&self) -> f64 {
        let t = self.htail.is_some_and(|h| {
            self.vtails
                .iter()
                .any(|v| h.z_mean > v.z_mean + 0.3 * v.span)
        });
        if t {
            1.0
        } else {
            0.9
        }
    }

    fn fuselage_diameter_at_wing(&self) -> f64 {
        self.bodies.iter().map(|b| b.0.d_max).fold(0.0, f64::max)
    }

    /// Wing–body lift interference K_WB = 1 + 0.025 (d/b) − 0.25 (d/b)² (RVI eq. 8.31).
    pub fn k_wb(&self) -> f64 {
        let r = self.fuselage_diameter_at_wing() / self.wing.span;
        1.0 + 0.025 * r - 0.25 * r * r
    }

    /// Fuselage pitching-moment slope (per rad) by Multhopp's strip method (N eq. 2.45 in
    /// radians): Cmα_f = (π/2)(k2 − k1)/(S c̄) Σ w_f² (dβ/dα) Δx. Ahead of the wing
    /// dβ/dα = 1 + dε_u/dα from the upwash of the wing's lifting-line horseshoe (span πb/4);
    /// over the wing root 0; behind it (x_i/l_h)(1 − dε/dα) (N fig. 2.21 construction).
    pub fn cm_alpha_fuselage(&self, mach: f64) -> f64 {
        let r = &self.geom.reference;
        let w = &self.wing;
        let a_w = self.wing_slope(mach);
        let root = &self
            .geom
            .surfaces
            .iter()
            .find(|s| s.role == SurfaceRole::Wing)
            .map(|s| s.sections[0].clone());
        let Some(root) = root else { return 0.0 };
        let (x_le, x_te) = (root.le[0], root.le[0] + root.chord);
        let x_c4 = w.x_ac();
        let deda = self.downwash_gradient(mach);
        let x_tail = self.htail.map(|h| h.x_ac()).unwrap_or(x_te + 1.0);
        let lh = (x_tail - x_te).max(1e-3);
        let bp = PI * w.span / 4.0;
        let hh = 0.5 * bp;
        let mut total = 0.0;
        for (body, st) in &self.bodies {
            let k = munk_k2_minus_k1(body.length / body.d_max.max(1e-9));
            let nseg = 60;
            let (x0, x1) = (st[0][0], st[st.len() - 1][0]);
            let xs: Vec<f64> = st.iter().map(|s| s[0]).collect();
            let ws: Vec<f64> = st.iter().map(|s| s[2]).collect();
            let dx = (x1 - x0) / nseg as f64;
            let mut sum = 0.0;
            for i in 0..nseg {
                let x = x0 + (i as f64 + 0.5) * dx;
                let wf = super::airfoil::interp(&xs, &ws, x);
                let f = if x < x_le {
                    let d = (x_c4 - x).max(0.25 * root.chord);
                    let s = (d * d + hh * hh).sqrt();
                    let up = w.area * a_w / (2.0 * bp) / (4.0 * PI)
                        * (2.0 * hh / (d * s) - 2.0 / hh * (1.0 - d / s));
                    1.0 + up.max(0.0)
                } else if x <= x_te {
                    0.0
                } else {
                    ((x - x_te) / lh).min(1.0) * (1.0 - deda)
                };
                sum += wf * wf * f * dx;
            }
            total += 0.5 * PI * k * sum / (r.area * r.chord);
        }
        total
    }

    /// Fuselage yawing-moment slope (per rad), Munk slender-body theory with (k2 − k1):
    /// Cnβ_f = −(π/2)(k2 − k1) Σ h_f² Δx / (S b) (the yaw counterpart of N eq. 2.45, no sidewash).
    pub fn cn_beta_fuselage(&self) -> f64 {
        let r = &self.geom.reference;
        self.bodies
            .iter()
            .map(|(b, st)| {
                let k = munk_k2_minus_k1(b.length / b.d_max.max(1e-9));
                let mut s = 0.0;
                for w in st.windows(2) {
                    s += 0.5 * (w[0][3] * w[0][3] + w[1][3] * w[1][3]) * (w[1][0] - w[0][0]);
                }
                -0.5 * PI * k * s / (r.area * r.span)
            })
            .sum()
    }

    /// Body side force (per rad), DATCOM 5.2.1.1: CYβ_B = −2 K_i S0/S; K_i (wing–body
    /// interference) from the wing height on the body: 1.0 mid wing, → 1.5 low wing, → 1.85 high
    /// wing (DATCOM fig. 5.2.1.1-8, linearised).
    pub fn cy_beta_body(&self) -> f64 {
        let r = &self.geom.reference;
        let zw = self.wing.z_mean;
        self.bodies
            .iter()
            .map(|(b, _)| {
                let zr = ((zw - b.z_centre) / (0.5 * b.d_max.max(1e-9))).clamp(-1.0, 1.0);
                let ki = if zr < 0.0 {
                    1.0 - 0.5 * zr
                } else {
                    1.0 + 0.85 * zr
                };
                -2.0 * ki * b.s0 / r.area
            })
            .sum()
    }

    /// Rolling moment due to sideslip from the wing's height on the fuselage (RVI eq. 10.34 in
    /// radians): ΔClβ = 1.2 √A (z_w/b)(2 d/b), z_w = distance of the wing below the body
    /// centre line (low wing destabilising, positive).
    pub fn cl_beta_wing_body(&self) -> f64 {
        let w = &self.wing;
        self.bodies
            .iter()
            .map(|(b, _)| {
                1.2 * w.aspect.sqrt()
                    * ((b.z_centre - w.z_mean) / w.span)
                    * (2.0 * b.d_max / w.span)
            })
            .sum()
    }

    /// Zero-lift drag build-up (R §12.5): Σ Cf·FF·S_wet / S with turbulent Cf at the altitude's
    /// Reynolds number; wing-type FF = [1 + 0.6/(x/c)_m (t/c) + 100 (t/c)⁴][1.34 M^0.18
    /// cos^0.28 Λ] with (x/c)_m = 0.3, S_wet = 2(1 + 0.2 t/c) S_exposed; fuselage FF = 1 + 60/f³ +
    /// f/400. A CD0 given in the file replaces the estimate.
    pub fn cd0(&self, mach: f64, altitude: f64) -> Result<f64> {
        if let Some(c) = self.geom.cd0 {
            return Ok(c);
        }
        let atm = crate::atmosphere::isa(altitude)?;
        let v = atm.speed_from_mach(mach.max(0.05));
        let nu = viscosity(atm.temperature) / atm.density;
        let s = self.geom.reference.area;
        let mut cd = 0.0;
        for p in &self.planforms {
            let tc = p.thickness;
            let ff = (1.0 + 0.6 / 0.3 * tc + 100.0 * tc.powi(4))
                * (1.34 * mach.max(0.05).powf(0.18) * p.sweep_c4.cos().powf(0.28));
            let exposed = if p.role == SurfaceRole::Wing {
                p.area - self.fuselage_diameter_at_wing() * p.root_chord
            } else {
                p.area
            };
            let wet = 2.0 * (1.0 + 0.2 * tc) * exposed.max(0.0);
            cd += skin_friction(v * p.mac / nu, mach) * ff * wet / s;
        }
        for (b, _) in &self.bodies {
            let f = b.length / b.d_max.max(1e-9);
            let ff = 1.0 + 60.0 / f.powi(3) + f / 400.0;
            cd += skin_friction(v * b.length / nu, mach) * ff * b.wetted / s;
        }
        Ok(cd)
    }

    /// Oswald efficiency e = 1.78 (1 − 0.045 A^0.68) − 0.64 (R eq. 12.49), clamped to 0.5…1.
    pub fn oswald(&self) -> f64 {
        (1.78 * (1.0 - 0.045 * self.wing.aspect.powf(0.68)) - 0.64).clamp(0.5, 1.0)
    }

    /// Increments the vortex lattice cannot produce (fuselage, wing–body, profile drag, α̇),
    /// to be added to lattice results: keys Cma, Cnb, CYb, Clb, CD (CD0), CLadot, Cmadot.
    pub fn fuselage_increments(&self, mach: f64, altitude: f64) -> Result<(Table, Sources)> {
        let mut t = Table::new();
        let mut s = Sources::new();
        t.insert("Cma".into(), self.cm_alpha_fuselage(mach));
        s.insert(
            "Cma".into(),
            "vlm + fuselage (Multhopp, Nelson eq. 2.45)".into(),
        );
        t.insert("Cnb".into(), self.cn_beta_fuselage());
        s.insert("Cnb".into(), "vlm + fuselage (Munk slender body)".into());
        t.insert("CYb".into(), self.cy_beta_body());
        s.insert(
            "CYb".into(),
            "vlm + body side force (DATCOM 5.2.1.1)".into(),
        );
        t.insert("Clb".into(), self.cl_beta_wing_body());
        s.insert(
            "Clb".into(),
            "vlm + wing height on body (Roskam VI eq. 10.34)".into(),
        );
        t.insert("CD".into(), self.cd0(mach, altitude)?);
        s.insert(
            "CD".into(),
            "vlm induced drag + zero-lift drag build-up (Raymer §12.5)".into(),
        );
        let (ad, md) = self.alpha_dot(mach);
        t.insert("CLadot".into(), ad);
        t.insert("Cmadot".into(), md);
        s.insert(
            "CLadot".into(),
            "datcom downwash lag (Nelson eq. 3.39)".into(),
        );
        s.insert(
            "Cmadot".into(),
            "datcom downwash lag (Nelson eq. 3.40)".into(),
        );
        Ok((t, s))
    }

    fn tail_params(&self, mach: f64) -> Option<(f64, f64, f64, f64)> {
        // (CLα_H, η S_H/S, l_H (ac to ref, m), α0_H)
        let h = self.htail?;
        let a = lift_slope(h.aspect, h.sweep_c2, mach, 1.0);
        Some((
            a,
            self.eta_h() * h.area / self.geom.reference.area,
            h.x_ac() - self.geom.xref[0],
            h.alpha0,
        ))
    }

    /// α̇ derivatives from the downwash lag (N eqs. 3.39–3.40): CLα̇ = 2 η V_H CLα_H dε/dα,
    /// Cmα̇ = −2 η V_H CLα_H (l_H/c̄) dε/dα, V_H = S_H l_H/(S c̄).
    pub fn alpha_dot(&self, mach: f64) -> (f64, f64) {
        let c = self.geom.reference.chord;
        match self.tail_params(mach) {
            Some((a, es, lh, _)) => {
                let de = self.downwash_gradient(mach);
                let vh = es * lh / c;
                (2.0 * vh * a * de, -2.0 * vh * a * (lh / c) * de)
            }
            None => (0.0, 0.0),
        }
    }

    /// Fin contributions: (CYβ_v, z_v (ac height above ref, m), l_v (ac behind ref, m)).
    /// CYβ_v = −CLα_v,eff (S_v/S) η_v(1 + dσ/dβ), with η_v(1 + dσ/dβ) = 0.724 + 3.06 (S_v/S)/(1 +
    /// cos Λc/4) + 0.4 z_w/z_f + 0.009 A_w (N eq. 4.34; z_w/z_f taken 0).
    fn fins(&self, mach: f64) -> Vec<(f64, f64, f64)> {
        let r = &self.geom.reference;
        self.vtails
            .iter()
            .map(|v| {
                let a = lift_slope(self.fin_aspect(v), v.sweep_c2, mach, 1.0);
                let sv = v.area / r.area;
                let side =
                    0.724 + 3.06 * sv / (1.0 + self.wing.sweep_c4.cos()) + 0.009 * self.wing.aspect;
                // fin aerodynamic centre: quarter MAC, at the chord-weighted height (MAC height)
                let zv = v.z_mean - self.geom.xref[2];
                let lv = v.x_ac() - self.geom.xref[0];
                (-a * sv * side, zv, lv)
            })
            .collect()
    }

    /// The full semi-empirical derivative set at Mach `mach`, angle of attack `alpha` (rad),
    /// altitude `altitude` (m, for the Reynolds number): the 21 keys of the linear model file,
    /// per-control tables (CL, CD, CY, Cl, Cm, Cn per rad, strip integral), and labels.
    pub fn evaluate(
        &self,
        mach: f64,
        alpha: f64,
        altitude: f64,
    ) -> Result<(Table, BTreeMap<String, Table>, Sources, Table)> {
        let r = &self.geom.reference;
        let (s, b, c) = (r.area, r.span, r.chord);
        let w = &self.wing;
        let mut t = Table::new();
        let mut src = Sources::new();
        let mut put = |t: &mut Table, k: &str, v: f64, how: &str| {
            t.insert(k.into(), v);
            src.insert(k.into(), how.into());
        };
        let aw = self.wing_slope(mach);
        let kwb = self.k_wb();
        let sw = w.area / s;
        let deda = self.downwash_gradient(mach);
        let x_ref = self.geom.xref[0];
        let cla_w = kwb * aw * sw;
        let cl_w = cla_w * (alpha - w.alpha0);
        let cm_ac_w = {
            let g = self
                .geom
                .surfaces
                .iter()
                .find(|q| q.role == SurfaceRole::Wing);
            let cm2d = g
                .map(|q| {
                    q.sections
                        .iter()
                        .map(|s| s.camber.cm_quarter())
                        .sum::<f64>()
                        / q.sections.len() as f64
                })
                .unwrap_or(0.0);
            cm2d * (w.aspect * w.sweep_c4.cos().powi(2)) / (w.aspect + 2.0 * w.sweep_c4.cos())
        };
        let (mut cla, mut cl, mut cma, mut cm) = (
            cla_w,
            cl_w,
            cla_w * (x_ref - w.x_ac()) / c,
            cm_ac_w * w.mac / c * sw + cl_w * (x_ref - w.x_ac()) / c,
        );
        let (mut clq, mut cmq) = (0.0, 0.0);
        // wing pitch damping (DATCOM 7.1.1.1, low speed): x̄ = distance from the reference point
        // to the wing aerodynamic centre, positive for the a.c. aft of it, over c̄
        let xb = (w.x_ac() - x_ref) / c;
        let (cl4, tl) = (w.sweep_c4.cos(), w.sweep_c4.tan());
        let a = w.aspect;
        clq += (0.5 + 2.0 * xb) * cla_w;
        cmq += -aw
            * sw
            * cl4
            * ((a * (2.0 * xb * xb + 0.5 * xb)) / (a + 2.0 * cl4)
                + a.powi(3) * tl * tl / (24.0 * (a + 6.0 * cl4))
                + 1.0 / 8.0);
        if let Some((ah, es, lh, a0h)) = self.tail_params(mach) {
            let eps = deda * (alpha - w.alpha0);
            let clh = es * ah * (alpha - eps - a0h);
            cla += es * ah * (1.0 - deda);
            cl += clh;
            cma += -es * ah * (1.0 - deda) * lh / c;
            cm += -clh * lh / c;
            clq += 2.0 * es * ah * lh / c;
            cmq += -2.0 * es * ah * (lh / c) * (lh / c);
        }
        let cmf = self.cm_alpha_fuselage(mach);
        cma += cmf;
        cm += cmf * alpha;
        put(
            &mut t,
            "CL",
            cl,
            "datcom: Helmbold CLα × K_WB (Roskam VI eq. 8.31) + tail with DATCOM 4.4.1 downwash",
        );
        put(
            &mut t,
            "CLa",
            cla,
            "datcom: Helmbold/DATCOM 4.1.3.2 wing × K_WB + tail (1 − dε/dα)",
        );
        put(
            &mut t,
            "Cma",
            cma,
            "datcom: wing-body + tail arm + fuselage Multhopp (Nelson eq. 2.45)",
        );
        put(
            &mut t,
            "CLq",
            clq,
            "datcom 7.1.1.1 wing + 2 η V_H CLα_H tail (Nelson eq. 3.43)",
        );
        put(
            &mut t,
            "Cmq",
            cmq,
            "datcom 7.1.1.1 wing + −2 η V_H CLα_H l_H/c̄ tail (Nelson eq. 3.44)",
        );
        let (ad, md) = self.alpha_dot(mach);
        put(
            &mut t,
            "CLadot",
            ad,
            "datcom downwash lag (Nelson eq. 3.39)",
        );
        put(
            &mut t,
            "Cmadot",
            md,
            "datcom downwash lag (Nelson eq. 3.40)",
        );
        let cd0 = self.cd0(mach, altitude)?;
        let k = 1.0 / (PI * w.aspect * self.oswald());
        put(
            &mut t,
            "CD",
            cd0 + k * cl * cl,
            "datcom: CD0 build-up (Raymer §12.5) + CL²/(π A e), Raymer eq. 12.49",
        );
        put(
            &mut t,
            "CDa",
            2.0 * k * cl * cla,
            "datcom: 2 CL CLα/(π A e)",
        );
        // Lateral-directional.
        let lam = w.taper;
        let gam = w.dihedral;
        let mut cyb = -0.0001 * gam.to_degrees().abs() * 57.3 * sw + self.cy_beta_body();
        let mut clb = -aw * sw * gam * (1.0 + 2.0 * lam) / (6.0 * (1.0 + lam))
            - cl_w * w.sweep_c4.tan() * (1.0 + 2.0 * lam) / (3.0 * (1.0 + lam))
            + self.cl_beta_wing_body();
        let xbar = (w.x_ac() - x_ref) / c;
        let cnb_w = cl_w
            * cl_w
            * (1.0 / (4.0 * PI * a)
                - tl / (PI * a * (a + 4.0 * cl4))
                    * (cl4 - a / 2.0 - a * a / (8.0 * cl4) + 6.0 * xbar * w.sweep_c4.sin() / a));
        let mut cnb = cnb_w + self.cn_beta_fuselage();
        // Wing roll damping: Prandtl's lifting line for the elliptic wing in roll,
        // Cl_p = −πA/(4(A + 4)), with the DATCOM similarity form β Cl_p = f(βA) for Mach and
        // cos Λc/4 sweep scaling (A → A/cos Λ in the induced term); referred to S and b.
        let beta_m = (1.0 - mach * mach).sqrt();
        let mut clp = -(PI * a * cl4 / 4.0) / (beta_m * a + 4.0 * cl4) * sw * (w.span / b).powi(2);
        if let Some(h) = self.htail {
            let ah = lift_slope(h.aspect, h.sweep_c2, mach, 1.0);
            clp += -ah * (h.area / s) * (h.span / b).powi(2) * (1.0 + 3.0 * h.taper)
                / (12.0 * (1.0 + h.taper));
        }
        let mut cnp = -cl_w / 8.0;
        let mut clr = cl_w / 4.0;
        let mut cnr = -0.3 * cd0 - 0.02 * cl * cl;
        let (mut cyp, mut cyr) = (0.0, 0.0);
        let (ca, sa) = (alpha.cos(), alpha.sin());
        for (cyv, zv, lv) in self.fins(mach) {
            let zs = zv * ca - lv * sa;
            let ls = lv * ca + zv * sa;
            cyb += cyv;
            clb += cyv * zs / b;
            cnb += -cyv * ls / b;
            cyp += 2.0 * cyv * zs / b;
            clp += 2.0 * cyv * (zs / b).powi(2);
            cnp += -2.0 * cyv * ls * zs / (b * b);
            cyr += -2.0 * cyv * ls / b;
            clr += -2.0 * cyv * ls * zs / (b * b);
            cnr += 2.0 * cyv * (ls / b).powi(2);
        }
        put(
            &mut t,
            "CYb",
            cyb,
            "datcom: fin (Nelson eq. 4.34 sidewash) + body (DATCOM 5.2.1.1) + wing dihedral",
        );
        put(&mut t, "Clb", clb, "datcom: strip theory dihedral and sweep (Nelson §4.5) + wing height (Roskam VI eq. 10.34) + fin arm");
        put(
            &mut t,
            "Cnb",
            cnb,
            "datcom: wing (DATCOM 5.1.2.1) + fuselage Munk + fin arm (Nelson eq. 4.34)",
        );
        put(&mut t, "Clp", clp, "datcom: lifting-line roll damping −πA cosΛ/(4(βA + 4 cosΛ)) (Prandtl; DATCOM 7.1.2.2 similarity) + tailplane strips + fin kinematics");
        put(
            &mut t,
            "Cnp",
            cnp,
            "datcom: −CL/8 (Nelson §5.5) + fin kinematics",
        );
        put(
            &mut t,
            "Clr",
            clr,
            "datcom: CL/4 strip theory (Nelson §5.5) + fin kinematics",
        );
        put(&mut t, "Cnr", cnr, "datcom: wing −0.3 CD0 − 0.02 CL² (Roskam VI fig. 10.44 typical) + fin −2 CYβ_v (l_v/b)²");
        put(&mut t, "CYp", cyp, "datcom: fin kinematics 2 CYβ_v z_v/b");
        put(&mut t, "CYr", cyr, "datcom: fin kinematics −2 CYβ_v l_v/b");
        // Controls: strip integral of Δc_l = CLα_surface τ(x_hinge) δ along the strip normal.
        let mut controls = BTreeMap::new();
        for (ci, name) in self.controls.iter().enumerate() {
            let mut f = [0.0; 3];
            let mut m = [0.0; 3];
            for st in &self.strips {
                for &(i, gain, xh, d) in &st.controls {
                    if i != ci {
                        continue;
                    }
                    let _ = gain;
                    let p = self.planforms[st.surface];
                    let (asurf, eta) = match p.role {
                        SurfaceRole::Vtail => {
                            (lift_slope(self.fin_aspect(&p), p.sweep_c2, mach, 1.0), 1.0)
                        }
                        SurfaceRole::Htail => {
                            (lift_slope(p.aspect, p.sweep_c2, mach, 1.0), self.eta_h())
                        }
                        _ => (lift_slope(p.aspect, p.sweep_c2, mach, 1.0), 1.0),
                    };
                    let mag =
                        0.5 * st.chord * st.width * asurf * eta * flap_effectiveness(xh) * d[0];
                    let fi = lattice::scale(st.normal0, mag);
                    let at = lattice::add(st.le, [0.25 * st.chord, 0.0, 0.0]);
                    f = lattice::add(f, fi);
                    m = lattice::add(m, lattice::cross(lattice::sub(at, self.geom.xref), fi));
                }
            }
            let co = lattice::stability_coefficients(f, m, alpha, r, 0.5);
            let mut ct = Table::new();
            ct.insert("CL".into(), co.cl);
            ct.insert("CD".into(), 2.0 * k * cl * co.cl);
            ct.insert("CY".into(), co.cy);
            ct.insert("Cl".into(), co.cl_roll);
            ct.insert("Cm".into(), co.cm);
            ct.insert(
                "Cn".into(),
                co.cn
                    + if co.cl_roll != 0.0 {
                        -0.2 * cl * co.cl_roll
                    } else {
                        0.0
                    },
            );
            controls.insert(super::canonical_control_name(name), ct);
        }
        src.insert("controls".into(), "datcom: strip integral of CLα τ δ (Glauert flap effectiveness) per strip; CD by induced-drag coupling; adverse yaw −0.2 CL Clδ (Nelson §5.4)".into());
        let mut extra = Table::new();
        extra.insert("Cm".into(), cm);
        extra.insert("CD0".into(), cd0);
        extra.insert("Xnp".into(), x_ref - cma / cla * c);
        extra.insert("downwash_gradient".into(), deda);
        Ok((t, controls, src, extra))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lamb's apparent-mass coefficients of prolate spheroids ("Hydrodynamics", 6th ed., §373
    /// table): l/d = 4: k1 = 0.082, k2 = 0.860; l/d = 6: 0.045, 0.918; l/d = 10: 0.021, 0.960.
    /// Tolerance 0.003 (three-figure table).
    #[test]
    fn munk_factor_matches_lamb_table() {
        for (f, k) in [
            (4.0, 0.860 - 0.082),
            (6.0, 0.918 - 0.045),
            (10.0, 0.960 - 0.021),
        ] {
            let v = munk_k2_minus_k1(f);
            assert!((v - k).abs() < 0.003, "l/d = {f}: {v} vs {k}");
        }
    }

    /// Turbulent flat plate at Re = 1e7, M = 0: Prandtl–Schlichting Cf = 0.455/(log10 Re)^2.58 =
    /// 0.00301 (Schlichting, "Boundary-Layer Theory", eq. 21.16; tabulated 0.0030); 1 %.
    /// Compressibility factor at M = 0.8: (1 + 0.144·0.64)^−0.65 = 0.9437 (Raymer eq. 12.27).
    #[test]
    fn skin_friction_prandtl_schlichting() {
        let cf = skin_friction(1e7, 0.0);
        assert!((cf / 0.00301 - 1.0).abs() < 0.01, "{cf}");
        assert!((skin_friction(1e7, 0.8) / cf - 0.9437).abs() < 1e-3);
    }

    /// Glauert plain-flap effectiveness: τ = 1 for a full-chord "flap" (the whole section
    /// rotates), 0 at the trailing edge, and 0.609 for a 25 % chord flap (thin-airfoil theory,
    /// Anderson "Fundamentals of Aerodynamics" §4.9 example); 0.002.
    #[test]
    fn flap_effectiveness_thin_airfoil() {
        assert!((flap_effectiveness(0.0) - 1.0).abs() < 1e-12);
        assert!(flap_effectiveness(1.0).abs() < 1e-12);
        assert!(
            (flap_effectiveness(0.75) - 0.609).abs() < 0.002,
            "{}",
            flap_effectiveness(0.75)
        );
    }

    /// Sutherland viscosity at 288.15 K: 1.7894e-5 Pa s (ISA 1976 table); 0.1 %.
    #[test]
    fn sutherland_sea_level() {
        assert!((viscosity(288.15) / 1.7894e-5 - 1.0).abs() < 1e-3);
    }
}
