"""Colour models (course §5.2): conversions between RGB, CMY, CMYK, HSV, HLS, YIQ, YUV, XYZ, xyY.

All functions are vectorised: the last axis holds the components, any leading shape is kept.
Ranges follow Python's :mod:`colorsys`: RGB, CMY(K), S, V, L in [0, 1]; hue in [0, 1)
(a fraction of the full turn, 0 = red, 1/3 = green, 2/3 = blue); YIQ/YUV chrominance is
signed.  Values outside the ranges are converted by the same formulas (no clipping), so an
out-of-gamut colour survives a round trip.

* CMY = 1 - RGB (§5.2.2); CMYK: K = min(C, M, Y) and C_K = C - K, M_K = M - K, Y_K = Y - K.
* HSV (Smith 1978, the hexcone) and HLS (the double hexcone), with colorsys's formulas.
* YIQ with the matrix of §5.2.3 (Foley et al.'s NTSC matrix; the scanned notes read -0.528
  where the Q row needs -0.523 for white to have no chrominance, and -0.523 is what makes
  the printed inverse come out).  YUV from its defining differences U = 0.493 (B - Y),
  V = 0.877 (R - Y), which round to the printed matrix.  The inverse directions use the
  exact inverse matrices (the printed inverses agree to within 0.004).  colorsys's YIQ
  uses slightly different coefficients and differs by < 0.01.
* XYZ and xyY via linear RGB with sRGB primaries, white ``"D65"`` (default) or ``"C"``
  (see :mod:`softgl.color.cie`).
"""
from __future__ import annotations

from collections import deque

import numpy as np

from . import cie

__all__ = ["MODELS", "convert", "YIQ_FROM_RGB", "RGB_FROM_YIQ", "YUV_FROM_RGB", "RGB_FROM_YUV",
           "rgb_to_hsv", "hsv_to_rgb", "rgb_to_hls", "hls_to_rgb", "rgb_to_cmy", "cmy_to_rgb",
           "cmy_to_cmyk", "cmyk_to_cmy", "luminance"]

_LUMA = np.array([0.299, 0.587, 0.114])
YIQ_FROM_RGB = np.array([_LUMA,
                         [0.596, -0.275, -0.321],
                         [0.212, -0.523, 0.311]])
RGB_FROM_YIQ = np.linalg.inv(YIQ_FROM_RGB)
YUV_FROM_RGB = np.array([_LUMA,
                         0.493 * (np.array([0.0, 0.0, 1.0]) - _LUMA),    # U = 0.493 (B - Y)
                         0.877 * (np.array([1.0, 0.0, 0.0]) - _LUMA)])   # V = 0.877 (R - Y)
RGB_FROM_YUV = np.linalg.inv(YUV_FROM_RGB)
for _m in (YIQ_FROM_RGB, RGB_FROM_YIQ, YUV_FROM_RGB, RGB_FROM_YUV):
    _m.flags.writeable = False

COMPONENTS = {"rgb": 3, "cmy": 3, "cmyk": 4, "hsv": 3, "hls": 3, "yiq": 3, "yuv": 3,
              "xyz": 3, "xyy": 3}
MODELS = tuple(COMPONENTS)


def _split(values):
    return [values[..., i] for i in range(values.shape[-1])]


def luminance(rgb):
    """Y = 0.299 R + 0.587 G + 0.114 B (the luminance row of YIQ/YUV)."""
    rgb = np.asarray(rgb, np.float64)
    return rgb @ YIQ_FROM_RGB[0]


def _hue(r, g, b, maxc, minc):
    """colorsys's hue: which channel is largest decides the hexcone sector (r first on ties)."""
    span = maxc - minc
    safe = np.where(span != 0, span, 1.0)
    rc = (maxc - r) / safe
    gc = (maxc - g) / safe
    bc = (maxc - b) / safe
    h = np.where(r == maxc, bc - gc, np.where(g == maxc, 2.0 + rc - bc, 4.0 + gc - rc))
    h = np.where(span != 0, (h / 6.0) % 1.0, 0.0)
    return np.where(h >= 1.0, h - 1.0, h)        # -tiny % 1 rounds to 1.0


