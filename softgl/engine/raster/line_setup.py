"""Line segments as parallelograms (§3.4), rasterized by the polygon rasterizer.

GL's diamond-exit rule (§3.4.1) picks, for an x-major segment, one fragment per column
whose centre lies between the endpoints, in the row where the segment crosses the
column's centre line (the midpoint choice of the course's §3.1), with corrections at the
endpoints.  Mesa's llvmpipe implements exactly this by turning every segment into a
parallelogram: for an x-major segment the two end sides are vertical, shifted by half a
pixel where the diamond test at an endpoint says the end pixel must (or must not) be
drawn, and the long sides run at +-w/2 (w the width rounded to an integer) above and below
the segment; the pixels whose centres lie inside it (with the polygon tie rule) are the
segment's fragments.  A wide line is the same parallelogram, w pixels tall.  softgl does
the same, so lines agree with Mesa pixel for pixel, and one rasterizer serves polygons and
lines.  (The course's midpoint line in softgl.algorithms has integer endpoints and draws
both ends; GL's rule leaves the end pixel out so that strips share no fragment.)

The computation follows the float32 arithmetic of the reference in its frame — y down, as
a window's framebuffer is stored, with the bottom-left fill convention it uses for GL's
lower-left origin — so that ties fall the same way (checked pixel for pixel against
llvmpipe on random segments of every width).  Attributes are interpolated along
the major axis only (constant across the width), with 1/w for perspective correction.

Line stipple (§3.4.2) is applied before, as Mesa's draw module does it: the segment is cut
into the pieces where the pattern bit ((s / factor) mod 16) is set, s counting major-axis
pixel lengths from the start of the strip (carried as a real number from segment to
segment of a strip), and each piece is drawn as a segment of its own.
"""
import math

import numpy as np
from numba import njit, prange

_JIT = dict(cache=True, error_model="numpy", nogil=True)

F32 = np.float32
HALF = np.float32(0.5)


@njit(inline="always", **_JIT)
def _ge0(x):
    return x >= F32(0.0)


@njit(inline="always", **_JIT)
def _snap(v):
    """To 1/256 pixel, as the rasterizer's fixed point (round half away from zero)."""
    s = v * F32(256.0)
    return np.int64(math.floor(s + 0.5)) if s >= 0 else -np.int64(math.floor(-s + 0.5))


