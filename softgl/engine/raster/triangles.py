"""Polygon rasterization (§3.5.1): triangles by edge functions in sub-pixel fixed point.

A fragment is produced for each pixel whose centre lies inside the triangle.  Vertices are
snapped to 1/256 pixel (SUBPIXEL_BITS = 8, as llvmpipe does); the three edge functions are
then exact integers, and a centre exactly on an edge belongs to the triangle when the edge
is a left edge or a bottom edge (the bottom-left rule Mesa uses for GL's lower-left
origin), so that triangles sharing an edge never
both produce, nor both miss, a fragment on it.  For each row the covered columns follow
from the edge functions by exact integer division, so no pixel outside is ever visited.

Attributes are interpolated perspective-correctly (§3.5.1, eq. 3.9): every varying a is
carried as a/w and 1/w, both linear in window space; depth is linear in window space.

The work is split into horizontal bands of rows; each band is rasterized by one thread
with the triangles overlapping it in submission order, so the image does not depend on
the number of threads.
"""
import numpy as np
from numba import njit, prange

from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F
from softgl.engine.framebuffer import DEPTH_MAX

SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
HALF = SUBPIXEL // 2
BAND_HEIGHT = 16
DEPTH_UNIT = 1.0 / (1 << 24)            # r of glPolygonOffset: the depth buffer's resolution

# per-triangle flags
BACK_FACING = 1       # use the back colours (two-sided lighting)
FLAT = 2              # flat shading: the colour of the provoking vertex everywhere
NOT_POLYGON = 4       # a line's parallelogram: polygon stipple does not apply


@njit(cache=True, error_model="numpy", nogil=True)
def snap(v):
    return np.int64(np.floor(v * SUBPIXEL + 0.5))


