# light_normalize: a sphere scaled by 0.4 gets normals 2.5 times too long from the
# inverse-transpose modelview: too bright without normalization (left), correct with
# GL_NORMALIZE (middle) and with GL_RESCALE_NORMAL (right, uniform scale).  The quads'
# normals are given with length 2: only GL_NORMALIZE makes them unit length.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.9, 0.4, 1])
    for i, mode in enumerate((None, GL_NORMALIZE, GL_RESCALE_NORMAL)):
        if mode is not None:
            glEnable(mode)
        glPushMatrix()
        glTranslatef(-2.2 + 2.2 * i, 0.5, -6)
        glScalef(0.4, 0.4, 0.4)
        glutSolidSphere(2.2, 24, 16)
        glPopMatrix()
        glPushMatrix()                                   # a quad with length-2 normals
        glTranslatef(-2.2 + 2.2 * i, -1.3, -6)
        glBegin(GL_QUADS)
        glNormal3f(0, 0, 2)
        glVertex2f(-0.8, -0.4); glVertex2f(0.8, -0.4); glVertex2f(0.8, 0.4); glVertex2f(-0.8, 0.4)
        glEnd()
        glPopMatrix()
        if mode is not None:
            glDisable(mode)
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
glutInitWindowSize(192, 112)
glutCreateWindow(b"light_normalize")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
