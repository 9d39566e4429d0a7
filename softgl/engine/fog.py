"""Fog (§3.10): blend the fragment colour towards the fog colour by the fog factor f.

The fog coordinate c is a varying: the eye-space distance |z_eye| per vertex (or
glFogCoord when GL_FOG_COORD_SRC is GL_FOG_COORD), interpolated perspective-correctly and
turned into f per fragment, as Mesa's gallium drivers do:
    LINEAR  f = (end - c) / (end - start)
    EXP     f = exp(-density c)
    EXP2    f = exp(-(density c)^2)
f is clamped to [0, 1]; C' = f C + (1 - f) C_fog for red, green and blue (alpha keeps its
value).  c is used as |c|, for glFogCoord values too, and with start == end LINEAR fog is
f = c - end (Mesa's linear fog is one multiply-add, c (-1 / (end - start)) + end / (end -
start), with the scale taken as 1 for an empty range).

glHint(GL_FOG_HINT, ...) does not change this: Mesa's gallium drivers evaluate fog per
fragment for GL_FASTEST, GL_NICEST and GL_DONT_CARE alike (checked on llvmpipe with a quad
whose per-vertex and per-fragment exponential fog differ), so softgl does the same and
images agree whatever the hint.
"""
import math

import numpy as np

from numba import njit

from softgl.engine import fragment_state as F

_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(inline="always", **_JIT)
def fog_factor(mode, c, density, start, end):
    if mode == 0:
        if end == start:
            f = c - end
        else:
            f = (end - c) / (end - start)
    elif mode == 1:
        f = math.exp(-density * c)
    else:
        dc = density * c
        f = math.exp(-dc * dc)
    return min(1.0, max(0.0, f))


@njit(inline="always", **_JIT)
def linear_terms(start, end):
    """Mesa's linear fog as f = |c| slope + bias in float32 (see the docstring)."""
    one = np.float32(1.0)
    if end == start:
        return one, np.float32(-end)                   # f = c - end
    scale = np.float32(one / (end - start))
    return np.float32(-1.0) * scale, np.float32(end * scale)


@njit(inline="always", **_JIT)
def fogged(mode, c, r, g, b, slope, bias, density, start, end, fr, fg, fb):
    """One fragment's red, green and blue after fog with coordinate c (float32 in, float32
    out).  Linear fog (mode 0) is one float32 multiply-add and two selects, without calls,
    so that loops over it vectorise; slope 0 and bias 1 leave the colour as it is."""
    one = np.float32(1.0)
    zero = np.float32(0.0)
    if mode == 0:
        f = min(one, max(zero, abs(c) * slope + bias))
        h = one - f
        return f * r + h * fr, f * g + h * fg, f * b + h * fb
    f = fog_factor(mode, abs(c), density, start, end)
    return (np.float32(f * r + (1.0 - f) * fr), np.float32(f * g + (1.0 - f) * fg),
            np.float32(f * b + (1.0 - f) * fb))


@njit(**_JIT)
def apply_fog(n, rgba, fogcoord, fsi, fsf):
    mode = fsi[F.FOG_MODE]
    density, start, end = fsf[F.FOG_DENSITY], fsf[F.FOG_START], fsf[F.FOG_END]
    fr, fg, fb = fsf[F.FOG_COLOR], fsf[F.FOG_COLOR + 1], fsf[F.FOG_COLOR + 2]
    slope, bias = linear_terms(start, end)
    if mode == 0:
        # (its own loop with the mode a constant: LLVM vectorises it)
        for i in range(n):
            rgba[0, i], rgba[1, i], rgba[2, i] = fogged(0, fogcoord[i], rgba[0, i], rgba[1, i],
                                                        rgba[2, i], slope, bias, density,
                                                        start, end, fr, fg, fb)
        return
    for i in range(n):
        rgba[0, i], rgba[1, i], rgba[2, i] = fogged(mode, fogcoord[i], rgba[0, i], rgba[1, i],
                                                    rgba[2, i], slope, bias, density, start,
                                                    end, fr, fg, fb)
