#!/usr/bin/env python3
"""Reference values from JSBSim itself (PyPI package `jsbsim`, tested with 1.3.3) for
aerostab's engine models (crates/aerostab/tests/jsbsim_engine_pyref.rs).

The aircraft XML is copied with its <flight_control>, <system>, <autopilot>, <input> and
<output> sections removed (FGFCS then copies fcs/throttle-cmd-norm and fcs/mixture-cmd-norm
straight into the engine's throttle and mixture positions) and loaded with the package's
engine path. The airframe is frozen (simulation/integrator/*/* = 0, no integration), so the
engines run at a fixed operating point while time advances.

  --case turbine AIRCRAFT...: for each altitude x Mach x throttle point, the engines are
      started (propulsion/set-running = -1), one step is run so that the propulsion inputs
      hold the point, and FGPropulsion::GetSteadyState marches the engines to steady state;
      written: thrust-lbs, n1, n2 per engine and the operating point JSBSim used. Also spool
      steps: from steady state at one throttle, one time step at another, giving dN2/dt and
      the thrust at the N2 reached (FGTurbine::Run computes thrust after its Seek).
  --list: the package's root directory and aircraft names (for the load-everything test).
  --case piston AIRCRAFT...: the c172x style engine + propeller. Steady: the engine is run
      (time-marched at dt = 1/120 s) until the propeller rpm is constant to 1e-9 relative;
      written: rpm, thrust, torque, induced velocity. Held: from steady state at one throttle
      the throttle is moved and the transient sampled at a few steps; at each sample the
      rpm read before the step is the rpm JSBSim's engine and propeller computed that step's
      power, thrust, torque and induced velocity with. For these samples the engine file is
      copied to <aircraft>/Engines/ with <man-press-lag> 0 (no manifold-pressure lag, so the
      manifold pressure is at its steady value for the rpm, as aerostab models it).

Usage: engine_reference.py --case turbine|piston AIRCRAFT [AIRCRAFT ...] --out FILE.json
       engine_reference.py --case list --out FILE.json
The aircraft and engine files are JSBSim's (GPL/LGPL); they are read from the installed
package, not copied into the aerostab repository.
"""
import argparse
import json
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET

import jsbsim

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from jsbsim_reference import aero_inputs  # noqa: E402 (same directory)

FCS_SECTIONS = ("flight_control", "system", "autopilot", "output", "input")

# Turbine operating points: altitude ft, Mach, throttle (above 1: afterburner, augmethod 2).
TURBINE_POINTS = {
    "737": dict(h=[0.0, 10000.0, 25000.0, 35000.0], mach=[0.1, 0.3, 0.6, 0.8],
                throttle=[0.0, 0.3, 0.6, 0.9, 1.0]),
    "f16": dict(h=[0.0, 15000.0, 30000.0, 45000.0], mach=[0.2, 0.6, 0.9, 1.3],
                throttle=[0.0, 0.5, 1.0, 1.5, 2.0]),
}
# Piston points: (altitude ft, true airspeed ft/s), throttles, mixture.
PISTON_POINTS = {
    "c172x": dict(cond=[(0.0, 80.0), (3000.0, 150.0), (5000.0, 120.0), (8000.0, 180.0)],
                  throttle=[0.3, 0.5, 0.7, 1.0], mixture=[1.0, 0.85]),
}
PROPS_ATMOS = ("atmosphere/P-psf", "atmosphere/T-R", "atmosphere/rho-slugs_ft3",
               "atmosphere/density-altitude", "velocities/mach", "velocities/vt-fps",
               "position/h-sl-ft", "atmosphere/a-fps")


def make_fdm(aircraft, tmp, no_map_lag=False):
    pkg = jsbsim.get_default_root_dir()
    src = os.path.join(pkg, "aircraft", aircraft, aircraft + ".xml")
    tree = ET.parse(src)
    root = tree.getroot()
    for sec in FCS_SECTIONS:
        for e in root.findall(sec):
            root.remove(e)
    dst_dir = os.path.join(tmp, "aircraft", aircraft)
    os.makedirs(dst_dir, exist_ok=True)
    tree.write(os.path.join(dst_dir, aircraft + ".xml"))
    if no_map_lag:
        eng_dir = os.path.join(dst_dir, "Engines")
        os.makedirs(eng_dir, exist_ok=True)
        for e in root.find("propulsion").findall("engine"):
            name = e.get("file")
            text = open(os.path.join(pkg, "engine", name + ".xml")).read()
            text = re.sub(r"\s*<man-press-lag>[^<]*</man-press-lag>", "", text)
            text = text.replace("</piston_engine>",
                                "  <man-press-lag> 0.0 </man-press-lag>\n</piston_engine>")
            with open(os.path.join(eng_dir, name + ".xml"), "w") as f:
                f.write(text)
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    if not fdm.load_model_with_paths(
            aircraft, os.path.join(tmp, "aircraft"), os.path.join(pkg, "engine"),
            os.path.join(pkg, "systems")):
        raise RuntimeError("JSBSim could not load " + aircraft)
    # The aerodynamics reads FCS outputs that no longer exist without the FCS: define them.
    for name in aero_inputs(root):
        fdm[name] = 0.0
    for k in ("rate/rotational", "rate/translational", "position/rotational",
              "position/translational"):
        fdm["simulation/integrator/" + k] = 0
    return fdm, src


def set_point(fdm, h_ft, mach=None, vt=None):
    fdm["ic/h-sl-ft"] = h_ft
    if mach is not None:
        fdm["ic/mach"] = mach
    else:
        fdm["ic/vt-fps"] = vt
    fdm["ic/alpha-rad"] = 0.0
    fdm["ic/beta-rad"] = 0.0
    fdm["ic/gamma-deg"] = 0.0
    fdm["ic/p-rad_sec"] = 0.0
    fdm["ic/q-rad_sec"] = 0.0
    fdm["ic/r-rad_sec"] = 0.0
    fdm.run_ic()


