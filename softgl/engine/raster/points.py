"""Point rasterization (§3.3): squares of side w = the point size rounded (at least 1).

For odd w the square is centred on the centre of the pixel the point lies in; for even w
on the nearest pixel corner.  Both cases give the first column floor(x - (w - 1) / 2).
Every fragment of the point gets the vertex's depth and varyings.
"""
import math

import numpy as np
from numba import njit, prange

from softgl.engine import fragment as FR
from softgl.engine import fragment_state as F
from softgl.engine import inspector as INS

BAND_HEIGHT = 16


@njit(cache=True, error_model="numpy", nogil=True)
def bin_points(win, pts, size, band_height, nbands, yhi):
    P = pts.shape[0]
    counts = np.zeros(nbands + 1, np.int64)
    first = np.empty(P, np.int64)
    last = np.empty(P, np.int64)
    half = size / 2.0 + 1.0
    for p in range(P):
        y = win[pts[p], 1]
        if not (y == y) or y + half < 0 or y - half >= yhi:
            first[p] = 1
            last[p] = 0
            continue
        first[p] = max(np.int64(math.floor(y - half)), 0) // band_height
        last[p] = min(np.int64(math.floor(y + half)) // band_height, nbands - 1)
        for b in range(first[p], last[p] + 1):
            counts[b + 1] += 1
    offsets = np.cumsum(counts)
    fill = offsets[:-1].copy()
    ids = np.empty(offsets[-1], np.int32)
    for p in range(P):
        for b in range(first[p], last[p] + 1):
            ids[fill[b]] = p
            fill[b] += 1
    return offsets, ids


@njit(cache=True, error_model="numpy", nogil=True)
def raster_point_band(band, band_height, offsets, ids, win, var, pts, size, zoffset, colors,
                      colors32, depth, stencil, draw_bufs, fsi, fsf, stipple, tex_images,
                      tex_desc, tex_params):
    K = var.shape[1]
    W = colors32.shape[2]
    row0 = max(band * band_height, fsi[F.SCISSOR_Y0], 0)
    row1 = min(band * band_height + band_height, fsi[F.SCISSOR_Y1])
    xlo = max(fsi[F.SCISSOR_X0], 0)
    xhi = min(fsi[F.SCISSOR_X1], W)
    wi = max(np.int64(math.floor(size + 0.5)), 1)
    zspan = np.empty(wi, np.uint32)
    rgba = np.empty((4, wi), np.float32)
    vspan = np.empty((K, wi), np.float32)
    planes = np.zeros((K + 1, 3), np.float64)
    mask = np.empty(wi, np.uint8)
    cov = np.ones(wi, np.float32)
    const_rgba = np.zeros(4, np.float32)
    watching = INS.watching_rows(fsi, row0, row1)       # the inspector's pixel is here
    for j in range(offsets[band], offsets[band + 1]):
        if watching:
            INS.set_primitive(fsi, ids[j])
        v = pts[ids[j]]
        x, y = win[v, 0], win[v, 1]
        cx0 = np.int64(math.floor(x - (wi - 1) / 2.0))
        cy0 = np.int64(math.floor(y - (wi - 1) / 2.0))
        x0 = max(cx0, xlo)
        x1 = min(cx0 + wi, xhi)
        n = x1 - x0
        if n <= 0:
            continue
        z24 = FR.stored_depth(win[v, 2] + zoffset)
        for c in range(4):
            const_rgba[c] = var[v, c]
        for r in range(max(cy0, row0), min(cy0 + wi, row1)):
            for i in range(n):
                zspan[i] = z24
                mask[i] = 1
                for k in range(4, K):
                    vspan[k, i] = var[v, k]
            FR.shade_span(r, x0, n, zspan, rgba, vspan, planes, mask, cov, False, True,
                          const_rgba, False, colors, colors32, depth, stencil, draw_bufs,
                          fsi, fsf, stipple, tex_images, tex_desc, tex_params)


@njit(cache=True, error_model="numpy", parallel=True)
def raster_points(band_height, offsets, ids, win, var, pts, size, zoffset, colors, colors32,
                  depth, stencil, draw_bufs, fsi, fsf, stipple, tex_images, tex_desc,
                  tex_params):
    nbands = offsets.shape[0] - 1
    for band in prange(nbands):
        if offsets[band + 1] > offsets[band]:
            raster_point_band(band, band_height, offsets, ids, win, var, pts, size, zoffset,
                              colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple,
                              tex_images, tex_desc, tex_params)


def draw_points(target, win, var, pts, size, zoffset, fsi, fsf, stipple, tex_args):
    if pts.shape[0] == 0:
        return
    colors, colors32, depth, stencil, draw_bufs = target
    H = colors32.shape[1]
    nbands = (H + BAND_HEIGHT - 1) // BAND_HEIGHT
    offsets, ids = bin_points(win, pts, float(size), BAND_HEIGHT, nbands, H)
    if ids.shape[0] == 0:
        return
    raster_points(BAND_HEIGHT, offsets, ids, win, var, pts, float(size), float(zoffset),
                  colors, colors32, depth, stencil, draw_bufs, fsi, fsf, stipple, *tex_args)
