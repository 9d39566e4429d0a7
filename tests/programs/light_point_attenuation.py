# light_point_attenuation: a positional light close over a finely tessellated floor, with
# constant, linear and quadratic attenuation in three bands; the light position is set
# after the viewing transform, so it moves with the scene.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def floor(x0, x1):
    glNormal3f(0, 1, 0)
    steps = 24
    for i in range(steps):
        z0, z1 = -4 + 8.0 * i / steps, -4 + 8.0 * (i + 1) / steps
        glBegin(GL_QUAD_STRIP)
        for j in range(9):
            x = x0 + (x1 - x0) * j / 8.0
            glVertex3f(x, 0, z1)
            glVertex3f(x, 0, z0)
        glEnd()


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.05, 0.05, 0.05, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.9, 0.9, 1])
    glMaterialfv(GL_FRONT, GL_AMBIENT, [1, 1, 1, 1])
    glLoadIdentity()
    gluLookAt(0, 5, 6, 0, 0, 0, 0, 1, 0)
    bands = [(1.0, 0.0, 0.0), (0.2, 0.6, 0.0), (0.2, 0.0, 0.4)]
    for i, (constant, linear, quadratic) in enumerate(bands):
        x0 = -4.5 + 3 * i
        glLightfv(GL_LIGHT0, GL_POSITION, [x0 + 1.5, 1.0, 0.0, 1.0])
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, constant)
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, linear)
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, quadratic)
        floor(x0, x0 + 3)
    glDisable(GL_LIGHTING)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, w / float(h), 1, 30)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 128)
glutCreateWindow(b"light_point_attenuation")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
