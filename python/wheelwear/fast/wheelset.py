"""Receptance of the flexible rotating wheelset at its two wheel–rail contact points.

The wheelset (``ModelParameters.wheelset``) spins at Ω = v / R_w0 about +y and hangs in its primary
suspension from a wheel frame moving steadily at v. Its 12×12 receptance (displacement per unit
force, rotation per unit moment) is given in the non-rotating frame moving with the wheelset, for
contact 1 then contact 2, each in the DOF order (u, v, w, α, β, γ): x running direction, y along
the axle from contact 1 to contact 2, z up. e^{+jωt} convention. Derivation:
``docs/theory/wheelset.md``.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .. import _core
from .._validate import fail, finite, integer, real_array
from ..parameters import ModelParameters

#: Default radial cubic elements across the disk (12 converge the wheel modes to < 1e-4).
DEFAULT_DISK_ELEMENTS = 12
#: Default highest number of nodal diameters of the disk modes (harmonics above it enter as their
#: static flexibility; 16 converges the receptance to ~1e-4).
DEFAULT_DISK_HARMONICS = 16


def _core_params(params: ModelParameters, disk_elements: int, disk_harmonics: int,
                 rigid_disks: bool, spin: float | None) -> dict[str, float]:
    if not isinstance(params, ModelParameters):
        raise fail("params", type(params).__name__, "must be a wheelwear.ModelParameters")
    ws = params.wheelset
    if params.wheel_radius <= ws.disk_outer_radius:
        raise fail("wheel_radius", params.wheel_radius,
                   f"must exceed wheelset.disk_outer_radius = {ws.disk_outer_radius} (rim depth > 0)")
    flat = {f.name: float(getattr(ws, f.name)) for f in dataclasses.fields(ws)}
    flat.update(
        wheel_radius=float(params.wheel_radius),
        spin=float(params.rotation_speed) if spin is None else finite("spin", spin),
        disk_elements=float(integer("disk_elements", disk_elements, 1)),
        disk_harmonics=float(integer("disk_harmonics", disk_harmonics, 1)),
        rigid_disks=1.0 if rigid_disks else 0.0,
    )
    return flat


def wheelset_receptance(params: ModelParameters, omega, *,
                        disk_elements: int = DEFAULT_DISK_ELEMENTS,
                        disk_harmonics: int = DEFAULT_DISK_HARMONICS,
                        rigid_disks: bool = False,
                        spin: float | None = None) -> np.ndarray:
    """The wheelset's receptance at the two contact points.

    Args:
        params: the model parameters (wheelset geometry, steel, suspension; speed v and running
            radius R_w0 give the spin Ω = v / R_w0, rad/s).
        omega: angular frequencies ω, rad/s, 1-D array (non-zero: the free spin about the axle has
            no static receptance). Negative ω give the complex conjugate.
        disk_elements: radial cubic Hermite elements of the disk's Ritz model.
        disk_harmonics: highest number of nodal diameters m of the disk modes (m = 0..M).
        rigid_disks: treat disks and rims as rigid (their inertia stays on the hubs).
        spin: override of the spin Ω, rad/s (default v / R_w0; 0 for a wheelset at rest).

    Returns:
        complex array of shape (len(omega), 12, 12): m/N, m/(N m), rad/N, rad/(N m); rows and
        columns (u, v, w, α, β, γ) of contact 1, then of contact 2.
    """
    w = np.ascontiguousarray(real_array("omega", omega), dtype=np.float64)
    if np.any(w == 0.0):
        raise fail("omega", "array containing 0", "must not contain 0 (free spin about the axle)")
    return _core.wheelset_receptance(_core_params(params, disk_elements, disk_harmonics, rigid_disks, spin), w)
