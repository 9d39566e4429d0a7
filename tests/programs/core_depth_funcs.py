# core_depth_funcs: the eight depth functions.  Each cell first draws a grey quad at depth
# 0.5 (GL_LESS), then, with the cell's function, a coloured quad whose depth runs from
# near (left) to far (right) in the top half and a quad at exactly the grey quad's depth in
# the bottom half.  Order: NEVER LESS EQUAL LEQUAL / GREATER NOTEQUAL GEQUAL ALWAYS.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

FUNCS = [GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS]


def display():
    glClearColor(0.1, 0.1, 0.3, 1)
    glClearDepth(1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    for i, func in enumerate(FUNCS):
        x0, y0 = (i % 4) * 64, 64 - (i // 4) * 64
        glDepthFunc(GL_LESS)
        glColor3f(0.5, 0.5, 0.5)
        glBegin(GL_QUADS)
        glVertex3f(x0 + 4, y0 + 4, 0); glVertex3f(x0 + 60, y0 + 4, 0)
        glVertex3f(x0 + 60, y0 + 60, 0); glVertex3f(x0 + 4, y0 + 60, 0)
        glEnd()
        glDepthFunc(func)
        glBegin(GL_QUADS)
        glColor3f(1, 0.3, 0.1)                       # slanted: z (eye) -0.8 .. +0.8
        glVertex3f(x0 + 8, y0 + 34, 0.8); glVertex3f(x0 + 56, y0 + 34, -0.8)
        glVertex3f(x0 + 56, y0 + 56, -0.8); glVertex3f(x0 + 8, y0 + 56, 0.8)
        glColor3f(0.1, 0.9, 0.4)                     # same depth as the grey quad
        glVertex3f(x0 + 8, y0 + 8, 0); glVertex3f(x0 + 56, y0 + 8, 0)
        glVertex3f(x0 + 56, y0 + 30, 0); glVertex3f(x0 + 8, y0 + 30, 0)
        glEnd()
    glDepthFunc(GL_LESS)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 256, 0, 128, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(256, 128)
glutCreateWindow(b"core_depth_funcs")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
