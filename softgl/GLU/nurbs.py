"""NURBS curves and surfaces: gluNewNurbsRenderer, gluNurbsCurve, gluNurbsSurface, trimming.

Evaluation is the B-spline basis by de Boor's recurrence, vectorised over all sample
parameters at once (rational control points in homogeneous form, divided after). Sampling:
GLU_DOMAIN_DISTANCE uses GLU_U_STEP/GLU_V_STEP samples per unit of parameter; the other
methods use a fixed subdivision per knot span derived from GLU_SAMPLING_TOLERANCE (not
libGLU's screen-space adaptive subdivision, so vertex counts differ from libGLU).
Surfaces are emitted as GL_QUAD_STRIP bands with normals (GLU_FILL) or line grids
(GLU_OUTLINE_POLYGON / GLU_OUTLINE_PATCH); with GLU_NURBS_TESSELLATOR the primitives go to
the GLU_NURBS_BEGIN/VERTEX/NORMAL/END callbacks instead of GL. Trimming loops (gluPwlCurve and
trim-space gluNurbsCurve) cut the parameter domain; cells crossing a trim are clipped with the
polygon tessellator.
"""
import math

import numpy as np

from softgl.GLU import _gltokens as T
from softgl.GLU._backend import gl
from softgl.GLU.constants import (GLU_AUTO_LOAD_MATRIX, GLU_CULLING, GLU_DISPLAY_MODE,
                                  GLU_DOMAIN_DISTANCE, GLU_FILL, GLU_INVALID_ENUM,
                                  GLU_INVALID_VALUE, GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3,
                                  GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA, GLU_NURBS_COLOR,
                                  GLU_NURBS_COLOR_DATA, GLU_NURBS_END, GLU_NURBS_END_DATA,
                                  GLU_NURBS_ERROR, GLU_NURBS_ERROR1, GLU_NURBS_MODE,
                                  GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA, GLU_NURBS_RENDERER,
                                  GLU_NURBS_TESSELLATOR, GLU_NURBS_TEXTURE_COORD,
                                  GLU_NURBS_TEXTURE_COORD_DATA, GLU_NURBS_VERTEX,
                                  GLU_NURBS_VERTEX_DATA, GLU_OBJECT_PARAMETRIC_ERROR,
                                  GLU_OBJECT_PATH_LENGTH, GLU_OUTLINE_PATCH, GLU_OUTLINE_POLYGON,
                                  GLU_PARAMETRIC_ERROR, GLU_PARAMETRIC_TOLERANCE, GLU_PATH_LENGTH,
                                  GLU_SAMPLING_METHOD, GLU_SAMPLING_TOLERANCE, GLU_U_STEP,
                                  GLU_V_STEP)

MAX_ORDER = 8
MAX_SAMPLES = 4096
_GEOMETRY = {T.GL_MAP1_VERTEX_3: 3, T.GL_MAP1_VERTEX_4: 4, T.GL_MAP2_VERTEX_3: 3,
             T.GL_MAP2_VERTEX_4: 4}


class GLUnurbs:
    """NURBS renderer state (PyOpenGL's GLUnurbs)."""

    def __init__(self):
        self.props = {GLU_SAMPLING_TOLERANCE: 50.0, GLU_PARAMETRIC_TOLERANCE: 0.5,
                      GLU_DISPLAY_MODE: float(GLU_FILL), GLU_CULLING: 0.0,
                      GLU_AUTO_LOAD_MATRIX: 1.0, GLU_SAMPLING_METHOD: float(GLU_PATH_LENGTH),
                      GLU_U_STEP: 100.0, GLU_V_STEP: 100.0,
                      GLU_NURBS_MODE: float(GLU_NURBS_RENDERER)}
        self.callbacks = {}
        self.user_data = None
        self.state = None            # "curve", "surface", "trim"
        self.pending = []            # curves / surface of the current block
        self.trims = []              # trimming loops (arrays of (u, v))
        self.trim_loop = None

    def error(self, code):
        f = self.callbacks.get(GLU_NURBS_ERROR)
        if f is not None:
            f(code)

    def call(self, plain, with_data, *args):
        f = self.callbacks.get(with_data)
        if f is not None:
            return f(*args, self.user_data)
        f = self.callbacks.get(plain)
        if f is not None:
            return f(*args)
        return None


GLUnurbsObj = GLUnurbs


def gluNewNurbsRenderer():
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb):
    nurb.callbacks.clear()


