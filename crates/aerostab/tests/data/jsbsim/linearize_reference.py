#!/usr/bin/env python3
"""JSBSim's own trim and linearisation (PyPI package `jsbsim`, tested with 1.3.3) of complete
models (with their FCS), as a reference for aerostab's trim + linearise + modes chain.
See LINEARIZE_NOTES.md beside this file for what JSBSim's FGLinearization does.

For each case (aircraft, altitude ft, true airspeed ft/s) this script:
  1. loads a temporary copy of the aircraft shipped with the package (its <input> and
     <output> sections removed: no sockets or log files), sets a wings-level, zero-sideslip, level
     (gamma = 0) initial condition, starts all engines and runs JSBSim's FULL trim
     (`simulation/do_simple_trim` = 1: wdot/alpha, udot/throttle, qdot/pitch trim,
     vdot/phi, pdot/aileron, rdot/rudder);
  2. records the trim: alpha, theta, phi, beta, surface positions and commands, per-engine
     throttle, thrust and engine state (propeller rpm, diameter, advance ratio, torque,
     induced velocity; turbine N1, N2 and the steady-state thrust formula), mass, CG, inertia,
     Mach, qbar, density, gravity, the residual accelerations and every fcs/* property that is
     nonzero;
  3. builds `jsbsim.FGLinearization(fdm)` and writes A, B, C, D with the state/input/output
     names and units (the Python API calls them x_names, x_units, u_names, u_units, y_names,
     y_units; x0, u0, y0 are the operating point);
  4. computes the eigenvalues, natural frequency wn = |l| and damping ratio zeta = -Re l/|l| of
     the [Vt, Alpha, Theta, Q] and [Beta, P, R, Phi] sub-blocks of A (selected by state name)
     and of the full A (without the decoupled propeller Rpm states, whose columns are ~0;
     the raw A's eigenvalues are listed too), and names the short period / phugoid / Dutch roll / roll / spiral roots
     with aerostab's rules (crates/aerostab/src/modes.rs); in the full A each named root is
     the eigenvalue nearest to the sub-block root.

With --diagnostics it also linearises modified copies of each model (written to a temporary
directory) and reports how A changes:
  - no_adot:  every aero/alphadot-* and aero/betadot-* reference in <aerodynamics> replaced by
              a zero property (CLadot, Cmadot, ... switched off);
  - adot_x20: those references multiplied by 20, and the alpha-row test that tells a one-pass,
              three-term or fully implicit treatment of alpha-dot apart (see the notes, Q2);
  - fcs_state_cut: every FCS/system/autopilot <input>, <property>, <p> that reads a motion
              state (velocities/, aero/alpha, aero/beta, attitude/, accelerations/, position/)
              replaced by a zero property: removes state feedback (e.g. the 737 yaw damper).

Usage: linearize_reference.py [--out FILE.json] [--case NAME,ALT_FT,VT_FPS ...]
       [--no-defaults] [--set PROPERTY=VALUE ...] [--diagnostics] [--summary]
Default cases: c172x at 4000 ft, 180 ft/s; 737 at 30000 ft, 750 ft/s. --case adds cases
(e.g. --case f16,20000,700). --set sets a property before run_ic in every case: the models
keep their defaults otherwise, and the 737 then flies with gear/gear-pos-norm = 1 (gear down,
CDgear included; --set gear/gear-cmd-norm=0 retracts it). Without --out (or with --out -) the JSON goes to stdout; JSBSim's
own console output always goes to stderr. Exits 2 with a message on stderr when numpy or
jsbsim is missing, 1 when a trim fails. Deterministic; about 2 s for the default cases (about
8 s with --diagnostics).
The aircraft XML files are JSBSim's (GPL/LGPL); they are read from the installed package,
not copied into the aerostab repository.
"""
import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import xml.etree.ElementTree as ET

try:
    import numpy as np
except ImportError:
    sys.stderr.write("linearize_reference.py: the Python package `numpy` is required "
                     "(pip install numpy)\n")
    sys.exit(2)
try:
    import jsbsim
except ImportError as e:
    sys.stderr.write("linearize_reference.py: the Python package `jsbsim` cannot be imported "
                     "(%s); install it with: pip install jsbsim==1.3.3\n" % e)
    sys.exit(2)

# Default level-flight cases: (name, altitude ft, true airspeed ft/s).
DEFAULT_CASES = [("c172x", 4000.0, 180.0), ("737", 30000.0, 750.0)]

LON_STATES = ("Vt", "Alpha", "Theta", "Q")
LAT_STATES = ("Beta", "P", "R", "Phi")

