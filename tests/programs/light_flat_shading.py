# light_flat_shading: lighting is computed per vertex; with glShadeModel(GL_FLAT) each
# polygon takes the lit colour of its provoking vertex (left: a faceted sphere), smooth
# shading interpolates the vertex colours (right).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0, 0, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [-1, 1, 1, 0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.4, 0.8, 1.0, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1, 1, 1, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    for i, model in enumerate((GL_FLAT, GL_SMOOTH)):
        glShadeModel(model)
        glPushMatrix()
        glTranslatef(-1.2 + 2.4 * i, 0, -5)
        glutSolidSphere(1.0, 12, 8)
        glPopMatrix()
    glShadeModel(GL_SMOOTH)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0, 0, 0, 1])
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 80)
glutCreateWindow(b"light_flat_shading")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
