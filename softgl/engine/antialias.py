"""Antialiasing by coverage (§3.3, unweighted area sampling): smooth points, lines, polygons.

With GL_POINT_SMOOTH, GL_LINE_SMOOTH or GL_POLYGON_SMOOTH enabled, a primitive produces a
fragment for every pixel its region touches, with a coverage value: the area of the
region inside the pixel's unit square (§3.3.1 "ungewichtete Flächenabtastung"; for lines
the square is turned to the line's direction, see below).  The
fragment stage multiplies alpha by the coverage (fragment.shade_span, use_cov), so with
blending (e.g. glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)) edges fade into the
background.  The regions are those of the GL spec:

  point    the disc of diameter = point size around the point (§3.3.2)
  line     the rectangle of width w centred on the segment, from endpoint to endpoint
           (§3.4.4); wide lines keep their real width (no rounding to whole pixels).
           The pixel square is taken in the line's frame, so the coverage is the product
           of two box-filter overlaps, clamp(w/2 + 1/2 - |v|) across and
           clamp(min(u, length - u) + 1/2) along: what Mesa's smooth lines compute
  polygon  each triangle of the polygon (§3.5.3)

Areas are computed in closed form: a half-plane's area in a square by the piecewise
quadratic of the edge's offset, the strip of a line as the difference of two half-planes,
a disc's by integrating its chord length (the primitive of sqrt(R^2 - x^2)), and, where two
non-parallel edges cross one pixel, by clipping the square (Sutherland-Hodgman) and taking
the shoelace area.

glHint(GL_POINT_SMOOTH_HINT / GL_POLYGON_SMOOTH_HINT, GL_NICEST) asks for this area
sampling.  With GL_DONT_CARE (the default) and GL_FASTEST softgl draws what Mesa's gallium
drivers (the reference) draw at every hint: smooth points round but without coverage (the
pixels whose centre lies in the disc of radius max(size / 2, 1), measured on llvmpipe) and
smooth polygons aliased (they ignore GL_POLYGON_SMOOTH), so that default images compare
with Mesa's.  Smooth lines get their coverage at every hint, as on Mesa.

Attributes are interpolated as on aliased primitives: along the segment for lines (the
projection of the pixel centre on it, perspective-correct through 1/w), over the plane for
triangles, constant for points.  Work is split into bands of rows rasterized in parallel,
each band's primitives in submission order, so images do not depend on the thread count.
"""
import math

import numpy as np
from numba import njit, prange

from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F
from softgl.engine import inspector as INS
from softgl.engine.raster import triangles as RT

_JIT = dict(cache=True, error_model="numpy", nogil=True)
BAND_HEIGHT = 16
DEPTH_UNIT = 1.0 / (1 << 24)


# ------------------------------------------------------------------ areas in a pixel
@njit(inline="always", **_JIT)
def edge_area(a, b, s):
    """Area of {p in the unit square : n.p - min over the square of n.p <= s} for a unit
    normal n with a = max(|nx|, |ny|), b = min(|nx|, |ny|)."""
    if s <= 0.0:
        return 0.0
    if s >= a + b:
        return 1.0
    if b < 1e-9:
        return min(s / a, 1.0)
    if s < b:
        return s * s / (2.0 * a * b)
    if s <= a:
        return (2.0 * s - b) / (2.0 * a)
    t = a + b - s
    return 1.0 - t * t / (2.0 * a * b)


@njit(inline="always", **_JIT)
def halfplane_area(nx, ny, d):
    """Area of {p in [0,1]^2 : nx px + ny py <= d} for a unit normal (nx, ny)."""
    lo = min(0.0, nx) + min(0.0, ny)
    return edge_area(max(abs(nx), abs(ny)), min(abs(nx), abs(ny)), d - lo)


@njit(**_JIT)
def clipped_square_area(planes, m):
    """Area of the unit square [0,1]^2 cut by m half-planes planes[k] = (nx, ny, d) keeping
    nx x + ny y <= d (Sutherland-Hodgman, then the shoelace formula)."""
    px = np.empty(16)
    py = np.empty(16)
    qx = np.empty(16)
    qy = np.empty(16)
    px[0], py[0] = 0.0, 0.0
    px[1], py[1] = 1.0, 0.0
    px[2], py[2] = 1.0, 1.0
    px[3], py[3] = 0.0, 1.0
    n = 4
    for k in range(m):
        nx, ny, d = planes[k, 0], planes[k, 1], planes[k, 2]
        cnt = 0
        for i in range(n):
            j = (i + 1) % n
            fi = nx * px[i] + ny * py[i] - d
            fj = nx * px[j] + ny * py[j] - d
            if fi <= 0.0:
                qx[cnt], qy[cnt] = px[i], py[i]
                cnt += 1
            if (fi < 0.0 and fj > 0.0) or (fi > 0.0 and fj < 0.0):
                t = fi / (fi - fj)
                qx[cnt] = px[i] + t * (px[j] - px[i])
                qy[cnt] = py[i] + t * (py[j] - py[i])
                cnt += 1
        n = cnt
        if n < 3:
            return 0.0
        for i in range(n):
            px[i], py[i] = qx[i], qy[i]
    area = 0.0
    for i in range(n):
        j = (i + 1) % n
        area += px[i] * py[j] - px[j] * py[i]
    return max(0.0, min(1.0, 0.5 * area))


