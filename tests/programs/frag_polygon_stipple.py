# frag_polygon_stipple: a 32 x 32 glPolygonStipple pattern aligned to the window (not the
# polygon): two overlapping triangles share the pattern phase; a second pattern (a
# checkerboard of 4 x 4 blocks) on a quad; lines are not stippled by it.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

# diagonal stripes: row r has bits set where (column + r) % 8 < 3 (MSB first)
stripes = bytearray()
for r in range(32):
    bits = 0
    for c in range(32):
        if (c + r) % 8 < 3:
            bits |= 1 << (31 - c)
    stripes += bits.to_bytes(4, "big")
blocks = bytearray()
for r in range(32):
    bits = 0
    for c in range(32):
        if (c // 4 + r // 4) % 2 == 0:
            bits |= 1 << (31 - c)
    blocks += bits.to_bytes(4, "big")


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_POLYGON_STIPPLE)
    glPolygonStipple(bytes(stripes))
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0.5, 0.2); glVertex2f(4, 4); glVertex2f(90, 10); glVertex2f(30, 90)
    glColor3f(0.2, 0.6, 1); glVertex2f(50, 20); glVertex2f(120, 60); glVertex2f(40, 120)
    glEnd()
    glPolygonStipple(bytes(blocks))
    glColor3f(0.3, 1, 0.3)
    glRectf(70.5, 70.5, 125.5, 125.5)
    glColor3f(1, 1, 1)
    glBegin(GL_LINES)
    glVertex2f(2, 124); glVertex2f(126, 2)
    glEnd()
    glDisable(GL_POLYGON_STIPPLE)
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
glutCreateWindow(b"frag_polygon_stipple")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
