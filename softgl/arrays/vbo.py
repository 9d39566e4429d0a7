"""PyOpenGL's `OpenGL.arrays.vbo.VBO`: a buffer object that owns a NumPy array.

    buf = VBO(array)            # GL_ARRAY_BUFFER, GL_DYNAMIC_DRAW
    buf.bind()                  # creates the buffer and uploads the data on first use
    glVertexPointer(3, GL_FLOAT, 24, buf)          # the VBO stands for offset 0
    glColorPointer(3, GL_FLOAT, 24, buf + 12)      # a VBOOffset
    buf[0:2] = new_rows                            # copied to the buffer at the next bind
    buf.unbind(); buf.delete()
"""
import numpy as np


def _gl():
    from softgl import GL
    return GL


def _enum(value, default):
    if value is None:
        return default
    if isinstance(value, str):
        return getattr(_gl(), value)
    return int(value)


class VBO:
    def __init__(self, data, usage="GL_DYNAMIC_DRAW", target="GL_ARRAY_BUFFER", size=None):
        GL = _gl()
        self.usage = _enum(usage, GL.GL_DYNAMIC_DRAW)
        self.target = _enum(target, GL.GL_ARRAY_BUFFER)
        self.buffers = []
        self.data = None
        self.size = size
        self.copied = False
        self._dirty = []
        self.set_array(data, size)

    # -- data
    def set_array(self, data, size=None):
        self.data = np.ascontiguousarray(data) if data is not None else None
        self.size = size if size is not None else (self.data.nbytes if self.data is not None else 0)
        self.copied = False
        self._dirty = []

    def __getitem__(self, key):
        return self.data[key]

    def __setitem__(self, key, value):
        self.data[key] = value
        if self.copied:
            flat = self.data.view(np.uint8).reshape(-1)
            rows = np.arange(self.data.shape[0])[key]
            rows = np.atleast_1d(rows)
            row_bytes = self.data.nbytes // max(self.data.shape[0], 1)
            lo, hi = int(rows.min()) * row_bytes, (int(rows.max()) + 1) * row_bytes
            self._dirty.append((lo, flat[lo:hi].copy()))

    def __len__(self):
        return len(self.data) if self.data is not None else 0

    # -- GL
    def create_buffers(self):
        if not self.buffers:
            self.buffers = [int(_gl().glGenBuffers(1))]
        return self.buffers

    def copy_data(self):
        GL = _gl()
        if not self.copied:
            GL.glBufferData(self.target, self.size,
                            self.data if self.data is not None else None, self.usage)
            self.copied = True
            self._dirty = []
        for offset, chunk in self._dirty:
            GL.glBufferSubData(self.target, offset, chunk.size, chunk)
        self._dirty = []

    def bind(self):
        self.create_buffers()
        _gl().glBindBuffer(self.target, self.buffers[0])
        self.copy_data()

    __enter__ = bind

    def unbind(self):
        _gl().glBindBuffer(self.target, 0)

    def __exit__(self, *exc):
        self.unbind()

    def delete(self):
        if self.buffers:
            _gl().glDeleteBuffers(len(self.buffers), self.buffers)
            self.buffers = []
            self.copied = False

    # -- as a pointer argument
    offset = 0

    def __add__(self, other):
        return VBOOffset(self, int(other))

    def __int__(self):
        return 0


class VBOOffset:
    """A byte offset into a bound VBO, as a gl*Pointer argument."""

    def __init__(self, vbo, offset):
        self.vbo = vbo
        self.offset = offset

    def __add__(self, other):
        return VBOOffset(self.vbo, self.offset + int(other))

    def __int__(self):
        return self.offset


def mapVBO(vbo, access=None):
    GL = _gl()
    vbo.bind()
    return GL.glMapBuffer(vbo.target, GL.GL_READ_WRITE if access is None else access)