def gluNurbsProperty(nurb, property, value):
    """Set GLU_SAMPLING_TOLERANCE, GLU_DISPLAY_MODE, GLU_CULLING, GLU_U_STEP, ..."""
    if property not in nurb.props:
        nurb.error(GLU_INVALID_ENUM)
        return
    value = float(value)
    if not math.isfinite(value) or (property in (GLU_SAMPLING_TOLERANCE, GLU_U_STEP, GLU_V_STEP,
                                                 GLU_PARAMETRIC_TOLERANCE) and value <= 0):
        nurb.error(GLU_INVALID_VALUE)
        return
    if property == GLU_DISPLAY_MODE and int(value) not in (GLU_FILL, GLU_OUTLINE_POLYGON,
                                                           GLU_OUTLINE_PATCH):
        nurb.error(GLU_INVALID_VALUE)
        return
    if property == GLU_SAMPLING_METHOD and int(value) not in (
            GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE, GLU_OBJECT_PATH_LENGTH,
            GLU_OBJECT_PARAMETRIC_ERROR):
        nurb.error(GLU_INVALID_VALUE)
        return
    nurb.props[property] = value


def gluGetNurbsProperty(nurb, property, data=None):
    if property not in nurb.props:
        nurb.error(GLU_INVALID_ENUM)
        return 0.0
    return nurb.props[property]


def gluNurbsCallback(nurb, which, function):
    """GLU_NURBS_ERROR, and the GLU_NURBS_TESSELLATOR callbacks (BEGIN, VERTEX, NORMAL, ...)."""
    if function is not None and not callable(function):
        raise TypeError("Require a callable callback, got: %r" % (function,))
    if function is None:
        nurb.callbacks.pop(int(which), None)
    else:
        nurb.callbacks[int(which)] = function
    return function


def gluNurbsCallbackData(nurb, userData):
    nurb.user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    """Accepted for compatibility; sampling here does not depend on the matrices."""


# ---------------------------------------------------------------------------------------------
# B-spline evaluation

def basis(knots, order, params):
    """B-spline basis values N[i, k] for every parameter (rows) and control point (cols),
    by de Boor's recurrence; the last knot span is closed so that u = u_max is covered."""
    knots = np.asarray(knots, dtype=np.float64)
    u = np.asarray(params, dtype=np.float64)
    n_ctrl = len(knots) - order
    m = len(knots) - 1
    N = np.zeros((u.size, m), dtype=np.float64)
    for i in range(m):
        N[:, i] = (knots[i] <= u) & (u < knots[i + 1])
    last = np.nonzero(knots[:-1] < knots[1:])[0]
    if last.size:
        j = last[-1]
        N[u == knots[j + 1], :] = 0.0
        N[u == knots[j + 1], j] = 1.0
    for k in range(2, order + 1):
        Nk = np.zeros((u.size, m - k + 1))
        for i in range(m - k + 1):
            d1 = knots[i + k - 1] - knots[i]
            d2 = knots[i + k] - knots[i + 1]
            term = np.zeros(u.size)
            if d1 > 0:
                term += (u - knots[i]) / d1 * N[:, i]
            if d2 > 0:
                term += (knots[i + k] - u) / d2 * N[:, i + 1]
            Nk[:, i] = term
        N = Nk
    return N[:, :n_ctrl]


def _check_curve(nurb, knots, order, n_ctrl):
    if order < 1 or order > MAX_ORDER:
        nurb.error(GLU_NURBS_ERROR1)
        return False
    if len(knots) < 2 * order or n_ctrl < order or np.any(np.diff(knots) < 0) \
            or not np.all(np.isfinite(knots)) or knots[order - 1] >= knots[n_ctrl]:
        nurb.error(GLU_NURBS_ERROR1 + 1)
        return False
    return True


def _samples(nurb, knots, order, n_ctrl, step_prop):
    lo, hi = float(knots[order - 1]), float(knots[n_ctrl])
    if int(nurb.props[GLU_SAMPLING_METHOD]) == GLU_DOMAIN_DISTANCE:
        n = int(math.ceil((hi - lo) * nurb.props[step_prop]))
    else:
        spans = int(np.count_nonzero(np.diff(knots[order - 1:n_ctrl + 1]) > 0))
        per = max(2, int(math.ceil(400.0 / nurb.props[GLU_SAMPLING_TOLERANCE])))
        n = spans * per
    n = max(1, min(n, MAX_SAMPLES))
    return np.linspace(lo, hi, n + 1)


