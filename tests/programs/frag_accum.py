# frag_accum: the accumulation buffer (GLUT_ACCUM): a moving bar is drawn eight times and
# added with glAccum(GL_ACCUM, 1/8) into a motion blur; GL_LOAD, GL_MULT, GL_ADD and
# GL_RETURN with a scale build the other rows; glClearAccum clears with a colour.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def bar(x, y, colour):
    glColor3f(*colour)
    glRectf(x, y, x + 10, y + 30)


def display():
    glClearAccum(0, 0, 0, 0)
    glClear(GL_ACCUM_BUFFER_BIT)
    for i in range(8):
        glClearColor(0, 0, 0, 1)
        glClear(GL_COLOR_BUFFER_BIT)
        bar(10 + 12 * i, 50, (1, 0.8, 0.3))
        glAccum(GL_ACCUM, 1.0 / 8)
    glAccum(GL_RETURN, 1.0)
    # a second picture: LOAD, MULT by 0.5, ADD 0.2, RETURN with scale 1.5, below
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 128, 44)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    bar(10, 8, (0.2, 0.6, 1.0))
    glColor3f(1, 0.3, 0.3)
    glRectf(40, 8, 70, 38)
    glAccum(GL_LOAD, 1.0)
    glAccum(GL_MULT, 0.5)
    glAccum(GL_ADD, 0.2)
    glAccum(GL_RETURN, 1.5)
    glScissor(90, 0, 38, 44)
    glClearAccum(0.1, 0.8, 0.2, 1)
    glClear(GL_ACCUM_BUFFER_BIT)
    glAccum(GL_RETURN, 1.0)
    glDisable(GL_SCISSOR_TEST)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 96)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM)
glutInitWindowSize(128, 96)
glutCreateWindow(b"frag_accum")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
