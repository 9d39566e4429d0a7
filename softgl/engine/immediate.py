"""Immediate mode: glBegin/glEnd and the vertex attribute calls (§2.6, §2.7).

This is the one place where a GL call is made per vertex from Python, so it is built for
speed: glVertex appends its coordinates to a flat list, and an attribute call inside
glBegin/glEnd appends its values together with the position in that list at which it
took effect.  glEnd turns the lists into arrays in a few NumPy operations and hands one
VertexBatch to the pipeline (or to the display list being compiled).  Outside
glBegin/glEnd the attribute calls set the current values (or are recorded into the
display list being compiled).

The functions here are the GL entry points themselves (softgl.GL re-exports them): they
have no arguments to validate, and an extra call level would cost a third of their time.
"""
import array

import numpy as np

from softgl.engine import context as _cx
from softgl.engine.vertex import VertexBatch

in_begin = False        # inside glBegin/glEnd
compiling = None        # the DisplayListRecorder while glNewList is open, else None

_pos = []               # x, y, z of every vertex since glBegin
_pos_extend = _pos.extend
_w = []                 # (position index, w) of vertices given with four coordinates

# attribute streams: flat values and the length of _pos when each value was given
_col, _col_at = [], []
_nrm, _nrm_at = [], []
_sec, _sec_at = [], []
_fog, _fog_at = [], []
_edge, _edge_at = [], []
_tex = [[] for _ in range(4)]
_tex_at = [[] for _ in range(4)]
_mat = []               # (position index, face, pname, values): glMaterial inside glBegin

_col_ext, _col_app = _col.extend, _col_at.append
_nrm_ext, _nrm_app = _nrm.extend, _nrm_at.append


def reset():
    for lst in (_pos, _w, _col, _col_at, _nrm, _nrm_at, _sec, _sec_at, _fog, _fog_at, _edge,
                _edge_at, _mat):
        del lst[:]
    for u in range(4):
        del _tex[u][:]
        del _tex_at[u][:]


# ------------------------------------------------------------------ vertices
def vertex2(x, y):
    _pos_extend((x, y, 0.0))


def vertex3(x, y, z):
    _pos_extend((x, y, z))


def vertex4(x, y, z, w):
    _w.append((len(_pos), w))
    _pos_extend((x, y, z))


def vertex2v(v):
    _pos_extend((v[0], v[1], 0.0))


def vertex3v(v):
    _pos_extend((v[0], v[1], v[2]))


def vertex4v(v):
    _w.append((len(_pos), v[3]))
    _pos_extend((v[0], v[1], v[2]))


# ------------------------------------------------------------------ attributes
def color4(r, g, b, a):
    if in_begin:
        _col_ext((r, g, b, a))
        _col_app(len(_pos))
    elif compiling is not None:
        compiling.record_current("color", (r, g, b, a))
    else:
        _cx.get().state.current_color = [float(r), float(g), float(b), float(a)]


def color3(r, g, b):
    if in_begin:
        _col_ext((r, g, b, 1.0))
        _col_app(len(_pos))
    elif compiling is not None:
        compiling.record_current("color", (r, g, b, 1.0))
    else:
        _cx.get().state.current_color = [float(r), float(g), float(b), 1.0]


def normal3(x, y, z):
    if in_begin:
        _nrm_ext((x, y, z))
        _nrm_app(len(_pos))
    elif compiling is not None:
        compiling.record_current("normal", (x, y, z))
    else:
        _cx.get().state.current_normal = [float(x), float(y), float(z)]


def texcoord(unit, s, t, r, q):
    if in_begin:
        _tex[unit].extend((s, t, r, q))
        _tex_at[unit].append(len(_pos))
    elif compiling is not None:
        compiling.record_current("texcoord", (unit, s, t, r, q))
    else:
        _cx.get().state.current_texcoord[unit] = [float(s), float(t), float(r), float(q)]


def texcoord2(s, t):
    if in_begin:
        _tex[0].extend((s, t, 0.0, 1.0))
        _tex_at[0].append(len(_pos))
    else:
        texcoord(0, s, t, 0.0, 1.0)


def secondary_color(r, g, b):
    if in_begin:
        _sec.extend((r, g, b, 0.0))
        _sec_at.append(len(_pos))
    elif compiling is not None:
        compiling.record_current("secondary_color", (r, g, b))
    else:
        _cx.get().state.current_secondary_color = [float(r), float(g), float(b), 0.0]


def fog_coord(f):
    if in_begin:
        _fog.append(f)
        _fog_at.append(len(_pos))
    elif compiling is not None:
        compiling.record_current("fog_coord", (f,))
    else:
        _cx.get().state.current_fog_coord = float(f)


def edge_flag(flag):
    if in_begin:
        _edge.append(bool(flag))
        _edge_at.append(len(_pos))
    elif compiling is not None:
        compiling.record_current("edge_flag", (bool(flag),))
    else:
        _cx.get().state.current_edge_flag = bool(flag)


