"""Evaluators (§5.1): Bézier curves and surfaces that generate vertices and attributes.

A map holds control points P_i (1-D, order n + 1) or P_ij (2-D) over a domain [u1, u2]
(x [v1, v2]); the value at u is sum_i B_i^n(u') P_i with u' = (u - u1) / (u2 - u1) and the
Bernstein polynomials B_i^n.  Values are computed by de Casteljau's algorithm, vectorised
over all parameters of a call with NumPy (one pass per degree, not per point), which also
gives the partial derivatives that GL_AUTO_NORMAL needs.

glEvalCoord / glEvalPoint (inside glBegin/glEnd) issue their attributes and vertex through
the immediate-mode recorder; as on Mesa, the evaluated colour, normal and texture
coordinates apply to that vertex only -- the current values are restored afterwards, and
outside glBegin/glEnd a glEvalCoord does nothing.  glEvalMesh evaluates its whole grid at
once and draws it as Mesa does: points, line strips along u and then along v, or triangle
strips of grid rows (drawn as one batch of the strips' triangles).
"""
import numpy as np

from softgl.engine import immediate as _im
from softgl.engine import pipeline
from softgl.engine.vertex import VertexBatch
from softgl.GL import constants as C

# attribute kinds, each with its maps in increasing precedence (the last enabled one wins)
_MAP1 = {
    "vertex": (C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4),
    "color": (C.GL_MAP1_COLOR_4,),
    "normal": (C.GL_MAP1_NORMAL,),
    "texcoord": (C.GL_MAP1_TEXTURE_COORD_1, C.GL_MAP1_TEXTURE_COORD_2,
                 C.GL_MAP1_TEXTURE_COORD_3, C.GL_MAP1_TEXTURE_COORD_4),
}
_SHIFT = C.GL_MAP2_COLOR_4 - C.GL_MAP1_COLOR_4
_MAP2 = {kind: tuple(t + _SHIFT for t in targets) for kind, targets in _MAP1.items()}


# ---------------------------------------------------------------------------- math
def de_casteljau(points, t):
    """Bézier curves at parameters t: points (..., order, k), t (m,) ->
    (value (m, ..., k), derivative d/dt (m, ..., k)).

    The leading axes of points are carried along (a surface evaluates all its rows in one
    call).  The derivative of a curve of degree n is n times the difference of the two
    points of the last de Casteljau level (zero for order 1)."""
    with np.errstate(all="ignore"):        # NaN / inf control points give NaN vertices
        return _de_casteljau(points, np.asarray(t, np.float64))


def _de_casteljau(points, t):
    p = np.broadcast_to(points, (t.size,) + points.shape).astype(np.float64)
    order = points.shape[-2]
    shape = (t.size,) + (1,) * points.ndim
    s = t.reshape(shape)
    one_minus = 1.0 - s
    for level in range(order - 1, 0, -1):
        if level == 1:
            deriv = (order - 1) * (p[..., 1, :] - p[..., 0, :])
        p = one_minus * p[..., :-1, :] + s * p[..., 1:, :]
    if order == 1:
        deriv = np.zeros_like(p[..., 0, :])
    return p[..., 0, :], deriv


def bernstein(n, i, t):
    """B_i^n(t) = C(n, i) t^i (1 - t)^(n - i) (for tests and the course notes)."""
    from math import comb
    t = np.asarray(t, np.float64)
    return comb(n, i) * t ** i * (1.0 - t) ** (n - i)


def evaluate_map1(m, u):
    """Values (len(u), k) of a 1-D map at domain parameters u."""
    u = np.asarray(u, np.float64).reshape(-1)
    t = (u - m.u1) / (m.u2 - m.u1)
    value, _ = de_casteljau(m.points, t)
    return value


def evaluate_map2(m, u, v, derivatives=False):
    """Values (n, k) of a 2-D map at the n parameter pairs (u, v); with derivatives also
    the partials by u' and v' (the normalised parameters, as Mesa's AUTO_NORMAL uses)."""
    u = np.asarray(u, np.float64).reshape(-1)
    v = np.asarray(v, np.float64).reshape(-1)
    s = (u - m.u1) / (m.u2 - m.u1)
    t = (v - m.v1) / (m.v2 - m.v1)
    n = s.size
    # each pair has its own (s, t): reduce the v direction of every u row, then along u
    rows, rows_dv = de_casteljau(m.points, t)         # v-curves of all u rows: (n, uorder, k)
    value, du = _reduce_rows(rows, s)
    if not derivatives:
        return value
    dv, _ = _reduce_rows(rows_dv, s)
    return value, du.reshape(n, -1), dv.reshape(n, -1)


