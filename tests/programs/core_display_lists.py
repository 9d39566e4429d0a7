# core_display_lists: display lists calling display lists (with their own matrix pushes),
# GL_COMPILE (nothing drawn while compiling) and GL_COMPILE_AND_EXECUTE, glCallLists with
# glListBase and byte offsets, a list redefined, and a deleted list called (a no-op).
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

lists = {}


def setup():
    base = glGenLists(6)
    lists.update(petal=base, flower=base + 1, row=base + 2, red=base + 3, green=base + 4,
                 gone=base + 5)
    glNewList(lists["petal"], GL_COMPILE)
    glBegin(GL_TRIANGLES)
    glVertex2f(0, 0); glVertex2f(14, -4); glVertex2f(14, 4)
    glEnd()
    glEndList()
    glNewList(lists["flower"], GL_COMPILE)          # nests: calls "petal" six times
    for i in range(6):
        glPushMatrix()
        glRotatef(60 * i, 0, 0, 1)
        glCallList(lists["petal"])
        glPopMatrix()
    glEndList()
    glNewList(lists["row"], GL_COMPILE)             # nests two deep
    for i in range(3):
        glCallList(lists["flower"])
        glTranslatef(36, 0, 0)
    glEndList()
    glNewList(lists["red"], GL_COMPILE)
    glColor3f(1, 0.2, 0.2)
    glEndList()
    glNewList(lists["red"], GL_COMPILE)             # redefined: now orange
    glColor3f(1, 0.6, 0.1)
    glEndList()
    glNewList(lists["green"], GL_COMPILE)
    glColor3f(0.2, 1, 0.3)
    glEndList()
    glNewList(lists["gone"], GL_COMPILE)
    glColor3f(1, 1, 1)
    glEndList()
    glDeleteLists(lists["gone"], 1)


def display():
    glClearColor(0.1, 0.1, 0.15, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glCallList(lists["red"])
    glTranslatef(22, 100, 0)
    glCallList(lists["row"])                        # the list's translations stay in effect
    glLoadIdentity()
    glTranslatef(22, 64, 0)
    glCallList(lists["gone"])                       # deleted: colour stays orange
    glNewList(lists["gone"], GL_COMPILE_AND_EXECUTE)
    glColor3f(0.3, 0.5, 1)
    glCallList(lists["flower"])
    glEndList()
    glTranslatef(36, 0, 0)
    glCallList(lists["gone"])
    glLoadIdentity()
    glTranslatef(22, 28, 0)
    glListBase(lists["red"])
    glCallLists(np.array([1, 0, 1], np.uint8))      # green, red(orange), green ... offsets
    glListBase(0)
    glCallList(lists["flower"])
    glNewList(lists["petal"] + 100, GL_COMPILE)      # compiled only: draws nothing now
    glColor3f(1, 1, 1)
    glRectf(0, 0, 200, 200)
    glEndList()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 128, 0, 128)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(128, 128)
glutCreateWindow(b"core_display_lists")
setup()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
