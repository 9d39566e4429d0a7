"""Vertex arrays (§2.8) and buffer objects (§2.9): the client arrays and bound buffers read
into a VertexBatch.

An array pointer is client memory (a NumPy array, bytes, a sequence or a ctypes array;
NumPy arrays and sequences of another type than declared are converted by value, as
PyOpenGL does) or, when a buffer object was bound to GL_ARRAY_BUFFER at gl*Pointer
time, a byte offset into that buffer.  Integer colours and normals are normalised by
Table 2.9; positions and texture coordinates are taken as they are.
"""
import ctypes

import numpy as np
from numba import njit, prange

from softgl.GL import constants as C
from softgl.engine.parallel import PARALLEL_ITEMS
from softgl.engine.pixels import as_bytes
from softgl.engine.vertex import VertexBatch

ARRAY_TYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
               C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
               C.GL_FLOAT: np.float32, C.GL_DOUBLE: np.float64, C.GL_HALF_FLOAT: np.float16}
INDEX_TYPES = {C.GL_UNSIGNED_BYTE: np.uint8, C.GL_UNSIGNED_SHORT: np.uint16,
               C.GL_UNSIGNED_INT: np.uint32}


def pointer_offset(pointer):
    """The byte offset a pointer argument stands for when a buffer object is bound."""
    if pointer is None:
        return 0
    if isinstance(pointer, (int, np.integer)):
        return int(pointer)
    if isinstance(pointer, ctypes.c_void_p):
        return int(pointer.value or 0)
    off = getattr(pointer, "offset", None)          # softgl.arrays.vbo.VBOOffset / VBO
    if off is not None:
        return int(off)
    return None


def _normalize(a, dtype):
    """Table 2.9: unsigned c / (2^b - 1), signed (2c + 1) / (2^b - 1)."""
    if np.issubdtype(dtype, np.floating):
        return a.astype(np.float32)     # (a copy: read() may give a view of client memory)
    info = np.iinfo(dtype)
    full = float(2 ** (8 * np.dtype(dtype).itemsize) - 1)
    if info.min < 0:
        return ((2.0 * a.astype(np.float64) + 1.0) / full).astype(np.float32)
    return (a.astype(np.float64) / full).astype(np.float32)


class ArrayReader:
    """Reads the elements first..last of one enabled array."""

    def __init__(self, ctx, ptr):
        self.ptr = ptr
        self.dtype = ARRAY_TYPES[ptr.type]
        esize = np.dtype(self.dtype).itemsize
        self.stride = ptr.stride if ptr.stride else ptr.size * esize
        if ptr.buffer:
            buf = ctx.buffers.get(ptr.buffer)
            self.raw = buf.data if buf is not None else np.zeros(0, np.uint8)
            self.offset = pointer_offset(ptr.pointer) or 0
            self.values = None
        else:
            p = ptr.pointer
            if isinstance(p, np.ndarray) and p.dtype != self.dtype and not ptr.stride:
                self.values = np.ascontiguousarray(p, self.dtype).reshape(-1)
            elif isinstance(p, (list, tuple)):
                self.values = np.asarray(p, self.dtype).reshape(-1)
            else:
                self.values = None
            if self.values is not None:
                self.raw = self.values.view(np.uint8)
            else:
                raw = as_bytes(p)
                self.raw = raw if raw is not None else np.zeros(0, np.uint8)
            self.offset = 0

    def read(self, first, count):
        """(count, size) elements, or None if the memory is too short."""
        size = self.ptr.size
        esize = np.dtype(self.dtype).itemsize
        start = self.offset + first * self.stride
        need = start + (count - 1) * self.stride + size * esize if count else start
        if count <= 0:
            return np.zeros((0, size), self.dtype)
        if first < 0 or need > self.raw.size:
            return None
        rows = np.lib.stride_tricks.as_strided(self.raw[start:], shape=(count, size * esize),
                                               strides=(self.stride, 1))
        # copied as bytes first: client memory need not be aligned for dtype
        return np.ascontiguousarray(rows).view(self.dtype).reshape(count, size)


class ArrayError(Exception):
    """Array memory too short for the elements a draw call asks for."""


