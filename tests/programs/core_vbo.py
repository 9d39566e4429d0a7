# core_vbo: vertex buffer objects (GL 1.5): vertex and colour data in GL_ARRAY_BUFFER
# objects addressed by byte offsets (None / ctypes.c_void_p), an index buffer in
# GL_ELEMENT_ARRAY_BUFFER, glBufferSubData updating part of a buffer, and client arrays
# again after unbinding.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import ctypes
import math
import numpy as np
import sys

# a ring of 16 quads as a strip of 34 vertices: (x, y) then (r, g, b) blocks in one buffer
positions = []
for i in range(17):
    a = 2 * math.pi * i / 16
    positions += [(math.cos(a) * 0.55, math.sin(a) * 0.55), (math.cos(a) * 0.95, math.sin(a) * 0.95)]
positions = np.array(positions, np.float32)
# colours affine in the position (so any split of the quads shades the same)
ring_colours = np.array([(0.5 + 0.5 * x, 0.5, 0.5 + 0.5 * y) for x, y in positions], np.float32)
star = np.array([(0, 0)] + [(math.cos(k * math.pi / 5) * (0.9 if k % 2 == 0 else 0.4),
                             math.sin(k * math.pi / 5) * (0.9 if k % 2 == 0 else 0.4))
                            for k in range(10)], np.float32)
star_indices = np.array([0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 6, 0, 6, 7, 0, 7, 8,
                         0, 8, 9, 0, 9, 10, 0, 10, 1], np.uint16)
buffers = {}


def setup():
    ids = glGenBuffers(3)
    buffers.update(ring=ids[0], star=ids[1], index=ids[2])
    glBindBuffer(GL_ARRAY_BUFFER, buffers["ring"])
    glBufferData(GL_ARRAY_BUFFER, positions.nbytes + ring_colours.nbytes, None, GL_STATIC_DRAW)
    glBufferSubData(GL_ARRAY_BUFFER, 0, positions.nbytes, positions)
    glBufferSubData(GL_ARRAY_BUFFER, positions.nbytes, ring_colours.nbytes, ring_colours)
    # overwrite the colours of the first 4 vertices with white
    glBufferSubData(GL_ARRAY_BUFFER, positions.nbytes, 48, np.ones((4, 3), np.float32))
    glBindBuffer(GL_ARRAY_BUFFER, buffers["star"])
    glBufferData(GL_ARRAY_BUFFER, star, GL_STATIC_DRAW)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers["index"])
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, star_indices, GL_STATIC_DRAW)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
    glBindBuffer(GL_ARRAY_BUFFER, 0)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnableClientState(GL_VERTEX_ARRAY)
    glViewport(0, 0, 96, 96)
    glBindBuffer(GL_ARRAY_BUFFER, buffers["ring"])
    glVertexPointer(2, GL_FLOAT, 0, None)
    glEnableClientState(GL_COLOR_ARRAY)
    glColorPointer(3, GL_FLOAT, 0, ctypes.c_void_p(positions.nbytes))
    glDrawArrays(GL_QUAD_STRIP, 0, 34)
    glDisableClientState(GL_COLOR_ARRAY)
    glViewport(96, 0, 96, 96)
    glBindBuffer(GL_ARRAY_BUFFER, buffers["star"])
    glVertexPointer(2, GL_FLOAT, 0, None)
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers["index"])
    glColor3f(1, 0.8, 0.2)
    glDrawElements(GL_TRIANGLES, 30, GL_UNSIGNED_SHORT, None)
    glColor3f(1, 0.2, 0.2)
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, ctypes.c_void_p(12))   # triangles 3, 4
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0)
    glBindBuffer(GL_ARRAY_BUFFER, 0)
    glVertexPointer(2, GL_FLOAT, 0, star * 0.3)      # client memory again
    glColor3f(0.2, 0.6, 1)
    glDrawArrays(GL_LINE_LOOP, 1, 10)
    glDisableClientState(GL_VERTEX_ARRAY)
    glViewport(0, 0, 192, 96)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 96)
glutCreateWindow(b"core_vbo")
setup()
glutDisplayFunc(display)
glutMainLoop()
