"""The Python package against the `aerostab` command: the same numbers, bit for bit (exact
float equality), plus the published values the CLI's own tests check.

The CLI binary: $AEROSTAB_BIN, else target/debug/aerostab under $CARGO_TARGET_DIR or the
workspace's target/ (built by `cargo test --workspace`), else `cargo run -q --`.
"""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import aerostab

ROOT = pathlib.Path(__file__).resolve().parents[3]
M_PER_FT = 0.3048  # aerostab::units::M_PER_FT
N_PER_LBF = 4.4482216152605  # aerostab::units::N_PER_LBF
RAD_PER_DEG = math.pi / 180.0  # aerostab::units::RAD_PER_DEG


def cli_command():
    if os.environ.get("AEROSTAB_BIN"):
        return [os.environ["AEROSTAB_BIN"]]
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    for profile in ("debug", "release"):
        exe = target / profile / "aerostab"
        if exe.exists():
            return [str(exe)]
    return ["cargo", "run", "-q", "-p", "aerostab-cli", "--"]


def cli(*args, ok_codes=(0,)):
    """Runs the CLI with --json and returns the parsed output."""
    p = subprocess.run(cli_command() + list(args), cwd=ROOT, capture_output=True, text=True)
    assert p.returncode in ok_codes, f"aerostab {' '.join(args)}: {p.returncode}\n{p.stderr}"
    return json.loads(p.stdout)


def deg(x):
    return x / RAD_PER_DEG


# --- F-16 trims at three conditions (tabulated fast path, as `aerostab trim`) --------------

