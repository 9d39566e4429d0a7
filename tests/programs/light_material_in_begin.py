# light_material_in_begin: glMaterial between glBegin and glEnd changes the material from
# the next vertex on -- a quad strip whose diffuse colour and shininess change along it,
# drawn directly and from a display list (GL_COMPILE) -- and the material it leaves is
# the current one afterwards (the last sphere).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def strip(y0):
    glBegin(GL_QUAD_STRIP)
    glNormal3f(0, -0.3, 1)
    colors = [(1, 0.2, 0.2), (0.2, 1, 0.2), (0.2, 0.3, 1), (1, 1, 0.2), (1, 0.3, 1)]
    for i in range(11):
        if i % 2 == 0:
            r, g, b = colors[i // 2 % 5]
            glMaterialfv(GL_FRONT, GL_DIFFUSE, [r, g, b, 1])
            glMaterialf(GL_FRONT, GL_SHININESS, 5 + 12 * i)
        x = -2.5 + 0.5 * i
        glVertex3f(x, y0 + 0.6, 0)
        glVertex3f(x, y0, 0)
    glEnd()


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [0.5, 1.0, 2.0, 0.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.6, 0.6, 0.6, 1])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 10)
    glTranslatef(0, 0, -6)
    strip(0.6)
    glNewList(1, GL_COMPILE)
    strip(-0.4)
    glEndList()
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glCallList(1)
    glTranslatef(0, -1.3, 0)
    glutSolidSphere(0.45, 20, 14)
    glDeleteLists(1, 1)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1, 1, 1, 1])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1, 1, 1, 1])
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
glutInitWindowSize(160, 120)
glutCreateWindow(b"light_material_in_begin")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
