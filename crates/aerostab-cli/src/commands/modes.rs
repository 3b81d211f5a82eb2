//! `aerostab modes FILE [--json] [--plot FILE.svg|.png]`: eigenmodes of a linear
//! stability-derivative model file (format: docs/linear-model-file.md), or of the derivatives
//! estimated from a geometry: `aerostab modes --geometry FILE --mach M --altitude H [--alpha DEG]`.

use super::CmdResult;
use crate::values::{self, Quantity};
use aerostab::linear::LinearModel;
use aerostab::modes::{self, plot::ModesPlot, Mode, ModeSet, ModesReport};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `aerostab modes`.
#[derive(clap::Args)]
pub struct Args {
    /// Linear model file (TOML), e.g. aircraft/boeing747-fc9.toml.
    #[arg(required_unless_present = "geometry")]
    pub file: Option<PathBuf>,
    /// Instead of FILE: an aircraft geometry (geometry TOML or AVL, docs/geometry-format.md);
    /// its derivatives are estimated at --mach, --altitude and --alpha.
    #[arg(long, conflicts_with = "file", requires_all = ["mach", "altitude"])]
    pub geometry: Option<PathBuf>,
    /// Estimation method for --geometry: vlm (vortex lattice) or datcom.
    #[arg(long, default_value = "vlm")]
    pub method: String,
    /// Mach number of the --geometry case.
    #[arg(long)]
    pub mach: Option<f64>,
    /// Geopotential (pressure) altitude of the --geometry case: a number in metres, or with a
    /// unit (`3000m`, `10000ft`).
    #[arg(long, value_parser = values::length, allow_hyphen_values = true)]
    pub altitude: Option<Quantity>,
    /// Angle of attack of the --geometry case, deg. Default: level flight, the α at which the
    /// estimated CL equals W/(q̄S) (searched over −5…20°).
    #[arg(long, allow_hyphen_values = true)]
    pub alpha: Option<f64>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Also draw the eigenvalues in the complex plane, labelled by mode (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    pub plot: Option<PathBuf>,
}

/// Reads the model, analyses it and prints the table or the JSON; optionally writes the plot.
pub fn run(args: &Args) -> CmdResult {
    let (model, origin) = match (&args.file, &args.geometry) {
        (Some(f), None) => (LinearModel::from_file(f)?, f.clone()),
        (None, Some(g)) => (geometry_model(args, g)?, g.clone()),
        _ => return Err("give either FILE or --geometry FILE".into()),
    };
    let report = modes::analyse(&model)?;
    for w in &report.warnings {
        eprintln!("warning: {}: {w}", origin.display());
    }
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        print!("{}", table(&model, &report));
    }
    if let Some(p) = &args.plot {
        aerostab::plot::save(&ModesPlot { report: &report }, p)?;
        if !args.json {
            println!("plot written to {}", p.display());
        }
    }
    Ok(())
}

/// The linear model of a geometry at the requested case: derivatives estimated by the chosen
/// method (wfm::table::DerivativeTable::from_geometry), ISA at the altitude, speed from the Mach; α given, or
/// the level-flight α where the estimated CL equals W/(q̄S), linearly interpolated between the
/// 0.5° samples of −5…20° (an error if no such α lies in that range).
fn geometry_model(args: &Args, path: &Path) -> Result<LinearModel, Box<dyn std::error::Error>> {
    use aerostab::geometry::{self, Method};
    use aerostab::wfm::case::{linear_model_from_sample, FlightCase};
    use aerostab::wfm::table::DerivativeTable;
    let method = match args.method.as_str() {
        "vlm" => Method::Vlm,
        "datcom" => Method::Datcom,
        other => return Err(format!("--method `{other}`: expected vlm or datcom").into()),
    };
    let (Some(mach), Some(altitude)) = (args.mach, args.altitude.map(|h| h.si(1.0))) else {
        return Err("--geometry needs --mach and --altitude".into());
    };
    if !(mach.is_finite() && mach > 0.0) {
        return Err(format!("--mach {mach}: must be a positive number").into());
    }
    let geom = geometry::read(path)?;
    let alpha = match args.alpha {
        Some(a) if a.is_finite() => a.to_radians(),
        Some(a) => return Err(format!("--alpha {a}: not a finite number").into()),
        None => {
            let alphas: Vec<f64> = (0..=50)
                .map(|i| (-5.0 + 0.5 * i as f64).to_radians())
                .collect();
            let table = DerivativeTable::from_geometry(&geom, &[mach], altitude, &alphas, method)?;
            let atm = aerostab::atmosphere::isa(altitude)?;
            let qbar = atm.dynamic_pressure(atm.speed_from_mach(mach));
            let cl_level = table.mass.mass * aerostab::units::G0 / (qbar * table.reference.area);
            let cl = |a: f64| -> Result<f64, Box<dyn std::error::Error>> {
                let s = table.at(mach, a)?;
                s.nondimensional
                    .get("CL")
                    .copied()
                    .ok_or_else(|| "the geometry estimate has no CL".into())
            };
            let mut found = None;
            for w in alphas.windows(2) {
                let (c0, c1) = (cl(w[0])? - cl_level, cl(w[1])? - cl_level);
                if c0 == 0.0 || c0 * c1 < 0.0 {
                    found = Some(w[0] + (w[1] - w[0]) * c0 / (c0 - c1));
                    break;
                }
            }
            let a = found.ok_or_else(|| {
                format!(
                    "no level-flight angle of attack in −5…20°: needs CL = {cl_level:.3} at Mach {mach}, {altitude} m; give --alpha"
                )
            })?;
            eprintln!(
                "level flight: CL = W/(q̄S) = {cl_level:.4} at alpha = {:.3} deg ({} estimate)",
                a.to_degrees(),
                method.name()
            );
            a
        }
    };
    let table = DerivativeTable::from_geometry(&geom, &[mach], altitude, &[alpha], method)?;
    let sample = table.at(mach, alpha)?;
    let case = FlightCase {
        mach,
        altitude,
        alpha,
    };
    let (model, _) = linear_model_from_sample(&table, &sample, &case)?;
    Ok(model)
}

