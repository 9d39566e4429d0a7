"""Compiled ray/primitive intersection, surface normals and inside tests (§7.4).

Every primitive is one row of two arrays: ``prim_i[k] = (type, texture, flags, interior,
csg_leaf)`` and ``prim_f[k]`` = geometry parameters (columns 0..23) plus, when the
HAS_XFORM flag is set, the world-to-object 3x4 matrix (columns 24..35).  Rays are given
as scalars (ox, oy, oz, dx, dy, dz); intersection routines return ray parameters t, so a
transformed ray keeps the world-space t.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

# primitive types
SPHERE, PLANE, BOX, CYLINDER, CONE, TORUS, DISC, TRIANGLE, SMOOTH_TRIANGLE = range(9)
TYPE_NAMES = ("sphere", "plane", "box", "cylinder", "cone", "torus", "disc", "triangle",
              "smooth_triangle")

# flag bits in prim_i[:, 2]
HAS_XFORM = 1
NO_SHADOW = 2
INVERSE = 4
OPEN = 8
MAYBE_TRANSPARENT = 16

PRIM_F_WIDTH = 36
XF = 24          # first column of the world-to-object matrix
INF = 1e300

jit = njit(cache=True, error_model="numpy", nogil=True)
# small hot helpers are inlined at Numba IR level: a call passes every 2-D array as nine
# machine words, which costs more than the intersection test itself
jit_inline = njit(cache=True, error_model="numpy", nogil=True, inline="always")


@jit_inline
def to_object(pf, k, ox, oy, oz, dx, dy, dz):
    """Ray transformed by the primitive's world-to-object matrix."""
    nox = pf[k, XF + 0] * ox + pf[k, XF + 1] * oy + pf[k, XF + 2] * oz + pf[k, XF + 3]
    noy = pf[k, XF + 4] * ox + pf[k, XF + 5] * oy + pf[k, XF + 6] * oz + pf[k, XF + 7]
    noz = pf[k, XF + 8] * ox + pf[k, XF + 9] * oy + pf[k, XF + 10] * oz + pf[k, XF + 11]
    ndx = pf[k, XF + 0] * dx + pf[k, XF + 1] * dy + pf[k, XF + 2] * dz
    ndy = pf[k, XF + 4] * dx + pf[k, XF + 5] * dy + pf[k, XF + 6] * dz
    ndz = pf[k, XF + 8] * dx + pf[k, XF + 9] * dy + pf[k, XF + 10] * dz
    return nox, noy, noz, ndx, ndy, ndz


@jit_inline
def point_to_object(pf, k, px, py, pz):
    return (pf[k, XF + 0] * px + pf[k, XF + 1] * py + pf[k, XF + 2] * pz + pf[k, XF + 3],
            pf[k, XF + 4] * px + pf[k, XF + 5] * py + pf[k, XF + 6] * pz + pf[k, XF + 7],
            pf[k, XF + 8] * px + pf[k, XF + 9] * py + pf[k, XF + 10] * pz + pf[k, XF + 11])


@jit_inline
def normal_to_world(pf, k, nx, ny, nz):
    """Object-space normal to world space: transpose of the world-to-object matrix."""
    wx = pf[k, XF + 0] * nx + pf[k, XF + 4] * ny + pf[k, XF + 8] * nz
    wy = pf[k, XF + 1] * nx + pf[k, XF + 5] * ny + pf[k, XF + 9] * nz
    wz = pf[k, XF + 2] * nx + pf[k, XF + 6] * ny + pf[k, XF + 10] * nz
    return wx, wy, wz


@jit_inline
def sphere_hits(pf, k, ox, oy, oz, dx, dy, dz):
    """Both roots of |O + tD - c|^2 = r^2 (the quadratic of §7.4); n = 0 or 2."""
    lx = ox - pf[k, 0]
    ly = oy - pf[k, 1]
    lz = oz - pf[k, 2]
    A = dx * dx + dy * dy + dz * dz
    B = lx * dx + ly * dy + lz * dz
    C = lx * lx + ly * ly + lz * lz - pf[k, 4]
    disc = B * B - A * C
    if disc < 0.0 or A == 0.0:
        return 0, INF, INF
    s = math.sqrt(disc)
    # numerically stable pair of roots
    q = -B - s if B > 0.0 else -B + s
    if q == 0.0:
        return 2, 0.0, 0.0
    t1 = C / q
    t2 = q / A
    if t1 > t2:
        t1, t2 = t2, t1
    return 2, t1, t2


