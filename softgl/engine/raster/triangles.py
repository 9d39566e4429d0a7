"""Polygon rasterization (§3.5.1): convex primitives by edge functions in sub-pixel fixed point.

A fragment is produced for each pixel whose centre lies inside the primitive.  Vertices are
snapped to 1/256 pixel (SUBPIXEL_BITS = 8, as llvmpipe does); the edge functions are then
exact integers, and a centre exactly on an edge belongs to the primitive when the edge is
a left edge or a bottom edge (the bottom-left rule Mesa uses for GL's lower-left origin),
so that primitives sharing an edge never both produce, nor both miss, a fragment on it.
For each row the covered columns follow from the edge functions by exact integer division,
kept incrementally from row to row (a quotient and a remainder per edge), so no pixel
outside is ever visited.

The primitives are triangles, or the convex quadrilaterals that line segments become
(raster/line_setup.py); attributes are planes through the first three vertices.  Every
varying a is carried as a/w and 1/w, both linear in window space, so the interpolation is
perspective-correct (§3.5.1, eq. 3.9); depth is linear in window space.

On several threads the rows are dealt out in bands of BAND_HEIGHT rows, band b to part
b % parts.  Every part reads all primitives in submission order and draws their rows in its
own bands, so each pixel is drawn by one thread, in order, and the image does not depend on
the number of threads.
"""
import numba
import numpy as np
from numba import njit, prange

from softgl.engine import blend as BL
from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F
from softgl.engine import fragment_tests as T
from softgl.engine import inspector as INS
from softgl.engine.framebuffer import DEPTH_BITS
from softgl.engine.parallel import PARALLEL_ITEMS

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
HALF = SUBPIXEL // 2
BAND_HEIGHT = 32                        # rows per band on several threads
SMALL_COLUMNS = 8                       # narrower bounding boxes: edge functions per pixel
DEPTH_UNIT = 1.0 / (1 << DEPTH_BITS)    # r of glPolygonOffset: the depth buffer's resolution

# per-primitive flags
BACK_FACING = 1       # use the back colours (two-sided lighting)
FLAT = 2              # flat shading: the colour of the provoking vertex everywhere
NOT_POLYGON = 4       # a line's parallelogram: polygon stipple does not apply

_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(**_JIT)
def snap(v):
    return np.int64(np.floor(v * SUBPIXEL + 0.5))


# Window coordinates as snapped integers, once per vertex (a vertex of a mesh is shared by
# about six triangles, and int32 pairs are a quarter of the float64 rows that every part
# would gather for every primitive).  Clipping keeps a vertex within its viewport, which is
# at most 16384 pixels wide, so a vertex further than COORD_LIMIT from the origin belongs
# only to primitives that miss the window; it and a NaN or infinite one become INVALID.
COORD_LIMIT = 1 << 22
INVALID = -(1 << 31)


def snap_vertices(win):
    """(n, 2) int32: each vertex's window x and y in 1/SUBPIXEL pixel, or INVALID."""
    if win.shape[0] >= PARALLEL_ITEMS:
        return _snap_vertices_parallel(win)
    return _snap_vertices(win)


@njit(inline="always", **_JIT)
def _snap_vertex(win, i, xy):
    x = win[i, 0]
    y = win[i, 1]
    if abs(x) < COORD_LIMIT and abs(y) < COORD_LIMIT:      # (False for NaN)
        xy[i, 0] = snap(x)
        xy[i, 1] = snap(y)
    else:
        xy[i, 0] = INVALID
        xy[i, 1] = INVALID


@njit(**_JIT)
def _snap_vertices(win):
    xy = np.empty((win.shape[0], 2), np.int32)
    for i in range(win.shape[0]):
        _snap_vertex(win, i, xy)
    return xy


@njit(cache=True, error_model="numpy", parallel=True)
def _snap_vertices_parallel(win):
    xy = np.empty((win.shape[0], 2), np.int32)
    for i in prange(win.shape[0]):
        _snap_vertex(win, i, xy)
    return xy


@njit(inline="always", **_JIT)
def plane_gradient(f0, f1, f2, dx1, dy1, dx2, dy2, inv_det):
    """Gradient (d/dx, d/dy) of the linear function through three values."""
    d1 = f1 - f0
    d2 = f2 - f0
    return (d1 * dy2 - d2 * dy1) * inv_det, (d2 * dx1 - d1 * dx2) * inv_det


