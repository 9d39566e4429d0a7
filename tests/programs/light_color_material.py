# light_color_material: glColorMaterial makes glColor drive a material property:
# GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, and GL_COLOR_MATERIAL
# off (glColor ignored under lighting); the colour also updates the material when the
# mode is switched on.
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
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.3, 0.3, 0.3, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.2, 0.2, 0.2, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 10)
    modes = [GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, None]
    for i, mode in enumerate(modes):
        glMaterialfv(GL_FRONT, GL_AMBIENT, [0.2, 0.2, 0.2, 1])
        glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
        glMaterialfv(GL_FRONT, GL_EMISSION, [0, 0, 0, 1])
        if mode is None:
            glDisable(GL_COLOR_MATERIAL)
        else:
            glColorMaterial(GL_FRONT, mode)
            glEnable(GL_COLOR_MATERIAL)
        # a new colour each time: Mesa 22 skips the material update when glColor repeats
        # the current colour (the spec says the material tracks it at all times)
        glColor3f(1.0, 0.3 + 0.05 * i, 0.1)
        glPushMatrix()
        glTranslatef(-4 + 2 * i, 0, -7)
        glutSolidSphere(0.9, 20, 14)
        glPopMatrix()
        glDisable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0, 0, 0, 1])
    glDisable(GL_LIGHTING)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(240, 64)
glutCreateWindow(b"light_color_material")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
