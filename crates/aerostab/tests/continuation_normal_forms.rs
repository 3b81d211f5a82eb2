//! Continuation on normal forms with exact bifurcation points (Kuznetsov 2004, §3.2–3.5):
//! located to 1e-6 in the parameter, Hopf frequency and criticality right, and a neutral
//! saddle (real pair ±λ) not reported as a Hopf point.

use aerostab::continuation::{
    continue_equilibria, first_lyapunov, BifurcationKind, FnField, Settings,
};

const TOL: f64 = 1e-6;

fn settings(lo: f64, hi: f64) -> Settings {
    Settings {
        mu_min: lo,
        mu_max: hi,
        ds_initial: 0.01,
        ds_max: 0.05,
        ..Settings::default()
    }
}

fn kinds(b: &aerostab::continuation::Branch) -> Vec<(BifurcationKind, f64)> {
    b.bifurcations
        .iter()
        .map(|x| (x.kind, x.parameter))
        .collect()
}

#[test]
fn saddle_node_fold_at_zero() {
    // ẋ = μ − x²: branch x = ±√μ, fold at μ = 0, x = 0.
    let f = FnField {
        n: 1,
        f: |x: &[f64], mu: f64, o: &mut [f64]| o[0] = mu - x[0] * x[0],
    };
    let b = continue_equilibria(&f, &[1.0], 1.0, &settings(-1.0, 2.0)).unwrap();
    let k = kinds(&b);
    println!("saddle-node: {k:?}");
    assert_eq!(k.len(), 1, "{k:?}");
    assert_eq!(k[0].0, BifurcationKind::Fold);
    assert!(k[0].1.abs() < TOL, "fold at μ = {}", k[0].1);
    assert!(b.bifurcations[0].state[0].abs() < 1e-3);
    // stable upper branch x = +√μ, unstable lower x = −√μ
    for p in &b.points {
        if p.state[0] > 1e-3 {
            assert!(p.stable);
        }
        if p.state[0] < -1e-3 {
            assert!(!p.stable);
        }
    }
}

#[test]
fn transcritical_branch_point_at_zero() {
    // ẋ = μx − x²: branches x = 0 and x = μ cross at μ = 0.
    let f = FnField {
        n: 1,
        f: |x: &[f64], mu: f64, o: &mut [f64]| o[0] = mu * x[0] - x[0] * x[0],
    };
    for start in [0.0, -0.5] {
        let b = continue_equilibria(&f, &[start], -0.5, &settings(-1.0, 1.0)).unwrap();
        let k = kinds(&b);
        println!("transcritical from x = {start}: {k:?}");
        assert_eq!(k.len(), 1, "{k:?}");
        assert_eq!(k[0].0, BifurcationKind::BranchPoint);
        assert!(k[0].1.abs() < TOL, "branch point at μ = {}", k[0].1);
    }
}

#[test]
fn pitchfork_branch_point_at_zero() {
    // ẋ = μx − x³: trivial branch, branch point at μ = 0.
    let f = FnField {
        n: 1,
        f: |x: &[f64], mu: f64, o: &mut [f64]| o[0] = mu * x[0] - x[0].powi(3),
    };
    let b = continue_equilibria(&f, &[0.0], -0.5, &settings(-1.0, 1.0)).unwrap();
    let k = kinds(&b);
    println!("pitchfork: {k:?}");
    assert_eq!(k.len(), 1, "{k:?}");
    assert_eq!(k[0].0, BifurcationKind::BranchPoint);
    assert!(k[0].1.abs() < TOL);
    // In 2D with a decoupled stable direction, the same.
    let f2 = FnField {
        n: 2,
        f: |x: &[f64], mu: f64, o: &mut [f64]| {
            o[0] = mu * x[0] - x[0].powi(3) + 0.3 * x[1];
            o[1] = -2.0 * x[1];
        },
    };
    let b = continue_equilibria(&f2, &[0.0, 0.0], -0.5, &settings(-1.0, 1.0)).unwrap();
    let k = kinds(&b);
    assert_eq!(k.len(), 1, "{k:?}");
    assert!(k[0].1.abs() < TOL);
}

fn hopf_field(sigma: f64, omega: f64) -> FnField<impl Fn(&[f64], f64, &mut [f64])> {
    // Hopf normal form, ż = (μ + iω) z + σ z|z|², with an extra stable state.
    FnField {
        n: 3,
        f: move |x: &[f64], mu: f64, o: &mut [f64]| {
            let r2 = x[0] * x[0] + x[1] * x[1];
            o[0] = mu * x[0] - omega * x[1] + sigma * x[0] * r2;
            o[1] = omega * x[0] + mu * x[1] + sigma * x[1] * r2;
            o[2] = -1.5 * x[2] + x[0] * x[1];
        },
    }
}

