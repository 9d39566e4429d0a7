# core_edge_flag: in GL_LINE polygon mode only edges that start at a vertex with the edge
# flag set are drawn.  A hexagon built from four triangles shows only its outline when the
# interior edges are flagged off (left), all edges otherwise (middle); on the right a
# GL_POINT-mode polygon skips the vertices whose edge flag is off.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def corner(cx, cy, i):
    a = i * math.pi / 3 + 0.1
    return cx + 28 * math.cos(a), cy + 28 * math.sin(a)


def hexagon_triangles(cx, cy, hide_inner):
    # fan split into triangles (0 1 2) (0 2 3) (0 3 4) (0 4 5); flag marks "edge v -> next"
    triangles = [(0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5)]
    glBegin(GL_TRIANGLES)
    for t in triangles:
        for k in range(3):
            a, b = t[k], t[(k + 1) % 3]
            outer = (b - a) % 6 == 1
            glEdgeFlag(GL_TRUE if (outer or not hide_inner) else GL_FALSE)
            glColor3f(0.4 + 0.1 * t[k], 0.9, 0.3 + 0.1 * k)
            glVertex2f(*corner(cx, cy, t[k]))
    glEnd()
    glEdgeFlag(GL_TRUE)


def display():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glLineWidth(3)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    hexagon_triangles(32.2, 32.3, hide_inner=True)
    hexagon_triangles(96.3, 32.2, hide_inner=False)
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT)
    glPointSize(6)
    glBegin(GL_POLYGON)
    for i in range(6):
        glEdgeFlag(GL_TRUE if i % 2 == 0 else GL_FALSE)
        glColor3f(1, 0.5, 0.2)
        glVertex2f(*corner(160.2, 32.1, i))
    glEnd()
    glEdgeFlag(GL_TRUE)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glLineWidth(1)
    glPointSize(1)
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
glutCreateWindow(b"core_edge_flag")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
