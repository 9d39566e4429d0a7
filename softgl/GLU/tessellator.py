"""The polygon tessellator: gluNewTess ... gluTessEndPolygon, with PyOpenGL's callback style.

How it works (not libGLU's sweep line, but the same region for every winding rule):
1. the contours are projected onto the plane of the tessellation normal (gluTessNormal, or
   the Newell normal of the input; output triangles are counter-clockwise about it);
2. edges are split where they cross (new vertices through the COMBINE callback) or touch;
3. every edge gets the winding numbers of the two faces beside it (one crossing-number count
   per edge, vectorised with NumPy); edges between an inside and an outside face, by the
   winding rule, are the region's boundary;
4. the boundary is traced into loops (outer loops counter-clockwise, holes clockwise), the
   holes are bridged to their outer loop and each piece is cut into triangles by ear clipping.
Triangles go out as GL_TRIANGLES (with edge flags marking boundary edges when an EDGE_FLAG
callback is set); GLU_TESS_BOUNDARY_ONLY gives one GL_LINE_LOOP per boundary loop.
"""
import math

import numpy as np

from softgl.GLU import _gltokens as T
from softgl.GLU.constants import (GLU_BEGIN, GLU_EDGE_FLAG, GLU_END, GLU_ERROR, GLU_INVALID_ENUM,
                                  GLU_INVALID_VALUE, GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA,
                                  GLU_TESS_BOUNDARY_ONLY, GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA,
                                  GLU_TESS_COORD_TOO_LARGE, GLU_TESS_EDGE_FLAG,
                                  GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_END, GLU_TESS_END_DATA,
                                  GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, GLU_TESS_MAX_COORD,
                                  GLU_TESS_MISSING_BEGIN_CONTOUR, GLU_TESS_MISSING_BEGIN_POLYGON,
                                  GLU_TESS_MISSING_END_CONTOUR, GLU_TESS_MISSING_END_POLYGON,
                                  GLU_TESS_NEED_COMBINE_CALLBACK, GLU_TESS_TOLERANCE,
                                  GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA, GLU_TESS_WINDING_ABS_GEQ_TWO,
                                  GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_NONZERO,
                                  GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_POSITIVE,
                                  GLU_TESS_WINDING_RULE, GLU_VERTEX)

_WINDING_RULES = (GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                  GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO)
_CALLBACKS = {GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA,
              GLU_TESS_END, GLU_TESS_END_DATA, GLU_TESS_ERROR, GLU_TESS_ERROR_DATA,
              GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA}
_MAX_COORD = float(GLU_TESS_MAX_COORD)


def inside(rule, w):
    """Whether winding number(s) `w` are inside by the winding rule."""
    if rule == GLU_TESS_WINDING_ODD:
        return (w % 2) != 0
    if rule == GLU_TESS_WINDING_NONZERO:
        return w != 0
    if rule == GLU_TESS_WINDING_POSITIVE:
        return w > 0
    if rule == GLU_TESS_WINDING_NEGATIVE:
        return w < 0
    return np.abs(w) >= 2


class GLUtesselator:
    """Tessellator state (PyOpenGL's GLUtesselator)."""

    def __init__(self):
        self.callbacks = {}
        self.winding_rule = GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.tolerance = 0.0
        self.normal = (0.0, 0.0, 0.0)
        self.polygon = None          # list of contours while between Begin/EndPolygon
        self.contour = None
        self.polygon_data = None

    # PyOpenGL offers these as methods too
    def gluTessVertex(self, location, data=None):
        gluTessVertex(self, location, data)

    def gluTessBeginPolygon(self, data):
        gluTessBeginPolygon(self, data)

    # --- callback helpers
    def _call(self, plain, with_data, *args):
        f = self.callbacks.get(with_data)
        if f is not None:
            return f(*args, self.polygon_data)
        f = self.callbacks.get(plain)
        if f is not None:
            return f(*args)
        return None

    def has(self, plain, with_data):
        return plain in self.callbacks or with_data in self.callbacks

    def error(self, code):
        self._call(GLU_TESS_ERROR, GLU_TESS_ERROR_DATA, code)


GLUtesselatorObj = GLUtesselator
GLUtriangulatorObj = GLUtesselator


def gluNewTess():
    """A new tessellator (winding rule ODD, no callbacks)."""
    return GLUtesselator()


def gluDeleteTess(tess):
    _check(tess).callbacks.clear()


