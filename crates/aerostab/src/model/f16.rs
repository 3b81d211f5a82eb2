//! The embedded F-16 model of Stevens, Lewis & Johnson, *Aircraft Control and Simulation*
//! (3rd ed., 2015), Appendix A (NASA TP-1538 data): the files of `crates/aerostab/data/f16/`
//! compiled into the library (inside the crate, so it packages), so `--aircraft f16` works
//! from any directory. They are also the reference example of the model-file format.

use super::Aircraft;
use std::path::{Path, PathBuf};

/// The model files of `crates/aerostab/data/f16/`, by name.
pub const FILES: [(&str, &str); 14] = [
    ("f16.toml", include_str!("../../data/f16/f16.toml")),
    (
        "aero_cx_alpha_el.csv",
        include_str!("../../data/f16/aero_cx_alpha_el.csv"),
    ),
    (
        "aero_cz_alpha.csv",
        include_str!("../../data/f16/aero_cz_alpha.csv"),
    ),
    (
        "aero_cm_alpha_el.csv",
        include_str!("../../data/f16/aero_cm_alpha_el.csv"),
    ),
    (
        "aero_cl_alpha_beta.csv",
        include_str!("../../data/f16/aero_cl_alpha_beta.csv"),
    ),
    (
        "aero_cn_alpha_beta.csv",
        include_str!("../../data/f16/aero_cn_alpha_beta.csv"),
    ),
    (
        "aero_dlda_alpha_beta.csv",
        include_str!("../../data/f16/aero_dlda_alpha_beta.csv"),
    ),
    (
        "aero_dldr_alpha_beta.csv",
        include_str!("../../data/f16/aero_dldr_alpha_beta.csv"),
    ),
    (
        "aero_dnda_alpha_beta.csv",
        include_str!("../../data/f16/aero_dnda_alpha_beta.csv"),
    ),
    (
        "aero_dndr_alpha_beta.csv",
        include_str!("../../data/f16/aero_dndr_alpha_beta.csv"),
    ),
    (
        "aero_damping_alpha.csv",
        include_str!("../../data/f16/aero_damping_alpha.csv"),
    ),
    (
        "engine_thrust_idle.csv",
        include_str!("../../data/f16/engine_thrust_idle.csv"),
    ),
    (
        "engine_thrust_mil.csv",
        include_str!("../../data/f16/engine_thrust_mil.csv"),
    ),
    (
        "engine_thrust_max.csv",
        include_str!("../../data/f16/engine_thrust_max.csv"),
    ),
];

/// Parses the embedded F-16 (S&L atmosphere, g = 32.17 ft/s², 1/m = 1.57e-3 1/slug, xcg 0.35,
/// strict data policy). Errors only if the embedded files were broken at build time.
pub fn try_stevens_lewis() -> crate::Result<Aircraft> {
    let reader = |name: &str| -> crate::Result<(PathBuf, String)> {
        FILES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, t)| {
                (
                    PathBuf::from(format!("<embedded>/data/f16/{n}")),
                    t.to_string(),
                )
            })
            .ok_or_else(|| {
                crate::Error::input(
                    "<embedded>/data/f16/f16.toml",
                    None,
                    name,
                    "no such embedded table",
                )
            })
    };
    super::file::from_str(
        FILES[0].1,
        Path::new("<embedded>/data/f16/f16.toml"),
        &reader,
    )
}

/// The embedded Stevens & Lewis F-16 model. The embedded files are checked by this crate's
/// tests, so this cannot fail in a released build.
pub fn stevens_lewis() -> Aircraft {
    match try_stevens_lewis() {
        Ok(a) => a,
        Err(e) => panic!("embedded F-16 model is broken (build defect): {e}"),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn embedded_model_parses() {
        let a = super::try_stevens_lewis().unwrap();
        assert!((a.mass.mass - crate::units::KG_PER_SLUG / 1.57e-3).abs() < 1e-9);
        assert_eq!(a.aero.cl.y.len(), 7);
        assert!(
            a.aero.shared_alpha,
            "all F-16 alpha tables share -10..45 step 5"
        );
    }
}
