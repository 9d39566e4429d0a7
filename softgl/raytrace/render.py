"""Compiled per-pixel kernels: camera rays, focal blur, supersampling; parallel over tiles."""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from .accel import N_STATS
from .shading import SF_WIDTH, SI_WIDTH, STACK_MAX, rand01, seed_rng, trace

# camera array columns
C_KIND, C_LOC, C_DIR, C_RIGHT, C_UP, C_APERTURE, C_BLUR, C_FOCAL = 0, 1, 4, 7, 10, 13, 14, 15
CAM_WIDTH = 16


@njit(cache=True, error_model="numpy", nogil=True)
def camera_ray(cam, sx, sy):
    """Ray through screen position (sx, sy) in [-0.5, 0.5]^2 (y up)."""
    if cam[C_KIND] == 1.0:       # orthographic
        ox = cam[C_LOC] + sx * cam[C_RIGHT] + sy * cam[C_UP]
        oy = cam[C_LOC + 1] + sx * cam[C_RIGHT + 1] + sy * cam[C_UP + 1]
        oz = cam[C_LOC + 2] + sx * cam[C_RIGHT + 2] + sy * cam[C_UP + 2]
        dx = cam[C_DIR]
        dy = cam[C_DIR + 1]
        dz = cam[C_DIR + 2]
    else:
        ox = cam[C_LOC]
        oy = cam[C_LOC + 1]
        oz = cam[C_LOC + 2]
        dx = cam[C_DIR] + sx * cam[C_RIGHT] + sy * cam[C_UP]
        dy = cam[C_DIR + 1] + sx * cam[C_RIGHT + 1] + sy * cam[C_UP + 1]
        dz = cam[C_DIR + 2] + sx * cam[C_RIGHT + 2] + sy * cam[C_UP + 2]
    ln = math.sqrt(dx * dx + dy * dy + dz * dz)
    return ox, oy, oz, dx / ln, dy / ln, dz / ln


@njit(cache=True, error_model="numpy", nogil=True)
def sample_color(S, cam, sx, sy, sf, si, scratch, cache, rng, stats):
    """Colour for one screen sample, averaged over the lens when focal blur is on."""
    ox, oy, oz, dx, dy, dz = camera_ray(cam, sx, sy)
    nblur = int(cam[C_BLUR])
    if cam[C_APERTURE] <= 0.0 or nblur <= 1:
        return trace(S, ox, oy, oz, dx, dy, dz, sf, si, scratch, cache, rng, stats)
    # focal plane at distance focal along the viewing direction
    vx, vy, vz = cam[C_DIR], cam[C_DIR + 1], cam[C_DIR + 2]
    vl = math.sqrt(vx * vx + vy * vy + vz * vz)
    cosd = (dx * vx + dy * vy + dz * vz) / vl
    dist = cam[C_FOCAL] / max(cosd, 1e-9)
    fx = ox + dist * dx
    fy = oy + dist * dy
    fz = oz + dist * dz
    rl = math.sqrt(cam[C_RIGHT] ** 2 + cam[C_RIGHT + 1] ** 2 + cam[C_RIGHT + 2] ** 2)
    ul = math.sqrt(cam[C_UP] ** 2 + cam[C_UP + 1] ** 2 + cam[C_UP + 2] ** 2)
    r = 0.0
    g = 0.0
    b = 0.0
    half = 0.5 * cam[C_APERTURE]
    golden = math.pi * (3.0 - math.sqrt(5.0))
    rot = 2.0 * math.pi * rand01(rng)
    for k in range(nblur):
        # stratified points on the lens disc (sunflower pattern, rotated per pixel)
        rad = half * math.sqrt((k + 0.5) / nblur)
        ang = k * golden + rot
        lu = rad * math.cos(ang)
        lv = rad * math.sin(ang)
        lx = ox + lu * cam[C_RIGHT] / rl + lv * cam[C_UP] / ul
        ly = oy + lu * cam[C_RIGHT + 1] / rl + lv * cam[C_UP + 1] / ul
        lz = oz + lu * cam[C_RIGHT + 2] / rl + lv * cam[C_UP + 2] / ul
        ex = fx - lx
        ey = fy - ly
        ez = fz - lz
        el = math.sqrt(ex * ex + ey * ey + ez * ez)
        cr, cg, cb = trace(S, lx, ly, lz, ex / el, ey / el, ez / el, sf, si, scratch, cache,
                           rng, stats)
        r += cr
        g += cg
        b += cb
    return r / nblur, g / nblur, b / nblur


