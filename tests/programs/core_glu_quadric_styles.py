# core_glu_quadric_styles: GLU quadrics (sphere, cylinder, disk, partial disk) unlit in
# the draw styles GLU_FILL (smooth colour from the current colour), GLU_LINE, GLU_POINT and
# GLU_SILHOUETTE, with gluQuadricOrientation(GLU_INSIDE) culled differently.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def objects(quadric):
    return [lambda: gluSphere(quadric, 0.8, 12, 8),
            lambda: gluCylinder(quadric, 0.7, 0.3, 1.2, 10, 3),
            lambda: gluDisk(quadric, 0.3, 0.8, 12, 2),
            lambda: gluPartialDisk(quadric, 0.2, 0.8, 10, 2, 30, 240)]


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    quadric = gluNewQuadric()
    glPointSize(2)
    for row, style in enumerate((GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE)):
        gluQuadricDrawStyle(quadric, style)
        for col, draw in enumerate(objects(quadric)):
            glColor3f(0.3 + 0.2 * col, 1 - 0.2 * row, 0.4 + 0.15 * row)
            glPushMatrix()
            glTranslatef(-3 + 2 * col, 3 - 2 * row, -10)
            glRotatef(-60 if col == 1 else 20, 1, 0, 0)
            draw()
            glPopMatrix()
    gluQuadricDrawStyle(quadric, GLU_FILL)
    gluQuadricOrientation(quadric, GLU_INSIDE)      # inside faces: culled from outside
    glEnable(GL_CULL_FACE)
    glColor3f(1, 1, 1)
    glPushMatrix()
    glTranslatef(3, 3, -10)
    gluDisk(quadric, 0.0, 0.5, 8, 1)                # wound clockwise now: culled
    glPopMatrix()
    glDisable(GL_CULL_FACE)
    gluDeleteQuadric(quadric)
    glPointSize(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / float(h), 1, 30)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(160, 160)
glutCreateWindow(b"core_glu_quadric_styles")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
