# reference: text
# text_readpixels: values returned by glReadPixels for known framebuffer contents in the
# formats RGB, RGBA, BGR, BGRA, LUMINANCE, LUMINANCE_ALPHA, RED, GREEN, BLUE, ALPHA (no
# alpha buffer: 1) and types UNSIGNED_BYTE, UNSIGNED_SHORT, FLOAT; pixel transfer scale;
# depth (GL_DEPTH_COMPONENT) and stencil (GL_STENCIL_INDEX) reads.  Only the
# values are printed, whatever container they come back in.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

DTYPES = {GL_UNSIGNED_BYTE: np.uint8, GL_UNSIGNED_SHORT: np.uint16, GL_FLOAT: np.float32,
          GL_UNSIGNED_INT: np.uint32}


def values(data, gl_type):
    if isinstance(data, (bytes, bytearray)):
        return np.frombuffer(bytes(data), DTYPES[gl_type])
    return np.asarray(data).ravel()


def show(label, data, gl_type):
    vals = values(data, gl_type)
    if gl_type == GL_FLOAT:
        text = " ".join("%.4f" % (round(float(v), 4) + 0.0) for v in vals)
    else:
        text = " ".join(str(int(v)) for v in vals)
    print(label, "[%d]" % len(vals), text)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(16, 16)
glutCreateWindow(b"text_readpixels")
glViewport(0, 0, 16, 16)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glOrtho(0, 16, 0, 16, -1, 1)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glClearColor(0.0, 0.0, 0.0, 1.0)
glClearDepth(1.0)
glClearStencil(0)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
glEnable(GL_DEPTH_TEST)
glEnable(GL_STENCIL_TEST)
glStencilFunc(GL_ALWAYS, 5, 0xFF)
glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
for x, colour, z in ((0, (1.0, 0.0, 0.0), 0.5), (1, (0.0, 1.0, 0.0), 0.0),
                     (2, (0.0, 0.0, 1.0), -0.5), (3, (0.1, 0.2, 0.3), -0.9)):
    glColor3f(*colour)
    glBegin(GL_QUADS)
    glVertex3f(x, 0, z); glVertex3f(x + 1, 0, z); glVertex3f(x + 1, 2, z); glVertex3f(x, 2, z)
    glEnd()
glDisable(GL_STENCIL_TEST)
glDisable(GL_DEPTH_TEST)
glFinish()
glReadBuffer(GL_BACK)
for fmt_name in ("GL_RGB", "GL_RGBA", "GL_BGR", "GL_BGRA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA",
                 "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA"):
    show("%s UNSIGNED_BYTE" % fmt_name, glReadPixels(0, 0, 4, 1, globals()[fmt_name], GL_UNSIGNED_BYTE),
         GL_UNSIGNED_BYTE)
show("GL_RGB FLOAT", glReadPixels(0, 0, 4, 1, GL_RGB, GL_FLOAT), GL_FLOAT)
show("GL_RGBA UNSIGNED_SHORT", glReadPixels(0, 0, 4, 1, GL_RGBA, GL_UNSIGNED_SHORT), GL_UNSIGNED_SHORT)
show("GL_LUMINANCE FLOAT", glReadPixels(0, 0, 4, 1, GL_LUMINANCE, GL_FLOAT), GL_FLOAT)
show("2 rows RGB UNSIGNED_BYTE x 0..5 y 1..2", glReadPixels(0, 1, 5, 2, GL_RGB, GL_UNSIGNED_BYTE),
     GL_UNSIGNED_BYTE)
show("GL_DEPTH_COMPONENT FLOAT", glReadPixels(0, 0, 5, 1, GL_DEPTH_COMPONENT, GL_FLOAT), GL_FLOAT)
show("GL_STENCIL_INDEX UNSIGNED_BYTE", glReadPixels(0, 0, 5, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE),
     GL_UNSIGNED_BYTE)
glPixelTransferf(GL_RED_SCALE, 0.5)                    # pixel transfer applies to reads too
show("RED_SCALE 0.5: GL_RGB UNSIGNED_BYTE", glReadPixels(0, 0, 4, 1, GL_RGB, GL_UNSIGNED_BYTE),
     GL_UNSIGNED_BYTE)
glPixelTransferf(GL_RED_SCALE, 1.0)
print("glGetError", int(glGetError()))
