# frag_test_order: the per-fragment operations run in the order scissor, alpha test,
# stencil test, depth test, blending, logic op, colour mask.  A fragment discarded by the
# alpha test leaves the stencil alone (left); one failing the depth test runs the zfail
# stencil op (middle); the scissor box limits the stencil update too (right).  The stencil
# values are then painted.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def quad(x0, y0, x1, y1, z=0.0, alpha_left=1.0, alpha_right=1.0):
    glBegin(GL_QUADS)
    glColor4f(1, 1, 1, alpha_left); glVertex3f(x0, y0, z)
    glColor4f(1, 1, 1, alpha_right); glVertex3f(x1, y0, z)
    glColor4f(1, 1, 1, alpha_right); glVertex3f(x1, y1, z)
    glColor4f(1, 1, 1, alpha_left); glVertex3f(x0, y1, z)
    glEnd()


def display():
    glClearColor(0, 0, 0, 1)
    glClearStencil(0)
    glClearDepth(1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glEnable(GL_STENCIL_TEST)
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)
    # left: alpha ramp, alpha test > 0.5, stencil REPLACE 1 on every passing fragment
    glEnable(GL_ALPHA_TEST)
    glAlphaFunc(GL_GREATER, 0.5)
    glStencilFunc(GL_ALWAYS, 1, 0xFF)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    quad(4, 4, 60, 92, alpha_left=0.0, alpha_right=1.0)
    glDisable(GL_ALPHA_TEST)
    # middle: a near quad fills depth, then a far one: zfail -> 2, zpass -> 3
    glEnable(GL_DEPTH_TEST)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    quad(68, 30, 124, 92, z=0.5)
    glStencilFunc(GL_ALWAYS, 2, 0xFF)
    glStencilOp(GL_KEEP, GL_REPLACE, GL_KEEP)
    quad(68, 4, 124, 60, z=-0.5)
    glStencilFunc(GL_ALWAYS, 3, 0xFF)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    quad(96, 4, 124, 92, z=0.0)            # fails where the near quad is, passes below it
    glDisable(GL_DEPTH_TEST)
    # right: a scissored quad writes stencil 4 only inside the scissor box
    glEnable(GL_SCISSOR_TEST)
    glScissor(140, 20, 30, 60)
    glStencilFunc(GL_ALWAYS, 4, 0xFF)
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE)
    quad(132, 4, 188, 92)
    glDisable(GL_SCISSOR_TEST)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE)
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    for value, colour in ((1, (1, 0.3, 0.2)), (2, (0.2, 1, 0.3)), (3, (0.3, 0.5, 1)),
                          (4, (1, 1, 0.2))):
        glStencilFunc(GL_EQUAL, value, 0xFF)
        glColor3f(*colour)
        glRectf(0, 0, 192, 96)
    glDisable(GL_STENCIL_TEST)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 192, 0, 96, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(192, 96)
glutCreateWindow(b"frag_test_order")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