def set_throttle(fdm, t):
    for i in range(fdm.get_propulsion().get_num_engines()):
        fdm["fcs/throttle-cmd-norm[%d]" % i] = t


def atmos(fdm):
    return {k: fdm[k] for k in PROPS_ATMOS}


def turbine(aircraft, tmp):
    fdm, src = make_fdm(aircraft, tmp)
    n = fdm.get_propulsion().get_num_engines()
    pts = TURBINE_POINTS[aircraft]
    steady, spool = [], []
    for h in pts["h"]:
        for m in pts["mach"]:
            set_point(fdm, h, mach=m)
            fdm["propulsion/set-running"] = -1
            for t in pts["throttle"]:
                set_throttle(fdm, t)
                fdm.run()  # loads the propulsion inputs (throttle, atmosphere) for this point
                fdm.get_propulsion().get_steady_state()
                steady.append(dict(
                    throttle=t, atmos=atmos(fdm),
                    thrust_lbs=[fdm["propulsion/engine[%d]/thrust-lbs" % i] for i in range(n)],
                    n1=[fdm["propulsion/engine[%d]/n1" % i] for i in range(n)],
                    n2=[fdm["propulsion/engine[%d]/n2" % i] for i in range(n)]))
            # Spool steps: steady at t0, then one time step at t1.
            for t0, t1 in ((0.2, 0.9), (0.9, 0.2), (0.5, 0.6)):
                set_throttle(fdm, t0)
                fdm.run()
                fdm.get_propulsion().get_steady_state()
                n2_0 = fdm["propulsion/engine[0]/n2"]
                set_throttle(fdm, t1)
                fdm.run()
                spool.append(dict(throttle=t1, atmos=atmos(fdm), n2_before=n2_0,
                                  n2_after=fdm["propulsion/engine[0]/n2"],
                                  thrust_lbs=fdm["propulsion/engine[0]/thrust-lbs"],
                                  dt=fdm["simulation/dt"]))
    return dict(aircraft=aircraft, xml=src, engines=n, steady=steady, spool=spool)


def run_to_steady(fdm, max_steps=20000):
    rpm = fdm["propulsion/engine[0]/propeller-rpm"]
    for k in range(max_steps):
        fdm.run()
        r = fdm["propulsion/engine[0]/propeller-rpm"]
        if k > 200 and abs(r - rpm) <= 1e-9 * max(abs(r), 1.0):
            return k
        rpm = r
    raise RuntimeError("no steady rpm after %d steps" % max_steps)


def prop_values(fdm):
    e = "propulsion/engine[0]/"
    return dict(thrust_lbs=fdm[e + "thrust-lbs"], torque_ftlb=fdm[e + "propeller-torque-ftlb"],
                induced_fps=fdm[e + "prop-induced-velocity_fps"], power_hp=fdm[e + "power-hp"],
                map_inhg=fdm[e + "map-inhg"], power_required_ftlbps=fdm[e + "propeller-power-ftlbps"])


def piston(aircraft, tmp):
    pts = PISTON_POINTS[aircraft]
    fdm, src = make_fdm(aircraft, tmp, no_map_lag=True)
    steady, held = [], []
    for h, vt in pts["cond"]:
        set_point(fdm, h, vt=vt)
        fdm["propulsion/set-running"] = -1
        for mix in pts["mixture"]:
            fdm["fcs/mixture-cmd-norm"] = mix
            for t in pts["throttle"]:
                set_throttle(fdm, t)
                steps = run_to_steady(fdm)
                d = prop_values(fdm)
                d.update(throttle=t, mixture=mix, atmos=atmos(fdm), steps=steps,
                         rpm=fdm["propulsion/engine[0]/propeller-rpm"])
                steady.append(d)
        # Held-rpm samples along transients (mixture 1).
        fdm["fcs/mixture-cmd-norm"] = 1.0
        for t0, t1 in ((1.0, 0.3), (0.3, 1.0), (0.6, 0.8)):
            set_throttle(fdm, t0)
            run_to_steady(fdm)
            set_throttle(fdm, t1)
            for k in range(200):
                rpm = fdm["propulsion/engine[0]/propeller-rpm"]
                fdm.run()
                if k in (0, 3, 15, 60, 199):
                    d = prop_values(fdm)
                    d.update(throttle=t1, mixture=1.0, atmos=atmos(fdm), rpm=rpm,
                             rpm_after=fdm["propulsion/engine[0]/propeller-rpm"],
                             dt=fdm["simulation/dt"])
                    held.append(d)
    return dict(aircraft=aircraft, xml=src, steady=steady, held=held)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("aircraft", nargs="*")
    ap.add_argument("--case", choices=("turbine", "piston", "list"), required=True)
    ap.add_argument("--out", required=True, help="JSON file to write (JSBSim prints to stdout)")
    a = ap.parse_args()
    out_path = os.path.abspath(a.out)
    if a.case == "list":
        pkg = jsbsim.get_default_root_dir()
        names = sorted(d for d in os.listdir(os.path.join(pkg, "aircraft"))
                       if os.path.isfile(os.path.join(pkg, "aircraft", d, d + ".xml")))
        with open(out_path, "w") as f:
            json.dump([dict(root=pkg, aircraft=names)], f)
        return
    with tempfile.TemporaryDirectory() as tmp:
        os.chdir(tmp)
        run = turbine if a.case == "turbine" else piston
        out = [run(ac, os.path.join(tmp, ac)) for ac in a.aircraft]
    with open(out_path, "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    main()