@jit_inline
def triangle_hit(pf, k, ox, oy, oz, dx, dy, dz):
    """Möller–Trumbore: plane of the triangle, then the inside test in barycentrics."""
    e1x, e1y, e1z = pf[k, 3], pf[k, 4], pf[k, 5]
    e2x, e2y, e2z = pf[k, 6], pf[k, 7], pf[k, 8]
    px = dy * e2z - dz * e2y
    py = dz * e2x - dx * e2z
    pz = dx * e2y - dy * e2x
    det = e1x * px + e1y * py + e1z * pz
    if det == 0.0:
        return INF
    inv = 1.0 / det
    tx = ox - pf[k, 0]
    ty = oy - pf[k, 1]
    tz = oz - pf[k, 2]
    u = (tx * px + ty * py + tz * pz) * inv
    if u < 0.0 or u > 1.0:
        return INF
    qx = ty * e1z - tz * e1y
    qy = tz * e1x - tx * e1z
    qz = tx * e1y - ty * e1x
    v = (dx * qx + dy * qy + dz * qz) * inv
    if v < 0.0 or u + v > 1.0:
        return INF
    return (e2x * qx + e2y * qy + e2z * qz) * inv


@jit_inline
def _box_hits(pf, k, ox, oy, oz, dx, dy, dz):
    t0 = -INF
    t1 = INF
    s0 = 0
    s1 = 0
    for ax in range(3):
        o = ox if ax == 0 else (oy if ax == 1 else oz)
        d = dx if ax == 0 else (dy if ax == 1 else dz)
        lo = pf[k, ax]
        hi = pf[k, 3 + ax]
        if d == 0.0:
            if o < lo or o > hi:
                return 0, INF, INF, 0, 0
            continue
        inv = 1.0 / d
        ta = (lo - o) * inv
        tb = (hi - o) * inv
        sa = 2 * ax
        sb = 2 * ax + 1
        if ta > tb:
            ta, tb = tb, ta
            sa, sb = sb, sa
        if ta > t0:
            t0 = ta
            s0 = sa
        if tb < t1:
            t1 = tb
            s1 = sb
        if t0 > t1:
            return 0, INF, INF, 0, 0
    return 2, t0, t1, s0, s1


