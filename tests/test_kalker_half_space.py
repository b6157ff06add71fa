"""An independent check of Kalker's Table E.3, including the unconfirmed C33 columns: a direct
numerical solution of steady rolling with full adhesion (Kalker's linear theory) on the elastic
half-space.

Method (the discretisation of Kalker's CONTACT, written here from the equations): two identical
elastic half-spaces (quasi-identity: normal and tangential problems decouple), piecewise-constant
tangential tractions on n × n rectangular cells whose centres lie inside the ellipse
(x/a)² + (y/b)² < 1 with ab = 1 and G = 1; relative surface displacement from Cerruti's solution
integrated exactly over each cell (Love's antiderivatives; compliance doubled for two bodies):

    u_x = (1/π) ∬ [((1−ν)/r + ν X²/r³) p_x + ν XY/r³ p_y],  u_y likewise with x ↔ y;

no slip anywhere (material enters at the leading edge x = +a): per cell,
u(x + Δx) − u(x) = Δx (ν_x − φ y, ν_y + φ (x + Δx/2)). Forces F = Σ p ΔA and the spin moment give
C11, C22, C23 (from F_y under spin, and by reciprocity from M_z under lateral creepage), C33.
Because the staircase area N ΔA differs from πab, each coefficient is rescaled by
(πab/(N ΔA))^{k/2}, k = 2, 2, 3, 4 (F ∝ c^k at similar shape).

Convergence (``python tests/test_kalker_half_space.py 60`` prints it): the error is O(h) and
positive; at n = 30 C11, C22 lie within +2.0 % of the confirmed values and C33 within +2.9 %, at
n = 60 within +1.2 % and +1.3 %, and the Richardson extrapolation 2 C(60) − C(30) reproduces all
of C11, C22, C23, C33 at a/b = 0.5, 1, 2 and ν = 0, ¼, ½ within 0.4 % (the table's rounding),
except C11(a/b = 0.5, ν = ½) at +0.7 %. The
test uses n = 30 (3 s): absolute tolerances 2.5 % (C11, C22) and 3.5 % (C33, whose n = 30 → 60
change of up to 1.6 % implies an O(h) error of up to 3.2 % at n = 30); the ν-dependence
C33(ν)/C33(¼), where the bias cancels, to 1.5 %.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest

from test_kalker import TABLE_E3

NODES = (0.0, 0.25, 0.5)


def _log_sum(a: np.ndarray, b: np.ndarray, r: np.ndarray) -> np.ndarray:
    """ln(a + r), r = √(a² + b²), without cancellation for a < 0; 0 where a + r = 0."""
    s = np.where(a >= 0, a + r, b * b / np.maximum(r - a, 1e-300))
    return np.log(np.where(s > 0, s, 1.0))


def _cell_integrals(xf, yf, xc, yc, hx, hy):
    """∬ X²/r³, ∬ Y²/r³, ∬ XY/r³ over cells [xc ± hx] × [yc ± hy] at field points (xf, yf)."""
    x = xf[:, None] - xc[None, :]
    y = yf[:, None] - yc[None, :]
    ixx = iyy = ixy = 0.0
    for sx, sy, w in ((hx, hy, 1), (-hx, hy, -1), (hx, -hy, -1), (-hx, -hy, 1)):
        # antiderivatives: Y ln(X + r), X ln(Y + r), −r
        X, Y = x + sx, y + sy
        r = np.hypot(X, Y)
        ixx = ixx + w * np.where(Y == 0, 0.0, Y * _log_sum(X, Y, r))
        iyy = iyy + w * np.where(X == 0, 0.0, X * _log_sum(Y, X, r))
        ixy = ixy + w * -r
    return ixx, iyy, ixy


def half_space_coefficients(a_over_b: float, n: int) -> dict[float, tuple[float, ...]]:
    """{ν: (C11, C22, C23 from spin, C23 by reciprocity, C33)} for ν = 0, ¼, ½."""
    a, b = np.sqrt(a_over_b), 1.0 / np.sqrt(a_over_b)
    dx, dy = 2 * a / n, 2 * b / n
    xs, ys = -a + dx * (np.arange(n) + 0.5), -b + dy * (np.arange(n) + 0.5)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    inside = (gx / a) ** 2 + (gy / b) ** 2 < 1.0
    xc, yc = gx[inside], gy[inside]
    m = xc.size
    area = m * dx * dy
    here = _cell_integrals(xc, yc, xc, yc, dx / 2, dy / 2)
    ahead = _cell_integrals(xc + dx, yc, xc, yc, dx / 2, dy / 2)
    dxx, dyy, dxy = (p - q for p, q in zip(ahead, here))
    rhs = np.zeros((2 * m, 3))
    rhs[:m, 0] = dx                                    # ν_x = 1
    rhs[m:, 1] = dx                                    # ν_y = 1
    rhs[:m, 2], rhs[m:, 2] = -dx * yc, dx * (xc + dx / 2)   # φ = 1
    out = {}
    for nu in NODES:
        kxx = ((1 - nu) * (dxx + dyy) + nu * dxx) / np.pi
        kyy = ((1 - nu) * (dxx + dyy) + nu * dyy) / np.pi
        kxy = nu * dxy / np.pi
        p = np.linalg.solve(np.block([[kxx, kxy], [kxy, kyy]]), rhs)
        px, py = p[:m] * dx * dy, p[m:] * dx * dy
        fx, fy = px.sum(axis=0), py.sum(axis=0)
        mz = (xc[:, None] * py - yc[:, None] * px).sum(axis=0)
        s = np.pi / area  # ab = 1
        out[nu] = (-fx[0] * s, -fy[1] * s, -fy[2] * s ** 1.5, mz[1] * s ** 1.5, -mz[2] * s ** 2)
    return out


def table(a_over_b: float) -> list[tuple[float, float, float]]:
    return next(cols for aob, cols in TABLE_E3 if abs(aob - a_over_b) < 1e-12)


@pytest.fixture(scope="module", params=[0.5, 1.0, 2.0])
def solved(request):
    return request.param, half_space_coefficients(request.param, 30)


def test_solver_reproduces_the_confirmed_coefficients(solved):
    aob, c = solved
    c11, c22, c23, _ = table(aob)
    for k, nu in enumerate(NODES):
        assert c[nu][0] == pytest.approx(c11[k], rel=0.025)
        assert c[nu][1] == pytest.approx(c22[k], rel=0.025)
        assert c[nu][3] <= c23[k] <= c[nu][2], "C23 bracketed by its two estimates"


def test_c33_all_columns(solved):
    """C33 at ν = ¼ (confirmed) and at ν = 0, ½ (unconfirmed) within the solver's accuracy; the
    ν-dependence relative to ν = ¼, where the discretisation bias cancels, within 1.5 %."""
    aob, c = solved
    c33 = table(aob)[3]
    for k, nu in enumerate(NODES):
        assert c[nu][4] == pytest.approx(c33[k], rel=0.035)
        assert c[nu][4] / c[0.25][4] == pytest.approx(c33[k] / c33[1], rel=0.015)


if __name__ == "__main__":
    # Grid n and n/2, and the Richardson extrapolation 2 C(n) − C(n/2) against the table.
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 60
    names = ("C11", "C22", "C23 (spin)", "C23 (recipr.)", "C33")
    for aob in (0.5, 1.0, 2.0):
        fine, coarse, tab = half_space_coefficients(aob, n), half_space_coefficients(aob, n // 2), table(aob)
        for k, nu in enumerate(NODES):
            want = (tab[0][k], tab[1][k], tab[2][k], tab[2][k], tab[3][k])
            cells = []
            for i, name in enumerate(names):
                extrapolated = 2 * fine[nu][i] - coarse[nu][i]
                cells.append(f"{name} {fine[nu][i]:.3f} → {extrapolated:.3f} ({want[i]}, "
                             f"{extrapolated / want[i] - 1:+.1%})")
            print(f"a/b = {aob}, ν = {nu}: " + "; ".join(cells))