def _reduce_rows(rows, s):
    """Per pair j the curve through rows[j] (uorder, k) at s_j: value and d/du'."""
    with np.errstate(all="ignore"):
        return _reduce(rows, s)


def _reduce(rows, s):
    n, order, k = rows.shape
    p = rows.astype(np.float64)
    sj = s.reshape(n, 1, 1)
    deriv = np.zeros((n, k))
    for level in range(order - 1, 0, -1):
        if level == 1:
            deriv = (order - 1) * (p[:, 1, :] - p[:, 0, :])
        p = (1.0 - sj) * p[:, :-1, :] + sj * p[:, 1:, :]
    return p[:, 0, :], deriv


def auto_normals(value, du, dv):
    """Unit normals du x dv of a surface (for VERTEX_4 maps of the projected surface, with
    the quotient rule's numerators as Mesa forms them); zero stays zero."""
    if value.shape[1] == 4:
        w = value[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * value[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * value[:, :3]
    with np.errstate(all="ignore"):
        nrm = np.cross(du[:, :3], dv[:, :3])
        length = np.sqrt((nrm * nrm).sum(axis=1, keepdims=True))
        return np.where(length > 0, nrm / np.where(length > 0, length, 1.0), nrm)


# ---------------------------------------------------------------------------- active maps
def active_maps(state, two_d):
    """kind -> the enabled map of highest precedence (vertex, color, normal, texcoord)."""
    table = _MAP2 if two_d else _MAP1
    maps = state.maps2 if two_d else state.maps1
    found = {}
    for kind, targets in table.items():
        for target in targets:
            if state.enabled[target]:
                found[kind] = maps[target]
    return found


def evaluate(state, two_d, u, v=None):
    """Attribute arrays of the enabled maps at the parameters: dict kind -> (n, k), with
    GL_AUTO_NORMAL's normals replacing the normal map's when a 2-D vertex map is on."""
    maps = active_maps(state, two_d)
    out = {}
    for kind, m in maps.items():
        if two_d:
            if kind == "vertex" and state.enabled[C.GL_AUTO_NORMAL]:
                value, du, dv = evaluate_map2(m, u, v, derivatives=True)
                out["vertex"] = value
                out["normal_auto"] = auto_normals(value, du, dv)
            else:
                out[kind] = evaluate_map2(m, u, v)
        else:
            out[kind] = evaluate_map1(m, u)
    if "normal_auto" in out:
        out["normal"] = out.pop("normal_auto")
    return out


def _texcoord4(tc):
    """Evaluated texture coordinates of 1..4 components as (n, 4) with t, r = 0, q = 1."""
    n, k = tc.shape
    out = np.zeros((n, 4))
    out[:, 3] = 1.0
    out[:, :k] = tc
    return out


# ---------------------------------------------------------------------------- glEvalCoord
def _previous(kind, state):
    """The value an attribute has now inside glBegin/glEnd (the last one given since
    glBegin, else the current value), to restore after an evaluated vertex."""
    if kind == "color":
        return list(_im._col[-4:]) if _im._col_at else list(state.current_color)
    if kind == "normal":
        return list(_im._nrm[-3:]) if _im._nrm_at else list(state.current_normal)
    return list(_im._tex[0][-4:]) if _im._tex_at[0] else list(state.current_texcoord[0])


def _set(kind, v):
    if kind == "color":
        _im.color4(v[0], v[1], v[2], v[3])
    elif kind == "normal":
        _im.normal3(v[0], v[1], v[2])
    else:
        _im.texcoord(0, v[0], v[1], v[2], v[3])


def eval_coord(ctx, two_d, u, v=None):
    """glEvalCoord inside glBegin/glEnd: one evaluated vertex (nothing without a vertex
    map, and nothing outside glBegin/glEnd, as on Mesa)."""
    if not _im.in_begin:
        return
    st = ctx.state
    vals = evaluate(st, two_d, [u], None if v is None else [v])
    if "vertex" not in vals:
        return
    if "texcoord" in vals:
        vals["texcoord"] = _texcoord4(vals["texcoord"])
    saved = {}
    for kind in ("color", "normal", "texcoord"):
        if kind in vals:
            saved[kind] = _previous(kind, st)
            _set(kind, [float(x) for x in vals[kind][0]])
    p = vals["vertex"][0]
    if p.size == 4:
        _im.vertex4(float(p[0]), float(p[1]), float(p[2]), float(p[3]))
    else:
        _im.vertex3(float(p[0]), float(p[1]), float(p[2]))
    for kind, value in saved.items():
        _set(kind, value)


def grid_parameter(grid_min, grid_max, segments, i):
    """Grid parameter of index i: u1 + i (u2 - u1) / n (§5.1)."""
    return grid_min + np.asarray(i, np.float64) * ((grid_max - grid_min) / segments)


# ---------------------------------------------------------------------------- glEvalMesh
def _batch(state, vals, n):
    """A VertexBatch of n evaluated vertices; unmapped attributes take current values."""
    pos = np.ones((n, 4))
    vert = vals["vertex"]
    pos[:, :vert.shape[1]] = vert
    if vert.shape[1] == 3:
        pos[:, 3] = 1.0
    color = (vals["color"].astype(np.float32) if "color" in vals
             else np.asarray(state.current_color, np.float32).reshape(1, 4))
    normal = (vals["normal"].astype(np.float32) if "normal" in vals
              else np.asarray(state.current_normal, np.float32).reshape(1, 3))
    tex = [np.asarray(tc, np.float32).reshape(1, 4) for tc in state.current_texcoord]
    if "texcoord" in vals:
        tex[0] = _texcoord4(vals["texcoord"]).astype(np.float32)
    return VertexBatch(pos, color, normal, tex, None, None, np.ones(1, bool))


def eval_mesh1(ctx, mode, i1, i2):
    """glEvalMesh1: GL_POINTS or one GL_LINE_STRIP through the grid points i1..i2."""
    st = ctx.state
    n, u1, u2 = st.map1_grid
    if i2 < i1:
        return
    u = grid_parameter(u1, u2, n, np.arange(i1, i2 + 1))
    vals = evaluate(st, False, u)
    if "vertex" not in vals:
        return
    prim = C.GL_POINTS if mode == C.GL_POINT else C.GL_LINE_STRIP
    pipeline.draw(ctx, prim, _batch(st, vals, u.size))


def eval_mesh2(ctx, mode, i1, i2, j1, j2):
    """glEvalMesh2 over grid indices [i1, i2] x [j1, j2]: points, line strips (rows along u,
    then columns along v) or filled rows of triangle strips, as Mesa issues them."""
    st = ctx.state
    nu, u1, u2, nv, v1, v2 = st.map2_grid
    if i2 < i1 or j2 < j1:
        return
    ni, nj = i2 - i1 + 1, j2 - j1 + 1
    u = grid_parameter(u1, u2, nu, np.arange(i1, i2 + 1))
    v = grid_parameter(v1, v2, nv, np.arange(j1, j2 + 1))
    uu = np.tile(u, nj)                      # grid point (i, j) at index j * ni + i
    vv = np.repeat(v, ni)
    vals = evaluate(st, True, uu, vv)
    if "vertex" not in vals:
        return
    batch = _batch(st, vals, ni * nj)
    grid = np.arange(ni * nj, dtype=np.int64).reshape(nj, ni)
    if mode == C.GL_POINT:
        pipeline.draw(ctx, C.GL_POINTS, batch)
    elif mode == C.GL_LINE:
        for j in range(nj):
            pipeline.draw(ctx, C.GL_LINE_STRIP, batch, grid[j])
        for i in range(ni):
            pipeline.draw(ctx, C.GL_LINE_STRIP, batch, grid[:, i])
    elif nj > 1 and ni > 1:
        # row j: the strip (i, j), (i, j + 1), ... ; its triangles k have the strip's
        # orientation rule (odd ones swapped) and provoking vertex k + 2, like GL_TRIANGLES
        strip = np.stack([grid[:-1], grid[1:]], axis=2).reshape(nj - 1, 2 * ni)
        k = np.arange(2 * ni - 2)
        odd = (k & 1).astype(bool)
        a = np.where(odd, k + 1, k)
        b = np.where(odd, k, k + 1)
        tris = np.stack([strip[:, a], strip[:, b], strip[:, k + 2]], axis=2).reshape(-1)
        pipeline.draw(ctx, C.GL_TRIANGLES, batch, tris)