def rgb_to_hsv(rgb):
    """RGB -> HSV: V = max, S = (max - min)/max, H from the sector of the hexcone."""
    rgb = np.asarray(rgb, np.float64)
    r, g, b = _split(rgb)
    maxc = np.maximum(np.maximum(r, g), b)
    minc = np.minimum(np.minimum(r, g), b)
    s = np.where(maxc != 0, (maxc - minc) / np.where(maxc != 0, maxc, 1.0), 0.0)
    return np.stack([_hue(r, g, b, maxc, minc), s, maxc], axis=-1)


def hsv_to_rgb(hsv):
    """HSV -> RGB: sector i = floor(6H), fraction f, and p = V(1-S), q = V(1-Sf), t = V(1-S(1-f))."""
    hsv = np.asarray(hsv, np.float64)
    h, s, v = _split(hsv)
    h6 = (h % 1.0) * 6.0
    i = np.floor(h6)
    f = h6 - i
    i = np.where(np.isfinite(i), i, 0).astype(np.int64) % 6
    p = v * (1.0 - s)
    q = v * (1.0 - s * f)
    t = v * (1.0 - s * (1.0 - f))
    r = np.choose(i, [v, q, p, p, t, v])
    g = np.choose(i, [t, v, v, q, p, p])
    b = np.choose(i, [p, p, t, v, v, q])
    return np.stack([r, g, b], axis=-1)


def rgb_to_hls(rgb):
    """RGB -> HLS: L = (max + min)/2, S = range/(max + min) below L = 1/2, range/(2 - max - min) above."""
    rgb = np.asarray(rgb, np.float64)
    r, g, b = _split(rgb)
    maxc = np.maximum(np.maximum(r, g), b)
    minc = np.minimum(np.minimum(r, g), b)
    total = maxc + minc
    span = maxc - minc
    light = total / 2.0
    den = np.where(light <= 0.5, total, 2.0 - total)
    s = np.where(span != 0, span / np.where(den != 0, den, 1.0), 0.0)
    return np.stack([_hue(r, g, b, maxc, minc), light, s], axis=-1)


def _hls_channel(m1, m2, hue):
    hue = hue % 1.0
    return np.where(hue < 1 / 6, m1 + (m2 - m1) * hue * 6.0,
                    np.where(hue < 0.5, m2,
                             np.where(hue < 2 / 3, m1 + (m2 - m1) * (2 / 3 - hue) * 6.0, m1)))


def hls_to_rgb(hls):
    """HLS -> RGB (colorsys's m1/m2 construction)."""
    hls = np.asarray(hls, np.float64)
    h, light, s = _split(hls)
    m2 = np.where(light <= 0.5, light * (1.0 + s), light + s - light * s)
    m1 = 2.0 * light - m2
    rgb = np.stack([_hls_channel(m1, m2, h + 1 / 3), _hls_channel(m1, m2, h),
                    _hls_channel(m1, m2, h - 1 / 3)], axis=-1)
    return np.where((s == 0)[..., None], light[..., None], rgb)


def rgb_to_cmy(rgb):
    """CMY = 1 - RGB."""
    return 1.0 - np.asarray(rgb, np.float64)


def cmy_to_rgb(cmy):
    """RGB = 1 - CMY."""
    return 1.0 - np.asarray(cmy, np.float64)


def cmy_to_cmyk(cmy):
    """K = min(C, M, Y); the colour channels keep what the black does not cover."""
    cmy = np.asarray(cmy, np.float64)
    k = cmy.min(axis=-1, keepdims=True)
    return np.concatenate([cmy - k, k], axis=-1)