# Candidate surface-position and command properties (recorded when the model has them).
SURFACES = {
    "elevator": "fcs/elevator-pos-rad",
    "aileron": "fcs/aileron-pos-rad",
    "left_aileron": "fcs/left-aileron-pos-rad",
    "right_aileron": "fcs/right-aileron-pos-rad",
    "effective_aileron": "fcs/effective-aileron-pos",
    "rudder": "fcs/rudder-pos-rad",
    "flap": "fcs/flap-pos-rad",
    "speedbrake": "fcs/speedbrake-pos-rad",
    "spoiler": "fcs/spoiler-pos-rad",
}
COMMANDS = {
    "elevator": "fcs/elevator-cmd-norm",
    "pitch_trim": "fcs/pitch-trim-cmd-norm",
    "aileron": "fcs/aileron-cmd-norm",
    "roll_trim": "fcs/roll-trim-cmd-norm",
    "rudder": "fcs/rudder-cmd-norm",
    "yaw_trim": "fcs/yaw-trim-cmd-norm",
    "flap": "fcs/flap-cmd-norm",
}
PROPELLER_PROPS = {
    "rpm": "propeller-rpm",
    "engine_rpm": "engine-rpm",
    "advance_ratio": "advance-ratio",
    "thrust_coefficient": "thrust-coefficient",
    "torque_ftlb": "propeller-torque-ftlb",
    "induced_velocity_fps": "prop-induced-velocity_fps",
    "helical_tip_mach": "helical-tip-Mach",
    "propeller_power_ftlbps": "propeller-power-ftlbps",
    "blade_angle_deg": "blade-angle",
    "power_hp": "power-hp",
    "map_inhg": "map-inhg",
    "fuel_flow_pps": "fuel-flow-rate-pps",
}
TURBINE_PROPS = {
    "n1": "n1",
    "n2": "n2",
    "idle_thrust_lookup": "IdleThrust",
    "mil_thrust_lookup": "MilThrust",
    "bleed_factor": "bleed-factor",
    "fuel_flow_pps": "fuel-flow-rate-pps",
    "tsfc": "tsfc",
}

ADOT_PROPS = ("aero/alphadot-rad_sec", "aero/alphadot-deg_sec",
              "aero/betadot-rad_sec", "aero/betadot-deg_sec")
STATE_PREFIXES = ("velocities/", "aero/alpha", "aero/beta", "attitude/", "accelerations/",
                  "position/")
FCS_SECTIONS = ("system", "autopilot", "flight_control")
ZERO_PROP = "diagnostics/zero"
ADOT_SCALE = 20.0
EARTH_RATE = 7.292115e-5  # rad/s, FGInertial (WGS84)


def pkg_dir():
    return jsbsim.get_default_root_dir()


def get(fdm, name, default=None):
    """Property value, or `default` when the model has no such property."""
    try:
        return float(fdm[name])
    except Exception:
        return default


# ----------------------------------------------------------------------------------------
# Loading (original or modified copy)


def aircraft_xml(aircraft):
    return os.path.join(pkg_dir(), "aircraft", aircraft, aircraft + ".xml")


def referenced_fcs_files(root, acdir, sysdir):
    """Paths of the files named by <system|autopilot|flight_control file="..."> (looked up
    as JSBSim does: aircraft dir, its Systems/ subdir, then the systems dir)."""
    out = []
    for tag in FCS_SECTIONS:
        for e in root.findall(tag):
            name = e.get("file")
            if not name:
                continue
            fn = name if name.endswith(".xml") else name + ".xml"
            for d in (acdir, os.path.join(acdir, "Systems"), sysdir):
                if os.path.exists(os.path.join(d, fn)):
                    out.append(os.path.join(d, fn))
                    break
    return out


def load_copy(aircraft, tmp, edit_main=None, edit_fcs_file=None):
    """Copy the aircraft directory (and, when edit_fcs_file is given, the systems directory)
    into tmp, remove the <input> and <output> sections (sockets, log files: no effect on the
    dynamics), apply edit_main(root) to the aircraft file and edit_fcs_file(root) to every
    system/autopilot/flight_control file it references, and load the copy with the package's
    engine directory. Returns (fdm, edits): edits lists what was changed."""
    pkg = pkg_dir()
    if not os.path.exists(aircraft_xml(aircraft)):
        raise RuntimeError("no aircraft %r in the jsbsim package (%s)"
                           % (aircraft, os.path.join(pkg, "aircraft")))
    acdir = os.path.join(tmp, "aircraft", aircraft)
    if os.path.exists(acdir):
        shutil.rmtree(acdir)
    shutil.copytree(os.path.join(pkg, "aircraft", aircraft), acdir)
    sysdir = os.path.join(pkg, "systems")
    main = os.path.join(acdir, aircraft + ".xml")
    tree = ET.parse(main)
    root = tree.getroot()
    for sec in ("input", "output"):
        for e in root.findall(sec):
            root.remove(e)
    edits = []
    if edit_fcs_file is not None:
        sysdir = os.path.join(tmp, "systems")
        if os.path.exists(sysdir):
            shutil.rmtree(sysdir)
        shutil.copytree(os.path.join(pkg, "systems"), sysdir)
        for path in referenced_fcs_files(root, acdir, sysdir):
            sub = ET.parse(path)
            changed = edit_fcs_file(sub.getroot())
            if changed:
                edits += [os.path.relpath(path, tmp) + ":" + c for c in changed]
                sub.write(path)
    if edit_main is not None:
        edits += [aircraft + ".xml: " + c for c in edit_main(root)]
    tree.write(main)
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    if not fdm.load_model_with_paths(aircraft, os.path.join(tmp, "aircraft"),
                                     os.path.join(pkg, "engine"), sysdir):
        raise RuntimeError("JSBSim could not load (a copy of) " + aircraft)
    return fdm, edits


