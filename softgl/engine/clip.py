"""Clipping (§2.12) in homogeneous clip coordinates, and the viewport transformation (§2.11).

The view volume is -w <= x, y, z <= w; glClipPlane adds planes p . (x_e, y_e, z_e, w_e) >= 0
in eye coordinates.  Polygons are clipped by Sutherland-Hodgman (the course's §3.4 and
softgl.algorithms use the same plane-by-plane scheme in 2D), line segments
parametrically, points by their vertex.  New vertices interpolate every attribute
linearly in clip space, which after the perspective divide is exactly the
perspective-correct value.  A further plane w >= W_EPSILON keeps vertices at or behind
the eye from ever reaching the divide.

Primitives entirely inside pass through untouched; only those crossing a plane pay.
"""
import numpy as np
from numba import njit, prange

from softgl.engine.parallel import PARALLEL_ITEMS

W_EPSILON = 1e-30
MAX_PLANES = 7 + 6          # the view volume, the w guard and six client planes

_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(parallel=True, **_JIT)
def outcodes(clip, eye, user_planes):
    """Each vertex's outcode: bit k set when it is outside plane k of the view volume's
    seven and then the user clip planes (plane_distance < 0, or NaN), in one pass parallel
    over the vertices; non-finite vertices are outside everything.  The distances
    themselves are computed again where a primitive is clipped: storing them for every
    vertex wrote more than the pass reads."""
    n = clip.shape[0]
    m = 7 + user_planes.shape[0]
    codes = np.zeros(n, np.int64)
    for i in prange(n):
        c = 0
        for k in range(m):
            c |= (0 if plane_distance(clip, eye, user_planes, i, k) >= 0.0 else 1) << k
        codes[i] = c
    return codes


@njit(inline="always", **_JIT)
def plane_distance(clip, eye, user_planes, i, k):
    """Signed distance of vertex i to plane k (0-5: the view volume's -w <= x, y, z <= w;
    6: w >= W_EPSILON; then the user planes in eye space); -1 for a non-finite vertex."""
    x, y, z, w = clip[i, 0], clip[i, 1], clip[i, 2], clip[i, 3]
    if not (np.isfinite(x) and np.isfinite(y) and np.isfinite(z) and np.isfinite(w)):
        return -1.0
    if k < 6:
        v = x if k < 2 else (y if k < 4 else z)
        return w + v if k % 2 == 0 else w - v
    if k == 6:
        return w - W_EPSILON
    u = k - 7
    return (user_planes[u, 0] * eye[i, 0] + user_planes[u, 1] * eye[i, 1]
            + user_planes[u, 2] * eye[i, 2] + user_planes[u, 3] * eye[i, 3])


@njit(**_JIT)
def _new_vertex(a, b, t, clip, eye, var, back, planes, nclip, neye, nvar, nback, nd, j, two_sided):
    """Write the vertex a + t (b - a) at new index j (arrays of new vertices)."""
    N = clip.shape[0]
    for c in range(4):
        va = clip[a, c] if a < N else nclip[a - N, c]
        vb = clip[b, c] if b < N else nclip[b - N, c]
        nclip[j, c] = va + t * (vb - va)
        ea = eye[a, c] if a < N else neye[a - N, c]
        eb = eye[b, c] if b < N else neye[b - N, c]
        neye[j, c] = ea + t * (eb - ea)
    for k in range(var.shape[1]):
        va = var[a, k] if a < N else nvar[a - N, k]
        vb = var[b, k] if b < N else nvar[b - N, k]
        nvar[j, k] = va + t * (vb - va)
    if two_sided:
        for k in range(back.shape[1]):
            va = back[a, k] if a < N else nback[a - N, k]
            vb = back[b, k] if b < N else nback[b - N, k]
            nback[j, k] = va + t * (vb - va)
    for k in range(nd.shape[1]):
        va = plane_distance(clip, eye, planes, a, k) if a < N else nd[a - N, k]
        vb = plane_distance(clip, eye, planes, b, k) if b < N else nd[b - N, k]
        nd[j, k] = va + t * (vb - va)


@njit(**_JIT)
def _clip_loop(poly, count, allc, tmp, clip, eye, var, back, two_sided, planes, nclip, neye,
               nvar, nback, nd, nv):
    """Sutherland-Hodgman: clip the polygon poly[:count] (vertex indices; >= N are new
    vertices) against every plane whose bit is set in allc.  New vertices are written from
    index nv of the n* arrays.  Returns (count, nv)."""
    N = clip.shape[0]
    for k in range(nd.shape[1]):
        if not (allc >> k) & 1:
            continue
        nt = 0
        for e in range(count):
            a = poly[e]
            b = poly[(e + 1) % count]
            da = plane_distance(clip, eye, planes, a, k) if a < N else nd[a - N, k]
            db = plane_distance(clip, eye, planes, b, k) if b < N else nd[b - N, k]
            ina = da >= 0.0
            inb = db >= 0.0
            if ina:
                tmp[nt] = a
                nt += 1
            if ina != inb:
                # new vertex on the plane; interpolate from the inside end for symmetry
                if ina:
                    _new_vertex(a, b, da / (da - db), clip, eye, var, back, planes, nclip, neye,
                                nvar, nback, nd, nv, two_sided)
                else:
                    _new_vertex(b, a, db / (db - da), clip, eye, var, back, planes, nclip, neye,
                                nvar, nback, nd, nv, two_sided)
                nd[nv, k] = 0.0
                tmp[nt] = N + nv
                nv += 1
                nt += 1
        count = nt
        for e in range(count):
            poly[e] = tmp[e]
        if count < 3:
            return count, nv
    return count, nv


