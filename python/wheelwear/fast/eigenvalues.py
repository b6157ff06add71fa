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

from .. import _core
from .._validate import fail, positive
from ..errors import ConvergenceError
from ..parameters import ModelParameters
from .coupling import contact_matrix_s


def cut_free_bound(params: ModelParameters) -> float:
    """σ_c in 1/s: the rail's receptance at complex s has no branch cut for Re s > σ_c.

    Exact (Rust ``rail::cut_free_bound``; proof in ``docs/theory/track.md``, "The cut-free
    bound"): a cut at Re s = σ is a real wavenumber k of the moving-load problem, which happens iff
    the rail's own dispersion relation P_k(s') = M s'² + C(k) s' + K(k) (foundation and rail, no
    load; s' = s − jvk, so Re s' = Re s) has a root with Re s' = σ. σ_c is the supremum over real
    k of the rightmost root, per direction group (bar; vertical Timoshenko beam; lateral
    Timoshenko beam coupled with torsion through the shear-centre offset), the largest over the
    groups; it does not depend on the speed. For a rod, and for a beam without rotary inertia,
    it is max(σ₀, −1/η), σ₀ the rightmost root of m s² + b s + k (foundation stiffness k, damping
    b, inertia m per length, relaxation time η). σ_c ≤ 0; 0 when some wave is undamped.

    Raises:
        ValueError (ParameterError): invalid track parameters (the field named), and
            ``relaxation_time`` = 0 together with ``rotary_inertia_factor`` = 0 (not implemented).
    """
    values = params.track.to_dict()
    values["speed"] = params.speed
    return _core.rail_cut_free_bound(values)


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
