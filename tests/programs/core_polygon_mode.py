# core_polygon_mode: glPolygonMode set separately for front and back faces.  Each column
# draws a counter-clockwise (front) hexagon on top and a clockwise (back) one below, under
# (front, back) modes: (LINE, FILL), (POINT, LINE), (FILL, POINT), FRONT_AND_BACK LINE.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def hexagon(cx, cy, clockwise):
    glBegin(GL_POLYGON)
    for i in range(6):
        a = (-1 if clockwise else 1) * i * math.pi / 3 + 0.25
        glColor3f(0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a), 0.6)
        glVertex2f(cx + 24 * math.cos(a), cy + 24 * math.sin(a))
    glEnd()


def column(index, front_mode, back_mode):
    if back_mode is None:
        glPolygonMode(GL_FRONT_AND_BACK, front_mode)
    else:
        glPolygonMode(GL_FRONT, front_mode)
        glPolygonMode(GL_BACK, back_mode)
    cx = 32.3 + 64 * index
    hexagon(cx, 96.2, clockwise=False)
    hexagon(cx, 32.4, clockwise=True)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glPointSize(4)
    glLineWidth(3)
    column(0, GL_LINE, GL_FILL)
    column(1, GL_POINT, GL_LINE)
    column(2, GL_FILL, GL_POINT)
    column(3, GL_LINE, None)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPointSize(1)
    glLineWidth(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 128)
glutCreateWindow(b"core_polygon_mode")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