@njit(**_JIT)
def segment_parallelogram(x1, y1, x2, y2, width, x, y):
    """Corners x[4], y[4] (written into the given int64 arrays) in 1/256 pixel units of the
    y-down frame with pixel centres at integer coordinates; returns them, the major axis
    (0 x, 1 y) and whether the endpoints were swapped.  ok=False for a zero-length
    segment."""
    dx = x1 - x2
    dy = y1 - y2
    if dx * dx + dy * dy == F32(0.0):
        return x, y, 0, False, False
    x1diff = x1 - F32(math.floor(x1)) - HALF
    y1diff = y1 - F32(math.floor(y1)) - HALF
    x2diff = x2 - F32(math.floor(x2)) - HALF
    y2diff = y2 - F32(math.floor(y2)) - HALF
    fixed_width = np.int64(math.floor(max(width, F32(1.0)) + 0.5)) * 256
    x_off = F32(0.0)
    y_off = F32(0.0)
    x_off_end = F32(0.0)
    y_off_end = F32(0.0)
    swapped = False
    if abs(dx) >= abs(dy):
        dydx = F32(dy / dx)
        if y2diff == -HALF and dy < 0:
            y2diff = HALF
        # diamond-exit test at the start point
        if abs(x1diff) + abs(y1diff) < HALF:
            draw_start = True
        elif _ge0(x1diff) == _ge0(-dx):
            draw_start = False
        elif _ge0(-y1diff) != _ge0(dy):
            draw_start = True
        else:
            yi = (y1 - F32(math.floor(y1))) + x1diff * dydx
            draw_start = yi < F32(1.0) and yi > F32(0.0)
        # ... and at the end point
        if abs(x2diff) + abs(y2diff) < HALF:
            draw_end = False
        elif _ge0(x2diff) != _ge0(-dx):
            draw_end = False
        elif _ge0(-y2diff) == _ge0(dy):
            draw_end = True
        else:
            yi = (y2 - F32(math.floor(y2))) + x2diff * dydx
            draw_end = yi < F32(1.0) and yi > F32(0.0)
        if dx < 0:
            swapped = True
            will_start = x1diff <= 0
            if will_start != draw_start:
                x_off_end = -x1diff - HALF
                y_off_end = x_off_end * dydx
            will_end = x2diff > 0
            if will_end != draw_end:
                x_off = -x2diff - HALF
                y_off = x_off * dydx
            x1, y1, x2, y2 = x2, y2, x1, y1
        else:
            will_start = x1diff > 0
            if will_start != draw_start:
                x_off = -x1diff + HALF
                y_off = x_off * dydx
            will_end = x2diff <= 0
            if will_end != draw_end:
                x_off_end = -x2diff + HALF
                y_off_end = x_off_end * dydx
        x[0] = _snap(x1 + x_off - HALF)
        x[1] = _snap(x2 + x_off_end - HALF)
        x[2] = x[1]
        x[3] = x[0]
        y[0] = _snap(y1 + y_off - HALF) - fixed_width // 2
        y[1] = _snap(y2 + y_off_end - HALF) - fixed_width // 2
        y[2] = _snap(y2 + y_off_end - HALF) + fixed_width // 2
        y[3] = _snap(y1 + y_off - HALF) + fixed_width // 2
        return x, y, 0, swapped, True
    dxdy = F32(dx / dy)
    if x2diff == -HALF and dx < 0:
        x2diff = HALF
    if abs(x1diff) + abs(y1diff) < HALF:
        draw_start = True
    elif _ge0(-y1diff) == _ge0(dy):
        draw_start = False
    elif _ge0(x1diff) != _ge0(-dx):
        draw_start = True
    else:
        xi = (x1 - F32(math.floor(x1))) + y1diff * dxdy
        draw_start = xi < F32(1.0) and xi > F32(0.0)
    if abs(x2diff) + abs(y2diff) < HALF:
        draw_end = False
    elif _ge0(-y2diff) != _ge0(dy):
        draw_end = False
    elif _ge0(x2diff) == _ge0(-dx):
        draw_end = True
    else:
        xi = (x2 - F32(math.floor(x2))) + y2diff * dxdy
        draw_end = xi < F32(1.0) and xi >= F32(0.0)
    # the bottom-left fill convention decides which end pixels are drawn already
    if dy > 0:
        swapped = True
        will_start = y1diff >= 0
        will_end = y2diff < 0
        if will_start != draw_start:
            y_off_end = -y1diff + HALF
            x_off_end = y_off_end * dxdy
        if will_end != draw_end:
            y_off = -y2diff + HALF
            x_off = y_off * dxdy
        x1, y1, x2, y2 = x2, y2, x1, y1
    else:
        will_start = y1diff < 0
        will_end = y2diff >= 0
        if will_start != draw_start:
            y_off = -y1diff - HALF
            x_off = y_off * dxdy
        if will_end != draw_end:
            y_off_end = -y2diff - HALF
            x_off_end = y_off_end * dxdy
    x[0] = _snap(x1 + x_off - HALF) - fixed_width // 2
    x[1] = _snap(x2 + x_off_end - HALF) - fixed_width // 2
    x[2] = _snap(x2 + x_off_end - HALF) + fixed_width // 2
    x[3] = _snap(x1 + x_off - HALF) + fixed_width // 2
    y[0] = _snap(y1 + y_off - HALF)
    y[1] = _snap(y2 + y_off_end - HALF)
    y[2] = y[1]
    y[3] = y[0]
    return x, y, 1, swapped, True


_RUNS = 64          # line_quads works on this many runs of segments in parallel


@njit(parallel=True, **_JIT)
def line_quads(win, var, segs, width, fb_height, flat, prov):
    """One convex quadrilateral per segment: corner window coordinates (4L, 4) (x, y, z,
    1/w in GL's y-up frame), corner varyings (4L, K), quads (Q, 4) of the Q segments
    kept (finite, of length > 0), in order, and which were kept (L); segment s's corners
    are rows 4s .. 4s + 3.
    Varyings, depth and 1/w vary along the major axis as on the segment; with flat
    shading every corner takes the colour of the segment's provoking vertex.  Parallel
    over runs of segments."""
    L = segs.shape[0]
    K = var.shape[1]
    out_win = np.zeros((4 * L, 4), np.float64)
    out_var = np.zeros((4 * L, K), np.float32)
    kept = np.zeros(L, np.bool_)
    w32 = F32(width)
    H = F32(fb_height)
    run = (L + _RUNS - 1) // _RUNS
    for r in prange(_RUNS):
        cx = np.zeros(4, np.int64)      # one segment's corners (no allocation per segment)
        cy = np.zeros(4, np.int64)
        for s in range(r * run, min(L, r * run + run)):
            a, b = segs[s, 0], segs[s, 1]
            ax, bx = F32(win[a, 0]), F32(win[b, 0])
            ay, by = H - F32(win[a, 1]), H - F32(win[b, 1])      # y-down frame
            if not (np.isfinite(ax) and np.isfinite(ay) and np.isfinite(bx)
                    and np.isfinite(by)):
                continue
            qx, qy, major, swapped, ok = segment_parallelogram(ax, ay, bx, by, w32, cx, cy)
            if not ok:
                continue
            kept[s] = True
            # attributes as functions of the major coordinate through the two endpoints
            if major == 0:
                c0, c1 = float(win[a, 0]), float(win[b, 0])
            else:
                c0, c1 = float(ay), float(by)
            denom = c1 - c0
            base = 4 * s
            for k in range(4):
                X = qx[k] / 256.0 + 0.5
                Yd = qy[k] / 256.0 + 0.5
                out_win[base + k, 0] = X
                out_win[base + k, 1] = float(H) - Yd
                c = X if major == 0 else Yd
                t = (c - c0) / denom
                qa, qb = win[a, 3], win[b, 3]
                q = qa + t * (qb - qa)
                out_win[base + k, 2] = win[a, 2] + t * (win[b, 2] - win[a, 2])
                out_win[base + k, 3] = q
                # perspective-correct: a/w interpolated along the axis, divided by 1/w
                for j in range(K):
                    pa = var[a, j] * qa
                    pb = var[b, j] * qb
                    out_var[base + k, j] = (pa + t * (pb - pa)) / q if q != 0 else var[a, j]
                if flat:
                    for j in range(4):
                        out_var[base + k, j] = var[prov[s], j]
    quads = np.empty((L, 4), np.int32)
    n = 0
    for s in range(L):
        if kept[s]:
            for k in range(4):
                quads[n, k] = 4 * s + k
            n += 1
    return out_win, out_var, quads[:n], kept


