//! Vortex lattice against analytic and classical results (issue 6, done-when):
//! - elliptic wings: CL_alpha → Prandtl's lifting-line value 2πA/(A + 2) (Anderson,
//!   "Fundamentals of Aerodynamics", eq. 5.69 with a0 = 2π) as the aspect ratio grows, and
//!   panel convergence at fixed A;
//! - rectangular wings, converged in the strip count: Helmbold / DATCOM 4.1.3.2 lift-curve slope
//!   2πA/(2 + √(A² + 4)) and Prandtl's lifting line for the rectangular planform (Glauert);
//! - the circular wing: the exact lifting-surface lift slope (Kinner; Jordan);
//! - roll damping: strip theory, and Prandtl's lifting line for the elliptic wing in roll,
//!   Cl_p = −πA/(4(A + 4)) (the n = 2 antisymmetric Fourier mode; → strip theory −π/4 as A → ∞);
//! - Prandtl–Glauert compressibility against the same Helmbold/DATCOM formula with β.
//!
//! Tolerances are stated at each assertion.

use aerostab::geometry::{lattice::Lattice, Geometry};
use std::f64::consts::PI;

#[path = "support/wings.rs"]
mod wings;
use wings::{parse, rectangular};

/// Flat elliptic wing (straight quarter-chord line), root chord 1, aspect ratio `a`, `nsec`
/// sections at y = (b/2) sin θ (one strip each).
fn elliptic(a: f64, nc: usize, nsec: usize) -> Geometry {
    let b = a * PI / 4.0;
    let mut s = format!(
        "[reference]\narea = {}\nspan = {b}\nchord = 1.0\nxref = [0.25, 0, 0]\n[[surface]]\nname = \"wing\"\nmirror = true\nn_chord = {nc}\nc_space = 0.0\nairfoil = \"0012\"\n",
        b * b / a
    );
    for k in 0..=nsec {
        let th = 0.5 * PI * k as f64 / nsec as f64;
        let y = 0.5 * b * th.sin() * if k == nsec { 1.0 - 1e-6 } else { 1.0 };
        let c = (1.0 - (2.0 * y / b).powi(2)).max(0.0).sqrt();
        s += &format!(
            "[[surface.section]]\nle = [{}, {y}, 0]\nchord = {c}\nn_span = 1\ns_space = 0.0\n",
            0.25 - 0.25 * c
        );
    }
    parse(&s)
}

fn derivs(g: &Geometry, mach: f64) -> std::collections::BTreeMap<String, f64> {
    Lattice::new(g, mach).unwrap().derivatives(0.0).0
}

#[test]
fn elliptic_wing_converges_to_lifting_line() {
    // Aspect-ratio limit: the ratio to 2πA/(A+2) rises monotonically to 1; at A = 40 the
    // lifting-surface correction is below 0.5 %, so the tolerance is 0.5 %.
    let mut last = 0.0;
    for a in [5.0, 10.0, 20.0, 40.0] {
        let cla = derivs(&elliptic(a, 4, 40), 0.0)["CLa"];
        let ll = 2.0 * PI * a / (a + 2.0);
        let r = cla / ll;
        println!("elliptic A = {a:4}: CL_alpha = {cla:.4}, lifting line {ll:.4}, ratio {r:.4}");
        assert!(
            r > last && r < 1.0,
            "ratio must rise towards 1 from below, got {r} after {last}"
        );
        last = r;
    }
    assert!((1.0 - last).abs() < 0.005, "A = 40: {last}");
    // Panel convergence at A = 8: successive changes shrink by at least a factor 1.5.
    let c: Vec<f64> = [10usize, 20, 40]
        .iter()
        .map(|&n| derivs(&elliptic(8.0, 4, n), 0.0)["CLa"])
        .collect();
    let (d1, d2) = ((c[1] - c[0]).abs(), (c[2] - c[1]).abs());
    println!("elliptic A = 8, 10/20/40 sections: {c:?}");
    assert!(d2 < d1 / 1.5, "not converging: {d1} then {d2}");
    // Helmbold's formula (an elliptic-wing lifting-surface approximation): within 3 %.
    let hel = 2.0 * PI * 8.0 / (2.0 + (64.0f64 + 4.0).sqrt());
    assert!(
        (c[2] / hel - 1.0).abs() < 0.03,
        "A = 8 vs Helmbold: {} vs {hel}",
        c[2]
    );
}

