# core_begin_modes: all ten glBegin modes in a 4x3 grid, each given leftover vertices that
# must be ignored (an incomplete line, triangle or quad at the end), plus too-short
# primitives that must draw nothing.  Colours are an affine function of the position, so
# the (implementation-dependent) split of quads and polygons into triangles cannot show.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys

CELL = 64


def emit(cell, points):
    """glVertex for points given in cell coordinates (0..64), coloured by position."""
    x0 = (cell % 4) * CELL
    y0 = 256 - (cell // 4 + 1) * CELL
    for x, y in points:
        glColor3f(0.2 + 0.8 * x / CELL, 0.2 + 0.8 * y / CELL, 1.0 - 0.8 * x / CELL)
        glVertex2f(x0 + x, y0 + y)


def primitive(mode, cell, points):
    glBegin(mode)
    emit(cell, points)
    glEnd()


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    ring = [(32 + 24 * math.cos(a * 0.9 + 0.3), 32 + 24 * math.sin(a * 0.9 + 0.3))
            for a in range(7)]
    primitive(GL_POINTS, 0, ring)
    # 5 vertices: two segments, the fifth vertex alone draws nothing
    primitive(GL_LINES, 1, [(4.3, 8.2), (58.6, 20.1), (6.2, 50.7), (40.4, 60.3), (60.1, 59.2)])
    primitive(GL_LINE_STRIP, 2, [(4.2, 6.3), (20.7, 56.1), (33.3, 10.4), (47.1, 55.2), (60.4, 4.6)])
    primitive(GL_LINE_STRIP, 2, [(50.5, 30.5)])                   # one vertex: nothing
    primitive(GL_LINE_LOOP, 3, [(8.4, 8.3), (56.2, 12.6), (50.3, 55.8), (12.1, 44.4)])
    primitive(GL_LINE_LOOP, 3, [(30.5, 30.5)])                    # one vertex: nothing
    # 8 vertices: two triangles, two leftovers
    primitive(GL_TRIANGLES, 4, [(2.2, 2.6), (30.4, 4.1), (14.7, 30.3),
                                (34.2, 34.6), (61.3, 36.2), (48.8, 62.1),
                                (2.4, 60.2), (30.3, 50.1)])
    primitive(GL_TRIANGLE_STRIP, 5, [(4.1, 10.3), (6.2, 52.4), (20.6, 14.2), (24.3, 58.1),
                                     (40.2, 6.4), (44.5, 50.3), (60.1, 20.7)])
    primitive(GL_TRIANGLE_STRIP, 5, [(10.5, 60.5), (60.5, 60.5)])  # two vertices: nothing
    primitive(GL_TRIANGLE_FAN, 6, [(32.3, 32.2), (60.2, 30.4), (50.6, 56.3), (20.1, 60.2),
                                   (4.3, 40.6), (8.4, 8.3)])
    # 10 vertices: two quads, two leftovers
    primitive(GL_QUADS, 7, [(2.2, 2.3), (28.4, 4.2), (30.1, 28.6), (4.3, 26.2),
                            (34.2, 34.7), (60.6, 36.3), (58.3, 60.4), (36.1, 58.2),
                            (4.4, 40.3), (20.2, 60.6)])
    # 7 vertices: two quads (0 1 3 2, 2 3 5 4), the seventh is a leftover
    primitive(GL_QUAD_STRIP, 8, [(4.2, 6.3), (6.4, 58.2), (24.1, 12.3), (28.6, 52.4),
                                 (44.3, 4.2), (46.2, 60.1), (60.3, 30.2)])
    primitive(GL_POLYGON, 9, [(32.2, 4.3), (56.3, 16.4), (60.4, 40.2), (40.1, 60.3),
                              (12.2, 54.1), (4.3, 24.2)])
    primitive(GL_POLYGON, 9, [(2.5, 62.5), (62.5, 2.5)])           # two vertices: nothing
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 64, 256)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 192)
glutCreateWindow(b"core_begin_modes")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
