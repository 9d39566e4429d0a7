# light_specular: specular highlights with shininess 5, 20 and 100 (top row, infinite
# viewer) and with GL_LIGHT_MODEL_LOCAL_VIEWER (bottom row, highlights move); a white
# light, grey diffuse and white specular material.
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
    glLightfv(GL_LIGHT0, GL_POSITION, [2.0, 2.0, 3.0, 0.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1, 1, 1, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.3, 0.3, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1, 1, 1, 1])
    for row, local in enumerate((GL_FALSE, GL_TRUE)):
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local)
        for col, shininess in enumerate((5.0, 20.0, 100.0)):
            glMaterialf(GL_FRONT, GL_SHININESS, shininess)
            glPushMatrix()
            glTranslatef(-2.4 + 2.4 * col, 1.2 - 2.4 * row, -7)
            glutSolidSphere(1.0, 32, 24)
            glPopMatrix()
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE)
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
glutInitWindowSize(192, 128)
glutCreateWindow(b"light_specular")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