@njit(inline="always", **_JIT)
def primitive_color(var, back, i0, i1, i2, pv, flat, use_back, const_rgba):
    """Fill const_rgba with the primitive's colour if it is one colour everywhere (flat
    shading: the provoking vertex pv's; smooth: when the three vertices agree) and say
    whether it is; use_back takes the back colours (two-sided lighting)."""
    nb = back.shape[1]
    const = True
    for c in range(4):
        if flat:
            const_rgba[c] = back[pv, c] if (use_back and c < nb) else var[pv, c]
        else:
            if use_back and c < nb:
                a0, a1, a2 = back[i0, c], back[i1, c], back[i2, c]
            else:
                a0, a1, a2 = var[i0, c], var[i1, c], var[i2, c]
            if a0 != a1 or a0 != a2:
                const = False
            const_rgba[c] = a0
    return const


@njit(inline="always", **_JIT)
def attribute_planes(var, back, i0, i1, i2, q0, q1, q2, dx1, dy1, dx2, dy2, inv_det,
                     use_back, first, pbase, pgrad):
    """Planes of a/w for the varyings k >= first: value at vertex i0 and gradient."""
    nb = back.shape[1]
    for k in range(first, var.shape[1]):
        if k < nb and use_back:
            a0, a1, a2 = back[i0, k], back[i1, k], back[i2, k]
        else:
            a0, a1, a2 = var[i0, k], var[i1, k], var[i2, k]
        p0 = a0 * q0
        pbase[k] = p0
        pgrad[k, 0], pgrad[k, 1] = plane_gradient(p0, a1 * q1, a2 * q2, dx1, dy1, dx2, dy2,
                                                  inv_det)


@njit(inline="always", **_JIT)
def span_planes(planes, pbase, pgrad, ex, ey, qs, qx, qy):
    """A span's planes for the fragment stage (texture LOD): per varying k of pbase / pgrad
    the value at the span's first pixel (offset ex, ey from the base vertex), d/dx and
    d/dy; then 1/w's (qs, qx, qy) in the last row."""
    K = planes.shape[0] - 1
    for k in range(K):
        planes[k, 0] = pbase[k] + pgrad[k, 0] * ex + pgrad[k, 1] * ey
        planes[k, 1] = pgrad[k, 0]
        planes[k, 2] = pgrad[k, 1]
    planes[K, 0] = qs
    planes[K, 1] = qx
    planes[K, 2] = qy


@njit(inline="always", **_JIT)
def _floor_div(n, d):
    """floor(n / d) and the remainder for d > 0, by a float division corrected to be exact
    (an integer division costs several times more, and setup runs once per primitive)."""
    q = np.int64(np.floor(np.float64(n) / np.float64(d)))
    r = n - q * d
    if r < 0:
        q -= 1
        r += d
    elif r >= d:
        q += 1
        r -= d
    return q, r


