# light_position_transform: a light position is transformed by the modelview matrix in
# effect when glLightfv(GL_POSITION) is called: set before the viewing rotation it stays
# fixed to the eye (left), set after it turns with the scene (right); a local light sits
# in a ring of cubes (bottom).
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
    glEnable(GL_NORMALIZE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.8, 0.7, 1])
    for i, before in enumerate((True, False)):
        glLoadIdentity()
        if before:
            glLightfv(GL_LIGHT0, GL_POSITION, [0, 1, 0.3, 0])      # from above, eye space
        glTranslatef(-1.6 + 3.2 * i, 1.0, -7)
        glRotatef(120, 0, 0, 1)
        if not before:
            glLightfv(GL_LIGHT0, GL_POSITION, [0, 1, 0.3, 0])      # rotated with the object
        glutSolidSphere(1.0, 20, 14)
    glLoadIdentity()
    glTranslatef(0, -1.6, -7)
    glRotatef(30, 1, 0, 0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0.3, 0, 1])              # local, in the middle
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0)
    for k in range(6):
        glPushMatrix()
        glRotatef(60 * k, 0, 1, 0)
        glTranslatef(1.6, 0, 0)
        glutSolidCube(0.6)
        glPopMatrix()
    glDisable(GL_NORMALIZE)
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
glutInitWindowSize(160, 128)
glutCreateWindow(b"light_position_transform")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
