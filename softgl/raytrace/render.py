"""Compiled per-pixel kernels: camera rays, focal blur, supersampling; parallel over tiles."""
from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from .accel import N_STATS
from .accel import IW_SIZE
from .shading import FW_SIZE, SI_WIDTH, STACK_MAX, rand01, seed_rng, trace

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
def lens_ray(cam, ox, oy, oz, dx, dy, dz, k, nblur, rot):
    """Focal blur: the k-th of nblur rays from a point on the lens disc through the
    point where the pinhole ray meets the focal plane."""
    vx, vy, vz = cam[C_DIR], cam[C_DIR + 1], cam[C_DIR + 2]
    vl = math.sqrt(vx * vx + vy * vy + vz * vz)
    cosd = (dx * vx + dy * vy + dz * vz) / vl
    dist = cam[C_FOCAL] / max(cosd, 1e-9)
    fx = ox + dist * dx
    fy = oy + dist * dy
    fz = oz + dist * dz
    rl = math.sqrt(cam[C_RIGHT] ** 2 + cam[C_RIGHT + 1] ** 2 + cam[C_RIGHT + 2] ** 2)
    ul = math.sqrt(cam[C_UP] ** 2 + cam[C_UP + 1] ** 2 + cam[C_UP + 2] ** 2)
    # stratified points on the lens disc (sunflower pattern, rotated per pixel)
    golden = math.pi * (3.0 - math.sqrt(5.0))
    rad = 0.5 * cam[C_APERTURE] * math.sqrt((k + 0.5) / nblur)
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
    return lx, ly, lz, ex / el, ey / el, ez / el


@njit(cache=True, error_model="numpy", parallel=True)
def render_jobs(S, cam, jobs, width, height, image, stats, seed, max_cells, depth, jitter):
    """Render pixel rectangles jobs[j] = (x0, y0, x1, y1) into image (H, W, 3).

    depth 1 traces each pixel centre; depth d > 1 averages a d x d grid of sub-samples
    (jittered by ``jitter``), POV-Ray's supersampling for +A.  With focal blur every
    sample is averaged over the lens.  One call site of trace keeps compile time low."""
    pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems = S[0], S[1], S[2], S[3], S[4], S[5], S[6], S[7], S[8], S[9], S[10], S[11], S[12]
    ti, tf, cmaps, img, iinfo, ints, L, G, perm = S[13], S[14], S[15], S[16], S[17], S[18], S[19], S[20], S[21]
    nlights = L.shape[0]
    nblur = int(cam[C_BLUR])
    if cam[C_APERTURE] <= 0.0 or nblur < 1:
        nblur = 1
    blur = nblur > 1
    nsub = depth * depth
    for job in prange(jobs.shape[0]):
        x0 = jobs[job, 0]
        y0 = jobs[job, 1]
        x1 = jobs[job, 2]
        y1 = jobs[job, 3]
        fw = np.empty(FW_SIZE + 4 * max_cells)
        si = np.zeros((STACK_MAX, SI_WIDTH), np.int64)
        iw = np.full(IW_SIZE + 2 * nlights, -1, np.int64)
        rng = np.empty(1, np.uint64)
        st = np.zeros(N_STATS, np.int64)
        for y in range(y0, y1):
            for x in range(x0, x1):
                seed_rng(rng, seed + (7919 if depth > 1 else 0), y * width + x)
                rot = 2.0 * math.pi * rand01(rng) if blur else 0.0
                r = 0.0
                g = 0.0
                b = 0.0
                for q in range(nsub * nblur):
                    sub = q // nblur
                    if depth == 1:
                        ju = 0.5
                        jv = 0.5
                    else:
                        ju = (sub % depth + 0.5) / depth
                        jv = (sub // depth + 0.5) / depth
                        if jitter > 0.0:
                            ju += jitter * (rand01(rng) - 0.5) / depth
                            jv += jitter * (rand01(rng) - 0.5) / depth
                    ox, oy, oz, dx, dy, dz = camera_ray(cam, (x + ju) / width - 0.5,
                                                        0.5 - (y + jv) / height)
                    if blur:
                        ox, oy, oz, dx, dy, dz = lens_ray(cam, ox, oy, oz, dx, dy, dz,
                                                          q % nblur, nblur, rot)
                    cr, cg, cb = trace(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints, L, G, perm,
                                       (ox, oy, oz), (dx, dy, dz), fw, si, iw, rng, st)
                    r += cr
                    g += cg
                    b += cb
                k = nsub * nblur
                image[y, x, 0] = r / k
                image[y, x, 1] = g / k
                image[y, x, 2] = b / k
        for k in range(N_STATS):
            stats[job, k] += st[k]
