# core_glut_stroke_text: glutStrokeCharacter draws line-segment glyphs in model
# coordinates (GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN, about 120 units high), each
# advancing by a translation; scaled, rotated and with wide lines.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def stroke(font, string):
    for ch in string:
        glutStrokeCharacter(font, ord(ch))


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glLineWidth(2)
    glColor3f(1, 0.9, 0.3)
    glPushMatrix()
    glTranslatef(6, 90, 0)
    glScalef(0.22, 0.22, 1)
    stroke(GLUT_STROKE_ROMAN, "Stroke 42")
    glPopMatrix()
    glColor3f(0.3, 0.9, 1)
    glPushMatrix()
    glTranslatef(6, 50, 0)
    glScalef(0.16, 0.16, 1)
    stroke(GLUT_STROKE_MONO_ROMAN, "Mono: ij")
    glPopMatrix()
    glColor3f(1, 0.4, 0.8)
    glPushMatrix()
    glTranslatef(150, 10, 0)
    glRotatef(20, 0, 0, 1)
    glScalef(0.25, 0.25, 1)
    stroke(GLUT_STROKE_ROMAN, "GL")
    glPopMatrix()
    glLineWidth(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 128)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 128)
glutCreateWindow(b"core_glut_stroke_text")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