@jit
def _cone_hits(pf, k, is_open, ox, oy, oz, dx, dy, dz):
    """Cone (and cylinder, equal radii) about an axis: base pf[k, 0:3], unit axis pf[k, 3:6],
    length pf[k, 6], radii pf[k, 7] at the base and pf[k, 8] at the cap.  Up to 4 roots with
    surface codes 0 side, 1 base cap, 2 top cap."""
    bx, by, bz = pf[k, 0], pf[k, 1], pf[k, 2]
    ux, uy, uz = pf[k, 3], pf[k, 4], pf[k, 5]
    L = pf[k, 6]
    r0 = pf[k, 7]
    r1 = pf[k, 8]
    kk = (r1 - r0) / L
    wx = ox - bx
    wy = oy - by
    wz = oz - bz
    dA = dx * ux + dy * uy + dz * uz
    wA = wx * ux + wy * uy + wz * uz
    qdx = dx - dA * ux
    qdy = dy - dA * uy
    qdz = dz - dA * uz
    qwx = wx - wA * ux
    qwy = wy - wA * uy
    qwz = wz - wA * uz
    c0 = r0 + kk * wA
    c1 = kk * dA
    A = qdx * qdx + qdy * qdy + qdz * qdz - c1 * c1
    B = qdx * qwx + qdy * qwy + qdz * qwz - c0 * c1
    C = qwx * qwx + qwy * qwy + qwz * qwz - c0 * c0
    n = 0
    t_0 = INF
    t_1 = INF
    t_2 = INF
    t_3 = INF
    s_0 = 0
    s_1 = 0
    s_2 = 0
    s_3 = 0
    if A != 0.0:
        disc = B * B - A * C
        if disc >= 0.0:
            sq = math.sqrt(disc)
            q = -B - sq if B > 0.0 else -B + sq
            for i in range(2):
                if q == 0.0:
                    t = 0.0 if i == 0 else INF
                else:
                    t = C / q if i == 0 else q / A
                if t == INF:
                    continue
                h = wA + t * dA
                if h >= 0.0 and h <= L and c0 + c1 * t >= 0.0:
                    if n == 0:
                        t_0 = t
                    else:
                        t_1 = t
                    n += 1
    if not is_open and dA != 0.0:
        for cap in range(2):
            hh = 0.0 if cap == 0 else L
            rr = r0 if cap == 0 else r1
            t = (hh - wA) / dA
            px = qwx + t * qdx
            py = qwy + t * qdy
            pz = qwz + t * qdz
            if px * px + py * py + pz * pz <= rr * rr:
                if n == 0:
                    t_0 = t
                    s_0 = cap + 1
                elif n == 1:
                    t_1 = t
                    s_1 = cap + 1
                elif n == 2:
                    t_2 = t
                    s_2 = cap + 1
                else:
                    t_3 = t
                    s_3 = cap + 1
                n += 1
    return n, t_0, t_1, t_2, t_3, s_0, s_1, s_2, s_3


@jit
def _solve_cubic_real(a, b, c):
    """Real roots of t^3 + a t^2 + b t + c (count, r0, r1, r2)."""
    Q = (a * a - 3.0 * b) / 9.0
    R = (2.0 * a * a * a - 9.0 * a * b + 27.0 * c) / 54.0
    Q3 = Q * Q * Q
    if R * R < Q3:
        th = math.acos(max(-1.0, min(1.0, R / math.sqrt(Q3))))
        sq = -2.0 * math.sqrt(Q)
        return (3, sq * math.cos(th / 3.0) - a / 3.0,
                sq * math.cos((th + 2.0 * math.pi) / 3.0) - a / 3.0,
                sq * math.cos((th - 2.0 * math.pi) / 3.0) - a / 3.0)
    A = -math.copysign(1.0, R) * (abs(R) + math.sqrt(R * R - Q3)) ** (1.0 / 3.0)
    B = Q / A if A != 0.0 else 0.0
    return 1, (A + B) - a / 3.0, 0.0, 0.0


@jit
def _quartic(c3, c2, c1, c0, t):
    return (((t + c3) * t + c2) * t + c1) * t + c0


@jit
def _refine_root(c3, c2, c1, c0, lo, hi, flo):
    """Root of the monic quartic in [lo, hi] where it changes sign (bisection + Newton)."""
    t = 0.5 * (lo + hi)
    for _ in range(60):
        f = _quartic(c3, c2, c1, c0, t)
        if (f < 0.0) == (flo < 0.0):
            lo = t
        else:
            hi = t
        df = ((4.0 * t + 3.0 * c3) * t + 2.0 * c2) * t + c1
        tn = t - f / df if df != 0.0 else 0.5 * (lo + hi)
        if not (tn > lo and tn < hi):
            tn = 0.5 * (lo + hi)
        if abs(tn - t) < 1e-12 * (1.0 + abs(t)):
            return tn
        t = tn
    return t


