# core_perspective_lookat: gluPerspective and gluLookAt: a floor grid of lines and three
# coloured boxes (glutWireCube and filled faces) seen from above and to the side, with the
# depth test on.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def box(x, z, colour):
    glPushMatrix()
    glTranslatef(x, 0.5, z)
    glColor3f(*colour)
    glBegin(GL_QUADS)
    for sign in (-1, 1):
        glVertex3f(-0.5, -0.5, 0.5 * sign); glVertex3f(0.5, -0.5, 0.5 * sign)
        glVertex3f(0.5, 0.5, 0.5 * sign); glVertex3f(-0.5, 0.5, 0.5 * sign)
        glVertex3f(0.5 * sign, -0.5, -0.5); glVertex3f(0.5 * sign, 0.5, -0.5)
        glVertex3f(0.5 * sign, 0.5, 0.5); glVertex3f(0.5 * sign, -0.5, 0.5)
    glEnd()
    glColor3f(1, 1, 1)
    glutWireCube(1.02)
    glPopMatrix()


def display():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glLoadIdentity()
    gluLookAt(4, 3.5, 6, 0, 0.3, 0, 0, 1, 0)
    glColor3f(0.4, 0.6, 0.4)
    glBegin(GL_LINES)
    for i in range(-4, 5):
        glVertex3f(i, 0, -4); glVertex3f(i, 0, 4)
        glVertex3f(-4, 0, i); glVertex3f(4, 0, i)
    glEnd()
    box(0, 0, (0.9, 0.2, 0.2))
    box(2, -1.5, (0.2, 0.8, 0.3))
    box(-1.5, 1.5, (0.2, 0.4, 0.9))
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(h), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 144)
glutCreateWindow(b"core_perspective_lookat")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
