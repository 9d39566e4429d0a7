# core_point_size: aliased points of sizes 1 to 10 (odd and even sizes centre differently),
# at pixel centres and at fractional positions; colour per point.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    for i in range(10):
        glPointSize(i + 1)
        glBegin(GL_POINTS)
        for j, (fx, fy) in enumerate(((0.5, 0.5), (0.0, 0.0), (0.3, 0.8), (0.75, 0.25))):
            glColor3f(0.3 + 0.07 * i, 1 - 0.2 * j, 0.2 * j)
            glVertex2f(8 + 12 * i + fx, 12 + 26 * j + fy)
        glEnd()
    glPointSize(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 112)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 112)
glutCreateWindow(b"core_point_size")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
