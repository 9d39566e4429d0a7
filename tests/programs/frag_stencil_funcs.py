# frag_stencil_funcs: a stencil pattern (value 1 inside a star, 0 outside, 2 in a bar) is
# tested with each of the eight stencil functions against reference 1 (with mask 0x03),
# one column each; and the depth-fail / depth-pass ops (GL_INCR on zpass only) mark where
# a quad passed the depth test.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys

FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]


def star():
    glBegin(GL_TRIANGLE_FAN)
    glVertex2f(128, 60)
    for i in range(11):
        a = math.pi / 2 + i * math.pi / 5
        r = 56 if i % 2 == 0 else 24
        glVertex2f(128 + r * math.cos(a) * 2, 60 + r * math.sin(a))
    glEnd()


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClearStencil(0)
    glClearDepth(1)
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    star()
    glStencilFunc(GL_ALWAYS, 2, 0xFF)
    glRectf(0, 100, 256, 112)
    glStencilFunc(GL_ALWAYS, 6, 0xFF)               # 6 & 3 = 2
    glRectf(0, 4, 256, 12)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    for i, func in enumerate(FUNCS):
        glStencilFunc(func, 1, 0x03)
        glColor3f(0.3 + 0.1 * i, 1 - 0.1 * i, 0.5)
        glRectf(32 * i + 1, 0, 32 * i + 31, 128)
    # depth-pass marking: a near quad, then a far one counts only where it passes
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glEnable(GL_DEPTH_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    glColor3f(0.2, 0.2, 1)
    glBegin(GL_QUADS)
    glVertex3f(10, 116, 0.5); glVertex3f(120, 116, 0.5); glVertex3f(120, 126, 0.5); glVertex3f(10, 126, 0.5)
    glEnd()
    glStencilOp(GL_KEEP, GL_INCR, GL_KEEP)           # zfail only
    glColor3f(1, 1, 0)
    glBegin(GL_QUADS)
    glVertex3f(60, 114, -0.5); glVertex3f(250, 114, -0.5); glVertex3f(250, 128, -0.5); glVertex3f(60, 128, -0.5)
    glEnd()
    glDisable(GL_DEPTH_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glStencilFunc(GL_EQUAL, 2, 0xFF)                 # passed the depth test and then failed
    glColor3f(1, 0, 1)
    glRectf(0, 114, 256, 128)
    glDisable(GL_STENCIL_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 256, 0, 128, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_STENCIL | GLUT_DEPTH)
glutInitWindowSize(256, 128)
glutCreateWindow(b"frag_stencil_funcs")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
