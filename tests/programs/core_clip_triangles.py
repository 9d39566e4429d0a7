# core_clip_triangles: smooth-shaded triangles crossing each side and each corner of the
# view volume in x and y, and one larger than the whole volume; the clipped polygons keep
# correctly interpolated colours; the background is one triangle with every vertex far
# outside the view.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

TRIANGLES = [
    ((-1.3, -0.2), (-0.5, -0.5), (-0.6, 0.3)),      # left
    ((1.4, 0.1), (0.6, 0.4), (0.5, -0.3)),          # right
    ((-0.2, 1.5), (0.3, 0.6), (-0.4, 0.7)),         # top
    ((0.1, -1.6), (0.4, -0.6), (-0.3, -0.7)),       # bottom
    ((-1.4, 1.4), (-0.7, 0.8), (-0.9, 1.1)),        # top-left corner
    ((1.2, -1.5), (1.5, -0.6), (0.7, -0.9)),        # bottom-right corner
    ((-1.5, -1.8), (0.2, 2.6), (-0.4, -1.2)),       # crosses three sides
]


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    # all three vertices far outside, yet it covers the whole view: the background
    glBegin(GL_TRIANGLES)
    glColor3f(0.5, 0.1, 0.1); glVertex2f(-9, -9)
    glColor3f(0.1, 0.4, 0.1); glVertex2f(9, -9)
    glColor3f(0.1, 0.1, 0.5); glVertex2f(0, 9)
    glEnd()
    glBegin(GL_TRIANGLES)
    for a, b, c in TRIANGLES:
        glColor3f(1, 0, 0); glVertex2f(*a)
        glColor3f(0, 1, 0); glVertex2f(*b)
        glColor3f(0, 0, 1); glVertex2f(*c)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_clip_triangles")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
