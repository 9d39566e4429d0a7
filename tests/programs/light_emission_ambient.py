# light_emission_ambient: the lighting sum's constant terms: material emission alone (no
# light enabled), the global ambient GL_LIGHT_MODEL_AMBIENT times the material ambient,
# a light's ambient term, and all of them plus diffuse; colours clamp at 1.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def sphere(x):
    glPushMatrix()
    glTranslatef(x, 0, -6)
    glutSolidSphere(0.9, 20, 14)
    glPopMatrix()


def display():
    glClearColor(0.15, 0.15, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [1, 1, 1, 0])
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.0, 0.0, 0.6, 1])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [1.0, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.8, 0.8, 1])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
    glMaterialfv(GL_FRONT, GL_EMISSION, [0.1, 0.6, 0.2, 1])
    sphere(-3.0)                                  # emission only: flat disc
    glMaterialfv(GL_FRONT, GL_EMISSION, [0, 0, 0, 1])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1])
    sphere(-1.0)                                  # global ambient x material ambient
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0, 0, 0, 1])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [0, 0, 0, 1])
    sphere(1.0)                                   # light ambient only
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1, 1, 1, 1])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_EMISSION, [0.3, 0.1, 0.1, 1])
    sphere(3.0)                                   # everything, saturating
    glMaterialfv(GL_FRONT, GL_EMISSION, [0, 0, 0, 1])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.2, 0.2, 0.2, 1])
    glDisable(GL_LIGHT0)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(208, 64)
glutCreateWindow(b"light_emission_ambient")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