def declare_zero(root):
    """Add <system><property value="0">diagnostics/zero</property></system> before the first
    FCS section of an aircraft file."""
    s = ET.Element("system", name="diagnostics zero")
    ET.SubElement(s, "property", value="0").text = ZERO_PROP
    children = list(root)
    pos = len(children)
    for i, e in enumerate(children):
        if e.tag in FCS_SECTIONS or e.tag == "aerodynamics":
            pos = i
            break
    root.insert(pos, s)


def prop_name(e):
    t = (e.text or "").strip()
    return t[1:] if t.startswith("-") else t, t.startswith("-")


def edit_adot(scale):
    """Edit of <aerodynamics>: alpha-dot/beta-dot references times `scale` (0: replaced by
    the zero property)."""
    def edit(root):
        declare_zero(root)
        aero = root.find("aerodynamics")
        parent = {c: p for p in aero.iter() for c in p}
        changed = []
        for e in list(aero.iter()):
            if e.tag not in ("property", "p"):
                continue
            name, neg = prop_name(e)
            if name not in ADOT_PROPS:
                continue
            if scale == 0.0:
                e.text = ("-" if neg else "") + ZERO_PROP
            else:
                par = parent[e]
                prod = ET.Element("product")
                ET.SubElement(prod, "p").text = e.text.strip()
                ET.SubElement(prod, "v").text = repr(scale)
                par[list(par).index(e)] = prod
            changed.append("%s x %g" % (name, scale))
        for e in aero.iter("independentVar"):
            if prop_name(e)[0] in ADOT_PROPS:
                changed.append("NOT EDITED (table independentVar): " + prop_name(e)[0])
        return changed
    return edit


def cut_state_refs(section_root):
    changed = []
    for e in section_root.iter():
        if e.tag not in ("input", "property", "p") or e.get("value") is not None:
            continue
        name, neg = prop_name(e)
        if name.startswith(STATE_PREFIXES):
            changed.append(" <%s>%s" % (e.tag, name))
            e.text = ("-" if neg else "") + ZERO_PROP
    return changed


def edit_fcs_main(root):
    declare_zero(root)
    changed = []
    for tag in FCS_SECTIONS:
        for sec in root.findall(tag):
            if sec.get("name") == "diagnostics zero":
                continue
            for c in cut_state_refs(sec):
                changed.append("%s '%s':%s" % (tag, sec.get("name", sec.get("file", "")), c))
    return changed


def edit_fcs_file(root):
    return cut_state_refs(root)


# ----------------------------------------------------------------------------------------
# Trim


def trim(fdm, alt_ft, vt_fps, props=()):
    for name, value in props:
        fdm[name] = value
    fdm["ic/h-sl-ft"] = alt_ft
    fdm["ic/vt-fps"] = vt_fps
    fdm["ic/gamma-deg"] = 0.0
    fdm["ic/beta-rad"] = 0.0
    fdm["ic/phi-rad"] = 0.0
    fdm["propulsion/set-running"] = -1
    fdm.run_ic()
    fdm["simulation/do_simple_trim"] = 1  # FGTrim tFull


def engine_file(aircraft, name):
    """Engine/thruster XML as JSBSim finds it: the aircraft's Engines/ dir, then engine/."""
    fn = name if name.endswith(".xml") else name + ".xml"
    for d in (os.path.join(pkg_dir(), "aircraft", aircraft, "Engines"),
              os.path.join(pkg_dir(), "engine")):
        if os.path.exists(os.path.join(d, fn)):
            return os.path.join(d, fn)
    return None


