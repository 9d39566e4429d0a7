"""Circles and ellipses on the raster (course §3.2, Aufgabe 3.1).

The midpoint circle computes the course's *second* octant -- from twelve o'clock clockwise
to half past one, x increasing, y decreasing, choosing East or SouthEast -- and draws the
other seven by the eight-way symmetry of Fig. 3.7.  Two forms share one kernel:

* float form (the notes' pseudocode): ``d = 5/4 - R``, ``+= 2x + 3`` after E,
  ``+= 2(x - y) + 5`` after SE;
* integer form (Aufgabe 3.1, second differences): ``d = 1 - R``, ``ΔE = 3``,
  ``ΔSE = 5 - 2R``; after E both increments grow by 2, after SE ΔE by 2 and ΔSE by 4.

Because the float d is always the integer d plus 1/4, both forms choose the same pixels.
(The notes' second-difference listing adds ``deltaE`` in the SE branch; it must be
``deltaSE``.)

The midpoint ellipse is the two-region algorithm with four-way symmetry: in region 1 (slope
magnitude below 1) x steps and the midpoint decides y; in region 2 y steps and it decides x.

GL has no circle primitive: GLU builds disks from polygons, which the engine rasterizes with
the polygon rule instead.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ._steps import MAX_PIXELS, Steps, as_int

__all__ = ["midpoint_circle", "circle_octant", "midpoint_ellipse"]


@njit(cache=True)
def circle_octant_kernel(radius, integer, xs, ys, d_out, se_out):
    """Second-octant pixels of a circle about the origin; returns how many were written.

    ``d_out[k]``/``se_out[k]`` hold the decision variable tested before pixel k+1 and whether
    SouthEast was chosen.  ``integer`` selects the second-difference integer form.
    """
    x = 0
    y = radius
    n = 0
    xs[n] = x
    ys[n] = y
    n += 1
    if integer:
        di = 1 - radius
        delta_e = 3
        delta_se = 5 - 2 * radius
        while y > x:
            d_out[n - 1] = di
            if di < 0:                 # choose E
                di += delta_e
                delta_e += 2
                delta_se += 2
                se_out[n - 1] = False
            else:                      # choose SE
                di += delta_se
                delta_e += 2
                delta_se += 4
                y -= 1
                se_out[n - 1] = True
            x += 1
            xs[n] = x
            ys[n] = y
            n += 1
    else:
        d = 5.0 / 4.0 - radius
        while y > x:
            d_out[n - 1] = d
            if d < 0:                  # choose E
                d += x * 2.0 + 3.0
                se_out[n - 1] = False
            else:                      # choose SE
                d += (x - y) * 2.0 + 5.0
                y -= 1
                se_out[n - 1] = True
            x += 1
            xs[n] = x
            ys[n] = y
            n += 1
    return n


def _radius(radius):
    r = as_int(radius, "radius")
    if r < 0:
        raise ValueError(f"radius must be >= 0, got {r}")
    if 8 * r > MAX_PIXELS:
        raise ValueError(f"radius {r} is too large (limit {MAX_PIXELS // 8})")
    return r


def circle_octant(radius, integer: bool = False, trace: bool = False):
    """The pixels the midpoint circle computes itself: the second octant, (0, R) towards x = y.

    Returns an (n, 2) int64 array; with ``trace=True`` also a :class:`Steps` with the
    decision variable ``d`` before every move and the move (``"E"``/``"SE"``).
    """
    r = _radius(radius)
    cap = r + 2
    xs = np.empty(cap, np.int64)
    ys = np.empty(cap, np.int64)
    d = np.empty(cap, np.int64 if integer else np.float64)
    se = np.zeros(cap, np.bool_)
    n = circle_octant_kernel(r, bool(integer), xs, ys, d, se)
    octant = np.stack([xs[:n], ys[:n]], axis=1)
    if not trace:
        return octant
    steps = Steps("midpoint circle" + (" (integer form)" if integer else ""),
                  d=d[:n - 1], move=np.where(se[:n - 1], "SE", "E"),
                  x=xs[1:n], y=ys[1:n])
    return octant, steps


def _symmetric_closed_curve(pieces):
    """Concatenate arcs into one closed path, dropping the pixels the symmetry repeats."""
    path = np.concatenate(pieces, axis=0)
    keep = np.ones(len(path), bool)
    keep[1:] = np.any(path[1:] != path[:-1], axis=1)
    path = path[keep]
    if len(path) > 1 and np.all(path[0] == path[-1]):
        path = path[:-1]
    # pixels can still repeat non-consecutively for tiny radii; keep the first occurrence
    _, first = np.unique(path, axis=0, return_index=True)
    return path[np.sort(first)]


def midpoint_circle(radius, integer: bool = False, trace: bool = False):
    """All pixels of the full midpoint circle of integer ``radius`` about the origin.

    Returns an (N, 2) int64 array of distinct pixels in clockwise order from twelve o'clock
    (the course's convention), built from the second octant by eight-way symmetry
    (``CirclePoints``).  ``integer=True`` uses the pure-integer second-difference form of
    Aufgabe 3.1; both forms give the same pixels.  Every pixel lies within half a pixel of
    the circle.  With ``trace=True`` returns ``(pixels, steps)`` with the octant's steps.
    """
    if trace:
        octant, steps = circle_octant(radius, integer, trace=True)
    else:
        octant = circle_octant(radius, integer)
    x, y = octant[:, 0], octant[:, 1]
    rev = slice(None, None, -1)
    arcs = [np.stack(p, axis=1) for p in (
        (x, y), (y[rev], x[rev]), (y, -x), (x[rev], -y[rev]),
        (-x, -y), (-y[rev], -x[rev]), (-y, x), (-x[rev], y[rev]))]
    pixels = _symmetric_closed_curve(arcs)
    return (pixels, steps) if trace else pixels


@njit(cache=True)
def ellipse_quadrant_kernel(a, b, xs, ys, d_out, region_out):
    """First-quadrant pixels of the midpoint ellipse x²/a² + y²/b² = 1, from (0, b) to (a, 0).

    The decision variables are kept as 4·F(M) so everything stays integer.  Region 1 (x steps,
    E or SE) runs while the gradient's y part dominates, region 2 (y steps, S or SE) to the
    end.  Returns the number of pixels written.
    """
    a2 = a * a
    b2 = b * b
    x = 0
    y = b
    n = 0
    xs[n] = x
    ys[n] = y
    n += 1
    # region 1: d = 4 F(x + 1, y - 1/2)
    d = 4 * b2 - 4 * a2 * b + a2
    while a2 * (2 * y - 1) > 2 * b2 * (x + 1):
        d_out[n - 1] = d
        region_out[n - 1] = 1
        if d < 0:                      # E
            d += 4 * b2 * (2 * x + 3)
        else:                          # SE
            d += 4 * b2 * (2 * x + 3) + 4 * a2 * (2 - 2 * y)
            y -= 1
        x += 1
        xs[n] = x
        ys[n] = y
        n += 1
    # region 2: d = 4 F(x + 1/2, y - 1)
    d = b2 * (2 * x + 1) * (2 * x + 1) + 4 * a2 * (y - 1) * (y - 1) - 4 * a2 * b2
    while y > 0:
        d_out[n - 1] = d
        region_out[n - 1] = 2
        if d < 0:                      # SE
            d += 4 * b2 * (2 * x + 2) + 4 * a2 * (3 - 2 * y)
            x += 1
        else:                          # S
            d += 4 * a2 * (3 - 2 * y)
        y -= 1
        xs[n] = x
        ys[n] = y
        n += 1
    return n


def midpoint_ellipse(a, b, trace: bool = False):
    """All pixels of the midpoint ellipse with integer semi-axes ``a`` (x) and ``b`` (y).

    Returns an (N, 2) int64 array of distinct pixels, clockwise from (0, b), made of the
    first quadrant by four-way symmetry.  In region 1 every column's pixel is the row nearest
    the ellipse at that column, in region 2 every row's pixel the nearest column.  With
    ``trace=True`` returns ``(pixels, steps)`` for the first quadrant (``d``, ``region``).
    """
    a = as_int(a, "a")
    b = as_int(b, "b")
    if a < 0 or b < 0:
        raise ValueError("semi-axes must be >= 0")
    if 4 * (a + b) > MAX_PIXELS:
        raise ValueError("ellipse too large")
    if b == 0:   # degenerate: the ellipse is the segment from (-a, 0) to (a, 0)
        pixels = np.stack([np.arange(-a, a + 1), np.zeros(2 * a + 1, np.int64)], axis=1)
        return (pixels, Steps("midpoint ellipse", d=[], region=[], x=[], y=[])) if trace else pixels
    cap = a + b + 2
    xs = np.empty(cap, np.int64)
    ys = np.empty(cap, np.int64)
    d = np.empty(cap, np.int64)
    region = np.zeros(cap, np.int64)
    n = ellipse_quadrant_kernel(a, b, xs, ys, d, region)
    x, y = xs[:n], ys[:n]
    rev = slice(None, None, -1)
    arcs = [np.stack(p, axis=1) for p in ((x, y), (x[rev], -y[rev]), (-x, -y), (-x[rev], y[rev]))]
    pixels = _symmetric_closed_curve(arcs)
    if trace:
        return pixels, Steps("midpoint ellipse", d=d[:n - 1], region=region[:n - 1],
                             x=xs[1:n], y=ys[1:n])
    return pixels
