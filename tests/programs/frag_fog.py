# frag_fog: fog on a receding floor and a row of posts, in three bands: GL_LINEAR (start
# 2, end 14), GL_EXP (density 0.15) and GL_EXP2 (density 0.12), towards a bluish fog
# colour; the fog distance is the eye-space depth.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def floor_and_posts(x0):
    for i in range(12):
        z0, z1 = -1.0 - 1.5 * i, -2.5 - 1.5 * i
        glColor3f(1, 0.8, 0.3) if i % 2 == 0 else glColor3f(0.9, 0.3, 0.2)
        glBegin(GL_QUADS)
        glVertex3f(x0, -1, z0); glVertex3f(x0 + 1.9, -1, z0)
        glVertex3f(x0 + 1.9, -1, z1); glVertex3f(x0, -1, z1)
        glEnd()
        glColor3f(0.2, 1, 0.4)
        glBegin(GL_QUADS)
        glVertex3f(x0 + 0.8, -1, z0); glVertex3f(x0 + 1.1, -1, z0)
        glVertex3f(x0 + 1.1, 0.6, z0); glVertex3f(x0 + 0.8, 0.6, z0)
        glEnd()


def display():
    glClearColor(0.5, 0.6, 0.8, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_FOG)
    glFogfv(GL_FOG_COLOR, [0.5, 0.6, 0.8, 1])
    glLoadIdentity()
    glFogi(GL_FOG_MODE, GL_LINEAR)
    glFogf(GL_FOG_START, 2.0)
    glFogf(GL_FOG_END, 14.0)
    floor_and_posts(-3.0)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogf(GL_FOG_DENSITY, 0.15)
    floor_and_posts(-1.0)
    glFogi(GL_FOG_MODE, GL_EXP2)
    glFogf(GL_FOG_DENSITY, 0.12)
    floor_and_posts(1.0)
    glDisable(GL_FOG)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50, w / float(h), 0.5, 40)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 128)
glutCreateWindow(b"frag_fog")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
