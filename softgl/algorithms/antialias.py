"""Antialiasing by area sampling (course §3.3).

A line of width w is the rectangle of width w centred on the segment.  Pixel (x, y) is the
unit square [x, x+1] × [y, y+1] with its centre at (x + 0.5, y + 0.5) (the GL window
convention, also used by :func:`softgl.algorithms.fill_polygon`).

* Unweighted area sampling (§3.3.1, box filter): the intensity is the area of the pixel
  square covered by the line -- computed exactly by clipping the line's rectangle to the
  square (Sutherland–Hodgman) and taking the shoelace area.  No effect beyond the pixel,
  and where inside the pixel the area lies does not matter.
* Weighted area sampling (§3.3.2): the intensity is the integral of a filter centred on the
  pixel centre over the line's area.  Filters overlap neighbouring pixels (support larger
  than the pixel), and area near the centre counts more.  ``"cone"``: a cone of radius
  ``radius`` (default 1 pixel) and volume 1; ``"gaussian"``: a normalised Gaussian of
  standard deviation ``sigma``.  The integral over the polygon is split into triangles
  (pixel centre, edge) and each triangle's integral is reduced to a 1D integral along the
  edge of the filter's radial cumulative function, evaluated by Gauss–Legendre quadrature
  in pieces between the filter's kinks -- accurate to about 1e-9.

The same kernel antialiases any polygon (:func:`area_coverage`).

GL_LINE_SMOOTH / GL_POLYGON_SMOOTH leave the coverage computation to the implementation.
The GL pipeline (softgl/engine/antialias.py) does what Mesa does for smooth lines: the box
filter with the pixel square turned to the line's direction, i.e. the product of two 1-D
overlaps, clamp(w/2 + 1/2 - |v|) across and clamp(min(u, L - u) + 1/2) along; it differs
from the unweighted area here only where the line is not axis-aligned.  Smooth polygons
with GL_NICEST use this module's exact-area idea (closed-form half-plane areas).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._steps import as_float
from .clipping import clip_halfplane

__all__ = ["antialiased_line", "area_coverage", "filter_integral", "line_rectangle"]

BOX, CONE, GAUSSIAN = 0, 1, 2
_FILTERS = {"box": BOX, "unweighted": BOX, "cone": CONE, "gaussian": GAUSSIAN}

# 8-point Gauss-Legendre nodes and weights on [-1, 1]
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)


@njit(cache=True)
def polygon_area(px, py, n):
    """Shoelace area of (px, py)[:n] (positive for counter-clockwise order)."""
    s = 0.0
    for k in range(n):
        k1 = k + 1 if k + 1 < n else 0
        s += px[k] * py[k1] - px[k1] * py[k]
    return 0.5 * s


@njit(cache=True)
def box_coverage(px, py, n, x, y, bufs):
    """Area of polygon (px, py)[:n] (CCW) inside the pixel square [x, x+1] × [y, y+1]."""
    ax, ay, bx, by = bufs[0], bufs[1], bufs[2], bufs[3]
    m = clip_halfplane(px, py, n, x, y, x + 1.0, y, ax, ay)              # bottom edge
    m = clip_halfplane(ax, ay, m, x + 1.0, y, x + 1.0, y + 1.0, bx, by)  # right edge
    m = clip_halfplane(bx, by, m, x + 1.0, y + 1.0, x, y + 1.0, ax, ay)  # top edge
    m = clip_halfplane(ax, ay, m, x, y + 1.0, x, y, bx, by)              # left edge
    return polygon_area(bx, by, m)


@njit(cache=True)
def _radial_cumulative(kind, rho, radius, sigma):
    """G(rho) / rho^2 where G(rho) = ∫_0^rho f(r) r dr for the normalised filter f."""
    if kind == CONE:
        if rho >= radius:
            return (1.0 / (2.0 * math.pi)) / (rho * rho)
        h = 3.0 / (math.pi * radius * radius)
        return h * (0.5 - rho / (3.0 * radius))
    # Gaussian
    q = rho * rho / (2.0 * sigma * sigma)
    if q < 1e-12:
        return 1.0 / (4.0 * math.pi * sigma * sigma)
    return -math.expm1(-q) / (2.0 * math.pi * rho * rho)


@njit(cache=True)
def _edge_integral(kind, ax, ay, bx, by, radius, sigma, support, piece, gl_x, gl_w):
    """Signed integral of the filter over the triangle (origin, A, B).

    With t the unit direction A->B, h the signed distance of the origin's foot and s the
    position along the edge, the triangle integral is ∫ G(ρ) |h| / ρ² ds over [s_A, s_B],
    ρ² = h² + s².  Beyond the support G is the constant 1/(2π), integrated exactly
    (an arctangent); inside, composite Gauss–Legendre on pieces no longer than ``piece``,
    split at s = 0 and at the support boundary (the cone's kink).
    """
    ex = bx - ax
    ey = by - ay
    length = math.sqrt(ex * ex + ey * ey)
    if length == 0.0:
        return 0.0
    tx = ex / length
    ty = ey / length
    h = ax * ty - ay * tx        # cross(A, t): > 0 when the origin is left of A->B
    if h == 0.0:
        return 0.0
    ah = abs(h)
    s_a = ax * tx + ay * ty
    s_b = s_a + length
    total = 0.0
    g_inf = 1.0 / (2.0 * math.pi)
    if ah >= support:
        total = g_inf * (math.atan(s_b / ah) - math.atan(s_a / ah))
    else:
        s_max = math.sqrt(support * support - h * h)
        # outside parts: constant G
        if s_a < -s_max:
            total += g_inf * (math.atan(min(s_b, -s_max) / ah) - math.atan(s_a / ah))
        if s_b > s_max:
            total += g_inf * (math.atan(s_b / ah) - math.atan(max(s_a, s_max) / ah))
        lo = max(s_a, -s_max)
        hi = min(s_b, s_max)
        if hi > lo:
            # split at 0 (the foot of the perpendicular) and into short pieces
            for half in range(2):
                p0 = lo if half == 0 else max(lo, 0.0)
                p1 = min(hi, 0.0) if half == 0 else hi
                if p1 <= p0:
                    continue
                n_pieces = int(math.ceil((p1 - p0) / piece))
                step = (p1 - p0) / n_pieces
                for k in range(n_pieces):
                    c = p0 + (k + 0.5) * step
                    for q in range(gl_x.shape[0]):
                        s = c + 0.5 * step * gl_x[q]
                        rho = math.sqrt(h * h + s * s)
                        total += 0.5 * step * gl_w[q] * _radial_cumulative(kind, rho, radius, sigma) * ah
    return total if h > 0.0 else -total


@njit(cache=True)
def filter_integral(px, py, n, cx, cy, kind, radius, sigma, gl_x, gl_w):
    """Integral over polygon (px, py)[:n] of the normalised filter centred at (cx, cy)."""
    support = radius if kind == CONE else 10.0 * sigma
    piece = 0.25 * (radius if kind == CONE else sigma)
    total = 0.0
    for k in range(n):
        k1 = k + 1 if k + 1 < n else 0
        total += _edge_integral(kind, px[k] - cx, py[k] - cy, px[k1] - cx, py[k1] - cy,
                                radius, sigma, support, piece, gl_x, gl_w)
    return total


@njit(cache=True)
def coverage_kernel(px, py, kind, radius, sigma, margin, out, gl_x, gl_w):
    """Fill ``out[y, x]`` with the (box or filter-weighted) coverage of polygon (px, py)."""
    n = px.shape[0]
    height, width = out.shape
    x_lo = max(int(math.floor(px.min() - margin)), 0)
    x_hi = min(int(math.ceil(px.max() + margin)), width)
    y_lo = max(int(math.floor(py.min() - margin)), 0)
    y_hi = min(int(math.ceil(py.max() + margin)), height)
    bufs = np.empty((4, 2 * n + 16))
    for y in range(y_lo, y_hi):
        for x in range(x_lo, x_hi):
            if kind == BOX:
                out[y, x] = box_coverage(px, py, n, float(x), float(y), bufs)
            else:
                out[y, x] = filter_integral(px, py, n, x + 0.5, y + 0.5, kind, radius, sigma,
                                            gl_x, gl_w)


def line_rectangle(x0, y0, x1, y1, line_width=1.0):
    """The (4, 2) counter-clockwise rectangle of width ``line_width`` around a segment."""
    p0 = np.array([x0, y0], np.float64)
    p1 = np.array([x1, y1], np.float64)
    d = p1 - p0
    length = float(np.hypot(*d))
    if length == 0.0:
        return np.repeat(p0[None], 4, axis=0)
    nrm = np.array([-d[1], d[0]]) / length * (0.5 * line_width)
    return np.array([p0 - nrm, p1 - nrm, p1 + nrm, p0 + nrm])


def _filter_args(filter, radius, sigma):
    try:
        kind = _FILTERS[filter]
    except (KeyError, TypeError):
        raise ValueError(f"filter must be one of {sorted(_FILTERS)}, got {filter!r}") from None
    radius = as_float(radius, "radius", 1e4)
    sigma = as_float(sigma, "sigma", 1e4)
    if radius <= 0 or sigma <= 0:
        raise ValueError("radius and sigma must be positive")
    margin = 0.0 if kind == BOX else (radius if kind == CONE else 5.0 * sigma)
    return kind, radius, sigma, margin


def _image_size(width, height):
    for v, n in ((width, "width"), (height, "height")):
        if not isinstance(v, (int, np.integer)) or isinstance(v, bool) or not 0 < v <= 1 << 14:
            raise ValueError(f"{n} must be an int in 1..16384, got {v!r}")
    return int(width), int(height)


def area_coverage(polygon, width, height, filter="box", radius=1.0, sigma=0.5):
    """Antialiased coverage image (height, width) of a polygon by area sampling.

    ``polygon`` is (N, 2) in pixel units (either orientation).  ``filter`` is ``"box"``
    (unweighted: covered fraction of each pixel square), ``"cone"`` or ``"gaussian"``
    (weighted: fraction of the filter's weight, centred on the pixel centre, that falls on
    the polygon).
    """
    kind, radius, sigma, margin = _filter_args(filter, radius, sigma)
    width, height = _image_size(width, height)
    poly = np.asarray(polygon, np.float64)
    if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
        raise ValueError("polygon must have shape (N, 2) with N >= 3")
    if not np.all(np.isfinite(poly)) or np.abs(poly).max() > 1e7:
        raise ValueError("polygon coordinates must be finite and below 1e7")
    x, y = poly[:, 0], poly[:, 1]
    if np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y) < 0:
        poly = poly[::-1]
    out = np.zeros((height, width))
    px = np.ascontiguousarray(poly[:, 0])
    py = np.ascontiguousarray(poly[:, 1])
    coverage_kernel(px, py, kind, radius, sigma, margin, out, _GL_X, _GL_W)
    return out


def antialiased_line(x0, y0, x1, y1, width, height, filter="box", line_width=1.0,
                     radius=1.0, sigma=0.5):
    """Antialiased line image (height, width) by unweighted or weighted area sampling (§3.3).

    Endpoints are real pixel coordinates (pixel (x, y) spans [x, x+1] × [y, y+1]; to run
    between pixel centres pass x + 0.5, y + 0.5).  The line is the rectangle of width
    ``line_width`` around the segment, without end caps.  ``filter="box"`` is the unweighted
    area sampling of §3.3.1, ``"cone"``/``"gaussian"`` the weighted one of §3.3.2; values
    are coverages in [0, 1] (for the weighted filters, a one-pixel line never reaches 1
    because part of the filter lies off the line).
    """
    coords = [as_float(v, n, 1e7) for v, n in ((x0, "x0"), (y0, "y0"), (x1, "x1"), (y1, "y1"))]
    line_width = as_float(line_width, "line_width", 1e4)
    if line_width <= 0:
        raise ValueError("line_width must be positive")
    width, height = _image_size(width, height)
    rect = line_rectangle(*coords, line_width)
    if np.all(rect == rect[0]):
        _filter_args(filter, radius, sigma)
        return np.zeros((height, width))
    return area_coverage(rect, width, height, filter, radius, sigma)
