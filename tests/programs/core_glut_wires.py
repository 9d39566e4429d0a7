# core_glut_wires: the GLUT wire shapes (sphere, cube, cone, torus, teapot,
# dodecahedron, octahedron, tetrahedron, icosahedron) as unlit lines in one colour per
# shape, in a 3 x 3 grid (no depth test: every edge shows).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def shapes():
    return [lambda: glutWireSphere(0.8, 16, 12), lambda: glutWireCube(1.1),
            lambda: glutWireCone(0.7, 1.3, 14, 4), lambda: glutWireTorus(0.25, 0.6, 10, 18),
            lambda: glutWireTeapot(0.6), lambda: glutWireDodecahedron(),
            lambda: glutWireOctahedron(), lambda: glutWireTetrahedron(),
            lambda: glutWireIcosahedron()]


def display():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    for i, draw in enumerate(shapes()):
        glColor3f(0.4 + 0.07 * i, 1.0 - 0.08 * i, 0.3 + 0.05 * i)
        glPushMatrix()
        glTranslatef(-2.4 + 2.4 * (i % 3), 2.4 - 2.4 * (i // 3), -8)
        glRotatef(25, 1, 0, 0)
        glRotatef(-30, 0, 1, 0)
        scale = 0.55 if i == 5 else 1.0        # the dodecahedron is large
        glScalef(scale, scale, scale)
        draw()
        glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 192)
glutCreateWindow(b"core_glut_wires")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
