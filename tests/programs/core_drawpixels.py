# core_drawpixels: glDrawPixels at the current raster position (set by glRasterPos through
# the matrices, and by glWindowPos) in formats RGB, RGBA, LUMINANCE, LUMINANCE_ALPHA,
# BGR and types UNSIGNED_BYTE / FLOAT / UNSIGNED_SHORT; unpack alignment 1 for an odd-width
# RGB image, unpack row length / skip pixels / skip rows for a sub-rectangle, and
# glPixelZoom (magnified, and negative for a flipped copy).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

W, H = 21, 13
y, x = np.mgrid[0:H, 0:W]
rgb = np.stack([x * 255 // (W - 1), y * 255 // (H - 1), 255 - x * 12], axis=-1).astype(np.uint8)
rgba_f = np.dstack([rgb / 255.0, np.ones((H, W))]).astype(np.float32)[:, :, [2, 0, 1, 3]]
lum = ((x + y) % 4 * 80).astype(np.uint8)
lum_alpha = np.dstack([lum, np.full((H, W), 255, np.uint8)])
big = np.zeros((32, 32, 3), np.uint8)
big[:, :, 0] = np.arange(32)[None, :] * 8
big[:, :, 1] = np.arange(32)[:, None] * 8
big[8:24, 8:24, 2] = 255


def display():
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)                  # rows of 63 bytes, unpadded
    glRasterPos2f(4, 4)
    glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glRasterPos2f(30, 4)
    glDrawPixels(W, H, GL_RGBA, GL_FLOAT, rgba_f)
    glRasterPos2f(56, 4)
    glDrawPixels(W, H, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum)
    glRasterPos2f(82, 4)
    glDrawPixels(W, H, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, lum_alpha)
    glRasterPos2f(108, 4)
    glDrawPixels(W, H, GL_BGR, GL_UNSIGNED_BYTE, rgb)
    glRasterPos2f(4, 24)
    glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_SHORT, rgb.astype(np.uint16) * 257)
    glPushMatrix()                                          # raster position through matrices
    glTranslatef(30, 24, 0)
    glScalef(2, 1, 1)
    glRasterPos2f(0, 0)
    glPopMatrix()
    glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32)                 # the 16x16 centre of `big`
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 8)
    glWindowPos2i(60, 24)
    glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, big)
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0)
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0)
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)
    glPixelZoom(2.0, 3.0)
    glRasterPos2f(4, 50)
    glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glPixelZoom(-1.5, -1.0)                                 # drawn leftwards and downwards
    glRasterPos2f(124, 124)
    glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb)
    glPixelZoom(1.0, 1.0)
    glRasterPos2f(200, 200)                                 # outside: invalid, nothing drawn
    glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, rgb)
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
glutCreateWindow(b"core_drawpixels")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
