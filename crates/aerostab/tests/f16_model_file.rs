//! The model-file format: the shipped `crates/aerostab/data/f16/` files read from disk give the
//! same model as the embedded copy, and broken files give errors naming the file, the line and
//! the key (never a panic): negative mass, NaN, duplicate and non-monotonic breakpoints, ragged rows,
//! missing keys, TOML syntax errors.

use aerostab::model::Aircraft;
use std::path::{Path, PathBuf};

fn f16_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data/f16")
}

/// Copies the F-16 files to a fresh temporary directory, applies `edit(file name, text)`.
fn broken_copy(tag: &str, edit: impl Fn(&str, String) -> String) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("aerostab-model-test-{}-{tag}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(f16_dir()).unwrap() {
        let e = e.unwrap();
        let name = e.file_name().to_string_lossy().to_string();
        let text = std::fs::read_to_string(e.path()).unwrap();
        std::fs::write(dir.join(&name), edit(&name, text)).unwrap();
    }
    dir
}

fn error_of(tag: &str, edit: impl Fn(&str, String) -> String) -> String {
    let dir = broken_copy(tag, edit);
    let e = Aircraft::from_file(dir.join("f16.toml"))
        .expect_err("must fail")
        .to_string();
    let _ = std::fs::remove_dir_all(&dir);
    e
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn file_on_disk_equals_embedded_model() {
    let disk = Aircraft::from_file(f16_dir().join("f16.toml")).unwrap();
    let emb = Aircraft::f16();
    assert_eq!(disk.aero, emb.aero);
    assert_eq!(disk.engine, emb.engine);
    assert_eq!(disk.mass, emb.mass);
    assert_eq!(disk.geometry, emb.geometry);
}

#[test]
fn negative_mass_names_file_line_and_key() {
    let toml = std::fs::read_to_string(f16_dir().join("f16.toml")).unwrap();
    let line = line_of(&toml, "mass = 636.94");
    let e = error_of("negmass", |n, t| {
        if n == "f16.toml" {
            t.replace("mass = 636.94", "mass = -636.94")
        } else {
            t
        }
    });
    assert!(
        e.contains("f16.toml")
            && e.contains(&format!(":{line}:"))
            && e.contains("mass.mass")
            && e.contains("positive"),
        "{e}"
    );
}

#[test]
fn nan_in_table_names_file_line_and_column() {
    let csv = std::fs::read_to_string(f16_dir().join("aero_cm_alpha_el.csv")).unwrap();
    let line = line_of(&csv, "10,0.213,");
    let e = error_of("nan", |n, t| {
        if n == "aero_cm_alpha_el.csv" {
            t.replace("10,0.213,", "10,nan,")
        } else {
            t
        }
    });
    assert!(
        e.contains(&format!("aero_cm_alpha_el.csv:{line}"))
            && e.contains("el_-24")
            && e.contains("finite"),
        "{e}"
    );
}

#[test]
fn duplicate_and_non_monotonic_breakpoints() {
    let csv = std::fs::read_to_string(f16_dir().join("aero_cz_alpha.csv")).unwrap();
    let line = line_of(&csv, "10,-0.731");
    let e = error_of("dup", |n, t| {
        if n == "aero_cz_alpha.csv" {
            t.replace("10,-0.731", "5,-0.731")
        } else {
            t
        }
    });
    assert!(
        e.contains(&format!("aero_cz_alpha.csv:{line}"))
            && e.contains("duplicate")
            && e.contains("alpha_deg"),
        "{e}"
    );
    let e = error_of("mono", |n, t| {
        if n == "aero_cz_alpha.csv" {
            t.replace("10,-0.731", "2,-0.731")
        } else {
            t
        }
    });
    assert!(
        e.contains(&format!("aero_cz_alpha.csv:{line}")) && e.contains("non-increasing"),
        "{e}"
    );
    let e = error_of("monocol", |n, t| {
        if n == "aero_dlda_alpha_beta.csv" {
            t.replace("beta_-20,beta_-10", "beta_-10,beta_-20")
        } else {
            t
        }
    });
    assert!(
        e.contains("aero_dlda_alpha_beta.csv") && e.contains("not increasing"),
        "{e}"
    );
}

#[test]
fn ragged_table_and_missing_key_and_syntax_error() {
    let csv = std::fs::read_to_string(f16_dir().join("aero_cn_alpha_beta.csv")).unwrap();
    let line = line_of(&csv, "20,0.000,0.013");
    let e = error_of("ragged", |n, t| {
        if n == "aero_cn_alpha_beta.csv" {
            t.replace("20,0.000,0.013,", "20,0.000,")
        } else {
            t
        }
    });
    assert!(
        e.contains(&format!("aero_cn_alpha_beta.csv:{line}")) && e.contains("ragged"),
        "{e}"
    );
    let e = error_of("missing", |n, t| {
        if n == "f16.toml" {
            t.replace("izz = 63100.0", "")
        } else {
            t
        }
    });
    assert!(e.contains("mass.izz") && e.contains("missing"), "{e}");
    let e = error_of("syntax", |n, t| {
        if n == "f16.toml" {
            t.replace("span = 30.0", "span = = 30")
        } else {
            t
        }
    });
    assert!(e.contains("f16.toml:") && !e.is_empty(), "{e}");
    let e = error_of("nofile", |n, t| {
        if n == "f16.toml" {
            t.replace("aero_dndr_alpha_beta.csv", "nope.csv")
        } else {
            t
        }
    });
    assert!(e.contains("nope.csv"), "{e}");
}

mod fuzz {
    use aerostab::model::file;
    use proptest::prelude::*;
    use std::path::{Path, PathBuf};

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]
        /// Garbage model and table text never panics: it parses or gives an error.
        #[test]
        fn random_text_never_panics(toml_text in "\\PC{0,300}", csv_text in "[0-9a-z_,.\\-\n#]{0,200}") {
            let reader = |_: &str| -> aerostab::Result<(PathBuf, String)> { Ok((PathBuf::from("t.csv"), csv_text.clone())) };
            let _ = file::from_str(&toml_text, Path::new("m.toml"), &reader);
            let _ = aerostab::model::csv::parse(&csv_text, Path::new("t.csv"));
        }

        /// The real F-16 file with one line deleted or one value replaced by a random token
        /// never panics (missing keys, broken tables): it parses or gives an error.
        #[test]
        fn mutated_f16_never_panics(line in 0usize..80, token in "(nan|inf|-1|0|x|\\[|=|)") {
            let base = aerostab::model::f16::FILES[0].1;
            let mutated: String = base.lines().enumerate().map(|(i, l)| {
                if i == line { if let Some((k, _)) = l.split_once('=') { format!("{k}= {token}\n") } else { String::new() } } else { format!("{l}\n") }
            }).collect();
            let _ = file::from_str(&mutated, Path::new("f16.toml"), &super::embedded_reader(None));
        }

        /// One data cell of one of the F-16 CSV tables replaced by a non-number, NaN or an
        /// infinity must give an error naming that file (and never a model with a NaN in it).
        #[test]
        fn mutated_csv_cell_is_an_error(file_pick in 1usize..14, row_pick in 0usize..1000, col_pick in 0usize..100,
                                        token in "(nan|NaN|inf|-inf|x|1e999|)") {
            let (name, text) = aerostab::model::f16::FILES[file_pick];
            let data: Vec<usize> = text.lines().enumerate()
                .filter(|(_, l)| !l.trim_start().starts_with('#') && !l.trim().is_empty())
                .map(|(i, _)| i).skip(1).collect(); // skip the header row
            let row = data[row_pick % data.len()];
            let mutated: String = text.lines().enumerate().map(|(i, l)| {
                if i == row {
                    let mut cells: Vec<&str> = l.split(',').collect();
                    let c = col_pick % cells.len();
                    cells[c] = &token;
                    format!("{}\n", cells.join(","))
                } else { format!("{l}\n") }
            }).collect();
            let base = aerostab::model::f16::FILES[0].1;
            let r = file::from_str(base, Path::new("f16.toml"), &super::embedded_reader(Some((name, mutated.clone()))));
            let e = r.expect_err("a non-finite or non-numeric table cell must be rejected").to_string();
            prop_assert!(e.contains(name), "{}", e);
        }
    }
}

