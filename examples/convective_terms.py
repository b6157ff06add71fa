"""Size of the rail's convective (x-gradient) terms that the contact law leaves out
(docs/theory/coupling.md §2, "x-gradients"), at the default ``ModelParameters.ice()``.

The contact law takes the rail's surface slopes from its rotations (∂_1 u_n = −θ_2,
∂_1 u_2 = θ_n) and drops ∂_1 u_1 (surface strain, in D u_1 of ν1) and ∂_1 θ_n (in D θ_n of φ̃).
With the loads of the coupled solution, the rail's displacements q = G_r f and slopes
q' = G_r' f (``rail_slope_receptance``; rail 2 the mirror of rail 1, contact frames) give, to
first order (without their feedback on the loads), the terms left out, compared with the kept
responses (unit rim height on wheel 1, contact 1):

  ν1:  +∂_1 u_1,r                 vs |ν1|
  ν2:  ∂_1 u_2,r − θ_n,r          vs |ν2|        (lateral shear angle of the Timoshenko rail)
  φ̃:   +∂_1 θ_n,r                 vs |φ̃|
  ϑ_2: −∂_1 u_n,r − θ_2,r         vs |θ_2,r|     (vertical shear angle: tilt of the tangent plane)

Run: python examples/convective_terms.py
"""

from __future__ import annotations

import math

import numpy as np

import wheelwear as ww
from wheelwear import _core
from wheelwear.fast import contact_constants, rail_receptance, rail_slope_receptance, wheelset_receptance


def frame(delta0: float, s_k: float) -> np.ndarray:
    """T_k: global → contact frame k on (translations, rotations)."""
    c, s = math.cos(delta0), s_k * math.sin(delta0)
    return np.kron(np.eye(2), np.array([[1, 0, 0], [0, c, -s], [0, s, c]]))


def main() -> None:
    p = ww.ModelParameters.ice()
    n = np.array([2.0, 3.0, 4.0, 4.5, 5.0, 6.0, 8.0, 10.0])
    omega = -n * p.rotation_speed
    c = contact_constants(p)
    w = np.ascontiguousarray(wheelset_receptance(p, omega))
    r = np.ascontiguousarray(rail_receptance(p, omega))
    r_slope = rail_slope_receptance(p, omega)
    values, loads = _core.contact_transfer(c, omega, w, r)
    t = frame(c["contact_angle"], 1.0)
    print(f"v = {p.speed} m/s; rail terms left out, first order, contact 1, unit C on wheel 1")
    print("    n   omega   |dnu1|/|nu1|  |dnu2|/|nu2|  |dphi|/|phi|  shear/|theta2|")
    for i in range(n.size):
        f_rail = -(t.T @ loads[i, :6, 0])  # load on rail 1, global
        q, dq = t @ (r[i] @ f_rail), t @ (r_slope[i] @ f_rail)
        nu1, nu2, phi = values[i, 1, 0, 0], values[i, 2, 0, 0], values[i, 3, 0, 0]
        ratios = (abs(dq[0]) / abs(nu1), abs(dq[1] - q[5]) / abs(nu2), abs(dq[5]) / abs(phi),
                  abs(-dq[2] - q[4]) / abs(q[4]))
        print(f"{n[i]:5.1f} {omega[i]:7.0f}  " + "  ".join(f"{x:12.3g}" for x in ratios))


if __name__ == "__main__":
    main()
