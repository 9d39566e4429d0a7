"""Stereo buffering (§4.1, passive stereo §4.1.1): one scene for each eye, in BACK_LEFT and
BACK_RIGHT of a GLUT_STEREO window.

Each eye looks at the scene from its own position (half the eye distance to the side)
through an asymmetric frustum that keeps the zero-parallax plane in common, so the views
overlap at the distance of the ring.  Headless, softgl writes each frame as a left/right
pair, or as a red/cyan anaglyph for glasses:

    python -m softgl run examples/stereo_pair.py --output pair.png        # pair-left/right.png
    python -m softgl run examples/stereo_pair.py --stereo anaglyph --output anaglyph.png
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

EYE_DISTANCE = 0.25
FOCUS = 6.0                 # distance of the zero-parallax plane
NEAR, FAR = 1.0, 20.0


def eye_frustum(eye, width, height):
    """Projection and view of one eye (-1 left, +1 right), off-axis (parallel cameras)."""
    aspect = width / float(height)
    top = NEAR * math.tan(math.radians(20.0))
    shift = 0.5 * EYE_DISTANCE * eye * NEAR / FOCUS
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-aspect * top - shift, aspect * top - shift, -top, top, NEAR, FAR)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-0.5 * EYE_DISTANCE * eye, 0.0, -FOCUS)


def scene():
    glRotatef(25, 1, 0, 0)
    glColor3f(0.9, 0.8, 0.2)
    glutSolidTorus(0.35, 1.4, 24, 48)
    glColor3f(0.3, 0.6, 1.0)
    for i in range(8):
        glPushMatrix()
        a = 2 * math.pi * i / 8
        glTranslatef(2.6 * math.cos(a), 0.0, 2.6 * math.sin(a))
        glutSolidCube(0.5)
        glPopMatrix()


def display():
    width, height = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    for buffer, eye in ((GL_BACK_LEFT, -1), (GL_BACK_RIGHT, 1)):
        glDrawBuffer(buffer)
        glClearColor(0.1, 0.1, 0.12, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        eye_frustum(eye, width, height)
        scene()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STEREO)
glutInitWindowSize(240, 160)
glutCreateWindow(b"stereo pair")
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glEnable(GL_COLOR_MATERIAL)
glutDisplayFunc(display)
glutMainLoop()
