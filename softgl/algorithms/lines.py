"""Lines on the raster (course §3.1): midpoint (Bresenham) line, double-step line, intensity vs slope.

Conventions
-----------
Pixels are addressed by integer coordinates ``(x, y)``; a line from ``(x0, y0)`` to ``(x1, y1)``
(both integers) passes through the centres of its two end pixels.  All eight octants are
reduced to the course's first octant (slope in [0, 1]) by the symmetry of the raster: the
*major* axis is the one with the larger extent, the walk takes one pixel per major-axis step
and decides, from the sign of the decision variable, whether the *minor* coordinate moves too
(the course's E or NE).

Direction independence (§3.1.3): when the line passes exactly through a midpoint, a walk
towards increasing major coordinate chooses E (no minor step) and a walk towards decreasing
major coordinate chooses SW (minor step).  Both directions of travel therefore draw the same
pixels.

Where GL differs: OpenGL 1.x rasterizes lines with the *diamond-exit* rule in window
coordinates whose pixel centres sit at (x + 0.5, y + 0.5), and a segment is half-open (its last
pixel is not drawn, so line strips do not draw shared vertices twice).  For a segment between
pixel centres, the diamond-exit pixels equal the midpoint pixels except that GL leaves out the
final pixel and may break exact ties differently, so a GL rasterizer can reuse this kernel
(``midpoint_kernel``) with the last pixel dropped.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ._steps import MAX_PIXELS, Steps, as_int

__all__ = ["midpoint_line", "double_step_line", "line_density", "slope_compensated_intensity"]


@njit(cache=True)
def _line_frame(x0, y0, x1, y1):
    """The first-octant frame of a line: (major length a, minor length b, sx, sy, x_major, bias).

    ``bias`` is 1 when the walk goes towards decreasing major coordinate: ties then take the
    minor step (SW), implemented as testing ``d + bias > 0`` instead of ``d > 0``.
    """
    dx = x1 - x0
    dy = y1 - y0
    sx = 1 if dx >= 0 else -1
    sy = 1 if dy >= 0 else -1
    adx = abs(dx)
    ady = abs(dy)
    x_major = adx >= ady
    if x_major:
        a, b = adx, ady
        bias = 0 if sx > 0 else 1
    else:
        a, b = ady, adx
        bias = 0 if sy > 0 else 1
    return a, b, sx, sy, x_major, bias


@njit(cache=True)
def minor_offset(a, b, bias, i):
    """Minor offset j the midpoint walk has reached at major step i (closed form of the loop).

    It is ``round(i * b / a)`` with ties rounded down (bias 0) or up (bias 1).
    """
    if a == 0:
        return 0
    return (2 * b * i + a - 1 + bias) // (2 * a)


@njit(cache=True)
def midpoint_kernel(x0, y0, x1, y1, i_start, i_end, pixels, d_out, diagonal_out):
    """The midpoint line walk over major steps ``i_start..i_end`` (0..a for the whole line).

    Writes pixel k = i - i_start into ``pixels[k]``; for every step k -> k+1 it writes the
    decision variable tested into ``d_out[k]`` and whether the walk moved diagonally (NE) into
    ``diagonal_out[k]``.  Returns the number of pixels written.

    The decision variable is the course's ``d = 2 F(M)`` at the midpoint M between the two
    candidate pixels, kept in integers: ``d_ini = 2 dy - dx``, ``+= 2 dy`` after E and
    ``+= 2 (dy - dx)`` after NE.  Starting in the middle of the line (after clipping, §3.1.4)
    evaluates d from the original line equation, so the clipped walk picks the same pixels.
    """
    a, b, sx, sy, x_major, bias = _line_frame(x0, y0, x1, y1)
    j = minor_offset(a, b, bias, i_start)
    d = 2 * b * (i_start + 1) - a * (2 * j + 1)   # d at the midpoint after pixel i_start
    incr_e = 2 * b
    incr_ne = 2 * (b - a)
    count = i_end - i_start + 1
    for k in range(count):
        i = i_start + k
        if x_major:
            pixels[k, 0] = x0 + sx * i
            pixels[k, 1] = y0 + sy * j
        else:
            pixels[k, 0] = x0 + sx * j
            pixels[k, 1] = y0 + sy * i
        if k == count - 1:
            break
        d_out[k] = d
        if d + bias > 0:          # choose NE (or SW when walking backwards)
            diagonal_out[k] = True
            d += incr_ne
            j += 1
        else:                     # choose E
            diagonal_out[k] = False
            d += incr_e
    return count


def _endpoints(x0, y0, x1, y1):
    x0, y0, x1, y1 = (as_int(v, n) for v, n in ((x0, "x0"), (y0, "y0"), (x1, "x1"), (y1, "y1")))
    n = max(abs(x1 - x0), abs(y1 - y0)) + 1
    if n > MAX_PIXELS:
        raise ValueError(f"line of {n} pixels is longer than the limit of {MAX_PIXELS}")
    return x0, y0, x1, y1, n


def midpoint_line(x0, y0, x1, y1, trace: bool = False):
    """Pixels of the midpoint (Bresenham) line from (x0, y0) to (x1, y1), both ends included.

    Returns an (N, 2) int64 array ``[[x, y], ...]`` in the order of travel, one pixel per
    major-axis step, N = max(|dx|, |dy|) + 1.  Every pixel lies within half a pixel of the
    ideal line along the minor axis, and reversing the direction gives the same pixel set
    (§3.1.3).

    With ``trace=True`` returns ``(pixels, steps)`` where ``steps`` (a :class:`Steps`) has,
    for each of the N-1 moves, the decision variable ``d`` tested, the move (``"E"`` or
    ``"NE"`` in the first-octant frame) and the pixel it arrived at.

    GL differs: GL lines use the diamond-exit rule with half-open segments (last pixel not
    drawn) in coordinates whose pixel centres are at (x + 0.5, y + 0.5).
    """
    x0, y0, x1, y1, n = _endpoints(x0, y0, x1, y1)
    pixels = np.empty((n, 2), np.int64)
    d = np.zeros(max(n - 1, 0), np.int64)
    diagonal = np.zeros(max(n - 1, 0), np.bool_)
    midpoint_kernel(x0, y0, x1, y1, 0, n - 1, pixels, d, diagonal)
    if not trace:
        return pixels
    steps = Steps("midpoint line", d=d, move=np.where(diagonal, "NE", "E"),
                  x=pixels[1:, 0], y=pixels[1:, 1])
    return pixels, steps


@njit(cache=True)
def double_step_kernel(x0, y0, x1, y1, antialias, pixels, intensity, d_out, pattern_out):
    """The double-step walk (§3.1.2): decide the next *two* pixels at once.

    Works in the first-octant frame with the same integer decision variable D as the midpoint
    walk (the course's pseudocode uses the shifted ``d = D + 2 dy``, initially 4 dy - dx).
    Patterns over the next two columns: (1) E E, (2) E NE, (3) NE E, (4) NE NE; a line with
    slope <= 1/2 only ever needs (1)-(3), a steeper one only (2)-(4).  With ``antialias``
    (Bemerkung 3.1) patterns (2) and (3) are not told apart: the first column gets both
    candidate pixels at half intensity.  A final odd step is a single midpoint step (pattern 0).

    Returns (number of pixels written, number of decisions written).
    """
    a, b, sx, sy, x_major, bias = _line_frame(x0, y0, x1, y1)
    steep = 2 * b > a
    D = 2 * b - a
    i = 0
    j = 0
    n_pix = 0
    n_dec = 0
    # first pixel
    n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, 0, 0, 1.0)
    while i < a:
        if a - i == 1:                     # one step left: single midpoint decision
            d_out[n_dec] = D
            pattern_out[n_dec] = 0
            n_dec += 1
            if D + bias > 0:
                j += 1
            i += 1
            n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i, j, 1.0)
            break
        d_out[n_dec] = D
        t = D + bias
        if not steep:
            if t <= -2 * b:
                pattern = 1
            elif t <= 0:
                pattern = 2
            else:
                pattern = 3
        else:
            if t <= 0:
                pattern = 2
            elif t <= 2 * a - 2 * b:
                pattern = 3
            else:
                pattern = 4
        pattern_out[n_dec] = pattern
        n_dec += 1
        if pattern == 1:
            n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 1, j, 1.0)
            n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 2, j, 1.0)
            D += 4 * b
        elif pattern == 4:
            n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 1, j + 1, 1.0)
            n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 2, j + 2, 1.0)
            j += 2
            D += 4 * b - 4 * a
        else:
            if antialias:
                n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 1, j, 0.5)
                n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 1, j + 1, 0.5)
            elif pattern == 2:
                n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 1, j, 1.0)
            else:
                n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 1, j + 1, 1.0)
            n_pix = _put(pixels, intensity, n_pix, x0, y0, sx, sy, x_major, i + 2, j + 1, 1.0)
            j += 1
            D += 4 * b - 2 * a
        i += 2
    return n_pix, n_dec


@njit(cache=True)
def _put(pixels, intensity, n, x0, y0, sx, sy, x_major, i, j, value):
    if x_major:
        pixels[n, 0] = x0 + sx * i
        pixels[n, 1] = y0 + sy * j
    else:
        pixels[n, 0] = x0 + sx * j
        pixels[n, 1] = y0 + sy * i
    intensity[n] = value
    return n + 1


def double_step_line(x0, y0, x1, y1, antialias: bool = False, trace: bool = False):
    """Pixels of the double-step line (§3.1.2) from (x0, y0) to (x1, y1), both ends included.

    Without ``antialias`` this returns an (N, 2) int64 array identical to
    :func:`midpoint_line` -- the double step decides two pixels per test instead of one.
    With ``antialias=True`` (Bemerkung 3.1: draw patterns (2) and (3) both at half
    intensity) it returns ``(pixels, intensity)``: pixels (M, 2) and intensities (M,) in
    {0.5, 1.0}; the two half-intensity pixels share a column.

    With ``trace=True`` the :class:`Steps` (decision variable ``d`` and chosen ``pattern``
    1-4, 0 for a final single step) is appended to the returned tuple.

    The printed pseudocode in the notes has its braces misplaced (``d += Incr2`` belongs to
    the else branch) and breaks ties towards NE; this implementation breaks ties like the
    midpoint line (§3.1.3) so both algorithms agree pixel for pixel.
    """
    x0, y0, x1, y1, n = _endpoints(x0, y0, x1, y1)
    cap = n + n // 2 + 2
    pixels = np.empty((cap, 2), np.int64)
    intensity = np.empty(cap, np.float64)
    d = np.zeros(n, np.int64)
    pattern = np.zeros(n, np.int64)
    n_pix, n_dec = double_step_kernel(x0, y0, x1, y1, bool(antialias), pixels, intensity,
                                      d, pattern)
    pixels = pixels[:n_pix]
    result = (pixels, intensity[:n_pix]) if antialias else (pixels,)
    if trace:
        result = result + (Steps("double-step line", d=d[:n_dec], pattern=pattern[:n_dec]),)
    return result[0] if len(result) == 1 else result


def line_density(dx, dy):
    """Pixels per unit length of a one-pixel-per-major-step line with direction (dx, dy).

    §3.1.5: the same number of pixels covers a horizontal line of length 1 and a diagonal of
    length sqrt(2), so lines of different slopes look differently bright:
    ``max(|dx|, |dy|) / hypot(dx, dy)``, from 1 (axis-parallel) down to 1/sqrt(2) (diagonal).
    Vectorised; a zero direction gives NaN.
    """
    dx = np.abs(np.asarray(dx, np.float64))
    dy = np.abs(np.asarray(dy, np.float64))
    length = np.hypot(dx, dy)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(length > 0, np.maximum(dx, dy) / length, np.nan)


def slope_compensated_intensity(dx, dy, intensity=1.0):
    """Pixel intensity I(m) that makes lines of every slope equally bright (§3.1.5).

    Lines are dimmed to the brightness of a diagonal line: ``I * (1/sqrt 2) / density``, so
    a diagonal keeps ``I`` and an axis-parallel line gets ``I / sqrt(2)``.
    """
    return np.asarray(intensity, np.float64) * (np.sqrt(0.5) / line_density(dx, dy))
