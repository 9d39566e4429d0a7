# core_glu_tessellation: the GLU tessellator fills polygons glBegin cannot: a concave
# arrow, a square with a square hole (two contours), and a self-intersecting star under
# GLU_TESS_WINDING_ODD (hollow centre) and GLU_TESS_WINDING_NONZERO (filled).  Each
# polygon has one colour, so only the covered area matters, not the triangulation.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def combine(coords, vertex_data, weights):
    return (coords[0], coords[1], coords[2])


def tessellate(contours, winding=GLU_TESS_WINDING_ODD):
    tess = gluNewTess()
    gluTessCallback(tess, GLU_TESS_BEGIN, glBegin)
    gluTessCallback(tess, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tess, GLU_TESS_END, glEnd)
    gluTessCallback(tess, GLU_TESS_COMBINE, combine)
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, winding)
    gluTessBeginPolygon(tess, None)
    for contour in contours:
        gluTessBeginContour(tess)
        for x, y in contour:
            point = (x, y, 0.0)
            gluTessVertex(tess, point, point)
        gluTessEndContour(tess)
    gluTessEndPolygon(tess)
    gluDeleteTess(tess)


def star(cx, cy, r):
    return [(cx + r * math.cos(math.pi / 2 + k * 4 * math.pi / 5),
             cy + r * math.sin(math.pi / 2 + k * 4 * math.pi / 5)) for k in range(5)]


def display():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 0.6, 0.2)
    tessellate([[(4, 30), (30, 30), (30, 8), (60, 40), (30, 72), (30, 50), (4, 50)]])
    glColor3f(0.3, 0.8, 1)
    tessellate([[(68, 8), (124, 8), (124, 72), (68, 72)],
                [(82, 22), (82, 58), (110, 58), (110, 22)]])
    glColor3f(1, 1, 0.3)
    tessellate([star(160, 40, 32)], GLU_TESS_WINDING_ODD)
    glColor3f(0.5, 1, 0.4)
    tessellate([star(224, 40, 32)], GLU_TESS_WINDING_NONZERO)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 80)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 80)
glutCreateWindow(b"core_glu_tessellation")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