def engine_info(fdm, aircraft, i):
    root = ET.parse(aircraft_xml(aircraft)).getroot()
    engines = root.find("propulsion").findall("engine")
    el = engines[i] if i < len(engines) else None
    pre = "propulsion/engine[%d]/" % i
    d = dict(index=i,
             throttle_cmd_norm=get(fdm, "fcs/throttle-cmd-norm[%d]" % i),
             throttle_pos_norm=get(fdm, "fcs/throttle-pos-norm[%d]" % i),
             mixture_cmd_norm=get(fdm, "fcs/mixture-cmd-norm[%d]" % i),
             thrust_lbf=get(fdm, pre + "thrust-lbs"))
    if el is None:
        return d
    efile = el.get("file")
    tel = el.find("thruster")
    tfile = tel.get("file") if tel is not None else None
    d["engine_file"] = efile
    d["thruster_file"] = tfile
    epath = engine_file(aircraft, efile)
    eroot = ET.parse(epath).getroot() if epath else ET.Element("unknown")
    d["engine_type"] = eroot.tag
    tpath = engine_file(aircraft, tfile) if tfile else None
    troot = ET.parse(tpath).getroot() if tpath else None
    d["thruster_type"] = troot.tag if troot is not None else tfile
    if troot is not None and troot.tag == "propeller":
        dia = troot.find("diameter")
        unit = (dia.get("unit") or "IN").upper()
        scale = {"IN": 1.0 / 12.0, "FT": 1.0, "M": 1.0 / 0.3048}[unit]
        d["propeller_diameter_ft"] = float(dia.text) * scale
        ixx = troot.find("ixx")
        if ixx is not None:
            d["propeller_ixx_slugft2"] = float(ixx.text)
        for k, p in PROPELLER_PROPS.items():
            d[k] = get(fdm, pre + p)
        for tag in ("sense", "p_factor"):
            t = tel.find(tag)
            if t is not None:
                d[tag] = float(t.text)
    if eroot.tag == "turbine_engine":
        for k, p in TURBINE_PROPS.items():
            d[k] = get(fdm, pre + p)
        mil = eroot.find("milthrust")
        if mil is not None and d["idle_thrust_lookup"] is not None:
            milthrust = float(mil.text)
            tp = d["throttle_pos_norm"]
            i_l, m_l, b = d["idle_thrust_lookup"], d["mil_thrust_lookup"], d["bleed_factor"]
            # FGTurbine::Trim(): N2norm = throttle, thrust = (idle + mil·N2norm²)(1 − bleed)
            d["milthrust_lbf"] = milthrust
            d["steady_thrust_formula_lbf"] = (milthrust * i_l + milthrust * (1 - i_l) * m_l
                                              * tp * tp) * (1 - b)
    return d


def aero_inputs(aircraft):
    """fcs/, gear/ and propulsion/ properties that the <aerodynamics> section reads."""
    root = ET.parse(aircraft_xml(aircraft)).getroot()
    names = set()
    for e in root.find("aerodynamics").iter():
        if e.tag in ("property", "p", "independentVar") and e.text:
            n = e.text.strip().lstrip("-")
            if n.startswith(("fcs/", "gear/", "propulsion/")):
                names.add(n)
    return sorted(names)


def trim_record(fdm, aircraft):
    mb = fdm.get_mass_balance()
    n_eng = fdm.get_propulsion().get_num_engines()
    fcs = {}
    for entry in fdm.get_property_catalog():
        name = entry.split(" ")[0]
        if name.startswith("fcs/"):
            v = get(fdm, name)
            if v is not None and v != 0.0 and math.isfinite(v):
                fcs[name] = v
    return dict(
        vt_fps=get(fdm, "velocities/vt-fps"),
        altitude_ft=get(fdm, "position/h-sl-ft"),
        alpha_rad=get(fdm, "aero/alpha-rad"),
        beta_rad=get(fdm, "aero/beta-rad"),
        theta_rad=get(fdm, "attitude/theta-rad"),
        phi_rad=get(fdm, "attitude/phi-rad"),
        psi_rad=get(fdm, "attitude/psi-rad"),
        gamma_rad=get(fdm, "flight-path/gamma-rad"),
        alphadot_rad_s=get(fdm, "aero/alphadot-rad_sec"),
        betadot_rad_s=get(fdm, "aero/betadot-rad_sec"),
        surfaces_rad={k: get(fdm, p) for k, p in SURFACES.items() if get(fdm, p) is not None},
        commands_norm={k: get(fdm, p) for k, p in COMMANDS.items() if get(fdm, p) is not None},
        engines=[engine_info(fdm, aircraft, i) for i in range(n_eng)],
        thrust_total_lbf=sum(get(fdm, "propulsion/engine[%d]/thrust-lbs" % i, 0.0)
                             for i in range(n_eng)),
        mass_slug=get(fdm, "inertia/mass-slugs"),
        weight_lbf=get(fdm, "inertia/weight-lbs"),
        cg_in=[get(fdm, "inertia/cg-x-in"), get(fdm, "inertia/cg-y-in"),
               get(fdm, "inertia/cg-z-in")],
        inertia_slugft2=[[float(x) for x in row] for row in mb.get_J().tolist()],
        mach=get(fdm, "velocities/mach"),
        qbar_psf=get(fdm, "aero/qbar-psf"),
        density_slugft3=get(fdm, "atmosphere/rho-slugs_ft3"),
        pressure_psf=get(fdm, "atmosphere/P-psf"),
        temperature_R=get(fdm, "atmosphere/T-R"),
        sound_speed_fps=get(fdm, "atmosphere/a-fps"),
        gravity_ftps2=get(fdm, "accelerations/gravity-ft_sec2"),
        gravity_model=get(fdm, "simulation/gravity-model"),
        latitude_gc_rad=get(fdm, "position/lat-gc-rad"),
        longitude_rad=get(fdm, "position/long-gc-rad"),
        radius_ft=get(fdm, "position/radius-to-vehicle-ft"),
        # JSBSim integrates in the rotating Earth frame (FGInertial: 7.292115e-5 rad/s): the
        # accelerations, hence A, contain the centrifugal term; at latitude 0 the effective
        # gravity in A (e.g. -A[Vt, Theta] at gamma = 0) is gravity - omega^2 r.
        earth_rate_rad_s=EARTH_RATE,
        centrifugal_ftps2=EARTH_RATE ** 2 * get(fdm, "position/radius-to-vehicle-ft")
        * math.cos(get(fdm, "position/lat-gc-rad")),
        residuals=dict(
            udot_ftps2=get(fdm, "accelerations/udot-ft_sec2"),
            vdot_ftps2=get(fdm, "accelerations/vdot-ft_sec2"),
            wdot_ftps2=get(fdm, "accelerations/wdot-ft_sec2"),
            pdot_rads2=get(fdm, "accelerations/pdot-rad_sec2"),
            qdot_rads2=get(fdm, "accelerations/qdot-rad_sec2"),
            rdot_rads2=get(fdm, "accelerations/rdot-rad_sec2")),
        aero_inputs={n: get(fdm, n) for n in aero_inputs(aircraft)},
        fcs_nonzero=fcs,
    )