def _homogeneous(points, dim):
    p = np.asarray(points, dtype=np.float64)[..., :dim]
    if dim == 4:
        w = p[..., 3:4]
        with np.errstate(all="ignore"):
            return p[..., :3] / w
    return p


# ---------------------------------------------------------------------------------------------
# Curves

def gluBeginCurve(nurb):
    nurb.state, nurb.pending = "curve", []


def gluNurbsCurve(nurb, knots, control, type, *rest):
    """A NURBS curve: knots, control points (n x stride array), map type (GL_MAP1_VERTEX_3/4,
    or GLU_MAP1_TRIM_2/3 inside a trim). PyOpenGL's form; order = len(knots) - len(control)."""
    knots = np.asarray(knots, dtype=np.float64).reshape(-1)
    ctrl = np.asarray(control, dtype=np.float64)
    if ctrl.ndim == 1:
        ctrl = ctrl.reshape(-1, 1)
    order = len(knots) - len(ctrl)
    if not _check_curve(nurb, knots, order, len(ctrl)):
        return
    if nurb.state == "trim":
        if type not in (GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3):
            nurb.error(GLU_INVALID_ENUM)
            return
        dim = 2 if type == GLU_MAP1_TRIM_2 else 3
        us = _samples(nurb, knots, order, len(ctrl), GLU_U_STEP)
        pts = basis(knots, order, us) @ ctrl[:, :dim]
        if dim == 3:
            pts = pts[:, :2] / pts[:, 2:3]
        nurb.trim_loop.extend(pts.tolist())
        return
    nurb.pending.append((knots, order, ctrl, int(type)))


def gluEndCurve(nurb):
    curves, nurb.pending, nurb.state = nurb.pending, [], None
    for knots, order, ctrl, type in curves:
        dim = _GEOMETRY.get(type)
        if dim is None:
            continue            # colour / normal / texture maps only modify the geometry's
        us = _samples(nurb, knots, order, len(ctrl), GLU_U_STEP)
        pts = _homogeneous(basis(knots, order, us) @ ctrl[:, :dim], dim)
        _emit(nurb, [(T.GL_LINE_STRIP, pts, None)])


def _emit(nurb, prims):
    tess = int(nurb.props[GLU_NURBS_MODE]) == GLU_NURBS_TESSELLATOR
    for mode, pts, normals in prims:
        if tess:
            nurb.call(GLU_NURBS_BEGIN, GLU_NURBS_BEGIN_DATA, mode)
            for k, p in enumerate(pts.tolist()):
                if normals is not None:
                    nurb.call(GLU_NURBS_NORMAL, GLU_NURBS_NORMAL_DATA, normals[k].tolist())
                nurb.call(GLU_NURBS_VERTEX, GLU_NURBS_VERTEX_DATA, p)
            nurb.call(GLU_NURBS_END, GLU_NURBS_END_DATA)
            continue
        gl.glBegin(mode)
        pl = pts.tolist()
        nl = normals.tolist() if normals is not None else None
        for k, p in enumerate(pl):
            if nl is not None:
                gl.glNormal3f(*nl[k])
            gl.glVertex3f(*p)
        gl.glEnd()


# ---------------------------------------------------------------------------------------------
# Surfaces and trimming

def gluBeginSurface(nurb):
    nurb.state, nurb.pending, nurb.trims = "surface", [], []


def gluNurbsSurface(nurb, sKnots, tKnots, control, type, *rest):
    """A NURBS surface (PyOpenGL's form: control is an (ns, nt, stride) array)."""
    sk = np.asarray(sKnots, dtype=np.float64).reshape(-1)
    tk = np.asarray(tKnots, dtype=np.float64).reshape(-1)
    ctrl = np.asarray(control, dtype=np.float64)
    if ctrl.ndim != 3:
        nurb.error(GLU_INVALID_VALUE)
        return
    so, to = len(sk) - ctrl.shape[0], len(tk) - ctrl.shape[1]
    if not (_check_curve(nurb, sk, so, ctrl.shape[0]) and _check_curve(nurb, tk, to, ctrl.shape[1])):
        return
    nurb.pending.append((sk, so, tk, to, ctrl, int(type)))


def gluBeginTrim(nurb):
    nurb.state, nurb.trim_loop = "trim", []


