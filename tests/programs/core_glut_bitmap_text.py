# core_glut_bitmap_text: glutBitmapCharacter in the seven GLUT bitmap fonts; each
# character advances the raster position by its width; glutBitmapWidth right-aligns a
# line; the raster colour is the current colour at glRasterPos time.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

FONTS = [(GLUT_BITMAP_8_BY_13, "8x13: Hello, GL!"), (GLUT_BITMAP_9_BY_15, "9x15: 0123456789"),
         (GLUT_BITMAP_TIMES_ROMAN_10, "Times 10: The quick brown fox"),
         (GLUT_BITMAP_TIMES_ROMAN_24, "Times 24: Agy"),
         (GLUT_BITMAP_HELVETICA_10, "Helvetica 10: jumps over"),
         (GLUT_BITMAP_HELVETICA_12, "Helvetica 12: the lazy dog"),
         (GLUT_BITMAP_HELVETICA_18, "Helvetica 18: %&@?")]


def text(font, string):
    for ch in string:
        glutBitmapCharacter(font, ord(ch))


def display():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    y = 150
    for i, (font, string) in enumerate(FONTS):
        glColor3f(1, 1 - 0.12 * i, 0.3 + 0.1 * i)
        glRasterPos2f(4, y)
        text(font, string)
        y -= 24 if font == GLUT_BITMAP_TIMES_ROMAN_24 else 18
    label = "right edge"
    width = sum(glutBitmapWidth(GLUT_BITMAP_9_BY_15, ord(ch)) for ch in label)
    glColor3f(0.4, 1, 1)
    glRasterPos2f(252 - width, 8)
    glColor3f(1, 0, 0)
    text(GLUT_BITMAP_9_BY_15, label)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 168)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 168)
glutCreateWindow(b"core_glut_bitmap_text")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
