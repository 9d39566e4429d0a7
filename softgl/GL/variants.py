"""PyOpenGL's convenience forms of GL 1.x entry points that the chapter modules do not define
(found by tools/audit_gl_api.py), and GL_EXT_compiled_vertex_array.

glVertex / glTexCoord take 1-4 numbers or one sequence; the typed pointer forms take an
array and derive size and stride from it (glColorPointerui, glEdgeFlagPointerb);
glGetPolygonStippleub is glGetPolygonStipple; glReadPixelsd reads floats as float64.
glLockArraysEXT / glUnlockArraysEXT only check their arguments: softgl reads client arrays
at draw time anyway, so locking changes nothing but the errors of a second lock.
"""
import numpy as np

from softgl.engine import context as _cx
from softgl.engine import immediate as _im
from softgl.GL import constants as C
from softgl.GL import pixels as _pixels
from softgl.GL import rasterization as _rasterization
from softgl.GL import vertex_arrays as _arrays
from softgl.GL._command import GL_INVALID_OPERATION, GL_INVALID_VALUE, command, fail

__all__ = ["glVertex", "glTexCoord", "glColorPointerui", "glColorPointerus",
           "glEdgeFlagPointerb", "glGetPolygonStippleub", "glReadPixelsd", "glLockArraysEXT",
           "glUnlockArraysEXT"]


def _components(args):
    if len(args) == 1 and not np.isscalar(args[0]):
        args = tuple(args[0])
    return args


def glVertex(*args):
    """glVertex(x, y[, z[, w]]) or glVertex(sequence): glVertex2d/3d/4d by the count."""
    c = _components(args)
    if len(c) == 2:
        _im.vertex2(c[0], c[1])
    elif len(c) == 3:
        _im.vertex3(c[0], c[1], c[2])
    elif len(c) == 4:
        _im.vertex4(c[0], c[1], c[2], c[3])
    else:
        raise TypeError("glVertex takes 2, 3 or 4 coordinates, got %d" % len(c))


def glTexCoord(*args):
    """glTexCoord(s[, t[, r[, q]]]) or glTexCoord(sequence), for texture unit 0."""
    c = _components(args)
    if not 1 <= len(c) <= 4:
        raise TypeError("glTexCoord takes 1 to 4 coordinates, got %d" % len(c))
    full = list(c) + [0.0, 0.0, 1.0][len(c) - 1:]
    _im.texcoord(0, full[0], full[1], full[2], full[3])


def _typed_color(gl_type, dtype):
    def pointer(array):
        a = np.ascontiguousarray(np.asarray(array, dtype))
        _arrays.glColorPointer(a.shape[-1] if a.ndim > 1 else 4, gl_type, 0, a)
    return pointer


glColorPointerui = _typed_color(C.GL_UNSIGNED_INT, np.uint32)
glColorPointerus = _typed_color(C.GL_UNSIGNED_SHORT, np.uint16)
glColorPointerui.__name__ = "glColorPointerui"
glColorPointerus.__name__ = "glColorPointerus"


def glEdgeFlagPointerb(array):
    """Edge flags from an array of booleans or bytes."""
    _arrays.glEdgeFlagPointer(0, np.ascontiguousarray(np.asarray(array).astype(np.uint8)))


glGetPolygonStippleub = _rasterization.glGetPolygonStipple


def glReadPixelsd(x, y, width, height, format, array=None):
    """glReadPixelsf's values as float64."""
    r = _pixels.glReadPixelsf(x, y, width, height, format)
    out = None if r is None else np.asarray(r, np.float64)
    if array is not None and out is not None:
        np.asarray(array).reshape(-1)[:out.size] = out.reshape(-1)
        return array
    return out


@command(compiled=False)
def glLockArraysEXT(first, count):
    ctx = _cx.get()
    if int(first) < 0 or int(count) <= 0:
        fail(GL_INVALID_VALUE, glLockArraysEXT, (first, count))
        return
    if getattr(ctx, "arrays_locked", None) is not None:
        fail(GL_INVALID_OPERATION, glLockArraysEXT, (first, count))
        return
    ctx.arrays_locked = (int(first), int(count))


@command(compiled=False)
def glUnlockArraysEXT():
    ctx = _cx.get()
    if getattr(ctx, "arrays_locked", None) is None:
        fail(GL_INVALID_OPERATION, glUnlockArraysEXT, ())
        return
    ctx.arrays_locked = None
