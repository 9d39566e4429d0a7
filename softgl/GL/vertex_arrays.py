"""Vertex arrays (§2.8) and buffer objects (§2.9): gl*Pointer, glEnableClientState,
glInterleavedArrays, glDrawArrays/Elements/RangeElements, glMultiDraw*, glArrayElement,
glGenBuffers/glBindBuffer/glBufferData/glMapBuffer/...

Draw calls inside glNewList are compiled with the array data as it is now (§5.4).
"""
import ctypes

import numpy as np

from softgl.engine import arrays as A
from softgl.engine import context as _cx
from softgl.engine import display_list as _dl
from softgl.engine import immediate as _im
from softgl.engine import pipeline
from softgl.engine import state as S
from softgl.engine.assembly import ALL_MODES
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,
                                GL_OUT_OF_MEMORY, command, fail, values)

__all__ = []


def _export(*names):
    __all__.extend(names)


# ------------------------------------------------------------------ pointers
_VERTEX_TYPES = (C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)
_NORMAL_TYPES = (C.GL_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)
_COLOR_TYPES = (C.GL_BYTE, C.GL_UNSIGNED_BYTE, C.GL_SHORT, C.GL_UNSIGNED_SHORT, C.GL_INT,
                C.GL_UNSIGNED_INT, C.GL_FLOAT, C.GL_DOUBLE)
_TEXCOORD_TYPES = _VERTEX_TYPES
_FOG_TYPES = (C.GL_FLOAT, C.GL_DOUBLE)
_INDEX_TYPES = (C.GL_UNSIGNED_BYTE, C.GL_SHORT, C.GL_INT, C.GL_FLOAT, C.GL_DOUBLE)


def _set_pointer(op, name, size, type_, stride, pointer, sizes, types):
    ctx = _cx.get()
    size, type_, stride = int(size), int(type_), int(stride)
    if size not in sizes or stride < 0:
        fail(GL_INVALID_VALUE, op, (size, type_, stride))
        return
    if type_ not in types:
        fail(GL_INVALID_ENUM, op, (size, type_, stride))
        return
    p = ctx.state.arrays[name]
    p.size, p.type, p.stride = size, type_, stride
    p.buffer = ctx.state.array_buffer_binding
    if p.buffer and A.pointer_offset(pointer) is None:
        # client memory given while a buffer is bound: GL would read it as an offset;
        # PyOpenGL passes the array's address, which no buffer holds.  Use the memory.
        p.buffer = 0
    if not p.buffer and isinstance(pointer, (list, tuple)):
        pointer = np.asarray(pointer, A.ARRAY_TYPES[type_])
    p.pointer = pointer


def _texcoord_name(ctx):
    return "texcoord%d" % ctx.state.client_active_texture


@command(compiled=False)
def glVertexPointer(size, type, stride, pointer):
    _set_pointer(glVertexPointer, "vertex", size, type, stride, pointer, (2, 3, 4), _VERTEX_TYPES)


@command(compiled=False)
def glNormalPointer(type, stride, pointer):
    _set_pointer(glNormalPointer, "normal", 3, type, stride, pointer, (3,), _NORMAL_TYPES)


@command(compiled=False)
def glColorPointer(size, type, stride, pointer):
    _set_pointer(glColorPointer, "color", size, type, stride, pointer, (3, 4), _COLOR_TYPES)


@command(compiled=False)
def glSecondaryColorPointer(size, type, stride, pointer):
    _set_pointer(glSecondaryColorPointer, "secondary_color", size, type, stride, pointer, (3,),
                 _COLOR_TYPES)


@command(compiled=False)
def glTexCoordPointer(size, type, stride, pointer):
    ctx = _cx.get()
    _set_pointer(glTexCoordPointer, _texcoord_name(ctx), size, type, stride, pointer,
                 (1, 2, 3, 4), _TEXCOORD_TYPES)


@command(compiled=False)
def glFogCoordPointer(type, stride, pointer):
    _set_pointer(glFogCoordPointer, "fog_coord", 1, type, stride, pointer, (1,), _FOG_TYPES)


@command(compiled=False)
def glEdgeFlagPointer(stride, pointer):
    _set_pointer(glEdgeFlagPointer, "edge_flag", 1, C.GL_UNSIGNED_BYTE, stride, pointer, (1,),
                 (C.GL_UNSIGNED_BYTE,))


