//! Linearisation of any [`FlightModel`] about a trim ([`ModelTrim`]): the full model (12
//! rigid-body states plus the model's held states, python-control's `linearize` /
//! JSBSim's `FGLinearization` form ẋ = A x + B u, y = C x + D u) and paper 000's 8-state
//! stability model x = [V, α, q, θ, β, r, p, φ] (eq. 14) with the density frozen at the
//! trim altitude and the held states (engine spool, rpm) quasi-steady.
//!
//! A = ∂f/∂x, B = ∂f/∂u by central differences of [`crate::dynamics::state_rates`], which
//! solves the α̇, β̇ dependence of the forces, so A is the explicit matrix of paper 000's
//! descriptor form A ẋ = B x + C u (S = A⁻¹B of eq. 14–15). Outputs are the states
//! (C = I, D = 0).

use crate::dynamics::{self, ix, RigidState, STATE_NAMES, STATE_UNITS};
use crate::error::{Error, Result};
use crate::flight_model::{AirData, FlightModel, MAX_HELD};
use crate::trim::general::ModelTrim;
use nalgebra::DMatrix;

/// A linear state-space model with named, unit-labelled states, inputs and outputs.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StateSpaceModel {
    /// State matrix, rows/columns in `state_names` order.
    #[serde(serialize_with = "rows")]
    pub a: DMatrix<f64>,
    /// Input matrix, columns in `input_names` order.
    #[serde(serialize_with = "rows")]
    pub b: DMatrix<f64>,
    /// Output matrix.
    #[serde(serialize_with = "rows")]
    pub c: DMatrix<f64>,
    /// Feed-through matrix.
    #[serde(serialize_with = "rows")]
    pub d: DMatrix<f64>,
    /// State names.
    pub state_names: Vec<String>,
    /// State units.
    pub state_units: Vec<String>,
    /// Input names.
    pub input_names: Vec<String>,
    /// Input units.
    pub input_units: Vec<String>,
    /// Output names.
    pub output_names: Vec<String>,
    /// Output units.
    pub output_units: Vec<String>,
    /// State values at the trim (SI).
    pub x0: Vec<f64>,
    /// Input values at the trim.
    pub u0: Vec<f64>,
    /// Some evaluation used data outside its range.
    pub out_of_data: bool,
}

impl StateSpaceModel {
    /// Index of the state named `name`.
    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.state_names.iter().position(|n| n == name)
    }
    /// The square sub-block of A on the states `names` (in that order).
    pub fn sub_block(&self, names: &[&str]) -> Result<DMatrix<f64>> {
        let idx: Vec<usize> = names
            .iter()
            .map(|n| {
                self.state_index(n)
                    .ok_or_else(|| Error::invalid("state", format!("no state named {n:?}")))
            })
            .collect::<Result<_>>()?;
        Ok(DMatrix::from_fn(idx.len(), idx.len(), |i, j| {
            self.a[(idx[i], idx[j])]
        }))
    }
}

/// Serialises a matrix as a list of rows (what numpy, pandas and JSON readers expect).
fn rows<S: serde::Serializer>(m: &DMatrix<f64>, s: S) -> std::result::Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = s.serialize_seq(Some(m.nrows()))?;
    for i in 0..m.nrows() {
        let row: Vec<f64> = m.row(i).iter().copied().collect();
        seq.serialize_element(&row)?;
    }
    seq.end()
}

/// Names of paper 000's 8 stability states, in eq. (14) order.
pub const STABILITY_STATES: [&str; 8] = ["V", "alpha", "q", "theta", "beta", "r", "p", "phi"];
const STABILITY_IN_RIGID: [usize; 8] = [
    ix::V,
    ix::ALPHA,
    ix::Q,
    ix::THETA,
    ix::BETA,
    ix::R,
    ix::P,
    ix::PHI,
];

/// Central-difference step for a state or input of magnitude `x`.
fn step(x: f64) -> f64 {
    1e-5 * (1.0 + x.abs())
}

struct Eval<'a, M: FlightModel + ?Sized> {
    model: &'a M,
    nh: usize,
    air: Option<AirData>,
    out: bool,
    /// Re-settle the held states at every perturbed point (quasi-steady engine).
    settle: bool,
}

