# light_multiple: all eight lights at once, each a different colour from a different
# direction, summed on one sphere; GL_LIGHT3 switched off again.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glLoadIdentity()
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
    for i in range(8):
        light = GL_LIGHT0 + i
        a = i * math.pi / 4
        glLightfv(light, GL_POSITION, [math.cos(a), math.sin(a), 0.6, 0.0])
        glLightfv(light, GL_DIFFUSE, [0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a),
                                      0.5 - 0.5 * math.cos(a), 1])
        glLightfv(light, GL_SPECULAR, [0, 0, 0, 1])
        glEnable(light)
    glDisable(GL_LIGHT3)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.6, 0.6, 0.6, 1])
    glTranslatef(0, 0, -4)
    glutSolidSphere(1.3, 32, 24)
    for i in range(8):
        glDisable(GL_LIGHT0 + i)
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
glutInitWindowSize(128, 128)
glutCreateWindow(b"light_multiple")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
