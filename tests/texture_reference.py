"""Texture sampling as the GL 1.5 spec writes it (§3.8.7-§3.8.9), in float64 NumPy, for the
texturing tests to compute their expectations from.  Not a test module.

  wrap (§3.8.7)  REPEAT: frac(s); CLAMP: s in [0, 1]; CLAMP_TO_EDGE: [1/2N, 1 - 1/2N];
                 CLAMP_TO_BORDER: [-1/2N, 1 + 1/2N]; MIRRORED_REPEAT: frac(s) for even
                 floor(s), 1 - frac(s) for odd floor(s), then clamped as CLAMP_TO_EDGE
  NEAREST        u = s N, i = floor(u) (N - 1 for s = 1)
  LINEAR         i0 = floor(u - 1/2), i1 = i0 + 1 (both mod N for REPEAT),
                 alpha = frac(u - 1/2); tau = (1 - alpha) T[i0] + alpha T[i1] (per axis)
  indices outside [0, N - 1] address the border: the border texels of a bordered image,
  else the border colour.
  level choice   λ = log2 ρ + bias, clamped to [MIN_LOD, MAX_LOD]; λ <= c magnifies;
                 *_MIPMAP_NEAREST: d = base for λ <= 1/2, base + ceil(λ + 1/2) - 1 up to q;
                 *_MIPMAP_LINEAR: d1 = base + floor(λ), d2 = d1 + 1, blended by frac(λ)
"""
import math

import numpy as np

REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT = (
    0x2901, 0x2900, 0x812F, 0x812D, 0x8370)
NEAREST, LINEAR = 0x2600, 0x2601


def wrap_coordinate(s, mode, n):
    """The coordinate after the wrap mode's clamping or folding (§3.8.7)."""
    s = np.asarray(s, np.float64)
    if mode == REPEAT:
        return s - np.floor(s)
    if mode == MIRRORED_REPEAT:
        f = s - np.floor(s)
        odd = np.floor(s) % 2 == 1
        s = np.where(odd, 1.0 - f, f)
        return np.clip(s, 0.5 / n, 1.0 - 0.5 / n)
    if mode == CLAMP:
        return np.clip(s, 0.0, 1.0)
    if mode == CLAMP_TO_EDGE:
        return np.clip(s, 0.5 / n, 1.0 - 0.5 / n)
    if mode == CLAMP_TO_BORDER:
        return np.clip(s, -0.5 / n, 1.0 + 0.5 / n)
    raise ValueError(mode)


def axis_taps(s, mode, n, filt):
    """[(index, weight), ...] per axis sample: NEAREST one tap, LINEAR two.  Indices of
    REPEAT are taken mod n; others may be -1 or n (border)."""
    c = wrap_coordinate(s, mode, n)
    u = c * n
    if filt == NEAREST:
        i = np.floor(u).astype(np.int64)
        if mode != CLAMP_TO_BORDER:
            i = np.where(c >= 1.0, n - 1, i)
        if mode == REPEAT:
            i = i % n
        return [(i, np.ones_like(u))]
    i0 = np.floor(u - 0.5).astype(np.int64)
    a = (u - 0.5) - np.floor(u - 0.5)
    i1 = i0 + 1
    if mode == REPEAT:
        i0, i1 = i0 % n, i1 % n
    return [(i0, 1.0 - a), (i1, a)]


def fetch(tex, idx, border_color):
    """Texels tex[k, j, i] (float RGBA) at integer index arrays (i, j, k) of the same
    shape; an index outside the image gives the border colour."""
    i, j, k = idx
    d, h, w = tex.shape[:3]
    inside = (i >= 0) & (i < w) & (j >= 0) & (j < h) & (k >= 0) & (k < d)
    out = tex[np.clip(k, 0, d - 1), np.clip(j, 0, h - 1), np.clip(i, 0, w - 1)]
    return np.where(inside[..., None], out, np.asarray(border_color, np.float64))


def sample(tex, coords, wraps, filt, border_color=(0, 0, 0, 0), bordered=False):
    """Filtered texture value(s) (…, 4) at coordinates (s[, t[, r]]).  tex: float RGBA
    array (d, h, w, 4) (a 1D texture is (1, 1, w, 4), 2D (1, h, w, 4)); bordered: tex
    includes a one-texel border on the sampled axes, which the indices -1 / N address."""
    tex = np.asarray(tex, np.float64)
    dims = len(coords)
    b = 1 if bordered else 0
    sizes = [tex.shape[2] - 2 * b, tex.shape[1] - 2 * b, tex.shape[0] - 2 * b][:dims]
    taps = [axis_taps(c, m, n, filt) for c, m, n in zip(coords, wraps, sizes)]
    shape = np.broadcast(*[np.asarray(c) for c in coords]).shape
    total = np.zeros(shape + (4,))
    zero = np.zeros(shape, np.int64)
    for combo in np.ndindex(*[len(t) for t in taps]):
        idx = [zero, zero, zero]
        w = np.ones(shape)
        for axis, pick in enumerate(combo):
            i, wt = taps[axis][pick]
            idx[axis] = i + b
            w = w * wt
        if bordered:
            # the border texels are part of the array: only indices beyond it are colour
            val = fetch(tex, [idx[0], idx[1], idx[2]], border_color)
        else:
            val = fetch(tex, idx, border_color)
        total += w[..., None] * val
    return total


def lod(rho, bias=0.0, min_lod=-1000.0, max_lod=1000.0):
    lam = math.log2(rho) + bias if rho > 0 else -math.inf
    return min(max(lam, min_lod), max_lod)


def mipmap_nearest_level(lam, base, q):
    """d of *_MIPMAP_NEAREST (§3.8.8, eq. 3.27)."""
    if lam <= 0.5:
        return base
    if base + lam <= q + 0.5:
        return base + math.ceil(lam + 0.5) - 1
    return q


def mipmap_linear_levels(lam, base, q):
    """(d1, d2, weight of d2) of *_MIPMAP_LINEAR (§3.8.8, eqs. 3.28-3.29)."""
    if base + lam >= q:
        return q, q, 0.0
    d1 = base + math.floor(lam)
    return d1, d1 + 1, lam - math.floor(lam)


def unorm8(x):
    """A colour in [0, 1] as the framebuffer stores it."""
    return np.floor(np.clip(np.asarray(x, np.float64), 0.0, 1.0) * 255.0 + 0.5)
