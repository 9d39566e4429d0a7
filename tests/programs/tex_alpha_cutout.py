# tex_alpha_cutout: alpha-textured billboards ("plants"): an RGBA leaf texture whose alpha
# is 0 outside the shape, drawn on crossing quads with the alpha test (GL_GREATER 0.5) and
# the depth test, so the cut-out parts neither show nor hide what is behind them.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

y, x = np.mgrid[0:16, 0:16]
inside = ((x - 7.5) ** 2 / 30.0 + (y - 7.5) ** 2 / 60.0) < 1.0
leaf = np.zeros((16, 16, 4), np.uint8)
leaf[..., 0] = 40 + 8 * x
leaf[..., 1] = 160 + 5 * y
leaf[..., 2] = 40
leaf[..., 3] = np.where(inside, 255, 0)
leaf[7:9, :, :3] = (90, 60, 20)                     # a stem across (alpha from the shape)


def billboard(angle, x):
    glPushMatrix()
    glTranslatef(x, 0, -4)
    glRotatef(angle, 0, 1, 0)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex3f(-1, -1, 0)
    glTexCoord2f(1, 0); glVertex3f(1, -1, 0)
    glTexCoord2f(1, 1); glVertex3f(1, 1, 0)
    glTexCoord2f(0, 1); glVertex3f(-1, 1, 0)
    glEnd()
    glPopMatrix()


def display():
    glClearColor(0.5, 0.7, 1.0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.5)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glLoadIdentity()
    for angle in (0, 60, 120):
        billboard(angle, -1.2)
    glDisable(GL_ALPHA_TEST)                         # without the test: boxes hide the sky
    for angle in (0, 90):
        billboard(angle, 1.2)
    glDisable(GL_TEXTURE_2D)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 96)
glutCreateWindow(b"tex_alpha_cutout")
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, leaf)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
