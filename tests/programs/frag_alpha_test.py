# frag_alpha_test: glAlphaFunc with each of the eight functions against reference 0.5,
# on quads whose alpha runs from 0 (left) to 1 (right); a row tests GL_EQUAL against an
# alpha that is exactly 0.5 everywhere.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]


def display():
    glClearColor(0.2, 0.2, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_ALPHA_TEST)
    for i, func in enumerate(FUNCS):
        glAlphaFunc(func, 0.5)
        y = 4 + 14 * i
        glBegin(GL_QUADS)
        glColor4f(1, 0.4, 0.1, 0.0); glVertex2f(4, y)
        glColor4f(0.3, 1, 0.4, 1.0); glVertex2f(124, y)
        glVertex2f(124, y + 10)
        glColor4f(1, 0.4, 0.1, 0.0); glVertex2f(4, y + 10)
        glEnd()
    glAlphaFunc(GL_EQUAL, 0.5)
    glColor4f(1, 1, 1, 0.5)
    glRectf(4, 116, 124, 124)
    glAlphaFunc(GL_ALWAYS, 0)
    glDisable(GL_ALPHA_TEST)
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
glutCreateWindow(b"frag_alpha_test")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
