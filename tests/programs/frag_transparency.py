# frag_transparency: the usual transparency recipe: opaque objects with depth writes,
# then translucent quads back to front with glDepthMask(GL_FALSE) and
# GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA; a translucent quad behind an opaque one is hidden.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def quad(x0, y0, x1, y1, z):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z)
    glEnd()


def display():
    glClearColor(0.9, 0.9, 0.9, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glColor3f(0.2, 0.2, 0.2)
    quad(40, 10, 90, 60, 0.0)                       # opaque, middle depth
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glDepthMask(GL_FALSE)
    glColor4f(0, 0.3, 1, 0.5)
    quad(60, 30, 120, 90, -0.5)                     # behind the grey quad: hidden there
    glColor4f(1, 0, 0, 0.4)
    quad(10, 40, 80, 110, 0.3)
    glColor4f(0, 1, 0, 0.3)
    quad(30, 70, 110, 120, 0.6)
    glDepthMask(GL_TRUE)
    glDisable(GL_BLEND)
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
glutCreateWindow(b"frag_transparency")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