@jit
def _torus_hits(pf, k, ox, oy, oz, dx, dy, dz):
    """Torus about the y axis (major radius pf[k, 0], minor pf[k, 1]) in object space: the quartic
    split at the roots of its derivative into monotone pieces, each solved by bisection."""
    R = pf[k, 0]
    r = pf[k, 1]
    dl = math.sqrt(dx * dx + dy * dy + dz * dz)
    if dl == 0.0:
        return 0, INF, INF, INF, INF
    ux = dx / dl
    uy = dy / dl
    uz = dz / dl
    # clip to the bounding sphere and restart the ray at its entry (conditioning)
    rb = R + r
    b = ox * ux + oy * uy + oz * uz
    cc = ox * ox + oy * oy + oz * oz - rb * rb
    disc = b * b - cc
    if disc <= 0.0:
        return 0, INF, INF, INF, INF
    sq = math.sqrt(disc)
    ta = -b - sq
    tb = -b + sq
    if tb < 0.0:
        return 0, INF, INF, INF, INF
    px = ox + ta * ux
    py = oy + ta * uy
    pz = oz + ta * uz
    span = tb - ta
    R2 = R * R
    # (|P|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + z^2) along P = p + t u, |u| = 1
    od = px * ux + py * uy + pz * uz
    K = px * px + py * py + pz * pz + R2 - r * r
    c3 = 4.0 * od
    c2 = 2.0 * K + 4.0 * od * od - 4.0 * R2 * (ux * ux + uz * uz)
    c1 = 4.0 * od * K - 8.0 * R2 * (px * ux + pz * uz)
    c0 = K * K - 4.0 * R2 * (px * px + pz * pz)
    nd, d0, d1, d2 = _solve_cubic_real(0.75 * c3, 0.5 * c2, 0.25 * c1)
    # sorted breakpoints inside (0, span)
    b0 = 0.0
    b1 = span
    b2 = span
    b3 = span
    b4 = span
    nb = 1
    cand0 = d0
    cand1 = d1 if nd == 3 else -1.0
    cand2 = d2 if nd == 3 else -1.0
    if cand0 > cand1:
        cand0, cand1 = cand1, cand0
    if cand1 > cand2:
        cand1, cand2 = cand2, cand1
    if cand0 > cand1:
        cand0, cand1 = cand1, cand0
    for c in (cand0, cand1, cand2):
        if c > 0.0 and c < span:
            if nb == 1:
                b1 = c
            elif nb == 2:
                b2 = c
            else:
                b3 = c
            nb += 1
    nb += 1     # the last breakpoint is span (already in the unused slots)
    n = 0
    out0 = INF
    out1 = INF
    out2 = INF
    out3 = INF
    flo = _quartic(c3, c2, c1, c0, b0)
    for i in range(nb - 1):
        lo = b0 if i == 0 else (b1 if i == 1 else (b2 if i == 2 else b3))
        hi = b1 if i == 0 else (b2 if i == 1 else (b3 if i == 2 else b4))
        fhi = _quartic(c3, c2, c1, c0, hi)
        if (flo < 0.0) != (fhi < 0.0) and n < 4:
            t = _refine_root(c3, c2, c1, c0, lo, hi, flo)
            tw = (t + ta) / dl
            if n == 0:
                out0 = tw
            elif n == 1:
                out1 = tw
            elif n == 2:
                out2 = tw
            else:
                out3 = tw
            n += 1
        flo = fhi
    return n, out0, out1, out2, out3