def gluPwlCurve(nurb, data, type, *rest):
    """A piecewise-linear trimming curve ((u, v) or (u, v, w) points)."""
    dim = 2 if type == GLU_MAP1_TRIM_2 else 3 if type == GLU_MAP1_TRIM_3 else None
    if dim is None:
        nurb.error(GLU_INVALID_ENUM)
        return
    pts = np.asarray(data, dtype=np.float64).reshape(-1, dim)
    if dim == 3:
        pts = pts[:, :2] / pts[:, 2:3]
    nurb.trim_loop.extend(pts.tolist())


def gluEndTrim(nurb):
    loop, nurb.trim_loop, nurb.state = nurb.trim_loop, None, "surface"
    pts = []
    for p in loop or []:
        if not pts or p != pts[-1]:
            pts.append(p)
    if len(pts) > 1 and pts[0] == pts[-1]:
        pts.pop()
    if len(pts) >= 3:
        nurb.trims.append(np.array(pts))


def _surface_points(sk, so, tk, to, ctrl, dim, us, vs):
    Bu, Bv = basis(sk, so, us), basis(tk, to, vs)
    P = np.einsum("ai,ijk,bj->abk", Bu, ctrl[:, :, :dim], Bv)
    return _homogeneous(P, dim)


def gluEndSurface(nurb):
    surfaces, nurb.pending, nurb.state = nurb.pending, [], None
    trims, nurb.trims = nurb.trims, []
    for sk, so, tk, to, ctrl, type in surfaces:
        dim = _GEOMETRY.get(type)
        if dim is None:
            continue
        us = _samples(nurb, sk, so, ctrl.shape[0], GLU_U_STEP)
        vs = _samples(nurb, tk, to, ctrl.shape[1], GLU_V_STEP)
        _draw_surface(nurb, sk, so, tk, to, ctrl, dim, us, vs, trims)


def _normals(sk, so, tk, to, ctrl, dim, us, vs):
    """Unit normals from central differences of the surface in parameter space."""
    hu = 1e-6 * max(1.0, float(sk[-1] - sk[0]))
    hv = 1e-6 * max(1.0, float(tk[-1] - tk[0]))
    lo_u, hi_u = sk[so - 1], sk[ctrl.shape[0]]
    lo_v, hi_v = tk[to - 1], tk[ctrl.shape[1]]
    du = (_surface_points(sk, so, tk, to, ctrl, dim, np.minimum(us + hu, hi_u), vs)
          - _surface_points(sk, so, tk, to, ctrl, dim, np.maximum(us - hu, lo_u), vs))
    dv = (_surface_points(sk, so, tk, to, ctrl, dim, us, np.minimum(vs + hv, hi_v))
          - _surface_points(sk, so, tk, to, ctrl, dim, us, np.maximum(vs - hv, lo_v)))
    n = np.cross(du, dv)
    length = np.linalg.norm(n, axis=-1, keepdims=True)
    with np.errstate(all="ignore"):
        return np.where(length > 0, n / length, 0.0)


def _draw_surface(nurb, sk, so, tk, to, ctrl, dim, us, vs, trims):
    mode = int(nurb.props[GLU_DISPLAY_MODE])
    P = _surface_points(sk, so, tk, to, ctrl, dim, us, vs)
    if mode == GLU_OUTLINE_PATCH:
        prims = [(T.GL_LINE_STRIP, P[:, j], None) for j in (0, len(vs) - 1)]
        prims += [(T.GL_LINE_STRIP, P[i, :], None) for i in (0, len(us) - 1)]
        _emit(nurb, prims)
        return
    if mode == GLU_OUTLINE_POLYGON and not trims:
        prims = [(T.GL_LINE_STRIP, P[:, j], None) for j in range(len(vs))]
        prims += [(T.GL_LINE_STRIP, P[i, :], None) for i in range(len(us))]
        _emit(nurb, prims)
        return
    N = _normals(sk, so, tk, to, ctrl, dim, us, vs)
    if not trims:
        prims = []
        for i in range(len(us) - 1):
            pts = np.empty((2 * len(vs), 3))
            nrm = np.empty((2 * len(vs), 3))
            pts[0::2], pts[1::2] = P[i + 1], P[i]
            nrm[0::2], nrm[1::2] = N[i + 1], N[i]
            prims.append((T.GL_QUAD_STRIP, pts, nrm))
        _emit(nurb, prims)
        return
    _draw_trimmed(nurb, sk, so, tk, to, ctrl, dim, us, vs, P, N, trims, mode)


