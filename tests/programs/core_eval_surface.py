# core_eval_surface: two-dimensional evaluators -- a bicubic Bezier patch (GL_MAP2_VERTEX_3)
# lit with GL_AUTO_NORMAL, filled by glEvalMesh2 with depth test; the same patch as lines
# and as points; a patch with a colour map (GL_MAP2_COLOR_4) and glEvalCoord2f strips.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

patch = np.zeros((4, 4, 3), np.float32)
for i in range(4):
    for j in range(4):
        x, y = -0.75 + 0.5 * i, -0.75 + 0.5 * j
        z = 0.6 if (i in (1, 2) and j in (1, 2)) else -0.2
        patch[i, j] = (x, y, z)
corner_colors = np.array([[[1, 0, 0, 1], [0, 1, 0, 1]], [[0, 0, 1, 1], [1, 1, 0, 1]]],
                         np.float32)


def view():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, -2.2, 2.2, 0, 0, 0, 0, 0, 1)


def display():
    glClearColor(0, 0, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    view()
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 0, 1, patch)
    glEnable(GL_MAP2_VERTEX_3)
    # top left: lit, automatic normals
    glViewport(0, 64, 64, 64)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, -1.0, 2.0, 0.0))
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (0.9, 0.6, 0.2, 1.0))
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 12, 0, 12)
    glDisable(GL_LIGHTING)
    glDisable(GL_AUTO_NORMAL)
    # top right: lines
    glViewport(64, 64, 64, 64)
    glColor3f(0.3, 1.0, 0.3)
    glMapGrid2f(8, 0.0, 1.0, 6, 0.0, 1.0)
    glEvalMesh2(GL_LINE, 0, 8, 0, 6)
    # bottom left: points of a sub-grid
    glViewport(0, 0, 64, 64)
    glPointSize(2)
    glColor3f(1, 1, 1)
    glEvalMesh2(GL_POINT, 2, 8, 0, 4)
    glPointSize(1)
    # bottom right: colour map, strips of glEvalCoord2f
    glViewport(64, 0, 64, 64)
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 0, 1, corner_colors)
    glEnable(GL_MAP2_COLOR_4)
    n = 10
    for j in range(n):
        glBegin(GL_QUAD_STRIP)
        for i in range(n + 1):
            glEvalCoord2f(i / n, j / n)
            glEvalCoord2f(i / n, (j + 1) / n)
        glEnd()
    glDisable(GL_MAP2_COLOR_4)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_eval_surface")
glutDisplayFunc(display)
glutMainLoop()
