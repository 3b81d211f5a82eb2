//! Loading a nonlinear aircraft model file of any supported kind: the one place that knows
//! every format, so the format readers need not know each other. [`crate::model`] reads its
//! own TOML + CSV files ([`crate::model::Aircraft::from_file`], `docs/nonlinear-model-format.md`);
//! [`crate::jsbsim::adapter`] reads JSBSim XML and samples it onto the same Stevens & Lewis
//! build-up (`docs/jsbsim.md`), building a [`crate::model::Aircraft`]. This module sits above
//! both (`load` → `model`, `load` → `jsbsim` → `model`), which keeps `model` free of a
//! dependency on `jsbsim`. Every `--model` option of the command line goes through here.

use crate::error::Result;
use crate::model::Aircraft;
use std::path::Path;

/// True when `path` names a JSBSim XML file (extension `.xml`, any case), which [`aircraft`]
/// samples through [`crate::jsbsim::adapter`].
pub fn is_jsbsim_file(path: impl AsRef<Path>) -> bool {
    path.as_ref()
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xml"))
}

/// Reads a nonlinear model file: a JSBSim `.xml` file sampled by
/// [`crate::jsbsim::adapter::aircraft_from_xml`] (data frozen at the adapter's default Mach),
/// anything else as a model file (TOML with CSV tables beside it, [`Aircraft::from_file`]).
pub fn aircraft(path: impl AsRef<Path>) -> Result<Aircraft> {
    let path = path.as_ref();
    if is_jsbsim_file(path) {
        return crate::jsbsim::adapter::aircraft_from_xml(path);
    }
    Aircraft::from_file(path)
}

/// As [`aircraft`], but a JSBSim `.xml` file is sampled with its Mach-dependent data frozen at
/// `mach` (the flight condition's Mach, from speed and altitude) when given, see
/// [`crate::jsbsim::adapter::aircraft_from_xml_at_mach`]; other files ignore it.
pub fn aircraft_at_mach(path: impl AsRef<Path>, mach: Option<f64>) -> Result<Aircraft> {
    let path = path.as_ref();
    match mach {
        Some(m) if is_jsbsim_file(path) => {
            crate::jsbsim::adapter::aircraft_from_xml_at_mach(path, m)
        }
        _ => aircraft(path),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dispatch_by_extension() {
        assert!(is_jsbsim_file("a/b/737.XML") && is_jsbsim_file("x.xml"));
        assert!(!is_jsbsim_file("f16.toml") && !is_jsbsim_file("xml"));
        // The model reader refuses XML and names the loader that reads it.
        let e = Aircraft::from_file("missing.xml").unwrap_err().to_string();
        assert!(
            e.contains("missing.xml") && e.contains("load::aircraft"),
            "{e}"
        );
        // A missing XML file through the loader is the JSBSim reader's I/O error, not the
        // refusal.
        let e = aircraft("missing.xml").unwrap_err().to_string();
        assert!(!e.contains("load::aircraft"), "{e}");
    }
}
