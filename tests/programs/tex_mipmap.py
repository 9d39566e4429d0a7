# tex_mipmap: a receding floor with a mipmapped texture whose levels are uploaded by hand
# in distinct flat colours (64 x 64 red ... 1 x 1), so the chosen level shows: NEAREST_MIPMAP_
# NEAREST (left), LINEAR_MIPMAP_LINEAR (right); and gluBuild2DMipmaps of a checker,
# trilinear, on a ceiling (top).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

LEVEL_COLOURS = [(255, 40, 40), (255, 160, 0), (240, 240, 0), (40, 220, 40), (0, 200, 255),
                 (60, 60, 255), (200, 60, 255)]
textures = {}


def setup():
    ids = glGenTextures(2)
    textures.update(levels=ids[0], checker=ids[1])
    glBindTexture(GL_TEXTURE_2D, textures["levels"])
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)      # the 2 x 2 RGB level has 6-byte rows
    for level, colour in enumerate(LEVEL_COLOURS):
        size = 64 >> level
        block = np.empty((size, size, 3), np.uint8)
        block[:] = colour                  # one flat colour per level: only the choice shows
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, block)
    glBindTexture(GL_TEXTURE_2D, textures["checker"])
    y, x = np.mgrid[0:32, 0:32]
    checker = np.where(((x // 4 + y // 4) % 2)[:, :, None] == 0, 240, 20).astype(np.uint8)
    checker = np.repeat(checker, 3, axis=2)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGB, GL_UNSIGNED_BYTE, checker)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)


def floor(x0, x1, z_far, repeat):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex3f(x0, -1, -1)
    glTexCoord2f(repeat, 0); glVertex3f(x1, -1, -1)
    glTexCoord2f(repeat, repeat * 4); glVertex3f(x1, -1, z_far)
    glTexCoord2f(0, repeat * 4); glVertex3f(x0, -1, z_far)
    glEnd()


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glBindTexture(GL_TEXTURE_2D, textures["levels"])
    glLoadIdentity()
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    floor(-2.05, -0.05, -40, 2)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    floor(0.05, 2.05, -40, 2)
    glBindTexture(GL_TEXTURE_2D, textures["checker"])
    glTranslatef(0, 1.6, 0)
    floor(-2, 2, -12, 3)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60, w / float(h), 0.5, 50)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(160, 120)
glutCreateWindow(b"tex_mipmap")
setup()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
