# core_clip_plane: user clip planes (glClipPlane) are given in object coordinates and
# stored in eye coordinates, transformed by the modelview matrix at the time of the call:
# a grid of quads cut by a diagonal plane (left), the same plane set under a rotation
# (middle) and two planes at once, cutting wide lines and points too (right).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def scene():
    glBegin(GL_QUADS)
    for i in range(4):
        for j in range(4):
            glColor3f(0.2 + 0.2 * i, 0.3 + 0.15 * j, 0.8 - 0.15 * i)
            x, y = -0.9 + 0.45 * i, -0.9 + 0.45 * j
            glVertex2f(x, y); glVertex2f(x + 0.42, y); glVertex2f(x + 0.42, y + 0.42); glVertex2f(x, y + 0.42)
    glEnd()
    glLineWidth(3)
    glColor3f(1, 1, 1)
    glBegin(GL_LINES)
    glVertex2f(-0.95, 0.95); glVertex2f(0.95, -0.95)
    glEnd()
    glPointSize(6)
    glColor3f(1, 0, 0)
    glBegin(GL_POINTS)
    for i in range(5):
        glVertex2f(-0.8 + 0.4 * i, 0.8)
    glEnd()
    glPointSize(1)
    glLineWidth(1)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glViewport(0, 0, 80, 80)
    glClipPlane(GL_CLIP_PLANE0, [1.0, 1.0, 0.0, 0.2])       # keep x + y >= -0.2
    glEnable(GL_CLIP_PLANE0)
    scene()
    glViewport(80, 0, 80, 80)
    glPushMatrix()
    glRotatef(90, 0, 0, 1)
    glClipPlane(GL_CLIP_PLANE0, [1.0, 1.0, 0.0, 0.2])       # stored rotated by 90 degrees
    glPopMatrix()
    scene()
    glViewport(160, 0, 80, 80)
    glClipPlane(GL_CLIP_PLANE0, [0.0, -1.0, 0.0, 0.5])      # keep y <= 0.5
    glClipPlane(GL_CLIP_PLANE1, [1.0, 0.0, 0.0, 0.3])       # keep x >= -0.3
    glEnable(GL_CLIP_PLANE1)
    scene()
    glDisable(GL_CLIP_PLANE0)
    glDisable(GL_CLIP_PLANE1)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(240, 80)
glutCreateWindow(b"core_clip_plane")
glutDisplayFunc(display)
glutMainLoop()
