"""Evaluators (§5.1): glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2,
glEvalMesh1/2, glGetMap.

glMap1f/glMap2f take PyOpenGL's short form -- glMap1f(target, u1, u2, points) with points
shaped (order, k) and glMap2f(target, u1, u2, v1, v2, points) shaped (uorder, vorder, k),
the strides following from the shape -- or the C form with explicit strides and orders
(6 or 10 arguments).  glGetMap{f,d,i}v(target, query[, v]) returns the values (and fills
v when given, PyOpenGL's calling convention).  Errors and their order are Mesa's: domain,
order and a missing array (GL_INVALID_VALUE) before the target (GL_INVALID_ENUM) before
the strides (GL_INVALID_VALUE); a map defined while the active texture unit is not 0 is
GL_INVALID_OPERATION (GL 1.3, §2.7 / F.2.13).
"""
import ctypes
import functools

import numpy as np

from softgl.engine import context as _cx
from softgl.engine import display_list as _dl
from softgl.engine import evaluators as EV
from softgl.engine import immediate as _im
from softgl.engine import state as S
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                command, fail, touch, values)

__all__ = ["glMap1f", "glMap1d", "glMap2f", "glMap2d", "glMapGrid1f", "glMapGrid1d",
           "glMapGrid2f", "glMapGrid2d", "glEvalCoord1f", "glEvalCoord1d", "glEvalCoord1fv",
           "glEvalCoord1dv", "glEvalCoord2f", "glEvalCoord2d", "glEvalCoord2fv",
           "glEvalCoord2dv", "glEvalPoint1", "glEvalPoint2", "glEvalMesh1", "glEvalMesh2",
           "glGetMapfv", "glGetMapdv", "glGetMapiv"]


def _points_array(points):
    """Control points as an array keeping their shape (which gives PyOpenGL's strides)."""
    if points is None:
        return None
    if isinstance(points, ctypes.Array):
        return np.ctypeslib.as_array(points).astype(np.float64)
    if isinstance(points, (bytes, bytearray, memoryview)):
        return values(points, dtype=None)
    return np.asarray(points, np.float64)


def _control_points(flat, order_strides, k):
    """Gather control points from a flat array: order_strides ((order, stride), ...) per
    axis; raises ValueError when the array is too short for them."""
    need = sum((o - 1) * s for o, s in order_strides) + k
    if flat.size < need:
        raise ValueError("evaluator control points: %d values given, the orders and "
                         "strides need %d" % (flat.size, need))
    idx = np.zeros(1, np.int64)
    for order, stride in order_strides:
        idx = (idx[..., None] + stride * np.arange(order)).reshape(idx.shape + (order,))
    idx = idx.reshape(idx.shape[1:]) if idx.shape[0] == 1 else idx
    pts = flat[idx[..., None] + np.arange(k)]
    # stored as the single-precision values Mesa keeps (glMap*d converts as well)
    with np.errstate(over="ignore", invalid="ignore"):
        return pts.astype(np.float32).astype(np.float64)


# ---------------------------------------------------------------------------- glMap1
@command()
def _map1(target, u1, u2, stride, order, flat, op):
    ctx = _cx.get()
    args = (target, u1, u2, stride, order)
    if u1 == u2:
        fail(GL_INVALID_VALUE, op, args)
        return
    if order < 1 or order > S.MAX_EVAL_ORDER:
        fail(GL_INVALID_VALUE, op, args)
        return
    if flat is None:
        fail(GL_INVALID_VALUE, op, args)
        return
    entry = S.MAP_TARGETS.get(target)
    if entry is None:
        fail(GL_INVALID_ENUM, op, args)
        return
    k = entry[0]
    if stride < k:
        fail(GL_INVALID_VALUE, op, args)
        return
    if ctx.state.active_texture != 0:
        fail(GL_INVALID_OPERATION, op, args)
        return
    m = ctx.state.maps1[target]
    m.points = _control_points(flat, [(order, stride)], k)
    m.order = order
    m.u1, m.u2 = float(np.float32(u1)), float(np.float32(u2))
    touch(ctx)


