"""Input checks shared by the whole package. Each raises :class:`wheelwear.errors.ParameterError`
(a ``ValueError``) whose message names the field and the offending value."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .errors import ParameterError


def fail(field: str, value: Any, reason: str) -> ParameterError:
    """The error for ``field`` holding ``value``; ``raise fail(...)``."""
    return ParameterError(f"{field} = {value!r}: {reason}")


def finite(field: str, value: Any) -> float:
    """``value`` as a float, which must be finite (a bool is not a number here, nor is a complex
    number, whose imaginary part ``float`` would drop for NumPy's complex types)."""
    if isinstance(value, (bool, np.bool_)):
        raise fail(field, value, "must be a real number, not a bool")
    if isinstance(value, (complex, np.complexfloating)):
        raise fail(field, value, "must be a real number, not complex")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise fail(field, value, "must be a real number") from None
    if not math.isfinite(x):
        raise fail(field, value, "must be finite")
    return x


def positive(field: str, value: Any) -> float:
    """``value`` as a float, finite and > 0."""
    x = finite(field, value)
    if x <= 0.0:
        raise fail(field, value, "must be positive")
    return x


def non_negative(field: str, value: Any) -> float:
    """``value`` as a float, finite and >= 0."""
    x = finite(field, value)
    if x < 0.0:
        raise fail(field, value, "must not be negative")
    return x


def in_range(field: str, value: Any, low: float, high: float) -> float:
    """``value`` as a float in the closed interval [low, high]."""
    x = finite(field, value)
    if not low <= x <= high:
        raise fail(field, value, f"must lie in [{low}, {high}]")
    return x


def integer(field: str, value: Any, minimum: int | None = None) -> int:
    """``value`` as an int (no silent truncation of 2.5), optionally >= ``minimum``."""
    if isinstance(value, bool):
        raise fail(field, value, "must be an integer")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise fail(field, value, "must be an integer") from None
    if not (math.isfinite(x) and x.is_integer()):
        raise fail(field, value, "must be an integer")
    n = int(x)
    if minimum is not None and n < minimum:
        raise fail(field, value, f"must be at least {minimum}")
    return n


def complex_array(field: str, value: Any, shape: tuple[int, ...] | None = None) -> np.ndarray:
    """``value`` as a finite complex128 array, optionally of exactly ``shape``."""
    try:
        a = np.asarray(value, dtype=np.complex128)
    except (TypeError, ValueError):
        raise fail(field, type(value).__name__, "must be an array of complex numbers") from None
    if shape is not None and a.shape != shape:
        raise fail(field, f"array of shape {a.shape}", f"must have shape {shape}")
    if not np.all(np.isfinite(a)):
        raise fail(field, "array with NaN or inf", "must be finite")
    return a


def real_values(field: str, value: Any, ndim: int = 1) -> np.ndarray:
    """``value`` as a float64 array of ``ndim`` dimensions (complex input is an error, not a
    silently dropped imaginary part); its values are not checked."""
    try:
        complex_input = bool(np.iscomplexobj(value))
        a = np.zeros(0) if complex_input else np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise fail(field, type(value).__name__, "must be an array of real numbers") from None
    if complex_input:
        raise fail(field, type(value).__name__, "must be real, not complex")
    if a.ndim != ndim:
        raise fail(field, f"array of shape {a.shape}", f"must have {ndim} dimension(s)")
    return a


def real_array(field: str, value: Any, ndim: int = 1) -> np.ndarray:
    """``value`` as a finite float64 array of ``ndim`` dimensions (see :func:`real_values`)."""
    a = real_values(field, value, ndim)
    if not np.all(np.isfinite(a)):
        raise fail(field, "array with NaN or inf", "must be finite")
    return a