@command(compiled=False)
def glIndexPointer(type, stride, pointer):
    _set_pointer(glIndexPointer, "index", 1, type, stride, pointer, (1,), _INDEX_TYPES)


glVertexPointerEXT = glVertexPointer
_export("glVertexPointer", "glNormalPointer", "glColorPointer", "glSecondaryColorPointer",
        "glTexCoordPointer", "glFogCoordPointer", "glEdgeFlagPointer", "glIndexPointer")


def _typed_pointer(setter, gl_type, dtype, with_size=True):
    """PyOpenGL's glVertexPointerf(array) & co: the size from the array's last axis."""
    def f(array):
        a = np.ascontiguousarray(np.asarray(array, dtype))
        size = a.shape[-1] if a.ndim > 1 else 1
        if with_size:
            setter(size, gl_type, 0, a)
        else:
            setter(gl_type, 0, a)
    return f


for _name, _setter, _sized in (("glVertexPointer", glVertexPointer, True),
                               ("glColorPointer", glColorPointer, True),
                               ("glTexCoordPointer", glTexCoordPointer, True),
                               ("glSecondaryColorPointer", glSecondaryColorPointer, True),
                               ("glNormalPointer", glNormalPointer, False),
                               ("glFogCoordPointer", glFogCoordPointer, False),
                               ("glIndexPointer", glIndexPointer, False)):
    for _sfx, _t, _dt in (("f", C.GL_FLOAT, np.float32), ("d", C.GL_DOUBLE, np.float64),
                          ("i", C.GL_INT, np.int32), ("s", C.GL_SHORT, np.int16),
                          ("b", C.GL_BYTE, np.int8), ("ub", C.GL_UNSIGNED_BYTE, np.uint8)):
        globals()[_name + _sfx] = _typed_pointer(_setter, _t, _dt, _sized)
        _export(_name + _sfx)

_CLIENT = {C.GL_VERTEX_ARRAY: "vertex", C.GL_NORMAL_ARRAY: "normal",
           C.GL_COLOR_ARRAY: "color", C.GL_INDEX_ARRAY: "index",
           C.GL_TEXTURE_COORD_ARRAY: None, C.GL_EDGE_FLAG_ARRAY: "edge_flag",
           C.GL_FOG_COORD_ARRAY: "fog_coord", C.GL_SECONDARY_COLOR_ARRAY: "secondary_color"}


def _client_state(op, array, on):
    ctx = _cx.get()
    array = int(array)
    if array not in _CLIENT:
        fail(GL_INVALID_ENUM, op, (array,))
        return
    name = _CLIENT[array] or _texcoord_name(ctx)
    ctx.state.arrays[name].enabled = on


@command(compiled=False)
def glEnableClientState(array):
    _client_state(glEnableClientState, array, True)


@command(compiled=False)
def glDisableClientState(array):
    _client_state(glDisableClientState, array, False)


@command(compiled=False)
def glGetPointerv(pname):
    ctx = _cx.get()
    names = {C.GL_VERTEX_ARRAY_POINTER: "vertex", C.GL_NORMAL_ARRAY_POINTER: "normal",
             C.GL_COLOR_ARRAY_POINTER: "color", C.GL_INDEX_ARRAY_POINTER: "index",
             C.GL_EDGE_FLAG_ARRAY_POINTER: "edge_flag",
             C.GL_FOG_COORD_ARRAY_POINTER: "fog_coord",
             C.GL_SECONDARY_COLOR_ARRAY_POINTER: "secondary_color",
             C.GL_TEXTURE_COORD_ARRAY_POINTER: None}
    pname = int(pname)
    if pname == C.GL_SELECTION_BUFFER_POINTER:
        return ctx.select_buffer
    if pname == C.GL_FEEDBACK_BUFFER_POINTER:
        return ctx.feedback_buffer
    if pname not in names:
        fail(GL_INVALID_ENUM, glGetPointerv, (pname,))
        return None
    p = ctx.state.arrays[names[pname] or _texcoord_name(ctx)].pointer
    return np.uint64(0) if p is None else p


_export("glEnableClientState", "glDisableClientState", "glGetPointerv")

