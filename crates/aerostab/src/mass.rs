//! [`MassProperties`]: THE mass and inertia type of the library (mass, Ixx, Iyy, Izz, Ixz),
//! used by every aircraft model (nonlinear tables, JSBSim, stability-derivative models,
//! geometry) and by the rigid-body equations.
//!
//! Body axes x forward, y right, z down unless the user of the type states otherwise (the
//! linear models keep it in stability axes, see [`crate::linear::LinearModel::mass_in`]; the
//! rotation between the two is [`MassProperties::body_to_stability`], Etkin & Reid §4). Ixz
//! is the product of inertia ∫ x z dm (Stevens & Lewis sign convention: the inertia tensor's
//! off-diagonal xz term is −Ixz).

use crate::error::{Error, Result};
use serde::Serialize;

/// Mass and inertias in one axis system (body or stability, as stated where used).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MassProperties {
    /// Mass m, kg.
    pub mass: f64,
    /// Roll inertia Ixx, kg m².
    pub ixx: f64,
    /// Pitch inertia Iyy, kg m².
    pub iyy: f64,
    /// Yaw inertia Izz, kg m².
    pub izz: f64,
    /// Product of inertia Ixz = ∫ x z dm, kg m² (J = [[Ixx, −Ixz], [−Ixz, Izz]] in xz).
    pub ixz: f64,
}

impl MassProperties {
    /// The inertia combinations c1…c9 of Stevens & Lewis eq. (1.7-19) (Γ = Ixx Izz − Ixz²):
    /// c1 = ((Iyy − Izz) Izz − Ixz²)/Γ, c2 = (Ixx − Iyy + Izz) Ixz/Γ, c3 = Izz/Γ, c4 = Ixz/Γ,
    /// c5 = (Izz − Ixx)/Iyy, c6 = Ixz/Iyy, c7 = 1/Iyy, c8 = (Ixx (Ixx − Iyy) + Ixz²)/Γ,
    /// c9 = Ixx/Γ (SI).
    pub fn inertia_constants(&self) -> [f64; 9] {
        let (ixx, iyy, izz, ixz) = (self.ixx, self.iyy, self.izz, self.ixz);
        let g = ixx * izz - ixz * ixz;
        [
            ((iyy - izz) * izz - ixz * ixz) / g,
            (ixx - iyy + izz) * ixz / g,
            izz / g,
            ixz / g,
            (izz - ixx) / iyy,
            ixz / iyy,
            1.0 / iyy,
            (ixx * (ixx - iyy) + ixz * ixz) / g,
            ixx / g,
        ]
    }

    /// Checks m, Ixx, Iyy, Izz > 0 and finite and Ixz² < Ixx Izz (positive-definite inertia
    /// tensor); the error names the offending quantity.
    pub fn validate(&self) -> Result<()> {
        for (k, v) in [
            ("mass", self.mass),
            ("ixx", self.ixx),
            ("iyy", self.iyy),
            ("izz", self.izz),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::invalid(
                    k,
                    format!("must be a positive number, got {v}"),
                ));
            }
        }
        if !self.ixz.is_finite() {
            return Err(Error::invalid("ixz", "is not a finite number"));
        }
        if self.ixz * self.ixz >= self.ixx * self.izz {
            return Err(Error::invalid(
                "ixz",
                format!(
                    "Ixz² = {:e} must be smaller than Ixx·Izz = {:e} (inertia tensor not positive definite)",
                    self.ixz * self.ixz,
                    self.ixx * self.izz
                ),
            ));
        }
        Ok(())
    }
}
