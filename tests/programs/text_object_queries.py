# reference: text
# text_object_queries: texture and buffer objects read back: glIsTexture / glIsBuffer,
# bindings, glGetTexLevelParameteriv (width, height, border, internal format),
# glGetTexParameter after changes, glGetTexImage of an uploaded image,
# glGetBufferParameteriv (size, usage) and glGetBufferSubData after glBufferSubData.
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np
import sys


def ints(values):
    return " ".join(str(int(v)) for v in np.asarray(values).ravel())


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(32, 32)
glutCreateWindow(b"text_object_queries")
print("glIsTexture(5) before binding:", bool(glIsTexture(5)))
glBindTexture(GL_TEXTURE_2D, 5)
print("glIsTexture(5) after binding:", bool(glIsTexture(5)))
print("GL_TEXTURE_BINDING_2D", ints(glGetIntegerv(GL_TEXTURE_BINDING_2D)))
image = np.arange(4 * 2 * 3, dtype=np.uint8).reshape(2, 4, 3) * 10
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glPixelStorei(GL_PACK_ALIGNMENT, 1)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
for pname in ("GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_BORDER"):
    print(pname, ints(glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, globals()[pname])))
print("level 1 width (undefined)", ints(glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH)))
data = glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE)
values = np.frombuffer(bytes(data), np.uint8) if isinstance(data, (bytes, bytearray)) else np.asarray(data).ravel()
print("glGetTexImage RGB:", ints(values))
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T"):
    print(pname, ints(glGetTexParameteriv(GL_TEXTURE_2D, globals()[pname])))
glBindTexture(GL_TEXTURE_2D, 6)
print("texture 6 is a separate object: min filter", ints(glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER)))
glDeleteTextures([5])
print("after glDeleteTextures([5]): glIsTexture(5)", bool(glIsTexture(5)),
      "binding", ints(glGetIntegerv(GL_TEXTURE_BINDING_2D)))
glDeleteTextures([6])
print("deleting the bound texture resets the binding to", ints(glGetIntegerv(GL_TEXTURE_BINDING_2D)))
print("glIsBuffer(3) before binding:", bool(glIsBuffer(3)))
glBindBuffer(GL_ARRAY_BUFFER, 3)
print("glIsBuffer(3) after binding:", bool(glIsBuffer(3)))
glBufferData(GL_ARRAY_BUFFER, 16, np.arange(16, dtype=np.uint8), GL_DYNAMIC_DRAW)
def first(values):
    return int(np.asarray(values).ravel()[0])


print("GL_BUFFER_SIZE", first(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE)),
      "GL_BUFFER_USAGE", first(glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE)))
glBufferSubData(GL_ARRAY_BUFFER, 4, 4, np.array([200, 201, 202, 203], np.uint8))
data = glGetBufferSubData(GL_ARRAY_BUFFER, 2, 8)
values = np.frombuffer(bytes(data), np.uint8) if isinstance(data, (bytes, bytearray)) else np.asarray(data).view(np.uint8).ravel()
print("glGetBufferSubData(2, 8):", ints(values))
print("GL_ARRAY_BUFFER_BINDING", ints(glGetIntegerv(GL_ARRAY_BUFFER_BINDING)))
glDeleteBuffers(1, [3])
print("after glDeleteBuffers: glIsBuffer(3)", bool(glIsBuffer(3)),
      "binding", ints(glGetIntegerv(GL_ARRAY_BUFFER_BINDING)))
print("glGetError", int(glGetError()))
