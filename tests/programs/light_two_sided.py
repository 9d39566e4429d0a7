# light_two_sided: an open cylinder (gluCylinder) seen nearly along its axis, so its
# inside shows: one-sided lighting lights the inside with the front material and the
# outward normals (left); GL_LIGHT_MODEL_TWO_SIDE uses the back material and flipped
# normals for back faces (right).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [0.3, -1.0, 1.0, 0.0])   # from below
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.5, 0.2, 1])
    glMaterialfv(GL_BACK, GL_DIFFUSE, [0.2, 0.5, 0.9, 1])
    quadric = gluNewQuadric()
    for i, two_side in enumerate((GL_FALSE, GL_TRUE)):
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side)
        glPushMatrix()
        glTranslatef(-1.3 + 2.6 * i, 0.2, -6)
        glRotatef(-25, 1, 0, 0)
        glRotatef(15, 0, 1, 0)
        gluCylinder(quadric, 1.0, 1.0, 1.6, 24, 4)
        glPopMatrix()
    gluDeleteQuadric(quadric)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE)
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 112)
glutCreateWindow(b"light_two_sided")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