/// A lift slope extrapolated to infinitely many spanwise strips from `f(n)`, `f(2n)`, `f(4n)`:
/// when the last two agree to 1e-4 the value is taken as converged (AVL's spanwise control
/// stations, the default layout, converge that fast on these wings); otherwise the differences
/// must shrink (ratio r > 1.5) and the limit is f(4n) + (f(4n) − f(2n))/(r − 1) (Richardson
/// with the observed order; r ≈ 2, first order, for mid-span control points).
fn converged(f: impl Fn(usize) -> f64, n: usize, what: &str) -> f64 {
    let c = [f(n), f(2 * n), f(4 * n)];
    if (c[2] - c[1]).abs() <= 1e-4 * c[2].abs() {
        return c[2];
    }
    let ratio = (c[0] - c[1]) / (c[1] - c[2]);
    assert!(
        ratio > 1.5,
        "{what}: not converging, differences ratio {ratio} ({c:?})"
    );
    c[2] + (c[2] - c[1]) / (ratio - 1.0)
}

/// Prandtl's lifting line for a flat rectangular wing of aspect ratio `a` (section slope
/// a0 = 2π), solved by Glauert's Fourier method (Anderson, "Fundamentals of Aerodynamics",
/// §5.3.2, eqs 5.51–5.52): α = Σ Aₙ sin nθ (4b/(a0 c) + n / sin θ), n odd, collocated at 60
/// points of the half span; CL = π A A₁. Converged to 1e-8 at 60 terms.
fn rectangular_lifting_line(a: f64) -> f64 {
    let n = 60;
    let mu = 2.0 * PI / (4.0 * a); // a0 c / (4 b)
    let m = nalgebra::DMatrix::from_fn(n, n, |i, j| {
        let th = (i as f64 + 0.5) * PI / (2.0 * n as f64);
        let k = (2 * j + 1) as f64;
        (k * th).sin() * (1.0 + mu * k / th.sin())
    });
    let rhs = nalgebra::DVector::from_element(n, mu);
    let coeffs = m.lu().solve(&rhs).expect("lifting-line system is regular");
    PI * a * coeffs[0]
}

#[test]
fn rectangular_wings_against_helmbold_and_lifting_line() {
    // Converged lattice slopes (40/80/160 cosine strips per half span, see `converged`; with
    // AVL's control stations 40 strips already agree with 160 to 1e-4) against:
    // - Helmbold / DATCOM 4.1.3.2, 2πA/(2 + √(A² + 4)), within 3 % for A ≤ 1. The formula
    //   is exact in both limits (slender wing πA/2, lifting line) and interpolates between them
    //   for elliptic loading. A rectangular wing's lifting-surface slope falls below it between
    //   the limits: measured −0.1 % at A = 0.5, −1.7 % at 1, −3.6 % at 1.5, −5.0 % at A = 2, −7.0 % at A = 4 and 6, −6.6 % at 8, −5.0 % at 16,
    //   −3.4 % at 32; AeroSandbox's independent lattice converges to the same values (test
    //   `rectangular_wings_against_aerosandbox`), and the exact circular wing is reproduced to
    //   0.5 % (`circular_wing_against_exact_lifting_surface`), so at A ≥ 2 the 3 % comparison
    //   with Helmbold is a comparison with the wrong planform's loading. From A = 1.5 on the
    //   check is a band, lattice 3–8 % below the formula.
    // - Prandtl's lifting line for the rectangular planform (Glauert): an upper bound that the
    //   lattice approaches as A grows (lifting line ignores chordwise loading); −1.2 % at
    //   A = 32, tolerance 2 %.
    let mut last_gap = f64::INFINITY;
    for a in [0.5, 1.0, 1.5, 2.0, 4.0, 6.0, 8.0, 16.0, 32.0] {
        let cla = converged(
            |ns| derivs(&rectangular(a, 4, ns), 0.0)["CLa"],
            40,
            &format!("rectangular A = {a}"),
        );
        let hel = 2.0 * PI * a / (2.0 + (a * a + 4.0f64).sqrt());
        let ll = rectangular_lifting_line(a);
        let rel = cla / hel - 1.0;
        let gap = 1.0 - cla / ll;
        println!(
            "rectangular A = {a:4}: CL_alpha(converged) = {cla:.4}, Helmbold {hel:.4} ({:+.2} %), \
             lifting line {ll:.4} ({:+.2} %)",
            rel * 100.0,
            -gap * 100.0
        );
        if a <= 1.0 {
            assert!(rel.abs() < 0.03, "A = {a}: {cla} vs Helmbold {hel}");
        } else {
            assert!(
                (-0.08..-0.03).contains(&rel),
                "A = {a}: {cla} vs Helmbold {hel} ({rel:+.4})"
            );
        }
        if a >= 2.0 {
            assert!(
                gap > 0.0 && gap < last_gap,
                "A = {a}: lattice must sit below lifting line, closer as A grows ({gap}, {last_gap})"
            );
            last_gap = gap;
        }
    }
    assert!(last_gap < 0.02, "A = 32: {last_gap} below lifting line");
}