# ----------------------------------------------------------------------------------------
# Linearisation and modes


def linearize(fdm):
    lin = jsbsim.FGLinearization(fdm)
    mat = lambda m: [[float(x) for x in row] for row in np.asarray(m).tolist()]
    return dict(
        state_names=list(lin.x_names), state_units=list(lin.x_units),
        input_names=list(lin.u_names), input_units=list(lin.u_units),
        output_names=list(lin.y_names), output_units=list(lin.y_units),
        x0=[float(x) for x in lin.x0], u0=[float(x) for x in lin.u0],
        y0=[float(x) for x in lin.y0],
        A=mat(lin.system_matrix), B=mat(lin.input_matrix),
        C=mat(lin.output_matrix), D=mat(lin.feedforward_matrix),
    )


def metrics(lam):
    """aerostab::modes::metrics: wn = |l|, zeta = -Re l/|l|, period, half/double time."""
    lam = complex(lam)
    wn = abs(lam)
    real = is_real(lam)
    d = dict(re=lam.real, im=0.0 if real else lam.imag, wn=wn,
             zeta=(-lam.real / wn) if wn > 0 else None)
    d["period_s"] = None if real else 2 * math.pi / abs(lam.imag)
    d["time_to_half_s"] = math.log(2) / -lam.real if lam.real < 0 else None
    d["time_to_double_s"] = math.log(2) / lam.real if lam.real > 0 else None
    d["time_constant_s"] = 1 / abs(lam.real) if real and lam.real != 0 else None
    return d


def is_real(lam):
    return abs(lam.imag) <= 1e-9 * max(abs(lam), 1e-300)


def eig_sorted(A):
    w, v = np.linalg.eig(np.asarray(A, dtype=float))
    order = sorted(range(len(w)), key=lambda k: (-abs(w[k]), -w[k].imag))
    return w[order], v[:, order]


def split_roots(w, v):
    """Pairs (one representative, Im > 0, with its eigenvector) and real roots."""
    pairs, reals = [], []
    for k, lam in enumerate(w):
        if is_real(lam):
            reals.append((complex(lam.real, 0.0), v[:, k]))
        elif lam.imag > 0:
            pairs.append((complex(lam), v[:, k]))
    return pairs, reals


def mode(roots):
    """A named mode: its roots (both of a pair) and the metrics of the first root."""
    lams = []
    for lam in roots:
        lams.append(lam)
        if not is_real(lam):
            lams.append(lam.conjugate())
    return dict(eigenvalues=[[l.real, l.imag] for l in lams], **metrics(roots[0]))