#[test]
fn hopf_super_and_subcritical() {
    for (sigma, omega) in [(-1.0, 1.0), (1.0, 1.0), (-0.5, 2.5)] {
        let f = hopf_field(sigma, omega);
        let b = continue_equilibria(&f, &[0.0, 0.0, 0.0], -0.4, &settings(-1.0, 1.0)).unwrap();
        let k = kinds(&b);
        println!("Hopf σ = {sigma}, ω = {omega}: {k:?}");
        assert_eq!(k.len(), 1, "{k:?}");
        let h = &b.bifurcations[0];
        assert_eq!(h.kind, BifurcationKind::Hopf);
        assert!(h.parameter.abs() < TOL, "Hopf at μ = {}", h.parameter);
        let w = h.frequency.unwrap();
        assert!((w - omega).abs() < 1e-6, "ω = {w}");
        // With ⟨q, q⟩ = 1 (q = (1, −i)/√2, so x₁ + ix₂ = √2 z in Kuznetsov's coordinate z),
        // ż = iωz + 2σ z|z|²: c₁ = 2σ and l₁ = Re c₁ / ω = 2σ/ω exactly.
        let l1 = h.lyapunov.unwrap();
        println!("  ω = {w:.9}, l1 = {l1:.6} (exact {})", 2.0 * sigma / omega);
        assert!((l1 - 2.0 * sigma / omega).abs() < 1e-4, "l1 = {l1}");
    }
}

#[test]
fn lyapunov_coefficient_of_a_rotated_normal_form() {
    // The supercritical normal form in coordinates x = T u with a non-orthogonal T: the sign
    // of l1 is invariant (its value depends on the normalisation of q).
    let t = [[1.0, 0.5], [0.2, 1.0]];
    let det = t[0][0] * t[1][1] - t[0][1] * t[1][0];
    let ti = [
        [t[1][1] / det, -t[0][1] / det],
        [-t[1][0] / det, t[0][0] / det],
    ];
    let f = FnField {
        n: 2,
        f: move |x: &[f64], mu: f64, o: &mut [f64]| {
            let u = [
                ti[0][0] * x[0] + ti[0][1] * x[1],
                ti[1][0] * x[0] + ti[1][1] * x[1],
            ];
            let r2 = u[0] * u[0] + u[1] * u[1];
            let du = [mu * u[0] - u[1] - u[0] * r2, u[0] + mu * u[1] - u[1] * r2];
            o[0] = t[0][0] * du[0] + t[0][1] * du[1];
            o[1] = t[1][0] * du[0] + t[1][1] * du[1];
        },
    };
    let (w, l1) = first_lyapunov(&f, &[0.0, 0.0], 0.0).unwrap();
    println!("transformed: ω = {w}, l1 = {l1}");
    assert!((w - 1.0).abs() < 1e-6);
    assert!(l1 < -0.1);
}

#[test]
fn neutral_saddle_is_not_a_hopf_point() {
    // ẋ = μx + y, ẏ = x + x²y: at the origin f_x = [[μ, 1], [1, 0]]: eigenvalues
    // (μ ± √(μ² + 4))/2, real, sum μ: the bialternate test function crosses zero at μ = 0
    // with λ = ±1 (a neutral saddle), which is not a Hopf point.
    let f = FnField {
        n: 2,
        f: |x: &[f64], mu: f64, o: &mut [f64]| {
            o[0] = mu * x[0] + x[1];
            o[1] = x[0] + x[0] * x[0] * x[1];
        },
    };
    let b = continue_equilibria(&f, &[0.0, 0.0], -0.5, &settings(-1.0, 1.0)).unwrap();
    let k = kinds(&b);
    println!("neutral saddle: {k:?}");
    assert!(
        k.iter().all(|(kind, _)| *kind != BifurcationKind::Hopf),
        "{k:?}"
    );
    assert!(b.points.iter().all(|p| !p.stable));
}

#[test]
fn lyapunov_coefficient_with_quadratic_terms() {
    // ẋ = μx − y + x² + xy + σx(x² + y²), ẏ = x + μy + xy + σy(x² + y²). Guckenheimer &
    // Holmes (1983) eq. (3.4.11) for ẋ = −ωy + f, ẏ = ωx + g gives
    // a = (f_xxx + f_xyy + g_xxy + g_yyy)/16 + [f_xy(f_xx + f_yy) − g_xy(g_xx + g_yy)
    //     − f_xx g_xx + f_yy g_yy]/(16ω) = σ + 1/8, and l₁ = 2a/ω with ⟨q, q⟩ = 1 (as for the
    // normal form above). The quadratic terms make σ = −0.05 subcritical.
    for (sigma, exact) in [(-0.05, 0.15), (-0.3, -0.35)] {
        let f = FnField {
            n: 2,
            f: move |x: &[f64], mu: f64, o: &mut [f64]| {
                let r2 = x[0] * x[0] + x[1] * x[1];
                o[0] = mu * x[0] - x[1] + x[0] * x[0] + x[0] * x[1] + sigma * x[0] * r2;
                o[1] = x[0] + mu * x[1] + x[0] * x[1] + sigma * x[1] * r2;
            },
        };
        let b = continue_equilibria(&f, &[0.0, 0.0], -0.3, &settings(-0.5, 0.5)).unwrap();
        let k = kinds(&b);
        assert_eq!(k.len(), 1, "{k:?}");
        let h = &b.bifurcations[0];
        assert_eq!(h.kind, BifurcationKind::Hopf);
        assert!(h.parameter.abs() < TOL);
        let l1 = h.lyapunov.unwrap();
        println!("quadratic terms, σ = {sigma}: l1 = {l1:.6} (exact {exact})");
        assert!((l1 - exact).abs() < 1e-3, "l1 = {l1}");
    }
}
