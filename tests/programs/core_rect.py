# core_rect: glRectf / glRecti / glRectfv / glRectsv draw z = 0 quads wound (x1,y1) (x2,y1)
# (x2,y2) (x1,y2): with back faces culled, rectangles given with x1 > x2 or y1 > y2 (but
# not both) are clockwise and vanish; the current colour and matrices apply.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.9, 0.3, 0.2)
    glRectf(4.5, 4.5, 40.5, 30.5)
    glColor3f(0.3, 0.9, 0.2)
    glRecti(48, 4, 90, 30)
    glColor3f(0.2, 0.4, 1.0)
    glRectfv([96.2, 4.3], [124.7, 30.1])
    glColor3f(0.9, 0.9, 0.2)
    glRectsv([4, 40], [60, 60])
    glEnable(GL_CULL_FACE)
    glColor3f(1, 1, 1)
    glRectf(70, 40, 124, 60)       # counter-clockwise: drawn
    glRectf(60, 66, 4, 90)         # x reversed: clockwise, culled
    glRectf(70, 90, 124, 66)       # y reversed: clockwise, culled
    glColor3f(1, 0.5, 1)
    glRectf(60, 124, 4, 96)        # both reversed: counter-clockwise again, drawn
    glDisable(GL_CULL_FACE)
    glPushMatrix()
    glTranslatef(96, 110, 0)
    glRotatef(30, 0, 0, 1)
    glColor3f(0.3, 0.9, 0.9)
    glRectf(-14, -8, 14, 8)
    glPopMatrix()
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
glutCreateWindow(b"core_rect")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
