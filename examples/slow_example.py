"""The slow-time engine on the modal example table: writes docs/figures/slow_example.png.

Run: python examples/slow_example.py
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import wheelwear as ww  # noqa: E402
from wheelwear import plot  # noqa: E402
from wheelwear.transfer import EXAMPLE_MODES, EXAMPLE_STATIC, example_table, modal_table  # noqa: E402

N, SPEED = 20, 65.0
G, AB = 80.77e9, 7.16e-3 * 5.39e-3


def main() -> None:
    table = example_table(N)
    C0 = ww.initial.spectrum(np.r_[100e-6, 4e-6 / np.arange(2, N + 1)], np.linspace(0, 3, N))
    C0[1, 1:] *= np.exp(1j * np.pi / 2)  # wheel 2 a quarter turn out of phase
    D0 = ww.initial.uniform_wear(N, 2e-12)
    distance = np.linspace(0, 455_000, 92)
    result = ww.slow.integrate(
        table, C0, D0, distance_km=distance, speed=SPEED, power_scale=G * AB * SPEED / (2 * np.pi),
        C11=4.62, C22=4.18, C33=0.99, ab=AB, spin0=(0.15 / 0.46, -0.15 / 0.46), static_load=98e3,
        n_ww=6.6e-12, nu_w0=1.0e-12, theta_c=7.16e-3 / 0.46,
    )
    print(result.peak_to_trough().filter(result.peak_to_trough()["distance_km"] == distance[-1]))

    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    dense = modal_table(np.linspace(0.5, N, 400), SPEED / 0.46, EXAMPLE_STATIC, EXAMPLE_MODES)
    plot.transfer(dense, "v1", ax=axes[0, 0])
    axes[0, 0].set_title("example transfer functions (synthetic, modal)")
    plot.harmonics(result, wheel=1, ax=axes[0, 1])
    plot.spectrum(result, distance[-1], ax=axes[1, 0])
    plot.profiles(result, distance[-1], ax=axes[1, 1])
    fig.tight_layout()
    out = Path(__file__).resolve().parents[1] / "docs" / "figures" / "slow_example.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
