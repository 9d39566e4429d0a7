# reference: frames=4
# core_idle_animation: an idle callback advances the animation from the (fake) clock:
# between frames the clock moves 1/30 s and idle() runs, so in the fourth frame the bar
# has turned 3 x 1/30 s x 900 degrees/s = 90 degrees, GLUT_ELAPSED_TIME reads 100 ms (the
# green bar) and idle() has run three times (the blue marks).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys
import time

state = {"angle": 0.0, "start": time.time(), "idle_calls": 0}


def idle():
    state["idle_calls"] += 1
    state["angle"] = (time.time() - state["start"]) * 900.0
    glutPostRedisplay()


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glPushMatrix()
    glTranslatef(48, 48, 0)
    glRotatef(state["angle"], 0, 0, 1)
    glColor3f(1, 0.6, 0.2)
    glRectf(-30, -6, 30, 6)
    glPopMatrix()
    elapsed_ms = glutGet(GLUT_ELAPSED_TIME)
    glColor3f(0.3, 1, 0.4)
    glRectf(100, 4, 100 + elapsed_ms / 5.0, 14)         # 100 ms -> 20 px
    glColor3f(0.4, 0.6, 1)
    for i in range(state["idle_calls"]):
        glRectf(100 + 8 * i, 20, 105 + 8 * i, 30)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 160, 0, 96)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(160, 96)
glutCreateWindow(b"core_idle_animation")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
