"""Intensity levels, dynamic range and gamma correction (course §5.1.1).

The eye sees ratios, not differences, so n + 1 intensity levels are spaced geometrically
from the smallest intensity I_0 > 0 a display can show up to 1:

    I_j = r^j I_0 = I_0^((n - j)/n),   r = (1/I_0)^(1/n),   0 <= j <= n.

The dynamic range is 1/I_0 (maximum over minimum intensity).  A display whose intensity is
a power of its input, I = V^γ, shows these levels if it is driven through a lookup table
with V_j = I_j^(1/γ) -- gamma correction by LUT.
"""
from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = ["intensity_levels", "intensity_ratio", "dynamic_range", "levels_for_ratio",
           "gamma_lut", "level_lut", "apply_lut", "gamma_encode", "gamma_decode",
           "srgb_encode", "srgb_decode"]


def _n(n):
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or not 1 <= n <= 1 << 20:
        raise ValueError(f"n must be an integer in 1..{1 << 20}, got {n!r}")
    return int(n)


def _i0(i0):
    i0 = float(i0)
    if not (0.0 < i0 <= 1.0):
        raise ValueError(f"the minimum intensity I_0 must be in (0, 1], got {i0!r}")
    return i0


def intensity_levels(n, i0):
    """The n + 1 levels I_j = I_0^((n - j)/n), j = 0..n (I_0 first, 1 last).

    >>> intensity_levels(3, 1/8)   # Beispiel 5.1
    array([0.125, 0.25 , 0.5  , 1.   ])
    """
    n, i0 = _n(n), _i0(i0)
    j = np.arange(n + 1)
    return i0 ** ((n - j) / n)


def intensity_ratio(n, i0):
    """r = (1/I_0)^(1/n), the ratio between neighbouring levels (1.0154595 for 256 levels, I_0 = 0.02)."""
    n, i0 = _n(n), _i0(i0)
    return (1.0 / i0) ** (1.0 / n)


def dynamic_range(i0):
    """Maximum over minimum intensity, 1/I_0."""
    return 1.0 / _i0(i0)


def levels_for_ratio(dynamic_range, r=1.01):
    """Number of steps n for which neighbouring levels differ by the ratio r: log(D)/log(r).

    r = 1.01 is about the smallest ratio the eye distinguishes (Table 5.1: a CRT with
    dynamic range 50-200 needs 400-530 levels, a slide with 1000 about 700).
    """
    d = float(dynamic_range)
    r = float(r)
    if not (d >= 1.0 and math.isfinite(d)) or not (r > 1.0 and math.isfinite(r)):
        raise ValueError("need a finite dynamic range >= 1 and a ratio r > 1")
    return math.log(d) / math.log(r)


def _bits(size, name):
    if isinstance(size, bool) or not isinstance(size, numbers.Integral) or not 2 <= size <= 1 << 16:
        raise ValueError(f"{name} must be an integer in 2..65536, got {size!r}")
    return int(size)


def _dtype(out_size):
    return np.uint8 if out_size <= 256 else np.uint16


def gamma_lut(gamma=2.2, size=256, out_size=256):
    """LUT from linear intensity codes to display codes: out = round((k/(size-1))^(1/γ) (out_size-1)).

    Feeding a display with I = V^γ through this table makes its light linear in k.
    """
    gamma = float(gamma)
    if not (gamma > 0 and math.isfinite(gamma)):
        raise ValueError("gamma must be a positive number")
    size, out_size = _bits(size, "size"), _bits(out_size, "out_size")
    k = np.arange(size) / (size - 1)
    return np.rint(k ** (1.0 / gamma) * (out_size - 1)).astype(_dtype(out_size))


def level_lut(n, i0, gamma=2.2, out_size=256):
    """Display codes that show the n + 1 geometric levels I_j on a display with I = V^γ."""
    gamma = float(gamma)
    if not (gamma > 0 and math.isfinite(gamma)):
        raise ValueError("gamma must be a positive number")
    out_size = _bits(out_size, "out_size")
    levels = intensity_levels(n, i0)
    return np.rint(levels ** (1.0 / gamma) * (out_size - 1)).astype(_dtype(out_size))


def apply_lut(image, lut):
    """Look every integer code of ``image`` up in ``lut`` (codes must index the table)."""
    img = np.asarray(image)
    lut = np.asarray(lut)
    if not np.issubdtype(img.dtype, np.integer):
        raise TypeError("apply_lut needs an integer image (codes)")
    if img.size and (img.min() < 0 or img.max() >= len(lut)):
        raise ValueError(f"image codes must lie in 0..{len(lut) - 1}")
    return lut[img]


def gamma_encode(linear, gamma=2.2):
    """V = I^(1/γ) for intensities in [0, 1] (negative values keep their sign)."""
    x = np.asarray(linear, np.float64)
    return np.sign(x) * np.abs(x) ** (1.0 / float(gamma))


def gamma_decode(encoded, gamma=2.2):
    """I = V^γ (the display's response)."""
    x = np.asarray(encoded, np.float64)
    return np.sign(x) * np.abs(x) ** float(gamma)


def srgb_encode(linear):
    """The sRGB transfer function (IEC 61966-2-1): linear light -> encoded values."""
    x = np.asarray(linear, np.float64)
    a = np.abs(x)
    return np.sign(x) * np.where(a <= 0.0031308, 12.92 * a, 1.055 * a ** (1 / 2.4) - 0.055)


def srgb_decode(encoded):
    """Inverse of :func:`srgb_encode`."""
    x = np.asarray(encoded, np.float64)
    a = np.abs(x)
    return np.sign(x) * np.where(a <= 0.04045, a / 12.92, ((a + 0.055) / 1.055) ** 2.4)