def _draw_trimmed(nurb, sk, so, tk, to, ctrl, dim, us, vs, P, N, trims, mode):
    from softgl.GLU.tessellator import triangulate_region, _point_in
    loops = list(trims)
    area = sum(0.5 * float(np.sum(lp[:, 0] * np.roll(lp[:, 1], -1) - np.roll(lp[:, 0], -1) * lp[:, 1]))
               for lp in loops)
    if area < 0:      # only holes given: the whole domain is the outer boundary
        loops.insert(0, np.array([[us[0], vs[0]], [us[-1], vs[0]], [us[-1], vs[-1]], [us[0], vs[-1]]]))

    def winding(p):
        w = 0
        for lp in loops:
            a = lp - p
            ang = np.arctan2(a[:, 1], a[:, 0])
            d = (np.diff(np.append(ang, ang[0])) + np.pi) % (2 * np.pi) - np.pi
            w += int(round(d.sum() / (2 * np.pi)))
        return w

    tris_uv = []
    all_pts = np.vstack(loops)
    for i in range(len(us) - 1):
        for j in range(len(vs) - 1):
            u0, u1, v0, v1 = us[i], us[i + 1], vs[j], vs[j + 1]
            crosses = np.any((all_pts[:, 0] >= u0) & (all_pts[:, 0] <= u1)
                             & (all_pts[:, 1] >= v0) & (all_pts[:, 1] <= v1))
            if not crosses:
                corners = [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
                ins = [winding(np.array(c)) > 0 for c in corners]
                centre_in = winding(np.array(((u0 + u1) / 2, (v0 + v1) / 2))) > 0
                if all(ins) and centre_in:
                    tris_uv += [((u0, v0), (u1, v0), (u1, v1)), ((u0, v0), (u1, v1), (u0, v1))]
                    continue
                if not any(ins) and not centre_in:
                    # a trim loop may still pass through without a vertex inside the cell
                    if not _loops_cross_cell(loops, u0, u1, v0, v1):
                        continue
            tris_uv += _clip_cell(loops, u0, u1, v0, v1, triangulate_region)
    if not tris_uv:
        return
    uv = np.array(tris_uv).reshape(-1, 2)
    pts = np.array([_surface_points(sk, so, tk, to, ctrl, dim, [a], [b])[0, 0] for a, b in uv])
    nrm = np.array([_normals(sk, so, tk, to, ctrl, dim, np.array([a]), np.array([b]))[0, 0]
                    for a, b in uv])
    if mode == GLU_OUTLINE_POLYGON:
        prims = [(T.GL_LINE_LOOP, pts[k:k + 3], None) for k in range(0, len(pts), 3)]
    else:
        prims = [(T.GL_TRIANGLES, pts, nrm)]
    _emit(nurb, prims)


def _loops_cross_cell(loops, u0, u1, v0, v1):
    for lp in loops:
        a, b = lp, np.roll(lp, -1, axis=0)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        if np.any((lo[:, 0] <= u1) & (hi[:, 0] >= u0) & (lo[:, 1] <= v1) & (hi[:, 1] >= v0)):
            return True
    return False


def _clip_cell(loops, u0, u1, v0, v1, triangulate_region):
    """Triangles of (cell ∩ trimmed region): winding >= 2 of the cell plus the trim loops."""
    from softgl.GLU.constants import GLU_TESS_WINDING_ABS_GEQ_TWO
    pts, edges = [], []
    index = {}

    def vid(p):
        key = (float(p[0]), float(p[1]))
        if key not in index:
            index[key] = len(pts)
            pts.append(key)
        return index[key]

    for poly in [np.array([[u0, v0], [u1, v0], [u1, v1], [u0, v1]])] + loops:
        ids = [vid(p) for p in poly]
        edges += list(zip(ids, ids[1:] + ids[:1]))

    class _Quiet:
        def has(self, *a):
            return True

        def _call(self, *a):
            return None

        def error(self, code):
            pass

    from softgl.GLU.tessellator import _Mesh, _split_edges
    mesh = _Mesh()
    for p in pts:
        mesh.add(p, np.array([p[0], p[1], 0.0]), None)
    edges = _split_edges(_Quiet(), mesh, edges)
    xy = np.array(mesh.xy)
    _, tris, _ = triangulate_region(xy, edges, GLU_TESS_WINDING_ABS_GEQ_TWO)
    return [tuple(tuple(xy[k]) for k in t) for t in tris]
