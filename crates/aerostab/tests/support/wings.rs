//! Shared by the vortex-lattice tests (included with `#[path]`): analytic test planforms.

use std::path::Path;

use aerostab::geometry::{toml_format, Geometry};

/// Parses and validates an in-memory geometry file.
pub fn parse(text: &str) -> Geometry {
    let g = toml_format::parse(text, Path::new("test.toml")).unwrap();
    g.validate().unwrap();
    g
}

/// Flat rectangular wing (NACA 0012, symmetric section), chord 1 m, span = aspect ratio `a`
/// m, mirrored about y = 0, reference point at the quarter chord; `nc` chordwise panels
/// (uniform) and `ns` spanwise panels per half span (cosine, AVL Sspace = 1.0).
pub fn rectangular(a: f64, nc: usize, ns: usize) -> Geometry {
    parse(&format!(
        "[reference]\narea = {a}\nspan = {a}\nchord = 1.0\nxref = [0.25, 0, 0]\n\
         [[surface]]\nname = \"wing\"\nmirror = true\nn_chord = {nc}\nc_space = 0.0\nn_span = {ns}\ns_space = 1.0\nairfoil = \"0012\"\n\
         [[surface.section]]\nle = [0, 0, 0]\nchord = 1.0\n[[surface.section]]\nle = [0, {}, 0]\nchord = 1.0\n",
        a / 2.0
    ))
}