@njit(**_JIT)
def stipple_pieces(win, var, segs, prov, resets, pattern, factor, flat):
    """Cut segments into the pieces the stipple pattern keeps (see the module docstring).

    Returns the pieces' endpoints (window coordinates and varyings, interpolated linearly
    in window space as Mesa does) and the pieces as index pairs; with flat shading both
    endpoints of a piece take the colour of its segment's provoking vertex."""
    L = segs.shape[0]
    K = var.shape[1]
    # count the pieces first
    total = 0
    counter = F32(0.0)
    for s in range(L):
        if resets[s]:
            counter = F32(0.0)
        length = _stipple_length(win, segs[s, 0], segs[s, 1])
        total += _stipple_runs(counter, length, pattern, factor, None, 0)
        if np.isfinite(length):
            counter += length
    runs = np.zeros((total, 3), np.float64)        # segment, t0, t1
    n = 0
    counter = F32(0.0)
    for s in range(L):
        if resets[s]:
            counter = F32(0.0)
        length = _stipple_length(win, segs[s, 0], segs[s, 1])
        k = _stipple_runs(counter, length, pattern, factor, runs, n)
        for r in range(n, n + k):
            runs[r, 0] = s
        n += k
        if np.isfinite(length):
            counter += length
    ow = np.zeros((2 * n, 4), np.float64)
    ov = np.zeros((2 * n, K), np.float32)
    pieces = np.zeros((n, 2), np.int64)
    for r in range(n):
        s = np.int64(runs[r, 0])
        a, b = segs[s, 0], segs[s, 1]
        for e in range(2):
            t = runs[r, 1 + e]
            v = 2 * r + e
            for c in range(4):
                ow[v, c] = win[a, c] + t * (win[b, c] - win[a, c])
            for j in range(K):
                ov[v, j] = var[a, j] + t * (var[b, j] - var[a, j])
            if flat:
                for j in range(4):
                    ov[v, j] = var[prov[s], j]
        pieces[r, 0] = 2 * r
        pieces[r, 1] = 2 * r + 1
    return ow, ov, pieces


@njit(**_JIT)
def _stipple_length(win, a, b):
    dx = abs(F32(win[b, 0]) - F32(win[a, 0]))
    dy = abs(F32(win[b, 1]) - F32(win[a, 1]))
    return max(dx, dy)


@njit(**_JIT)
def _stipple_runs(counter, length, pattern, factor, runs, start_index):
    """The 'on' runs [t0, t1] of one segment; writes them to runs (if given) from
    start_index and returns how many there are."""
    if not np.isfinite(length) or length <= 0:
        return 0
    ilen = np.int64(math.ceil(length))
    n = 0
    state = False
    start = F32(0.0)
    for i in range(ilen):
        bit = ((np.int64(counter) + i) // factor) & 15
        on = ((pattern >> bit) & 1) != 0
        if on != state:
            if state:
                if runs is not None:
                    runs[start_index + n, 1] = start / length
                    runs[start_index + n, 2] = F32(i) / length
                n += 1
            else:
                start = F32(i)
            state = on
    if state and start < length:
        if runs is not None:
            runs[start_index + n, 1] = start / length
            runs[start_index + n, 2] = 1.0
        n += 1
    return n
