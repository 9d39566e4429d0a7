# core_bitmap: glBitmap draws 1 bits in the raster colour, which is latched by glRasterPos
# (a glColor after it does not change the bitmap colour); xorig/yorig offset the image,
# xmove/ymove advance the raster position (also for an empty bitmap); the bits are MSB
# first with rows padded to the unpack alignment; an invalid raster position draws nothing.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

# a 10 x 12 arrow, rows bottom to top, 2 bytes per row (padded to 2 with alignment 1)
ARROW = [0x0C00, 0x0C00, 0x0C00, 0x0C00, 0x0C00, 0x0C00, 0xFFC0, 0x7F80, 0x3F00, 0x1E00,
         0x0C00, 0x0000]
arrow_bytes = bytes(b for row in ARROW for b in (row >> 8, row & 0xFF))
checker = bytes([0xAA, 0x55] * 8)              # 8 x 16, one byte per row (alignment 1)


def display():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glColor3f(1, 1, 0)
    glRasterPos2f(8, 100)
    glColor3f(1, 0, 0)                          # too late: the raster colour is yellow
    for i in range(6):
        glBitmap(10, 12, 0, 0, 14, 0, arrow_bytes)
    glColor3f(0, 1, 1)
    glRasterPos2f(8, 70)
    for i in range(6):
        glBitmap(10, 12, 5.0, 6.0, 12, 3, arrow_bytes)     # origin at the centre, climbing
    glColor3f(0.5, 1, 0.5)
    glRasterPos2f(8, 30)
    for i in range(8):
        glBitmap(8, 16, 0, 0, 9 + i, 0, checker)
        glBitmap(0, 0, 0, 0, 0, -2, None)                  # move only
    glColor3f(1, 0.5, 1)
    glRasterPos2f(300, 10)                                 # outside: invalid
    glBitmap(10, 12, 0, 0, -200, 0, arrow_bytes)            # not drawn, does not move
    glBitmap(10, 12, 0, 0, 0, 0, arrow_bytes)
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
glutCreateWindow(b"core_bitmap")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
