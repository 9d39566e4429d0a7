# core_shared_edges: triangles that share edges must cover every pixel exactly once (the
# fill rule).  Each triangle adds 0.25 with glBlendFunc(GL_ONE, GL_ONE): a pixel drawn twice
# shows brighter, a gap shows black.  Vertices sit on pixel corners, pixel centres and in
# between, to exercise the tie-breaking on edges through pixel centres.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_BLEND)
    glBlendFunc(GL_ONE, GL_ONE)
    glColor3f(0.25, 0.25, 0.25)
    # a fan of 12 triangles around a pixel centre
    cx, cy = 32.5, 32.5
    glBegin(GL_TRIANGLES)
    for i in range(12):
        a0, a1 = i * math.pi / 6, (i + 1) * math.pi / 6
        glVertex2f(cx, cy)
        glVertex2f(cx + 30 * math.cos(a0), cy + 30 * math.sin(a0))
        glVertex2f(cx + 30 * math.cos(a1), cy + 30 * math.sin(a1))
    glEnd()
    # a grid of quads split into triangles, corners on integer coordinates
    glColor3f(0.25, 0.0, 0.25)
    glBegin(GL_TRIANGLES)
    for i in range(6):
        for j in range(6):
            x, y = 68 + 9 * i, 4 + 9 * j
            glVertex2f(x, y); glVertex2f(x + 9, y); glVertex2f(x + 9, y + 9)
            glVertex2f(x, y); glVertex2f(x + 9, y + 9); glVertex2f(x, y + 9)
    glEnd()
    # a strip with vertices on pixel centres, and long thin slivers
    glColor3f(0.0, 0.25, 0.25)
    glBegin(GL_TRIANGLE_STRIP)
    for i in range(9):
        glVertex2f(4.5 + 7 * i, 66.5 + (0 if i % 2 else 24))
    glEnd()
    glColor3f(0.25, 0.25, 0.0)
    glBegin(GL_TRIANGLE_FAN)
    glVertex2f(68.5, 66.5)
    for i in range(9):
        glVertex2f(124.5 - 6.3 * i, 124.5 - 0.1 * i * i)
    glEnd()
    glDisable(GL_BLEND)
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
glutCreateWindow(b"core_shared_edges")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