def _check(tess):
    if not isinstance(tess, GLUtesselator):
        raise TypeError("expected a GLUtesselator from gluNewTess(), got %r" % (tess,))
    return tess


def gluTessCallback(tess, which, function):
    """Set (or clear with None) a GLU_TESS_* callback; Python callables as in PyOpenGL."""
    _check(tess)
    which = int(which)
    if which not in _CALLBACKS:
        tess.error(GLU_INVALID_ENUM)
        return None
    if function is not None and not callable(function):
        raise TypeError("Require a callable callback, got: %r" % (function,))
    if function is None:
        tess.callbacks.pop(which, None)
    else:
        tess.callbacks[which] = function
    return function


def gluTessProperty(tess, which, value):
    """GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY or GLU_TESS_TOLERANCE."""
    _check(tess)
    if which == GLU_TESS_WINDING_RULE:
        if int(value) != value or int(value) not in _WINDING_RULES:
            tess.error(GLU_INVALID_VALUE)
            return
        tess.winding_rule = int(value)
    elif which == GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = bool(value)
    elif which == GLU_TESS_TOLERANCE:
        value = float(value)
        if not (0.0 <= value <= 1.0):
            tess.error(GLU_INVALID_VALUE)
            return
        tess.tolerance = value
    else:
        tess.error(GLU_INVALID_ENUM)


def gluGetTessProperty(tess, which, data=None):
    """The value of a tessellator property as a float (PyOpenGL returns a double)."""
    _check(tess)
    if which == GLU_TESS_WINDING_RULE:
        return float(tess.winding_rule)
    if which == GLU_TESS_BOUNDARY_ONLY:
        return float(tess.boundary_only)
    if which == GLU_TESS_TOLERANCE:
        return float(tess.tolerance)
    tess.error(GLU_INVALID_ENUM)
    return 0.0


def gluTessNormal(tess, valueX, valueY, valueZ):
    """The plane normal (0,0,0: compute it from the contours)."""
    _check(tess).normal = (float(valueX), float(valueY), float(valueZ))


def gluTessBeginPolygon(tess, data=None):
    _check(tess)
    if tess.polygon is not None:
        tess.error(GLU_TESS_MISSING_END_POLYGON)
        gluTessEndPolygon(tess)
    tess.polygon, tess.contour, tess.polygon_data = [], None, data


def gluTessBeginContour(tess):
    _check(tess)
    if tess.polygon is None:
        tess.error(GLU_TESS_MISSING_BEGIN_POLYGON)
        gluTessBeginPolygon(tess, None)
    if tess.contour is not None:
        tess.error(GLU_TESS_MISSING_END_CONTOUR)
        gluTessEndContour(tess)
    tess.contour = []


def gluTessVertex(tess, location, data=None):
    """Add a vertex (3 coordinates); `data` (default: the location) goes to the callbacks."""
    _check(tess)
    loc = np.asarray(location, dtype=np.float64).reshape(-1)
    if loc.size != 3:
        raise ValueError("Require 3 doubles for array location, got: %s" % (location,))
    if tess.contour is None:
        tess.error(GLU_TESS_MISSING_BEGIN_CONTOUR)
        gluTessBeginContour(tess)
    if not np.all(np.isfinite(loc)) or np.any(np.abs(loc) > _MAX_COORD):
        tess.error(GLU_TESS_COORD_TOO_LARGE)
        loc = np.clip(np.nan_to_num(loc, nan=0.0), -_MAX_COORD, _MAX_COORD)
    tess.contour.append((loc, location if data is None else data))


def gluTessEndContour(tess):
    _check(tess)
    if tess.contour is None:
        tess.error(GLU_TESS_MISSING_BEGIN_CONTOUR)
        return
    if tess.contour:
        tess.polygon.append(tess.contour)
    tess.contour = None


def gluTessEndPolygon(tess):
    """Tessellate the polygon and report it through the callbacks."""
    _check(tess)
    if tess.polygon is None:
        tess.error(GLU_TESS_MISSING_BEGIN_POLYGON)
        return
    if tess.contour is not None:
        tess.error(GLU_TESS_MISSING_END_CONTOUR)
        gluTessEndContour(tess)
    contours, tess.polygon = tess.polygon, None
    try:
        _tessellate(tess, contours)
    finally:
        tess.polygon_data = None


# old-style interface (GLU 1.1)
def gluBeginPolygon(tess):
    gluTessBeginPolygon(tess, None)
    gluTessBeginContour(tess)


