# core_clip_lines: wide smooth-coloured lines crossing each of the six planes of a glOrtho
# volume (x, y sides and near/far in depth), lines entirely outside (invisible) and one
# passing through two sides; clipped ends keep the interpolated colour.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

LINES = [
    ((-1.5, -0.6, -2), (0.2, -0.8, -2)),     # left
    ((0.3, -0.5, -2), (1.6, 0.1, -2)),       # right
    ((-0.6, 0.2, -2), (-0.2, 1.7, -2)),      # top
    ((0.5, 0.6, -2), (0.7, -1.9, -2)),       # bottom
    ((-0.8, 0.6, 0.0), (0.1, 0.6, -3.0)),    # near plane at z = -1
    ((-0.8, 0.4, -3.0), (0.1, 0.4, -8.0)),   # far plane at z = -5
    ((-1.8, -1.2, -2), (1.9, 0.9, -2)),      # through two sides
    ((-1.5, 1.2, -2), (1.5, 1.3, -2)),       # above everything
    ((-0.5, -0.2, 2.0), (0.5, -0.2, 0.5)),   # in front of the near plane
]


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glLineWidth(3)
    glBegin(GL_LINES)
    for a, b in LINES:
        glColor3f(1, 0.9, 0.1); glVertex3f(*a)
        glColor3f(0.1, 0.4, 1); glVertex3f(*b)
    glEnd()
    glLineWidth(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, 1, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_clip_lines")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
