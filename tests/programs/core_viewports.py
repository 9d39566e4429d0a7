# core_viewports: one window, several glViewport calls: the same scene (a coloured
# triangle and a square outline in [-1, 1]^2) drawn in four quadrants of different shapes,
# one viewport partly outside the window and a squashed one; the projection is identity.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def scene():
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(-0.8, -0.7)
    glColor3f(0, 1, 0); glVertex2f(0.8, -0.6)
    glColor3f(0, 0, 1); glVertex2f(0.1, 0.9)
    glEnd()
    glColor3f(1, 1, 1)
    glBegin(GL_LINE_LOOP)
    glVertex2f(-0.95, -0.95); glVertex2f(0.95, -0.95); glVertex2f(0.95, 0.95); glVertex2f(-0.95, 0.95)
    glEnd()


def display():
    glClearColor(0.2, 0.2, 0.25, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    for viewport in ((0, 0, 80, 80), (80, 0, 112, 64), (0, 80, 64, 112), (150, 100, 80, 80),
                     (70, 70, 80, 40)):
        glViewport(*viewport)
        scene()
    glViewport(0, 0, 192, 192)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 192)
glutCreateWindow(b"core_viewports")
glutDisplayFunc(display)
glutMainLoop()
