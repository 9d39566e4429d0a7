# frag_stencil_ops: glStencilOp counts overlaps: five overlapping discs increment the
# stencil (GL_INCR), then quads with glStencilFunc(GL_EQUAL, n) paint each count in its
# own colour; GL_DECR, GL_INVERT, GL_ZERO and GL_REPLACE act on a second area, and
# glStencilMask limits the writable bits.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def disc(cx, cy, r):
    glBegin(GL_TRIANGLE_FAN)
    glVertex2f(cx, cy)
    for i in range(33):
        a = 2 * math.pi * i / 32
        glVertex2f(cx + r * math.cos(a), cy + r * math.sin(a))
    glEnd()


def paint_counts(x0, x1, palette):
    for value, colour in palette:
        glStencilFunc(GL_EQUAL, value, 0xFF)
        glColor3f(*colour)
        glRectf(x0, 0, x1, 128)


def display():
    glClearColor(0, 0, 0, 1)
    glClearStencil(0)
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    glStencilFunc(GL_ALWAYS, 0, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR)
    for i in range(5):
        a = 2 * math.pi * i / 5
        disc(48 + 18 * math.cos(a), 64 + 18 * math.sin(a), 28)
    # right area: start at 5 everywhere, then DECR in a disc, INVERT in a band, ZERO in a
    # box, REPLACE with 3 through a write mask of 0x01 in another box
    glEnable(GL_SCISSOR_TEST)
    glScissor(100, 0, 92, 128)
    glClearStencil(5)
    glClear(GL_STENCIL_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR)
    disc(146, 96, 26)
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT)
    glRectf(104, 60, 188, 76)
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO)
    glRectf(106, 8, 140, 40)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glStencilFunc(GL_ALWAYS, 2, 0xFF)
    glStencilMask(0x01)                              # 5 = 101b -> 100b = 4
    glRectf(150, 8, 186, 40)
    glStencilMask(0xFF)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    palette = [(1, (0.3, 0, 0)), (2, (0.6, 0.1, 0)), (3, (0.9, 0.4, 0)), (4, (1, 0.8, 0.2)),
               (5, (1, 1, 1)), (0, (0, 0.3, 0.6)), (250, (0.2, 1, 0.4)), (251, (0.6, 0.2, 1))]
    paint_counts(0, 192, palette)
    glDisable(GL_STENCIL_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 192, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_STENCIL)
glutInitWindowSize(192, 128)
glutCreateWindow(b"frag_stencil_ops")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
