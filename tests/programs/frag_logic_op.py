# frag_logic_op: glLogicOp with GL_COLOR_LOGIC_OP replaces blending by bitwise operations
# between the incoming colour and a colour ramp already in the framebuffer: CLEAR, AND,
# COPY, XOR, OR, NOR, EQUIV, INVERT, COPY_INVERTED, NAND, SET, AND_REVERSE.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys

OPS = [GL_CLEAR, GL_AND, GL_COPY, GL_XOR, GL_OR, GL_NOR, GL_EQUIV, GL_INVERT,
       GL_COPY_INVERTED, GL_NAND, GL_SET, GL_AND_REVERSE]


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_QUADS)                  # colours affine in x and y
    glColor3f(0, 0.1, 1); glVertex2f(0, 0)
    glColor3f(1, 0.1, 0.2); glVertex2f(192, 0)
    glColor3f(1, 1, 0.2); glVertex2f(192, 96)
    glColor3f(0, 1, 1); glVertex2f(0, 96)
    glEnd()
    glEnable(GL_COLOR_LOGIC_OP)
    glColor3ub(0xF0, 0x3C, 0xAA)
    for i, op in enumerate(OPS):
        glLogicOp(op)
        x, y = 4 + 31 * (i % 6), 52 - 46 * (i // 6)
        glRectf(x, y, x + 27, y + 40)
    glLogicOp(GL_COPY)
    glDisable(GL_COLOR_LOGIC_OP)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 192, 0, 96)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(192, 96)
glutCreateWindow(b"frag_logic_op")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
