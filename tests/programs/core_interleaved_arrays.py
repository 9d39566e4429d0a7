# core_interleaved_arrays: glInterleavedArrays sets up and enables the arrays for a packed
# format: GL_V2F, GL_V3F, GL_C4UB_V2F (colour bytes), GL_C3F_V3F, GL_N3F_V3F (normals
# unused without lighting: current colour) and GL_T2F_C3F_V3F (texture off), each drawn as
# a fan, and glInterleavedArrays with a stride.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

SQUARE = [(0, 0), (1, 0), (1, 1), (0, 1)]
COLOURS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)]


def cell(i):
    glLoadIdentity()
    glTranslatef(6 + 62 * (i % 3), 70 - 62 * (i // 3), 0)
    glScalef(52, 52, 1)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.7, 0.7, 0.7)
    cell(0)
    glInterleavedArrays(GL_V2F, 0, np.array(SQUARE, np.float32))
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    cell(1)
    data = np.array([(x, y * 0.6, 0) for x, y in SQUARE], np.float32)
    glInterleavedArrays(GL_V3F, 0, data)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    cell(2)
    # C4UB_V2F: 4 colour bytes then 2 floats per vertex (12 bytes)
    record = np.dtype([("c", np.uint8, 4), ("v", np.float32, 2)])
    data = np.zeros(4, record)
    data["c"] = [(255, 128, 0, 255), (0, 255, 128, 255), (128, 0, 255, 255), (255, 255, 255, 255)]
    data["v"] = SQUARE
    glInterleavedArrays(GL_C4UB_V2F, 0, data.tobytes())
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    cell(3)
    data = np.array([c + (x, y, 0) for c, (x, y) in zip(COLOURS, SQUARE)], np.float32)
    glInterleavedArrays(GL_C3F_V3F, 0, data)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    cell(4)
    glColor3f(0.9, 0.5, 0.7)
    data = np.array([(0, 0, 1, x, y, 0) for x, y in SQUARE], np.float32)
    glInterleavedArrays(GL_N3F_V3F, 0, data)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    cell(5)
    # T2F_C3F_V3F with a stride of 40 bytes: two padding floats after each vertex
    data = np.array([(x, y) + c + (x, 1 - y, 0) + (99, 99) for c, (x, y) in zip(COLOURS, SQUARE)],
                    np.float32)
    glInterleavedArrays(GL_T2F_C3F_V3F, 40, data)
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4)
    for state in (GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY):
        glDisableClientState(state)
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
glutCreateWindow(b"core_interleaved_arrays")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
