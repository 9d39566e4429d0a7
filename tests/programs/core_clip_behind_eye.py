# core_clip_behind_eye: in perspective, primitives with vertices behind the eye (w < 0)
# must be clipped at the near plane, not projected through the eye: a floor triangle that
# reaches behind the camera, a line from in front to behind, and a triangle wholly behind
# (invisible).  Homogeneous vertices with all w < 0 are outside the clip volume too.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0.2, 0.2); glVertex3f(-1.5, -1.0, -6.0)
    glColor3f(0.2, 1, 0.2); glVertex3f(1.0, -1.0, -4.0)
    glColor3f(0.2, 0.2, 1); glVertex3f(0.3, -1.0, 3.0)    # behind the eye
    # wholly behind the eye: must not appear (mirrored) in front
    glColor3f(1, 1, 1)
    glVertex3f(-1, 0.5, 4); glVertex3f(1, 0.5, 4); glVertex3f(0, 1.5, 5)
    glEnd()
    glLineWidth(3)
    glBegin(GL_LINES)
    glColor3f(1, 1, 0); glVertex3f(0.5, 0.6, -3.0)
    glColor3f(0, 1, 1); glVertex3f(-0.6, 0.3, 2.0)        # behind the eye
    glEnd()
    glLineWidth(1)
    # homogeneous coordinates with negative w everywhere: outside the clip volume
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 1)
    glVertex4f(0.2, 0.2, 0, -1); glVertex4f(0.9, 0.2, 0, -1); glVertex4f(0.5, 0.9, 0, -1)
    glEnd()
    glBegin(GL_TRIANGLES)                                    # the same with w = +1: drawn
    glColor3f(1, 0.5, 0)
    glVertex4f(0.2, 0.2, 0, 1); glVertex4f(0.9, 0.2, 0, 1); glVertex4f(0.5, 0.9, 0, 1)
    glEnd()
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60, w / float(h), 0.5, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_clip_behind_eye")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
