# tex_gen: automatic texture coordinates with glTexGen: GL_OBJECT_LINEAR stripes fixed to
# a teapot (left), GL_EYE_LINEAR stripes fixed to the eye (middle), and GL_SPHERE_MAP
# environment mapping (right) of a 1D-like stripe texture.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

stripes = np.zeros((16, 16, 3), np.uint8)
stripes[:, :] = (40, 40, 160)
stripes[:, 0:5] = (255, 220, 60)
stripes[0:5, :] = (230, 60, 60)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    for i, mode in enumerate((GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP)):
        glLoadIdentity()
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode)
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode)
        if mode == GL_OBJECT_LINEAR:
            glTexGenfv(GL_S, GL_OBJECT_PLANE, [1.5, 0, 0, 0])
            glTexGenfv(GL_T, GL_OBJECT_PLANE, [0, 1.5, 0, 0])
        elif mode == GL_EYE_LINEAR:
            glTexGenfv(GL_S, GL_EYE_PLANE, [1.5, 0, 0, 0])      # under identity modelview
            glTexGenfv(GL_T, GL_EYE_PLANE, [0, 1.5, 0, 0])
        glTranslatef(-2.4 + 2.4 * i, 0, -6)
        glRotatef(30, 1, 0, 0)
        glRotatef(40, 0, 1, 0)
        glutSolidTeapot(0.8)
    glDisable(GL_TEXTURE_GEN_S)
    glDisable(GL_TEXTURE_GEN_T)
    glDisable(GL_TEXTURE_2D)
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
glutInitWindowSize(192, 80)
glutCreateWindow(b"tex_gen")
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
