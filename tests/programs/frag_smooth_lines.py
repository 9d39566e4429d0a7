# frag_smooth_lines: antialiased points and lines (GL_POINT_SMOOTH, GL_LINE_SMOOTH) blended
# with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA: coverage becomes alpha at the edges.  Wide and
# thin lines at several angles, points of several sizes.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def display():
    glClearColor(0, 0, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glEnable(GL_LINE_SMOOTH)
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST)
    for i, width in enumerate((1.0, 2.0, 3.5)):
        glLineWidth(width)
        glColor3f(1, 0.9 - 0.3 * i, 0.3 + 0.3 * i)
        glBegin(GL_LINES)
        for k in range(6):
            a = math.radians(8 + 15 * k)
            glVertex2f(8 + 40 * i, 8)
            glVertex2f(8 + 40 * i + 34 * math.cos(a), 8 + 34 * math.sin(a))
        glEnd()
    glDisable(GL_LINE_SMOOTH)
    glEnable(GL_POINT_SMOOTH)
    for i, size in enumerate((2.0, 4.0, 6.5, 9.0)):
        glPointSize(size)
        glColor3f(0.4, 1, 0.6)
        glBegin(GL_POINTS)
        glVertex2f(14.3 + 26 * i, 56.6)
        glEnd()
    glDisable(GL_POINT_SMOOTH)
    glDisable(GL_BLEND)
    glLineWidth(1)
    glPointSize(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 72)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 72)
glutCreateWindow(b"frag_smooth_lines")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
