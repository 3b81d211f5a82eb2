//! Aircraft B (Bristol Dynamical Systems Toolbox equations) through the library API: the
//! branch in aileron at elevator −3° is symmetric (δa → −δa, β, p, r → −β, −p, −r), and its
//! Hopf point at |δa| = 26.319° (found also by the independent Python continuation of
//! `aerostab-cli/tests/continue_cli.rs`) is supercritical: time integration (RK4, 4 ms, 4000 s: the growth rate is only 0.09 s⁻¹ per degree) just past
//! it settles on a small limit cycle whose amplitude grows like √Δμ, within 10 %.

use aerostab::continuation::mehra_b::{MehraB, MehraBField, MehraControl};
use aerostab::continuation::{
    continue_equilibria, equilibrium, BifurcationKind, Settings, VectorField,
};

fn field() -> MehraBField {
    MehraBField {
        base: MehraB {
            aileron: 0.0,
            elevator: (-3f64).to_radians(),
        },
        parameter: MehraControl::Aileron,
    }
}

fn branch() -> aerostab::continuation::Branch {
    let f = field();
    let s = Settings {
        mu_min: (-45f64).to_radians(),
        mu_max: 45f64.to_radians(),
        ds_initial: 0.005,
        ds_max: 0.02,
        max_points: 20000,
        ..Settings::default()
    };
    continue_equilibria(&f, &f.base.symmetric_trim(), 0.0, &s).unwrap()
}

#[test]
fn branch_is_symmetric_and_hopf_supercritical() {
    let b = branch();
    let mut params: Vec<(BifurcationKind, f64)> = b
        .bifurcations
        .iter()
        .map(|x| (x.kind, x.parameter.to_degrees()))
        .collect();
    println!("{params:?}");
    params.sort_by(|a, b| a.1.total_cmp(&b.1));
    let n = params.len();
    assert_eq!(n, 6);
    for i in 0..n {
        assert_eq!(params[i].0, params[n - 1 - i].0);
        assert!((params[i].1 + params[n - 1 - i].1).abs() < 1e-6);
    }
    for h in b
        .bifurcations
        .iter()
        .filter(|x| x.kind == BifurcationKind::Hopf)
    {
        assert!(h.lyapunov.unwrap() < 0.0, "supercritical");
        assert!((h.frequency.unwrap() - 2.33316).abs() < 1e-4);
    }
}

fn rk4(f: &MehraBField, x: &mut [f64; 5], mu: f64, dt: f64) {
    let eval = |y: &[f64; 5]| {
        let mut o = [0.0; 5];
        f.rates(y, mu, &mut o);
        o
    };
    let add = |y: &[f64; 5], k: &[f64; 5], h: f64| std::array::from_fn(|i| y[i] + h * k[i]);
    let k1 = eval(x);
    let k2 = eval(&add(x, &k1, dt / 2.0));
    let k3 = eval(&add(x, &k2, dt / 2.0));
    let k4 = eval(&add(x, &k3, dt));
    for i in 0..5 {
        x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/// Peak-to-peak of β (rad) over the last 20 s of a 4000 s run from the equilibrium plus a kick.
fn cycle_amplitude(mu_deg: f64, x_eq: &[f64]) -> f64 {
    let f = field();
    let mu = mu_deg.to_radians();
    let mut x = [0.0; 5];
    x.copy_from_slice(x_eq);
    x[1] += 1e-3;
    let dt = 4e-3;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let steps = (4000.0 / dt) as usize;
    for k in 0..steps {
        rk4(&f, &mut x, mu, dt);
        if k > steps - (20.0 / dt) as usize {
            lo = lo.min(x[1]);
            hi = hi.max(x[1]);
        }
    }
    hi - lo
}

#[test]
fn limit_cycle_amplitude_grows_like_sqrt_distance() {
    let b = branch();
    let h = b
        .bifurcations
        .iter()
        .find(|x| x.kind == BifurcationKind::Hopf && x.parameter < 0.0)
        .unwrap();
    let mu_h = h.parameter.to_degrees();
    // Unstable side: the branch is stable between the two Hopf points (|δa| < 26.3°).
    let f = field();
    let amps: Vec<(f64, f64)> = [0.02, 0.08]
        .iter()
        .map(|d| {
            let mu = mu_h - d;
            let xe = equilibrium(&f, &h.state, mu.to_radians()).unwrap();
            (*d, cycle_amplitude(mu, &xe))
        })
        .collect();
    println!("Hopf at {mu_h:.5}°; amplitudes (Δμ deg, β peak-to-peak rad): {amps:?}");
    assert!(
        amps[0].1 > 1e-4,
        "a limit cycle exists past a supercritical Hopf"
    );
    let ratio = amps[1].1 / amps[0].1;
    println!("ratio {ratio:.4} vs √4 = 2");
    assert!((ratio - 2.0).abs() < 0.2, "amplitude ratio {ratio}");
}
