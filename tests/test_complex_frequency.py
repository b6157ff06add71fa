"""The coupled fast-time model at complex Laplace frequency s (e^{st}, 1/s): the wheelset's
receptance and the assembled M(s) continue the real-frequency ones analytically."""

import numpy as np
import pytest

import wheelwear as ww
from wheelwear import _core
from wheelwear.errors import ParameterError
from wheelwear.fast import (contact_matrix_s, cut_free_bound, newton_root, rail_receptance, rail_slope_receptance,
                            transfer_array, wheelset_receptance)
from wheelwear.fast.coupling import contact_constants
from wheelwear.fast.wheelset import DEFAULT_DISK_ELEMENTS, DEFAULT_DISK_HARMONICS, _core_params

P = ww.ModelParameters.ice()
WHEELSET = _core_params(P, DEFAULT_DISK_ELEMENTS, DEFAULT_DISK_HARMONICS, False, None)
# Points near the modes of interest (paper Fig. 9: λ5 = −62.8 + 719.0j 1/s), both half-planes.
POINTS = [-62.8 + 719.0j, -62.8 - 719.0j, -20.0 + 450.0j, 30.0 + 1500.0j]


def cauchy_riemann_defect(f, s, h):
    """max |∂f/∂x + j ∂f/∂y| / max |∂f/∂x| by central differences of step h (1/s) at s = x + jy:
    zero for an analytic f up to O(h²) truncation and round-off / h."""
    fx = (f(s + h) - f(s - h)) / (2 * h)
    fy = (f(s + 1j * h) - f(s - 1j * h)) / (2j * h)
    return np.max(np.abs(fx - fy)) / np.max(np.abs(fx))


def test_wheelset_at_s_equal_j_omega_is_the_real_frequency_receptance():
    omega = np.array([-2000.0, -719.0, 150.0, 900.0])
    got = _core.wheelset_receptance_s(WHEELSET, 1j * omega)
    want = wheelset_receptance(P, omega)
    assert np.max(np.abs(got - want)) <= 1e-12 * np.max(np.abs(want))


@pytest.mark.parametrize("s", POINTS)
def test_wheelset_receptance_is_analytic_in_s(s):
    # Nearest singularities: the damped wheelset modes, |Re λ| ≳ 1 1/s from the real axis, the
    # closest ≳ 10 1/s away from these points; h = 1e-3: truncation (h/d)² ≲ 1e-8.
    f = lambda z: _core.wheelset_receptance_s(WHEELSET, np.array([z]))[0]
    assert cauchy_riemann_defect(f, s, 1e-3) < 1e-5


def test_coupled_matrix_at_s_equal_j_omega_is_the_real_frequency_assembly():
    constants = contact_constants(P)
    for omega in [-5 * P.rotation_speed, -719.0, 1200.0]:
        w = np.array([omega])
        want, *_ = _core.contact_matrix(constants, omega, wheelset_receptance(P, w)[0],
                                        rail_receptance(P, w)[0], rail_slope_receptance(P, w)[0])
        m, sigma = contact_matrix_s(P, [1j * omega])
        assert np.max(np.abs(m[0] - want)) <= 1e-12 * np.max(np.abs(want))
        assert sigma[0] == pytest.approx(np.linalg.svd(want, compute_uv=False)[-1], rel=1e-10)


def test_coupled_matrix_of_a_real_system_is_conjugate_symmetric():
    # The fast-time equations are real in the time domain, so M(s̄) = conj M(s).
    m, _ = contact_matrix_s(P, [-62.8 + 719.0j, -62.8 - 719.0j])
    assert np.max(np.abs(m[1] - m[0].conj())) <= 1e-12 * np.max(np.abs(m[0]))


@pytest.mark.parametrize("s", POINTS)
def test_det_of_the_coupled_matrix_is_analytic_in_s(s):
    # det M is analytic where both receptances are (away from their poles and the rail's branch
    # cuts, Re s ≲ −200 1/s); h = 1e-3 1/s: truncation ≲ 1e-8, round-off ~1e-13/h = 1e-10.
    f = lambda z: np.linalg.det(contact_matrix_s(P, [z])[0][0])
    assert cauchy_riemann_defect(f, s, 1e-3) < 1e-5


@pytest.mark.parametrize("bad", [[np.nan + 1j], [0.0], [[1j]]])
def test_bad_laplace_frequencies_are_rejected_naming_s(bad):
    with pytest.raises(ParameterError, match="^s"):
        contact_matrix_s(P, bad)


def test_cut_free_bound_is_the_slowest_foundation_decay_rate():
    # Default track: lateral and longitudinal b/(2ρA) = 27e3/(2 · 60.2) ≈ 224 1/s is the smallest
    # of the rates (vertical 747, torsion ≈ 240, k/b ≈ 2222, 1/η = 2e5).
    t = P.track
    assert cut_free_bound(P) == pytest.approx(-t.damping_lateral / (2 * t.density * t.area), rel=1e-14)
    undamped = P.replace(track=t.replace(damping_torsional=0.0))
    assert cut_free_bound(undamped) == 0.0


def _peak(q, j, lo, hi):
    """The harmonic order (real) of the largest |H_q1j(n)| for n in [lo, hi]."""
    n = np.linspace(lo, hi, 241)
    return n[np.argmax(np.abs(transfer_array(P, n)[q, 0, j]))]


@pytest.mark.parametrize("lo, hi", [(4.0, 4.8), (5.5, 6.3)])
def test_newton_finds_a_certified_stable_root_under_each_force_peak(lo, hi):
    # A peak of |d_F| at real ω = nΩ from a damped mode λ lies within its half-power band,
    # |Im λ − nΩ| ≤ |Re λ| (single pole on a smooth background). The root is certified
    # (σ_min(M(λ)) < 1e-8 of σ_min around it), lies in the left half-plane, and the conjugate
    # seed gives the conjugate root (the equations are real in time).
    n = _peak(0, 0, lo, hi)
    w = n * P.rotation_speed
    root = newton_root(P, -0.05 * w + 1j * w)
    assert root.ratio < 1e-8
    assert root.value.real < 0.0
    assert abs(root.value.imag - w) <= abs(root.value.real)
    mirror = newton_root(P, -0.05 * w - 1j * w)
    assert abs(mirror.value - root.value.conjugate()) <= 1e-8 * abs(root.value)


def test_newton_rejects_seeds_beyond_the_rails_branch_cuts():
    with pytest.raises(ParameterError, match="^seed"):
        newton_root(P, cut_free_bound(P) - 1.0 + 700j)
