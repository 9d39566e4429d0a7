"""Line segment rasterization (§3.4): the diamond-exit rule, width and stipple.

A segment from p_a to p_b produces the fragments whose diamond
    R_f = {(x, y) : |x - x_f| + |y - y_f| < 1/2}
it intersects, except the fragment whose diamond contains p_b (§3.4.1).  For an x-major
segment that is: one fragment per column whose centre x_f lies between the endpoints
(half-open in the direction of travel), in the row where the segment crosses the column's
centre line — the midpoint (Bresenham) choice of the course's §3.1 — with the two
endpoint corrections of the diamonds themselves (a start point inside a diamond past its
centre still produces that fragment; an end point inside a diamond does not).  Unlike the
course's midpoint line (softgl.algorithms), endpoints are real numbers and the end pixel
is left out, so that connected segments of a strip share no fragment.

Wide lines (§3.4.2) repeat each fragment w times across the minor axis; the stipple
(§3.4.2) keeps or drops whole columns by the pattern bit (s / factor) mod 16, with s
counted from the start of each independent segment or strip.
"""
import math

import numpy as np
from numba import njit, prange

from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F
from softgl.engine.framebuffer import DEPTH_MAX

BAND_HEIGHT = 16
FLAT = 2


@njit(cache=True, error_model="numpy", nogil=True)
def major_range(a, b, a_minor, b_minor):
    """Columns (along the major axis) a segment from a to b produces, by the diamond rule.

    Returns (first, last, step) with step +1 or -1; empty when (last - first) * step < 0."""
    if b >= a:
        first = np.int64(math.ceil(a - 0.5))           # centres c with a <= c < b
        last = np.int64(math.ceil(b - 0.5)) - 1
        fa = np.int64(math.floor(a))
        if fa + 0.5 < a and abs(a - fa - 0.5) + abs(a_minor - math.floor(a_minor) - 0.5) < 0.5:
            first = fa                                   # start inside a diamond past its centre
        fb = np.int64(math.floor(b))
        if fb + 0.5 < b and fb == last and abs(b - fb - 0.5) + abs(b_minor - math.floor(b_minor) - 0.5) < 0.5:
            last = fb - 1                                # end inside a diamond: left out
        return first, last, 1
    first = np.int64(math.floor(a - 0.5))                # centres c with b < c <= a
    last = np.int64(math.floor(b - 0.5)) + 1
    fa = np.int64(math.floor(a))
    if fa + 0.5 > a and abs(a - fa - 0.5) + abs(a_minor - math.floor(a_minor) - 0.5) < 0.5:
        first = fa
    fb = np.int64(math.floor(b))
    if fb + 0.5 > b and fb == last and abs(b - fb - 0.5) + abs(b_minor - math.floor(b_minor) - 0.5) < 0.5:
        last = fb + 1
    return first, last, -1


@njit(cache=True, error_model="numpy", nogil=True)
def segment_length(win, a, b):
    """Number of major-axis steps (stipple counter increments) of a segment."""
    xa, ya, xb, yb = win[a, 0], win[a, 1], win[b, 0], win[b, 1]
    if abs(xb - xa) >= abs(yb - ya):
        first, last, step = major_range(xa, xb, ya, yb)
    else:
        first, last, step = major_range(ya, yb, xa, xb)
    n = (last - first) * step + 1
    return max(n, 0)


@njit(cache=True, error_model="numpy", nogil=True)
def stipple_starts(win, lines, resets):
    """Stipple counter at the start of each segment: 0 where resets[l], else continued."""
    L = lines.shape[0]
    out = np.zeros(L, np.int64)
    s = 0
    for l in range(L):
        if resets[l]:
            s = 0
        out[l] = s
        s += segment_length(win, lines[l, 0], lines[l, 1])
    return out


