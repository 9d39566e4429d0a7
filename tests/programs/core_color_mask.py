# core_color_mask: glColorMask per channel, for drawing and for glClear.  Over a white
# background, quads of colour (0.25, 0.5, 0.75) are drawn with masks R, G, B, RG, GB, RB,
# none and all; then the bottom band is cleared to black with only green writable.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

MASKS = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (0, 0, 0), (1, 1, 1)]


def display():
    glClearColor(1, 1, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.25, 0.5, 0.75)
    for i, (r, g, b) in enumerate(MASKS):
        glColorMask(r, g, b, GL_TRUE)
        x = 4 + 31 * i
        glRectf(x, 40, x + 27, 124)
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE)
    glEnable(GL_SCISSOR_TEST)
    glScissor(0, 0, 256, 32)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glDisable(GL_SCISSOR_TEST)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 128)
glutCreateWindow(b"core_color_mask")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
