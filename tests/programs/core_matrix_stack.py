# core_matrix_stack: a jointed arm built with glPushMatrix / glPopMatrix and glTranslate /
# glRotate / glScale (order matters), and glLoadMatrixf / glMultMatrixf with a shear given
# column-major (the translation in elements 12..14), drawn as a sheared grid.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def segment(length, colour):
    glColor3f(*colour)
    glBegin(GL_QUADS)
    glVertex2f(0, -4); glVertex2f(length, -4); glVertex2f(length, 4); glVertex2f(0, 4)
    glEnd()


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(20, 20, 0)
    for fingers in range(2):
        glPushMatrix()
        glTranslatef(0, 70 * fingers, 0)
        glRotatef(30, 0, 0, 1)
        segment(50, (0.9, 0.3, 0.2))
        glTranslatef(50, 0, 0)
        glRotatef(-50 + 60 * fingers, 0, 0, 1)
        glPushMatrix()
        glScalef(1, 0.5, 1)
        segment(40, (0.2, 0.8, 0.3))
        glPopMatrix()
        glTranslatef(40, 0, 0)
        for angle in (-40, 0, 40):
            glPushMatrix()
            glRotatef(angle, 0, 0, 1)
            glScalef(0.5, 0.7, 1)
            segment(30, (0.3, 0.5, 1.0))
            glPopMatrix()
        glPopMatrix()
    # column-major: x' = x + 0.5 y + 150, y' = y + 10
    glLoadMatrixf([1, 0, 0, 0,
                   0.5, 1, 0, 0,
                   0, 0, 1, 0,
                   150, 10, 0, 1])
    glMultMatrixf([1.5, 0, 0, 0, 0, 1.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])   # then scale
    glColor3f(1, 1, 0.3)
    glBegin(GL_LINES)
    for i in range(5):
        glVertex2f(i * 10, 0); glVertex2f(i * 10, 40)
        glVertex2f(0, i * 10); glVertex2f(40, i * 10)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 160)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 160)
glutCreateWindow(b"core_matrix_stack")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