@njit(inline="always", **_JIT)
def _chord_primitive(x, R):
    """Integral of sqrt(R^2 - x^2) dx from 0 to x (|x| <= R)."""
    x = min(max(x, -R), R)
    return 0.5 * (x * math.sqrt(max(R * R - x * x, 0.0)) + R * R * math.asin(x / R))


@njit(**_JIT)
def disc_area(x0, x1, y0, y1, R):
    """Area of the disc x^2 + y^2 <= R^2 inside the rectangle [x0, x1] x [y0, y1]."""
    if x0 >= R or x1 <= -R or y0 >= R or y1 <= -R or R <= 0.0:
        return 0.0
    fx = max(abs(x0), abs(x1))
    fy = max(abs(y0), abs(y1))
    if fx * fx + fy * fy <= R * R:
        return (x1 - x0) * (y1 - y0)
    a = max(x0, -R)
    b = min(x1, R)
    br = np.empty(6)
    br[0] = a
    br[1] = b
    nb = 2
    for yy in (y0, y1):
        if abs(yy) < R:
            s = math.sqrt(R * R - yy * yy)
            for c in (-s, s):
                if a < c < b:
                    br[nb] = c
                    nb += 1
    # insertion sort of the breakpoints
    for i in range(1, nb):
        v = br[i]
        k = i - 1
        while k >= 0 and br[k] > v:
            br[k + 1] = br[k]
            k -= 1
        br[k + 1] = v
    area = 0.0
    for i in range(nb - 1):
        s, e = br[i], br[i + 1]
        if e <= s:
            continue
        mid = 0.5 * (s + e)
        t = math.sqrt(max(R * R - mid * mid, 0.0))
        chord = _chord_primitive(e, R) - _chord_primitive(s, R)
        # upper boundary min(max(+sqrt, y0), y1), lower boundary min(max(-sqrt, y0), y1);
        # strict tests at the midpoint, so that a chord touching y0 or y1 there (tangent,
        # no breakpoint) still counts as the chord
        if t > y1:
            top = y1 * (e - s)
        elif t < y0:
            top = y0 * (e - s)
        else:
            top = chord
        if -t < y0:
            bot = y0 * (e - s)
        elif -t > y1:
            bot = y1 * (e - s)
        else:
            bot = -chord
        area += top - bot
    return max(0.0, min(area, (x1 - x0) * (y1 - y0)))


@njit(inline="always", **_JIT)
def line_coverage(pu, pv, length, half):
    """Coverage of a pixel by the line rectangle 0 <= u <= length, |v| <= half, for the
    pixel centre at (pu, pv) in the line's frame: the area of the pixel's unit square
    turned to the line's direction that lies in the rectangle, the product of the overlaps
    across (|v|, widened by half a pixel) and along the line.  This is the coverage Mesa's
    smooth lines have (measured on llvmpipe: equal to the last bit), and for lines of
    width >= 1 exactly the box filter of §3.3.1 in the line's frame."""
    across = min(1.0, max(0.0, half + 0.5 - abs(pv)))
    along = min(1.0, max(0.0, min(pu, length - pu) + 0.5))
    return across * along


@njit(inline="always", **_JIT)
def line_fragment(U0, V0, ux, vx, i, length, inv_length, half, za, zb):
    """Pixel i of a smooth line's span whose first pixel centre is at (U0, V0) in the line's
    frame: its coverage, its parameter t along the segment (0..1) and its 24-bit depth."""
    U = U0 + ux * i
    c = line_coverage(U, V0 + vx * i, length, half)
    t = min(1.0, max(0.0, U * inv_length))
    return c, t, FR.stored_depth(za + t * (zb - za))


