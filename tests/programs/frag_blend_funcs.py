# frag_blend_funcs: glBlendFunc source/destination factors over a colourful background
# (the window has destination alpha, cleared to 0.5 on the right half): SRC_ALPHA /
# ONE_MINUS_SRC_ALPHA, ONE / ONE, DST_COLOR / ZERO, ZERO / SRC_COLOR, ONE_MINUS_DST_COLOR /
# ZERO, SRC_ALPHA / ONE, DST_ALPHA / ONE_MINUS_DST_ALPHA, SRC_ALPHA_SATURATE / ONE.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

FACTORS = [(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), (GL_ONE, GL_ONE), (GL_DST_COLOR, GL_ZERO),
           (GL_ZERO, GL_SRC_COLOR), (GL_ONE_MINUS_DST_COLOR, GL_ZERO), (GL_SRC_ALPHA, GL_ONE),
           (GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA), (GL_SRC_ALPHA_SATURATE, GL_ONE)]


def background():
    glBegin(GL_QUADS)                  # colours affine in x and y
    glColor4f(1, 0, 0, 1); glVertex2f(0, 0)
    glColor4f(0, 1, 0, 1); glVertex2f(256, 0)
    glColor4f(0, 1, 1, 1); glVertex2f(256, 64)
    glColor4f(1, 0, 1, 1); glVertex2f(0, 64)
    glEnd()


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    background()
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE)     # destination alpha 0.5 on the right
    glColor4f(0, 0, 0, 0.5)
    glRectf(128, 0, 256, 64)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glEnable(GL_BLEND)
    for i, (src, dst) in enumerate(FACTORS):
        glBlendFunc(src, dst)
        x = 4 + 32 * i
        glBegin(GL_QUADS)                                   # alpha from 0 (bottom) to 1 (top)
        glColor4f(0.2, 0.6, 1.0, 0.0); glVertex2f(x, 4)
        glColor4f(1.0, 0.6, 0.2, 0.0); glVertex2f(x + 26, 4)
        glColor4f(1.0, 0.6, 0.2, 1.0); glVertex2f(x + 26, 60)
        glColor4f(0.2, 0.6, 1.0, 1.0); glVertex2f(x, 60)
        glEnd()
    glDisable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ZERO)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 64)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_ALPHA)
glutInitWindowSize(256, 64)
glutCreateWindow(b"frag_blend_funcs")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
