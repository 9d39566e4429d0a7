# reference: text
# text_get_conversions: one piece of state read through glGetBooleanv, glGetIntegerv,
# glGetFloatv and glGetDoublev: booleans become 0/1, enums become their values, floats
# round to the nearest integer, and colours / normals map [-1, 1] linearly onto the full
# integer range when read as integers.
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np
import sys


def all_ways(label, pname):
    b = " ".join("1" if v else "0" for v in np.asarray(glGetBooleanv(pname)).ravel())
    i = " ".join(str(int(v)) for v in np.asarray(glGetIntegerv(pname)).ravel())
    f = " ".join("%.4f" % (round(float(v), 4) + 0.0) for v in np.asarray(glGetFloatv(pname)).ravel())
    d = " ".join("%.4f" % (round(float(v), 4) + 0.0) for v in np.asarray(glGetDoublev(pname)).ravel())
    print(label)
    print("    boolean", b)
    print("    integer", i)
    print("    float  ", f)
    print("    double ", d)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(32, 32)
glutCreateWindow(b"text_get_conversions")
glColor4f(1.0, 0.5, 0.0, 0.25)
all_ways("GL_CURRENT_COLOR after glColor4f(1, 0.5, 0, 0.25)", GL_CURRENT_COLOR)
glNormal3f(0.0, -1.0, 0.6)
all_ways("GL_CURRENT_NORMAL after glNormal3f(0, -1, 0.6)", GL_CURRENT_NORMAL)
glLineWidth(2.6)
all_ways("GL_LINE_WIDTH 2.6", GL_LINE_WIDTH)
glPointSize(3.4)
all_ways("GL_POINT_SIZE 3.4", GL_POINT_SIZE)
glDepthRange(0.25, 0.75)
all_ways("GL_DEPTH_RANGE 0.25 0.75", GL_DEPTH_RANGE)
glClearColor(0.2, 0.4, 0.6, 0.8)
all_ways("GL_COLOR_CLEAR_VALUE 0.2 0.4 0.6 0.8", GL_COLOR_CLEAR_VALUE)
glDepthFunc(GL_GEQUAL)
all_ways("GL_DEPTH_FUNC GL_GEQUAL", GL_DEPTH_FUNC)
glEnable(GL_CULL_FACE)
all_ways("GL_CULL_FACE enabled", GL_CULL_FACE)
glViewport(3, 4, 20, 10)
all_ways("GL_VIEWPORT 3 4 20 10", GL_VIEWPORT)
glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)
all_ways("GL_COLOR_WRITEMASK 1 0 1 0", GL_COLOR_WRITEMASK)
glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glTranslatef(0.5, -2.5, 3.0)
glScalef(1.5, 1.0, 1.0)
# (not as integers: Mesa 22 maps matrix elements like colours there, against the spec)
m = " ".join("%.4f" % (round(float(v), 4) + 0.0) for v in np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX)).ravel())
print("GL_MODELVIEW_MATRIX as float", m)
print("GL_MODELVIEW_MATRIX as boolean", " ".join("1" if v else "0" for v in np.asarray(glGetBooleanv(GL_MODELVIEW_MATRIX)).ravel()))
print("glGetError", int(glGetError()))
