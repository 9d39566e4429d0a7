# reference: frames=2 calibrate=no
# core_draw_buffer: glDrawBuffer in a double-buffered window: drawing into GL_BACK,
# GL_FRONT and GL_FRONT_AND_BACK; the captured frame is the back buffer just before the
# second swap, so it shows what went to GL_BACK or GL_FRONT_AND_BACK in frame 2, not what
# went to GL_FRONT.  (Not calibrated: Mesa 22's softpipe cannot draw to a front buffer
# on Xvfb.)
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

frame = [0]


def display():
    frame[0] += 1
    glDrawBuffer(GL_BACK)
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1, 0.3, 0.2)
    glRectf(4, 4, 40, 60)                    # back only
    glDrawBuffer(GL_FRONT)
    glColor3f(0.2, 1, 0.3)
    glRectf(44, 4, 80, 60)                   # front only: not in the captured back buffer
    glDrawBuffer(GL_FRONT_AND_BACK)
    glColor3f(0.3, 0.5, 1)
    glRectf(84, 4, 120, 30 + 14 * frame[0])  # both
    glDrawBuffer(GL_BACK)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 64)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(128, 64)
glutCreateWindow(b"core_draw_buffer")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
