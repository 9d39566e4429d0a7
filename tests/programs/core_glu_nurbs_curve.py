# core_glu_nurbs_curve: gluNurbsCurve draws a cubic B-spline (uniform and clamped knots)
# and a rational quadratic NURBS circle arc as line strips, sampled in fixed parameter
# steps (GLU_SAMPLING_METHOD = GLU_DOMAIN_DISTANCE), with the control polygons for reference.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import math
import sys

CONTROL = [(10, 10, 0), (40, 90, 0), (80, 10, 0), (120, 90, 0), (150, 20, 0), (180, 80, 0)]


def display():
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.35, 0.35, 0.35)
    glBegin(GL_LINE_STRIP)
    for point in CONTROL:
        glVertex3f(*point)
    glEnd()
    nurb = gluNewNurbsRenderer()
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE)
    gluNurbsProperty(nurb, GLU_U_STEP, 40)
    glLineWidth(2)
    glColor3f(1, 0.8, 0.2)                           # clamped: starts and ends on the polygon
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, [0, 0, 0, 0, 1, 2, 3, 3, 3, 3], CONTROL, GL_MAP1_VERTEX_3)
    gluEndCurve(nurb)
    glColor3f(0.3, 0.8, 1)                           # uniform knots: shorter, inside
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], CONTROL, GL_MAP1_VERTEX_3)
    gluEndCurve(nurb)
    w = math.sqrt(0.5)                               # a quarter circle, radius 50, homogeneous
    arc = [(250, 10, 0, 1), (250 * w, 60 * w, 0, w), (200, 60, 0, 1)]
    glColor3f(1, 0.4, 0.8)
    gluBeginCurve(nurb)
    gluNurbsCurve(nurb, [0, 0, 0, 1, 1, 1], arc, GL_MAP1_VERTEX_4)
    gluEndCurve(nurb)
    gluDeleteNurbsRenderer(nurb)
    glLineWidth(1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 256, 0, 100)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(256, 100)
glutCreateWindow(b"core_glu_nurbs_curve")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