@njit(cache=True, error_model="numpy", nogil=True)
def bin_rows(win, tris, band_height, nbands, xlo, ylo, xhi, yhi):
    """Assign triangles to the bands of rows their bounding boxes overlap, in order.

    Returns (offsets, ids): band b holds ids[offsets[b]:offsets[b + 1]]."""
    T = tris.shape[0]
    first = np.empty(T, np.int64)
    last = np.empty(T, np.int64)
    counts = np.zeros(nbands + 1, np.int64)
    for t in range(T):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        y0 = min(win[a, 1], win[b, 1], win[c, 1])
        y1 = max(win[a, 1], win[b, 1], win[c, 1])
        x0 = min(win[a, 0], win[b, 0], win[c, 0])
        x1 = max(win[a, 0], win[b, 0], win[c, 0])
        r0 = max(np.int64(np.floor(y0 - 0.5)), ylo)
        r1 = min(np.int64(np.ceil(y1 - 0.5)), yhi - 1)
        if r1 < r0 or x1 < xlo or x0 > xhi or not (y0 == y0 and x0 == x0):
            first[t] = 1
            last[t] = 0
            continue
        first[t] = r0 // band_height
        last[t] = min(r1 // band_height, nbands - 1)
        for bnd in range(first[t], last[t] + 1):
            counts[bnd + 1] += 1
    offsets = np.cumsum(counts)
    fill = offsets[:-1].copy()
    ids = np.empty(offsets[-1], np.int32)
    for t in range(T):
        for bnd in range(first[t], last[t] + 1):
            ids[fill[bnd]] = t
            fill[bnd] += 1
    return offsets, ids


@njit(cache=True, error_model="numpy", nogil=True)
def _plane(f0, f1, f2, dx1, dy1, dx2, dy2, inv_det):
    """Gradient (d/dx, d/dy) of the linear function through three values."""
    d1 = f1 - f0
    d2 = f2 - f0
    return (d1 * dy2 - d2 * dy1) * inv_det, (d2 * dx1 - d1 * dx2) * inv_det


@njit(cache=True, error_model="numpy", nogil=True)
def raster_band(band, band_height, offsets, ids, win, var, back, tris, tflags, tprov,
                offset_factor, offset_units, colors, colors32, depth, stencil, draw_bufs,
                fsi, fsf, stipple, tex_images, tex_desc, tex_params):
    """Rasterize every triangle of one band of rows, in order."""
    K = var.shape[1]
    W = colors32.shape[2]
    sx0, sy0, sx1, sy1 = fsi[F.SCISSOR_X0], fsi[F.SCISSOR_Y0], fsi[F.SCISSOR_X1], fsi[F.SCISSOR_Y1]
    row0 = max(band * band_height, sy0)
    row1 = min(band * band_height + band_height, sy1)       # exclusive
    zspan = np.empty(W, np.uint32)
    rgba = np.empty((4, W), np.float32)
    vspan = np.empty((K, W), np.float32)
    mask = np.empty(W, np.uint8)
    cov = np.ones(W, np.float32)
    planes = np.zeros((K + 1, 3), np.float64)      # a/w planes of the varyings, then 1/w
    pgrad = np.zeros((K + 1, 2), np.float64)
    pbase = np.zeros(K + 1, np.float64)
    const_rgba = np.zeros(4, np.float32)
    nb = back.shape[1]
    for j in range(offsets[band], offsets[band + 1]):
        t = ids[j]
        i0, i1, i2 = tris[t, 0], tris[t, 1], tris[t, 2]
        X0, Y0 = snap(win[i0, 0]), snap(win[i0, 1])
        X1, Y1 = snap(win[i1, 0]), snap(win[i1, 1])
        X2, Y2 = snap(win[i2, 0]), snap(win[i2, 1])
        area2 = (X1 - X0) * (Y2 - Y0) - (X2 - X0) * (Y1 - Y0)
        if area2 == 0:
            continue                     # zero area: no fragments (§3.5.1)
        if area2 < 0:                    # make the vertex order counter-clockwise
            i1, i2 = i2, i1
            X1, Y1, X2, Y2 = X2, Y2, X1, Y1
        # edge functions E = A X + B Y + C, positive inside; bias 1 excludes a centre on a
        # right or top edge, bias 0 keeps it on a left or bottom edge (Mesa's convention
        # for GL's lower-left origin)
        A0, B0 = Y0 - Y1, X1 - X0
        A1, B1 = Y1 - Y2, X2 - X1
        A2, B2 = Y2 - Y0, X0 - X2
        C0 = X0 * Y1 - X1 * Y0
        C1 = X1 * Y2 - X2 * Y1
        C2 = X2 * Y0 - X0 * Y2
        k0 = 0 if (A0 > 0 or (A0 == 0 and B0 > 0)) else 1
        k1 = 0 if (A1 > 0 or (A1 == 0 and B1 > 0)) else 1
        k2 = 0 if (A2 > 0 or (A2 == 0 and B2 > 0)) else 1
        ymin = min(Y0, Y1, Y2)
        ymax = max(Y0, Y1, Y2)
        ra = max(row0, -((HALF - ymin) // SUBPIXEL))        # ceil((ymin - HALF) / SUBPIXEL)
        rb = min(row1 - 1, (ymax - HALF) // SUBPIXEL)
        if rb < ra:
            continue
        # attribute planes, relative to vertex 0
        fx0 = X0 / SUBPIXEL
        fy0 = Y0 / SUBPIXEL
        dx1 = (X1 - X0) / SUBPIXEL
        dy1 = (Y1 - Y0) / SUBPIXEL
        dx2 = (X2 - X0) / SUBPIXEL
        dy2 = (Y2 - Y0) / SUBPIXEL
        inv_det = 1.0 / (dx1 * dy2 - dx2 * dy1)
        z0 = win[i0, 2]
        zx, zy = _plane(z0, win[i1, 2], win[i2, 2], dx1, dy1, dx2, dy2, inv_det)
        if offset_factor != 0.0 or offset_units != 0.0:
            z0 += offset_factor * max(abs(zx), abs(zy)) + offset_units * DEPTH_UNIT
        q0, q1, q2 = win[i0, 3], win[i1, 3], win[i2, 3]
        qx, qy = _plane(q0, q1, q2, dx1, dy1, dx2, dy2, inv_det)
        pgrad[K, 0] = qx
        pgrad[K, 1] = qy
        flags = tflags[t]
        use_back = (flags & BACK_FACING) != 0
        flat = (flags & FLAT) != 0
        for k in range(K):
            if k < nb and use_back:
                a0, a1, a2 = back[i0, k], back[i1, k], back[i2, k]
            else:
                a0, a1, a2 = var[i0, k], var[i1, k], var[i2, k]
            p0 = a0 * q0
            pbase[k] = p0
            pgrad[k, 0], pgrad[k, 1] = _plane(p0, a1 * q1, a2 * q2, dx1, dy1, dx2, dy2, inv_det)
        # constant colour: flat shading, or all three vertices alike
        pv = tprov[t]
        if flat:
            const = True
            for c in range(4):
                const_rgba[c] = back[pv, c] if (use_back and c < nb) else var[pv, c]
        else:
            const = True
            for c in range(4):
                if use_back and c < nb:
                    a0, a1, a2 = back[i0, c], back[i1, c], back[i2, c]
                else:
                    a0, a1, a2 = var[i0, c], var[i1, c], var[i2, c]
                if a0 != a1 or a0 != a2:
                    const = False
                const_rgba[c] = a0
        for y in range(ra, rb + 1):
            Yc = y * SUBPIXEL + HALF
            xl = max(sx0, 0)
            xr = min(sx1, W) - 1
            empty = False
            # edge 0
            D = B0 * Yc + C0
            R = k0 - D - HALF * A0
            if A0 > 0:
                xl = max(xl, -((-R) // (SUBPIXEL * A0)))
            elif A0 < 0:
                xr = min(xr, (-R) // (-SUBPIXEL * A0))
            elif D < k0:
                empty = True
            D = B1 * Yc + C1
            R = k1 - D - HALF * A1
            if A1 > 0:
                xl = max(xl, -((-R) // (SUBPIXEL * A1)))
            elif A1 < 0:
                xr = min(xr, (-R) // (-SUBPIXEL * A1))
            elif D < k1:
                empty = True
            D = B2 * Yc + C2
            R = k2 - D - HALF * A2
            if A2 > 0:
                xl = max(xl, -((-R) // (SUBPIXEL * A2)))
            elif A2 < 0:
                xr = min(xr, (-R) // (-SUBPIXEL * A2))
            elif D < k2:
                empty = True
            if empty or xr < xl:
                continue
            n = xr - xl + 1
            # values at the centre of the span's first pixel
            ex = xl + 0.5 - fx0
            ey = y + 0.5 - fy0
            zs = z0 + zx * ex + zy * ey
            for i in range(n):
                zf = zs + zx * i
                zf = min(1.0, max(0.0, zf))
                zspan[i] = np.uint32(zf * DEPTH_MAX + 0.5)
                mask[i] = 1
            qs = q0 + qx * ex + qy * ey
            # the span's planes: value at its first pixel, d/dx, d/dy (for texture LOD)
            for k in range(K):
                planes[k, 0] = pbase[k] + pgrad[k, 0] * ex + pgrad[k, 1] * ey
                planes[k, 1] = pgrad[k, 0]
                planes[k, 2] = pgrad[k, 1]
            planes[K, 0] = qs
            planes[K, 1] = qx
            planes[K, 2] = qy
            for k in range(K):
                if const and k < 4:
                    continue
                ps = planes[k, 0]
                pxk = pgrad[k, 0]
                if k < 4:
                    for i in range(n):
                        rgba[k, i] = (ps + pxk * i) / (qs + qx * i)
                else:
                    for i in range(n):
                        vspan[k, i] = (ps + pxk * i) / (qs + qx * i)
            FR.shade_span(y, xl, n, zspan, rgba, vspan, planes, mask, cov, False, const,
                          const_rgba, (flags & NOT_POLYGON) == 0, colors, colors32, depth, stencil, draw_bufs, fsi, fsf,
                          stipple, tex_images, tex_desc, tex_params)


@njit(cache=True, error_model="numpy", parallel=True)
def raster_triangles(band_height, offsets, ids, win, var, back, tris, tflags, tprov,
                     offset_factor, offset_units, colors, colors32, depth, stencil,
                     draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params):
    """All bands in parallel; each band's triangles in order."""
    nbands = offsets.shape[0] - 1
    for band in prange(nbands):
        if offsets[band + 1] > offsets[band]:
            raster_band(band, band_height, offsets, ids, win, var, back, tris, tflags, tprov,
                        offset_factor, offset_units, colors, colors32, depth, stencil,
                        draw_bufs, fsi, fsf, stipple, tex_images, tex_desc, tex_params)


def draw_triangles(target, win, var, back, tris, tflags, tprov, offset, fsi, fsf, stipple,
                   tex_args):
    """Rasterize triangles (window coordinates) into the target framebuffer arrays.

    target: (colors, colors32, depth, stencil, draw_bufs); offset: (factor, units)."""
    if tris.shape[0] == 0:
        return
    colors, colors32, depth, stencil, draw_bufs = target
    H = colors32.shape[1]
    W = colors32.shape[2]
    nbands = (H + BAND_HEIGHT - 1) // BAND_HEIGHT
    offsets, ids = bin_rows(win, tris, BAND_HEIGHT, nbands, max(0, int(fsi[F.SCISSOR_X0])),
                            max(0, int(fsi[F.SCISSOR_Y0])), min(W, int(fsi[F.SCISSOR_X1])),
                            min(H, int(fsi[F.SCISSOR_Y1])))
    if ids.shape[0] == 0:
        return
    raster_triangles(BAND_HEIGHT, offsets, ids, win, var, back, tris, tflags, tprov,
                     float(offset[0]), float(offset[1]), colors, colors32, depth, stencil,
                     draw_bufs, fsi, fsf, stipple, *tex_args)
