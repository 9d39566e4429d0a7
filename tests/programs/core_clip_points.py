# core_clip_points: points are clipped by their vertex alone.  Size-7 points just inside
# each edge of the window are drawn (partly cut by the window), points in front of the near
# or beyond the far plane are not drawn, points well inside are drawn whole.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glPointSize(7)
    glBegin(GL_POINTS)
    glColor3f(1, 1, 0)
    for x, y in ((1.5, 30.5), (62.5, 40.5), (20.5, 1.5), (44.5, 62.5)):   # inside, near edges
        glVertex3f(x, y, -2)
    glColor3f(0, 1, 1)
    for x, y in ((24.5, 24.5), (40.5, 32.5)):                              # well inside
        glVertex3f(x, y, -2)
    glColor3f(1, 0, 0)
    glVertex3f(32.5, 16.5, -0.5)    # in front of the near plane (z = -1): not drawn
    glVertex3f(32.5, 48.5, -6.0)    # beyond the far plane (z = -5): not drawn
    glEnd()
    glPointSize(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 64, 0, 64, 1, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"core_clip_points")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
