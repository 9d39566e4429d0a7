# core_perspective_color: colours are interpolated perspective-correctly: a large floor
# quad (two triangles) receding from the viewer, with colour bands given per vertex of a
# 1 x 6 strip of quads; affine interpolation in the window would shift the bands.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glBegin(GL_TRIANGLES)               # one big quad from z = -1.2 to z = -30
    glColor3f(1, 0, 0); glVertex3f(-2, -1, -1.2)
    glColor3f(1, 0, 0); glVertex3f(2, -1, -1.2)
    glColor3f(0, 0, 1); glVertex3f(2, -1, -30)
    glColor3f(1, 0, 0); glVertex3f(-2, -1, -1.2)
    glColor3f(0, 0, 1); glVertex3f(2, -1, -30)
    glColor3f(0, 0, 1); glVertex3f(-2, -1, -30)
    glEnd()
    glBegin(GL_QUAD_STRIP)              # a wall strip of alternating bands on the left
    for i in range(7):
        z = -1.5 - 4.5 * i
        shade = 1.0 if i % 2 == 0 else 0.0
        glColor3f(shade, 1.0, 1 - shade)
        glVertex3f(-2, -1, z)
        glVertex3f(-2, 1.5, z)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60, w / float(h), 1.0, 40)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_perspective_color")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
