//! The linear model of a geometry at a flight condition: derivatives estimated from the
//! geometry ([`DerivativeTable::from_geometry`]) at Mach M, ISA altitude h and either a given
//! α or the **level-flight α**, where the estimated CL equals W/(q̄S) — found on 0.5° samples of
//! α = −5…20° and interpolated linearly between the two samples that bracket it (an error when
//! no sample pair brackets it). Used by `aerostab modes --geometry` and, through
//! [`crate::linear::DerivativeModel`], by the trims and linearisations of a geometry.

use crate::error::{Error, Result};
use crate::geometry::{Geometry, Method};
use crate::linear::LinearModel;
use crate::wfm::case::{linear_model_from_sample, FlightCase};
use crate::wfm::table::DerivativeTable;

/// The level-flight or given-α linear model of `geom` at Mach `mach`, geopotential altitude
/// `altitude` (m); `alpha` in rad (`None`: level flight). Returns the model and the α used
/// (rad).
pub fn geometry_linear_model(
    geom: &Geometry,
    mach: f64,
    altitude: f64,
    alpha: Option<f64>,
    method: Method,
) -> Result<(LinearModel, f64)> {
    if !(mach.is_finite() && mach > 0.0) {
        return Err(Error::invalid(
            "mach",
            format!("{mach}: must be a positive number"),
        ));
    }
    let alpha = match alpha {
        Some(a) if a.is_finite() => a,
        Some(a) => return Err(Error::invalid("alpha", format!("{a}: not a finite number"))),
        None => level_alpha(geom, mach, altitude, method)?,
    };
    let table = DerivativeTable::from_geometry(geom, &[mach], altitude, &[alpha], method)?;
    let sample = table.at(mach, alpha)?;
    let case = FlightCase {
        mach,
        altitude,
        alpha,
    };
    let (model, _) = linear_model_from_sample(&table, &sample, &case)?;
    Ok((model, alpha))
}

/// The level-flight α (rad) of `geom` at Mach `mach` and altitude `altitude` (module docs).
pub fn level_alpha(geom: &Geometry, mach: f64, altitude: f64, method: Method) -> Result<f64> {
    let alphas: Vec<f64> = (0..=50)
        .map(|i| (-5.0 + 0.5 * i as f64).to_radians())
        .collect();
    let table = DerivativeTable::from_geometry(geom, &[mach], altitude, &alphas, method)?;
    let atm = crate::atmosphere::isa(altitude)?;
    let qbar = atm.dynamic_pressure(atm.speed_from_mach(mach));
    let cl_level = table.mass.mass * crate::units::G0 / (qbar * table.reference.area);
    let cl = |a: f64| -> Result<f64> {
        let s = table.at(mach, a)?;
        s.nondimensional
            .get("CL")
            .copied()
            .ok_or_else(|| Error::invalid("geometry", "the estimate has no CL"))
    };
    for w in alphas.windows(2) {
        let (c0, c1) = (cl(w[0])? - cl_level, cl(w[1])? - cl_level);
        if c0 == 0.0 || c0 * c1 < 0.0 {
            return Ok(w[0] + (w[1] - w[0]) * c0 / (c0 - c1));
        }
    }
    Err(Error::invalid(
        "alpha",
        format!(
            "no level-flight angle of attack in −5…20°: needs CL = {cl_level:.3} at Mach {mach}, {altitude} m; give alpha"
        ),
    ))
}
