#!/usr/bin/env python3
"""Lift-curve slopes of flat rectangular wings from AeroSandbox's vortex-lattice method.

Independent reference for crates/aerostab/tests/geometry_aerosandbox.rs (run live by that
test). Wing: chord 1 m, span A m, flat (NACA 0012, symmetric), mirrored about y = 0, uniform
chordwise and cosine spanwise spacing (AVL's Cspace = 0.0, Sspace = 1.0), the panelling of
aerostab's test wing (crates/aerostab/tests/support/wings.rs).
CL_alpha per radian from a central difference at alpha = +-1 deg (the lattice is linear).

Usage: python3 rectangular_reference.py NCHORD NSPAN_HALF A [A ...]
Prints one JSON object {"aerosandbox": version, "n_chord": .., "n_span": .., "CLa": {"A": value}}.
"""
import json
import sys

import aerosandbox as asb
import numpy as np


def cl_alpha(aspect, nc, ns):
    af = asb.Airfoil("naca0012")
    wing = asb.Wing(
        name="wing",
        symmetric=True,
        xsecs=[
            asb.WingXSec(xyz_le=[0.0, 0.0, 0.0], chord=1.0, airfoil=af),
            asb.WingXSec(xyz_le=[0.0, aspect / 2.0, 0.0], chord=1.0, airfoil=af),
        ],
    )
    ap = asb.Airplane(name="rect", xyz_ref=[0.25, 0, 0], wings=[wing], s_ref=aspect, c_ref=1.0, b_ref=aspect)
    cl = []
    for alpha in (-1.0, 1.0):
        op = asb.OperatingPoint(velocity=30.0, alpha=alpha)
        r = asb.VortexLatticeMethod(ap, op, spanwise_resolution=ns, chordwise_resolution=nc,
                                     chordwise_spacing_function=np.linspace).run()
        cl.append(float(r["CL"]))
    return (cl[1] - cl[0]) / (2.0 * 3.141592653589793 / 180.0)


def main():
    nc, ns = int(sys.argv[1]), int(sys.argv[2])
    aspects = sys.argv[3:]
    out = {"aerosandbox": asb.__version__, "n_chord": nc, "n_span": ns,
           "CLa": {a: cl_alpha(float(a), nc, ns) for a in aspects}}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
