# tex_lit_specular: texturing combined with lighting: GL_MODULATE multiplies the lit
# colour, so the specular highlight is dimmed by dark texels (left); with
# GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR the specular part is added
# after texturing and stays white (right).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

y, x = np.mgrid[0:16, 0:16]
checker = np.where(((x // 2 + y // 2) % 2)[:, :, None] == 0, (230, 200, 120), (40, 40, 90))
checker = checker.astype(np.uint8)


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [0.5, 0.8, 1.0, 0.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [1, 1, 1, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1, 1, 1, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    quadric = gluNewQuadric()
    gluQuadricTexture(quadric, GL_TRUE)
    for i, control in enumerate((GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR)):
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control)
        glPushMatrix()
        glTranslatef(-1.2 + 2.4 * i, 0, -5)
        glRotatef(-70, 1, 0, 0)
        gluSphere(quadric, 1.0, 24, 16)
        glPopMatrix()
    gluDeleteQuadric(quadric)
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR)
    glDisable(GL_TEXTURE_2D)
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
glutInitWindowSize(160, 80)
glutCreateWindow(b"tex_lit_specular")
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
