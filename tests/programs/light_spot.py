# light_spot: spotlights on a finely tessellated wall: cutoff 20 and 40 degrees with
# exponents 0, 8 and 40, and a spot pointing away (nothing lit); the spot direction is
# transformed by the modelview matrix at glLightfv time.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def wall(x0, y0, size=2.0, steps=16):
    glNormal3f(0, 0, 1)
    for i in range(steps):
        y_a, y_b = y0 + size * i / steps, y0 + size * (i + 1) / steps
        glBegin(GL_QUAD_STRIP)
        for j in range(steps + 1):
            x = x0 + size * j / steps
            glVertex3f(x, y_b, 0)
            glVertex3f(x, y_a, 0)
        glEnd()


def display():
    glClearColor(0.05, 0.05, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [1, 0.9, 0.6, 1])
    glLoadIdentity()
    glTranslatef(0, 0, -6)
    cells = [(20, 0), (20, 8), (20, 40), (40, 0), (40, 8), (40, 40)]
    for i, (cutoff, exponent) in enumerate(cells):
        x0, y0 = -3.3 + 2.2 * (i % 3), 0.1 - 2.2 * (i // 3)
        glLightfv(GL_LIGHT0, GL_POSITION, [x0 + 1.0, y0 + 1.0, 2.5, 1.0])
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0.15, 0.1, -1.0])
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff)
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent)
        wall(x0, y0)
    glDisable(GL_LIGHTING)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 128)
glutCreateWindow(b"light_spot")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
