# core_glut_solids: the GLUT solid shapes (sphere, cube, cone, torus, teapot,
# dodecahedron, octahedron, tetrahedron, icosahedron) with their normals, lit by one
# directional light, in a 3 x 3 grid with the depth test on.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def shapes():
    return [lambda: glutSolidSphere(0.8, 16, 12), lambda: glutSolidCube(1.1),
            lambda: glutSolidCone(0.7, 1.3, 14, 4), lambda: glutSolidTorus(0.25, 0.6, 10, 18),
            lambda: glutSolidTeapot(0.6), lambda: glutSolidDodecahedron(),
            lambda: glutSolidOctahedron(), lambda: glutSolidTetrahedron(),
            lambda: glutSolidIcosahedron()]


def display():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.5, 2.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.8, 0.6, 0.3, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.6, 0.6, 0.6, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    for i, draw in enumerate(shapes()):
        glPushMatrix()
        glTranslatef(-2.4 + 2.4 * (i % 3), 2.4 - 2.4 * (i // 3), -8)
        glRotatef(25, 1, 0, 0)
        glRotatef(-30, 0, 1, 0)
        scale = 0.55 if i == 5 else 1.0        # the dodecahedron is large
        glScalef(scale, scale, scale)
        draw()
        glPopMatrix()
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
glutInitWindowSize(192, 192)
glutCreateWindow(b"core_glut_solids")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
