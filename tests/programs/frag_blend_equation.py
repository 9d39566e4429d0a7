# frag_blend_equation: glBlendEquation FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT,
# MIN and MAX (factors ignored for MIN/MAX), and glBlendColor with GL_CONSTANT_COLOR /
# GL_ONE_MINUS_CONSTANT_ALPHA, over a grey ramp.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS)
    glColor3f(0, 0, 0); glVertex2f(0, 0); glVertex2f(0, 64)
    glColor3f(1, 1, 1); glVertex2f(192, 64); glVertex2f(192, 0)
    glEnd()
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    for i, equation in enumerate((GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                  GL_MIN, GL_MAX)):
        glBlendEquation(equation)
        glColor4f(0.6, 0.3, 0.1, 1)
        glRectf(2, 2 + 10 * i, 190, 10 + 10 * i)
    glBlendEquation(GL_FUNC_ADD)
    glBlendColor(0.2, 0.8, 0.4, 0.25)
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA)
    glColor4f(1, 1, 1, 1)
    glRectf(2, 52, 190, 62)
    glDisable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ZERO)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 192, 0, 64)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 64)
glutCreateWindow(b"frag_blend_equation")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