def name_longitudinal(w, v):
    pairs, reals = split_roots(w, v)
    p = sorted(pairs, key=lambda t: -abs(t[0]))
    r = sorted(reals, key=lambda t: -abs(t[0]))
    out = {}
    if len(p) == 2:
        out["short_period"] = mode([p[0][0]])
        out["phugoid"] = mode([p[1][0]])
    elif len(p) == 1 and len(r) == 2:
        if abs(p[0][0]) >= math.sqrt(abs(r[0][0]) * abs(r[1][0])):
            out["short_period"] = mode([p[0][0]])
            out["phugoid"] = mode([r[0][0], r[1][0]])
        else:
            out["phugoid"] = mode([p[0][0]])
            out["short_period"] = mode([r[0][0], r[1][0]])
    elif len(r) == 4:
        out["short_period"] = mode([r[0][0], r[1][0]])
        out["phugoid"] = mode([r[2][0], r[3][0]])
    return out


def beta_share(vec, ib, iphi):
    b, f = abs(vec[ib]), abs(vec[iphi])
    return b / (b + f) if b + f > 0 else 0.0


def name_lateral(w, v, ib, iphi):
    pairs, reals = split_roots(w, v)
    r = sorted(reals, key=lambda t: -abs(t[0]))
    out = {}
    if len(pairs) == 1 and len(r) == 2:
        sp = beta_share(pairs[0][1], ib, iphi)
        if sp < beta_share(r[0][1], ib, iphi) and sp < beta_share(r[1][1], ib, iphi):
            out["roll_spiral_oscillation"] = mode([pairs[0][0]])
            out["dutch_roll"] = mode([r[0][0], r[1][0]])
        else:
            out["dutch_roll"] = mode([pairs[0][0]])
            out["roll"] = mode([r[0][0]])
            out["spiral"] = mode([r[1][0]])
    elif len(pairs) == 2:
        p = sorted(pairs, key=lambda t: -beta_share(t[1], ib, iphi))
        out["dutch_roll"] = mode([p[0][0]])
        out["roll_spiral_oscillation"] = mode([p[1][0]])
    elif len(r) == 4:
        out["roll"] = mode([r[0][0]])
        out["dutch_roll"] = mode([r[1][0], r[2][0]])
        out["spiral"] = mode([r[3][0]])
    return out


def block(A, names, sel):
    idx = [names.index(s) for s in sel]
    sub = np.asarray(A)[np.ix_(idx, idx)]
    w, v = eig_sorted(sub)
    return idx, sub, w, v


def modes(lin):
    A = np.asarray(lin["A"])
    names = lin["state_names"]
    out = {}
    i_lon, s_lon, w_lon, v_lon = block(A, names, LON_STATES)
    out["longitudinal"] = dict(states=list(LON_STATES), indices=i_lon,
                               matrix=s_lon.tolist(),
                               eigenvalues=[metrics(l) for l in w_lon],
                               named=name_longitudinal(w_lon, v_lon))
    i_lat, s_lat, w_lat, v_lat = block(A, names, LAT_STATES)
    out["lateral"] = dict(states=list(LAT_STATES), indices=i_lat,
                          matrix=s_lat.tolist(),
                          eigenvalues=[metrics(l) for l in w_lat],
                          named=name_lateral(w_lat, v_lat, LAT_STATES.index("Beta"),
                                             LAT_STATES.index("Phi")))
    # Full A without the propeller Rpm states (their columns are ~1e-10: FGStateSpace's
    # re-initialisation discards an rpm perturbation, so they decouple and only add a
    # meaningless near-zero root that can mix with the altitude root).
    keep = [i for i, n in enumerate(names) if not n.startswith("Rpm")]
    if len(keep) < len(names):
        out["full_including_rpm_eigenvalues"] = [metrics(l) for l in eig_sorted(A)[0]]
    A = A[np.ix_(keep, keep)]
    names = [names[i] for i in keep]
    # Each named sub-block root matched to the nearest unused full-A eigenvalue.
    w, v = eig_sorted(A)
    used = set()
    named = {}
    for grp in ("longitudinal", "lateral"):
        for mname, m in out[grp]["named"].items():
            lams = []
            for re_, im_ in m["eigenvalues"]:
                target = complex(re_, im_)
                k = min((k for k in range(len(w)) if k not in used),
                        key=lambda k: abs(w[k] - target))
                used.add(k)
                lams.append(complex(w[k]))
            first = lams[0]
            named[mname] = dict(eigenvalues=[[l.real, 0.0 if is_real(l) else l.imag]
                                             for l in lams],
                                sub_block_distance=max(
                                    abs(complex(*a) - l) for a, l in
                                    zip(m["eigenvalues"], lams)),
                                **metrics(first))
    # Participation factors |W_ki V_ik| (left x right eigenvector; independent of units).
    try:
        P = np.abs(np.linalg.inv(v).T * v)
    except np.linalg.LinAlgError:
        P = np.abs(v)
    others = []
    for k in range(len(w)):
        if k in used:
            continue
        others.append(dict(dominant_state=names[int(np.argmax(P[:, k]))], **metrics(w[k])))
    out["full"] = dict(states=list(names), eigenvalues=[metrics(l) for l in w],
                       named=named, other_roots=others,
                       note="other_roots: dominant_state has the largest participation "
                            "factor |W_ki V_ik| in that root")
    return out