@njit(inline="always", **_JIT)
def _line_color(t, const, cc, ca, cd, qa, dq):
    """The colour at parameter t along the segment: constant cc, or (ca + t cd) / (qa + t dq)
    per channel (a/w over 1/w); selects, not branches, so that the caller vectorises."""
    inv_w = 1.0 / (qa + t * dq)
    return (cc[0] if const else np.float32((ca[0] + t * cd[0]) * inv_w),
            cc[1] if const else np.float32((ca[1] + t * cd[1]) * inv_w),
            cc[2] if const else np.float32((ca[2] + t * cd[2]) * inv_w),
            cc[3] if const else np.float32((ca[3] + t * cd[3]) * inv_w))


@njit(**_JIT)
def fused_line_span(crow, drow, x0, n, U0, V0, ux, vx, length, inv_length, half, za, zb,
                    const, const_rgba, pa, pd, qa, dq, over, test, dwrite, force_alpha):
    """A smooth line's span when fragment.coverage_path holds: coverage, colour and the
    fragment stages in one loop over the pixels (the values shade_span would get).
    Written for LLVM's vectoriser: arrays are indexed in the loop body only (not in inlined
    helpers), from 0 (no negative-index wrap-around), the colour planes read into tuples
    first; the depth-tested loop is separate so that the usual untested one touches no
    depth buffer."""
    # the loop runs over whole vectors of 8 pixels where the row has room (the pixels past
    # n are rewritten unchanged): LLVM's vector loop needs 8, shorter spans would take the
    # scalar remainder loop at about four times the cost per pixel
    nv = (n + 7) & ~7
    if x0 + nv > crow.shape[0]:
        nv = n
    crun = crow[x0:x0 + nv]
    drun = drow[x0:x0 + nv]
    cc = (const_rgba[0], const_rgba[1], const_rgba[2], const_rgba[3])
    ca = (pa[0], pa[1], pa[2], pa[3])
    cd = (pd[0], pd[1], pd[2], pd[3])
    if test:
        for i in range(nv):
            c, t, z = line_fragment(U0, V0, ux, vx, np.float64(np.int32(i)), length,
                                    inv_length, half, za, zb)
            r, g, b, a = _line_color(t, const, cc, ca, cd, qa, dq)
            zbuf = drun[i]
            d = crun[i]                  # (loaded before the depth store: see triangles.py)
            live = (c > 0.0) & (i < n) & (z < zbuf)
            drun[i] = z if live & dwrite else zbuf
            crun[i] = FR.fused_fragment(d, r, g, b, a * np.float32(c), live, over, force_alpha)
    else:
        for i in range(nv):
            c, t, z = line_fragment(U0, V0, ux, vx, np.float64(np.int32(i)), length,
                                    inv_length, half, za, zb)
            r, g, b, a = _line_color(t, const, cc, ca, cd, qa, dq)
            crun[i] = FR.fused_fragment(crun[i], r, g, b, a * np.float32(c),
                                        (c > 0.0) & (i < n), over, force_alpha)


@njit(inline="always", **_JIT)
def _slab_xrange(cx, cy, n, y0, y1):
    """x extent of a convex polygon (n corners) inside the slab y0 <= y <= y1."""
    xmin = np.inf
    xmax = -np.inf
    for i in range(n):
        j = (i + 1) % n
        ax, ay, bx, by = cx[i], cy[i], cx[j], cy[j]
        if y0 <= ay <= y1:
            xmin = min(xmin, ax)
            xmax = max(xmax, ax)
        if ay != by:
            for yy in (y0, y1):
                t = (yy - ay) / (by - ay)
                if 0.0 < t < 1.0:
                    x = ax + t * (bx - ax)
                    xmin = min(xmin, x)
                    xmax = max(xmax, x)
    return xmin, xmax


