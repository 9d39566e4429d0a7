# reference: text
# text_matrices: the current matrices (glGetFloatv / glGetDoublev of GL_MODELVIEW_MATRIX,
# GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX, column-major) after glOrtho, glFrustum,
# gluOrtho2D, gluPerspective, gluLookAt, glTranslate / glRotate / glScale in sequence,
# glLoadMatrix / glMultMatrix, glLoadTransposeMatrixf / glMultTransposeMatrixf, and
# push / pop.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys


def show(label, pname, getter=glGetFloatv):
    values = np.asarray(getter(pname), dtype=np.float64).ravel()
    print(label)
    for row in range(4):
        print("   ", " ".join("%10.4f" % (round(values[row + 4 * col], 4) + 0.0) for col in range(4)))


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"text_matrices")

glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glOrtho(-2, 3, -1, 4, 0.5, 10)
show("glOrtho(-2, 3, -1, 4, 0.5, 10)", GL_PROJECTION_MATRIX)
glLoadIdentity()
glFrustum(-1, 2, -0.5, 1, 1, 20)
show("glFrustum(-1, 2, -0.5, 1, 1, 20)", GL_PROJECTION_MATRIX, glGetDoublev)
glLoadIdentity()
gluOrtho2D(0, 640, 0, 480)
show("gluOrtho2D(0, 640, 0, 480)", GL_PROJECTION_MATRIX)
glLoadIdentity()
gluPerspective(60, 1.5, 0.1, 100)
show("gluPerspective(60, 1.5, 0.1, 100)", GL_PROJECTION_MATRIX)
glPushMatrix()
glScalef(2, 2, 2)
glPopMatrix()
show("after glPushMatrix / glScalef / glPopMatrix", GL_PROJECTION_MATRIX)

glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
gluLookAt(3, 4, 5, 0, 1, 0, 0, 1, 0)
show("gluLookAt(3, 4, 5, 0, 1, 0, 0, 1, 0)", GL_MODELVIEW_MATRIX)
glLoadIdentity()
glTranslatef(1, 2, 3)
glRotatef(90, 0, 0, 1)
glScalef(2, 3, 4)
show("glTranslatef(1,2,3) glRotatef(90,0,0,1) glScalef(2,3,4)", GL_MODELVIEW_MATRIX)
glLoadIdentity()
glRotatef(45, 1, 1, 0)
show("glRotatef(45, 1, 1, 0) (axis normalized)", GL_MODELVIEW_MATRIX, glGetDoublev)
glRotated(-30, 0, 2, 0)
show("then glRotated(-30, 0, 2, 0)", GL_MODELVIEW_MATRIX)
m = [1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0, 10, 11, 12, 1]
glLoadMatrixf(m)
show("glLoadMatrixf(1..12 column-major)", GL_MODELVIEW_MATRIX)
glMultMatrixd([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 1, 1, 1])
show("then glMultMatrixd(translate 1,1,1)", GL_MODELVIEW_MATRIX)
glLoadTransposeMatrixf(m)
show("glLoadTransposeMatrixf(same list)", GL_MODELVIEW_MATRIX)
glMultTransposeMatrixf([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1])
show("then glMultTransposeMatrixf(scale 2)", GL_MODELVIEW_MATRIX)
show("GL_TRANSPOSE_MODELVIEW_MATRIX", GL_TRANSPOSE_MODELVIEW_MATRIX)
glLoadIdentity()
for i in range(3):
    glPushMatrix()
    glTranslatef(i + 1, 0, 0)
print("GL_MODELVIEW_STACK_DEPTH", int(np.asarray(glGetIntegerv(GL_MODELVIEW_STACK_DEPTH)).ravel()[0]))
show("three nested pushes, last translate (3,0,0)", GL_MODELVIEW_MATRIX)
glPopMatrix()
show("after one pop", GL_MODELVIEW_MATRIX)
glPopMatrix()
glPopMatrix()
glMatrixMode(GL_TEXTURE)
glTranslatef(0.5, 0.25, 0)
glScalef(2, 1, 1)
show("GL_TEXTURE_MATRIX after glTranslatef / glScalef", GL_TEXTURE_MATRIX)
glLoadIdentity()
glMatrixMode(GL_MODELVIEW)
print("glGetError", int(glGetError()))