# ----------------------------------------------------------------------------------------
# Diagnostics


def variant(aircraft, alt, vt, props, tmp, edit_main, edit_file=None):
    fdm, info = load_copy(aircraft, tmp, edit_main, edit_file)
    trim(fdm, alt, vt, props)
    t = dict(alpha_rad=get(fdm, "aero/alpha-rad"),
             elevator_rad=get(fdm, "fcs/elevator-pos-rad"),
             throttle_cmd_norm=get(fdm, "fcs/throttle-cmd-norm[0]"))
    return fdm, info, t, linearize(fdm)


def a_diff(lin_a, lin_b):
    A, B = np.asarray(lin_a["A"]), np.asarray(lin_b["A"])
    d = np.abs(B - A)
    i, j = np.unravel_index(int(np.argmax(d)), d.shape)
    n = lin_a["state_names"]
    return dict(max_abs=float(d[i, j]), at=[n[i], n[j]], original=float(A[i, j]),
                modified=float(B[i, j]))


def named_summary(lin):
    m = modes(lin)
    return {k: [v["re"], v["im"], v["wn"], v["zeta"]]
            for g in ("longitudinal", "lateral") for k, v in m[g]["named"].items()}


def diagnostics(aircraft, alt, vt, props, tmp, lin):
    names = lin["state_names"]
    ia, iq = names.index("Alpha"), names.index("Q")
    out = {}
    res = {}
    for label, scale in (("no_adot", 0.0), ("adot_x20", ADOT_SCALE)):
        _, info, t, l2 = variant(aircraft, alt, vt, props, tmp, edit_adot(scale))
        res[label] = l2
        out[label] = dict(edits=info, trim=t, A_diff=a_diff(lin, l2),
                          named_modes_re_im_wn_zeta=named_summary(l2))
    A0, A1, A20 = (np.asarray(res["no_adot"]["A"]), np.asarray(lin["A"]),
                   np.asarray(res["adot_x20"]["A"]))
    if abs(A1[ia, ia] - A0[ia, ia]) > 1e-6 * abs(A0[ia, ia]):
        r1 = A1[ia, ia] / A0[ia, ia]
        r20 = A20[ia, ia] / A0[ia, ia]
        k = ADOT_SCALE
        ka_imp = 1 - 1 / r1
        ka_one = r1 - 1
        ka_three = (-1 + math.sqrt(max(1 - 4 * (1 - r1), 0.0))) / 2
        out["alpha_row_test"] = dict(
            description="r(k) = A_k[Alpha,Alpha]/A_0[Alpha,Alpha] with CLadot-type terms "
                        "times k. Implicit: r = 1/(1-k*ka); one pass: r = 1+k*ka; "
                        "three-term fixed point: r = 1+k*ka+(k*ka)^2; ka fitted at k=1.",
            r_1=r1, r_20_observed=r20,
            r_20_implicit=1 / (1 - k * ka_imp),
            r_20_one_pass=1 + k * ka_one,
            r_20_three_term=1 + k * ka_three + (k * ka_three) ** 2,
            k_alpha=ka_imp)
    else:
        out["alpha_row_test"] = dict(
            description="the alpha row does not depend on alpha-dot terms in this model "
                        "(no CLadot-type term, or alpha-dot taken from the previous pass)",
            A_alpha_alpha=[A0[ia, ia], A1[ia, ia], A20[ia, ia]])
    kq = (A1[iq, ia] - A0[iq, ia]) / A1[ia, ia]
    out["q_row_test"] = dict(
        description="A_k[Q,Alpha] = A_0[Q,Alpha] + k*kq*A_k[Alpha,Alpha] (qdot uses the "
                    "alpha-dot returned in the Alpha row); kq fitted at k=1",
        kq=kq, A20_Q_Alpha_observed=A20[iq, ia],
        A20_Q_Alpha_predicted=A0[iq, ia] + ADOT_SCALE * kq * A20[ia, ia])
    _, info, t, l3 = variant(aircraft, alt, vt, props, tmp, edit_fcs_main, edit_fcs_file)
    out["fcs_state_cut"] = dict(edits=info, trim=t, A_diff=a_diff(lin, l3),
                                named_modes_re_im_wn_zeta=named_summary(l3))
    rpm = [j for j, n in enumerate(names) if n.startswith("Rpm")]
    if rpm:
        A = np.asarray(lin["A"])
        out["rpm_columns"] = {names[j]: dict(
            max_abs_other_rows=float(max(abs(A[i, j]) for i in range(len(names)) if i != j)),
            diagonal=float(A[j, j])) for j in rpm}
    return out