def _map1_call(op, args):
    if len(args) == 4:               # PyOpenGL: (target, u1, u2, points[order][k])
        target, u1, u2, points = args
        a = _points_array(points)
        if a is None:
            return _map1(int(target), float(u1), float(u2), 0, 0, None, op)
        entry = S.MAP_TARGETS.get(int(target))
        k = entry[0] if entry else 1
        if a.ndim >= 2:
            order, stride = a.shape[0], int(np.prod(a.shape[1:]))
        else:
            order, stride = a.size // k, k
        return _map1(int(target), float(u1), float(u2), stride, order,
                     np.array(a, np.float64).reshape(-1), op)
    if len(args) == 6:               # C: (target, u1, u2, stride, order, points)
        target, u1, u2, stride, order, points = args
        a = _points_array(points)
        return _map1(int(target), float(u1), float(u2), int(stride), int(order),
                     None if a is None else np.array(a, np.float64).reshape(-1), op)
    raise TypeError("%s takes (target, u1, u2, points) or (target, u1, u2, stride, order, "
                    "points), got %d arguments" % (op.__name__, len(args)))


def glMap1f(*args):
    """glMap1f(target, u1, u2, points) (PyOpenGL) or the C form with stride and order."""
    _map1_call(glMap1f, args)


def glMap1d(*args):
    """glMap1d(target, u1, u2, points) (PyOpenGL) or the C form with stride and order."""
    _map1_call(glMap1d, args)


# ---------------------------------------------------------------------------- glMap2
@command()
def _map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, flat, op):
    ctx = _cx.get()
    args = (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder)
    if u1 == u2 or uorder < 1 or uorder > S.MAX_EVAL_ORDER or v1 == v2 or \
            vorder < 1 or vorder > S.MAX_EVAL_ORDER or flat is None:
        fail(GL_INVALID_VALUE, op, args)
        return
    entry = S.MAP2_TARGETS.get(target)
    if entry is None:
        fail(GL_INVALID_ENUM, op, args)
        return
    k = entry[0]
    if ustride < k or vstride < k:
        fail(GL_INVALID_VALUE, op, args)
        return
    if ctx.state.active_texture != 0:
        fail(GL_INVALID_OPERATION, op, args)
        return
    m = ctx.state.maps2[target]
    m.points = _control_points(flat, [(uorder, ustride), (vorder, vstride)], k)
    m.uorder, m.vorder = uorder, vorder
    m.u1, m.u2 = float(np.float32(u1)), float(np.float32(u2))
    m.v1, m.v2 = float(np.float32(v1)), float(np.float32(v2))
    touch(ctx)


def _map2_call(op, args):
    if len(args) == 6:               # PyOpenGL: (target, u1, u2, v1, v2, points[u][v][k])
        target, u1, u2, v1, v2, points = args
        a = _points_array(points)
        if a is None:
            return _map2(int(target), float(u1), float(u2), 0, 0, float(v1), float(v2), 0, 0,
                         None, op)
        if a.ndim < 3:
            raise ValueError("%s(target, u1, u2, v1, v2, points) needs points shaped "
                             "(uorder, vorder, k), got shape %s" % (op.__name__, a.shape))
        uorder, vorder = a.shape[0], a.shape[1]
        vstride = int(np.prod(a.shape[2:]))
        return _map2(int(target), float(u1), float(u2), vstride * vorder, uorder, float(v1),
                     float(v2), vstride, vorder, np.array(a, np.float64).reshape(-1), op)
    if len(args) == 10:              # C: (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)
        target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points = args
        a = _points_array(points)
        return _map2(int(target), float(u1), float(u2), int(ustride), int(uorder), float(v1),
                     float(v2), int(vstride), int(vorder),
                     None if a is None else np.array(a, np.float64).reshape(-1), op)
    raise TypeError("%s takes (target, u1, u2, v1, v2, points) or the C form with strides "
                    "and orders (10 arguments), got %d arguments" % (op.__name__, len(args)))


def glMap2f(*args):
    """glMap2f(target, u1, u2, v1, v2, points) (PyOpenGL) or the C form."""
    _map2_call(glMap2f, args)


def glMap2d(*args):
    """glMap2d(target, u1, u2, v1, v2, points) (PyOpenGL) or the C form."""
    _map2_call(glMap2d, args)


# ---------------------------------------------------------------------------- grids
@command()
def glMapGrid1f(un, u1, u2):
    ctx = _cx.get()
    if int(un) < 1:
        fail(GL_INVALID_VALUE, glMapGrid1f, (un, u1, u2))
        return
    ctx.state.map1_grid = [int(un), float(np.float32(u1)), float(np.float32(u2))]


@command()
def glMapGrid2f(un, u1, u2, vn, v1, v2):
    ctx = _cx.get()
    if int(un) < 1 or int(vn) < 1:
        fail(GL_INVALID_VALUE, glMapGrid2f, (un, u1, u2, vn, v1, v2))
        return
    ctx.state.map2_grid = [int(un), float(np.float32(u1)), float(np.float32(u2)),
                           int(vn), float(np.float32(v1)), float(np.float32(v2))]


glMapGrid1d = glMapGrid1f
glMapGrid2d = glMapGrid2f