impl<M: FlightModel + ?Sized> Eval<'_, M> {
    /// Rates of [rigid(12), held(nh)].
    fn rates(&mut self, x: &RigidState, u: &[f64], h: &[f64]) -> Result<Vec<f64>> {
        let mut held = [0.0; MAX_HELD];
        held[..self.nh].copy_from_slice(&h[..self.nh]);
        if self.settle && self.nh > 0 {
            let air = match self.air {
                Some(a) => a,
                None => self.model.air(x[ix::ALT])?,
            };
            let mut c = crate::flight_model::FlightCondition::steady(
                air,
                x[ix::V],
                x[ix::ALPHA],
                x[ix::BETA],
            );
            c.p = x[ix::P];
            c.q = x[ix::Q];
            c.r = x[ix::R];
            held = self.model.steady_held(&c, u);
        }
        let r = dynamics::state_rates(self.model, x, u, &held[..self.nh], self.air.as_ref())?;
        self.out |= r.forces.out_of_data;
        let mut v: Vec<f64> = r.rigid.iter().copied().collect();
        v.extend_from_slice(&r.held[..self.nh]);
        Ok(v)
    }
}

/// Full linearisation about `trim`: states [`STATE_NAMES`] + the model's held states, inputs
/// the model's controls, air data from the model's atmosphere at each perturbed altitude.
pub fn linearise_full<M: FlightModel + ?Sized>(
    model: &M,
    trim: &ModelTrim,
) -> Result<StateSpaceModel> {
    let nh = model.held_states().len().min(MAX_HELD);
    let n = 12 + nh;
    let x0 = trim.rigid_state();
    let u0 = trim.controls.clone();
    let mut h0 = [0.0; MAX_HELD];
    h0[..nh].copy_from_slice(&trim.held[..nh]);
    let mut ev = Eval {
        model,
        nh,
        air: None,
        out: false,
        settle: false,
    };
    let nu = u0.len();
    let mut a = DMatrix::zeros(n, n);
    for k in 0..n {
        let base = if k < 12 { x0[k] } else { h0[k - 12] };
        let d = step(base);
        let mut col = Vec::new();
        for s in [1.0, -1.0] {
            let mut x = x0;
            let mut h = h0;
            if k < 12 {
                x[k] += s * d;
            } else {
                h[k - 12] += s * d;
            }
            col.push(ev.rates(&x, &u0, &h)?);
        }
        for i in 0..n {
            a[(i, k)] = (col[0][i] - col[1][i]) / (2.0 * d);
        }
    }
    let mut b = DMatrix::zeros(n, nu);
    for k in 0..nu {
        let d = step(u0[k]);
        let mut col = Vec::new();
        for s in [1.0, -1.0] {
            let mut u = u0.clone();
            u[k] += s * d;
            col.push(ev.rates(&x0, &u, &h0)?);
        }
        for i in 0..n {
            b[(i, k)] = (col[0][i] - col[1][i]) / (2.0 * d);
        }
    }
    let mut state_names: Vec<String> = STATE_NAMES.iter().map(|s| s.to_string()).collect();
    let mut state_units: Vec<String> = STATE_UNITS.iter().map(|s| s.to_string()).collect();
    for h in &model.held_states()[..nh] {
        state_names.push(h.name.clone());
        state_units.push(h.unit.clone());
    }
    let mut x0v: Vec<f64> = x0.iter().copied().collect();
    x0v.extend_from_slice(&h0[..nh]);
    Ok(finish(
        a,
        b,
        state_names,
        state_units,
        model,
        x0v,
        u0,
        ev.out,
    ))
}

