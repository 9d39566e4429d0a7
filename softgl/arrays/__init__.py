"""PyOpenGL's `OpenGL.arrays`: array helpers that PyOpenGL programs import.

softgl accepts NumPy arrays, sequences, bytes and ctypes arrays wherever PyOpenGL does, so
these helpers mostly convert to NumPy arrays of the GL type.
"""
import ctypes

import numpy as np

from softgl.arrays import vbo  # noqa: F401


class ArrayDatatype:
    """PyOpenGL's ArrayDatatype: conversions and sizes of array arguments."""
    typeCode = None
    dtype = np.float64

    @classmethod
    def asArray(cls, value, typeCode=None):
        dt = _DTYPES.get(typeCode, cls.dtype) if typeCode is not None else cls.dtype
        return np.ascontiguousarray(np.asarray(value, dt))

    @classmethod
    def arrayByteCount(cls, value):
        return np.asarray(value).nbytes

    @classmethod
    def arraySize(cls, value, typeCode=None):
        return np.asarray(value).size

    @classmethod
    def dimensions(cls, value):
        return np.asarray(value).shape

    @classmethod
    def zeros(cls, dims, typeCode=None):
        dt = _DTYPES.get(typeCode, cls.dtype) if typeCode is not None else cls.dtype
        return np.zeros(dims, dt)

    @classmethod
    def dataPointer(cls, value):
        return np.asarray(value).ctypes.data

    voidDataPointer = dataPointer


def _typed(dtype, name):
    return type(name, (ArrayDatatype,), {"dtype": dtype})


from softgl.GL import constants as _C  # noqa: E402

_DTYPES = {_C.GL_FLOAT: np.float32, _C.GL_DOUBLE: np.float64, _C.GL_INT: np.int32,
           _C.GL_UNSIGNED_INT: np.uint32, _C.GL_SHORT: np.int16,
           _C.GL_UNSIGNED_SHORT: np.uint16, _C.GL_BYTE: np.int8, _C.GL_UNSIGNED_BYTE: np.uint8}

GLfloatArray = _typed(np.float32, "GLfloatArray")
GLdoubleArray = _typed(np.float64, "GLdoubleArray")
GLclampfArray = _typed(np.float32, "GLclampfArray")
GLclampdArray = _typed(np.float64, "GLclampdArray")
GLintArray = _typed(np.int32, "GLintArray")
GLuintArray = _typed(np.uint32, "GLuintArray")
GLshortArray = _typed(np.int16, "GLshortArray")
GLushortArray = _typed(np.uint16, "GLushortArray")
GLbyteArray = _typed(np.int8, "GLbyteArray")
GLubyteArray = _typed(np.uint8, "GLubyteArray")
GLbooleanArray = _typed(np.uint8, "GLbooleanArray")
GLenumArray = _typed(np.uint32, "GLenumArray")
GLsizeiArray = _typed(np.int32, "GLsizeiArray")
ADT = ArrayDatatype


def asVoidArray(value):
    return np.ascontiguousarray(value)
