# core_depth_mask: with glDepthMask(GL_FALSE) a near quad is drawn but leaves the depth
# buffer alone, so a farther quad drawn after it covers it (left); with the mask on the
# near quad hides the far one (right).  glClear(GL_DEPTH_BUFFER_BIT) also obeys the mask:
# the bottom strip is cleared with the mask off and keeps the old depth.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def quad(x0, y0, x1, y1, z):
    glBegin(GL_QUADS)
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z)
    glEnd()


def display():
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    for x0, mask in ((0, GL_FALSE), (64, GL_TRUE)):
        glDepthMask(mask)
        glColor3f(1, 0.2, 0.2)
        quad(x0 + 6, 40, x0 + 46, 120, 0.5)        # near (eye z 0.5 -> window depth 0.25)
        glDepthMask(GL_TRUE)
        glColor3f(0.2, 0.4, 1)
        quad(x0 + 20, 54, x0 + 58, 110, -0.2)      # farther
    # a near quad across the bottom, then a depth clear with the mask off: no effect
    glColor3f(1, 1, 0.2)
    quad(4, 4, 124, 34, 0.9)
    glDepthMask(GL_FALSE)
    glClear(GL_DEPTH_BUFFER_BIT)
    glDepthMask(GL_TRUE)
    glColor3f(0.2, 1, 0.3)
    quad(30, 10, 100, 28, 0.0)                     # stays hidden behind the yellow quad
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
glutCreateWindow(b"core_depth_mask")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
