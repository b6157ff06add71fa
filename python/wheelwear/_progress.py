"""Progress reports of long runs on stderr."""

from __future__ import annotations

import math
import sys
from typing import Callable


def printer(describe: Callable[[float], str]) -> Callable[[float, float], None]:
    """A reporter ``f(value, fraction)`` that prints ``wheelwear: <describe(value)> (<percent>)`` to
    stderr every 5 % of the run: in place on a terminal, one line each elsewhere."""
    state = {"next": 0.0}
    tty = sys.stderr.isatty()

    def report(value: float, fraction: float) -> None:
        if fraction < state["next"] - 1e-9 and fraction < 1.0:
            return
        # The next multiple of 5 % (with a little slack for round-off in the fractions).
        state["next"] = (math.floor(fraction / 0.05 + 1e-6) + 1) * 0.05
        end = "\n" if fraction >= 1.0 or not tty else "\r"
        print(f"wheelwear: {describe(value)} ({100 * fraction:5.1f} %)", end=end, file=sys.stderr, flush=True)

    return report