@jit
def prim_hits(pi, pf, k, ox, oy, oz, dx, dy, dz):
    """All ray parameters where primitive k is crossed (unsorted, at most 4), with a
    surface code per root: (n, t0..t3, s0..s3)."""
    typ = pi[k, 0]
    if pi[k, 2] & HAS_XFORM:
        ox, oy, oz, dx, dy, dz = to_object(pf, k, ox, oy, oz, dx, dy, dz)
    if typ == SPHERE:
        n, t0, t1 = sphere_hits(pf, k, ox, oy, oz, dx, dy, dz)
        return n, t0, t1, INF, INF, 0, 0, 0, 0
    if typ == TRIANGLE or typ == SMOOTH_TRIANGLE:
        t = triangle_hit(pf, k, ox, oy, oz, dx, dy, dz)
        if t == INF:
            return 0, INF, INF, INF, INF, 0, 0, 0, 0
        return 1, t, INF, INF, INF, 0, 0, 0, 0
    if typ == PLANE:
        dn = pf[k, 0] * dx + pf[k, 1] * dy + pf[k, 2] * dz
        if dn == 0.0:
            return 0, INF, INF, INF, INF, 0, 0, 0, 0
        t = (pf[k, 3] - (pf[k, 0] * ox + pf[k, 1] * oy + pf[k, 2] * oz)) / dn
        return 1, t, INF, INF, INF, 0, 0, 0, 0
    if typ == BOX:
        n, t0, t1, s0, s1 = _box_hits(pf, k, ox, oy, oz, dx, dy, dz)
        return n, t0, t1, INF, INF, s0, s1, 0, 0
    if typ == CYLINDER or typ == CONE:
        return _cone_hits(pf, k, (pi[k, 2] & OPEN) != 0, ox, oy, oz, dx, dy, dz)
    if typ == TORUS:
        n, t0, t1, t2, t3 = _torus_hits(pf, k, ox, oy, oz, dx, dy, dz)
        return n, t0, t1, t2, t3, 0, 0, 0, 0
    if typ == DISC:
        dn = pf[k, 3] * dx + pf[k, 4] * dy + pf[k, 5] * dz
        if dn == 0.0:
            return 0, INF, INF, INF, INF, 0, 0, 0, 0
        t = ((pf[k, 0] - ox) * pf[k, 3] + (pf[k, 1] - oy) * pf[k, 4] + (pf[k, 2] - oz) * pf[k, 5]) / dn
        qx = ox + t * dx - pf[k, 0]
        qy = oy + t * dy - pf[k, 1]
        qz = oz + t * dz - pf[k, 2]
        d2 = qx * qx + qy * qy + qz * qz
        if d2 <= pf[k, 6] and d2 >= pf[k, 7]:
            return 1, t, INF, INF, INF, 0, 0, 0, 0
        return 0, INF, INF, INF, INF, 0, 0, 0, 0
    return 0, INF, INF, INF, INF, 0, 0, 0, 0


@jit_inline
def _nearest_in_range(n, t0, t1, t2, t3, s0, s1, s2, s3, tmin, tmax):
    """The smallest of the first n crossings t0..t3 with tmin < t < tmax, and its surface."""
    best = INF
    bs = 0
    if n > 0 and t0 > tmin and t0 < tmax:
        best = t0
        bs = s0
    if n > 1 and t1 > tmin and t1 < tmax and t1 < best:
        best = t1
        bs = s1
    if n > 2 and t2 > tmin and t2 < tmax and t2 < best:
        best = t2
        bs = s2
    if n > 3 and t3 > tmin and t3 < tmax and t3 < best:
        best = t3
        bs = s3
    return best, bs


