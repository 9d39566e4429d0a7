# core_scissor: glScissor limits glClear and drawing to a window-space box, independent of
# the viewport and of the matrices; boxes partly outside the window, nested clears, and a
# big triangle drawn through a scissor box.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glDisable(GL_SCISSOR_TEST)
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_SCISSOR_TEST)
    for i, (box, colour) in enumerate((((8, 8, 112, 112), (0.8, 0.2, 0.2)),
                                       ((24, 24, 80, 80), (0.2, 0.8, 0.2)),
                                       ((40, 40, 48, 48), (0.2, 0.2, 0.8)),
                                       ((-10, 100, 30, 40), (0.9, 0.9, 0.2)),
                                       ((100, -5, 40, 20), (0.2, 0.9, 0.9)))):
        glScissor(*box)
        glClearColor(*colour, 1)
        glClear(GL_COLOR_BUFFER_BIT)
    glScissor(60, 4, 64, 50)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 1, 1); glVertex2f(-40, -40)
    glColor3f(1, 0, 1); glVertex2f(170, 20)
    glColor3f(1, 0.5, 0); glVertex2f(60, 160)
    glEnd()
    glDisable(GL_SCISSOR_TEST)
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
glutCreateWindow(b"core_scissor")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
