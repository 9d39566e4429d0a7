# tex_gen: automatic texture coordinates with glTexGen on a sphere mesh built here (so no
# GLUT geometry is involved): GL_OBJECT_LINEAR stripes fixed to the turned sphere (left),
# GL_EYE_LINEAR stripes fixed to the eye (middle), GL_SPHERE_MAP environment mapping
# (right), all from the vertex positions and normals.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import numpy as np
import sys

stripes = np.zeros((16, 16, 3), np.uint8)
stripes[:, :] = (40, 40, 160)
stripes[:, 0:5] = (255, 220, 60)
stripes[0:5, :] = (230, 60, 60)


def sphere(radius=1.0, slices=24, stacks=16):
    for i in range(stacks):
        phi0 = math.pi * i / stacks - math.pi / 2
        phi1 = math.pi * (i + 1) / stacks - math.pi / 2
        glBegin(GL_QUAD_STRIP)
        for j in range(slices + 1):
            theta = 2 * math.pi * j / slices
            for phi in (phi1, phi0):
                n = (math.cos(phi) * math.cos(theta), math.sin(phi), math.cos(phi) * math.sin(theta))
                glNormal3f(*n)
                glVertex3f(radius * n[0], radius * n[1], radius * n[2])
        glEnd()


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
            glTexGenfv(GL_S, GL_OBJECT_PLANE, [1.5, 0, 0, 0.1])
            glTexGenfv(GL_T, GL_OBJECT_PLANE, [0, 1.5, 0.5, 0])
        elif mode == GL_EYE_LINEAR:
            glTexGenfv(GL_S, GL_EYE_PLANE, [1.5, 0, 0, 0.1])     # under identity modelview
            glTexGenfv(GL_T, GL_EYE_PLANE, [0, 1.5, 0.5, 0])
        glTranslatef(-2.4 + 2.4 * i, 0, -6)
        glRotatef(30, 1, 0, 0)
        glRotatef(40, 0, 1, 0)
        sphere()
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
