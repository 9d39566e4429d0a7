# core_huge_nan: coordinates that are huge, infinite or NaN must neither crash nor hang,
# nor disturb what follows.  Lines reaching +-1e9 and triangles reaching 1e30 are clipped
# like any other (Mesa 22 drops lines beyond about 1e10, so they are not asked for);
# primitives with inf or NaN vertices are dropped; a normal triangle is drawn after them.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

INF = float("inf")
NAN = float("nan")


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glLineWidth(3)
    glBegin(GL_LINES)
    glColor3f(1, 1, 0); glVertex2f(-1e9, 100.5); glVertex2f(1e9, 100.5)       # horizontal
    glColor3f(0, 1, 1); glVertex2f(20.5, -1e9); glVertex2f(20.5, 1e9)         # vertical
    glColor3f(1, 0, 1); glVertex2f(NAN, 10); glVertex2f(120, 120)
    glColor3f(1, 0, 1); glVertex2f(INF, 10); glVertex2f(120, 120)
    glEnd()
    glBegin(GL_TRIANGLES)
    glColor3f(0.2, 0.8, 0.3)
    glVertex2f(40, 40); glVertex2f(1e30, 40); glVertex2f(40, 80)                # huge
    glColor3f(1, 0, 0)
    glVertex2f(NAN, NAN); glVertex2f(120, 10); glVertex2f(120, 60)              # NaN
    glVertex2f(-INF, 0); glVertex2f(10, 120); glVertex2f(30, 120)               # -inf
    glVertex3f(60, 10, NAN); glVertex3f(90, 10, 0); glVertex3f(90, 30, 0)       # NaN depth
    glEnd()
    glPointSize(5)
    glBegin(GL_POINTS)
    glColor3f(1, 1, 1)
    glVertex2f(NAN, 50); glVertex2f(1e30, 1e30); glVertex4f(10, 10, 0, 0)
    glEnd()
    glPointSize(1)
    glLineWidth(1)
    # and now an ordinary triangle: the state must be intact
    glBegin(GL_TRIANGLES)
    glColor3f(0.3, 0.4, 1); glVertex2f(70, 50); glVertex2f(124, 60); glVertex2f(90, 95)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 128, 0, 128, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_huge_nan")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