fn opt(v: Option<f64>, prec: usize) -> String {
    v.map(|x| format!("{x:.prec$}"))
        .unwrap_or_else(|| "-".into())
}

fn eig_text(m: &Mode) -> String {
    match m.eigenvalues.as_slice() {
        [[re, im], [_, im2]] if *im != 0.0 && (*im + *im2) == 0.0 => {
            format!("{re:.5} ± {:.5}i", im.abs())
        }
        ev => ev
            .iter()
            .map(|e| format!("{:.5}", e[0]))
            .collect::<Vec<_>>()
            .join(", "),
    }
}

fn set_table(out: &mut String, title: &str, set: &ModeSet) {
    let _ = writeln!(out, "\n{title}");
    let _ = writeln!(
        out,
        "  {:<24} {:<24} {:>10} {:>8} {:>10} {:>9} {:>9} {:>9}  stable",
        "mode", "eigenvalue (1/s)", "ωn (rad/s)", "ζ", "period (s)", "t½ (s)", "t×2 (s)", "T (s)"
    );
    for m in &set.modes {
        let t = match (&m.time_constant_s, &m.time_constants_s) {
            (Some(t), _) => format!("{t:.3}"),
            (None, Some(ts)) => ts
                .iter()
                .map(|t| format!("{t:.2}"))
                .collect::<Vec<_>>()
                .join("/"),
            _ => "-".into(),
        };
        let _ = writeln!(
            out,
            "  {:<24} {:<24} {:>10} {:>8} {:>10} {:>9} {:>9} {:>9}  {}",
            m.name,
            eig_text(m),
            opt(m.wn, 4),
            opt(m.zeta, 4),
            opt(m.period_s, 2),
            opt(m.time_to_half_s, 2),
            opt(m.time_to_double_s, 2),
            t,
            if m.stable { "yes" } else { "NO" }
        );
    }
}

fn table(model: &LinearModel, r: &ModesReport) -> String {
    let f = &model.flight;
    let mut out = String::new();
    let _ = writeln!(out, "{}", r.model);
    let _ = writeln!(
        out,
        "  altitude {:.0} m ({:.0} ft), V = {:.2} m/s ({:.1} ft/s), Mach {:.3}, q̄ = {:.0} Pa, α0 = {:.2} deg, γ0 = {:.2} deg",
        f.altitude,
        f.altitude / aerostab::units::M_PER_FT,
        f.speed,
        f.speed / aerostab::units::M_PER_FT,
        f.mach,
        f.dynamic_pressure,
        f.alpha0.to_degrees(),
        f.gamma0.to_degrees()
    );
    set_table(
        &mut out,
        "Longitudinal modes (stability axes, x = [u/V, α, q, θ])",
        &r.longitudinal,
    );
    set_table(
        &mut out,
        "Lateral-directional modes (stability axes, x = [β, p, r, φ])",
        &r.lateral,
    );
    let _ = writeln!(
        out,
        "\nVerdict: {} (least stable mode: {})",
        if r.stable {
            "STABLE, every eigenvalue has a negative real part"
        } else {
            "UNSTABLE, an eigenvalue has a non-negative real part"
        },
        r.least_stable
    );
    out
}