# ----------------------------------------------------------------------------------------


def run_case(name, alt, vt, props, diag, tmp):
    fdm, _ = load_copy(name, tmp)
    try:
        trim(fdm, alt, vt, props)
    except Exception as e:  # jsbsim.TrimFailureError and friends
        raise RuntimeError("JSBSim FULL trim failed for %s at %g ft, %g ft/s: %s"
                           % (name, alt, vt, e))
    rec = dict(case=name, aircraft=name, xml=aircraft_xml(name),
               jsbsim_version=jsbsim.__version__,
               condition=dict(altitude_ft=alt, vt_fps=vt, gamma_deg=0.0, beta_deg=0.0,
                              trim_mode="full (simulation/do_simple_trim = 1)",
                              set_properties={n: v for n, v in props}))
    rec["trim"] = trim_record(fdm, name)  # before FGLinearization (it leaves dt = 0)
    lin = linearize(fdm)
    lin["method"] = ("FGLinearization: 4th-order central differences, h = 1e-4 in each "
                     "state/input unit; every perturbed point re-initialised from the IC "
                     "with integration suspended and engines at steady state")
    rec["linearization"] = lin
    rec["modes"] = modes(lin)
    if diag:
        rec["diagnostics"] = diagnostics(name, alt, vt, props, tmp, lin)
    return rec


def summary(rec):
    t = rec["trim"]
    lines = ["%s: alpha %.4f deg, elevator %.5f rad, throttle %s, thrust %.1f lbf" % (
        rec["case"], math.degrees(t["alpha_rad"]), t["surfaces_rad"].get("elevator", 0.0),
        ", ".join("%.4f" % e["throttle_cmd_norm"] for e in t["engines"]),
        t["thrust_total_lbf"])]
    for grp in ("longitudinal", "lateral"):
        for k, m in rec["modes"][grp]["named"].items():
            lines.append("   %-24s %s  wn %.4f  zeta %s" % (
                k, " ".join("%.5f%+.5fj" % (a, b) for a, b in m["eigenvalues"]), m["wn"],
                "%.4f" % m["zeta"] if m["zeta"] is not None else "-"))
    return "\n".join(lines)


def parse_case(s):
    parts = s.split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError("--case wants NAME,ALT_FT,VT_FPS, got %r" % s)
    try:
        return (parts[0].strip(), float(parts[1]), float(parts[2]))
    except ValueError:
        raise argparse.ArgumentTypeError("--case wants NAME,ALT_FT,VT_FPS, got %r" % s)


def parse_set(s):
    name, eq, value = s.partition("=")
    try:
        if not eq or not name.strip():
            raise ValueError
        return (name.strip(), float(value))
    except ValueError:
        raise argparse.ArgumentTypeError("--set wants PROPERTY=NUMBER, got %r" % s)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="-", help="JSON file to write ('-' = stdout)")
    ap.add_argument("--case", action="append", type=parse_case, default=[],
                    metavar="NAME,ALT_FT,VT_FPS", help="add a level-flight case")
    ap.add_argument("--no-defaults", action="store_true", help="only the --case cases")
    ap.add_argument("--set", action="append", type=parse_set, default=[],
                    metavar="PROPERTY=VALUE",
                    help="set a property before run_ic in every case "
                         "(e.g. gear/gear-cmd-norm=0: the 737 is otherwise trimmed gear down)")
    ap.add_argument("--diagnostics", action="store_true",
                    help="also linearise modified copies (alpha-dot off/x20, FCS cut)")
    ap.add_argument("--summary", action="store_true", help="print a summary to stderr")
    a = ap.parse_args()
    cases = ([] if a.no_defaults else list(DEFAULT_CASES)) + a.case
    if not cases:
        ap.error("no cases")
    out_path = None if a.out == "-" else os.path.abspath(a.out)
    # JSBSim writes its banner and messages to stdout: send them to stderr.
    sys.stdout.flush()
    saved_stdout = os.dup(1)
    os.dup2(2, 1)
    cwd = os.getcwd()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            os.chdir(tmp)
            try:
                out = [run_case(n, h, v, a.set, a.diagnostics, tmp) for n, h, v in cases]
            finally:
                os.chdir(cwd)
    except RuntimeError as e:
        sys.stdout.flush()
        os.dup2(saved_stdout, 1)
        sys.stderr.write("linearize_reference.py: %s\n" % e)
        sys.exit(1)
    sys.stdout.flush()
    os.dup2(saved_stdout, 1)
    text = json.dumps(out, indent=1, allow_nan=False)
    if out_path:
        with open(out_path, "w") as f:
            f.write(text + "\n")
    else:
        sys.stdout.write(text + "\n")
    if a.summary:
        for rec in out:
            sys.stderr.write(summary(rec) + "\n")


if __name__ == "__main__":
    main()