def gluNextContour(tess, type):
    gluTessEndContour(tess)
    gluTessBeginContour(tess)


def gluEndPolygon(tess):
    gluTessEndContour(tess)
    gluTessEndPolygon(tess)


# ---------------------------------------------------------------------------------------------
# The geometry

def plane_basis(points3, normal):
    """Orthonormal (u, v, n) with u x v = n; n from `normal` or the Newell normal."""
    n = np.asarray(normal, dtype=np.float64)
    if not np.any(n):
        n = np.zeros(3)
        for p in points3:
            q = np.roll(p, -1, axis=0)
            n += np.array([np.sum((p[:, 1] - q[:, 1]) * (p[:, 2] + q[:, 2])),
                           np.sum((p[:, 2] - q[:, 2]) * (p[:, 0] + q[:, 0])),
                           np.sum((p[:, 0] - q[:, 0]) * (p[:, 1] + q[:, 1]))])
        if not np.any(n) or not np.all(np.isfinite(n)):
            n = np.array([0.0, 0.0, 1.0])
    n = n / np.linalg.norm(n)
    a = np.eye(3)[int(np.argmin(np.abs(n)))]
    u = np.cross(a, n)
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    return u, v, n


def _cross2(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


class _Mesh:
    """Vertices (2D + 3D + user data) and directed edges of the projected polygon."""

    def __init__(self):
        self.xy, self.xyz, self.data = [], [], []
        self.index = {}

    def add(self, xy, xyz, data):
        key = (float(xy[0]), float(xy[1]))
        k = self.index.get(key)
        if k is None:
            k = len(self.xy)
            self.index[key] = k
            self.xy.append(key)
            self.xyz.append(np.asarray(xyz, dtype=np.float64))
            self.data.append(data)
        return k


def _split_edges(tess, mesh, edges):
    """Split edges at crossings and touching vertices; returns the new directed edge list."""
    if not edges:
        return edges
    xy = np.array(mesh.xy)
    e = np.array(edges)
    a, b = xy[e[:, 0]], xy[e[:, 1]]
    cuts = [[] for _ in edges]             # (t, vertex) per edge
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    n = len(edges)
    for i in range(n):
        cand = np.nonzero((lo[:, 0] <= hi[i, 0]) & (hi[:, 0] >= lo[i, 0]) &
                          (lo[:, 1] <= hi[i, 1]) & (hi[:, 1] >= lo[i, 1]))[0]
        cand = cand[cand > i]
        if cand.size == 0:
            continue
        p, r = a[i], b[i] - a[i]
        q, s = a[cand], b[cand] - a[cand]
        denom = r[0] * s[:, 1] - r[1] * s[:, 0]
        qp = q - p
        for jj, j in enumerate(cand.tolist()):
            ei, ej = edges[i], edges[j]
            shared = set(ei) & set(ej)
            if denom[jj] != 0:
                t = (qp[jj, 0] * s[jj, 1] - qp[jj, 1] * s[jj, 0]) / denom[jj]
                u = (qp[jj, 0] * r[1] - qp[jj, 1] * r[0]) / denom[jj]
                if not (0 <= t <= 1 and 0 <= u <= 1) or shared:
                    continue
                if 0 < t < 1 and 0 < u < 1:
                    k = _intersection_vertex(tess, mesh, ei, ej, t, u, p + t * r)
                    cuts[i].append((t, k))
                    cuts[j].append((u, k))
                elif 0 < t < 1:                       # an endpoint of j touches i
                    cuts[i].append((t, ej[0] if u == 0 else ej[1]))
                elif 0 < u < 1:
                    cuts[j].append((u, ei[0] if t == 0 else ei[1]))
            else:
                # parallel: collinear overlaps split each other at their endpoints
                if abs(qp[jj, 0] * r[1] - qp[jj, 1] * r[0]) > 0:
                    continue
                rr = float(r @ r)
                ss = float(s[jj] @ s[jj])
                if rr == 0 or ss == 0:
                    continue
                for vtx in ej:
                    t = float((xy[vtx] - p) @ r) / rr
                    if 0 < t < 1 and vtx not in ei:
                        cuts[i].append((t, vtx))
                for vtx in ei:
                    uu = float((xy[vtx] - q[jj]) @ s[jj]) / ss
                    if 0 < uu < 1 and vtx not in ej:
                        cuts[j].append((uu, vtx))
    out = []
    for (v0, v1), c in zip(edges, cuts):
        chain = [v0] + [k for _, k in sorted(c)] + [v1]
        for x, y in zip(chain[:-1], chain[1:]):
            if x != y:
                out.append((x, y))
    return out


def _intersection_vertex(tess, mesh, ei, ej, t, u, xy):
    xyz = mesh.xyz[ei[0]] * (1 - t) + mesh.xyz[ei[1]] * t
    key = (float(xy[0]), float(xy[1]))
    if key in mesh.index:
        return mesh.index[key]
    weights = [0.5 * (1 - t), 0.5 * t, 0.5 * (1 - u), 0.5 * u]
    vdata = [mesh.data[ei[0]], mesh.data[ei[1]], mesh.data[ej[0]], mesh.data[ej[1]]]
    if tess.has(GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA):
        data = tess._call(GLU_TESS_COMBINE, GLU_TESS_COMBINE_DATA, tuple(xyz.tolist()), vdata,
                          weights)
    else:
        tess.error(GLU_TESS_NEED_COMBINE_CALLBACK)
        data = None
    return mesh.add(xy, xyz, data)


def edge_windings(xy, edges):
    """For each undirected edge (a<b, net count c for direction a->b), the winding numbers of
    the faces to the left and right of a->b, by crossing counts against all other edges."""
    e = np.array([k for k, _ in edges], dtype=np.int64)
    c = np.array([v for _, v in edges], dtype=np.int64)
    A, B = xy[e[:, 0]], xy[e[:, 1]]
    M = (A + B) / 2
    left = np.zeros(len(e), dtype=np.int64)
    right = np.zeros(len(e), dtype=np.int64)
    horizontal = A[:, 1] == B[:, 1]
    for axis in (0, 1):
        sel = np.nonzero(horizontal if axis == 1 else ~horizontal)[0]
        if sel.size == 0:
            continue
        # ray from M towards +x (axis 0) or +y (axis 1, horizontal edges): swap coordinates
        P = M[sel][:, ::-1] if axis else M[sel]
        a2 = A[:, ::-1] if axis else A
        b2 = B[:, ::-1] if axis else B
        for start in range(0, sel.size, 512):
            idx = sel[start:start + 512]
            p = P[start:start + 512]
            ay, by = a2[None, :, 1], b2[None, :, 1]
            py = p[:, None, 1]
            up = (ay <= py) & (by > py)
            down = (by <= py) & (ay > py)
            with np.errstate(all="ignore"):
                xcross = a2[None, :, 0] + (py - ay) * (b2[None, :, 0] - a2[None, :, 0]) / (by - ay)
            right_of = xcross > p[:, None, 0]
            contrib = np.where(up & right_of, 1, 0) - np.where(down & right_of, 1, 0)
            contrib = contrib * c[None, :]
            contrib[np.arange(idx.size), idx] = 0           # the edge itself
            w = contrib.sum(axis=1)
            # a point just beside the edge on the -ray side crosses the edge itself
            ya, yb = a2[idx, 1], b2[idx, 1]
            sign = np.where(yb > ya, 1, -1) * c[idx]
            w_minus, w_plus = w + sign, w
            # the left of a->b: for the +x ray and an upward edge that is the -x side
            upward = yb > ya
            if axis == 0:
                left[idx] = np.where(upward, w_minus, w_plus)
                right[idx] = np.where(upward, w_plus, w_minus)
            else:   # coordinates swapped (a mirror): windings change sign, sides exchange
                left[idx] = -np.where(upward, w_plus, w_minus)
                right[idx] = -np.where(upward, w_minus, w_plus)
    return left, right


def _trace_loops(xy, boundary):
    """Boundary edges (region on the left) -> closed vertex loops, turning most left."""
    out = {}
    for a, b in boundary:
        out.setdefault(a, []).append(b)
    used = set()
    loops = []
    for start in boundary:
        if start in used:
            continue
        loop = [start[0]]
        a, b = start
        used.add(start)
        guard = 0
        while b != start[0] and guard <= len(boundary):
            guard += 1
            loop.append(b)
            din = (xy[b][0] - xy[a][0], xy[b][1] - xy[a][1])
            best, best_turn = None, -10.0
            for c in out.get(b, []):
                if (b, c) in used:
                    continue
                dout = (xy[c][0] - xy[b][0], xy[c][1] - xy[b][1])
                turn = math.atan2(din[0] * dout[1] - din[1] * dout[0],
                                  din[0] * dout[0] + din[1] * dout[1])
                if turn > best_turn:
                    best, best_turn = c, turn
            if best is None:
                break
            used.add((b, best))
            a, b = b, best
        if len(loop) >= 3:
            loops.append(loop)
    return loops


def _area(xy, loop):
    p = xy[loop]
    q = np.roll(p, -1, axis=0)
    return 0.5 * float(np.sum(p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]))


