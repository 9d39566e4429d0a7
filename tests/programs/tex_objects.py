# tex_objects: texture objects keep their own images and parameters: three bound in turn
# (one with GL_LINEAR, two with GL_NEAREST), a deleted texture name rebinds to a fresh
# empty texture (incomplete: texturing is skipped, the quad keeps its colour), and binding
# 0 returns to the default texture.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

names = []


def make(name, colours, filt):
    glBindTexture(GL_TEXTURE_2D, name)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt)
    data = np.array(colours, np.uint8).reshape(2, 2, 3)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, data)


def quad(x0):
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(x0, 4)
    glTexCoord2f(1, 0); glVertex2f(x0 + 36, 4)
    glTexCoord2f(1, 1); glVertex2f(x0 + 36, 40)
    glTexCoord2f(0, 1); glVertex2f(x0, 40)
    glEnd()


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    if not names:
        names.extend(int(n) for n in glGenTextures(3))
        make(names[0], [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255)], GL_LINEAR)
        make(names[1], [(255, 255, 0), (0, 0, 0), (0, 0, 0), (255, 255, 0)], GL_NEAREST)
        make(names[2], [(0, 255, 255), (255, 0, 255), (255, 0, 255), (0, 255, 255)], GL_NEAREST)
        make(0, [(90, 90, 90), (200, 200, 200), (200, 200, 200), (90, 90, 90)], GL_NEAREST)
        glDeleteTextures([names[2]])
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor3f(1, 1, 1)
    glBindTexture(GL_TEXTURE_2D, names[0])
    quad(4)
    glBindTexture(GL_TEXTURE_2D, names[1])
    quad(44)
    glColor3f(1, 0.5, 0)
    glBindTexture(GL_TEXTURE_2D, names[2])              # deleted: now a new, empty texture
    quad(84)
    glColor3f(1, 1, 1)
    glBindTexture(GL_TEXTURE_2D, 0)
    quad(124)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 164, 0, 44)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(164, 44)
glutCreateWindow(b"tex_objects")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
