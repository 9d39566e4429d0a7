# tex_formats: one greyscale-with-alpha image uploaded in different internal formats
# (GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA) and drawn
# with GL_MODULATE over an orange fragment colour and with blending, on a striped
# background, so both colour and alpha of each format show.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

y, x = np.mgrid[0:8, 0:8]
lum_alpha = np.stack([x * 36, y * 36], axis=-1).astype(np.uint8)     # luminance, alpha
FORMATS = [GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA]
names = []


def display():
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.1, 0.6, 0.9)
    for i in range(0, 200, 16):
        glRectf(i, 0, i + 8, 44)
    if not names:
        names.extend(int(n) for n in glGenTextures(len(FORMATS)))
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        for name, internal in zip(names, FORMATS):
            glBindTexture(GL_TEXTURE_2D, name)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
            glTexImage2D(GL_TEXTURE_2D, 0, internal, 8, 8, 0, GL_LUMINANCE_ALPHA,
                         GL_UNSIGNED_BYTE, lum_alpha)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glColor4f(1, 0.6, 0.2, 1)
    for i, name in enumerate(names):
        glBindTexture(GL_TEXTURE_2D, name)
        x0 = 4.25 + 32 * i     # quarter-pixel offsets: no pixel centre on a texel edge
        glBegin(GL_QUADS)
        glTexCoord2f(0, 0); glVertex2f(x0, 4.25)
        glTexCoord2f(1, 0); glVertex2f(x0 + 28, 4.25)
        glTexCoord2f(1, 1); glVertex2f(x0 + 28, 40.25)
        glTexCoord2f(0, 1); glVertex2f(x0, 40.25)
        glEnd()
    glDisable(GL_BLEND)
    glDisable(GL_TEXTURE_2D)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 196, 0, 44)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(196, 44)
glutCreateWindow(b"tex_formats")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
