# light_directional: one directional light (w = 0) on smooth spheres: diffuse only,
# ambient + diffuse, and with a coloured light; the light direction is given in eye
# coordinates (identity modelview at glLightfv time).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [-1.0, 1.0, 1.0, 0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
    setups = [([0, 0, 0, 1], [1, 1, 1, 1]), ([0.3, 0.3, 0.3, 1], [1, 1, 1, 1]),
              ([0.1, 0, 0.2, 1], [0.2, 1.0, 0.4, 1])]
    for i, (ambient, diffuse) in enumerate(setups):
        glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
        glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
        glLightfv(GL_LIGHT0, GL_SPECULAR, [0, 0, 0, 1])
        glMaterialfv(GL_FRONT, GL_AMBIENT, [1, 1, 1, 1])
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.7, 0.5, 1])
        glPushMatrix()
        glTranslatef(-2.2 + 2.2 * i, 0, -6)
        glutSolidSphere(1.0, 24, 16)
        glPopMatrix()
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
glutInitWindowSize(192, 80)
glutCreateWindow(b"light_directional")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