# ------------------------------------------------------------------ binning
@njit(**_JIT)
def bin_rows(first_row, last_row, band_height, nbands):
    """Assign primitives to the bands their row ranges overlap, in submission order.
    Returns (offsets, ids): band b holds ids[offsets[b]:offsets[b + 1]]."""
    P = first_row.shape[0]
    offsets = np.zeros(nbands + 1, np.int64)
    for p in range(P):
        if last_row[p] >= first_row[p]:
            for b in range(first_row[p] // band_height, last_row[p] // band_height + 1):
                offsets[b + 1] += 1
    for b in range(nbands):
        offsets[b + 1] += offsets[b]
    at = offsets[:-1].copy()
    ids = np.empty(offsets[-1], np.int32)
    for p in range(P):
        if last_row[p] >= first_row[p]:
            for b in range(first_row[p] // band_height, last_row[p] // band_height + 1):
                ids[at[b]] = p
                at[b] += 1
    return offsets, ids


@njit(inline="always", **_JIT)
def _row_range(ymin, ymax, H):
    if not (ymin == ymin and ymax == ymax) or ymax <= 0.0 or ymin >= H:
        return np.int64(1), np.int64(0)
    r0 = max(np.int64(math.floor(max(ymin, -1.0))), 0)
    r1 = min(np.int64(math.ceil(min(ymax, H + 1.0))) - 1, np.int64(H) - 1)
    return r0, r1


def _bands(H):
    return (H + BAND_HEIGHT - 1) // BAND_HEIGHT


# ------------------------------------------------------------------ smooth lines
@njit(**_JIT)
def line_rows(win, segs, width, H):
    L = segs.shape[0]
    first = np.empty(L, np.int64)
    last = np.empty(L, np.int64)
    h = 0.5 * width
    for s in range(L):
        ya, yb = win[segs[s, 0], 1], win[segs[s, 1], 1]
        first[s], last[s] = _row_range(min(ya, yb) - h, max(ya, yb) + h, H)
    return first, last


@njit(**_JIT)
def smooth_line_band(band, offsets, ids, win, var, segs, flat, prov, width, colors,
                     colors32, depth, stencil, draw_bufs, fsi, fsf, stipple, tex_images,
                     tex_desc, tex_params):
    K = var.shape[1]
    H = colors32.shape[1]
    W = colors32.shape[2]
    row0 = max(band * BAND_HEIGHT, fsi[F.SCISSOR_Y0], 0)
    row1 = min(band * BAND_HEIGHT + BAND_HEIGHT, fsi[F.SCISSOR_Y1], H)
    xlo = max(fsi[F.SCISSOR_X0], 0)
    xhi = min(fsi[F.SCISSOR_X1], W)
    zspan = np.empty(W, np.uint32)
    rgba = np.empty((4, W), np.float32)
    vspan = np.empty((K, W), np.float32)
    tvals = np.empty(W, np.float64)
    wvals = np.empty(W, np.float64)
    mask = np.empty(W, np.uint8)
    cov = np.empty(W, np.float32)
    planes = np.zeros((K + 1, 3), np.float64)
    const_rgba = np.zeros(4, np.float32)
    cx = np.empty(4)
    cy = np.empty(4)
    ca = np.empty(K)               # per varying: a/w at the first end point, its change
    cd = np.empty(K)               # to the second (the segment's planes along t)
    half = 0.5 * width
    reach = half + 0.5                  # pixels with centres this far across get coverage
    watching = INS.watching_rows(fsi, row0, row1)
    fused = K == 4 and FR.coverage_path(fsi, draw_bufs.shape[0])
    over = fsi[F.SIMPLE_WRITE] == 0
    test = fsi[F.DEPTH_TEST] != 0
    dwrite = fsi[F.DEPTH_WRITE] != 0
    force_alpha = fsi[F.ALPHA_BITS] == 0
    for j in range(offsets[band], offsets[band + 1]):
        s = ids[j]
        if watching:
            INS.set_primitive(fsi, s)
        a, b = segs[s, 0], segs[s, 1]
        ax, ay, bx, by = win[a, 0], win[a, 1], win[b, 0], win[b, 1]
        dx = bx - ax
        dy = by - ay
        length = math.sqrt(dx * dx + dy * dy)
        if not (length > 0.0 and length < 1e30):
            continue
        inv_length = 1.0 / length
        ux, uy = dx / length, dy / length
        vx, vy = -uy, ux
        # the rectangle widened and lengthened by half a pixel: where coverage is > 0
        ex, ey = 0.5 * ux, 0.5 * uy
        cx[0], cy[0] = ax - ex + vx * reach, ay - ey + vy * reach
        cx[1], cy[1] = bx + ex + vx * reach, by + ey + vy * reach
        cx[2], cy[2] = bx + ex - vx * reach, by + ey - vy * reach
        cx[3], cy[3] = ax - ex - vx * reach, ay - ey - vy * reach
        ymin = min(cy[0], cy[1], cy[2], cy[3])
        ymax = max(cy[0], cy[1], cy[2], cy[3])
        ra = max(row0, np.int64(math.floor(ymin)))
        rb = min(row1 - 1, np.int64(math.ceil(ymax)) - 1)
        if rb < ra:
            continue
        za, zb = win[a, 2], win[b, 2]
        qa, qb = win[a, 3], win[b, 3]
        const = True
        if flat[s]:
            for c in range(4):
                const_rgba[c] = var[prov[s], c]
        else:
            for c in range(4):
                if var[a, c] != var[b, c]:
                    const = False
                const_rgba[c] = var[a, c]
        # planes of a/w along the segment (for the texture LOD): t = u.(p - a) / length
        gx = ux / length
        gy = uy / length
        for k in range(K):
            ca[k] = var[a, k] * qa
            cd[k] = var[b, k] * qb - ca[k]
            planes[k, 1] = cd[k] * gx
            planes[k, 2] = cd[k] * gy
        planes[K, 1] = (qb - qa) * gx
        planes[K, 2] = (qb - qa) * gy
        for y in range(ra, rb + 1):
            xmin, xmax = _slab_xrange(cx, cy, 4, float(y), float(y + 1))
            if not (xmin <= xmax):
                continue
            xl = max(xlo, np.int64(math.floor(xmin)))
            xr = min(xhi - 1, np.int64(math.ceil(xmax)) - 1)
            if xr < xl:
                continue
            n = xr - xl + 1
            # u along and v across the line at the centre of the span's first pixel
            U0 = ux * (xl + 0.5 - ax) + uy * (y + 0.5 - ay)
            V0 = vx * (xl + 0.5 - ax) + vy * (y + 0.5 - ay)
            if fused:
                fused_line_span(colors32[draw_bufs[0], y], depth[y], xl, n, U0, V0, ux, vx,
                                length, inv_length, half, za, zb, const, const_rgba, ca, cd,
                                qa, qb - qa, over, test, dwrite, force_alpha)
                continue
            live = 0
            for i in range(n):
                c, t, z = line_fragment(U0, V0, ux, vx, i, length, inv_length, half, za,
                                         zb)
                cov[i] = c
                mask[i] = 1 if c > 0.0 else 0
                live += mask[i]
                tvals[i] = t
                wvals[i] = 1.0 / (qa + t * (qb - qa))
                zspan[i] = z
            if live == 0:
                continue
            t0 = U0 / length
            for k in range(K):
                planes[k, 0] = ca[k] + t0 * cd[k]
            planes[K, 0] = qa + t0 * (qb - qa)
            for k in range(K):
                if const and k < 4:
                    continue
                pa, pd = ca[k], cd[k]
                if k < 4:
                    for i in range(n):
                        rgba[k, i] = (pa + tvals[i] * pd) * wvals[i]
                else:
                    for i in range(n):
                        vspan[k, i] = (pa + tvals[i] * pd) * wvals[i]
            FR.shade_span(y, xl, n, zspan, rgba, vspan, planes, mask, cov, True, const,
                          const_rgba, False, colors, colors32, depth, stencil, draw_bufs,
                          fsi, fsf, stipple, tex_images, tex_desc, tex_params)


@njit(cache=True, error_model="numpy", parallel=True)
def raster_smooth_lines(offsets, ids, win, var, segs, flat, prov, width, colors, colors32,
                        depth, stencil, draw_bufs, fsi, fsf, stipple, tex_images, tex_desc,
                        tex_params):
    for band in prange(offsets.shape[0] - 1):
        if offsets[band + 1] > offsets[band]:
            smooth_line_band(band, offsets, ids, win, var, segs, flat, prov, width, colors,
                             colors32, depth, stencil, draw_bufs, fsi, fsf, stipple,
                             tex_images, tex_desc, tex_params)


def draw_smooth_lines(target, win, var, segs, flat, prov, width, fsi, fsf, stipple,
                      tex_args):
    """Rasterize segments (window coordinates win, index pairs segs) as antialiased lines
    of the given width; flat: per segment, use the colour of vertex prov[s]."""
    if segs.shape[0] == 0:
        return
    colors, colors32, depth, stencil, draw_bufs = target
    H = colors32.shape[1]
    segs = np.ascontiguousarray(segs, np.int64)
    first, last = line_rows(win, segs, float(width), H)
    offsets, ids = bin_rows(first, last, BAND_HEIGHT, _bands(H))
    if ids.shape[0] == 0:
        return
    raster_smooth_lines(offsets, ids, win, var, segs, np.asarray(flat, np.bool_),
                        np.asarray(prov, np.int64), float(width), colors, colors32, depth,
                        stencil, draw_bufs, fsi, fsf, stipple, *tex_args)


# ------------------------------------------------------------------ smooth points
@njit(**_JIT)
def point_rows(win, pts, radius, H):
    P = pts.shape[0]
    first = np.empty(P, np.int64)
    last = np.empty(P, np.int64)
    for p in range(P):
        y = win[pts[p], 1]
        first[p], last[p] = _row_range(y - radius, y + radius, H)
    return first, last


@njit(**_JIT)
def smooth_point_band(band, offsets, ids, win, var, pts, size, zoffset, area_sampled,
                      colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple,
                      tex_images, tex_desc, tex_params):
    K = var.shape[1]
    H = colors32.shape[1]
    W = colors32.shape[2]
    row0 = max(band * BAND_HEIGHT, fsi[F.SCISSOR_Y0], 0)
    row1 = min(band * BAND_HEIGHT + BAND_HEIGHT, fsi[F.SCISSOR_Y1], H)
    xlo = max(fsi[F.SCISSOR_X0], 0)
    xhi = min(fsi[F.SCISSOR_X1], W)
    R = 0.5 * size if area_sampled else max(0.5 * size, 1.0)
    span = np.int64(math.ceil(2.0 * R)) + 2
    zspan = np.empty(span, np.uint32)
    rgba = np.empty((4, span), np.float32)
    vspan = np.empty((K, span), np.float32)
    mask = np.empty(span, np.uint8)
    cov = np.empty(span, np.float32)
    planes = np.zeros((K + 1, 3), np.float64)
    const_rgba = np.zeros(4, np.float32)
    watching = INS.watching_rows(fsi, row0, row1)
    for j in range(offsets[band], offsets[band + 1]):
        p = ids[j]
        if watching:
            INS.set_primitive(fsi, p)
        v = pts[p]
        x, y = win[v, 0], win[v, 1]
        ra = max(row0, np.int64(math.floor(y - R)))
        rb = min(row1 - 1, np.int64(math.ceil(y + R)) - 1)
        x0 = max(xlo, np.int64(math.floor(x - R)))
        x1 = min(xhi - 1, np.int64(math.ceil(x + R)) - 1)
        if rb < ra or x1 < x0:
            continue
        z24 = FR.stored_depth(win[v, 2] + zoffset)
        q = win[v, 3]
        for c in range(4):
            const_rgba[c] = var[v, c]
        for k in range(K):
            planes[k, 0] = var[v, k] * q
        planes[K, 0] = q
        for r in range(ra, rb + 1):
            n = x1 - x0 + 1
            live = 0
            ry0 = r - y
            for i in range(n):
                rx0 = x0 + i - x
                if area_sampled:
                    c = disc_area(rx0, rx0 + 1.0, ry0, ry0 + 1.0, R)
                else:
                    # the pixel centre in the disc; a centre on the circle belongs to the
                    # point when it lies below or to the left of the point's centre
                    cxp = rx0 + 0.5
                    cyp = ry0 + 0.5
                    d2 = cxp * cxp + cyp * cyp
                    inside = d2 < R * R or (d2 == R * R and (cyp < 0.0 or (cyp == 0.0 and cxp < 0.0)))
                    c = 1.0 if inside else 0.0
                cov[i] = c
                mask[i] = 1 if c > 0.0 else 0
                live += mask[i]
                zspan[i] = z24
                for k in range(4, K):
                    vspan[k, i] = var[v, k]
            if live:
                FR.shade_span(r, x0, n, zspan, rgba, vspan, planes, mask, cov, area_sampled,
                              True, const_rgba, False, colors, colors32, depth, stencil,
                              draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params)


@njit(cache=True, error_model="numpy", parallel=True)
def raster_smooth_points(offsets, ids, win, var, pts, size, zoffset, area_sampled, colors,
                         colors32, depth, stencil, draw_bufs, fsi, fsf, stipple, tex_images,
                         tex_desc, tex_params):
    for band in prange(offsets.shape[0] - 1):
        if offsets[band + 1] > offsets[band]:
            smooth_point_band(band, offsets, ids, win, var, pts, size, zoffset, area_sampled,
                              colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple,
                              tex_images, tex_desc, tex_params)


def draw_smooth_points(target, win, var, pts, size, zoffset, area_sampled, fsi, fsf, stipple,
                       tex_args):
    """Rasterize points as discs of diameter `size`: with area_sampled, coverage is the
    disc's area in each pixel; without, the pixels whose centre is in the disc of radius
    max(size / 2, 1), without coverage (as Mesa's llvmpipe draws smooth points)."""
    if pts.shape[0] == 0:
        return
    colors, colors32, depth, stencil, draw_bufs = target
    H = colors32.shape[1]
    pts = np.ascontiguousarray(pts, np.int64)
    radius = 0.5 * size if area_sampled else max(0.5 * size, 1.0)
    first, last = point_rows(win, pts, float(radius), H)
    offsets, ids = bin_rows(first, last, BAND_HEIGHT, _bands(H))
    if ids.shape[0] == 0:
        return
    raster_smooth_points(offsets, ids, win, var, pts, float(size), float(zoffset),
                         bool(area_sampled), colors, colors32, depth, stencil, draw_bufs,
                         fsi, fsf, stipple, *tex_args)


# ------------------------------------------------------------------ smooth polygons
@njit(**_JIT)
def triangle_rows(win, tris, H):
    T = tris.shape[0]
    first = np.empty(T, np.int64)
    last = np.empty(T, np.int64)
    for t in range(T):
        y0 = min(win[tris[t, 0], 1], win[tris[t, 1], 1], win[tris[t, 2], 1])
        y1 = max(win[tris[t, 0], 1], win[tris[t, 1], 1], win[tris[t, 2], 1])
        first[t], last[t] = _row_range(y0, y1, H)
    return first, last


@njit(**_JIT)
def smooth_triangle_band(band, offsets, ids, win, var, back, tris, tflags, tprov,
                         offset_factor, offset_units, colors, colors32, depth, stencil,
                         draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params):
    K = var.shape[1]
    H = colors32.shape[1]
    W = colors32.shape[2]
    row0 = max(band * BAND_HEIGHT, fsi[F.SCISSOR_Y0], 0)
    row1 = min(band * BAND_HEIGHT + BAND_HEIGHT, fsi[F.SCISSOR_Y1], H)
    xlo = max(fsi[F.SCISSOR_X0], 0)
    xhi = min(fsi[F.SCISSOR_X1], W)
    zspan = np.empty(W, np.uint32)
    rgba = np.empty((4, W), np.float32)
    vspan = np.empty((K, W), np.float32)
    mask = np.empty(W, np.uint8)
    cov = np.empty(W, np.float32)
    planes = np.zeros((K + 1, 3), np.float64)
    pgrad = np.zeros((K + 1, 2), np.float64)
    pbase = np.zeros(K + 1, np.float64)
    const_rgba = np.zeros(4, np.float32)
    clip = np.empty((3, 3), np.float64)
    en = np.empty((3, 3), np.float64)         # unit edge normals (outward) and offsets
    cx = np.empty(3)
    cy = np.empty(3)
    watching = INS.watching_rows(fsi, row0, row1)
    for j in range(offsets[band], offsets[band + 1]):
        t = ids[j]
        if watching:
            INS.set_primitive(fsi, t)
        i0, i1, i2 = tris[t, 0], tris[t, 1], tris[t, 2]
        x0, y0 = win[i0, 0], win[i0, 1]
        x1, y1 = win[i1, 0], win[i1, 1]
        x2, y2 = win[i2, 0], win[i2, 1]
        area2 = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if not (area2 != 0.0 and abs(area2) < 1e30):
            continue
        if area2 < 0.0:                 # counter-clockwise order
            i1, i2 = i2, i1
            x1, y1, x2, y2 = x2, y2, x1, y1
        cx[0], cy[0], cx[1], cy[1], cx[2], cy[2] = x0, y0, x1, y1, x2, y2
        # outward unit normals: the inside of edge A->B is n.(p - A) <= 0
        for e in range(3):
            ax, ay = cx[e], cy[e]
            bx, by = cx[(e + 1) % 3], cy[(e + 1) % 3]
            nx, ny = by - ay, -(bx - ax)
            ln = math.sqrt(nx * nx + ny * ny)
            en[e, 0] = nx / ln
            en[e, 1] = ny / ln
            en[e, 2] = en[e, 0] * ax + en[e, 1] * ay
        ymin = min(y0, y1, y2)
        ymax = max(y0, y1, y2)
        ra = max(row0, np.int64(math.floor(ymin)))
        rb = min(row1 - 1, np.int64(math.ceil(ymax)) - 1)
        if rb < ra:
            continue
        dx1, dy1 = x1 - x0, y1 - y0
        dx2, dy2 = x2 - x0, y2 - y0
        inv_det = 1.0 / (dx1 * dy2 - dx2 * dy1)
        z0 = win[i0, 2]
        zx, zy = RT.plane_gradient(z0, win[i1, 2], win[i2, 2], dx1, dy1, dx2, dy2,
                                   inv_det)
        if offset_factor != 0.0 or offset_units != 0.0:
            z0 += offset_factor * max(abs(zx), abs(zy)) + offset_units * DEPTH_UNIT
        q0, q1, q2 = win[i0, 3], win[i1, 3], win[i2, 3]
        qx, qy = RT.plane_gradient(q0, q1, q2, dx1, dy1, dx2, dy2, inv_det)
        flags = tflags[t]
        use_back = (flags & 1) != 0
        flat = (flags & 2) != 0
        RT.attribute_planes(var, back, i0, i1, i2, q0, q1, q2, dx1, dy1, dx2, dy2, inv_det,
                            use_back, 0, pbase, pgrad)
        const = RT.primitive_color(var, back, i0, i1, i2, tprov[t], flat, use_back, const_rgba)
        for y in range(ra, rb + 1):
            xmin, xmax = _slab_xrange(cx, cy, 3, float(y), float(y + 1))
            if not (xmin <= xmax):
                continue
            xl = max(xlo, np.int64(math.floor(xmin)))
            xr = min(xhi - 1, np.int64(math.ceil(xmax)) - 1)
            if xr < xl:
                continue
            n = xr - xl + 1
            live = 0
            for i in range(n):
                px = float(xl + i)
                py = float(y)
                outside = False
                crossing = 0
                last = 0
                for e in range(3):
                    # n.p - d over the pixel square ranges over [lo, hi]
                    nx, ny = en[e, 0], en[e, 1]
                    lo = nx * px + ny * py + min(0.0, nx) + min(0.0, ny) - en[e, 2]
                    if lo >= 0.0:
                        outside = True
                    elif lo + abs(nx) + abs(ny) > 0.0:
                        crossing += 1
                        last = e
                    clip[e, 0] = nx
                    clip[e, 1] = ny
                    clip[e, 2] = en[e, 2] - nx * px - ny * py
                if outside:
                    c = 0.0
                elif crossing == 0:
                    c = 1.0
                elif crossing == 1:
                    c = halfplane_area(clip[last, 0], clip[last, 1], clip[last, 2])
                else:
                    c = clipped_square_area(clip, 3)
                cov[i] = c
                mask[i] = 1 if c > 0.0 else 0
                live += mask[i]
            if live == 0:
                continue
            ex = xl + 0.5 - x0
            ey = y + 0.5 - y0
            zs = z0 + zx * ex + zy * ey
            for i in range(n):
                zspan[i] = FR.span_depth(zs, zx, i)
            qs = q0 + qx * ex + qy * ey
            RT.span_planes(planes, pbase, pgrad, ex, ey, qs, qx, qy)
            for k in range(K):
                if const and k < 4:
                    continue
                ps = planes[k, 0]
                pxk = pgrad[k, 0]
                if k < 4:
                    for i in range(n):
                        rgba[k, i] = min(1.0, max(0.0, (ps + pxk * i) / (qs + qx * i)))
                else:
                    for i in range(n):
                        vspan[k, i] = (ps + pxk * i) / (qs + qx * i)
            FR.shade_span(y, xl, n, zspan, rgba, vspan, planes, mask, cov, True, const,
                          const_rgba, True, colors, colors32, depth, stencil, draw_bufs, fsi,
                          fsf, stipple, tex_images, tex_desc, tex_params)


@njit(cache=True, error_model="numpy", parallel=True)
def raster_smooth_triangles(offsets, ids, win, var, back, tris, tflags, tprov, offset_factor,
                            offset_units, colors, colors32, depth, stencil, draw_bufs, fsi,
                            fsf, stipple, tex_images, tex_desc, tex_params):
    for band in prange(offsets.shape[0] - 1):
        if offsets[band + 1] > offsets[band]:
            smooth_triangle_band(band, offsets, ids, win, var, back, tris, tflags, tprov,
                                 offset_factor, offset_units, colors, colors32, depth,
                                 stencil, draw_bufs, fsi, fsf, stipple, tex_images, tex_desc,
                                 tex_params)


def draw_smooth_triangles(target, win, var, back, tris, tflags, tprov, offset, fsi, fsf,
                          stipple, tex_args):
    """Rasterize triangles with edge coverage (GL_POLYGON_SMOOTH); the arguments are those
    of raster.triangles.draw_triangles (tflags: 1 back-facing, 2 flat)."""
    if tris.shape[0] == 0:
        return
    colors, colors32, depth, stencil, draw_bufs = target
    H = colors32.shape[1]
    tris = np.ascontiguousarray(tris, np.int32)
    first, last = triangle_rows(win, tris, H)
    offsets, ids = bin_rows(first, last, BAND_HEIGHT, _bands(H))
    if ids.shape[0] == 0:
        return
    raster_smooth_triangles(offsets, ids, win, var, back, tris, np.asarray(tflags, np.int32),
                            np.asarray(tprov, np.int32), float(offset[0]), float(offset[1]),
                            colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple,
                            *tex_args)