CASES = {
    # S&L Table 3.6-3: 502 ft/s, sea level, xcg 0.35 (nominal)
    "level_502fts": (
        ["--speed", "502", "--altitude", "0", "--units", "imperial"],
        dict(speed=502 * M_PER_FT, altitude=0.0),
        None,
        "imperial",
    ),
    # climbing at 5 deg, 150 m/s, 3000 m
    "climb_5deg": (
        ["--speed", "150", "--altitude", "3000", "--gamma", "5"],
        dict(speed=150.0, altitude=3000.0, gamma=5 * RAD_PER_DEG),
        None,
        "si",
    ),
    # S&L Example 3.6-2: coordinated turn at 0.3 rad/s, 502 ft/s, xcg 0.3
    "turn_0.3": (
        ["--speed", "502", "--units", "imperial", "--turn-rate", "0.3", "--xcg", "0.3"],
        dict(speed=502 * M_PER_FT, altitude=0.0, turn_rate=0.3),
        0.3,
        "imperial",
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_f16_trim_bit_for_bit(case):
    args, kw, xcg, units = CASES[case]
    ref = cli("trim", "--json", *args)
    ac = aerostab.f16()
    if xcg is not None:
        ac.xcg = xcg
    t = ac.trim(**kw)
    assert t.converged and ref["converged"]
    length = M_PER_FT if units == "imperial" else 1.0
    force = N_PER_LBF if units == "imperial" else 1.0
    x = t.state
    assert ref["speed"] == x[0] / length
    assert ref["altitude"] == x[11] / length
    for k, i in [("alpha_deg", 1), ("beta_deg", 2), ("phi_deg", 3), ("theta_deg", 4)]:
        assert ref[k] == deg(x[i]), k
    for k, i in [("p", 6), ("q", 7), ("r", 8)]:
        assert ref[k] == x[i], k
    for s in ("elevator", "aileron", "rudder"):
        assert ref[s + "_deg"] == deg(t.steady_controls[s]), s
    assert ref["throttle"] == t.controls["throttle"]
    assert ref["power_pct"] == t.power
    assert ref["thrust"] == t.thrust / force
    assert ref["thrust_coefficient"] == t.thrust_coefficient
    assert ref["gamma_deg"] == deg(t.gamma)
    assert ref["turn_rate"] == t.turn_rate
    assert ref["iterations"] == t.iterations
    assert ref["residual_norm"] == t.residual_norm
    assert ref["xcg"] == t.xcg
    assert ref["atmosphere"] == t.atmosphere


def test_f16_trim_stevens_lewis_table_3_6_3():
    """S&L Table 3.6-3 (502 ft/s, sea level): alpha 0.03691 rad, throttle 0.1385, elevator
    -0.7588 deg, within the book's listed tolerances (as crates/aerostab/tests/trim_f16.rs)."""
    t = aerostab.f16().trim(speed=502 * M_PER_FT, altitude=0.0)
    print(f"alpha {t.alpha:.6f} rad, throttle {t.controls['throttle']:.6f}, "
          f"elevator {deg(t.controls['elevator']):.6f} deg")
    assert abs(t.alpha - 0.03691) < 5e-5
    assert abs(t.controls["throttle"] - 0.1385) < 1e-4
    assert abs(deg(t.controls["elevator"]) - (-0.7588)) < 5e-4


def test_untrimmable_reason_matches_cli():
    ref = cli("trim", "--json", "--speed", "30", "--altitude", "0", ok_codes=(1,))
    t = aerostab.f16().trim(speed=30.0, altitude=0.0)
    assert not t.converged and not ref["converged"]
    assert t.reason_text == ref["reason"]
    assert t.reason_code == ref["reason_code"]
    assert t.iterations == ref["iterations"]
    with pytest.raises(aerostab.AerostabError, match="untrimmable"):
        t.raise_if_untrimmable()


# --- F-16 linearisation (8-state stability model, as `aerostab linearize`) ----------------

def test_f16_linearize_bit_for_bit_and_published_modes():
    ref = cli("linearize", "--json", "--speed", "502", "--units", "imperial", "--xcg", "0.30")
    ac = aerostab.f16()
    ac.xcg = 0.30
    lin = ac.linearize(speed=502 * M_PER_FT, altitude=0.0)
    assert lin.states == ref["states"] == ["V", "alpha", "q", "theta", "beta", "r", "p", "phi"]
    assert lin.inputs == ref["inputs"]
    assert lin.input_units == ref["input_units"]
    assert lin.a.shape == (8, 8) and lin.b.shape == (8, 4)
    assert lin.c.shape == (8, 8) and lin.d.shape == (8, 4)
    # The CLI writes V in ft/s under --units imperial: scale row and column 0 the same way.
    a = lin.a.copy()
    b = lin.b.copy()
    k = 1.0 / M_PER_FT
    for j in range(8):
        a[0, j] *= k
        a[j, 0] /= k
    b[0, :] *= k
    assert np.array_equal(a, np.array(ref["a"]))
    assert np.array_equal(b, np.array(ref["b"]))
    ev = [[e.real, e.imag] for e in lin.modes.eigenvalues]
    assert ev == ref["eigenvalues"]
    assert lin.modes.critical_mode == ref["critical_mode"]
    for motion in ("longitudinal", "lateral"):
        mine = [m.name for m in getattr(lin.modes, motion)]
        assert mine == [m["name"] for m in ref["modes"][motion]["modes"]]
    # published eigenvalues at 502 ft/s, xcg 0.30 (README): 1 %
    for name, lam in [("phugoid", complex(-0.0087, 0.0739)),
                      ("short_period", complex(-1.2039, 1.4922))]:
        got = lin.modes[name].eigenvalue
        print(f"{name}: {got:.6f} (published {lam})")
        assert abs(got - lam) / abs(lam) < 0.01


# --- Boeing 747 FC9 linear model (as `aerostab modes FILE --json`) ---------------------------

FC9 = ROOT / "aircraft" / "boeing747-fc9.toml"
# NASA CR-2144 Tables IX-5, IX-9, IX-10 (crates/aerostab/tests/data/linear/boeing747_fc9.toml)
PUBLISHED = {"short_period": (0.964, 0.387), "phugoid": (0.0673, 0.0489),
             "dutch_roll": (0.947, 0.0349)}
PUBLISHED_INV_T = {"roll": 0.562, "spiral": 0.00730}


def test_747_modes_bit_for_bit_and_published():
    ref = cli("modes", str(FC9), "--json")
    modes = aerostab.linear_model(FC9).modes()
    assert modes.stable == ref["stable"]
    assert modes.least_stable == ref["least_stable"]
    for motion in ("longitudinal", "lateral"):
        theirs = ref[motion]["modes"]
        mine = getattr(modes, motion)
        assert len(mine) == len(theirs)
        for m, r in zip(mine, theirs):
            assert m.name == r["name"]
            assert [[e.real, e.imag] for e in m.eigenvalues] == r["eigenvalues"]
            for k in mode_fields():
                assert getattr(m, k) == r.get(k), (m.name, k)
    for name, (wn, zeta) in PUBLISHED.items():
        m = modes[name]
        print(f"{name}: wn {m.wn:.5f} (published {wn}), zeta {m.zeta:.5f} (published {zeta})")
        assert abs(m.wn / wn - 1) < 0.01 and abs(m.zeta - zeta) < 0.005
    for name, inv_t in PUBLISHED_INV_T.items():
        m = modes[name]
        assert abs(1 / m.time_constant_s / inv_t - 1) < 0.02 and m.stable


def mode_fields():
    return ("wn", "zeta", "period_s", "time_to_half_s", "time_to_double_s", "time_constant_s",
            "time_constants_s", "stable")


def test_747_derivative_model_trim_and_linearize():
    """The linear model flown as a derivative model (generic trim_model path) at its own
    reference condition: the trim and the 8-state matrices, with names and units."""
    ac = aerostab.linear_model(FC9)
    lin = ac.linearize(speed=236.06, altitude=12192.0)
    assert lin.trim.converged
    assert lin.states == ["V", "alpha", "q", "theta", "beta", "r", "p", "phi"]
    assert len(lin.state_units) == 8 and len(lin.inputs) == lin.b.shape[1]
    assert lin.full_model.a.shape[0] == len(lin.full_model.states)
    dr = lin.modes["dutch_roll"]
    assert abs(dr.wn / 0.947 - 1) < 0.02


# --- errors -----------------------------------------------------------------------------------

def test_errors_carry_the_library_message(tmp_path):
    with pytest.raises(aerostab.AerostabError, match="no-such-file.toml"):
        aerostab.load(tmp_path / "no-such-file.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[flight]\nspeed = \"fast\"\n")
    with pytest.raises(aerostab.AerostabError, match="bad.toml"):
        aerostab.linear_model(bad)
    with pytest.raises(aerostab.AerostabError, match="xcg"):
        aerostab.f16().xcg = 7.0


def test_f16_sideslip_trim_bit_for_bit():
    """Paper 000's steady straight sideslip (as `aerostab trim --sideslip`)."""
    ref = cli("trim", "--json", "--sideslip", "--alpha", "10", "--beta", "5", "--theta", "0",
              "--altitude", "3000")
    t = aerostab.f16().trim(sideslip=True, alpha=10 * RAD_PER_DEG, beta=5 * RAD_PER_DEG,
                            theta=0.0, altitude=3000.0)
    assert t.converged and ref["kind"] == "sideslip"
    x = t.state
    assert ref["speed"] == x[0] == t.speed
    for k, i in [("alpha_deg", 1), ("beta_deg", 2), ("phi_deg", 3), ("theta_deg", 4)]:
        assert ref[k] == deg(x[i]), k
    for s in ("elevator", "aileron", "rudder"):
        assert ref[s + "_deg"] == deg(t.steady_controls[s]), s
    for k in ("throttle", "power_pct", "thrust", "thrust_coefficient", "weight_coefficient",
              "weight", "thrust_below_idle", "thrust_exceeds_max", "iterations",
              "residual_norm"):
        mine = t.power if k == "power_pct" else getattr(t, k)
        assert ref[k] == mine, k


def test_geometry_trim_bit_for_bit():
    """A geometry flown as linear aerodynamics (generic trim_model path, as
    `aerostab trim --geometry FILE`)."""
    path = ROOT / "aircraft" / "hawker800xp.toml"
    ref = cli("trim", "--json", "--geometry", str(path), "--speed", "130", "--altitude", "3000")
    ref = ref["trim"]
    t = aerostab.geometry(path).trim(speed=130.0, altitude=3000.0)
    assert t.converged and ref["converged"]
    x = t.state
    assert ref["speed"] == x[0] and ref["altitude"] == x[11]
    for k, i in [("alpha_deg", 1), ("beta_deg", 2), ("phi_deg", 3), ("theta_deg", 4)]:
        assert ref[k] == deg(x[i]), k
    assert ref["mach"] == t.mach and ref["dynamic_pressure_pa"] == t.dynamic_pressure
    assert ref["thrust"] == t.thrust and ref["residual_norm"] == t.residual_norm
    for info, value in zip(t.controls_info, t.controls):
        r = ref["controls"][info["name"]]
        assert r["value"] == (deg(value) if info["unit"] == "rad" else value), info["name"]


# --- the README envelope (as `aerostab envelope --sas-static-margin 0.10`) -------------------

def test_readme_envelope_counts_and_csv_identical(tmp_path):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    p = subprocess.run(cli_command() + ["envelope", "--sas-static-margin", "0.10", "--no-maps",
                                        "--out", str(cli_dir)],
                       cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    ref = json.loads((cli_dir / "summary.json").read_text())
    done = []
    r = aerostab.f16().envelope(py_dir, sas_static_margin=0.10, progress=done.append)
    assert r.counts == ref["counts"]
    c = r.counts
    # README's summary: 3731 points, trimmed 1742, untrimmable 1989, eigenvalue 1083/659,
    # Kalviste 1403/339, Cn_beta_dyn 1635/107
    assert (c["points"], c["trimmed"], c["untrimmable"]["control_limit"]) == (3731, 1742, 1989)
    assert (c["eigen"]["stable"], c["eigen"]["unstable"]) == (1083, 659)
    assert (c["kalviste"]["stable"], c["kalviste"]["unstable"]) == (1403, 339)
    assert (c["cn_beta_dyn"]["stable"], c["cn_beta_dyn"]["unstable"]) == (1635, 107)
    assert (cli_dir / "envelope.csv").read_bytes() == (py_dir / "envelope.csv").read_bytes()
    assert sum(done) == 3731
    cols = r.columns()
    assert len(cols["alpha_deg"]) == 3731 and cols["alpha_deg"].dtype == float
    print(f"python envelope: {r.points_per_second:.0f} points/s on {r.threads} threads")


# --- a JSBSim file evaluated directly (generic trim_model / linearise path) -------------------

def jsbsim_aircraft_dir():
    try:
        import jsbsim
    except ImportError:
        if os.environ.get("AEROSTAB_REQUIRE_PYREF") == "1":
            raise
        pytest.skip("the jsbsim package (its aircraft files) is not installed")
    return pathlib.Path(jsbsim.get_default_root_dir()) / "aircraft"


def test_jsbsim_c172x_trim_and_linearize_bit_for_bit():
    path = jsbsim_aircraft_dir() / "c172x" / "c172x.xml"
    args = ["--model", str(path), "--speed", "180", "--altitude", "4000", "--units", "imperial"]
    ref = cli("linearize", "--json", *args)
    ac = aerostab.load(path)
    assert ac.kind == "jsbsim"
    lin = ac.linearize(speed=180 * M_PER_FT, altitude=4000 * M_PER_FT)
    t, rt = lin.trim, ref["trim"]
    assert t.converged and rt["converged"]
    for k, i in [("alpha_deg", 1), ("beta_deg", 2), ("phi_deg", 3), ("theta_deg", 4)]:
        assert rt[k] == deg(t.state[i]), k
    for info, value in zip(t.controls_info, t.controls):
        r = rt["controls"][info["name"]]
        assert r["value"] == (deg(value) if info["unit"] == "rad" else value), info["name"]
    for which in ("stability_model", "full_model"):
        mine, theirs = getattr(lin, which), ref[which]
        assert mine.states == theirs["states"] and mine.inputs == theirs["inputs"]
        assert mine.state_units == theirs["state_units"]
        for m in ("a", "b", "c", "d"):
            assert np.array_equal(getattr(mine, m), np.array(theirs[m], dtype=float)), (which, m)
    assert [[e.real, e.imag] for e in lin.modes.eigenvalues] == ref["eigenvalues"]
    sp = lin.modes["short_period"]
    print(f"c172x short period wn {sp.wn:.5f} zeta {sp.zeta:.4f} (JSBSim: 6.50080, 0.6768)")
    assert abs(sp.wn / 6.50080 - 1) < 0.02
