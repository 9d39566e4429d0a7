"""Compiled shading: pigments, normal perturbation and the Whitted tracer (§7.3).

The recursion of §7.3 (local colour + reflected + transmitted) is run as a loop over an
explicit stack of rays, each with the colour weight it contributes with: POV-Ray's
combination is linear in the child colours, so this gives the same sum as recursion
without Numba's limits on recursive functions.  Lighting follows POV-Ray 3.7: ambient,
diffuse with brilliance, phong and specular highlights, metallic tint, reflection,
refraction with interiors, filtered shadows and adaptively sampled area lights.

Scene arrays come in one tuple ``S`` (see compile.py for the layout).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .accel import (IW_CACHE, IW_CURL, IW_REG, ST_CAMERA, ST_REFLECT, ST_REFRACT, ST_SHADOW,
                    ST_SHADOW_CACHE, ST_TIR, ST_TRANSMIT, query)
from .geometry import INF, INVERSE, nearest_hit, prim_normal

jit = njit(cache=True, error_model="numpy", nogil=True)
# functions that take the scene's arrays are inlined at Numba IR level: a call copies
# every array argument (nine machine words for a 2-D array) and that dominated the time
jit_inline = njit(cache=True, error_model="numpy", nogil=True, inline="always")

EPSILON = 1e-10
MIN_ISECT_DEPTH = 1e-4       # nearest accepted hit along any ray (self-intersection guard)
SHADOW_TOLERANCE = 1e-3      # shadow rays ignore hits this close to either end

# pigment kinds
PIG_SOLID, PIG_CHECKER, PIG_GRADIENT, PIG_WOOD, PIG_IMAGE = range(5)
WAVE_RAMP, WAVE_TRIANGLE, WAVE_SINE = range(3)
NRM_NONE, NRM_BUMPS, NRM_DENTS, NRM_RIPPLES, NRM_WAVES = range(5)
LIGHT_POINT, LIGHT_SPOT, LIGHT_PARALLEL = range(3)

# tex_i columns
TI_PIGMENT, TI_CMAP_START, TI_CMAP_COUNT, TI_IMAGE, TI_WAVE, TI_NORMAL, TI_ONCE, TI_INTERP = range(8)
TEX_I_WIDTH = 8
# tex_f columns
TF_COLOR = 0          # 5: solid colour / checker colour 1
TF_COLOR2 = 5         # 5: checker colour 2
TF_GRAD = 10          # 3
TF_FREQ = 13
TF_PHASE = 14
TF_PIG_XF = 15        # 12: world -> pigment space
TF_NRM_XF = 27        # 12: world -> normal pattern space
TF_NRM_AMOUNT = 39
TF_NRM_FREQ = 40
TF_NRM_PHASE = 41
TF_AMBIENT = 42       # 3
TF_EMISSION = 45      # 3
TF_DIFFUSE = 48
TF_BRILLIANCE = 49
TF_PHONG = 50
TF_PHONG_SIZE = 51
TF_SPECULAR = 52
TF_INV_ROUGHNESS = 53
TF_REFL_MIN = 54      # 3
TF_REFL_MAX = 57      # 3
TF_REFL_FALLOFF = 60
TF_REFL_METALLIC = 61
TF_METALLIC = 62
TF_FRESNEL = 63
TEX_F_WIDTH = 64

# interior columns
IN_IOR, IN_DISPERSION, IN_DISP_SAMPLES, IN_FADE_DIST, IN_FADE_POWER, IN_FADE_COLOR = 0, 1, 2, 3, 4, 5
INT_WIDTH = 8

# light columns
L_POS = 0           # 3
L_COLOR = 3         # 3
L_KIND = 6
L_DIR = 7           # 3: unit vector from the light towards point_at
L_COS_RADIUS = 10
L_COS_FALLOFF = 11
L_TIGHTNESS = 12
L_AREA = 13
L_AXIS1 = 14        # 3
L_AXIS2 = 17        # 3
L_SIZE1 = 20
L_SIZE2 = 21
L_ADAPTIVE = 22
L_JITTER = 23
L_CIRCULAR = 24
L_SHADOWLESS = 25
L_FADE_DIST = 26
L_FADE_POWER = 27
L_ORIENT = 28
LIGHT_WIDTH = 32

# settings columns (kernel tuple entry 20)
G_MAX_LEVEL = 0
G_BAILOUT = 1
G_AMBIENT = 2       # 3
G_BACKGROUND = 5    # 3
G_SEED = 8
SETTINGS_WIDTH = 16

MAX_INTERIORS = 8
STACK_MAX = 256
SF_WIDTH = 10       # ray stack floats: origin, direction, rgb weight, scalar weight
SI_WIDTH = 4 + MAX_INTERIORS   # level, continued, band, n interiors, interiors
# layout of the per-thread float work array fw
FW_SF = 0                              # ray stack floats (STACK_MAX x SF_WIDTH)
FW_REGW = FW_SF + STACK_MAX * SF_WIDTH # area-light region weights (64)
FW_SCRATCH = FW_REGW + 64              # area-light sample cache (cells x 4)
FW_SIZE = FW_SCRATCH                   # plus 4 * largest area light


# ---------------------------------------------------------------------- random numbers

@jit
def rand01(rng):
    """xorshift64* step on a one-element uint64 state array; a float in [0, 1)."""
    x = rng[0]
    x ^= x >> np.uint64(12)
    x ^= x << np.uint64(25)
    x ^= x >> np.uint64(27)
    rng[0] = x
    return float((x * np.uint64(2685821657736338717)) >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@jit
def seed_rng(rng, a, b):
    """Deterministic per-sample state from two integers (splitmix64 mixing)."""
    z = np.uint64(a) * np.uint64(0x9E3779B97F4A7C15) + np.uint64(b) + np.uint64(0x632BE59BD9B4E019)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    if z == np.uint64(0):
        z = np.uint64(1)
    rng[0] = z


# ---------------------------------------------------------------------- noise

@jit
def _fade(t):
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0)


@jit
def _grad(h, x, y, z):
    h = h & 15
    u = x if h < 8 else y
    v = y if h < 4 else (x if (h == 12 or h == 14) else z)
    return (u if (h & 1) == 0 else -u) + (v if (h & 2) == 0 else -v)


@jit
def noise3(perm, x, y, z):
    """Gradient noise in about [-1, 1] (own implementation of Perlin's improved noise)."""
    fx = math.floor(x)
    fy = math.floor(y)
    fz = math.floor(z)
    X = int(fx) & 255
    Y = int(fy) & 255
    Z = int(fz) & 255
    x -= fx
    y -= fy
    z -= fz
    u = _fade(x)
    v = _fade(y)
    w = _fade(z)
    A = perm[X] + Y
    AA = perm[A] + Z
    AB = perm[A + 1] + Z
    B = perm[X + 1] + Y
    BA = perm[B] + Z
    BB = perm[B + 1] + Z
    l1 = _grad(perm[AA], x, y, z) + u * (_grad(perm[BA], x - 1, y, z) - _grad(perm[AA], x, y, z))
    l2 = _grad(perm[AB], x, y - 1, z) + u * (_grad(perm[BB], x - 1, y - 1, z) - _grad(perm[AB], x, y - 1, z))
    l3 = _grad(perm[AA + 1], x, y, z - 1) + u * (_grad(perm[BA + 1], x - 1, y, z - 1) - _grad(perm[AA + 1], x, y, z - 1))
    l4 = _grad(perm[AB + 1], x, y - 1, z - 1) + u * (_grad(perm[BB + 1], x - 1, y - 1, z - 1) - _grad(perm[AB + 1], x, y - 1, z - 1))
    m1 = l1 + v * (l2 - l1)
    m2 = l3 + v * (l4 - l3)
    return m1 + w * (m2 - m1)


@jit
def vnoise3(perm, x, y, z):
    """Vector-valued noise: three decorrelated noise channels."""
    return (noise3(perm, x, y, z),
            noise3(perm, x + 31.416, y - 47.853, z + 12.793),
            noise3(perm, x - 23.719, y + 61.291, z - 39.151))


# ---------------------------------------------------------------------- pigments

@jit
def _xf(tf, t, col, x, y, z):
    return (tf[t, col] * x + tf[t, col + 1] * y + tf[t, col + 2] * z + tf[t, col + 3],
            tf[t, col + 4] * x + tf[t, col + 5] * y + tf[t, col + 6] * z + tf[t, col + 7],
            tf[t, col + 8] * x + tf[t, col + 9] * y + tf[t, col + 10] * z + tf[t, col + 11])


@jit
def _wave(v, wave, freq, phase):
    v = v * freq + phase
    v = v - math.floor(v)
    if wave == WAVE_TRIANGLE:
        v = 2.0 * v if v < 0.5 else 2.0 * (1.0 - v)
    elif wave == WAVE_SINE:
        v = 0.5 + 0.5 * math.sin(2.0 * math.pi * v)
    return v


@jit
def _color_map(cmap, start, count, v):
    if v <= cmap[start, 0]:
        return cmap[start, 1], cmap[start, 2], cmap[start, 3], cmap[start, 4], cmap[start, 5]
    last = start + count - 1
    if v >= cmap[last, 0]:
        return cmap[last, 1], cmap[last, 2], cmap[last, 3], cmap[last, 4], cmap[last, 5]
    for k in range(start, last):
        v0 = cmap[k, 0]
        v1 = cmap[k + 1, 0]
        if v >= v0 and v <= v1:
            f = (v - v0) / (v1 - v0) if v1 > v0 else 0.0
            j = k + 1
            return (cmap[k, 1] + f * (cmap[j, 1] - cmap[k, 1]),
                    cmap[k, 2] + f * (cmap[j, 2] - cmap[k, 2]),
                    cmap[k, 3] + f * (cmap[j, 3] - cmap[k, 3]),
                    cmap[k, 4] + f * (cmap[j, 4] - cmap[k, 4]),
                    cmap[k, 5] + f * (cmap[j, 5] - cmap[k, 5]))
    return cmap[last, 1], cmap[last, 2], cmap[last, 3], cmap[last, 4], cmap[last, 5]


@jit
def _image_texel(img, base, w, h, ix, iy):
    ix = min(max(ix, 0), w - 1)
    iy = min(max(iy, 0), h - 1)
    q = base + iy * w + ix
    return img[q, 0], img[q, 1], img[q, 2], img[q, 3], img[q, 4]


@jit
def _pigment(ti, tf, cmaps, img, info, t, px, py, pz):
    """Pigment colour (r, g, b, filter, transmit) of texture t at world point P."""
    kind = ti[t, TI_PIGMENT]
    if kind == PIG_SOLID:
        return tf[t, 0], tf[t, 1], tf[t, 2], tf[t, 3], tf[t, 4]
    x, y, z = _xf(tf, t, TF_PIG_XF, px, py, pz)
    if kind == PIG_CHECKER:
        v = int(math.floor(x + 1e-9) + math.floor(y + 1e-9) + math.floor(z + 1e-9))
        if v & 1:
            return tf[t, 5], tf[t, 6], tf[t, 7], tf[t, 8], tf[t, 9]
        return tf[t, 0], tf[t, 1], tf[t, 2], tf[t, 3], tf[t, 4]
    if kind == PIG_GRADIENT:
        v = x * tf[t, TF_GRAD] + y * tf[t, TF_GRAD + 1] + z * tf[t, TF_GRAD + 2]
        v = _wave(v, ti[t, TI_WAVE], tf[t, TF_FREQ], tf[t, TF_PHASE])
        return _color_map(cmaps, ti[t, TI_CMAP_START], ti[t, TI_CMAP_COUNT], v)
    if kind == PIG_WOOD:
        v = math.sqrt(x * x + y * y)
        v = _wave(v, ti[t, TI_WAVE], tf[t, TF_FREQ], tf[t, TF_PHASE])
        return _color_map(cmaps, ti[t, TI_CMAP_START], ti[t, TI_CMAP_COUNT], v)
    if kind == PIG_IMAGE:
        k = ti[t, TI_IMAGE]
        base = info[k, 0]
        w = info[k, 1]
        h = info[k, 2]
        if ti[t, TI_ONCE] and (x < 0.0 or x >= 1.0 or y < 0.0 or y >= 1.0):
            return 0.0, 0.0, 0.0, 0.0, 1.0
        u = x - math.floor(x)
        v = y - math.floor(y)
        if ti[t, TI_INTERP] == 0:
            return _image_texel(img, base, w, h, int(u * w), int((1.0 - v) * h))
        # bilinear between texel centres
        fx = u * w - 0.5
        fy = (1.0 - v) * h - 0.5
        x0 = int(math.floor(fx))
        y0 = int(math.floor(fy))
        wx = fx - x0
        wy = fy - y0
        c00 = _image_texel(img, base, w, h, x0 % w, y0 % h)
        c10 = _image_texel(img, base, w, h, (x0 + 1) % w, y0 % h)
        c01 = _image_texel(img, base, w, h, x0 % w, (y0 + 1) % h)
        c11 = _image_texel(img, base, w, h, (x0 + 1) % w, (y0 + 1) % h)
        r0 = c00[0] * (1 - wx) * (1 - wy) + c10[0] * wx * (1 - wy) + c01[0] * (1 - wx) * wy + c11[0] * wx * wy
        r1 = c00[1] * (1 - wx) * (1 - wy) + c10[1] * wx * (1 - wy) + c01[1] * (1 - wx) * wy + c11[1] * wx * wy
        r2 = c00[2] * (1 - wx) * (1 - wy) + c10[2] * wx * (1 - wy) + c01[2] * (1 - wx) * wy + c11[2] * wx * wy
        r3 = c00[3] * (1 - wx) * (1 - wy) + c10[3] * wx * (1 - wy) + c01[3] * (1 - wx) * wy + c11[3] * wx * wy
        r4 = c00[4] * (1 - wx) * (1 - wy) + c10[4] * wx * (1 - wy) + c01[4] * (1 - wx) * wy + c11[4] * wx * wy
        return r0, r1, r2, r3, r4
    return tf[t, 0], tf[t, 1], tf[t, 2], tf[t, 3], tf[t, 4]


@njit(cache=True, error_model="numpy", nogil=True, inline="always")
def pigment_at(S, t, px, py, pz):
    """Pigment colour (r, g, b, filter, transmit) of texture t at world point P."""
    return _pigment(S[13], S[14], S[15], S[16], S[17], t, px, py, pz)


@njit(cache=True, error_model="numpy", nogil=True, inline="always")
def perturb_normal(S, t, nx, ny, nz, px, py, pz):
    """Bump mapping (§6.4): the normal tilted by a pattern's gradient."""
    if S[13][t, TI_NORMAL] == NRM_NONE:
        return nx, ny, nz
    return _perturb(S[13], S[14], S[21], t, nx, ny, nz, px, py, pz)


@jit
def _perturb(ti, tf, perm, t, nx, ny, nz, px, py, pz):
    """Bump mapping: the normal tilted by a pattern's gradient (bumps, dents, ripples,
    waves), evaluated in the normal's pattern space."""
    kind = ti[t, TI_NORMAL]
    if kind == NRM_NONE:
        return nx, ny, nz
    amount = tf[t, TF_NRM_AMOUNT]
    x, y, z = _xf(tf, t, TF_NRM_XF, px, py, pz)
    vx = 0.0
    vy = 0.0
    vz = 0.0
    if kind == NRM_BUMPS:
        vx, vy, vz = vnoise3(perm, x, y, z)
    elif kind == NRM_DENTS:
        n = 0.5 + 0.5 * noise3(perm, x, y, z)
        s = n * n * n
        gx, gy, gz = vnoise3(perm, x, y, z)
        vx = gx * s * 2.0
        vy = gy * s * 2.0
        vz = gz * s * 2.0
    else:
        # ripples / waves: sum of radial waves from a few fixed sources
        for k in range(4):
            cx = 0.37 * k - 0.55
            cy = 0.11 * k - 0.2
            cz = 0.29 - 0.23 * k
            dx = x - cx
            dy = y - cy
            dz = z - cz
            r = math.sqrt(dx * dx + dy * dy + dz * dz)
            if r < 1e-12:
                continue
            if kind == NRM_RIPPLES:
                s = math.sin(2.0 * math.pi * (r * tf[t, TF_NRM_FREQ] + tf[t, TF_NRM_PHASE])) / r
            else:
                s = math.cos(2.0 * math.pi * (r * tf[t, TF_NRM_FREQ] + tf[t, TF_NRM_PHASE])) / r
            vx += s * dx * 0.25
            vy += s * dy * 0.25
            vz += s * dz * 0.25
    # pattern-space vector back to world space (normals transform with the transpose)
    m = TF_NRM_XF
    wx = tf[t, m] * vx + tf[t, m + 4] * vy + tf[t, m + 8] * vz
    wy = tf[t, m + 1] * vx + tf[t, m + 5] * vy + tf[t, m + 9] * vz
    wz = tf[t, m + 2] * vx + tf[t, m + 6] * vy + tf[t, m + 10] * vz
    nx += amount * wx
    ny += amount * wy
    nz += amount * wz
    ln = math.sqrt(nx * nx + ny * ny + nz * nz)
    if ln > 0.0:
        return nx / ln, ny / ln, nz / ln
    return nx, ny, nz


# ---------------------------------------------------------------------- lights and shadows

@jit
def _transmitted_shadow(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints,
                        O, Ld, depth, col, first, iw, stats):
    """Light colour ``col`` arriving at O from distance ``depth`` along unit Ld, filtered
    (not bent) by the transparent objects on the way; black if something opaque blocks.
    ``first`` = (t, prim, code) is the caller's query result from O."""
    ox, oy, oz = O
    lx, ly, lz = Ld
    cr, cg, cb = col
    for step in range(64):
        if step == 0:
            t, p, hcode = first
        else:
            stats[ST_SHADOW] += 1
            t, p, hcode = query(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, (ox, oy, oz), Ld,
                                SHADOW_TOLERANCE, depth - SHADOW_TOLERANCE, True, iw, stats)
        if p < 0:
            return cr, cg, cb
        if hcode == -2:
            return 0.0, 0.0, 0.0
        hx = ox + t * lx
        hy = oy + t * ly
        hz = oz + t * lz
        fr, fg, fb, ff, ft = _pigment(ti, tf, cmaps, img, iinfo, pi[p, 1], hx, hy, hz)
        cr *= ff * fr + ft
        cg *= ff * fg + ft
        cb *= ff * fb + ft
        # distance fade through the object's interior when leaving it
        it = pi[p, 3]
        fd = ints[it, IN_FADE_DIST]
        if abs(fd) > EPSILON and ints[it, IN_FADE_POWER] > 0.0:
            nx, ny, nz = prim_normal(pi, pf, p, hx, hy, hz, hcode)
            if pi[p, 2] & INVERSE:
                nx, ny, nz = -nx, -ny, -nz
            if nx * lx + ny * ly + nz * lz > 0.0:
                fr, fg, fb = _interior_fade(ints, it, t)
                cr *= fr
                cg *= fg
                cb *= fb
        if abs(cr) + abs(cg) + abs(cb) < EPSILON:
            return 0.0, 0.0, 0.0
        ox = hx
        oy = hy
        oz = hz
        depth -= t
    return cr, cg, cb


@jit
def _interior_fade(ints, it, dist):
    """Interior fade (fade_distance / fade_power / fade_color) over a distance."""
    fd = ints[it, IN_FADE_DIST]
    fp = ints[it, IN_FADE_POWER]
    out0 = 1.0
    out1 = 1.0
    out2 = 1.0
    for ch in range(3):
        fc = ints[it, IN_FADE_COLOR + ch]
        if fp >= 1000.0:
            f = math.exp(-(1.0 - fc) * dist / fd)
        else:
            f = fc + (1.0 - fc) / (1.0 + (dist / fd) ** fp)
        if ch == 0:
            out0 = f
        elif ch == 1:
            out1 = f
        else:
            out2 = f
    return out0, out1, out2


@jit_inline
def _point_shadow(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints,
                  li, level, P, Ld, depth, col, iw, stats):
    """Shadow test toward one light position, with POV-Ray's cache of the last opaque
    blocker per light (one slot for first-level rays, one for the rest)."""
    px, py, pz = P
    lx, ly, lz = Ld
    slot = IW_CACHE + 2 * li + (0 if level <= 1 else 1)
    c = iw[slot]
    if c >= 0:
        t, s = nearest_hit(pi, pf, c, px, py, pz, lx, ly, lz, SHADOW_TOLERANCE,
                           depth - SHADOW_TOLERANCE)
        if t < INF:
            stats[ST_SHADOW_CACHE] += 1
            return 0.0, 0.0, 0.0
    stats[ST_SHADOW] += 1
    t, p, hcode = query(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, P, Ld,
                        SHADOW_TOLERANCE, depth - SHADOW_TOLERANCE, True, iw, stats)
    if p < 0:
        return col
    if hcode == -2:
        if pi[p, 4] < 0:     # CSG members are not cached (a hit may not be a surface)
            iw[slot] = p
        return 0.0, 0.0, 0.0
    return _transmitted_shadow(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints,
                               P, Ld, depth, col, (t, p, hcode), iw, stats)


@jit
def _light_ray(L, li, px, py, pz, jx, jy, jz):
    """Direction (unit), distance and position of light li (offset by jitter vector)."""
    cx = L[li, L_POS] + jx
    cy = L[li, L_POS + 1] + jy
    cz = L[li, L_POS + 2] + jz
    dx = cx - px
    dy = cy - py
    dz = cz - pz
    depth = math.sqrt(dx * dx + dy * dy + dz * dz)
    if depth == 0.0:
        return 0.0, 1.0, 0.0, 0.0
    dx /= depth
    dy /= depth
    dz /= depth
    if L[li, L_KIND] == LIGHT_PARALLEL:
        ux = -L[li, L_DIR]
        uy = -L[li, L_DIR + 1]
        uz = -L[li, L_DIR + 2]
        a = dx * ux + dy * uy + dz * uz
        depth *= a
        dx, dy, dz = ux, uy, uz
    return dx, dy, dz, depth


@jit
def _light_attenuation(L, li, dx, dy, dz, depth):
    """Spotlight cone and distance fade of a light for a ray leaving toward it."""
    att = 1.0
    if L[li, L_KIND] == LIGHT_SPOT:
        cost = -(dx * L[li, L_DIR] + dy * L[li, L_DIR + 1] + dz * L[li, L_DIR + 2])
        cf = L[li, L_COS_FALLOFF]
        cr = L[li, L_COS_RADIUS]
        if cost > cf:
            tight = L[li, L_TIGHTNESS]
            att = cost ** tight if tight != 0.0 else 1.0
            if cost < cr:
                tt = (cost - cf) / (cr - cf)
                att *= tt * tt * (3.0 - 2.0 * tt)
        else:
            att = 0.0
    fd = L[li, L_FADE_DIST]
    fp = L[li, L_FADE_POWER]
    if fp > 0.0 and abs(fd) > EPSILON:
        att *= 2.0 / (1.0 + (depth / fd) ** fp)
    return att


@jit
def _area_sample_pos(L, li, u, v, rng, a1x, a1y, a1z, a2x, a2y, a2z):
    n1 = int(L[li, L_SIZE1])
    n2 = int(L[li, L_SIZE2])
    ju = float(u)
    jv = float(v)
    if L[li, L_JITTER] != 0.0:
        ju += rand01(rng) - 0.5
        jv += rand01(rng) - 0.5
    if L[li, L_CIRCULAR] != 0.0 and n1 > 1 and n2 > 1:
        ju = ju / (n1 - 1) - 0.5 + 0.001
        jv = jv / (n2 - 1) - 0.5 + 0.001
        sf = max(abs(ju), abs(jv)) / math.sqrt(ju * ju + jv * jv)
        su = ju * sf
        sv = jv * sf
    else:
        su = ju / (n1 - 1) - 0.5 if n1 > 1 else 0.0
        sv = jv / (n2 - 1) - 0.5 if n2 > 1 else 0.0
    return (a1x * su + a2x * sv, a1y * su + a2y * sv, a1z * su + a2z * sv)


@jit
def _area_shadow(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints, L,
                 li, level, P, col, fw, iw, rng, stats):
    """Area light visibility as POV-Ray samples it: the four corners of the grid, split
    into quarters while corners differ (or below the adaptive level), averaged up."""
    px, py, pz = P
    cr, cg, cb = col

    n1 = int(L[li, L_SIZE1])
    n2 = int(L[li, L_SIZE2])
    a1x, a1y, a1z = L[li, L_AXIS1], L[li, L_AXIS1 + 1], L[li, L_AXIS1 + 2]
    a2x, a2y, a2z = L[li, L_AXIS2], L[li, L_AXIS2 + 1], L[li, L_AXIS2 + 2]
    if L[li, L_ORIENT] != 0.0:
        dx, dy, dz, depth = _light_ray(L, li, px, py, pz, 0.0, 0.0, 0.0)
        len1 = math.sqrt(a1x * a1x + a1y * a1y + a1z * a1z)
        if abs(abs(dz) - 1.0) < 0.01:
            tx, ty, tz = 0.0, 1.0, 0.0
        else:
            tx, ty, tz = 0.0, 0.0, 1.0
        a1x = dy * tz - dz * ty
        a1y = dz * tx - dx * tz
        a1z = dx * ty - dy * tx
        l = math.sqrt(a1x * a1x + a1y * a1y + a1z * a1z)
        a1x /= l
        a1y /= l
        a1z /= l
        a2x = dy * a1z - dz * a1y
        a2y = dz * a1x - dx * a1z
        a2z = dx * a1y - dy * a1x
        l = math.sqrt(a2x * a2x + a2y * a2y + a2z * a2z)
        a1x *= len1
        a1y *= len1
        a1z *= len1
        a2x *= len1 / l
        a2y *= len1 / l
        a2z *= len1 / l
    ncell = n1 * n2
    for q in range(ncell):
        fw[FW_SCRATCH + 4 * q + 3] = 0.0
    adaptive = int(L[li, L_ADAPTIVE])
    # explicit stack of regions (u1, v1, u2, v2, level) with their weights
    iw[IW_REG + 0] = 0
    iw[IW_REG + 1] = 0
    iw[IW_REG + 2] = n1 - 1
    iw[IW_REG + 3] = n2 - 1
    iw[IW_REG + 4] = 0
    fw[FW_REGW] = 1.0
    sp = 1
    rr = 0.0
    rg = 0.0
    rb = 0.0
    while sp > 0:
        sp -= 1
        u1 = iw[IW_REG + 5 * sp + 0]
        v1 = iw[IW_REG + 5 * sp + 1]
        u2 = iw[IW_REG + 5 * sp + 2]
        v2 = iw[IW_REG + 5 * sp + 3]
        lev = iw[IW_REG + 5 * sp + 4]
        w = fw[FW_REGW + sp]
        for corner in range(4):
            u = u1 if (corner == 0 or corner == 2) else u2
            v = v1 if corner < 2 else v2
            cell = u * n2 + v
            if fw[FW_SCRATCH + 4 * cell + 3] == 0.0:
                jx, jy, jz = _area_sample_pos(L, li, u, v, rng, a1x, a1y, a1z, a2x, a2y, a2z)
                dx, dy, dz, depth = _light_ray(L, li, px, py, pz, jx, jy, jz)
                sr, sg, sb = _point_shadow(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints,
                                           li, level, P, (dx, dy, dz), depth, col, iw, stats)
                fw[FW_SCRATCH + 4 * cell + 0] = sr
                fw[FW_SCRATCH + 4 * cell + 1] = sg
                fw[FW_SCRATCH + 4 * cell + 2] = sb
                fw[FW_SCRATCH + 4 * cell + 3] = 1.0
        c0 = u1 * n2 + v1
        c1 = u2 * n2 + v1
        c2 = u1 * n2 + v2
        c3 = u2 * n2 + v2
        split = False
        if (u2 - u1 > 1) or (v2 - v1 > 1):
            if lev < adaptive:
                split = True
            else:
                for pa in range(4):
                    qa = c0 if pa == 0 else (c1 if pa == 1 else (c3 if pa == 2 else c2))
                    qb = c1 if pa == 0 else (c3 if pa == 1 else (c2 if pa == 2 else c0))
                    d = (abs(fw[FW_SCRATCH + 4 * qa + 0] - fw[FW_SCRATCH + 4 * qb + 0]) + abs(fw[FW_SCRATCH + 4 * qa + 1] - fw[FW_SCRATCH + 4 * qb + 1])
                         + abs(fw[FW_SCRATCH + 4 * qa + 2] - fw[FW_SCRATCH + 4 * qb + 2]))
                    if d > 0.1:
                        split = True
                        break
        if split and sp + 4 <= 64:
            mu0 = (u1 + u2) // 2
            mu1 = (u1 + u2 + 1) // 2
            mv0 = (v1 + v2) // 2
            mv1 = (v1 + v2 + 1) // 2
            for q in range(4):
                if q == 0:
                    iw[IW_REG + 5 * sp + 0] = u1
                    iw[IW_REG + 5 * sp + 1] = v1
                    iw[IW_REG + 5 * sp + 2] = mu0
                    iw[IW_REG + 5 * sp + 3] = mv0
                elif q == 1:
                    iw[IW_REG + 5 * sp + 0] = mu1
                    iw[IW_REG + 5 * sp + 1] = v1
                    iw[IW_REG + 5 * sp + 2] = u2
                    iw[IW_REG + 5 * sp + 3] = mv0
                elif q == 2:
                    iw[IW_REG + 5 * sp + 0] = u1
                    iw[IW_REG + 5 * sp + 1] = mv1
                    iw[IW_REG + 5 * sp + 2] = mu0
                    iw[IW_REG + 5 * sp + 3] = v2
                else:
                    iw[IW_REG + 5 * sp + 0] = mu1
                    iw[IW_REG + 5 * sp + 1] = mv1
                    iw[IW_REG + 5 * sp + 2] = u2
                    iw[IW_REG + 5 * sp + 3] = v2
                iw[IW_REG + 5 * sp + 4] = lev + 1
                fw[FW_REGW + sp] = w * 0.25
                sp += 1
        else:
            q4 = w * 0.25
            rr += q4 * (fw[FW_SCRATCH + 4 * c0 + 0] + fw[FW_SCRATCH + 4 * c1 + 0] + fw[FW_SCRATCH + 4 * c2 + 0] + fw[FW_SCRATCH + 4 * c3 + 0])
            rg += q4 * (fw[FW_SCRATCH + 4 * c0 + 1] + fw[FW_SCRATCH + 4 * c1 + 1] + fw[FW_SCRATCH + 4 * c2 + 1] + fw[FW_SCRATCH + 4 * c3 + 1])
            rb += q4 * (fw[FW_SCRATCH + 4 * c0 + 2] + fw[FW_SCRATCH + 4 * c1 + 2] + fw[FW_SCRATCH + 4 * c2 + 2] + fw[FW_SCRATCH + 4 * c3 + 2])
    return rr, rg, rb


@jit
def _metallic_factor(metallic, c, cos_angle):
    """POV-Ray's metallic tint: highlight colour moves toward the surface colour."""
    if metallic == 0.0:
        return 1.0
    x = abs(math.acos(max(-1.0, min(1.0, cos_angle)))) / (0.5 * math.pi)
    F = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903
    F = min(1.0, max(0.0, F))
    return 1.0 + (metallic * (1.0 - F)) * (c - 1.0)


@jit
def _fresnel(cos_angle, ior):
    sqx = ior * ior + cos_angle * cos_angle - 1.0
    if sqx <= 0.0:
        return 1.0
    g = math.sqrt(sqx)
    f = 0.5 * ((g - cos_angle) ** 2 / (g + cos_angle) ** 2)
    f = f * (1.0 + (cos_angle * (g + cos_angle) - 1.0) ** 2 / (cos_angle * (g - cos_angle) + 1.0) ** 2)
    return min(1.0, max(0.0, f))


# ---------------------------------------------------------------------- spectral bands

@jit
def band_hue(band, nbands):
    """RGB weight of one of ``nbands`` spectral bands (380..730 nm); the bands sum to 1
    per channel, so white light split and recombined stays white."""
    tot_r = 0.0
    tot_g = 0.0
    tot_b = 0.0
    hr = 0.0
    hg = 0.0
    hb = 0.0
    for k in range(nbands):
        lam = 380.0 + 350.0 * (k + 0.5) / nbands
        r = math.exp(-((lam - 610.0) / 50.0) ** 2) + 0.3 * math.exp(-((lam - 420.0) / 25.0) ** 2)
        g = math.exp(-((lam - 540.0) / 45.0) ** 2)
        b = math.exp(-((lam - 450.0) / 35.0) ** 2)
        tot_r += r
        tot_g += g
        tot_b += b
        if k == band:
            hr = r
            hg = g
            hb = b
    return hr / tot_r * nbands, hg / tot_g * nbands, hb / tot_b * nbands


@jit
def band_ior(ior, dispersion, band, nbands):
    """IOR seen by one band: ``dispersion`` is the ratio of the violet to the red IOR."""
    f = (band + 0.5) / nbands          # 0 red end ... 1 violet end
    return ior * dispersion ** (f - 0.5)


# ---------------------------------------------------------------------- the tracer

@jit_inline
def refract_dir(dx, dy, dz, nx, ny, nz, eta):
    """Snell's law by Heckbert's method: unit direction D through a surface with unit
    normal N (either side) where eta = n1 / n2.  Returns (ok, rx, ry, rz); ok is False
    on total internal reflection."""
    n = dx * nx + dy * ny + dz * nz
    if n <= 0.0:
        qx, qy, qz = nx, ny, nz
        n = -n
    else:
        qx, qy, qz = -nx, -ny, -nz
    tt = 1.0 + eta * eta * (n * n - 1.0)
    if tt < 0.0:
        return False, dx, dy, dz
    k = eta * n - math.sqrt(tt)
    rx = eta * dx + k * qx
    ry = eta * dy + k * qy
    rz = eta * dz + k * qz
    ln = math.sqrt(rx * rx + ry * ry + rz * rz)
    return True, rx / ln, ry / ln, rz / ln


@jit
def _reflect_dir(dx, dy, dz, nx, ny, nz, rnx, rny, rnz):
    """POV-Ray's reflection with the fix for perturbed normals (raw normal rn)."""
    n = -2.0 * (dx * nx + dy * ny + dz * nz)
    rx = dx + n * nx
    ry = dy + n * ny
    rz = dz + n * nz
    n = rx * rnx + ry * rny + rz * rnz
    if n < 0.0:
        n2 = rx * nx + ry * ny + rz * nz
        if n2 < 0.0:
            n = -2.0 * (dx * rnx + dy * rny + dz * rnz)
            rx = dx + n * rnx
            ry = dy + n * rny
            rz = dz + n * rnz
        else:
            n *= -2.0
            rx += n * rnx
            ry += n * rny
            rz += n * rnz
    ln = math.sqrt(rx * rx + ry * ry + rz * rz)
    return rx / ln, ry / ln, rz / ln


@jit
def _push(fw, si, sp, ox, oy, oz, dx, dy, dz, wr, wg, wb, w, level, continued, band):
    if sp >= STACK_MAX:
        return sp
    k = FW_SF + SF_WIDTH * sp
    fw[k] = ox
    fw[k + 1] = oy
    fw[k + 2] = oz
    fw[k + 3] = dx
    fw[k + 4] = dy
    fw[k + 5] = dz
    fw[k + 6] = wr
    fw[k + 7] = wg
    fw[k + 8] = wb
    fw[k + 9] = w
    si[sp, 0] = level
    si[sp, 1] = continued
    si[sp, 2] = band
    return sp + 1


@jit_inline
def trace(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints, L, G, perm,
          O, D, fw, si, iw, rng, stats):
    """Colour seen along a camera ray (linear RGB): Whitted recursion on a ray stack.

    Scene arrays come one by one and calls stay under 30 arguments: Python packs longer
    argument lists into a tuple, which makes Numba reference-count every array per call."""
    ox, oy, oz = O
    dx, dy, dz = D
    nlights = L.shape[0]
    max_level = int(G[G_MAX_LEVEL])
    bailout = G[G_BAILOUT]
    ar = G[G_AMBIENT]
    ag = G[G_AMBIENT + 1]
    ab = G[G_AMBIENT + 2]
    acc_r = 0.0
    acc_g = 0.0
    acc_b = 0.0
    sp = _push(fw, si, 0, ox, oy, oz, dx, dy, dz, 1.0, 1.0, 1.0, 1.0, 0, 0, -1)
    si[0, 3] = 0
    stats[ST_CAMERA] += 1
    while sp > 0:
        sp -= 1
        k = FW_SF + SF_WIDTH * sp
        ox, oy, oz = fw[k], fw[k + 1], fw[k + 2]
        dx, dy, dz = fw[k + 3], fw[k + 4], fw[k + 5]
        wr, wg, wb = fw[k + 6], fw[k + 7], fw[k + 8]
        weight = fw[k + 9]
        level = si[sp, 0]
        continued = si[sp, 1]
        band = si[sp, 2]
        nint = si[sp, 3]
        for q in range(nint):
            iw[IW_CURL + q] = si[sp, 4 + q]
        if level >= max_level or weight < bailout:
            continue
        t, p, surf = query(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, (ox, oy, oz), (dx, dy, dz),
                           MIN_ISECT_DEPTH, INF, False, iw, stats)
        if p < 0:
            acc_r += wr * G[G_BACKGROUND]
            acc_g += wg * G[G_BACKGROUND + 1]
            acc_b += wb * G[G_BACKGROUND + 2]
            continue
        lev = level if continued else level + 1
        px = ox + t * dx
        py = oy + t * dy
        pz = oz + t * dz
        nx, ny, nz = prim_normal(pi, pf, p, px, py, pz, surf)
        if pi[p, 2] & INVERSE:
            nx, ny, nz = -nx, -ny, -nz
        if nx * dx + ny * dy + nz * dz > 0.0:
            nx, ny, nz = -nx, -ny, -nz
        tex = pi[p, 1]
        cr, cg, cb, cf, ctr = _pigment(ti, tf, cmaps, img, iinfo, tex, px, py, pz)
        if ti[tex, TI_NORMAL] != NRM_NONE:
            lnx, lny, lnz = _perturb(ti, tf, perm, tex, nx, ny, nz, px, py, pz)
        else:
            lnx, lny, lnz = nx, ny, nz
        att = 1.0 - cf - ctr
        # ambient and emission
        lr = cr * (tf[tex, TF_AMBIENT] * ar + tf[tex, TF_EMISSION]) * att
        lg = cg * (tf[tex, TF_AMBIENT + 1] * ag + tf[tex, TF_EMISSION + 1]) * att
        lb = cb * (tf[tex, TF_AMBIENT + 2] * ab + tf[tex, TF_EMISSION + 2]) * att
        diffuse = tf[tex, TF_DIFFUSE]
        phong = tf[tex, TF_PHONG]
        spec = tf[tex, TF_SPECULAR]
        if diffuse != 0.0 or phong != 0.0 or spec != 0.0:
            for li in range(nlights):
                ldx, ldy, ldz, depth = _light_ray(L, li, px, py, pz, 0.0, 0.0, 0.0)
                la = _light_attenuation(L, li, ldx, ldy, ldz, depth)
                lcr = L[li, L_COLOR] * la
                lcg = L[li, L_COLOR + 1] * la
                lcb = L[li, L_COLOR + 2] * la
                if abs(lcr) < EPSILON and abs(lcg) < EPSILON and abs(lcb) < EPSILON:
                    continue
                cos_in = lnx * ldx + lny * ldy + lnz * ldz
                if cos_in < EPSILON:
                    continue
                lit = L[li, L_SHADOWLESS] == 0.0
                if lit:
                    if L[li, L_AREA] != 0.0:
                        lcr, lcg, lcb = _area_shadow(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints, L,
                                                     li, lev, (px, py, pz), (lcr, lcg, lcb),
                                                     fw, iw, rng, stats)
                    else:
                        lcr, lcg, lcb = _point_shadow(pi, pf, refs, ci, ck, ct, unb, nb, ni, order, ginfo, gstart, gitems, ti, tf, cmaps, img, iinfo, ints,
                                                      li, lev, (px, py, pz), (ldx, ldy, ldz),
                                                      depth, (lcr, lcg, lcb), iw, stats)
                    if abs(lcr) < EPSILON and abs(lcg) < EPSILON and abs(lcb) < EPSILON:
                        continue
                if diffuse > 0.0:
                    br = tf[tex, TF_BRILLIANCE]
                    inten = cos_in ** br if br != 1.0 else cos_in
                    inten *= diffuse * att
                    lr += inten * cr * lcr
                    lg += inten * cg * lcg
                    lb += inten * cb * lcb
                # shadowless lights are POV-Ray's fill lights: no highlights
                if phong > 0.0 and lit:
                    k = -2.0 * (dx * lnx + dy * lny + dz * lnz)
                    rx = dx + k * lnx
                    ry = dy + k * lny
                    rz = dz + k * lnz
                    c = rx * ldx + ry * ldy + rz * ldz
                    if c > 0.0 and (tf[tex, TF_PHONG_SIZE] < 60.0 or c > 0.0008):
                        inten = phong * c ** tf[tex, TF_PHONG_SIZE]
                        met = tf[tex, TF_METALLIC]
                        if met != 0.0:
                            lr += inten * lcr * _metallic_factor(met, cr, cos_in)
                            lg += inten * lcg * _metallic_factor(met, cg, cos_in)
                            lb += inten * lcb * _metallic_factor(met, cb, cos_in)
                        else:
                            lr += inten * lcr
                            lg += inten * lcg
                            lb += inten * lcb
                if spec > 0.0 and lit:
                    hx = 0.5 * (ldx - dx)
                    hy = 0.5 * (ldy - dy)
                    hz = 0.5 * (ldz - dz)
                    hl = math.sqrt(hx * hx + hy * hy + hz * hz)
                    if hl > 0.0:
                        c = (hx * lnx + hy * lny + hz * lnz) / hl
                        if c > 0.0:
                            inten = spec * c ** tf[tex, TF_INV_ROUGHNESS]
                            met = tf[tex, TF_METALLIC]
                            if met != 0.0:
                                ndl = (hx * ldx + hy * ldy + hz * ldz) / hl
                                lr += inten * lcr * _metallic_factor(met, cr, ndl)
                                lg += inten * lcg * _metallic_factor(met, cg, ndl)
                                lb += inten * lcb * _metallic_factor(met, cb, ndl)
                            else:
                                lr += inten * lcr
                                lg += inten * lcg
                                lb += inten * lcb
        acc_r += wr * lr
        acc_g += wg * lg
        acc_b += wb * lb
        # --- transmitted component
        fr = cf * cr + ctr
        fg = cf * cg + ctr
        fb = cf * cb + ctr
        trans = min(1.0, abs(0.297 * fr + 0.589 * fg + 0.114 * fb))
        tir = False
        it = pi[p, 3]
        if trans > bailout:
            new_w = weight * max(abs(fr), max(abs(fg), abs(fb)))
            # is the ray inside this interior (leaving it)?
            pos_in = -1
            for q in range(nint):
                if iw[IW_CURL + q] == it:
                    pos_in = q
            atr = 1.0
            atg = 1.0
            atb = 1.0
            fd = ints[it, IN_FADE_DIST]
            if pos_in >= 0 and abs(fd) > EPSILON:
                atr, atg, atb = _interior_fade(ints, it, t)
            # ior ratio and the interior list of the transmitted ray (POV-Ray's rules)
            obj_ior = ints[it, IN_IOR]
            obj_disp = ints[it, IN_DISPERSION]
            nsamp = int(ints[it, IN_DISP_SAMPLES])
            if nint == 0:
                ior = 1.0 / obj_ior
                disp = 1.0 / obj_disp
                mode = 1            # append
            elif iw[IW_CURL + nint - 1] == it:
                if nint == 1:
                    ior = obj_ior
                    disp = obj_disp
                else:
                    o2 = iw[IW_CURL + nint - 2]
                    ior = obj_ior / ints[o2, IN_IOR]
                    disp = obj_disp / ints[o2, IN_DISPERSION]
                mode = 2            # remove
            elif pos_in >= 0:
                ior = 1.0
                disp = 1.0
                mode = 2
            else:
                o2 = iw[IW_CURL + nint - 1]
                ior = ints[o2, IN_IOR] / obj_ior
                disp = ints[o2, IN_DISPERSION] / obj_disp
                mode = 1
            twr = wr * atr * fr
            twg = wg * atg * fg
            twb = wb * atb * fb
            if abs(ior - 1.0) < EPSILON and abs(disp - 1.0) < EPSILON:
                stats[ST_TRANSMIT] += 1
                start = sp
                sp = _push(fw, si, sp, px, py, pz, dx, dy, dz, twr, twg, twb, new_w,
                           lev, 1, band)
                _copy_interiors(si, iw, start, sp, nint, it, mode, pos_in)
            else:
                if abs(disp - 1.0) < EPSILON or band >= 0:
                    bior = ior
                    if band >= 0 and abs(disp - 1.0) >= EPSILON:
                        bior = band_ior(ior, disp, band, nsamp)
                    ok, rx, ry, rz = refract_dir(dx, dy, dz, lnx, lny, lnz, bior)
                    start = sp
                    if not ok:
                        # total internal reflection: the transmitted share is reflected,
                        # unfiltered
                        stats[ST_TIR] += 1
                        tir = True
                        rx, ry, rz = _reflect_dir(dx, dy, dz, lnx, lny, lnz, nx, ny, nz)
                        sp = _push(fw, si, sp, px, py, pz, rx, ry, rz, wr * atr, wg * atg,
                                   wb * atb, new_w, lev, 0, band)
                        _copy_interiors(si, iw, start, sp, nint, it, 0, pos_in)
                    else:
                        stats[ST_REFRACT] += 1
                        sp = _push(fw, si, sp, px, py, pz, rx, ry, rz,
                                   twr, twg, twb, new_w, lev, 0, band)
                        _copy_interiors(si, iw, start, sp, nint, it, mode, pos_in)
                else:
                    # dispersion: one refracted ray per spectral band, tinted by its hue
                    for b in range(nsamp):
                        hr, hg, hb = band_hue(b, nsamp)
                        bior = band_ior(ior, disp, b, nsamp)
                        ok, rx, ry, rz = refract_dir(dx, dy, dz, lnx, lny, lnz, bior)
                        start = sp
                        if not ok:
                            stats[ST_TIR] += 1
                            rx, ry, rz = _reflect_dir(dx, dy, dz, lnx, lny, lnz, nx, ny, nz)
                            sp = _push(fw, si, sp, px, py, pz, rx, ry, rz, twr * hr / nsamp,
                                       twg * hg / nsamp, twb * hb / nsamp, new_w, lev, 0, b)
                            _copy_interiors(si, iw, start, sp, nint, it, 0, pos_in)
                        else:
                            stats[ST_REFRACT] += 1
                            sp = _push(fw, si, sp, px, py, pz, rx, ry, rz,
                                       twr * hr / nsamp, twg * hg / nsamp, twb * hb / nsamp,
                                       new_w, lev, 0, b)
                            _copy_interiors(si, iw, start, sp, nint, it, mode, pos_in)
        # --- reflected component (skipped after total internal reflection)
        if not tir:
            cos_i = -(dx * lnx + dy * lny + dz * lnz)
            if tf[tex, TF_FRESNEL] != 0.0:
                rel = 1.0 / ints[it, IN_IOR] if nint == 0 else ints[it, IN_IOR]
                f = _fresnel(cos_i, rel)
                rfr = f * tf[tex, TF_REFL_MAX] + (1.0 - f) * tf[tex, TF_REFL_MIN]
                rfg = f * tf[tex, TF_REFL_MAX + 1] + (1.0 - f) * tf[tex, TF_REFL_MIN + 1]
                rfb = f * tf[tex, TF_REFL_MAX + 2] + (1.0 - f) * tf[tex, TF_REFL_MIN + 2]
                rw = weight * max(rfr, max(rfg, rfb))
            else:
                rw = weight * max(max(tf[tex, TF_REFL_MAX], max(tf[tex, TF_REFL_MAX + 1], tf[tex, TF_REFL_MAX + 2])),
                                  max(tf[tex, TF_REFL_MIN], max(tf[tex, TF_REFL_MIN + 1], tf[tex, TF_REFL_MIN + 2])))
                fo = tf[tex, TF_REFL_FALLOFF]
                frac = (1.0 - cos_i) ** fo if abs(fo - 1.0) > EPSILON else 1.0 - cos_i
                if abs(frac) < EPSILON:
                    frac = 0.0
                elif abs(frac - 1.0) < EPSILON:
                    frac = 1.0
                rfr = frac * tf[tex, TF_REFL_MAX] + (1.0 - frac) * tf[tex, TF_REFL_MIN]
                rfg = frac * tf[tex, TF_REFL_MAX + 1] + (1.0 - frac) * tf[tex, TF_REFL_MIN + 1]
                rfb = frac * tf[tex, TF_REFL_MAX + 2] + (1.0 - frac) * tf[tex, TF_REFL_MIN + 2]
            rm = tf[tex, TF_REFL_METALLIC]
            if rm != 0.0:
                rfr *= _metallic_factor(rm, cr, cos_i)
                rfg *= _metallic_factor(rm, cg, cos_i)
                rfb *= _metallic_factor(rm, cb, cos_i)
            if rfr != 0.0 or rfg != 0.0 or rfb != 0.0:
                stats[ST_REFLECT] += 1
                rx, ry, rz = _reflect_dir(dx, dy, dz, lnx, lny, lnz, nx, ny, nz)
                start = sp
                sp = _push(fw, si, sp, px, py, pz, rx, ry, rz, wr * rfr, wg * rfg, wb * rfb,
                           rw, lev, 0, band)
                _copy_interiors(si, iw, start, sp, nint, it, 0, -1)
    return acc_r, acc_g, acc_b


@jit
def _copy_interiors(si, iw, start, end, nint, it, mode, pos_in):
    """Interior list of newly pushed rays [start, end): the parent's list (in iw at
    IW_CURL) with ``it`` appended (mode 1) or its last occurrence removed (mode 2)."""
    if end <= start:
        return
    skip = -1
    if mode == 2:
        for q in range(nint - 1, -1, -1):
            if iw[IW_CURL + q] == it:
                skip = q
                break
    for r in range(start, end):
        m = 0
        for q in range(nint):
            if q != skip:
                si[r, 4 + m] = iw[IW_CURL + q]
                m += 1
        if mode == 1 and m < MAX_INTERIORS:
            si[r, 4 + m] = it
            m += 1
        si[r, 3] = m