# ---------------------------------------------------------------------------- evaluation
def _vertex_command(func):
    """glEvalCoord/glEvalPoint: inside glBegin/glEnd the vertex goes to the primitive being
    built (also while a list is compiled: the primitive is recorded with it); outside,
    a list being compiled records the call, to evaluate when the list runs."""
    @functools.wraps(func)
    def entry(*args):
        if not _im.in_begin:
            rec = _dl.recording()
            if rec is not None:
                rec.record_call(func, args)
                if not rec.execute:
                    return
        func(*args)
    entry.__wrapped__ = func
    return entry


@_vertex_command
def glEvalCoord1f(u):
    EV.eval_coord(_cx.get(), False, float(u))


@_vertex_command
def glEvalCoord2f(u, v):
    EV.eval_coord(_cx.get(), True, float(u), float(v))


def glEvalCoord1fv(u):
    glEvalCoord1f(values(u, 1)[0])


def glEvalCoord2fv(uv):
    a = values(uv, 2)
    glEvalCoord2f(a[0], a[1])


glEvalCoord1d = glEvalCoord1f
glEvalCoord2d = glEvalCoord2f
glEvalCoord1dv = glEvalCoord1fv
glEvalCoord2dv = glEvalCoord2fv


def _grid_value(n, lo, hi, i):
    return hi if i == n else float(EV.grid_parameter(lo, hi, n, i))


@_vertex_command
def glEvalPoint1(i):
    ctx = _cx.get()
    n, u1, u2 = ctx.state.map1_grid
    EV.eval_coord(ctx, False, _grid_value(n, u1, u2, int(i)))


@_vertex_command
def glEvalPoint2(i, j):
    ctx = _cx.get()
    nu, u1, u2, nv, v1, v2 = ctx.state.map2_grid
    EV.eval_coord(ctx, True, _grid_value(nu, u1, u2, int(i)), _grid_value(nv, v1, v2, int(j)))


@command()
def glEvalMesh1(mode, i1, i2):
    ctx = _cx.get()
    mode = int(mode)
    if mode not in (C.GL_POINT, C.GL_LINE):
        fail(GL_INVALID_ENUM, glEvalMesh1, (mode, i1, i2))
        return
    EV.eval_mesh1(ctx, mode, int(i1), int(i2))


@command()
def glEvalMesh2(mode, i1, i2, j1, j2):
    ctx = _cx.get()
    mode = int(mode)
    if mode not in (C.GL_POINT, C.GL_LINE, C.GL_FILL):
        fail(GL_INVALID_ENUM, glEvalMesh2, (mode, i1, i2, j1, j2))
        return
    EV.eval_mesh2(ctx, mode, int(i1), int(i2), int(j1), int(j2))


# ---------------------------------------------------------------------------- glGetMap
def _get_map(op, target, query, v, dtype):
    ctx = _cx.get()
    target, query = int(target), int(query)
    if target in ctx.state.maps1:
        m = ctx.state.maps1[target]
        data = {C.GL_COEFF: m.points.reshape(-1), C.GL_ORDER: [m.order],
                C.GL_DOMAIN: [m.u1, m.u2]}
    elif target in ctx.state.maps2:
        m = ctx.state.maps2[target]
        data = {C.GL_COEFF: m.points.reshape(-1), C.GL_ORDER: [m.uorder, m.vorder],
                C.GL_DOMAIN: [m.u1, m.u2, m.v1, m.v2]}
    else:
        fail(GL_INVALID_ENUM, op, (target, query))
        return None
    if query not in data:
        fail(GL_INVALID_ENUM, op, (target, query))
        return None
    out = np.asarray(data[query], np.float64)
    if dtype == np.int32:
        # rounded half away from zero, as Mesa's IROUND
        out = np.where(out >= 0, np.floor(out + 0.5), np.ceil(out - 0.5))
        out = np.clip(np.nan_to_num(out), -2147483648, 2147483647).astype(np.int32)
    else:
        out = out.astype(dtype)
    if v is not None:
        dest = np.asarray(v).reshape(-1)
        dest[:out.size] = out[:dest.size]
    return out


@command(compiled=False)
def glGetMapfv(target, query, v=None):
    """The map's control points (GL_COEFF), order(s) or domain; fills v if given."""
    return _get_map(glGetMapfv, target, query, v, np.float32)


@command(compiled=False)
def glGetMapdv(target, query, v=None):
    return _get_map(glGetMapdv, target, query, v, np.float64)


@command(compiled=False)
def glGetMapiv(target, query, v=None):
    return _get_map(glGetMapiv, target, query, v, np.int32)