def _point_in(xy, loop, pt):
    p = xy[loop]
    q = np.roll(p, -1, axis=0)
    cond = (p[:, 1] > pt[1]) != (q[:, 1] > pt[1])
    with np.errstate(all="ignore"):
        xs = p[:, 0] + (pt[1] - p[:, 1]) * (q[:, 0] - p[:, 0]) / (q[:, 1] - p[:, 1])
    return bool(np.count_nonzero(cond & (xs > pt[0])) % 2)


def _bridge_holes(xy, outer, holes):
    """Splice holes into the outer loop through mutually visible vertex pairs."""
    poly = list(outer)
    for hole in sorted(holes, key=lambda h: -max(xy[v][0] for v in h)):
        m_i = max(range(len(hole)), key=lambda i: (xy[hole[i]][0], -xy[hole[i]][1]))
        M = xy[hole[m_i]]
        best, best_x = None, math.inf
        n = len(poly)
        for i in range(n):
            p, q = xy[poly[i]], xy[poly[(i + 1) % n]]
            if (p[1] > M[1]) == (q[1] > M[1]) and not (p[1] == M[1] or q[1] == M[1]):
                continue
            if p[1] == q[1]:
                if p[1] == M[1] and max(p[0], q[0]) >= M[0]:
                    x = min(v for v in (p[0], q[0]) if v >= M[0]) if min(p[0], q[0]) >= M[0] \
                        else M[0]
                    cand = i if p[0] <= q[0] else (i + 1) % n
                    if x < best_x:
                        best, best_x = cand, x
                continue
            x = p[0] + (M[1] - p[1]) * (q[0] - p[0]) / (q[1] - p[1])
            if x >= M[0] and x < best_x:
                best_x = x
                best = i if p[0] > q[0] else (i + 1) % n
        if best is None:
            best = min(range(n), key=lambda i: (xy[poly[i]][0] - M[0]) ** 2
                       + (xy[poly[i]][1] - M[1]) ** 2)
        else:
            # a reflex vertex inside the triangle (M, I, P) may block the view: take the one
            # with the smallest angle to the ray
            P = xy[poly[best]]
            I = (best_x, M[1])
            tri = (M, I, P) if P[1] < M[1] else (M, P, I)
            bestang = None
            for i in range(n):
                v = xy[poly[i]]
                if i == best or v[0] < M[0]:
                    continue
                if _in_triangle(tri[0], tri[1], tri[2], v):
                    ang = abs(math.atan2(v[1] - M[1], v[0] - M[0]))
                    if bestang is None or ang < bestang:
                        bestang, best = ang, i
        rot = hole[m_i:] + hole[:m_i]
        poly = poly[:best + 1] + rot + [rot[0]] + poly[best:]
    return poly


