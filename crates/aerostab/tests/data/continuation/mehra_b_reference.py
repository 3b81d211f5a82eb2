#!/usr/bin/env python3
"""Independent reference for Mehra's Aircraft B equilibria in aileron (numpy/scipy only).

Equations and coefficients: Bristol Dynamical Systems Toolbox
(github.com/ecoetzee/Dynamical-Systems-Toolbox-V2, dynasysdemos/aeromehrab/misc/func.m, alpha0 = 0),
in radians. The method differs from aerostab's on purpose:

- continuation by *local parameterisation* (Rheinboldt): at each step the unknown that changed
  most along the last secant is fixed at its next value and the other five are solved by
  scipy.optimize.fsolve with the analytic Jacobian; no arclength, no bordered tangent;
- eigenvalues with numpy.linalg.eigvals of the analytic Jacobian;
- folds: sign change of the secant's aileron component, then fsolve on [f = 0, det f_x = 0];
- Hopf: change in the number of complex eigenvalues (|Im| > 1e-6) with Re > 0, then brentq on
  the real part of the complex eigenvalue nearest the imaginary axis.

Usage: mehra_b_reference.py --elevator DEG [--range-deg 45] --out FILE.json
"""
import argparse
import json

import numpy as np
from scipy.optimize import brentq, fsolve


def rates(z, de):
    a, b, p, q, r, da = z
    return np.array([
        q - p * b - 3.0 * a,
        -0.056 * b + p * a - r,
        -110.1 * b + 1.512 * r - 21.64 * p - 0.706 * q * r - 326.3 * da,
        -12.34 * a - 2.205 * q + 0.960 * p * r - 33.24 * de + 0.391 * p * b,
        3.705 * b - 0.259 * r - 0.787 * p * q,
    ])


def jac(z):
    """Analytic d f / d (alpha, beta, p, q, r, da): 5 x 6."""
    a, b, p, q, r, da = z
    return np.array([
        [-3.0, -p, -b, 1.0, 0.0, 0.0],
        [p, -0.056, a, 0.0, -1.0, 0.0],
        [0.0, -110.1, -21.64, -0.706 * r, 1.512 - 0.706 * q, -326.3],
        [-12.34, 0.391 * p, 0.960 * r + 0.391 * b, -2.205, 0.960 * p, 0.0],
        [0.0, 3.705, -0.787 * q, -0.787 * p, -0.259, 0.0],
    ])


def solve_fixed(z_guess, k, value, de):
    """Solves f = 0 with component k of z fixed at value."""
    free = [i for i in range(6) if i != k]

    def g(u):
        z = np.empty(6)
        z[free] = u
        z[k] = value
        return rates(z, de)

    def dg(u):
        z = np.empty(6)
        z[free] = u
        z[k] = value
        return jac(z)[:, free]

    u, info, ier, _ = fsolve(g, z_guess[free], fprime=dg, full_output=True, xtol=1e-13)
    z = np.empty(6)
    z[free] = u
    z[k] = value
    ok = ier == 1 and np.max(np.abs(rates(z, de))) < 1e-9
    return z, ok


def complex_unstable(z):
    ev = np.linalg.eigvals(jac(z)[:, :5])
    return int(np.sum((ev.real > 0) & (np.abs(ev.imag) > 1e-6)))


def critical_re(z):
    ev = np.linalg.eigvals(jac(z)[:, :5])
    c = ev[ev.imag > 1e-6]
    if len(c) == 0:
        return np.nan, np.nan
    e = c[np.argmin(np.abs(c.real))]
    return e.real, e.imag


def branch(de, direction, lim, h=0.004):
    a0 = -33.24 * de / (12.34 + 3 * 2.205)
    z = np.array([a0, 0.0, 0.0, 3 * a0, 0.0, 0.0])
    z, _ = solve_fixed(z, 5, 0.0, de)
    j = jac(z)
    d = np.append(np.linalg.solve(j[:, :5], -j[:, 5]), 1.0) * direction
    d /= np.linalg.norm(d)
    folds, hopfs = [], []
    nc = complex_unstable(z)
    for _ in range(200000):
        k = int(np.argmax(np.abs(d)))
        step = h
        while True:
            z1, ok = solve_fixed(z + step * d, k, z[k] + step * np.sign(d[k]), de)
            if ok and np.linalg.norm(z1 - z) < 3 * step:
                break
            step /= 2
            if step < 1e-7:
                return folds, hopfs
        d1 = (z1 - z) / np.linalg.norm(z1 - z)
        if np.sign(d1[5]) != np.sign(d[5]) and np.sign(d[5]) != 0:
            def ext(w):
                return np.append(rates(w, de), np.linalg.det(jac(w)[:, :5]))
            w = fsolve(ext, z1, xtol=1e-12)
            folds.append(w)
        nc1 = complex_unstable(z1)
        if nc1 != nc:
            ra, _ = critical_re(z)
            rb, _ = critical_re(z1)
            if np.isfinite(ra) and np.isfinite(rb) and ra * rb < 0:
                za = z.copy()

                def phi(c):
                    t = (c - za[k]) / (z1[k] - za[k])
                    zz, _ = solve_fixed(za + t * (z1 - za), k, c, de)
                    return critical_re(zz)[0]

                c = brentq(phi, z[k], z1[k], xtol=1e-15)
                t = (c - z[k]) / (z1[k] - z[k])
                zh, _ = solve_fixed(z + t * (z1 - z), k, c, de)
                re_h, om = critical_re(zh)
                # A pair that turns real with Re changing sign is not a Hopf crossing.
                if abs(re_h) < 1e-8 and om > 1e-3:
                    hopfs.append((zh, om))
        nc = nc1
        z, d = z1, d1
        if abs(z[5]) > lim:
            break
    return folds, hopfs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--elevator", type=float, required=True, help="elevator, deg")
    ap.add_argument("--range-deg", type=float, default=45.0)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    de = np.radians(a.elevator)
    lim = np.radians(a.range_deg)
    folds, hopfs = [], []
    for direction in (-1.0, 1.0):
        f, h = branch(de, direction, lim)
        folds += f
        hopfs += h
    out = {
        "elevator_deg": a.elevator,
        "folds": [{"aileron_deg": float(np.degrees(w[5])), "alpha_deg": float(np.degrees(w[0]))}
                  for w in folds if abs(w[5]) <= lim],
        "hopf": [{"aileron_deg": float(np.degrees(w[5])), "alpha_deg": float(np.degrees(w[0])),
                  "frequency_rad_s": float(om)} for w, om in hopfs if abs(w[5]) <= lim],
    }
    with open(a.out, "w") as fh:
        json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