@jit_inline
def nearest_hit(pi, pf, k, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """Nearest crossing of primitive k with tmin < t < tmax: (t, surface) or (INF, 0)."""
    typ = pi[k, 0]
    if typ == SPHERE:
        if pi[k, 2] & HAS_XFORM:     # an ellipsoid: the same quadratic in object space
            ox, oy, oz, dx, dy, dz = to_object(pf, k, ox, oy, oz, dx, dy, dz)
        n, t0, t1 = sphere_hits(pf, k, ox, oy, oz, dx, dy, dz)
        if n == 0:
            return INF, 0
        if t0 > tmin and t0 < tmax:
            return t0, 0
        if t1 > tmin and t1 < tmax:
            return t1, 0
        return INF, 0
    if typ == TRIANGLE or typ == SMOOTH_TRIANGLE:
        t = triangle_hit(pf, k, ox, oy, oz, dx, dy, dz)
        if t > tmin and t < tmax:
            return t, 0
        return INF, 0
    if typ == CYLINDER or typ == CONE:
        if pi[k, 2] & HAS_XFORM:
            ox, oy, oz, dx, dy, dz = to_object(pf, k, ox, oy, oz, dx, dy, dz)
        n, t0, t1, t2, t3, s0, s1, s2, s3 = _cone_hits(pf, k, (pi[k, 2] & OPEN) != 0,
                                                        ox, oy, oz, dx, dy, dz)
        return _nearest_in_range(n, t0, t1, t2, t3, s0, s1, s2, s3, tmin, tmax)
    if typ == PLANE:
        dn = pf[k, 0] * dx + pf[k, 1] * dy + pf[k, 2] * dz
        if dn != 0.0:
            t = (pf[k, 3] - (pf[k, 0] * ox + pf[k, 1] * oy + pf[k, 2] * oz)) / dn
            if t > tmin and t < tmax:
                return t, 0
        return INF, 0
    if typ == BOX:
        if pi[k, 2] & HAS_XFORM:
            ox, oy, oz, dx, dy, dz = to_object(pf, k, ox, oy, oz, dx, dy, dz)
        n, t0, t1, s0, s1 = _box_hits(pf, k, ox, oy, oz, dx, dy, dz)
        if n > 0:
            if t0 > tmin and t0 < tmax:
                return t0, s0
            if t1 > tmin and t1 < tmax:
                return t1, s1
        return INF, 0
    n, t0, t1, t2, t3, s0, s1, s2, s3 = prim_hits(pi, pf, k, ox, oy, oz, dx, dy, dz)
    return _nearest_in_range(n, t0, t1, t2, t3, s0, s1, s2, s3, tmin, tmax)


@jit
def prim_normal(pi, pf, k, px, py, pz, surf):
    """Unit outward surface normal of primitive k at world point P (before inverse)."""
    typ = pi[k, 0]
    xf = (pi[k, 2] & HAS_XFORM) != 0
    if xf:
        px, py, pz = point_to_object(pf, k, px, py, pz)
    nx = 0.0
    ny = 1.0
    nz = 0.0
    if typ == SPHERE:
        nx = px - pf[k, 0]
        ny = py - pf[k, 1]
        nz = pz - pf[k, 2]
    elif typ == PLANE:
        nx, ny, nz = pf[k, 0], pf[k, 1], pf[k, 2]
    elif typ == TRIANGLE:
        nx, ny, nz = pf[k, 9], pf[k, 10], pf[k, 11]
    elif typ == SMOOTH_TRIANGLE:
        # barycentric coordinates of P in the triangle, then interpolate vertex normals
        wx = px - pf[k, 0]
        wy = py - pf[k, 1]
        wz = pz - pf[k, 2]
        d11 = pf[k, 3] * pf[k, 3] + pf[k, 4] * pf[k, 4] + pf[k, 5] * pf[k, 5]
        d12 = pf[k, 3] * pf[k, 6] + pf[k, 4] * pf[k, 7] + pf[k, 5] * pf[k, 8]
        d22 = pf[k, 6] * pf[k, 6] + pf[k, 7] * pf[k, 7] + pf[k, 8] * pf[k, 8]
        dw1 = wx * pf[k, 3] + wy * pf[k, 4] + wz * pf[k, 5]
        dw2 = wx * pf[k, 6] + wy * pf[k, 7] + wz * pf[k, 8]
        den = d11 * d22 - d12 * d12
        u = (d22 * dw1 - d12 * dw2) / den if den != 0.0 else 0.0
        v = (d11 * dw2 - d12 * dw1) / den if den != 0.0 else 0.0
        w = 1.0 - u - v
        nx = w * pf[k, 12] + u * pf[k, 15] + v * pf[k, 18]
        ny = w * pf[k, 13] + u * pf[k, 16] + v * pf[k, 19]
        nz = w * pf[k, 14] + u * pf[k, 17] + v * pf[k, 20]
    elif typ == BOX:
        ax = surf // 2
        sgn = 1.0 if surf % 2 == 1 else -1.0
        nx = sgn if ax == 0 else 0.0
        ny = sgn if ax == 1 else 0.0
        nz = sgn if ax == 2 else 0.0
    elif typ == CYLINDER or typ == CONE:
        ux, uy, uz = pf[k, 3], pf[k, 4], pf[k, 5]
        if surf == 1:
            nx, ny, nz = -ux, -uy, -uz
        elif surf == 2:
            nx, ny, nz = ux, uy, uz
        else:
            wx = px - pf[k, 0]
            wy = py - pf[k, 1]
            wz = pz - pf[k, 2]
            h = wx * ux + wy * uy + wz * uz
            qx = wx - h * ux
            qy = wy - h * uy
            qz = wz - h * uz
            ql = math.sqrt(qx * qx + qy * qy + qz * qz)
            kk = (pf[k, 8] - pf[k, 7]) / pf[k, 6]
            if ql > 0.0:
                qx /= ql
                qy /= ql
                qz /= ql
            nx = qx - kk * ux
            ny = qy - kk * uy
            nz = qz - kk * uz
    elif typ == TORUS:
        R = pf[k, 0]
        r = pf[k, 1]
        # gradient of F = (|P|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2)
        s = px * px + py * py + pz * pz - r * r - R * R
        nx = 4.0 * (s + 2.0 * R * R) * px - 8.0 * R * R * px
        ny = 4.0 * (s + 2.0 * R * R) * py
        nz = 4.0 * (s + 2.0 * R * R) * pz - 8.0 * R * R * pz
    elif typ == DISC:
        nx, ny, nz = pf[k, 3], pf[k, 4], pf[k, 5]
    if xf:
        nx, ny, nz = normal_to_world(pf, k, nx, ny, nz)
    ln = math.sqrt(nx * nx + ny * ny + nz * nz)
    if ln > 0.0:
        return nx / ln, ny / ln, nz / ln
    return 0.0, 1.0, 0.0


@jit
def prim_inside(pi, pf, k, px, py, pz):
    """Is world point P inside primitive k (POV-Ray's inside test, honouring inverse)?"""
    typ = pi[k, 0]
    if pi[k, 2] & HAS_XFORM:
        px, py, pz = point_to_object(pf, k, px, py, pz)
    ins = False
    if typ == SPHERE:
        dx = px - pf[k, 0]
        dy = py - pf[k, 1]
        dz = pz - pf[k, 2]
        ins = dx * dx + dy * dy + dz * dz < pf[k, 4]
    elif typ == PLANE:
        ins = pf[k, 0] * px + pf[k, 1] * py + pf[k, 2] * pz < pf[k, 3]
    elif typ == BOX:
        ins = (px > pf[k, 0] and px < pf[k, 3] and py > pf[k, 1] and py < pf[k, 4] and pz > pf[k, 2] and pz < pf[k, 5])
    elif typ == CYLINDER or typ == CONE:
        wx = px - pf[k, 0]
        wy = py - pf[k, 1]
        wz = pz - pf[k, 2]
        h = wx * pf[k, 3] + wy * pf[k, 4] + wz * pf[k, 5]
        if h > 0.0 and h < pf[k, 6]:
            qx = wx - h * pf[k, 3]
            qy = wy - h * pf[k, 4]
            qz = wz - h * pf[k, 5]
            rr = pf[k, 7] + (pf[k, 8] - pf[k, 7]) * h / pf[k, 6]
            ins = qx * qx + qy * qy + qz * qz < rr * rr
    elif typ == TORUS:
        q = math.sqrt(px * px + pz * pz) - pf[k, 0]
        ins = q * q + py * py < pf[k, 1] * pf[k, 1]
    # discs and triangles have no inside
    if pi[k, 2] & INVERSE:
        return not ins
    return ins


@njit(cache=True)
def hits_batch(pi, pf, k, origins, directions):
    """All crossings of primitive k for many rays (used by tests and tools): (n, 4) array
    of t (inf where absent) sorted ascending."""
    m = origins.shape[0]
    out = np.full((m, 4), np.inf)
    for r in range(m):
        n, t0, t1, t2, t3, s0, s1, s2, s3 = prim_hits(
            pi, pf, k, origins[r, 0], origins[r, 1], origins[r, 2],
            directions[r, 0], directions[r, 1], directions[r, 2])
        ts = [t0, t1, t2, t3]
        for j in range(n):
            out[r, j] = ts[j]
        out[r, :n].sort()
    return out