# glInterleavedArrays formats (Table 2.5): (texcoord size, colour (size, type), normal,
# vertex size)
_INTERLEAVED = {
    C.GL_V2F: (0, None, False, 2), C.GL_V3F: (0, None, False, 3),
    C.GL_C4UB_V2F: (0, (4, C.GL_UNSIGNED_BYTE), False, 2),
    C.GL_C4UB_V3F: (0, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_C3F_V3F: (0, (3, C.GL_FLOAT), False, 3), C.GL_N3F_V3F: (0, None, True, 3),
    C.GL_C4F_N3F_V3F: (0, (4, C.GL_FLOAT), True, 3), C.GL_T2F_V3F: (2, None, False, 3),
    C.GL_T4F_V4F: (4, None, False, 4), C.GL_T2F_C4UB_V3F: (2, (4, C.GL_UNSIGNED_BYTE), False, 3),
    C.GL_T2F_C3F_V3F: (2, (3, C.GL_FLOAT), False, 3), C.GL_T2F_N3F_V3F: (2, None, True, 3),
    C.GL_T2F_C4F_N3F_V3F: (2, (4, C.GL_FLOAT), True, 3),
    C.GL_T4F_C4F_N3F_V4F: (4, (4, C.GL_FLOAT), True, 4),
}


class _Offset:
    """A client pointer at a byte offset inside another client array."""

    def __init__(self, base, offset):
        self.raw = base
        self.offset = offset


@command(compiled=False)
def glInterleavedArrays(format, stride, pointer):
    ctx = _cx.get()
    fmt = int(format)
    if fmt not in _INTERLEAVED:
        fail(GL_INVALID_ENUM, glInterleavedArrays, (format, stride))
        return
    if int(stride) < 0:
        fail(GL_INVALID_VALUE, glInterleavedArrays, (format, stride))
        return
    tsize, col, normal, vsize = _INTERLEAVED[fmt]
    f = 4
    pc = 0
    offsets = {}
    if tsize:
        offsets["t"] = pc
        pc += tsize * f
    if col:
        offsets["c"] = pc
        pc += 4 if col[1] == C.GL_UNSIGNED_BYTE else col[0] * f
    if normal:
        offsets["n"] = pc
        pc += 3 * f
    offsets["v"] = pc
    pc += vsize * f
    s = int(stride) or pc
    st = ctx.state
    bound = st.array_buffer_binding
    if bound:
        base_off = A.pointer_offset(pointer) or 0
        raw = None
    else:
        raw = A.as_bytes(np.ascontiguousarray(pointer, np.float32) if isinstance(pointer, (list, tuple))
                         else pointer)
        base_off = 0

    def setp(name, size, type_, off, enable):
        p = st.arrays[name]
        p.enabled = enable
        if not enable:
            return
        p.size, p.type, p.stride = size, type_, s
        p.buffer = bound
        p.pointer = base_off + off if bound else raw[off:]

    tex_name = _texcoord_name(ctx)
    setp(tex_name, tsize, C.GL_FLOAT, offsets.get("t", 0), bool(tsize))
    setp("color", col[0] if col else 4, col[1] if col else C.GL_FLOAT, offsets.get("c", 0),
         bool(col))
    setp("normal", 3, C.GL_FLOAT, offsets.get("n", 0), normal)
    setp("vertex", vsize, C.GL_FLOAT, offsets["v"], True)
    for name in ("edge_flag", "index", "fog_coord", "secondary_color"):
        st.arrays[name].enabled = False


_export("glInterleavedArrays")


# ------------------------------------------------------------------ drawing
def _draw_or_record(ctx, mode, batch, indices):
    rec = _dl.recording()
    if rec is not None:
        rec.record_batch(mode, batch, indices)
        if not rec.execute:
            return
    pipeline.draw(ctx, mode, batch, indices)


def _check_draw(op, mode, args):
    if _im.in_begin:
        fail(GL_INVALID_OPERATION, op, args)
        return False
    if int(mode) not in ALL_MODES:
        fail(GL_INVALID_ENUM, op, args)
        return False
    ctx = _cx.get()
    for name, p in ctx.state.arrays.items():
        if p.enabled and p.buffer and ctx.buffers.get(p.buffer) is not None and \
                ctx.buffers[p.buffer].mapped:
            fail(GL_INVALID_OPERATION, op, args)
            return False
    return True


def _batch(ctx, op, first, count, args):
    try:
        return A.read_batch(ctx, first, count)
    except A.ArrayError as exc:
        raise ValueError("%s: %s" % (op.__name__, exc)) from None


def glDrawArrays(mode, first, count):
    ctx = _cx.get()
    if not _check_draw(glDrawArrays, mode, (mode, first, count)):
        return
    first, count = int(first), int(count)
    if count < 0 or first < 0:
        fail(GL_INVALID_VALUE, glDrawArrays, (mode, first, count))
        return
    if count == 0:
        return
    batch = _batch(ctx, glDrawArrays, first, count, (mode, first, count))
    if batch is not None:
        _draw_or_record(ctx, int(mode), batch, None)


def _draw_elements(op, ctx, mode, count, type_, indices, args, lo=None, hi=None):
    count, type_ = int(count), int(type_)
    if count < 0:
        fail(GL_INVALID_VALUE, op, args)
        return
    if type_ not in A.INDEX_TYPES:
        fail(GL_INVALID_ENUM, op, args)
        return
    if count == 0:
        return
    idx = A.read_indices(ctx, count, type_, indices)
    if idx is None:
        raise ValueError("%s: the index data holds fewer than %d indices" % (op.__name__, count))
    first, last = (int(v) for v in A.index_range(idx))
    batch = _batch(ctx, op, first, last - first + 1, args)
    if batch is not None:
        if first:
            idx -= first            # (in place: read_indices returns a new array)
        _draw_or_record(ctx, int(mode), batch, idx)


def glDrawElements(mode, count, type, indices):
    ctx = _cx.get()
    if not _check_draw(glDrawElements, mode, (mode, count, type)):
        return
    _draw_elements(glDrawElements, ctx, mode, count, type, indices, (mode, count, type))


def glDrawRangeElements(mode, start, end, count, type, indices):
    ctx = _cx.get()
    args = (mode, start, end, count, type)
    if not _check_draw(glDrawRangeElements, mode, args):
        return
    if int(end) < int(start):
        fail(GL_INVALID_VALUE, glDrawRangeElements, args)
        return
    _draw_elements(glDrawRangeElements, ctx, mode, count, type, indices, args)


def glMultiDrawArrays(mode, first, count, primcount=None):
    firsts = np.asarray(values(first, dtype=np.int64))
    counts = np.asarray(values(count, dtype=np.int64))
    n = int(primcount) if primcount is not None else len(counts)
    if n < 0:
        fail(GL_INVALID_VALUE, glMultiDrawArrays, (mode, n))
        return
    for i in range(n):
        glDrawArrays(mode, int(firsts[i]), int(counts[i]))


def glMultiDrawElements(mode, count, type, indices, primcount=None):
    counts = np.asarray(values(count, dtype=np.int64))
    n = int(primcount) if primcount is not None else len(counts)
    if n < 0:
        fail(GL_INVALID_VALUE, glMultiDrawElements, (mode, n))
        return
    for i in range(n):
        glDrawElements(mode, int(counts[i]), type, indices[i])


def _typed_elements(gl_type, dtype):
    def f(mode, indices):
        a = np.ascontiguousarray(np.asarray(indices, dtype)).reshape(-1)
        glDrawElements(mode, a.size, gl_type, a)
    return f


glDrawElementsub = _typed_elements(C.GL_UNSIGNED_BYTE, np.uint8)
glDrawElementsus = _typed_elements(C.GL_UNSIGNED_SHORT, np.uint16)
glDrawElementsui = _typed_elements(C.GL_UNSIGNED_INT, np.uint32)
glDrawArraysEXT = glDrawArrays


def glArrayElement(i):
    """Inside glBegin/glEnd: the attributes of element i, then its vertex (§2.8)."""
    ctx = _cx.get()
    i = int(i)
    st = ctx.state
    try:
        b = A.read_batch(ctx, i, 1)
    except A.ArrayError as exc:
        raise ValueError("glArrayElement: %s" % exc) from None
    arrays = st.arrays
    if arrays["color"].enabled:
        _im.color4(*b.color[0])
    if arrays["normal"].enabled:
        _im.normal3(*b.normal[0])
    for u in range(len(st.current_texcoord)):
        if arrays["texcoord%d" % u].enabled:
            _im.texcoord(u, *b.texcoord[u][0])
    if arrays["secondary_color"].enabled:
        _im.secondary_color(*b.secondary_color[0][:3])
    if arrays["fog_coord"].enabled:
        _im.fog_coord(b.fog_coord[0])
    if arrays["edge_flag"].enabled:
        _im.edge_flag(b.edge_flag[0])
    if b is not None and arrays["vertex"].enabled:
        x, y, z, w = b.position[0]
        if w != 1.0:
            _im.vertex4(x, y, z, w)
        else:
            _im.vertex3(x, y, z)


_export("glDrawArrays", "glDrawElements", "glDrawRangeElements", "glMultiDrawArrays",
        "glMultiDrawElements", "glDrawElementsub", "glDrawElementsus", "glDrawElementsui",
        "glArrayElement")


# ------------------------------------------------------------------ buffer objects
_TARGETS = {C.GL_ARRAY_BUFFER: "array_buffer_binding",
            C.GL_ELEMENT_ARRAY_BUFFER: "element_array_buffer_binding"}
_USAGES = (C.GL_STREAM_DRAW, C.GL_STREAM_READ, C.GL_STREAM_COPY, C.GL_STATIC_DRAW,
           C.GL_STATIC_READ, C.GL_STATIC_COPY, C.GL_DYNAMIC_DRAW, C.GL_DYNAMIC_READ,
           C.GL_DYNAMIC_COPY)
_ACCESS = (C.GL_READ_ONLY, C.GL_WRITE_ONLY, C.GL_READ_WRITE)
_MAX_BUFFER_BYTES = 1 << 32


def _next_names(ctx, table, n):
    names = []
    k = max(table) + 1 if table else 1
    for _ in range(n):
        names.append(k)
        k += 1
    return names


@command(compiled=False)
def glGenBuffers(n, buffers=None):
    ctx = _cx.get()
    n = int(n)
    if n < 0:
        fail(GL_INVALID_VALUE, glGenBuffers, (n,))
        return None
    names = _next_names(ctx, ctx.buffers, n)
    for k in names:
        ctx.buffers[k] = None              # reserved, created on first bind
    arr = np.array(names, np.uint32)
    if buffers is not None:
        np.asarray(buffers).reshape(-1)[:n] = arr
        return buffers
    return arr[0] if n == 1 else arr


@command(compiled=False)
def glDeleteBuffers(n, buffers=None):
    ctx = _cx.get()
    if buffers is None:
        buffers, n = n, None
    names = np.asarray(values(buffers, dtype=np.int64)).reshape(-1)
    if n is not None:
        if int(n) < 0:
            fail(GL_INVALID_VALUE, glDeleteBuffers, (n,))
            return
        names = names[:int(n)]
    st = ctx.state
    for k in names:
        k = int(k)
        if k == 0 or k not in ctx.buffers:
            continue
        del ctx.buffers[k]
        if st.array_buffer_binding == k:
            st.array_buffer_binding = 0
        if st.element_array_buffer_binding == k:
            st.element_array_buffer_binding = 0
        for p in st.arrays.values():
            if p.buffer == k:
                p.buffer = 0


def _buffer_name(b):
    off = getattr(b, "buffers", None)          # a vbo.VBO object
    if off is not None:
        return int(b.buffers[0])
    return int(b)


@command(compiled=False)
def glBindBuffer(target, buffer):
    ctx = _cx.get()
    target = int(target)
    if target not in _TARGETS:
        fail(GL_INVALID_ENUM, glBindBuffer, (target, buffer))
        return
    name = _buffer_name(buffer)
    if name and ctx.buffers.get(name) is None:
        ctx.buffers[name] = S.BufferObject(name)
    setattr(ctx.state, _TARGETS[target], name)


def _bound(ctx, op, target, args):
    target = int(target)
    if target not in _TARGETS:
        fail(GL_INVALID_ENUM, op, args)
        return None
    name = getattr(ctx.state, _TARGETS[target])
    if name == 0:
        fail(GL_INVALID_OPERATION, op, args)
        return None
    return ctx.buffers[name]


@command(compiled=False)
def glBufferData(target, size, data=None, usage=None):
    """glBufferData(target, size, data, usage), or PyOpenGL's glBufferData(target, data,
    usage) with the size taken from data."""
    ctx = _cx.get()
    if usage is None:
        size, data, usage = None, size, data
    args = (target, size, usage)
    if int(usage) not in _USAGES:
        fail(GL_INVALID_ENUM, glBufferData, args)
        return
    buf = _bound(ctx, glBufferData, target, args)
    if buf is None:
        return
    raw = None if data is None else A.as_bytes(np.asarray(data) if isinstance(data, (list, tuple)) else data)
    if size is None:
        size = 0 if raw is None else raw.size
    size = int(size)
    if size < 0:
        fail(GL_INVALID_VALUE, glBufferData, args)
        return
    if size > _MAX_BUFFER_BYTES:
        fail(GL_OUT_OF_MEMORY, glBufferData, args)
        return
    if buf.mapped:
        buf.mapped = False
    new = np.zeros(size, np.uint8)
    if raw is not None:
        n = min(size, raw.size)
        new[:n] = raw[:n]
    buf.data = new
    buf.usage = int(usage)


@command(compiled=False)
def glBufferSubData(target, offset, size, data=None):
    ctx = _cx.get()
    if data is None:
        data, size = size, None
    args = (target, offset, size)
    buf = _bound(ctx, glBufferSubData, target, args)
    if buf is None:
        return
    raw = A.as_bytes(np.asarray(data) if isinstance(data, (list, tuple)) else data)
    size = raw.size if size is None else int(size)
    offset = int(offset)
    if offset < 0 or size < 0 or offset + size > buf.data.size or size > raw.size:
        fail(GL_INVALID_VALUE, glBufferSubData, args)
        return
    if buf.mapped:
        fail(GL_INVALID_OPERATION, glBufferSubData, args)
        return
    buf.data[offset:offset + size] = raw[:size]


@command(compiled=False)
def glGetBufferSubData(target, offset, size, data=None):
    ctx = _cx.get()
    args = (target, offset, size)
    buf = _bound(ctx, glGetBufferSubData, target, args)
    if buf is None:
        return None
    offset, size = int(offset), int(size)
    if offset < 0 or size < 0 or offset + size > buf.data.size:
        fail(GL_INVALID_VALUE, glGetBufferSubData, args)
        return None
    out = buf.data[offset:offset + size].copy()
    if data is not None:
        np.asarray(data).reshape(-1).view(np.uint8)[:size] = out
        return data
    return out


@command(compiled=False)
def glMapBuffer(target, access):
    """The buffer's memory address, as PyOpenGL returns it (use ctypes to reach it), valid
    until glUnmapBuffer."""
    ctx = _cx.get()
    args = (target, access)
    if int(access) not in _ACCESS:
        fail(GL_INVALID_ENUM, glMapBuffer, args)
        return None
    buf = _bound(ctx, glMapBuffer, target, args)
    if buf is None:
        return None
    if buf.mapped:
        fail(GL_INVALID_OPERATION, glMapBuffer, args)
        return None
    buf.mapped = True
    buf.access = int(access)
    if buf.data.size == 0:
        return 0
    buf.map_pointer = buf.data.ctypes.data
    return buf.map_pointer


@command(compiled=False)
def glUnmapBuffer(target):
    ctx = _cx.get()
    buf = _bound(ctx, glUnmapBuffer, target, (target,))
    if buf is None:
        return False
    if not buf.mapped:
        fail(GL_INVALID_OPERATION, glUnmapBuffer, (target,))
        return False
    buf.mapped = False
    buf.map_pointer = None
    return True


@command(compiled=False)
def glIsBuffer(buffer):
    ctx = _cx.get()
    return int(ctx.buffers.get(int(buffer)) is not None)


@command(compiled=False)
def glGetBufferParameteriv(target, pname):
    ctx = _cx.get()
    buf = _bound(ctx, glGetBufferParameteriv, target, (target, pname))
    if buf is None:
        return None
    pname = int(pname)
    v = {C.GL_BUFFER_SIZE: buf.data.size, C.GL_BUFFER_USAGE: buf.usage,
         C.GL_BUFFER_ACCESS: buf.access, C.GL_BUFFER_MAPPED: int(buf.mapped)}.get(pname)
    if v is None:
        fail(GL_INVALID_ENUM, glGetBufferParameteriv, (target, pname))
        return None
    return np.int32(v)


@command(compiled=False)
def glGetBufferPointerv(target, pname):
    ctx = _cx.get()
    buf = _bound(ctx, glGetBufferPointerv, target, (target, pname))
    if buf is None:
        return None
    if int(pname) != C.GL_BUFFER_MAP_POINTER:
        fail(GL_INVALID_ENUM, glGetBufferPointerv, (target, pname))
        return None
    return buf.map_pointer or 0


_export("glGenBuffers", "glDeleteBuffers", "glBindBuffer", "glBufferData", "glBufferSubData",
        "glGetBufferSubData", "glMapBuffer", "glUnmapBuffer", "glIsBuffer",
        "glGetBufferParameteriv", "glGetBufferPointerv")