@njit(**_JIT)
def clip_loops(clip, eye, var, back, two_sided, loops, starts, planes, codes):
    """Clip whole polygons (vertex indices loops[starts[i]:starts[i + 1]]) for feedback:
    returns (out_loops, out_starts, source, nclip, neye, nvar, nback)."""
    N = clip.shape[0]
    P = starts.shape[0] - 1
    m = 7 + planes.shape[0]
    maxn = 3
    for p in range(P):
        maxn = max(maxn, starts[p + 1] - starts[p])
    cap_v = (maxn + 2) * 2 * m * P + 1
    nclip = np.empty((cap_v, 4), np.float64)
    neye = np.empty((cap_v, 4), np.float64)
    nvar = np.empty((cap_v, var.shape[1]), np.float32)
    nback = np.empty((cap_v if two_sided else 1, back.shape[1]), np.float32)
    nd = np.empty((cap_v, m), np.float64)
    out = np.empty(P * (maxn + m + 1), np.int64)
    out_starts = np.zeros(P + 1, np.int64)
    source = np.empty(P, np.int64)
    poly = np.empty(maxn + m + 1, np.int64)
    tmp = np.empty(maxn + m + 1, np.int64)
    nv = 0
    no = 0
    np_ = 0
    for p in range(P):
        count = starts[p + 1] - starts[p]
        allc = 0
        andc = -1
        for e in range(count):
            v = loops[starts[p] + e]
            poly[e] = v
            allc |= codes[v]
            andc &= codes[v]
        if count < 3 or andc != 0:
            continue
        if allc != 0:
            count, nv = _clip_loop(poly, count, allc, tmp, clip, eye, var, back, two_sided,
                                   planes, nclip, neye, nvar, nback, nd, nv)
        if count < 3:
            continue
        for e in range(count):
            out[no + e] = poly[e]
        no += count
        source[np_] = p
        np_ += 1
        out_starts[np_] = no
    return (out[:no], out_starts[:np_ + 1], source[:np_], nclip[:nv], neye[:nv], nvar[:nv],
            nback[:nv if two_sided else 1])


@njit(inline="always", **_JIT)
def _triangle_state(tris, codes, state, t):
    """Triangle t inside (1), to be clipped (2) or outside one plane (0), by outcodes."""
    ca, cb, cc = codes[tris[t, 0]], codes[tris[t, 1]], codes[tris[t, 2]]
    s = 0
    if (ca | cb | cc) == 0:
        s = 1
    elif (ca & cb & cc) == 0:
        s = 2
    state[t] = s
    return s


@njit(**_JIT)
def _classify(tris, codes, state):
    """Every triangle's state (_triangle_state); (how many inside, how many to clip)."""
    keep = 0
    nclipped = 0
    for t in range(tris.shape[0]):
        s = _triangle_state(tris, codes, state, t)
        keep += 1 if s == 1 else 0
        nclipped += 1 if s == 2 else 0
    return keep, nclipped


@njit(parallel=True, **_JIT)
def _classify_parallel(tris, codes, state):
    keep = 0
    nclipped = 0
    for t in prange(tris.shape[0]):
        s = _triangle_state(tris, codes, state, t)
        keep += 1 if s == 1 else 0
        nclipped += 1 if s == 2 else 0
    return keep, nclipped


@njit(**_JIT)
def clip_polygons(clip, eye, var, back, two_sided, tris, planes, codes):
    """Clip triangles against the view volume and the user clip planes (planes).

    Returns (tris_out, source, nclip, neye, nvar, nback): output triangles index the
    original vertices (< N) or the new ones (N + j); source[i] is the input triangle."""
    N = clip.shape[0]
    T = tris.shape[0]
    m = 7 + planes.shape[0]
    state = np.empty(T, np.int8)        # 0 reject, 1 inside, 2 clip
    if T >= PARALLEL_ITEMS:
        keep, nclipped = _classify_parallel(tris, codes, state)
    else:
        keep, nclipped = _classify(tris, codes, state)
    cap_v = nclipped * 2 * m + 1
    nclip = np.empty((cap_v, 4), np.float64)
    neye = np.empty((cap_v, 4), np.float64)
    nvar = np.empty((cap_v, var.shape[1]), np.float32)
    nback = np.empty((cap_v if two_sided else 1, back.shape[1]), np.float32)
    nd = np.empty((cap_v, m), np.float64)
    if keep == T:                       # all inside (the usual case): the triangles as they are
        return (tris, np.arange(T), nclip[:0], neye[:0], nvar[:0],
                nback[:0 if two_sided else 1])
    out = np.empty((keep + nclipped * (m + 1), 3), np.int64)
    source = np.empty(keep + nclipped * (m + 1), np.int64)
    poly = np.empty(3 + m + 1, np.int64)
    tmp = np.empty(3 + m + 1, np.int64)
    nv = 0
    no = 0
    for t in range(T):
        if state[t] == 0:
            continue
        if state[t] == 1:
            out[no, 0], out[no, 1], out[no, 2] = tris[t, 0], tris[t, 1], tris[t, 2]
            source[no] = t
            no += 1
            continue
        poly[0], poly[1], poly[2] = tris[t, 0], tris[t, 1], tris[t, 2]
        allc = codes[tris[t, 0]] | codes[tris[t, 1]] | codes[tris[t, 2]]
        count, nv = _clip_loop(poly, 3, allc, tmp, clip, eye, var, back, two_sided, planes,
                               nclip, neye, nvar, nback, nd, nv)
        for e in range(1, count - 1):
            out[no, 0], out[no, 1], out[no, 2] = poly[0], poly[e], poly[e + 1]
            source[no] = t
            no += 1
    return out[:no], source[:no], nclip[:nv], neye[:nv], nvar[:nv], nback[:nv if two_sided else 1]


