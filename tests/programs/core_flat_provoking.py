# core_flat_provoking: with glShadeModel(GL_FLAT) each primitive takes the colour of its
# provoking vertex: the second vertex of each line segment (the first vertex for the
# closing segment of a loop), the third of each separate triangle, vertex i+2 of strip and
# fan triangles, the fourth of each separate quad, vertex 2i+2 of quad-strip quads and the
# first vertex of a polygon.  Each vertex has its own colour.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

COLOURS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1),
           (1, 1, 1), (1, 0.5, 0), (0.5, 0, 1), (0, 0.5, 0.2)]


def draw(mode, cell, points):
    x0 = (cell % 3) * 64
    y0 = 128 - (cell // 3) * 64
    glBegin(mode)
    for i, (x, y) in enumerate(points):
        glColor3f(*COLOURS[i])
        glVertex2f(x0 + x, y0 + y)
    glEnd()


def display():
    glClearColor(0.3, 0.3, 0.3, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glShadeModel(GL_FLAT)
    glLineWidth(5)
    draw(GL_LINES, 0, [(6.3, 10.2), (58.1, 10.6), (6.2, 34.4), (58.3, 52.1)])
    draw(GL_LINE_STRIP, 1, [(6.2, 8.3), (30.1, 56.4), (56.4, 8.2), (58.2, 50.3)])
    draw(GL_LINE_LOOP, 2, [(8.3, 8.2), (56.1, 8.4), (32.2, 56.3)])
    draw(GL_TRIANGLES, 3, [(2.2, 2.1), (60.3, 2.4), (2.1, 60.2),
                           (62.1, 6.2), (62.3, 62.2), (6.4, 62.3)])
    draw(GL_TRIANGLE_STRIP, 4, [(2.1, 62.2), (2.3, 2.2), (32.2, 62.3), (32.1, 2.4),
                                (62.2, 62.1), (62.3, 2.2)])
    draw(GL_TRIANGLE_FAN, 5, [(32.2, 32.3), (62.1, 32.2), (62.3, 62.1), (2.2, 62.3),
                              (2.1, 2.2), (62.2, 2.3)])
    draw(GL_QUADS, 6, [(2.2, 2.1), (30.3, 2.2), (30.1, 62.3), (2.3, 62.2),
                       (34.1, 2.3), (62.2, 2.1), (62.3, 62.2), (34.2, 62.1)])
    draw(GL_QUAD_STRIP, 7, [(2.1, 2.2), (2.3, 62.1), (22.2, 2.3), (22.1, 62.3),
                            (42.3, 2.1), (42.2, 62.2), (62.1, 2.3), (62.2, 62.3)])
    draw(GL_POLYGON, 8, [(32.1, 2.2), (62.3, 24.1), (52.2, 62.3), (12.1, 62.2),
                         (2.3, 24.3)])
    glShadeModel(GL_SMOOTH)
    glLineWidth(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 192, 0, 192)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 192)
glutCreateWindow(b"core_flat_provoking")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
