"""What every GL entry point shares: the glBegin/glEnd rule, display-list recording, errors,
and PyOpenGL's argument conventions (scalars, sequences, NumPy arrays, ctypes arrays).
"""
import ctypes
import functools

import numpy as np

from softgl.engine import context as _cx
from softgl.engine import display_list as _dl
from softgl.engine import immediate as _im
from softgl.GL import constants as C

GL_INVALID_ENUM = C.GL_INVALID_ENUM
GL_INVALID_VALUE = C.GL_INVALID_VALUE
GL_INVALID_OPERATION = C.GL_INVALID_OPERATION
GL_STACK_OVERFLOW = C.GL_STACK_OVERFLOW
GL_STACK_UNDERFLOW = C.GL_STACK_UNDERFLOW
GL_OUT_OF_MEMORY = C.GL_OUT_OF_MEMORY


def command(compiled=True, in_begin=False):
    """Decorate a GL entry point.

    compiled: inside glNewList the call is recorded (and executed only for
    GL_COMPILE_AND_EXECUTE); in_begin: the call is allowed between glBegin and glEnd
    (otherwise it sets GL_INVALID_OPERATION there and is ignored, §2.6.3)."""
    def decorate(func):
        @functools.wraps(func)
        def entry(*args, **kwargs):
            if _im.in_begin and not in_begin:
                fail(GL_INVALID_OPERATION, entry, args)
                return None
            if compiled:
                rec = _dl.recording()
                if rec is not None:
                    rec.record_call(func, args)
                    if not rec.execute:
                        return None
            return func(*args, **kwargs)
        entry.__wrapped__ = func
        return entry
    return decorate


def fail(code, op, args=()):
    """Record a GL error (and raise GLError when error checking is on)."""
    _cx.fail(_cx.get(), code, op, args)


def ctx():
    return _cx.get()


def touch(c):
    """Mark state that affects rendering as changed."""
    c.version += 1


def enum(value):
    """A GL enum argument as a plain int (IntConstant, numpy ints and bools included)."""
    return int(value)


def values(v, count=None, dtype=np.float64):
    """A vector argument (sequence, NumPy array, ctypes array or pointer) as a flat array."""
    if isinstance(v, ctypes.Array):
        a = np.ctypeslib.as_array(v).reshape(-1)
    elif isinstance(v, (bytes, bytearray, memoryview)):
        a = np.frombuffer(v, np.uint8)
    else:
        a = np.asarray(v)
        if a.dtype == object:
            a = np.asarray(a.tolist(), dtype)
        a = a.reshape(-1)
    if count is not None and a.size < count:
        raise ValueError("expected at least %d values, got %d" % (count, a.size))
    return a.astype(dtype, copy=False) if dtype is not None else a


def floats(v, count=None):
    return [float(x) for x in values(v, count)[: count if count is not None else None]]


def as_bool(v):
    return bool(v)


# Normalisation of integer colour components to [0, 1] (Table 2.9 of the GL 1.5 spec).
def norm_ubyte(c):
    return c / 255.0


def norm_byte(c):
    return (2.0 * c + 1.0) / 255.0


def norm_ushort(c):
    return c / 65535.0


def norm_short(c):
    return (2.0 * c + 1.0) / 65535.0


def norm_uint(c):
    return c / 4294967295.0


def norm_int(c):
    return (2.0 * c + 1.0) / 4294967295.0