@njit(cache=True, error_model="numpy", nogil=True)
def bin_lines(win, lines, half_width, band_height, nbands, yhi):
    L = lines.shape[0]
    first = np.empty(L, np.int64)
    last = np.empty(L, np.int64)
    counts = np.zeros(nbands + 1, np.int64)
    for l in range(L):
        y0 = min(win[lines[l, 0], 1], win[lines[l, 1], 1]) - half_width - 1.0
        y1 = max(win[lines[l, 0], 1], win[lines[l, 1], 1]) + half_width + 1.0
        if not (y0 == y0 and y1 == y1) or y1 < 0 or y0 >= yhi:
            first[l] = 1
            last[l] = 0
            continue
        first[l] = max(np.int64(math.floor(y0)), 0) // band_height
        last[l] = min(np.int64(math.floor(y1)) // band_height, nbands - 1)
        for b in range(first[l], last[l] + 1):
            counts[b + 1] += 1
    offsets = np.cumsum(counts)
    fill = offsets[:-1].copy()
    ids = np.empty(offsets[-1], np.int32)
    for l in range(L):
        for b in range(first[l], last[l] + 1):
            ids[fill[b]] = l
            fill[b] += 1
    return offsets, ids


@njit(cache=True, error_model="numpy", nogil=True)
def raster_line_band(band, band_height, offsets, ids, win, var, lines, lflags, lprov,
                     lstipple, width, stipple_on, stipple_pattern, stipple_factor, zoffset,
                     colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple,
                     tex_images, tex_desc, tex_params):
    K = var.shape[1]
    W = colors32.shape[2]
    sx0, sy0, sx1, sy1 = fsi[F.SCISSOR_X0], fsi[F.SCISSOR_Y0], fsi[F.SCISSOR_X1], fsi[F.SCISSOR_Y1]
    row0 = max(band * band_height, sy0, 0)
    row1 = min(band * band_height + band_height, sy1)
    xlo = max(sx0, 0)
    xhi = min(sx1, W)
    wi = max(np.int64(math.floor(width + 0.5)), 1)
    lo_off = (wi - 1) // 2 if wi > 1 else 0
    zspan = np.empty(max(wi, 1), np.uint32)
    rgba = np.empty((4, max(wi, 1)), np.float32)
    vspan = np.empty((K, max(wi, 1)), np.float32)
    planes = np.zeros((K + 1, 3), np.float64)
    mask = np.empty(max(wi, 1), np.uint8)
    cov = np.ones(max(wi, 1), np.float32)
    const_rgba = np.zeros(4, np.float32)
    vals = np.zeros(K, np.float64)
    for j in range(offsets[band], offsets[band + 1]):
        l = ids[j]
        a, b = lines[l, 0], lines[l, 1]
        xa, ya, za, qa = win[a, 0], win[a, 1], win[a, 2], win[a, 3]
        xb, yb, zb, qb = win[b, 0], win[b, 1], win[b, 2], win[b, 3]
        dx = xb - xa
        dy = yb - ya
        len2 = dx * dx + dy * dy
        if len2 == 0.0 or not (len2 < 1e30):
            continue
        xmajor = abs(dx) >= abs(dy)
        if xmajor:
            first, last, step = major_range(xa, xb, ya, yb)
            slope = dy / dx
        else:
            first, last, step = major_range(ya, yb, xa, xb)
            slope = dx / dy
        count = (last - first) * step + 1
        if count <= 0:
            continue
        # restrict to the steps whose minor coordinate can fall in this band (x-major), or
        # whose row is in the band (y-major)
        s_lo, s_hi = 0, count - 1
        if xmajor:
            if slope != 0.0:
                ca = (row0 - wi - 1 - ya) / slope + xa - 0.5
                cb = (row1 + wi + 1 - ya) / slope + xa - 0.5
                cmin, cmax = min(ca, cb), max(ca, cb)
                k0 = (cmin - first) * step
                k1 = (cmax - first) * step
                s_lo = max(s_lo, np.int64(math.floor(min(k0, k1))) - 1)
                s_hi = min(s_hi, np.int64(math.ceil(max(k0, k1))) + 1)
        else:
            k0 = (row0 - first) * step
            k1 = (row1 - 1 - first) * step
            s_lo = max(s_lo, np.int64(math.floor(min(k0, k1))))
            s_hi = min(s_hi, np.int64(math.ceil(max(k0, k1))))
        flat = (lflags[l] & FLAT) != 0
        pv = lprov[l]
        const = flat
        if flat:
            for c in range(4):
                const_rgba[c] = var[pv, c]
        else:
            const = True
            for c in range(4):
                if var[a, c] != var[b, c]:
                    const = False
                const_rgba[c] = var[a, c]
        s0 = lstipple[l]
        for s in range(s_lo, s_hi + 1):
            if stipple_on:
                bit = ((s0 + s) // stipple_factor) % 16
                if not (stipple_pattern >> bit) & 1:
                    continue
            c = first + s * step
            cc = c + 0.5
            if xmajor:
                m = ya + (cc - xa) * slope
                t = ((cc - xa) * dx + (m - ya) * dy) / len2
            else:
                m = xa + (cc - ya) * slope
                t = ((m - xa) * dx + (cc - ya) * dy) / len2
            t = min(1.0, max(0.0, t))
            mstart = np.int64(math.floor(m)) - lo_off if wi > 1 else np.int64(math.floor(m))
            zf = min(1.0, max(0.0, za + (zb - za) * t + zoffset))
            z24 = np.uint32(zf * DEPTH_MAX + 0.5)
            qa_t = (1.0 - t) * qa
            qb_t = t * qb
            inv = 1.0 / (qa_t + qb_t)
            for k in range(K):
                vals[k] = (qa_t * var[a, k] + qb_t * var[b, k]) * inv
            if xmajor:
                # a column of wi fragments at x = c, rows mstart ..
                if c < xlo or c >= xhi:
                    continue
                for r in range(mstart, mstart + wi):
                    if r < row0 or r >= row1:
                        continue
                    zspan[0] = z24
                    mask[0] = 1
                    if not const:
                        for k in range(4):
                            rgba[k, 0] = vals[k]
                    for k in range(4, K):
                        vspan[k, 0] = vals[k]
                    FR.shade_span(r, c, 1, zspan, rgba, vspan, planes, mask, cov, False,
                                  const, const_rgba, False, colors, colors32, depth,
                                  stencil, draw_bufs, fsi, fsf, stipple, tex_images,
                                  tex_desc, tex_params)
            else:
                # a row run of wi fragments on row c, columns mstart ..
                if c < row0 or c >= row1:
                    continue
                x0 = max(mstart, xlo)
                x1 = min(mstart + wi, xhi)
                n = x1 - x0
                if n <= 0:
                    continue
                for i in range(n):
                    zspan[i] = z24
                    mask[i] = 1
                    if not const:
                        for k in range(4):
                            rgba[k, i] = vals[k]
                    for k in range(4, K):
                        vspan[k, i] = vals[k]
                FR.shade_span(c, x0, n, zspan, rgba, vspan, planes, mask, cov, False,
                              const, const_rgba, False, colors, colors32, depth, stencil,
                              draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params)


@njit(cache=True, error_model="numpy", parallel=True)
def raster_lines(band_height, offsets, ids, win, var, lines, lflags, lprov, lstipple, width,
                 stipple_on, stipple_pattern, stipple_factor, zoffset, colors, colors32,
                 depth, stencil, draw_bufs, fsi, fsf, stipple, tex_images, tex_desc,
                 tex_params):
    nbands = offsets.shape[0] - 1
    for band in prange(nbands):
        if offsets[band + 1] > offsets[band]:
            raster_line_band(band, band_height, offsets, ids, win, var, lines, lflags, lprov,
                             lstipple, width, stipple_on, stipple_pattern, stipple_factor,
                             zoffset, colors, colors32, depth, stencil, draw_bufs, fsi, fsf,
                             stipple, tex_images, tex_desc, tex_params)


def draw_lines(target, win, var, lines, lflags, lprov, resets, width, stipple_state, zoffset,
               fsi, fsf, stipple, tex_args):
    """Rasterize line segments (window coordinates).

    stipple_state: (enabled, pattern, factor); resets: per segment, True where the stipple
    counter restarts (each GL_LINES segment, the first of a strip)."""
    if lines.shape[0] == 0:
        return
    colors, colors32, depth, stencil, draw_bufs = target
    H = colors32.shape[1]
    nbands = (H + BAND_HEIGHT - 1) // BAND_HEIGHT
    starts = stipple_starts(win, lines, resets)
    offsets, ids = bin_lines(win, lines, float(width), BAND_HEIGHT, nbands, H)
    if ids.shape[0] == 0:
        return
    on, pattern, factor = stipple_state
    raster_lines(BAND_HEIGHT, offsets, ids, win, var, lines, lflags, lprov, starts,
                 float(width), bool(on), int(pattern), max(1, int(factor)), float(zoffset),
                 colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple, *tex_args)