#[test]
fn circular_wing_against_exact_lifting_surface() {
    // The circular wing (A = 4/π) is the planform with an exact linear lifting-surface solution
    // (Kinner 1937; Jordan 1973): CLα = 1.790 per rad. Converged lattice (40/80/160 strips,
    // Richardson, 4 chordwise panels): measured 1.7804 (−0.5 %); tolerance 1 %.
    // Helmbold's formula gives 1.830 (+2.2 %) here.
    let a = 4.0 / PI;
    let cla = converged(
        |n| derivs(&elliptic(a, 4, n), 0.0)["CLa"],
        40,
        "circular wing",
    );
    let exact = 1.790;
    let hel = 2.0 * PI * a / (2.0 + (a * a + 4.0f64).sqrt());
    println!(
        "circular wing: CL_alpha(converged) = {cla:.4}, exact {exact}, {:+.2} %; Helmbold {hel:.4}",
        (cla / exact - 1.0) * 100.0
    );
    assert!((cla / exact - 1.0).abs() < 0.01, "{cla} vs {exact}");
}

#[test]
fn roll_damping_against_strip_theory() {
    // Elliptic wing: lifting line Cl_p = −πA/(4(A+4)) within 1.5 % at A = 40.
    let a = 40.0;
    let clp = derivs(&elliptic(a, 4, 40), 0.0)["Clp"];
    let ll = -PI * a / (4.0 * (a + 4.0));
    println!("elliptic A = 40: Cl_p = {clp:.4}, lifting line {ll:.4}");
    assert!((clp / ll - 1.0).abs() < 0.015);
    // Rectangular wing: strip theory Cl_p = −a0 (1 + 3λ)/(12 (1 + λ)) = −π/3 (a0 = 2π, λ = 1)
    // is the large-aspect-ratio limit; the lattice approaches it monotonically from below in
    // magnitude and is within 7 % at A = 160 (tip losses decay like ln A / A).
    let strip = -PI / 3.0;
    let mut last = 0.0;
    for a in [10.0, 40.0, 160.0] {
        let clp = derivs(&rectangular(a, 4, 40), 0.0)["Clp"];
        let r = clp / strip;
        println!("rectangular A = {a}: Cl_p = {clp:.4}, strip theory {strip:.4}, ratio {r:.4}");
        assert!(r > last && r < 1.0);
        last = r;
    }
    assert!(last > 0.93, "A = 160: ratio {last}");
}

#[test]
fn prandtl_glauert_matches_helmbold_mach_dependence() {
    // Elliptic A = 10 at M = 0.6: CLα(M)/CLα(0) against the DATCOM/Helmbold ratio with
    // β = 0.8, within 1 %.
    let g = elliptic(10.0, 4, 30);
    let r = derivs(&g, 0.6)["CLa"] / derivs(&g, 0.0)["CLa"];
    let f = |m: f64| {
        let a: f64 = 10.0;
        2.0 * PI * a / (2.0 + (a * a * (1.0 - m * m) + 4.0).sqrt())
    };
    println!("PG ratio {r:.4}, Helmbold {:.4}", f(0.6) / f(0.0));
    assert!((r / (f(0.6) / f(0.0)) - 1.0).abs() < 0.01);
}

#[test]
fn an_extra_section_on_a_straight_wing_changes_nothing() {
    // A rectangular wing (A = 6, 8 × 16 cosine strips on the surface) described with a third,
    // geometrically irrelevant section at 40 % of the half span: AVL moves the nearest strip
    // edge onto the section and maps the strips on each side onto it, so the lattice barely
    // changes. Tolerance 0.5 % on CLα and Clp (review finding: an earlier layout put a control
    // point 2.5 % of a strip from a vortex there and moved Clp by −8.7 %).
    let plain = rectangular(6.0, 8, 16);
    let mut split = plain.clone();
    let mut mid = split.surfaces[0].sections[0].clone();
    mid.le = [0.0, 1.2, 0.0];
    mid.line = None;
    split.surfaces[0].sections.insert(1, mid);
    let (a, b) = (derivs(&plain, 0.0), derivs(&split, 0.0));
    for k in ["CLa", "Clp", "Cmq"] {
        let rel = b[k] / a[k] - 1.0;
        println!(
            "{k}: two sections {:.5}, three {:.5} ({:+.3} %)",
            a[k],
            b[k],
            rel * 100.0
        );
        assert!(rel.abs() < 0.005, "{k}: {} vs {}", b[k], a[k]);
    }
}
