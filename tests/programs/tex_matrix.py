# tex_matrix: the GL_TEXTURE matrix transforms texture coordinates: identity, scale 3x,
# rotation by 30 degrees about the texture centre, and a translation that slides the
# pattern; glPushMatrix/glPopMatrix on the texture stack restore it.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

y, x = np.mgrid[0:8, 0:8]
arrow = np.where(((x == 3) | (x == 4)) & (y < 6) | ((y >= 5) & (abs(x - 3.5) < 7 - y)),
                 255, 40).astype(np.uint8)
texels = np.stack([arrow, arrow // 2 + 60, 255 - arrow], axis=-1).astype(np.uint8)


def quad(x0):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(x0, 4)
    glTexCoord2f(1, 0); glVertex2f(x0 + 40, 4)
    glTexCoord2f(1, 1); glVertex2f(x0 + 40, 44)
    glTexCoord2f(0, 1); glVertex2f(x0, 44)
    glEnd()


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    quad(4)
    glPushMatrix()
    glScalef(3, 3, 1)
    quad(48)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.5, 0.5, 0)
    glRotatef(30, 0, 0, 1)
    glTranslatef(-0.5, -0.5, 0)
    quad(92)
    glPopMatrix()
    glTranslatef(0.25, 0.125, 0)
    quad(136)
    glLoadIdentity()
    glMatrixMode(GL_MODELVIEW)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 180, 0, 48)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(180, 48)
glutCreateWindow(b"tex_matrix")
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
