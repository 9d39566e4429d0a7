# tex_1d: a 16-texel rainbow GL_TEXTURE_1D on wide lines and on quads (s from the
# vertices, repeated twice with GL_REPEAT; nearest and linear filtering).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import colorsys
import numpy as np
import sys

rainbow = np.array([[int(255 * c) for c in colorsys.hsv_to_rgb(i / 16.0, 1, 1)]
                    for i in range(16)], np.uint8)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_1D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    for i, filt in enumerate((GL_NEAREST, GL_LINEAR)):
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filt)
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filt)
        y0 = 70 - 32 * i
        glBegin(GL_QUADS)
        # 4.75 pixels per texel from an eighth-pixel offset: no pixel centre on a texel edge
        glTexCoord1f(0); glVertex2f(4.125, y0)
        glTexCoord1f(2); glVertex2f(156.125, y0)
        glTexCoord1f(2); glVertex2f(156.125, y0 + 24)
        glTexCoord1f(0); glVertex2f(4.125, y0 + 24)
        glEnd()
    glLineWidth(4)
    glBegin(GL_LINES)
    glTexCoord1f(0.0); glVertex2f(4, 20)
    glTexCoord1f(1.0); glVertex2f(156, 4)
    glEnd()
    glLineWidth(1)
    glDisable(GL_TEXTURE_1D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 160, 0, 100)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(160, 100)
glutCreateWindow(b"tex_1d")
glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, rainbow)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
