# core_cull_face: every combination of glCullFace (BACK, FRONT, FRONT_AND_BACK) and
# glFrontFace (CCW, CW); each cell draws a counter-clockwise red quad (left) and a
# clockwise green quad (right).  The last two columns (culling GL_BACK) show a CCW quad in
# perspective turned by 30 and by 150 degrees about the y axis: the second shows its back.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def quads(x0, y0):
    glBegin(GL_QUADS)
    glColor3f(1, 0.2, 0.2)                     # counter-clockwise
    for x, y in ((4, 6), (28, 6), (28, 58), (4, 58)):
        glVertex2f(x0 + x + 0.3, y0 + y + 0.2)
    glColor3f(0.2, 1, 0.3)                     # clockwise
    for x, y in ((36, 6), (36, 58), (60, 58), (60, 6)):
        glVertex2f(x0 + x + 0.3, y0 + y + 0.2)
    glEnd()


def rotated_quad(x0, y0, angle):
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1.5, 10)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glTranslatef(0, 0, -3)
    glRotatef(angle, 0, 1, 0)
    glBegin(GL_QUADS)
    glColor3f(0.3, 0.5, 1)
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1)
    glEnd()
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)


def display():
    glClearColor(0.2, 0.2, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_CULL_FACE)
    for row, front in enumerate((GL_CCW, GL_CW)):
        glFrontFace(front)
        for col, cull in enumerate((GL_BACK, GL_FRONT, GL_FRONT_AND_BACK)):
            glCullFace(cull)
            quads(col * 64, 64 - row * 64)
        glCullFace(GL_BACK)
        for col, angle in ((3, 30), (4, 150)):
            glViewport(col * 48, 48 - row * 48, 48, 48)
            rotated_quad(0, 0, angle)
        glViewport(0, 0, 240, 96)
    glDisable(GL_CULL_FACE)
    glFrontFace(GL_CCW)
    glCullFace(GL_BACK)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 320, 0, 128)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(240, 96)
glutCreateWindow(b"core_cull_face")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