@njit(**_JIT)
def raster_part(part, parts, band_height, win, xy, var, back, prims, tflags, tprov,
                offset_factor, offset_units, colors, colors32, depth, stencil, draw_bufs,
                fsi, fsf, stipple, tex_images, tex_desc, tex_params):
    """Rasterize, in order, every primitive's rows that lie in this part's bands: the
    bands are band_height rows high, and band b belongs to part b % parts.  Each part
    reads every primitive, and every pixel is drawn by one part in submission order.
    (Passing over a primitive not its own costs a part about 10 ns; sorting the
    primitives into bands beforehand cost more: 1M triangles, 9 ms on 2 threads, plus
    the reads through the lists.)"""
    K = var.shape[1]
    W = colors32.shape[2]
    NV = prims.shape[1]
    sx0, sy0, sx1, sy1 = fsi[F.SCISSOR_X0], fsi[F.SCISSOR_Y0], fsi[F.SCISSOR_X1], fsi[F.SCISSOR_Y1]
    H = colors32.shape[1]
    ylo = max(sy0, 0)
    yhi = min(sy1, H) - 1
    xlo = max(sx0, 0)
    xhi = min(sx1, W) - 1
    P = prims.shape[0]
    if yhi < ylo or xhi < xlo:
        return
    # the band of each row, and the first band from band b on that is this part's
    nbands = (H + band_height - 1) // band_height
    band_of = np.empty(H, np.int32)
    for r in range(H):
        band_of[r] = r // band_height
    own_from = np.empty(nbands, np.int32)
    for b in range(nbands):
        own_from[b] = b + (part - b % parts) % parts
    zspan = np.empty(W, np.uint32)
    rgba = np.empty((4, W), np.float32)
    vspan = np.empty((K, W), np.float32)
    mask = np.empty(W, np.uint8)
    cov = np.ones(W, np.float32)
    wspan = np.empty(W, np.float64)
    planes = np.zeros((K + 1, 3), np.float64)      # a/w planes of the varyings, then 1/w
    pgrad = np.zeros((K + 1, 2), np.float64)
    pbase = np.zeros(K + 1, np.float64)
    const_rgba = np.zeros(4, np.float32)
    cs = np.zeros(max(K, 5), np.float64)    # fused paths: colour (and fog) planes at a span start
    # the per-fragment state the fast paths read, fixed for the draw
    depth_test = fsi[F.DEPTH_TEST] != 0
    depth_func = fsi[F.DEPTH_FUNC]
    depth_write = fsi[F.DEPTH_WRITE] != 0
    write_color = fsi[F.ANY_COLOR_WRITE] != 0
    force_alpha = fsi[F.ALPHA_BITS] == 0
    nbuf = draw_bufs.shape[0]
    polygon_fused = FR.constant_path(fsi, True)
    line_fused = FR.constant_path(fsi, False)
    # fog and blending fused too (fog_blend_path): the varyings are the colour and the fog
    # coordinate (slot 4) only
    fog_on = fsi[F.FOG] != 0
    blend_k = 4 + (1 if fog_on else 0)
    blend_varyings = K == blend_k and (not fog_on or fsi[F.FOG_SLOT] == 4)
    polygon_blend = blend_varyings and FR.fog_blend_path(fsi, nbuf, True)
    line_blend = blend_varyings and FR.fog_blend_path(fsi, nbuf, False)
    over = BL.is_over_blend(fsi)
    alpha_ones = np.uint32(0xFF000000) if force_alpha else np.uint32(0)
    pass_all, keep_depth = FR.depth_masks(depth_test, depth_write)
    fog = FR.fog_terms(fsi, fsf)
    X = np.empty(4, np.int64)
    Y = np.empty(4, np.int64)
    vi = np.empty(4, np.int64)
    # per edge: kind (1 left bound, -1 right bound, 0 horizontal), quotient, remainder,
    # divisor, quotient and remainder steps per row; horizontal: value and its step
    ekind = np.empty(4, np.int64)
    eq = np.empty(4, np.int64)
    er = np.empty(4, np.int64)
    ed = np.empty(4, np.int64)
    esq = np.empty(4, np.int64)
    esr = np.empty(4, np.int64)
    ecol = np.empty(4, np.int64)            # small primitives: an edge function's step per column
    need_planes = fsi[F.TEXTURE_UNITS_ON] != 0 or fsi[F.BUMP_MAP] != 0
    # the inspector's pixel is in one of this part's bands
    watching = INS.watching_rows(fsi, 0, H) and \
        band_of[INS.watched_row(fsi)] % parts == part
    for t in range(P):
        # the rows first: most primitives are rejected here, by a part not theirs
        for e in range(NV):
            vi[e] = prims[t, e]
            Y[e] = xy[vi[e], 1]
        ymin = Y[0]
        ymax = Y[0]
        for e in range(1, NV):
            ymin = min(ymin, Y[e])
            ymax = max(ymax, Y[e])
        if ymin == INVALID:             # (an INVALID vertex has the smallest y)
            continue
        ra = max(ylo, -((HALF - ymin) >> SUBPIXEL_BITS))    # ceil((ymin - HALF) / SUBPIXEL)
        rb = min(yhi, (ymax - HALF) >> SUBPIXEL_BITS)
        if rb < ra:
            continue                    # no row of pixel centres
        b1 = band_of[rb]
        bf = own_from[band_of[ra]]
        if bf > b1:
            continue                    # none in this part's bands
        for e in range(NV):
            X[e] = xy[vi[e], 0]
        xmin = X[0]
        xmax = X[0]
        for e in range(1, NV):
            xmin = min(xmin, X[e])
            xmax = max(xmax, X[e])
        ca = max(xlo, -((HALF - xmin) >> SUBPIXEL_BITS))     # columns of the pixel centres
        cb = min(xhi, (xmax - HALF) >> SUBPIXEL_BITS)
        if cb < ca:
            continue
        area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0])
        if area2 == 0:
            if NV == 3:
                continue                 # zero area: no fragments (§3.5.1)
            area2 = (X[2] - X[0]) * (Y[3] - Y[0]) - (X[3] - X[0]) * (Y[2] - Y[0])
            if area2 == 0:
                continue
        if area2 < 0:                    # make the vertex order counter-clockwise
            for e in range(NV // 2):
                a, b = e + 1, NV - 1 - e
                if a < b:
                    vi[a], vi[b] = vi[b], vi[a]
                    X[a], X[b] = X[b], X[a]
                    Y[a], Y[b] = Y[b], Y[a]
        if watching:
            INS.set_primitive(fsi, t)
        ready = False
        # this part's bands of the primitive's rows, each from its first row (mostly one)
        band = bf
        while band <= b1:               # (a while: a range with a step costs a division)
            row_a = max(ra, band * band_height)
            row_b = min(rb, band * band_height + band_height - 1)
            band += parts
            # edge functions E = A X + B Y + C, positive inside.  A centre on the edge (E = 0)
            # counts for a left or bottom edge (bias 0), not for a right or top one (bias 1).
            # For row y the condition E(256 x + 128, Yc) >= bias is x >= / <= floor(N / d)
            # with N changing by 256 B from row to row.  A primitive only a few columns wide
            # (most of a fine mesh) instead tests E - bias >= 0 at each centre of its bounding
            # box: the same condition, without the divisions of the set-up.
            Yc0 = row_a * SUBPIXEL + HALF
            small = cb - ca < SMALL_COLUMNS
            Xc0 = ca * SUBPIXEL + HALF
            for e in range(NV):
                a = e
                b = e + 1 if e + 1 < NV else 0
                A = Y[a] - Y[b]
                B = X[b] - X[a]
                C = X[a] * Y[b] - X[b] * Y[a]
                k = 0 if (A > 0 or (A == 0 and B > 0)) else 1
                if small:
                    eq[e] = A * Xc0 + B * Yc0 + C - k    # at the centre of (ca, ra)
                    esq[e] = B * SUBPIXEL
                    ecol[e] = A * SUBPIXEL
                    continue
                if A == 0:
                    ekind[e] = 0
                    eq[e] = B * Yc0 + C - k          # inside while >= 0
                    esq[e] = B * SUBPIXEL
                    er[e] = 0                        # (no remainder: it never carries)
                    esr[e] = 0
                    ed[e] = 1
                    continue
                # N = D + HALF A - k, D = B Yc + C: left bound x >= -floor(-N' ...), see below
                N = B * Yc0 + C + HALF * A - k
                d = SUBPIXEL * A if A > 0 else -SUBPIXEL * A
                if A > 0:
                    ekind[e] = 1                     # x >= ceil(-N / d) = -floor(N / d)
                else:
                    ekind[e] = -1                    # x <= floor(N / d)
                q, r = _floor_div(N, d)
                eq[e] = q
                er[e] = r
                ed[e] = d
                sq, sr = _floor_div(B * SUBPIXEL, d)
                esq[e] = sq
                esr[e] = sr
            if NV == 3:
                # a fourth edge that every centre is inside: the row loops then run over four
                # edges, a count LLVM knows (unrolled), for triangles and quadrilaterals alike
                ekind[3] = 0
                eq[3] = 0
                er[3] = 0
                esr[3] = 0
                ed[3] = 1
                esq[3] = 0
                ecol[3] = 0
            for y in range(row_a, row_b + 1):
                empty = False
                if small:
                    # the first and last column whose centre is inside (a convex primitive's
                    # centres in a row are contiguous)
                    xl = cb + 1
                    xr = ca - 1
                    for x in range(ca, cb + 1):
                        inside = True
                        for e in range(4):
                            inside = inside & (eq[e] + ecol[e] * (x - ca) >= 0)
                        xl = min(xl, x) if inside else xl
                        xr = x if inside else xr
                    for e in range(4):
                        eq[e] += esq[e]
                else:
                    xl = xlo
                    xr = xhi
                    # (selects rather than branches: which way they go changes from edge to edge
                    # and row to row, and mispredicted branches cost more than the arithmetic)
                    for e in range(4):
                        kind = ekind[e]
                        v = eq[e]
                        xl = max(xl, -v) if kind == 1 else xl
                        xr = min(xr, v) if kind == -1 else xr
                        empty = empty | ((kind == 0) & (v < 0))
                    # step every edge to the next row: quotient and remainder, the carry
                    # branch-free
                    for e in range(4):
                        r = er[e] + esr[e]
                        carry = r >= ed[e]
                        eq[e] += esq[e] + (1 if carry else 0)
                        er[e] = r - (ed[e] if carry else 0)
                if empty or xr < xl:
                    continue
                if not ready:
                    # the attribute planes, set up at the first span (many triangles have none)
                    ready = True
                    # attribute planes, relative to vertex 0
                    i0, i1, i2 = vi[0], vi[1], vi[2]
                    fx0 = X[0] / SUBPIXEL
                    fy0 = Y[0] / SUBPIXEL
                    dx1 = (X[1] - X[0]) / SUBPIXEL
                    dy1 = (Y[1] - Y[0]) / SUBPIXEL
                    dx2 = (X[2] - X[0]) / SUBPIXEL
                    dy2 = (Y[2] - Y[0]) / SUBPIXEL
                    det = dx1 * dy2 - dx2 * dy1
                    if det == 0.0:          # a quad whose first three are collinear
                        i2 = vi[3]
                        dx2 = (X[3] - X[0]) / SUBPIXEL
                        dy2 = (Y[3] - Y[0]) / SUBPIXEL
                        det = dx1 * dy2 - dx2 * dy1
                    inv_det = 1.0 / det
                    z0 = win[i0, 2]
                    zx, zy = plane_gradient(z0, win[i1, 2], win[i2, 2], dx1, dy1, dx2, dy2,
                                            inv_det)
                    if offset_factor != 0.0 or offset_units != 0.0:
                        z0 += offset_factor * max(abs(zx), abs(zy)) + offset_units * DEPTH_UNIT
                    q0, q1, q2 = win[i0, 3], win[i1, 3], win[i2, 3]
                    qx, qy = plane_gradient(q0, q1, q2, dx1, dy1, dx2, dy2, inv_det)
                    affine = q0 == q1 and q0 == q2                 # 1/w constant (orthographic)
                    inv_q0 = 1.0 / q0 if q0 != 0.0 else 0.0
                    flags = tflags[t]
                    use_back = (flags & BACK_FACING) != 0
                    is_polygon = (flags & NOT_POLYGON) == 0
                    # constant colour: flat shading, or all three vertices alike
                    const = primitive_color(var, back, i0, i1, i2, tprov[t], (flags & FLAT) != 0,
                                            use_back, const_rgba)
                    # (a constant colour needs no planes)
                    attribute_planes(var, back, i0, i1, i2, q0, q1, q2, dx1, dy1, dx2, dy2, inv_det,
                                     use_back, 4 if const else 0, pbase, pgrad)
                    # a fused span will do
                    only_depth = K == 4 and (polygon_fused if is_polygon else line_fused)
                    fast = const and only_depth
                    smooth_fast = only_depth and not const
                    fog_blend = not only_depth and (polygon_blend if is_polygon else line_blend)
                    packed = FR.pack_constant(const_rgba[0], const_rgba[1], const_rgba[2],
                                              const_rgba[3], force_alpha)
                    # a flat colour under a fog coordinate constant along each span (no fog, or
                    # fog constant in x) is one colour per span; constant over the primitive
                    # too (no fog, or a face parallel to the screen), it is shaded once, here
                    row_uniform = (fog_blend and const and affine
                                   and (not fog_on or pgrad[4, 0] == 0.0))
                    uniform = row_uniform and (not fog_on or pgrad[4, 1] == 0.0)
                    if uniform:
                        packed, fd_over, k_rb, k_ga = FR.one_color_terms(
                            const_rgba[0], const_rgba[1], const_rgba[2], const_rgba[3],
                            pbase[4] if fog_on else 0.0, inv_q0, fog, force_alpha)
                n = xr - xl + 1
                # values at the centre of the span's first pixel
                ex = xl + 0.5 - fx0
                ey = y + 0.5 - fy0
                zs = z0 + zx * ex + zy * ey
                if fast:
                    FR.shade_constant_span(y, xl, n, zs, zx, packed, colors32, depth,
                                           draw_bufs, fsi)
                    continue
                qs = q0 + qx * ex + qy * ey
                if smooth_fast:
                    # shade_span for a smooth span under constant_path, its loop written out here:
                    # a span is often a pixel or two, and an inlined call that takes arrays costs
                    # reference-count updates per array, which would cost more than the pixels
                    for k in range(4):
                        cs[k] = pbase[k] + pgrad[k, 0] * ex + pgrad[k, 1] * ey
                    o = np.uintp(xl)
                    if n == 1 and not depth_test and write_color:
                        # one pixel (each row of a steep thin line): the vectorised loop's
                        # checks and set-up cost more than the pixel
                        w = inv_q0 if affine else 1.0 / qs
                        p = FR.smooth_pixel(cs[0], cs[1], cs[2], cs[3], w, force_alpha)
                        for k in range(nbuf):
                            colors32[draw_bufs[k], y, o] = p
                        continue
                    for i in range(n):
                        j = o + np.uintp(i)
                        if depth_test:
                            z = FR.span_depth(zs, zx, i)
                            if not T.compare(depth_func, z, depth[y, j]):
                                continue
                            if depth_write:
                                depth[y, j] = z
                        if write_color:
                            w = inv_q0 if affine else 1.0 / (qs + qx * i)
                            p = FR.smooth_pixel(cs[0] + pgrad[0, 0] * i, cs[1] + pgrad[1, 0] * i,
                                                cs[2] + pgrad[2, 0] * i, cs[3] + pgrad[3, 0] * i,
                                                w, force_alpha)
                            for k in range(nbuf):
                                colors32[draw_bufs[k], y, j] = p
                    continue
                if fog_blend:
                    # shade_span under fog_blend_path, fused in one loop that LLVM vectorises
                    # (value functions only; unconditional stores; the index through int32; the
                    # colour loaded before the depth is stored: loaded after, LLVM made the
                    # colour store a masked one, very slow here: 1.05 -> 0.41 ns per pixel)
                    if row_uniform and not uniform:
                        # this span's one colour
                        packed, fd_over, k_rb, k_ga = FR.one_color_terms(
                            const_rgba[0], const_rgba[1], const_rgba[2], const_rgba[3],
                            pbase[4] + pgrad[4, 0] * ex + pgrad[4, 1] * ey, inv_q0, fog,
                            force_alpha)
                    if row_uniform and not over:
                        # one colour written: the flat fill's span
                        FR.shade_constant_span(y, xl, n, zs, zx, packed, colors32, depth,
                                               draw_bufs, fsi)
                        continue
                    o = np.uintp(xl)
                    b0 = draw_bufs[0]
                    if row_uniform:
                        # one colour blended over: the source terms are constants
                        # (BL.over_constant); two loops, since LLVM does not take the test on
                        # zx out of one
                        if zx == 0.0:
                            # and one depth (a face parallel to the screen): converted once,
                            # since its conversion per pixel costs more than the blend
                            z = FR.span_depth(zs, 0.0, 0.0)
                            if pass_all == 0 and alpha_ones == 0:
                                # the depth test on, alpha stored (the usual case) as a loop of
                                # its own: with those two as constants it is 2 of 23 vector
                                # instructions shorter per 8 pixels (0.30 -> 0.27 ns per pixel)
                                for i in range(n):
                                    j = o + np.uintp(i)
                                    d = colors32[b0, y, j]
                                    p, depth[y, j] = FR.over_constant_fragment(
                                        d, z, depth[y, j], np.uint32(0), keep_depth, fd_over, k_rb,
                                        k_ga, np.uint32(0))
                                    colors32[b0, y, j] = p
                                continue
                            for i in range(n):
                                j = o + np.uintp(i)
                                d = colors32[b0, y, j]
                                p, depth[y, j] = FR.over_constant_fragment(
                                    d, z, depth[y, j], pass_all, keep_depth, fd_over, k_rb, k_ga,
                                    alpha_ones)
                                colors32[b0, y, j] = p
                            continue
                        for i in range(n):
                            j = o + np.uintp(i)
                            z = FR.span_depth(zs, zx, np.float64(np.int32(i)))
                            d = colors32[b0, y, j]
                            p, depth[y, j] = FR.over_constant_fragment(
                                d, z, depth[y, j], pass_all, keep_depth, fd_over, k_rb, k_ga,
                                alpha_ones)
                            colors32[b0, y, j] = p
                        continue
                    for k in range(blend_k):
                        cs[k] = pbase[k] + pgrad[k, 0] * ex + pgrad[k, 1] * ey
                    c0, c1, c2, c3 = cs[0], cs[1], cs[2], cs[3]
                    d0, d1, d2, d3 = pgrad[0, 0], pgrad[1, 0], pgrad[2, 0], pgrad[3, 0]
                    f0 = cs[4] if fog_on else 0.0
                    fd = pgrad[4, 0] if fog_on else 0.0
                    kr, kg, kb, ka = const_rgba[0], const_rgba[1], const_rgba[2], const_rgba[3]
                    for i in range(n):
                        j = o + np.uintp(i)
                        fi = np.float64(np.int32(i))
                        w = inv_q0 if affine else 1.0 / (qs + qx * fi)
                        sr, sg, sb, sa = FR.shaded_color(const, kr, kg, kb, ka, c0 + d0 * fi,
                                                         c1 + d1 * fi, c2 + d2 * fi, c3 + d3 * fi,
                                                         f0 + fd * fi, w, fog)
                        z = FR.span_depth(zs, zx, fi)
                        d = colors32[b0, y, j]
                        live, depth[y, j] = FR.fused_depth(z, depth[y, j], pass_all, keep_depth)
                        colors32[b0, y, j] = FR.fused_fragment(d, sr, sg, sb, sa, live, over,
                                                               force_alpha)
                    continue
                for i in range(n):           # int32 conversions vectorise (see fragment.py)
                    zspan[i] = FR.span_depth(zs, zx, np.float64(np.int32(i)))
                    mask[i] = 1
                if need_planes:
                    span_planes(planes, pbase, pgrad, ex, ey, qs, qx, qy)
                # perspective correction: one division per pixel, or none when 1/w is constant
                if affine:
                    for i in range(n):
                        wspan[i] = inv_q0
                else:
                    for i in range(n):
                        wspan[i] = 1.0 / (qs + qx * np.float64(np.int32(i)))
                for k in range(K):
                    if const and k < 4:
                        continue
                    ps = pbase[k] + pgrad[k, 0] * ex + pgrad[k, 1] * ey
                    pxk = pgrad[k, 0]
                    if k < 4:
                        for i in range(n):
                            rgba[k, i] = (ps + pxk * np.float64(np.int32(i))) * wspan[i]
                    else:
                        for i in range(n):
                            vspan[k, i] = (ps + pxk * np.float64(np.int32(i))) * wspan[i]
                FR.shade_span(y, xl, n, zspan, rgba, vspan, planes, mask, cov, False, const,
                              const_rgba, is_polygon, colors, colors32, depth, stencil,
                              draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params)


@njit(cache=True, error_model="numpy", parallel=True)
def raster_triangles(parts, band_height, win, xy, var, back, prims, tflags, tprov,
                     offset_factor, offset_units, colors, colors32, depth, stencil,
                     draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params):
    """The parts in parallel; each part's primitives in order."""
    for part in prange(parts):
        raster_part(part, parts, band_height, win, xy, var, back, prims, tflags, tprov,
                    offset_factor, offset_units, colors, colors32, depth, stencil,
                    draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params)


def band_height(height, parts):
    """Rows per band for parts threads: one band for one, else bands of BAND_HEIGHT rows
    dealt out in turn (a primitive in two bands is set up in each, so they are not too
    low; many per part, so that the parts share the work evenly)."""
    return height if parts == 1 else BAND_HEIGHT


def draw_triangles(target, win, var, back, prims, tflags, tprov, offset, fsi, fsf, stipple,
                   tex_args):
    """Rasterize triangles (prims (T, 3)) or convex quadrilaterals (prims (T, 4)) given in
    window coordinates into the target framebuffer arrays.

    target: (colors, colors32, depth, stencil, draw_bufs); offset: (factor, units)."""
    if prims.shape[0] == 0:
        return
    colors, colors32, depth, stencil, draw_bufs = target
    H = colors32.shape[1]
    parts = max(1, min(numba.get_num_threads(), (H + BAND_HEIGHT - 1) // BAND_HEIGHT))
    args = (band_height(H, parts), win, snap_vertices(win), var, back, prims, tflags, tprov,
            float(offset[0]), float(offset[1]), colors, colors32, depth, stencil, draw_bufs,
            fsi, fsf, stipple) + tuple(tex_args)
    if parts == 1:
        raster_part(0, 1, *args)        # (one thread: no parallel region)
    else:
        raster_triangles(parts, *args)