def material_in_begin(face, pname, values):
    _mat.append((len(_pos) // 3, face, pname, values))


# ------------------------------------------------------------------ glBegin / glEnd
def begin():
    global in_begin
    reset()
    in_begin = True


def _stream(values, at, n, k, dtype=np.float32):
    """An attribute given inside glBegin/glEnd: None when never given, else (table, pick)
    with per-vertex values table[pick]; row 0 of table stands for the current value at
    draw time (vertices before the first change), which `resolve` fills in."""
    if not at:
        return None
    if dtype is np.float32:
        try:
            vals = np.frombuffer(array.array("d", values), np.float64).astype(np.float32)
        except (TypeError, OverflowError):
            vals = np.asarray(values, dtype)
        vals = vals.reshape(-1, k)
    else:
        vals = np.asarray(values, dtype).reshape(-1, k)
    where = np.frombuffer(array.array("q", at), np.int64) // 3   # vertex each value applies from
    table = np.vstack([np.zeros((1, k), dtype), vals])
    if len(where) == n and where[0] == 0 and (n == 1 or (np.diff(where) == 1).all()):
        return table, None                           # one value per vertex: table[1:]
    return table, np.searchsorted(where, np.arange(n), side="right")


def resolve(stream, current, k, dtype=np.float32):
    """Per-vertex array (or one row, if constant) of an attribute stream."""
    if stream is None:
        return np.asarray(current, dtype).reshape(1, k)
    table, pick = stream
    if pick is None:
        return table[1:]
    table = table.copy()
    table[0] = np.asarray(current, dtype).reshape(k)
    return table[pick]


def end():
    """Finish glBegin/glEnd: (positions, streams, last values) of the vertices given.

    streams maps attribute names to _stream results; last maps the attributes given to
    their last value, which becomes current when the primitive is executed (§2.7)."""
    global in_begin
    in_begin = False
    try:
        # array.array converts a list of floats faster than np.asarray
        pos3 = np.frombuffer(array.array("d", _pos), np.float64)
    except (TypeError, ValueError, OverflowError) as exc:
        reset()
        raise TypeError("glVertex got a non-numeric coordinate: %s" % exc) from None
    n = len(pos3) // 3
    pos = np.empty((n, 4), np.float64)
    pos[:, :3] = pos3[:3 * n].reshape(n, 3)
    pos[:, 3] = 1.0
    for at, w in _w:
        if at // 3 < n:
            pos[at // 3, 3] = w
    streams = {"color": _stream(_col, _col_at, n, 4), "normal": _stream(_nrm, _nrm_at, n, 3),
               "secondary_color": _stream(_sec, _sec_at, n, 4),
               "fog_coord": _stream(_fog, _fog_at, n, 1),
               "edge_flag": _stream(_edge, _edge_at, n, 1, bool)}
    for u in range(4):
        streams["texcoord%d" % u] = _stream(_tex[u], _tex_at[u], n, 4)
    last = {}
    if _col_at:
        last["color"] = [float(v) for v in _col[-4:]]
    if _nrm_at:
        last["normal"] = [float(v) for v in _nrm[-3:]]
    for u in range(4):
        if _tex_at[u]:
            last["texcoord%d" % u] = [float(v) for v in _tex[u][-4:]]
    if _sec_at:
        last["secondary_color"] = [float(v) for v in _sec[-4:]]
    if _fog_at:
        last["fog_coord"] = float(_fog[-1])
    if _edge_at:
        last["edge_flag"] = bool(_edge[-1])
    materials = list(_mat)
    reset()
    return ImmediatePrimitive(pos, streams, last, materials)


class ImmediatePrimitive:
    """What glBegin/glEnd collected; `batch(state)` resolves it against the current values
    at the time it is drawn (immediately, or when its display list is called)."""

    def __init__(self, position, streams, last, materials):
        self.position = position
        self.streams = streams
        self.last = last
        self.materials = materials

    def batch(self, state):
        s = self.streams
        tex = [resolve(s["texcoord%d" % u], state.current_texcoord[u], 4) for u in range(4)]
        sec = s["secondary_color"]
        fog = s["fog_coord"]
        edge = resolve(s["edge_flag"], [state.current_edge_flag], 1, bool)[:, 0]
        return VertexBatch(self.position, resolve(s["color"], state.current_color, 4),
                           resolve(s["normal"], state.current_normal, 3), tex,
                           None if sec is None else resolve(sec, state.current_secondary_color, 4),
                           None if fog is None else resolve(fog, [state.current_fog_coord], 1)[:, 0],
                           edge, self.materials)

    def update_current(self, state):
        """The current values after the primitive: the last ones it specified (and the
        material its glMaterial calls left)."""
        if self.materials:
            from softgl.engine import lighting
            lighting.apply_material_changes(state, self.materials)
        for name, v in self.last.items():
            if name.startswith("texcoord"):
                state.current_texcoord[int(name[-1])] = list(v)
            elif name == "color":
                state.current_color = list(v)
            elif name == "normal":
                state.current_normal = list(v)
            elif name == "secondary_color":
                state.current_secondary_color = list(v)
            elif name == "fog_coord":
                state.current_fog_coord = v
            elif name == "edge_flag":
                state.current_edge_flag = v
