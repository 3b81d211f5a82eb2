//! Geometry input: AVL import against aerostab's TOML for the same aeroplane, airfoil coordinate
//! files against the published thin-airfoil values, and clear errors (file, line, key) for bad
//! geometry.

use std::path::{Path, PathBuf};

use aerostab::geometry::{self, lattice::Lattice, toml_format, Camber};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/geometry")
        .join(name)
}

/// The AVL file (with ANGLE, TRANSLATE, SCALE, YDUPLICATE, NACA, CONTROL) describes the same
/// aeroplane as wing_tail.toml: every stability derivative agrees to 1e-9 (same lattice).
#[test]
fn avl_file_matches_toml_geometry() {
    let a = geometry::read(&data("wing_tail.avl")).unwrap();
    let t = geometry::read(&data("wing_tail.toml")).unwrap();
    assert_eq!(a.surfaces.len(), 3);
    assert_eq!(a.control_names(), vec!["elevator".to_string()]);
    let (da, ca) = Lattice::new(&a, 0.3).unwrap().derivatives(0.05);
    let (dt, _) = Lattice::new(&t, 0.3).unwrap().derivatives(0.05);
    for (k, v) in &dt {
        let w = da[k];
        assert!(
            (v - w).abs() <= 1e-9 * (1.0 + v.abs()),
            "{k}: toml {v} avl {w}"
        );
    }
    // Elevator (trailing edge down positive): more tail lift, nose-down moment.
    let e = &ca["elevator"];
    assert!(e["CL"] > 0.0 && e["Cm"] < 0.0, "{e:?}");
}

/// AFILE / airfoil_file: NACA 2412 coordinates give the thin-airfoil α0 = −2.077° and
/// c_m,c/4 = −0.053 (Anderson, "Fundamentals of Aerodynamics", example 4.6) within 0.05° and 0.002.
#[test]
fn airfoil_coordinate_file() {
    let c = Camber::from_file(&data("naca2412.dat")).unwrap();
    let a0 = c.zero_lift_angle().to_degrees();
    assert!((a0 + 2.077).abs() < 0.05, "alpha0 = {a0}");
    assert!(
        (c.cm_quarter() + 0.053).abs() < 0.002,
        "cm = {}",
        c.cm_quarter()
    );
    assert!(
        (c.thickness() - 0.12).abs() < 0.003,
        "t/c = {}",
        c.thickness()
    );
}

fn err(text: &str) -> String {
    match toml_format::parse(text, Path::new("bad.toml")).and_then(|g| g.validate().map(|_| g)) {
        Ok(_) => panic!("accepted bad geometry"),
        Err(e) => e.to_string(),
    }
}

const GOOD: &str = "[reference]\narea = 4.0\nspan = 4.0\nchord = 1.0\nxref = [0.25, 0, 0]\n\
[[surface]]\nname = \"wing\"\nmirror = true\n\
[[surface.section]]\nle = [0, 0, 0]\nchord = 1.0\n\
[[surface.section]]\nle = [0, 2, 0]\nchord = 1.0\n";

#[test]
fn bad_geometry_errors_name_file_line_key() {
    toml_format::parse(GOOD, Path::new("good.toml"))
        .unwrap()
        .validate()
        .unwrap();
    let e = err(&GOOD.replace("le = [0, 2, 0]\nchord = 1.0", "le = [0, 2, 0]\nchord = 0.0"));
    assert!(
        e.contains("bad.toml:12") && e.contains("chord") && e.contains("positive"),
        "{e}"
    );
    let e = err(&GOOD.replace("area = 4.0", "area = -4.0"));
    assert!(e.contains("bad.toml:1") && e.contains("area"), "{e}");
    let e = err(&GOOD.replace("area = 4.0\n", ""));
    assert!(e.contains("bad.toml") && e.contains("area"), "{e}");
    let e = err(&format!(
        "{GOOD}[[surface.section]]\nle = [0, 1, 0]\nchord = 1.0\n"
    ));
    assert!(e.contains("bad.toml:15") && e.contains("cross"), "{e}");
    let e = err(&GOOD.replace(
        "chord = 1.0\n[[surface",
        "chord = 1.0\nairfoil = \"NACA 24x2\"\n[[surface",
    ));
    assert!(e.contains("bad.toml:9") && e.contains("airfoil"), "{e}");
    let e = err(&GOOD.replace("mirror = true", "mirror = true\nspan_typo = 3"));
    assert!(e.contains("bad.toml:9") && e.contains("span_typo"), "{e}");
}

