# light_separate_specular_texture: a lit, textured (GL_MODULATE) checkerboard sphere:
# left with GL_SINGLE_COLOR, where the texture darkens the highlight, right with
# GL_SEPARATE_SPECULAR_COLOR, where the specular colour is added after texturing.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def checker():
    rows = []
    for y in range(16):
        for x in range(16):
            dark = (x // 4 + y // 4) % 2
            rows += [60, 90, 200] if dark else [230, 200, 120]
    return bytes(rows)


def display():
    glClearColor(0.1, 0.1, 0.1, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, [1, 1, 2, 0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1, 1, 1, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 20)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker())
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)
    quadric = gluNewQuadric()
    gluQuadricTexture(quadric, GL_TRUE)
    for x, control in ((-1.2, GL_SINGLE_COLOR), (1.2, GL_SEPARATE_SPECULAR_COLOR)):
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, control)
        glPushMatrix()
        glTranslatef(x, 0, -5)
        glRotatef(-70, 1, 0, 0)
        gluSphere(quadric, 1.0, 32, 20)
        glPopMatrix()
    gluDeleteQuadric(quadric)
    glDisable(GL_TEXTURE_2D)
    glDeleteTextures([tex])
    glDisable(GL_LIGHTING)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, w / float(h), 1, 20)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(192, 96)
glutCreateWindow(b"light_separate_specular_texture")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
