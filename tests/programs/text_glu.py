# reference: text
# text_glu: GLU utilities with exact answers: gluProject / gluUnProject round trips under a
# perspective view, gluErrorString for the GL and GLU error codes, and the level sizes
# gluBuild2DMipmaps creates for a non-power-of-two image.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutCreateWindow(b"text_glu")

glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
gluLookAt(1, 2, 5, 0, 0, 0, 0, 1, 0)
model = glGetDoublev(GL_MODELVIEW_MATRIX)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
gluPerspective(50, 64 / 48.0, 1, 20)
projection = glGetDoublev(GL_PROJECTION_MATRIX)
viewport = glGetIntegerv(GL_VIEWPORT)
for point in ((0, 0, 0), (1, 1, 1), (-2, 0.5, -3)):
    wx, wy, wz = gluProject(point[0], point[1], point[2], model, projection, viewport)
    ox, oy, oz = gluUnProject(wx, wy, wz, model, projection, viewport)
    # round before printing so that -1e-17 and +1e-17 both read 0.0000
    print("gluProject%s = %.3f %.3f %.5f  back: %.4f %.4f %.4f" % (
        (point,) + tuple(round(v, 5) + 0.0 for v in (wx, wy, wz, ox, oy, oz))))
for code in ("GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
             "GL_STACK_OVERFLOW", "GL_STACK_UNDERFLOW", "GL_OUT_OF_MEMORY",
             "GLU_INVALID_ENUM", "GLU_INVALID_VALUE", "GLU_OUT_OF_MEMORY"):
    text = gluErrorString(globals()[code])
    print("gluErrorString(%s) = %s" % (code, text.decode() if isinstance(text, bytes) else text))
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
texture = glGenTextures(1)
glBindTexture(GL_TEXTURE_2D, texture)
rgb = np.zeros((6, 10, 3), np.uint8)
gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 10, 6, GL_RGB, GL_UNSIGNED_BYTE, rgb)
for level in range(6):
    width = int(np.asarray(glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH)).ravel()[0])
    height = int(np.asarray(glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT)).ravel()[0])
    print("gluBuild2DMipmaps 10x6: level %d is %dx%d" % (level, width, height))
print("glGetError", int(glGetError()))
