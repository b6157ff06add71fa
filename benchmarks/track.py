"""Benchmark: the rail's 6×6 contact-point receptance at 2,000 frequencies.

wheelwear.fast.rail_receptance (Rust, one call, rayon over frequencies) against a NumPy loop that
does the same per frequency: the determinant polynomial of each direction's operator K(κ) →
numpy.roots → null vectors → jump conditions with numpy.linalg.solve → lever arms. Both run here,
in this process; the ratio is printed, and the two results are compared.

Run:  python benchmarks/track.py
"""

from __future__ import annotations

import time

import numpy as np
from numpy.polynomial import Polynomial as P

import wheelwear
from wheelwear.fast import rail_receptance


def operators(t, w, v):
    """K(κ) of bar, torsion, vertical and lateral beam as matrices of numpy Polynomials in κ."""
    kap = P([0, 1])
    p = P([1j * w, -v])
    mu = 1 + t.relaxation_time * p
    rho = t.density
    out = []
    for s, m, k, b in [(t.young_modulus * t.area, rho * t.area, t.stiffness_longitudinal, t.damping_longitudinal),
                       (t.shear_modulus * t.torsion_constant,
                        rho * (t.inertia_vertical + t.inertia_lateral + t.area * t.shear_centre_depth**2),
                        t.stiffness_torsional, t.damping_torsional)]:
        out.append([[m * p**2 + k + b * p - s * mu * kap**2]])
    for inertia, kc, k, b in [(t.inertia_vertical, t.shear_coefficient_vertical, t.stiffness_vertical, t.damping_vertical),
                              (t.inertia_lateral, t.shear_coefficient_lateral, t.stiffness_lateral, t.damping_lateral)]:
        ga = kc * t.shear_modulus * t.area * mu
        out.append([[rho * t.area * p**2 + k + b * p - ga * kap**2, ga * kap],
                    [-ga * kap, rho * inertia * t.rotary_inertia_factor * p**2 - t.young_modulus * inertia * mu * kap**2 + ga]])
    return out


def point(K):
    """Point receptance of one operator by numpy.roots and the jump conditions."""
    n = len(K)
    det = K[0][0] if n == 1 else K[0][0] * K[1][1] - K[0][1] * K[1][0]
    m = max(len(e.coef) for row in K for e in row) - 1
    roots = np.roots(det.coef[::-1])
    cols, xs, ahead = [], [], []
    for r in roots:
        if n == 1:
            x = np.array([1.0 + 0j])
        else:
            a = np.array([[e(r) for e in row] for row in K])
            c1, c2 = np.array([-a[0, 1], a[0, 0]]), np.array([a[1, 1], -a[1, 0]])
            x = c1 if np.linalg.norm(c1) > np.linalg.norm(c2) else c2
            x = x / np.linalg.norm(x)
        sign = 1.0 if r.real < 0 else -1.0
        cols.append(sign * np.concatenate([x * r**j for j in range(m)]))
        xs.append(x)
        ahead.append(r.real < 0)
    lead = np.array([[e.coef[m] if len(e.coef) > m else 0.0 for e in row] for row in K])
    rhs = np.zeros((n * m, n), complex)
    rhs[n * (m - 1):] = np.linalg.inv(lead)
    c = np.linalg.solve(np.array(cols).T, rhs)
    return sum(np.outer(x, c[i]) for i, (x, a) in enumerate(zip(xs, ahead)) if a)


def numpy_receptance(t, w, v):
    bar, tors, vert, lat = (point(K) for K in operators(t, w, v))
    r = np.zeros((6, 6), complex)
    r[0, 0], r[3, 3] = bar[0, 0], tors[0, 0]
    r[2, 2], r[2, 4], r[4, 2], r[4, 4] = vert[0, 0], -vert[0, 1], -vert[1, 0], vert[1, 1]
    r[1, 1], r[1, 5], r[5, 1], r[5, 5] = lat[0, 0], lat[0, 1], lat[1, 0], lat[1, 1]
    T = np.eye(6)
    T[0, 4] = t.head_height
    T[1, 3] = -(t.head_height + t.shear_centre_depth)
    return T @ r @ T.T


def main() -> None:
    p = wheelwear.ModelParameters()
    omega = 2 * np.pi * np.linspace(-2000.0, 2000.0, 2000)
    t0 = time.perf_counter()
    fast = rail_receptance(p, omega)
    t_fast = time.perf_counter() - t0
    t0 = time.perf_counter()
    slow = np.array([numpy_receptance(p.track, w, p.speed) for w in omega])
    t_numpy = time.perf_counter() - t0
    diff = np.max(np.abs(fast - slow)) / np.max(np.abs(fast))
    print(f"rail_receptance, 2000 frequencies, v = {p.speed} m/s")
    print(f"  wheelwear (Rust, one call): {t_fast * 1e3:9.2f} ms")
    print(f"  NumPy loop (roots + solve): {t_numpy * 1e3:9.2f} ms")
    print(f"  ratio NumPy / wheelwear:    {t_numpy / t_fast:9.1f}")
    print(f"  max |difference| / max |R|: {diff:.2e}")


if __name__ == "__main__":
    main()
