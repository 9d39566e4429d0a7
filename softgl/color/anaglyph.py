"""Anaglyph stereo images (course §4.1.1, passive stereo with colour filters).

The left eye looks through a red filter, the right eye through a green (or cyan) one, so a
picture whose red channel holds the left view and whose green (and blue) channel holds the
right view shows each eye its own view.  The colour of the scene is given up for the depth
impression -- except in the "colour" red/cyan variant, which keeps the left view's red and
the right view's green and blue.
"""
from __future__ import annotations

import numpy as np

from .models import luminance

__all__ = ["make_anaglyph", "MODES"]

MODES = ("red-green", "red-cyan", "red-cyan-color")


def _as_float_image(img, name):
    a = np.asarray(img)
    if a.ndim not in (2, 3) or (a.ndim == 3 and a.shape[2] not in (3, 4)):
        raise ValueError(f"{name} must be (H, W) grey or (H, W, 3|4) RGB(A)")
    if np.issubdtype(a.dtype, np.integer):
        a = a.astype(np.float64) / np.iinfo(a.dtype).max
    else:
        a = np.nan_to_num(a.astype(np.float64), nan=0.0)
    return a


def _grey(a):
    return a if a.ndim == 2 else luminance(a[..., :3])


def _rgb(a):
    return np.repeat(a[..., None], 3, axis=2) if a.ndim == 2 else a[..., :3]


def make_anaglyph(left, right, mode="red-cyan"):
    """Compose an anaglyph (H, W, 3) float image from the left and right eye's views.

    ``"red-green"``: red = left luminance, green = right luminance, blue = 0 (the notes'
    red/green glasses).  ``"red-cyan"``: green and blue both carry the right luminance.
    ``"red-cyan-color"``: red from the left view's red, green and blue from the right view's.
    Inputs are float in [0, 1] or integer images (scaled by their type's maximum).
    """
    if mode not in MODES:
        raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
    a = _as_float_image(left, "left")
    b = _as_float_image(right, "right")
    if a.shape[:2] != b.shape[:2]:
        raise ValueError(f"left and right views differ in size: {a.shape[:2]} vs {b.shape[:2]}")
    out = np.zeros(a.shape[:2] + (3,))
    if mode == "red-cyan-color":
        out[..., 0] = _rgb(a)[..., 0]
        out[..., 1:] = _rgb(b)[..., 1:]
    else:
        out[..., 0] = _grey(a)
        out[..., 1] = _grey(b)
        if mode == "red-cyan":
            out[..., 2] = _grey(b)
    return out
