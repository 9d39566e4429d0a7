# core_homogeneous_w: glVertex4f with w != 1 divides through: three triangles given with
# w = 1, w = 2 (coordinates doubled) and w = 0.5 (halved) land where w = 1 puts them; in
# perspective, w = 0 vertices are points at infinity (directions): lines towards them run
# to the vanishing point of the direction.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glViewport(0, 0, 96, 96)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 10, 0, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    for i, w in enumerate((1.0, 2.0, 0.5)):
        x0 = 0.2 + 3.2 * i
        glBegin(GL_TRIANGLES)
        glColor3f(1, 0.3 * i, 0.2); glVertex4f(x0 * w, 1 * w, 0, w)
        glColor3f(0.2, 1, 0.3 * i); glVertex4f((x0 + 2.8) * w, 1.5 * w, 0, w)
        glColor3f(0.3 * i, 0.2, 1); glVertex4f((x0 + 1.2) * w, (4 + i) * w, 0, w)
        glEnd()
    glViewport(96, 0, 96, 96)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(70, 1, 0.5, 100)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glLineWidth(2)
    glBegin(GL_LINES)
    for i in range(5):
        glColor3f(1, 1, 0.2 * i)
        glVertex4f(-2 + i, -1.2, -2, 1)
        glColor3f(0.2, 0.5, 1)
        glVertex4f(0.3, 0.2, -1, 0)        # the direction (0.3, 0.2, -1) at infinity
    glEnd()
    glLineWidth(1)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 96)
glutCreateWindow(b"core_homogeneous_w")
glutDisplayFunc(display)
glutMainLoop()
