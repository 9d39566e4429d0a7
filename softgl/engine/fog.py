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


@njit(**_JIT)
def apply_fog(n, rgba, fogcoord, fsi, fsf):
    mode = fsi[F.FOG_MODE]
    density, start, end = fsf[F.FOG_DENSITY], fsf[F.FOG_START], fsf[F.FOG_END]
    fr, fg, fb = fsf[F.FOG_COLOR], fsf[F.FOG_COLOR + 1], fsf[F.FOG_COLOR + 2]
    one = np.float32(1.0)
    zero = np.float32(0.0)
    if mode == 0:
        # linear fog as Mesa evaluates it, one multiply-add per fragment in float32, in a
        # loop without calls or int64 values, which LLVM vectorises
        if end == start:
            scale, bias, sign = one, -end, one         # f = c - end (see the docstring)
        else:
            scale = np.float32(one / (end - start))
            bias, sign = np.float32(end * scale), np.float32(-1.0)
        for i in range(n):
            f = abs(fogcoord[i]) * (sign * scale) + bias
            f = min(one, max(zero, f))
            g = one - f
            rgba[0, i] = f * rgba[0, i] + g * fr
            rgba[1, i] = f * rgba[1, i] + g * fg
            rgba[2, i] = f * rgba[2, i] + g * fb
        return
    for i in range(n):
        f = fog_factor(mode, abs(fogcoord[i]), density, start, end)
        rgba[0, i] = f * rgba[0, i] + (1.0 - f) * fr
        rgba[1, i] = f * rgba[1, i] + (1.0 - f) * fg
        rgba[2, i] = f * rgba[2, i] + (1.0 - f) * fb
