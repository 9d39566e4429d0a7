# tex_2d_filters: an 8 x 8 RGB checker texture with a coloured corner, magnified with
# GL_NEAREST (left) and GL_LINEAR (middle), and minified on a small quad with GL_NEAREST /
# GL_LINEAR (right), texture environment GL_REPLACE.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

texels = np.zeros((8, 8, 3), np.uint8)
for i in range(8):
    for j in range(8):
        texels[i, j] = (230, 230, 230) if (i + j) % 2 == 0 else (30, 60, 120)
texels[0, 0] = (255, 0, 0)
texels[7, 7] = (0, 255, 0)
texels[0, 7] = (255, 255, 0)


def textured_quad(x0, y0, size):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(x0, y0)
    glTexCoord2f(1, 0); glVertex2f(x0 + size, y0)
    glTexCoord2f(1, 1); glVertex2f(x0 + size, y0 + size)
    glTexCoord2f(0, 1); glVertex2f(x0, y0 + size)
    glEnd()


def display():
    glClearColor(0.2, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    for x0, filt in ((2.25, GL_NEAREST), (68.25, GL_LINEAR)):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt)
        # 7.5 pixels per texel from a quarter-pixel offset: no pixel centre on a texel edge
        textured_quad(x0, 2.25, 60)
    for y0, filt in ((4, GL_NEAREST), (36, GL_LINEAR)):
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt)
        textured_quad(140, y0, 5.3)            # 8 texels onto about 5 pixels
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 160, 0, 64)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(160, 64)
glutCreateWindow(b"tex_2d_filters")
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
