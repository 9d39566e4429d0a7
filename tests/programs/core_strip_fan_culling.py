# core_strip_fan_culling: strips, fans, quad strips and polygons keep one orientation for
# all their triangles, so back-face culling removes all or none of each primitive.
# Top row: glFrontFace(GL_CCW); bottom row: glFrontFace(GL_CW).  In each row, left to
# right: strip starting counter-clockwise, strip starting clockwise, fan CCW, fan CW,
# quad strip of (bottom, top) pairs going right (its quads v0 v1 v3 v2 run clockwise),
# polygon CW.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def strip(x0, y0, ccw):
    glBegin(GL_TRIANGLE_STRIP)
    for i in range(6):
        top = (i % 2 == 0) == ccw
        glColor3f(0.2 + 0.15 * i, 0.9 - 0.1 * i, 0.3)
        glVertex2f(x0 + 4.3 + i * 7.9, y0 + (58.2 if top else 6.1))
    glEnd()


def fan(x0, y0, ccw):
    glBegin(GL_TRIANGLE_FAN)
    glColor3f(1, 1, 1)
    glVertex2f(x0 + 32.3, y0 + 32.2)
    for i in range(7):
        a = (1 if ccw else -1) * i * 0.9
        glColor3f(0.5 + 0.5 * math.cos(a), 0.4, 0.5 + 0.5 * math.sin(a))
        glVertex2f(x0 + 32.3 + 27 * math.cos(a), y0 + 32.2 + 27 * math.sin(a))
    glEnd()


def quad_strip_cw(x0, y0):
    # pairs (bottom, top) from left to right: quads (v0 v1 v3 v2) are clockwise
    glBegin(GL_QUAD_STRIP)
    for i in range(4):
        glColor3f(0.3, 0.3 + 0.2 * i, 0.9)
        glVertex2f(x0 + 4.2 + i * 18.3, y0 + 6.4 + 3 * i)
        glVertex2f(x0 + 4.2 + i * 18.3, y0 + 57.6 - 2 * i)
    glEnd()


def polygon_cw(x0, y0):
    glBegin(GL_POLYGON)
    for i in range(6):
        a = -i * math.pi / 3 + 0.2
        glColor3f(0.9, 0.7, 0.1)
        glVertex2f(x0 + 32.1 + 27 * math.cos(a), y0 + 32.3 + 27 * math.sin(a))
    glEnd()


def row(y0):
    strip(0, y0, True)
    strip(64, y0, False)
    fan(128, y0, True)
    fan(192, y0, False)
    quad_strip_cw(256, y0)
    polygon_cw(320, y0)


def display():
    glClearColor(0.15, 0.15, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_CULL_FACE)
    glCullFace(GL_BACK)
    glFrontFace(GL_CCW)
    row(64)
    glFrontFace(GL_CW)
    row(0)
    glFrontFace(GL_CCW)
    glDisable(GL_CULL_FACE)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 384, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 64)
glutCreateWindow(b"core_strip_fan_culling")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
