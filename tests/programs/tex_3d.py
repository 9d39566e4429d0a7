# tex_3d: a 3D texture (glTexImage3D, GL 1.2) of 8 x 8 x 4 coloured slices: quads at r =
# 0.125, 0.375, 0.625 and 0.875 show one slice each with GL_NEAREST, and a quad whose r runs
# from 0 to 1 blends between slices with GL_LINEAR.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

volume = np.zeros((4, 8, 8, 3), np.uint8)             # depth, height, width, RGB
slice_colours = [(255, 60, 60), (60, 255, 60), (60, 60, 255), (255, 255, 60)]
for r, colour in enumerate(slice_colours):
    volume[r] = colour
    volume[r, ::2, ::2] = (255, 255, 255)


def quad(x0, r0, r1):
    glBegin(GL_QUADS)
    # 3.5 pixels per texel from quarter-pixel offsets: no pixel centre on a texel edge
    glTexCoord3f(0, 0, r0); glVertex2f(x0, 4.25)
    glTexCoord3f(1, 0, r1); glVertex2f(x0 + 28, 4.25)
    glTexCoord3f(1, 1, r1); glVertex2f(x0 + 28, 32.25)
    glTexCoord3f(0, 1, r0); glVertex2f(x0, 32.25)
    glEnd()


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_3D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    for i, r in enumerate((0.125, 0.375, 0.625, 0.875)):
        quad(4.25 + 32 * i, r, r)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE)
    glBegin(GL_QUADS)
    glTexCoord3f(0, 0, 0); glVertex2f(4, 36)
    glTexCoord3f(1, 0, 1); glVertex2f(156, 36)
    glTexCoord3f(1, 1, 1); glVertex2f(156, 60)
    glTexCoord3f(0, 1, 0); glVertex2f(4, 60)
    glEnd()
    glDisable(GL_TEXTURE_3D)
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
glutCreateWindow(b"tex_3d")
glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, volume)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
