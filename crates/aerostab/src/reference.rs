//! [`ReferenceGeometry`]: THE reference geometry of the library (wing area S, span b, mean
//! aerodynamic chord c̄) that nondimensionalises forces and moments: X = q̄S·C_X,
//! L = q̄Sb·C_l, M = q̄Sc̄·C_m, N = q̄Sb·C_n, rates as p b/2V, q c̄/2V, r b/2V (Etkin & Reid,
//! *Dynamics of Flight*, ch. 2). Where a model's moment reference point is needed it is kept
//! beside this type by the model that owns it (the nonlinear tables' `xcg_ref`, a geometry's
//! `xref`).

use serde::Serialize;

/// Reference geometry for the nondimensional coefficients, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReferenceGeometry {
    /// Reference (wing) area S, m².
    pub area: f64,
    /// Reference span b, m.
    pub span: f64,
    /// Mean aerodynamic chord c̄, m.
    pub chord: f64,
}
