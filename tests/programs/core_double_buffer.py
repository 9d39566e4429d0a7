# reference: frames=3
# core_double_buffer: a double-buffered program: each frame clears and draws into the back
# buffer and calls glutSwapBuffers; the captured frame is the back buffer of the third
# frame just before its swap.  The frame counter advances in display(), so the image shows
# three bars (one per frame drawn so far) and the frame's own marker.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

frame = [0]


def display():
    frame[0] += 1
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    for i in range(frame[0]):
        glColor3f(1, 0.3 + 0.3 * i, 0.2)
        glRectf(8 + 20 * i, 8, 24 + 20 * i, 56)
    glColor3f(0.3, 0.6, 1)
    glRectf(80, 8 + 14 * frame[0], 120, 18 + 14 * frame[0])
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
glutCreateWindow(b"core_double_buffer")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
