# core_vertex_arrays: client-side arrays from NumPy: glVertexPointer / glColorPointer with
# and without stride, glDrawArrays with a first index, glDrawElements with unsigned byte,
# short and int indices, glArrayElement inside glBegin/glEnd, and a disabled colour array
# falling back to the current colour.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

# a 3x3 grid of points in [0, 1]^2, colours from the coordinates
grid = np.array([(x * 0.5, y * 0.5) for y in range(3) for x in range(3)], dtype=np.float32)
colours = np.array([(x, y, 1 - x) for x, y in grid], dtype=np.float32)
# interleaved by hand: x, y, z, r, g, b (stride 24 bytes)
packed = np.array([[0, 0, 0, 1, 0, 0], [1, 0, 0, 0, 1, 0], [1, 1, 0, 0, 0, 1],
                   [0, 1, 0, 1, 1, 0], [0.5, 1.4, 0, 1, 1, 1]], dtype=np.float32)
quad_indices = [0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7]


def at(x, y, scale=48.0):
    glLoadIdentity()
    glTranslatef(x, y, 0)
    glScalef(scale, scale, 1)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, grid)
    glColorPointer(3, GL_FLOAT, 0, colours)
    at(6, 70)
    glDrawElements(GL_QUADS, 16, GL_UNSIGNED_BYTE, np.array(quad_indices, dtype=np.uint8))
    at(70, 70)
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, np.array([0, 2, 8, 0, 8, 6], np.uint16))
    at(134, 70)
    glDrawElements(GL_LINE_LOOP, 4, GL_UNSIGNED_INT, np.array([0, 2, 8, 6], np.uint32))
    glDrawArrays(GL_POINTS, 3, 4)                   # grid points 3..6
    glVertexPointer(3, GL_FLOAT, 24, packed)
    # the colours start 12 bytes into the same rows: a contiguous 1-D view at that offset
    glColorPointer(3, GL_FLOAT, 24, packed.reshape(-1)[3:])
    at(6, 6, 40)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    at(70, 6, 40)
    glDrawArrays(GL_TRIANGLES, 2, 3)                # vertices 2, 3, 4
    glDisableClientState(GL_COLOR_ARRAY)
    glColor3f(1, 0.6, 0.2)
    at(134, 6, 40)
    glBegin(GL_TRIANGLES)
    for index in (0, 1, 4):
        glArrayElement(index)
    glEnd()
    glDisableClientState(GL_VERTEX_ARRAY)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 192, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 128)
glutCreateWindow(b"core_vertex_arrays")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
