"""Benchmark: the wheelset receptance at 2,000 frequencies.

Prints the time per frequency and its ratio to the floor, one dense complex LU (LAPACK zgetrf via
scipy.linalg.lu_factor) of the assembled system of the same size, measured in the same run:
  * the node system the method factors per frequency (24 DOFs: journals and hubs, with the disk
    modes condensed), and
  * the full assembled system, nodes plus every disk modal coordinate of both wheels, which a
    direct solution of M(ω) x = f would factor.
Run: python benchmarks/wheelset.py [--frequencies N] [--skip-full]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import scipy.linalg

import wheelwear as ww
from wheelwear.fast import wheelset_receptance
from wheelwear.fast.wheelset import DEFAULT_DISK_ELEMENTS, DEFAULT_DISK_HARMONICS


def best_of(repeats: int, run) -> float:
    """Smallest wall time of `repeats` calls, s."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times)


def lu_time(n: int, repeats: int) -> float:
    """Time of one dense complex LU of an n×n matrix, s."""
    rng = np.random.default_rng(1)
    a = rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n))
    return best_of(repeats, lambda: scipy.linalg.lu_factor(a, overwrite_a=False, check_finite=False))


def full_size(elements: int, harmonics: int) -> int:
    """Unknowns of the uncondensed system: 24 node DOFs + disk modal coordinates of both wheels
    (clamped Ritz DOFs: plate 2(N+1) − 2, membrane 4(N+1) − 2; two families for m ≥ 1)."""
    per_family = (2 * (elements + 1) - 2) + (4 * (elements + 1) - 2)
    return 24 + 2 * per_family * (1 + 2 * harmonics)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frequencies", type=int, default=2000)
    parser.add_argument("--skip-full", action="store_true", help="skip the LU of the full system")
    args = parser.parse_args()
    params = ww.ModelParameters()
    omega = 2 * np.pi * np.linspace(1.0, 2000.0, args.frequencies)

    build = best_of(3, lambda: wheelset_receptance(params, omega[:1]))
    sweep = best_of(3, lambda: wheelset_receptance(params, omega))
    per_frequency = (sweep - build) / len(omega)
    print(f"wheelset receptance, {len(omega)} frequencies, {DEFAULT_DISK_ELEMENTS} radial elements, "
          f"m = 0..{DEFAULT_DISK_HARMONICS}")
    print(f"  model build (modes, static tail):  {build * 1e3:9.2f} ms")
    print(f"  sweep total:                       {sweep * 1e3:9.2f} ms")
    print(f"  per frequency (sweep − build):     {per_frequency * 1e6:9.2f} µs")

    node_lu = lu_time(24, 2000)
    print(f"  floor, LU of the 24×24 node system: {node_lu * 1e6:8.2f} µs  ratio {per_frequency / node_lu:8.2f}×")
    if not args.skip_full:
        n = full_size(DEFAULT_DISK_ELEMENTS, DEFAULT_DISK_HARMONICS)
        full_lu = lu_time(n, 1)
        print(f"  floor, LU of the full {n}×{n} system: {full_lu * 1e6:10.0f} µs  "
              f"ratio {per_frequency / full_lu:8.5f}×")


if __name__ == "__main__":
    main()
