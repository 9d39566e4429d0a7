"""PyOpenGL's `OpenGL.constants`: the ctypes types of the GL API (GLfloat, GLint, ...) and
fixed-size array types such as GLfloat_3, which PyOpenGL programs use for vectors."""
import ctypes

from softgl.GL.constants import GL_FALSE, GL_TRUE  # noqa: F401

GLenum = ctypes.c_uint
GLboolean = ctypes.c_ubyte
GLbitfield = ctypes.c_uint
GLbyte = ctypes.c_byte
GLshort = ctypes.c_short
GLint = ctypes.c_int
GLsizei = ctypes.c_int
GLubyte = ctypes.c_ubyte
GLushort = ctypes.c_ushort
GLuint = ctypes.c_uint
GLfloat = ctypes.c_float
GLclampf = ctypes.c_float
GLdouble = ctypes.c_double
GLclampd = ctypes.c_double
GLchar = ctypes.c_char
GLcharARB = ctypes.c_char
GLvoid = None
GLintptr = ctypes.c_ssize_t
GLsizeiptr = ctypes.c_ssize_t
GLint64 = ctypes.c_int64
GLuint64 = ctypes.c_uint64
GLhandle = ctypes.c_uint
GLhalfARB = ctypes.c_ushort
GLvoidp = ctypes.c_void_p

for _name in ("GLfloat", "GLdouble", "GLint", "GLuint", "GLshort", "GLushort", "GLbyte",
              "GLubyte", "GLboolean", "GLenum", "GLsizei", "GLclampf", "GLclampd"):
    for _n in range(2, 17):
        globals()["%s_%d" % (_name, _n)] = globals()[_name] * _n
del _name, _n