def _in_triangle(a, b, c, p):
    d1, d2, d3 = _cross2(a, b, p), _cross2(b, c, p), _cross2(c, a, p)
    neg = d1 < 0 or d2 < 0 or d3 < 0
    pos = d1 > 0 or d2 > 0 or d3 > 0
    return not (neg and pos)


def _ear_clip(xy, poly):
    """Triangulate a (weakly) simple counter-clockwise polygon given as a vertex list."""
    tris = []
    idx = list(poly)
    guard = 0
    while len(idx) > 3 and guard < 10 * len(poly) * len(poly) + 100:
        guard += 1
        n = len(idx)
        clipped = False
        for i in range(n):
            a, b, c = idx[i - 1], idx[i], idx[(i + 1) % n]
            pa, pb, pc = xy[a], xy[b], xy[c]
            cr = _cross2(pa, pb, pc)
            if cr <= 0:
                continue
            ok = True
            for v in idx:
                if v in (a, b, c):
                    continue
                pv = xy[v]
                if (pv[0] == pa[0] and pv[1] == pa[1]) or (pv[0] == pb[0] and pv[1] == pb[1]) \
                        or (pv[0] == pc[0] and pv[1] == pc[1]):
                    continue
                if _in_triangle(pa, pb, pc, pv):
                    ok = False
                    break
            if ok:
                tris.append((a, b, c))
                del idx[i]
                clipped = True
                break
        if clipped:
            continue
        # no ear: drop a degenerate (collinear or repeated) vertex, else force the most convex
        n = len(idx)
        crs = [_cross2(xy[idx[i - 1]], xy[idx[i]], xy[idx[(i + 1) % n]]) for i in range(n)]
        zero = [i for i in range(n) if crs[i] == 0]
        if zero:
            del idx[zero[0]]
            continue
        i = max(range(n), key=lambda k: crs[k])
        if crs[i] > 0:
            tris.append((idx[i - 1], idx[i], idx[(i + 1) % n]))
        del idx[i]
    if len(idx) == 3 and _cross2(xy[idx[0]], xy[idx[1]], xy[idx[2]]) > 0:
        tris.append(tuple(idx))
    return tris