def read_batch(ctx, first, count):
    """The VertexBatch of elements first .. first + count - 1 of the enabled arrays; None
    when the vertex array is disabled (nothing is drawn)."""
    st = ctx.state
    arrays = st.arrays
    vp = arrays["vertex"]
    if not vp.enabled:
        return None

    def get(name):
        ptr = arrays[name]
        out = ArrayReader(ctx, ptr).read(first, count)
        if out is None:
            raise ArrayError("the %s array is too short for elements %d..%d"
                             % (name, first, first + count - 1))
        return out

    pos = homogeneous(get("vertex"))
    if arrays["color"].enabled:
        c = _normalize(get("color"), ARRAY_TYPES[arrays["color"].type])
        color = np.ones((count, 4), np.float32)
        color[:, :c.shape[1]] = c
    else:
        color = np.asarray(st.current_color, np.float32).reshape(1, 4)
    if arrays["normal"].enabled:
        normal = _normalize(get("normal"), ARRAY_TYPES[arrays["normal"].type])[:, :3]
    else:
        normal = np.asarray(st.current_normal, np.float32).reshape(1, 3)
    tex = []
    for u in range(len(st.current_texcoord)):
        p = arrays["texcoord%d" % u]
        if p.enabled:
            t = get("texcoord%d" % u).astype(np.float32)
            tc = np.zeros((count, 4), np.float32)
            tc[:, 3] = 1.0
            tc[:, :t.shape[1]] = t
            tex.append(tc)
        else:
            tex.append(np.asarray(st.current_texcoord[u], np.float32).reshape(1, 4))
    sec = None
    if arrays["secondary_color"].enabled:
        s = _normalize(get("secondary_color"), ARRAY_TYPES[arrays["secondary_color"].type])
        sec = np.zeros((count, 4), np.float32)
        sec[:, :s.shape[1]] = s
    fog = None
    if arrays["fog_coord"].enabled:
        fog = get("fog_coord").astype(np.float32)[:, 0]
    edge = None
    if arrays["edge_flag"].enabled:
        edge = get("edge_flag")[:, 0] != 0
    else:
        edge = np.array([st.current_edge_flag])
    return VertexBatch(pos, color, normal, tex, sec, fog, edge)


def homogeneous(v):
    """(n, 4) float64 positions from (n, 2..4) coordinates: z = 0 and w = 1 where not
    given (one compiled pass: NumPy's converting column assignments took three times as
    long; parallel for many vertices)."""
    pos = np.empty((v.shape[0], 4), np.float64)
    if v.shape[0] >= PARALLEL_ITEMS:
        _homogeneous_parallel(v, pos)
    else:
        _homogeneous(v, pos)
    return pos


@njit(inline="always", cache=True, nogil=True)
def _homogeneous_vertex(v, pos, i):
    pos[i, 2] = 0.0
    pos[i, 3] = 1.0
    for c in range(v.shape[1]):
        pos[i, c] = v[i, c]


@njit(cache=True, nogil=True)
def _homogeneous(v, pos):
    for i in range(v.shape[0]):
        _homogeneous_vertex(v, pos, i)


@njit(cache=True, nogil=True, parallel=True)
def _homogeneous_parallel(v, pos):
    for i in prange(v.shape[0]):
        _homogeneous_vertex(v, pos, i)


@njit(cache=True, nogil=True)
def index_range(idx):
    """(smallest, largest) of a non-empty int64 index array, in one pass."""
    lo = idx[0]
    hi = idx[0]
    for v in idx:
        lo = min(lo, v)
        hi = max(hi, v)
    return lo, hi


def read_indices(ctx, count, type_, indices):
    """The element indices of glDrawElements as an int64 array (None if too short)."""
    dtype = INDEX_TYPES[type_]
    if ctx.state.element_array_buffer_binding:
        buf = ctx.buffers.get(ctx.state.element_array_buffer_binding)
        raw = buf.data if buf is not None else np.zeros(0, np.uint8)
        off = pointer_offset(indices) or 0
        esize = np.dtype(dtype).itemsize
        if off < 0 or off + count * esize > raw.size:
            return None
        return raw[off:off + count * esize].copy().view(dtype).astype(np.int64)
    if isinstance(indices, np.ndarray):
        a = indices.reshape(-1)
        if a.dtype != dtype:
            a = a.astype(dtype)
    elif isinstance(indices, (list, tuple, range)):
        a = np.asarray(indices, dtype).reshape(-1)
    else:
        raw = as_bytes(indices)
        if raw is None:
            return None
        a = raw[:raw.size - raw.size % np.dtype(dtype).itemsize].view(dtype)
    if a.size < count:
        return None
    return a[:count].astype(np.int64)
