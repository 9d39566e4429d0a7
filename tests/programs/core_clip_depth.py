# core_clip_depth: triangles crossing the near and far planes of a glOrtho volume are cut
# along the intersection line, with colours interpolated at the cut; one triangle lies
# wholly beyond the far plane (invisible), one spans both planes.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    # crosses the near plane (eye z = -1): the part with z > -1 is cut away
    glColor3f(1, 0, 0); glVertex3f(-0.9, -0.9, 0.0)
    glColor3f(0, 1, 0); glVertex3f(-0.1, -0.9, -3.0)
    glColor3f(0, 0, 1); glVertex3f(-0.5, -0.1, -1.5)
    # crosses the far plane (eye z = -5)
    glColor3f(1, 1, 0); glVertex3f(0.1, -0.9, -3.0)
    glColor3f(0, 1, 1); glVertex3f(0.9, -0.9, -7.0)
    glColor3f(1, 0, 1); glVertex3f(0.5, -0.1, -4.0)
    # spans both planes
    glColor3f(1, 0.5, 0); glVertex3f(-0.9, 0.1, 1.0)
    glColor3f(0, 0.5, 1); glVertex3f(0.9, 0.1, -9.0)
    glColor3f(0.5, 1, 0.5); glVertex3f(0.0, 0.9, -3.0)
    # wholly beyond the far plane
    glColor3f(1, 1, 1); glVertex3f(-0.9, 0.2, -6.0)
    glVertex3f(-0.3, 0.2, -6.5); glVertex3f(-0.6, 0.8, -7.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, 1, 5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_clip_depth")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
