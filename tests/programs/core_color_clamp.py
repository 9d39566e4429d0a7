# core_color_clamp: vertex colours outside [0, 1] are clamped before rasterization
# (glColor3f(2, -1, 0.5) draws as (1, 0, 0.5)); integer colour commands map their full
# range onto [0, 1] (glColor3ub, glColor3us, glColor3b with negative values clamping to 0).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.5, 0.5, 0.5, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(2.0, -1.0, 0.5)
    glRectf(2, 66, 30, 126)
    glBegin(GL_QUADS)                          # smooth between out-of-range colours
    glColor3f(-1, -1, -1); glVertex2f(34, 66)
    glColor3f(3, 3, 3); glVertex2f(62, 66)
    glColor3f(3, 3, 3); glVertex2f(62, 126)
    glColor3f(-1, -1, -1); glVertex2f(34, 126)
    glEnd()
    glColor3ub(255, 128, 0)
    glRectf(66, 66, 94, 126)
    glColor3us(0, 32768, 65535)
    glRectf(98, 66, 126, 126)
    glColor3b(127, -128, 64)
    glRectf(2, 2, 30, 62)
    glColor3i(2147483647, 0, 1073741824)
    glRectf(34, 2, 62, 62)
    glColor4d(0.25, 0.75, 1.5, 1)
    glRectf(66, 2, 94, 62)
    glColor3fv([0.1, 0.9, 0.4])
    glRectf(98, 2, 126, 62)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_color_clamp")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