#[test]
fn open_airfoil_contour_is_rejected() {
    let e = Camber::from_file(&data("open_contour.dat"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("open_contour.dat") && e.contains("not closed"),
        "{e}"
    );
}

#[test]
fn bad_avl_errors() {
    let text = std::fs::read_to_string(data("wing_tail.avl")).unwrap();
    let e = aerostab::geometry::avl::parse(
        &text.replace(" 6.4    0.8167  8.0", " 6.4    0.8167"),
        Path::new("w.avl"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("w.avl:7") && e.contains("Sref Cref Bref"), "{e}");
    let e = aerostab::geometry::avl::parse(
        &text.replace(
            "-0.05  4.0   0.2096  0.6    0.0",
            "-0.05  4.0   0.2096  0.0    0.0",
        ),
        Path::new("w.avl"),
    )
    .and_then(|g| g.validate().map(|_| g))
    .unwrap_err()
    .to_string();
    assert!(e.contains("w.avl:27") && e.contains("chord"), "{e}");
}

/// Review finding (P1): `n_span = 0` was accepted while `n_chord = 0` was rejected. Both the
/// surface's and a section's spanwise count must be 1…200, like the chordwise count.
#[test]
fn zero_spanwise_panels_are_rejected() {
    let e = err(&GOOD.replace("mirror = true", "mirror = true\nn_span = 0"));
    assert!(
        e.contains("bad.toml:6") && e.contains("spanwise") && e.contains("1…200"),
        "{e}"
    );
    let e = err(&GOOD.replace("mirror = true", "mirror = true\nn_span = 201"));
    assert!(e.contains("bad.toml:6") && e.contains("got 201"), "{e}");
    let e = err(&GOOD.replace("mirror = true", "mirror = true\nn_chord = 0"));
    assert!(e.contains("bad.toml:6") && e.contains("chordwise"), "{e}");
    let e = err(&GOOD.replace(
        "le = [0, 0, 0]\nchord = 1.0",
        "le = [0, 0, 0]\nchord = 1.0\nn_span = 0",
    ));
    assert!(e.contains("bad.toml:9") && e.contains("spanwise"), "{e}");
    // AVL: Nspan 0 on the SURFACE line means "use each section's count" (AVL's rule); with
    // no count on the sections either, building the lattice names the file, line and key.
    let text = std::fs::read_to_string(data("wing_tail.avl")).unwrap();
    let bad = text.replacen(
        " 8       1.0     16     1.0",
        " 8       1.0     0     1.0",
        1,
    );
    assert_ne!(bad, text);
    let e = aerostab::geometry::avl::parse(&bad, Path::new("w.avl"))
        .and_then(|g| g.validate().map(|_| g))
        .and_then(|g| Lattice::new(&g, 0.0).map(|_| ()))
        .unwrap_err()
        .to_string();
    assert!(e.contains("w.avl") && e.contains("Nspan"), "{e}");
}

/// Review findings (P0) end to end through `geometry::read`, as `aerostab derivatives` does:
/// the Lednicer `1e30 1e30` count line (a panic before) and a `nan` coordinate (all-NaN
/// derivatives before) are errors naming the airfoil file and line; an unphysical NACA
/// designation is an error naming the geometry file, line and key.
#[test]
fn bad_airfoils_in_a_geometry_are_errors() {
    let with = |airfoil_line: &str| {
        GOOD.replace(
            "le = [0, 0, 0]\nchord = 1.0",
            &format!("le = [0, 0, 0]\nchord = 1.0\n{airfoil_line}"),
        )
    };
    let read = |text: &str| {
        toml_format::parse(text, &data("inline.toml"))
            .and_then(|g| g.validate().map(|_| g))
            .unwrap_err()
            .to_string()
    };
    let e = read(&with("airfoil_file = \"bad_lednicer_counts.dat\""));
    assert!(
        e.contains("bad_lednicer_counts.dat:2") && e.contains("Lednicer"),
        "{e}"
    );
    let e = read(&with("airfoil_file = \"nan_coordinates.dat\""));
    assert!(
        e.contains("nan_coordinates.dat:6") && e.contains("non-finite"),
        "{e}"
    );
    let e = read(&with("airfoil = \"9999\""));
    assert!(
        e.contains("inline.toml:9") && e.contains("airfoil") && e.contains("thickness 99 %"),
        "{e}"
    );
    // AVL inline AIRFOIL coordinates with a NaN: the error names the .avl file and its line.
    let avl = std::fs::read_to_string(data("wing_tail.avl")).unwrap();
    let naca_at = avl.find("NACA").expect("wing_tail.avl has a NACA line");
    let line_of_naca = avl[..naca_at].lines().count() + 1;
    let mut lines: Vec<String> = avl.lines().map(String::from).collect();
    // replace `NACA` + designation by AIRFOIL + 11 coordinate lines, the 4th non-finite
    let mut inline = vec!["AIRFOIL".to_string()];
    for i in 0..11 {
        let x = (i as f64 - 5.0).abs() / 5.0;
        let z = if i < 5 { 0.05 } else { -0.05 } * (1.0 - x) * x.sqrt();
        inline.push(if i == 3 {
            "0.4 inf".to_string()
        } else {
            format!("{x} {z}")
        });
    }
    lines.splice(line_of_naca - 1..line_of_naca + 1, inline);
    let e = aerostab::geometry::avl::parse(&lines.join("\n"), Path::new("w.avl"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(&format!("w.avl:{}", line_of_naca + 4)) && e.contains("non-finite"),
        "{e}"
    );
}

/// Non-finite values the TOML syntax allows (`nan`, `inf`) in the reference point, mass,
/// drag and control definitions are errors naming the key (before, some reached the output).
#[test]
fn non_finite_toml_values_are_rejected() {
    let e = err(&GOOD.replace("xref = [0.25, 0, 0]", "xref = [nan, 0, 0]"));
    assert!(e.contains("bad.toml") && e.contains("xref"), "{e}");
    let e = err(&format!("{GOOD}[drag]\ncd0 = inf\n"));
    assert!(e.contains("cd0"), "{e}");
    let e = err(&format!(
        "[mass]\nmass = nan\nixx = 1.0\niyy = 1.0\nizz = 1.0\n{GOOD}"
    ));
    assert!(e.contains("mass.mass"), "{e}");
    // Negative inertia, and an inertia tensor that is not positive definite (Ixz² ≥ Ixx Izz).
    let e = err(&format!(
        "[mass]\nmass = 10.0\nixx = -1.0\niyy = 1.0\nizz = 1.0\n{GOOD}"
    ));
    assert!(e.contains("bad.toml") && e.contains("mass.ixx"), "{e}");
    let e = err(&format!(
        "[mass]\nmass = 10.0\nixx = 1.0\niyy = 1.0\nizz = 1.0\nixz = 2.0\n{GOOD}"
    ));
    assert!(
        e.contains("mass.ixz") && e.contains("positive definite"),
        "{e}"
    );
    let e = err(&format!(
        "{GOOD}[[surface.control]]\nname = \"aileron\"\nhinge = 0.75\nspan = [0.5, 1.5]\ngain = nan\n"
    ));
    assert!(e.contains("aileron") && e.contains("finite"), "{e}");
}
