"""Roots of the coupled fast-time model in the complex plane: det M(s) = 0 (paper Fig. 9).

M(s) is :func:`wheelwear.fast.contact_matrix_s`, s the Laplace frequency in 1/s (e^{st}). The
rail's receptance continues analytically from the real-frequency axis only as far as its first
branch cut (``docs/theory/track.md``, "Complex Laplace frequency"), so roots are sought and
accepted only to the right of :func:`cut_free_bound`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._validate import fail, positive
from ..errors import ConvergenceError
from ..parameters import ModelParameters
from .coupling import contact_matrix_s


def cut_free_bound(params: ModelParameters) -> float:
    """σ_c in 1/s: the rail's receptance has no branch cut for Re s > σ_c.

    For each rod-like direction of the rail a wavenumber on the imaginary axis needs
    Re s ≤ −min(b/(2m), k/b, 1/η) (foundation stiffness k, damping b, inertia m per length,
    relaxation time η; derivation in ``docs/theory/track.md``); the bound is the largest of these
    over the directions (vertical, lateral, longitudinal: m = ρA; torsion: m = ρ(I_y + I_z + Ae²)).
    It is exact for the bar and the torsional bar and is used for the beams as well (there it is
    checked numerically by the rail's tests, not proven). 0 for an undamped direction.
    """
    t = params.track
    rho_a = t.density * t.area
    polar = t.density * (t.inertia_vertical + t.inertia_lateral + t.area * t.shear_centre_depth ** 2)
    bound = -math.inf
    for direction, mass in [("vertical", rho_a), ("lateral", rho_a), ("longitudinal", rho_a), ("torsional", polar)]:
        k, b = getattr(t, f"stiffness_{direction}"), getattr(t, f"damping_{direction}")
        rates = [b / (2 * mass)] + ([k / b] if b > 0 else []) + ([1 / t.relaxation_time] if t.relaxation_time > 0 else [])
        bound = max(bound, -min(rates))
    return bound


@dataclass(frozen=True)
class Root:
    """A certified root λ of det M(s) (1/s), with its certificate: σ_min(M(λ)) and the smallest
    σ_min on a circle of radius ``radius`` (1/s) around λ; ``ratio`` = the first over the second."""

    value: complex
    sigma_min: float
    circle_sigma_min: float
    radius: float
    ratio: float
    iterations: int


def newton_root(params: ModelParameters, seed: complex, *, tolerance: float = 1e-10,
                max_iterations: int = 40, certify_below: float = 1e-8, **matrix_options) -> Root:
    """A root of det M(s) = 0 by Newton's method from ``seed`` (1/s), certified.

    The step is δ = −1/tr(M⁻¹ M′) (= −det M / (det M)′, Jacobi's formula; M′ by a central
    difference of step 1e-6 |s|, relative error ~1e-8, which slows the last steps, not the root);
    it stops when |δ| < ``tolerance`` |s|. Poles of the receptances (uncoupled body modes) are
    poles of det M and repel the iteration. The root is certified when σ_min(M(λ)) is below
    ``certify_below`` times the smallest σ_min at 16 points on the circle |s − λ| = r,
    r = min(0.02 |λ|, half the distance to the cut-free bound): a pole of the receptances cannot
    fake this (there one singular value of M grows, none vanishes), and a regular point has
    σ_min comparable to its neighbours'. ``matrix_options`` go to :func:`contact_matrix_s`.

    Returns:
        :class:`Root` (value in 1/s; e^{λt}: Re λ the decay rate, Im λ the angular frequency).

    Raises:
        ValueError (ParameterError): a seed that is not finite, or left of :func:`cut_free_bound`.
        ConvergenceError: no convergence, an iterate left of the cut-free bound, or no
            certificate.
    """
    seed = complex(seed)
    bound = cut_free_bound(params)
    if not (math.isfinite(seed.real) and math.isfinite(seed.imag)) or seed.real <= bound:
        raise fail("seed", seed, f"must be finite with Re s > {bound:.1f} 1/s (the rail's cut-free region)")
    positive("tolerance", tolerance)
    s = seed
    for iteration in range(1, max_iterations + 1):
        h = 1e-6 * abs(s)
        m, _ = contact_matrix_s(params, [s, s + h, s - h], **matrix_options)
        step = -1.0 / np.trace(np.linalg.solve(m[0], (m[1] - m[2]) / (2 * h)))
        s = s + step
        if not s.real > bound:
            raise ConvergenceError(f"Newton from seed {seed} 1/s left the cut-free region Re s > {bound:.1f} 1/s (at {s})")
        if abs(step) < tolerance * abs(s):
            break
    else:
        raise ConvergenceError(f"Newton from seed {seed} 1/s: no convergence in {max_iterations} iterations (at {s})")
    radius = min(0.02 * abs(s), 0.5 * (s.real - bound))  # the circle stays in the cut-free region
    circle = s + radius * np.exp(2j * np.pi * np.arange(16) / 16)
    _, sigma = contact_matrix_s(params, np.concatenate([[s], circle]), **matrix_options)
    ratio = sigma[0] / sigma[1:].min()
    if not ratio < certify_below:
        raise ConvergenceError(f"Newton from seed {seed} 1/s stopped at {s} with σ_min ratio {ratio:.1e} ≥ {certify_below:.0e}: not a certified root")
    return Root(complex(s), float(sigma[0]), float(sigma[1:].min()), radius, float(ratio), iteration)


__all__ = ["Root", "cut_free_bound", "newton_root"]