/// Reads the embedded F-16 tables, with `replace = (name, text)` substituted for one file.
fn embedded_reader(
    replace: Option<(&'static str, String)>,
) -> impl Fn(&str) -> aerostab::Result<(PathBuf, String)> {
    move |name: &str| {
        if let Some((n, t)) = &replace {
            if *n == name {
                return Ok((PathBuf::from(*n), t.clone()));
            }
        }
        aerostab::model::f16::FILES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, t)| (PathBuf::from(*n), t.to_string()))
            .ok_or_else(|| aerostab::Error::input(name, None, "", "missing"))
    }
}

/// Every numeric key of the F-16 model file set to NaN, +inf or −inf gives an error naming
/// the file, the line and the key; every key that must be positive (mass, inertias, geometry,
/// gravity, control limits and normalisations) set to −1 or 0 does too. Exhaustive over the
/// file (a random mutation test could miss keys).
#[test]
fn non_finite_or_non_positive_numeric_keys_are_errors() {
    use aerostab::model::file;
    let base = aerostab::model::f16::FILES[0].1;
    let must_be_positive = [
        "gravity",
        "area",
        "span",
        "chord",
        "mass",
        "ixx",
        "iyy",
        "izz",
        "elevator_limit_deg",
        "aileron_limit_deg",
        "rudder_limit_deg",
        "elevator_norm_deg",
        "aileron_norm_deg",
        "rudder_norm_deg",
        "cz_beta_ref_deg",
    ];
    let mut checked = 0;
    for (i, l) in base.lines().enumerate() {
        let Some((k, v)) = l.split_once('=') else {
            continue;
        };
        if l.trim_start().starts_with('#') {
            continue;
        }
        let key = k.trim();
        let value = v.split('#').next().unwrap_or("").trim();
        if value.parse::<f64>().is_err() {
            continue; // strings
        }
        let mut tokens = vec!["nan", "inf", "-inf"];
        if must_be_positive.contains(&key) {
            tokens.extend(["-1", "0"]);
        }
        for token in tokens {
            let mutated: String = base
                .lines()
                .enumerate()
                .map(|(j, l)| {
                    if j == i {
                        format!("{key} = {token}\n")
                    } else {
                        format!("{l}\n")
                    }
                })
                .collect();
            let r = file::from_str(&mutated, Path::new("f16.toml"), &embedded_reader(None));
            let e = match r {
                Ok(_) => panic!("`{key} = {token}` (line {}) was accepted", i + 1),
                Err(e) => e.to_string(),
            };
            assert!(
                e.contains("f16.toml") && e.contains(key) && e.contains(&format!(":{}", i + 1)),
                "`{key} = {token}`: {e}"
            );
            checked += 1;
        }
    }
    eprintln!("{checked} mutations rejected");
    assert!(checked > 100, "{checked}");
}

/// Review finding (P2): a linear model file given as a nonlinear model reported "`geometry.area`:
/// missing key". It must say what the file is and which command reads it, naming its line.
#[test]
fn linear_model_file_is_recognised() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../aircraft/boeing747-fc9.toml");
    let text = std::fs::read_to_string(&p).unwrap();
    let line = text
        .lines()
        .position(|l| l.starts_with("[dimensional]") || l.starts_with("[nondimensional]"))
        .unwrap()
        + 1;
    let e = Aircraft::from_file(&p)
        .expect_err("not a nonlinear model")
        .to_string();
    assert!(
        e.contains("linear model file")
            && e.contains("aerostab modes")
            && e.contains(&format!("boeing747-fc9.toml:{line}")),
        "{e}"
    );
}