/// Paper 000's 8-state model about `trim`: x = [`STABILITY_STATES`], density frozen at the
/// trim, inputs the model's controls. The held states are quasi-steady: re-settled at
/// every perturbed point ([`FlightModel::steady_held`]), as JSBSim's `FGLinearization`
/// re-converges engine rpm and spool at each point (for the tabulated F-16, power at
/// gearing(throttle): paper 000's frozen engine).
pub fn linearise_stability<M: FlightModel + ?Sized>(
    model: &M,
    trim: &ModelTrim,
) -> Result<StateSpaceModel> {
    let nh = model.held_states().len().min(MAX_HELD);
    let x0 = trim.rigid_state();
    let u0 = trim.controls.clone();
    let mut h0 = [0.0; MAX_HELD];
    h0[..nh].copy_from_slice(&trim.held[..nh]);
    let mut ev = Eval {
        model,
        nh,
        air: Some(trim.air),
        out: false,
        settle: true,
    };
    let nu = u0.len();
    let mut a = DMatrix::zeros(8, 8);
    for (k, &ik) in STABILITY_IN_RIGID.iter().enumerate() {
        let d = step(x0[ik]);
        let mut xp = x0;
        let mut xm = x0;
        xp[ik] += d;
        xm[ik] -= d;
        let fp = ev.rates(&xp, &u0, &h0)?;
        let fm = ev.rates(&xm, &u0, &h0)?;
        for (i, &ii) in STABILITY_IN_RIGID.iter().enumerate() {
            a[(i, k)] = (fp[ii] - fm[ii]) / (2.0 * d);
        }
    }
    let mut b = DMatrix::zeros(8, nu);
    for k in 0..nu {
        let d = step(u0[k]);
        let mut up = u0.clone();
        let mut um = u0.clone();
        up[k] += d;
        um[k] -= d;
        let fp = ev.rates(&x0, &up, &h0)?;
        let fm = ev.rates(&x0, &um, &h0)?;
        for (i, &ii) in STABILITY_IN_RIGID.iter().enumerate() {
            b[(i, k)] = (fp[ii] - fm[ii]) / (2.0 * d);
        }
    }
    let names = STABILITY_STATES.iter().map(|s| s.to_string()).collect();
    let units = STABILITY_IN_RIGID
        .iter()
        .map(|&i| STATE_UNITS[i].to_string())
        .collect();
    let x0v = STABILITY_IN_RIGID.iter().map(|&i| x0[i]).collect();
    Ok(finish(a, b, names, units, model, x0v, u0, ev.out))
}

#[allow(clippy::too_many_arguments)]
fn finish<M: FlightModel + ?Sized>(
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    state_names: Vec<String>,
    state_units: Vec<String>,
    model: &M,
    x0: Vec<f64>,
    u0: Vec<f64>,
    out_of_data: bool,
) -> StateSpaceModel {
    let n = a.nrows();
    let nu = b.ncols();
    StateSpaceModel {
        c: DMatrix::identity(n, n),
        d: DMatrix::zeros(n, nu),
        a,
        b,
        output_names: state_names.clone(),
        output_units: state_units.clone(),
        state_names,
        state_units,
        input_names: model.controls().iter().map(|c| c.name.clone()).collect(),
        input_units: model.controls().iter().map(|c| c.unit.clone()).collect(),
        x0,
        u0,
        out_of_data,
    }
}

/// The 8-state model of [`linearise_stability`] in the fixed-size form of
/// [`super::Linearisation`] (B columns: elevator, throttle, aileron, rudder, the model's
/// first control of each [`ControlRole`], zero when it has none), so
/// [`super::stability`] names its modes with the same rules as every other path.
pub fn to_linearisation<M: FlightModel + ?Sized>(
    model: &M,
    lin: &StateSpaceModel,
) -> Result<super::Linearisation> {
    use crate::flight_model::ControlRole;
    if lin.a.nrows() != 8
        || lin.a.ncols() != 8
        || lin
            .state_names
            .iter()
            .map(|s| s.as_str())
            .ne(STABILITY_STATES)
    {
        return Err(Error::invalid(
            "linearisation",
            "not the 8-state stability model",
        ));
    }
    let a = nalgebra::SMatrix::<f64, 8, 8>::from_fn(|i, j| lin.a[(i, j)]);
    let mut b = nalgebra::SMatrix::<f64, 8, 4>::zeros();
    let roles = [
        ControlRole::Elevator,
        ControlRole::Throttle,
        ControlRole::Aileron,
        ControlRole::Rudder,
    ];
    for (k, role) in roles.iter().enumerate() {
        if let Some(i) = model.control_index(*role) {
            for r in 0..8 {
                b[(r, k)] = lin.b[(r, i)];
            }
        }
    }
    Ok(super::Linearisation {
        a,
        b,
        descriptor: None,
        state_names: crate::eom::STATE8_NAMES,
        input_names: super::INPUT_NAMES,
        x0: crate::eom::State8::from_fn(|k, _| lin.x0[k]),
        out_of_data: lin.out_of_data,
    })
}