def triangulate_region(xy, directed_edges, rule):
    """(loops, triangles, boundary edge set) of the region the winding rule selects."""
    net = {}
    for a, b in directed_edges:
        if a == b:
            continue
        key = (a, b) if a < b else (b, a)
        net[key] = net.get(key, 0) + (1 if a < b else -1)
    edges = [(k, v) for k, v in net.items() if v != 0]
    if not edges:
        return [], [], set()
    left, right = edge_windings(xy, edges)
    inl, inr = inside(rule, left), inside(rule, right)
    boundary = []
    for (key, _), l_in, r_in in zip(edges, inl, inr):
        if l_in and not r_in:
            boundary.append(key)
        elif r_in and not l_in:
            boundary.append((key[1], key[0]))
    loops = _trace_loops(xy, boundary)
    outers, holes = [], []
    for loop in loops:
        ar = _area(xy, loop)
        if ar > 0:
            outers.append((ar, loop))
        elif ar < 0:
            holes.append(loop)
    groups = {i: [] for i in range(len(outers))}
    for hole in holes:
        a, b = xy[hole[0]], xy[hole[1]]
        d = b - a
        length = math.hypot(d[0], d[1])
        # a point just outside the hole, on the region side (left of the hole's edge)
        pt = (a + b) / 2 + np.array([-d[1], d[0]]) / max(length, 1e-300) * length * 1e-6
        owner = None
        for i, (ar, outer) in enumerate(outers):
            if _point_in(xy, outer, pt) and (owner is None or ar < outers[owner][0]):
                owner = i
        if owner is not None:
            groups[owner].append(hole)
    tris = []
    for i, (_, outer) in enumerate(outers):
        poly = _bridge_holes(xy, outer, groups[i]) if groups[i] else outer
        tris.extend(_ear_clip(xy, poly))
    bset = set(boundary)
    return [lp for _, lp in outers] + holes, tris, bset


def _tessellate(tess, contours):
    pts3 = [np.array([p for p, _ in c]) for c in contours if len(c) > 0]
    if not pts3:
        return
    u, v, _ = plane_basis(pts3, tess.normal)
    mesh = _Mesh()
    edges = []
    for c in contours:
        ids = []
        for loc, data in c:
            k = mesh.add((float(loc @ u), float(loc @ v)), loc, data)
            if not ids or ids[-1] != k:
                ids.append(k)
        if len(ids) > 1 and ids[0] == ids[-1]:
            ids.pop()
        if len(ids) >= 2:
            edges.extend(zip(ids, ids[1:] + ids[:1]))
    edges = _split_edges(tess, mesh, edges)
    xy = np.array(mesh.xy, dtype=np.float64)
    loops, tris, bset = triangulate_region(xy, edges, tess.winding_rule)
    B = (GLU_TESS_BEGIN, GLU_TESS_BEGIN_DATA)
    V = (GLU_TESS_VERTEX, GLU_TESS_VERTEX_DATA)
    E = (GLU_TESS_END, GLU_TESS_END_DATA)
    F = (GLU_TESS_EDGE_FLAG, GLU_TESS_EDGE_FLAG_DATA)
    if tess.boundary_only:
        for loop in loops:
            tess._call(*B, T.GL_LINE_LOOP)
            for k in loop:
                tess._call(*V, mesh.data[k])
            tess._call(*E)
        return
    if not tris:
        return
    flags = tess.has(*F)
    tess._call(*B, T.GL_TRIANGLES)
    current = None
    for tri in tris:
        for j in range(3):
            if flags:
                edge = (tri[j], tri[(j + 1) % 3])
                on = edge in bset
                if on != current:
                    tess._call(*F, bool(on))
                    current = on
            tess._call(*V, mesh.data[tri[j]])
    tess._call(*E)
