# light_glu_quadrics: lit GLU quadrics with generated normals: gluSphere, gluCylinder
# (a cone frustum), gluDisk and gluPartialDisk with GLU_SMOOTH normals (top) and
# GLU_FLAT normals (bottom).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [-1, 2, 2, 0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.8, 0.4, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.5, 0.5, 0.5, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 25)
    quadric = gluNewQuadric()
    for row, normals in enumerate((GLU_SMOOTH, GLU_FLAT)):
        gluQuadricNormals(quadric, normals)
        for col in range(4):
            glPushMatrix()
            glTranslatef(-3.3 + 2.2 * col, 1.1 - 2.2 * row, -9)
            glRotatef(-50, 1, 0, 0)
            if col == 0:
                gluSphere(quadric, 0.9, 16, 10)
            elif col == 1:
                glTranslatef(0, 0, -0.6)
                gluCylinder(quadric, 0.8, 0.4, 1.2, 14, 3)
            elif col == 2:
                gluDisk(quadric, 0.2, 0.9, 14, 3)
            else:
                gluPartialDisk(quadric, 0.1, 0.9, 12, 2, 20, 250)
            glPopMatrix()
    gluDeleteQuadric(quadric)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0, 0, 0, 1])
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, w / float(h), 1, 30)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 112)
glutCreateWindow(b"light_glu_quadrics")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
