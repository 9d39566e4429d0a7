# core_line_width: aliased lines of widths 1, 2, 3, 5 and 8 at 0, 20, 45, 70 and 90
# degrees (x-major lines widen vertically, y-major ones horizontally), smooth coloured.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    for row, width in enumerate((1, 2, 3, 5, 8)):
        glLineWidth(width)
        glBegin(GL_LINES)
        for col, degrees in enumerate((0, 20, 45, 70, 90)):
            a = math.radians(degrees)
            cx, cy = 16.3 + col * 32, 16.2 + row * 32
            dx, dy = 12 * math.cos(a), 12 * math.sin(a)
            glColor3f(1, 0.3, 0.1)
            glVertex2f(cx - dx, cy - dy)
            glColor3f(0.2, 0.6, 1)
            glVertex2f(cx + dx, cy + dy)
        glEnd()
    glLineWidth(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 160, 0, 160)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(160, 160)
glutCreateWindow(b"core_line_width")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
