# core_line_stipple: glLineStipple patterns and repeat factors.  The stipple counter runs
# on across the segments of a line strip and a line loop, but restarts for every segment
# of GL_LINES and at every glBegin.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_LINE_STIPPLE)
    glLineWidth(2)
    rows = [(1, 0x00FF), (2, 0x0F0F), (3, 0xAAAA), (1, 0x1C47), (4, 0x8001)]
    for i, (factor, pattern) in enumerate(rows):
        glLineStipple(factor, pattern)
        y = 120.3 - i * 10
        glColor3f(1, 1 - 0.2 * i, 0.2 * i)
        glBegin(GL_LINES)                       # two segments: each restarts the pattern
        glVertex2f(4.2, y); glVertex2f(60.1, y)
        glVertex2f(64.3, y); glVertex2f(124.2, y)
        glEnd()
    glLineStipple(2, 0x33FF)
    glColor3f(0.3, 0.8, 1)
    glBegin(GL_LINE_STRIP)                      # the pattern continues round the corners
    for x, y in ((6.2, 8.3), (30.1, 60.4), (54.3, 8.2), (78.2, 60.1), (102.4, 8.3)):
        glVertex2f(x, y)
    glEnd()
    glLineStipple(1, 0x0FFF)
    glColor3f(1, 0.5, 0.9)
    glBegin(GL_LINE_LOOP)
    for x, y in ((84.3, 20.2), (122.1, 20.4), (122.3, 62.1), (84.2, 62.3)):
        glVertex2f(x, y)
    glEnd()
    glDisable(GL_LINE_STIPPLE)
    glLineWidth(1)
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
glutCreateWindow(b"core_line_stipple")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
