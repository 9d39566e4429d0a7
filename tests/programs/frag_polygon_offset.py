# frag_polygon_offset: hidden-line drawing: filled polygons pushed back with
# glPolygonOffset(1, 1) (GL_POLYGON_OFFSET_FILL), then their outlines drawn on top with
# the depth test; without the offset (left) the coplanar outlines are partly hidden.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def scene():
    glPushMatrix()
    glRotatef(35, 1, 0, 0)
    glRotatef(40, 0, 1, 0)
    glutSolidCube(1.4)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0, 0, 0.2)
    glRotatef(70, 1, 0.3, 0)
    glutSolidTorus(0.2, 0.9, 8, 16)
    glPopMatrix()


def display():
    glClearColor(1, 1, 1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    for i, offset in enumerate((False, True)):
        glLoadIdentity()
        glTranslatef(-1.3 + 2.6 * i, 0, -6)
        if offset:
            glEnable(GL_POLYGON_OFFSET_FILL)
            glPolygonOffset(1.0, 1.0)
        glColor3f(0.85, 0.9, 1.0)
        scene()
        glDisable(GL_POLYGON_OFFSET_FILL)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
        glColor3f(0, 0, 0.4)
        scene()
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 96)
glutCreateWindow(b"frag_polygon_offset")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
