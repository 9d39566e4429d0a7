# core_eval_curve: one-dimensional evaluators -- a cubic Bezier curve (GL_MAP1_VERTEX_3) drawn
# by glEvalMesh1 as a line strip and as points, the same curve by glEvalCoord1f inside
# glBegin/glEnd with a colour map (GL_MAP1_COLOR_4), a rational curve (GL_MAP1_VERTEX_4:
# a quarter circle), a sub-range of the grid, and the current colour left unchanged.
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np
import sys

cubic = np.array([[-0.9, -0.9, 0.0], [-0.5, 0.9, 0.0], [0.3, -0.9, 0.0], [0.9, 0.8, 0.0]],
                 np.float32)
colors = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]], np.float32)
s = np.sqrt(0.5)
quarter = np.array([[0.8, 0.0, 0.0, 1.0], [0.8 * s, 0.8 * s, 0.0, s], [0.0, 0.8, 0.0, 1.0]],
                   np.float32)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    # top left: mesh as a line strip and as big points
    glViewport(0, 64, 64, 64)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, cubic)
    glEnable(GL_MAP1_VERTEX_3)
    glMapGrid1f(20, 0.0, 1.0)
    glColor3f(1, 1, 0)
    glEvalMesh1(GL_LINE, 0, 20)
    glPointSize(3)
    glColor3f(0, 1, 1)
    glMapGrid1f(6, 0.0, 1.0)
    glEvalMesh1(GL_POINT, 0, 6)
    glPointSize(1)
    # top right: glEvalCoord1f with a colour map over another domain
    glViewport(64, 64, 64, 64)
    glMap1f(GL_MAP1_VERTEX_3, 2.0, 4.0, cubic)
    glMap1f(GL_MAP1_COLOR_4, 2.0, 4.0, colors)
    glEnable(GL_MAP1_COLOR_4)
    glShadeModel(GL_SMOOTH)
    glColor3f(1, 1, 1)
    glLineWidth(2)
    glBegin(GL_LINE_STRIP)
    for i in range(31):
        glEvalCoord1f(2.0 + 2.0 * i / 30)
    glEnd()
    glLineWidth(1)
    glDisable(GL_MAP1_COLOR_4)
    # the current colour is still white: this square is white
    glBegin(GL_QUADS)
    glVertex2f(0.7, -0.95)
    glVertex2f(0.95, -0.95)
    glVertex2f(0.95, -0.7)
    glVertex2f(0.7, -0.7)
    glEnd()
    # bottom left: a rational quarter circle, glEvalPoint1 inside glBegin/glEnd
    glViewport(0, 0, 64, 64)
    glDisable(GL_MAP1_VERTEX_3)
    glMap1f(GL_MAP1_VERTEX_4, 0.0, 1.0, quarter)
    glEnable(GL_MAP1_VERTEX_4)
    glMapGrid1f(16, 0.0, 1.0)
    glColor3f(1, 0.5, 0)
    glBegin(GL_LINE_STRIP)
    for i in range(17):
        glEvalPoint1(i)
    glEnd()
    # bottom right: only grid points 4..12 of 16
    glViewport(64, 0, 64, 64)
    glDisable(GL_MAP1_VERTEX_4)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, cubic)
    glEnable(GL_MAP1_VERTEX_3)
    glColor3f(0.5, 1, 0.5)
    glEvalMesh1(GL_LINE, 4, 12)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_eval_curve")
glutDisplayFunc(display)
glutMainLoop()
