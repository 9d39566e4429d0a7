# light_rescale_homogeneous: normals under scaling -- a sphere scaled down without normal
# fix-up (its normals grow: too bright), with GL_RESCALE_NORMAL and with GL_NORMALIZE, a
# non-uniformly scaled one with GL_NORMALIZE -- and vertices with w != 1 lit by a point
# light (their eye position is not divided by w, the light's is).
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
    glLightfv(GL_LIGHT0, GL_POSITION, [2, 4, 8, 2])           # the point (1, 2, 4)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.7, 0.7, 0.7, 1])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [0.5, 0.5, 0.5, 1])
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.5, 0.5, 0.5, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 16)
    glTranslatef(0, 0, -8)
    for i, mode in enumerate((None, GL_RESCALE_NORMAL, GL_NORMALIZE, "stretched")):
        glPushMatrix()
        glTranslatef(-3 + 2 * i, 1, 0)
        if mode == "stretched":
            glEnable(GL_NORMALIZE)
            glScalef(0.5, 0.9, 0.3)
        else:
            glScalef(0.35, 0.35, 0.35)
            if mode is not None:
                glEnable(mode)
        glutSolidSphere(2.0, 24, 16)
        glDisable(GL_NORMALIZE)
        glDisable(GL_RESCALE_NORMAL)
        glPopMatrix()
    glNormal3f(0.2, 0.4, 1)
    glBegin(GL_QUADS)
    for x0 in range(-4, 4):
        for w in (1.0, 2.0):
            y0 = -2.2 if w == 1.0 else -1.1
            glVertex4f(x0 * w, y0 * w, 0, w)
            glVertex4f((x0 + 1) * w, y0 * w, 0, w)
            glVertex4f((x0 + 1) * w, (y0 + 0.9) * w, 0, w)
            glVertex4f(x0 * w, (y0 + 0.9) * w, 0, w)
    glEnd()
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1, 1, 1, 1])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1, 1, 1, 1])
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0)
    glDisable(GL_LIGHTING)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 120)
glutCreateWindow(b"light_rescale_homogeneous")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
