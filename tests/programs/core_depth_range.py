# core_depth_range: glDepthRange maps normalized depth into the depth buffer; two
# overlapping quads swap visibility when each gets its own range (left) and a reversed
# range with GL_GREATER gives the normal order back (right).  glClearDepth(0.5) hides
# anything mapped behind 0.5 (bottom).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def quad(x0, y0, x1, y1, z):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z)
    glEnd()


def display():
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.15, 0.15, 0.15, 1)
    glClearDepth(1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glDepthFunc(GL_LESS)
    glDepthRange(0.5, 1.0)
    glColor3f(1, 0.2, 0.2)
    quad(8, 50, 56, 120, 0.8)            # near in NDC, but pushed into [0.5, 1]
    glDepthRange(0.0, 0.5)
    glColor3f(0.2, 0.4, 1)
    quad(28, 60, 62, 110, -0.8)          # far in NDC, mapped into [0, 0.5]: in front
    glDepthRange(1.0, 0.0)
    glDepthFunc(GL_GREATER)
    glClearDepth(0.0)
    glEnable(GL_SCISSOR_TEST)
    glScissor(64, 40, 64, 88)
    glClear(GL_DEPTH_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)
    glColor3f(1, 0.2, 0.2)
    quad(72, 50, 120, 120, 0.8)
    glColor3f(0.2, 0.4, 1)
    quad(92, 60, 126, 110, -0.8)         # behind the red one again
    glDepthRange(0.0, 1.0)
    glDepthFunc(GL_LESS)
    glClearDepth(0.5)
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 128, 40)
    glClear(GL_DEPTH_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)
    glColor3f(0.2, 1, 0.3)
    quad(4, 4, 60, 36, 0.5)              # depth 0.25: visible
    glColor3f(1, 1, 0.2)
    quad(68, 4, 124, 36, -0.5)           # depth 0.75: behind the cleared 0.5
    glClearDepth(1.0)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 128, 0, 128, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_depth_range")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
