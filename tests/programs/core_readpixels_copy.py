# core_readpixels_copy: pixels read back with glReadPixels (RGB bytes, RGBA floats,
# LUMINANCE, a single GL_GREEN channel, an odd-sized region with pack alignment 1) are
# drawn again with glDrawPixels elsewhere, and glCopyPixels copies a region (also zoomed).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys


def source():
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(2, 2)
    glColor3f(0, 1, 0); glVertex2f(40, 6)
    glColor3f(0, 0, 1); glVertex2f(14, 38)
    glEnd()
    glColor3f(1, 1, 1)
    glRectf(28, 24, 38, 38)


def display():
    glClearColor(0.3, 0.2, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    source()
    rgb = glReadPixels(0, 0, 40, 40, GL_RGB, GL_UNSIGNED_BYTE)
    rgba = glReadPixels(0, 0, 40, 40, GL_RGBA, GL_FLOAT)
    lum = glReadPixels(0, 0, 40, 40, GL_LUMINANCE, GL_UNSIGNED_BYTE)
    green = glReadPixels(0, 0, 40, 40, GL_GREEN, GL_UNSIGNED_BYTE)
    glPixelStorei(GL_PACK_ALIGNMENT, 1)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    odd = glReadPixels(3, 5, 23, 17, GL_RGB, GL_UNSIGNED_BYTE)
    glWindowPos2i(44, 0)
    glDrawPixels(40, 40, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glWindowPos2i(88, 0)
    glDrawPixels(40, 40, GL_RGBA, GL_FLOAT, rgba)
    glWindowPos2i(0, 44)
    glDrawPixels(40, 40, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum)
    glWindowPos2i(44, 44)
    glDrawPixels(40, 40, GL_LUMINANCE, GL_UNSIGNED_BYTE, green)
    glWindowPos2i(88, 44)
    glDrawPixels(23, 17, GL_RGB, GL_UNSIGNED_BYTE, odd)
    glWindowPos2i(0, 88)
    glCopyPixels(0, 0, 40, 40, GL_COLOR)
    glWindowPos2i(44, 88)
    glPixelZoom(2.0, 1.0)
    glCopyPixels(4, 4, 30, 36, GL_COLOR)
    glPixelZoom(1.0, 1.0)
    glPixelStorei(GL_PACK_ALIGNMENT, 4)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_readpixels_copy")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