@njit(cache=True, error_model="numpy", parallel=True)
def render_tiles(S, cam, tiles, width, height, image, stats, seed, max_cells):
    """Trace the pixel centres of the given tiles (x0, y0, x1, y1) into image (H, W, 3)."""
    nlights = max(1, S[23].shape[0])
    for ti in prange(tiles.shape[0]):
        x0 = tiles[ti, 0]
        y0 = tiles[ti, 1]
        x1 = tiles[ti, 2]
        y1 = tiles[ti, 3]
        sf = np.empty((STACK_MAX, SF_WIDTH))
        si = np.zeros((STACK_MAX, SI_WIDTH), np.int64)
        scratch = np.empty((max_cells, 4))
        cache = np.full((2, nlights), -1, np.int64)
        rng = np.empty(1, np.uint64)
        st = np.zeros(N_STATS, np.int64)
        for y in range(y0, y1):
            sy = 0.5 - (y + 0.5) / height
            for x in range(x0, x1):
                seed_rng(rng, seed, y * width + x)
                sx = (x + 0.5) / width - 0.5
                r, g, b = sample_color(S, cam, sx, sy, sf, si, scratch, cache, rng, st)
                image[y, x, 0] = r
                image[y, x, 1] = g
                image[y, x, 2] = b
        for k in range(N_STATS):
            stats[ti, k] += st[k]


@njit(cache=True, error_model="numpy", parallel=True)
def render_supersamples(S, cam, pixels, width, height, depth, jitter, out, stats, seed, max_cells,
                        nchunks):
    """Antialiasing pass: each listed pixel (x, y) re-sampled on a depth x depth grid
    (jittered within the sub-cells by ``jitter``), averaged into out (n, 3)."""
    n = pixels.shape[0]
    nlights = max(1, S[23].shape[0])
    for c in prange(nchunks):
        lo = c * n // nchunks
        hi = (c + 1) * n // nchunks
        sf = np.empty((STACK_MAX, SF_WIDTH))
        si = np.zeros((STACK_MAX, SI_WIDTH), np.int64)
        scratch = np.empty((max_cells, 4))
        cache = np.full((2, nlights), -1, np.int64)
        rng = np.empty(1, np.uint64)
        st = np.zeros(N_STATS, np.int64)
        for q in range(lo, hi):
            x = pixels[q, 0]
            y = pixels[q, 1]
            seed_rng(rng, seed + 7919, y * width + x)
            r = 0.0
            g = 0.0
            b = 0.0
            for j in range(depth):
                for i in range(depth):
                    ju = (i + 0.5) / depth
                    jv = (j + 0.5) / depth
                    if jitter > 0.0:
                        ju += jitter * (rand01(rng) - 0.5) / depth
                        jv += jitter * (rand01(rng) - 0.5) / depth
                    sx = (x + ju) / width - 0.5
                    sy = 0.5 - (y + jv) / height
                    cr, cg, cb = sample_color(S, cam, sx, sy, sf, si, scratch, cache, rng, st)
                    r += cr
                    g += cg
                    b += cb
            k = depth * depth
            out[q, 0] = r / k
            out[q, 1] = g / k
            out[q, 2] = b / k
        for k in range(N_STATS):
            stats[c, k] += st[k]