def cmyk_to_cmy(cmyk):
    """C = C_K + K etc."""
    cmyk = np.asarray(cmyk, np.float64)
    return cmyk[..., :3] + cmyk[..., 3:4]


def _linear(matrix):
    return lambda values, white: np.asarray(values, np.float64) @ np.asarray(matrix).T


def _rgb_to_xyz(values, white):
    return np.asarray(values, np.float64) @ cie.rgb_to_xyz_matrix(white).T


def _xyz_to_rgb(values, white):
    return np.asarray(values, np.float64) @ np.linalg.inv(cie.rgb_to_xyz_matrix(white)).T


# the conversion graph: every edge is one formula of the notes
_EDGES = {
    ("rgb", "cmy"): lambda v, w: rgb_to_cmy(v),
    ("cmy", "rgb"): lambda v, w: cmy_to_rgb(v),
    ("cmy", "cmyk"): lambda v, w: cmy_to_cmyk(v),
    ("cmyk", "cmy"): lambda v, w: cmyk_to_cmy(v),
    ("rgb", "hsv"): lambda v, w: rgb_to_hsv(v),
    ("hsv", "rgb"): lambda v, w: hsv_to_rgb(v),
    ("rgb", "hls"): lambda v, w: rgb_to_hls(v),
    ("hls", "rgb"): lambda v, w: hls_to_rgb(v),
    ("rgb", "yiq"): _linear(YIQ_FROM_RGB),
    ("yiq", "rgb"): _linear(RGB_FROM_YIQ),
    ("rgb", "yuv"): _linear(YUV_FROM_RGB),
    ("yuv", "rgb"): _linear(RGB_FROM_YUV),
    ("rgb", "xyz"): _rgb_to_xyz,
    ("xyz", "rgb"): _xyz_to_rgb,
    ("xyz", "xyy"): lambda v, w: cie.xyz_to_xyy(v, w),
    ("xyy", "xyz"): lambda v, w: cie.xyy_to_xyz(v),
}


def _path(src, dst):
    previous = {src: None}
    todo = deque([src])
    while todo:
        node = todo.popleft()
        if node == dst:
            break
        for a, b in _EDGES:
            if a == node and b not in previous:
                previous[b] = a
                todo.append(b)
    path = [dst]
    while previous[path[-1]] is not None:
        path.append(previous[path[-1]])
    return path[::-1]


def convert(values, src: str, dst: str, white="D65"):
    """Convert colours from model ``src`` to model ``dst`` (names in :data:`MODELS`).

    ``values`` is array-like with the components on the last axis (4 for ``"cmyk"``, 3
    otherwise); returns a new float64 array of the same leading shape.  ``white`` (``"D65"``,
    ``"C"`` or an (x, y) chromaticity) is the white point of the RGB <-> XYZ step.  The
    conversion runs along the shortest chain of the models' defining formulas, e.g.
    hsv -> rgb -> xyz -> xyy.

    >>> convert([1.0, 0.0, 0.0], "rgb", "hsv")
    array([0., 1., 1.])
    """
    src_l, dst_l = str(src).lower(), str(dst).lower()
    for name, orig in ((src_l, src), (dst_l, dst)):
        if name not in COMPONENTS:
            raise ValueError(f"unknown colour model {orig!r}; known: {', '.join(MODELS)}")
    arr = np.array(values, dtype=np.float64)
    if arr.ndim == 0 or arr.shape[-1] != COMPONENTS[src_l]:
        raise ValueError(f"{src_l} values need {COMPONENTS[src_l]} components on the last axis, "
                         f"got shape {arr.shape}")
    if isinstance(white, str):
        cie.white_point(white)
    path = _path(src_l, dst_l)
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):  # NaN in, NaN out
        for a, b in zip(path, path[1:]):
            arr = _EDGES[(a, b)](arr, white)
    return np.array(arr, dtype=np.float64)
