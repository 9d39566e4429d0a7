"""Clipping against rectangles and convex windows (course §3.1.4; Sutherland–Hodgman).

* :func:`cohen_sutherland` and :func:`liang_barsky` clip a segment with real coordinates
  against an axis-parallel rectangle (scalar, or many segments at once with the ``*_many``
  variants).
* :func:`clip_line_pixels` is the raster version of §3.1.4: it draws exactly those pixels of
  the midpoint line that lie in a pixel rectangle, starting the midpoint walk *inside* the
  window with the decision variable taken from the original line, so a clipped line neither
  bends nor breaks off (left edge: "M between E and NE"; bottom edge: intersect with
  y_min - 1/2).
* :func:`sutherland_hodgman` clips any polygon against a convex polygon, one half-plane at a
  time.

GL clips primitives in homogeneous clip space against the view volume before rasterization,
and the scissor test discards fragments afterwards; a line clipped by GL is rasterized from
its new (real-valued) endpoints, which can pick different pixels at the window edge than
:func:`clip_line_pixels`.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ._steps import MAX_PIXELS, Steps, as_float, as_int
from .lines import _line_frame, midpoint_kernel

__all__ = ["outcode", "cohen_sutherland", "cohen_sutherland_many", "liang_barsky",
           "liang_barsky_many", "clip_line_pixels", "sutherland_hodgman",
           "clip_polygon_to_rect"]

LEFT, RIGHT, BOTTOM, TOP = 1, 2, 4, 8


@njit(cache=True)
def outcode(x, y, xmin, ymin, xmax, ymax):
    """Cohen–Sutherland region code: bits LEFT=1, RIGHT=2, BOTTOM=4, TOP=8 (y grows upwards)."""
    code = 0
    if x < xmin:
        code |= 1
    elif x > xmax:
        code |= 2
    if y < ymin:
        code |= 4
    elif y > ymax:
        code |= 8
    return code


@njit(cache=True)
def cohen_sutherland_kernel(seg, xmin, ymin, xmax, ymax, codes_out):
    """Clip ``seg = [x0, y0, x1, y1]`` in place; returns (accepted, iterations).

    Each iteration: both outcodes 0 -> trivially accept; a common bit -> trivially reject;
    otherwise move the endpoint that is outside to the window edge of its highest bit.
    ``codes_out[k] = (code0, code1)`` records the outcodes of iteration k (at most 5).
    """
    x0, y0, x1, y1 = seg[0], seg[1], seg[2], seg[3]
    c0 = outcode(x0, y0, xmin, ymin, xmax, ymax)
    c1 = outcode(x1, y1, xmin, ymin, xmax, ymax)
    k = 0
    while True:
        if k < codes_out.shape[0]:
            codes_out[k, 0] = c0
            codes_out[k, 1] = c1
        k += 1
        if (c0 | c1) == 0:
            seg[0], seg[1], seg[2], seg[3] = x0, y0, x1, y1
            return True, k
        if (c0 & c1) != 0 or k > 8:
            return False, k
        c = c0 if c0 != 0 else c1
        if c & 8:
            x = x0 + (x1 - x0) * (ymax - y0) / (y1 - y0)
            y = ymax
        elif c & 4:
            x = x0 + (x1 - x0) * (ymin - y0) / (y1 - y0)
            y = ymin
        elif c & 2:
            y = y0 + (y1 - y0) * (xmax - x0) / (x1 - x0)
            x = xmax
        else:
            y = y0 + (y1 - y0) * (xmin - x0) / (x1 - x0)
            x = xmin
        if c == c0:
            x0, y0 = x, y
            c0 = outcode(x0, y0, xmin, ymin, xmax, ymax)
        else:
            x1, y1 = x, y
            c1 = outcode(x1, y1, xmin, ymin, xmax, ymax)


@njit(cache=True)
def liang_barsky_kernel(seg, xmin, ymin, xmax, ymax, t_out):
    """Clip ``seg`` in place by the parametric method; returns accepted, writes (t0, t1).

    For each edge, ``p t <= q`` with p = (-dx, dx, -dy, dy), q = (x0 - xmin, xmax - x0,
    y0 - ymin, ymax - y0): p < 0 is an entering edge (raises t0), p > 0 a leaving one
    (lowers t1), p = 0 with q < 0 is parallel and outside.
    """
    x0, y0 = seg[0], seg[1]
    dx = seg[2] - x0
    dy = seg[3] - y0
    t0 = 0.0
    t1 = 1.0
    for e in range(4):
        if e == 0:
            p, q = -dx, x0 - xmin
        elif e == 1:
            p, q = dx, xmax - x0
        elif e == 2:
            p, q = -dy, y0 - ymin
        else:
            p, q = dy, ymax - y0
        if p == 0.0:
            if q < 0.0:
                t_out[0], t_out[1] = t0, t1
                return False
        else:
            r = q / p
            if p < 0.0:
                if r > t0:
                    t0 = r
            elif r < t1:
                t1 = r
    t_out[0], t_out[1] = t0, t1
    if t0 > t1:
        return False
    seg[0] = x0 + t0 * dx
    seg[1] = y0 + t0 * dy
    seg[2] = x0 + t1 * dx
    seg[3] = y0 + t1 * dy
    return True


@njit(cache=True)
def _many(kind, segs, xmin, ymin, xmax, ymax, accepted):
    codes = np.zeros((9, 2), np.int64)
    t = np.zeros(2)
    for s in range(segs.shape[0]):
        if kind == 0:
            ok, _ = cohen_sutherland_kernel(segs[s], xmin, ymin, xmax, ymax, codes)
        else:
            ok = liang_barsky_kernel(segs[s], xmin, ymin, xmax, ymax, t)
        accepted[s] = ok


def _rect(xmin, ymin, xmax, ymax):
    r = [as_float(v, n) for v, n in ((xmin, "xmin"), (ymin, "ymin"), (xmax, "xmax"), (ymax, "ymax"))]
    if r[0] > r[2] or r[1] > r[3]:
        raise ValueError("clip rectangle needs xmin <= xmax and ymin <= ymax")
    return r


def _segment(x0, y0, x1, y1):
    return np.array([as_float(x0, "x0"), as_float(y0, "y0"), as_float(x1, "x1"),
                     as_float(y1, "y1")], np.float64)


def cohen_sutherland(x0, y0, x1, y1, xmin, ymin, xmax, ymax, trace: bool = False):
    """Clip a segment to [xmin, xmax] × [ymin, ymax]; returns (x0, y0, x1, y1) or None.

    With ``trace=True`` returns ``(result, steps)`` with both endpoints' outcodes per
    iteration.
    """
    rect = _rect(xmin, ymin, xmax, ymax)
    seg = _segment(x0, y0, x1, y1)
    codes = np.zeros((9, 2), np.int64)
    ok, k = cohen_sutherland_kernel(seg, *rect, codes)
    result = tuple(float(v) for v in seg) if ok else None
    if trace:
        k = min(k, 9)
        return result, Steps("Cohen-Sutherland", code0=codes[:k, 0], code1=codes[:k, 1])
    return result


def liang_barsky(x0, y0, x1, y1, xmin, ymin, xmax, ymax, trace: bool = False):
    """Clip a segment to [xmin, xmax] × [ymin, ymax] parametrically; (x0, y0, x1, y1) or None.

    With ``trace=True`` returns ``(result, (t0, t1))``, the parameter interval kept.
    """
    rect = _rect(xmin, ymin, xmax, ymax)
    seg = _segment(x0, y0, x1, y1)
    t = np.zeros(2)
    ok = liang_barsky_kernel(seg, *rect, t)
    result = tuple(float(v) for v in seg) if ok else None
    return (result, (float(t[0]), float(t[1]))) if trace else result


def _segments(segments):
    segs = np.array(segments, dtype=np.float64, copy=True)
    if segs.ndim != 2 or segs.shape[1] != 4:
        raise ValueError("segments must have shape (N, 4): x0, y0, x1, y1")
    if not np.all(np.isfinite(segs)):
        raise ValueError("segments must be finite")
    return segs


def cohen_sutherland_many(segments, xmin, ymin, xmax, ymax):
    """Clip N segments ((N, 4) array); returns (clipped (N, 4), accepted (N,) bool)."""
    segs = _segments(segments)
    accepted = np.zeros(len(segs), np.bool_)
    _many(0, segs, *_rect(xmin, ymin, xmax, ymax), accepted)
    return segs, accepted


def liang_barsky_many(segments, xmin, ymin, xmax, ymax):
    """Clip N segments ((N, 4) array) parametrically; returns (clipped, accepted)."""
    segs = _segments(segments)
    accepted = np.zeros(len(segs), np.bool_)
    _many(1, segs, *_rect(xmin, ymin, xmax, ymax), accepted)
    return segs, accepted


def _floor_div(p, q):
    return p // q


def _ceil_div(p, q):
    return -((-p) // q)


def clip_line_pixels(x0, y0, x1, y1, xmin, ymin, xmax, ymax, trace: bool = False):
    """Pixels of the midpoint line (x0, y0)-(x1, y1) inside the pixel window, pixel-exact (§3.1.4).

    The window is the integer pixel rectangle xmin..xmax × ymin..ymax (inclusive).  The
    result equals ``midpoint_line(...)`` restricted to the window, but it is computed the
    way §3.1.4 asks: Liang–Barsky in exact integer arithmetic against the window edges moved
    out by half a pixel (the "y_min - 1/2" intersection), then the midpoint walk starts at
    the first inside column with its decision variable evaluated from the original line
    equation (M between E and NE), so the pattern continues as on the whole line.

    Returns an (N, 2) int64 array (possibly empty); with ``trace=True`` also :class:`Steps`
    of the walk (with the start index ``i_start`` along the original line in its name).
    """
    x0, y0, x1, y1 = (as_int(v, n) for v, n in ((x0, "x0"), (y0, "y0"), (x1, "x1"), (y1, "y1")))
    xmin, ymin, xmax, ymax = (as_int(v, n) for v, n in
                              ((xmin, "xmin"), (ymin, "ymin"), (xmax, "xmax"), (ymax, "ymax")))
    a, b, sx, sy, x_major, bias = _line_frame(x0, y0, x1, y1)
    a, b, sx, sy, bias = int(a), int(b), int(sx), int(sy), int(bias)
    major0, minor0, s_major, s_minor = (x0, y0, sx, sy) if x_major else (y0, x0, sy, sx)
    lo_major, hi_major, lo_minor, hi_minor = ((xmin, xmax, ymin, ymax) if x_major
                                              else (ymin, ymax, xmin, xmax))

    def index_range(origin, step, lo, hi):
        # integers k with lo <= origin + step*k <= hi
        return ((lo - origin, hi - origin) if step > 0 else (origin - hi, origin - lo))

    i_lo, i_hi = index_range(major0, s_major, lo_major, hi_major)
    j_lo, j_hi = index_range(minor0, s_minor, lo_minor, hi_minor)
    i_lo, i_hi = max(i_lo, 0), min(i_hi, a)
    if b == 0:
        if not j_lo <= 0 <= j_hi:
            i_lo, i_hi = 1, 0
    elif bias == 0:      # ties round down: j(i) = ceil(t - 1/2), t = b i / a
        i_lo = max(i_lo, _floor_div(a * (2 * j_lo - 1), 2 * b) + 1)
        i_hi = min(i_hi, _floor_div(a * (2 * j_hi + 1), 2 * b))
    else:                # ties round up: j(i) = floor(t + 1/2)
        i_lo = max(i_lo, _ceil_div(a * (2 * j_lo - 1), 2 * b))
        i_hi = min(i_hi, _ceil_div(a * (2 * j_hi + 1), 2 * b) - 1)
    n = max(i_hi - i_lo + 1, 0)
    if n > MAX_PIXELS:
        raise ValueError(f"clipped line of {n} pixels exceeds the limit of {MAX_PIXELS}")
    pixels = np.empty((n, 2), np.int64)
    d = np.zeros(max(n - 1, 0), np.int64)
    diagonal = np.zeros(max(n - 1, 0), np.bool_)
    if n:
        midpoint_kernel(x0, y0, x1, y1, i_lo, i_hi, pixels, d, diagonal)
    if trace:
        return pixels, Steps(f"clipped midpoint line (i_start={i_lo})", d=d,
                             move=np.where(diagonal, "NE", "E"),
                             x=pixels[1:, 0], y=pixels[1:, 1])
    return pixels


@njit(cache=True)
def clip_halfplane(px, py, n, ax, ay, bx, by, outx, outy):
    """One Sutherland–Hodgman stage: keep the part of polygon (px, py)[:n] left of a->b.

    For each edge s->p of the subject: both inside -> emit p; leaving -> emit the
    intersection; entering -> emit the intersection and p; both outside -> nothing.
    Returns the number of output vertices (at most 2n).
    """
    m = 0
    if n == 0:
        return 0
    ex = bx - ax
    ey = by - ay
    sx = px[n - 1]
    sy = py[n - 1]
    s_side = ex * (sy - ay) - ey * (sx - ax)
    for k in range(n):
        cx = px[k]
        cy = py[k]
        c_side = ex * (cy - ay) - ey * (cx - ax)
        if c_side >= 0.0:
            if s_side < 0.0:
                t = s_side / (s_side - c_side)
                outx[m] = sx + t * (cx - sx)
                outy[m] = sy + t * (cy - sy)
                m += 1
            outx[m] = cx
            outy[m] = cy
            m += 1
        elif s_side >= 0.0:
            t = s_side / (s_side - c_side)
            outx[m] = sx + t * (cx - sx)
            outy[m] = sy + t * (cy - sy)
            m += 1
        sx, sy, s_side = cx, cy, c_side
    return m


@njit(cache=True)
def sutherland_hodgman_kernel(subject, clip, counts):
    """Clip ``subject`` (n, 2) against the convex CCW polygon ``clip`` (m, 2).

    ``counts[e]`` receives the vertex count after clip edge e.  Returns the result (k, 2).
    """
    n = subject.shape[0]
    m = clip.shape[0]
    cap = 2 * (n + m) + 4
    px = np.empty(cap)
    py = np.empty(cap)
    qx = np.empty(cap)
    qy = np.empty(cap)
    px[:n] = subject[:, 0]
    py[:n] = subject[:, 1]
    for e in range(m):
        a = clip[e]
        b = clip[(e + 1) % m]
        if 2 * n > cap:       # grow (only for very concave subjects)
            cap = 2 * cap + 2 * n
            qx = np.empty(cap)
            qy = np.empty(cap)
            tx = np.empty(cap)
            ty = np.empty(cap)
            tx[:n] = px[:n]
            ty[:n] = py[:n]
            px, py = tx, ty
        n = clip_halfplane(px, py, n, a[0], a[1], b[0], b[1], qx, qy)
        counts[e] = n
        px, qx = qx, px
        py, qy = qy, py
    out = np.empty((n, 2))
    out[:, 0] = px[:n]
    out[:, 1] = py[:n]
    return out


def _polygon(vertices, name):
    v = np.asarray(vertices, dtype=np.float64)
    if v.ndim != 2 or v.shape[1] != 2:
        raise ValueError(f"{name} must have shape (N, 2)")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{name} must be finite")
    return np.ascontiguousarray(v)


def signed_area(vertices) -> float:
    """Shoelace area, positive for counter-clockwise vertex order (y up)."""
    v = np.asarray(vertices, np.float64)
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def sutherland_hodgman(subject, clip, trace: bool = False):
    """Clip polygon ``subject`` (N, 2) against the convex polygon ``clip`` (M, 2).

    ``clip`` may be given in either orientation; it must be convex.  Returns the clipped
    polygon as (K, 2) float64 (K = 0 if nothing is left).  With ``trace=True`` returns
    ``(polygon, steps)`` where ``steps["vertices"]`` is the vertex count after each clip edge.
    Clipping a concave subject can leave degenerate zero-width bridges along the window
    edges, as the algorithm does.
    """
    subject = _polygon(subject, "subject")
    clip = _polygon(clip, "clip")
    if len(clip) < 3:
        raise ValueError("clip polygon needs at least 3 vertices")
    if signed_area(clip) < 0:
        clip = clip[::-1].copy()
    e = np.roll(clip, -1, axis=0) - clip
    cross = e[:, 0] * np.roll(e[:, 1], -1) - e[:, 1] * np.roll(e[:, 0], -1)
    if np.any(cross < -1e-12 * max(1.0, float(np.abs(clip).max()) ** 2)):
        raise ValueError("clip polygon must be convex")
    counts = np.zeros(len(clip), np.int64)
    out = sutherland_hodgman_kernel(subject, clip, counts)
    if trace:
        return out, Steps("Sutherland-Hodgman", edge=np.arange(len(clip)), vertices=counts)
    return out


def clip_polygon_to_rect(subject, xmin, ymin, xmax, ymax):
    """Sutherland–Hodgman against the rectangle [xmin, xmax] × [ymin, ymax]."""
    xmin, ymin, xmax, ymax = _rect(xmin, ymin, xmax, ymax)
    rect = np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]])
    return sutherland_hodgman(subject, rect)