@njit(**_JIT)
def clip_segments(clip, eye, var, back, two_sided, segs, planes, codes):
    """Clip line segments; returns (segs_out, source, nclip, neye, nvar, nback)."""
    N = clip.shape[0]
    L = segs.shape[0]
    m = 7 + planes.shape[0]
    cap_v = 2 * L + 1
    nclip = np.empty((cap_v, 4), np.float64)
    neye = np.empty((cap_v, 4), np.float64)
    nvar = np.empty((cap_v, var.shape[1]), np.float32)
    nback = np.empty((cap_v if two_sided else 1, back.shape[1]), np.float32)
    nd = np.empty((cap_v, m), np.float64)
    out = np.empty((L, 2), np.int64)
    source = np.empty(L, np.int64)
    nv = 0
    no = 0
    for s in range(L):
        a, b = segs[s, 0], segs[s, 1]
        ca, cb = codes[a], codes[b]
        if (ca & cb) != 0:
            continue
        if (ca | cb) == 0:
            out[no, 0], out[no, 1] = a, b
            source[no] = s
            no += 1
            continue
        t0, t1 = 0.0, 1.0
        ok = True
        for k in range(m):
            da = plane_distance(clip, eye, planes, a, k)
            db = plane_distance(clip, eye, planes, b, k)
            if da < 0.0 and db < 0.0:
                ok = False
                break
            if da < 0.0:
                t0 = max(t0, da / (da - db))
            elif db < 0.0:
                t1 = min(t1, da / (da - db))
            if not (t0 <= t1):
                ok = False
                break
        if not ok:
            continue
        na, nb_ = a, b
        if t0 > 0.0:
            _new_vertex(a, b, t0, clip, eye, var, back, planes, nclip, neye, nvar, nback, nd, nv,
                        two_sided)
            na = N + nv
            nv += 1
        if t1 < 1.0:
            _new_vertex(a, b, t1, clip, eye, var, back, planes, nclip, neye, nvar, nback, nd, nv,
                        two_sided)
            nb_ = N + nv
            nv += 1
        out[no, 0], out[no, 1] = na, nb_
        source[no] = s
        no += 1
    return out[:no], source[:no], nclip[:nv], neye[:nv], nvar[:nv], nback[:nv if two_sided else 1]


def window_coordinates(clip, viewport, depth_range):
    """(n, 4) float64: window x, y, z and 1/w (§2.11.1)."""
    x, y, w, h = viewport
    n, f = depth_range
    clip = np.ascontiguousarray(clip, np.float64)
    out = np.empty((clip.shape[0], 4), np.float64)
    terms = (float(x), float(y), w * 0.5, h * 0.5, (f - n) * 0.5, (f + n) * 0.5)
    if clip.shape[0] >= PARALLEL_ITEMS:
        _window_coordinates_parallel(clip, out, *terms)
    else:
        _window_coordinates(clip, out, *terms)
    return out


@njit(inline="always", **_JIT)
def _window_vertex(clip, out, i, x, y, half_w, half_h, half_depth, mid_depth):
    """The perspective divide and the viewport transform of vertex i."""
    q = 1.0 / clip[i, 3]
    out[i, 0] = (clip[i, 0] * q + 1.0) * half_w + x
    out[i, 1] = (clip[i, 1] * q + 1.0) * half_h + y
    out[i, 2] = clip[i, 2] * q * half_depth + mid_depth
    out[i, 3] = q


@njit(**_JIT)
def _window_coordinates(clip, out, x, y, half_w, half_h, half_depth, mid_depth):
    for i in range(clip.shape[0]):
        _window_vertex(clip, out, i, x, y, half_w, half_h, half_depth, mid_depth)


@njit(parallel=True, **_JIT)
def _window_coordinates_parallel(clip, out, x, y, half_w, half_h, half_depth, mid_depth):
    for i in prange(clip.shape[0]):
        _window_vertex(clip, out, i, x, y, half_w, half_h, half_depth, mid_depth)
