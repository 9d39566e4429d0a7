# reference: frames=5
# core_timer_animation: glutTimerFunc callbacks (20 ms, re-armed from inside the callback)
# fire between frames on the fake clock, one due timer per frame here; a 1000 ms timer
# never fires within five frames.  Each firing adds a dot; the value argument is passed on.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

fired = []


def tick(value):
    fired.append(value)
    glutTimerFunc(20, tick, value + 1)


def late(value):
    fired.append(100)


def display():
    glClearColor(0.05, 0.05, 0.05, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    for i, value in enumerate(fired):
        glColor3f(1, 0.2 * value, 0.2) if value < 100 else glColor3f(1, 1, 1)
        glRectf(6 + 14 * i, 10, 16 + 14 * i, 20 + 6 * value if value < 100 else 60)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 96, 0, 64)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(96, 64)
glutCreateWindow(b"core_timer_animation")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutTimerFunc(20, tick, 1)
glutTimerFunc(1000, late, 0)
glutMainLoop()
