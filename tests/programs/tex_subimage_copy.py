# tex_subimage_copy: glTexSubImage2D replaces a block of a texture; glCopyTexImage2D makes
# a texture from the framebuffer (a rendered triangle) and glCopyTexSubImage2D copies a
# framebuffer region into part of it; the results are drawn as quads.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

textures = {}


def textured_quad(x0, y0, size):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(x0, y0)
    glTexCoord2f(1, 0); glVertex2f(x0 + size, y0)
    glTexCoord2f(1, 1); glVertex2f(x0 + size, y0 + size)
    glTexCoord2f(0, 1); glVertex2f(x0, y0 + size)
    glEnd()


def display():
    glClearColor(0.15, 0.15, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    if not textures:
        textures["a"], textures["b"] = glGenTextures(2)
    # texture a: 16 x 16 grey, then a 6 x 4 red block at (3, 9)
    glBindTexture(GL_TEXTURE_2D, textures["a"])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 np.full((16, 16, 3), 150, np.uint8))
    block = np.zeros((4, 6, 3), np.uint8)
    block[:, :, 0] = 255
    block[:, ::2, 1] = 200
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 9, 6, 4, GL_RGB, GL_UNSIGNED_BYTE, block)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    # texture b: copied from a rendered triangle at the window's lower left corner
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(0, 0)
    glColor3f(0, 1, 0); glVertex2f(32, 0)
    glColor3f(0, 0, 1); glVertex2f(16, 32)
    glEnd()
    glBindTexture(GL_TEXTURE_2D, textures["b"])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 32, 32, 0)
    glColor3f(1, 1, 0)
    glRectf(0, 0, 8, 8)                                   # then copy this yellow square in
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 24, 24, 0, 0, 8, 8)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glBindTexture(GL_TEXTURE_2D, textures["a"])
    # 3.5 and 1.75 pixels per texel from eighth-pixel offsets: no pixel centre on a texel edge
    textured_quad(4.125, 4.125, 56)
    glBindTexture(GL_TEXTURE_2D, textures["b"])
    textured_quad(68.125, 4.125, 56)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 64)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 64)
glutCreateWindow(b"tex_subimage_copy")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
