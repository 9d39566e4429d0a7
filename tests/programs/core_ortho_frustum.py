# core_ortho_frustum: the same row of three quads at eye depths -2, -4 and -6, under glOrtho
# (top: equal sizes; the far one is cut by the far plane at 5) and an asymmetric glFrustum
# (bottom: sizes fall off with distance, the view is shifted right).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def quads():
    for i, (x, z) in enumerate(((-2.2, -2.0), (0.0, -4.0), (2.2, -6.0))):
        glBegin(GL_QUADS)          # colours affine in x and y: any split shades the same
        glColor3f(1, 0.3 * i, 0.1); glVertex3f(x - 0.9, -0.9, z)
        glColor3f(0.2, 0.3 * i, 0.5); glVertex3f(x + 0.9, -0.9, z)
        glColor3f(0.2, 1, 0.5); glVertex3f(x + 0.9, 0.9, z)
        glColor3f(1, 1, 0.1); glVertex3f(x - 0.9, 0.9, z)
        glEnd()


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glViewport(0, 64, 192, 64)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-3.3, 3.3, -1.1, 1.1, 1.0, 5.0)
    glMatrixMode(GL_MODELVIEW)
    quads()
    glViewport(0, 0, 192, 64)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.9, 1.5, -0.4, 0.4, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    quads()
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 128)
glutCreateWindow(b"core_ortho_frustum")
glutDisplayFunc(display)
glutMainLoop()
