# reference: frames=1 size=200x150
"""Aufgabe 5.5 (Spotlight): a spotlight over a coarse and a finely subdivided triangle.

Two triangles lie flat in a bounding square and slide back and forth under a spotlight
that shines down from above.  The cone (GL_SPOT_CUTOFF) is smaller than a triangle and
the light falls off towards the rim (GL_SPOT_EXPONENT, GL_LINEAR_ATTENUATION).  The far
(orange) triangle is one triangle, the near (blue) one a triangle cut into 256 pieces.
GL lights the vertices and interpolates the colours (Gouraud shading), so the spot shows
on the fine triangle as a disc, while the coarse one stays dark as long as none of its
three corners is inside the cone -- and lights up all over when one is.

On softgl, the key p switches to per-fragment Phong shading (a softgl extension), which
shows the spot on the coarse triangle too.

    python -m softgl run examples/aufgabe_5_5_spotlight.py --frames 120 --output spot%03d.png
    keys: space pauses, p Phong shading (softgl), + / - widen / narrow the cone, q quits
"""
import math
import sys
import time

import OpenGL.GL as GL_MODULE
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

HALF = 3.0                    # the bounding square is [-HALF, HALF]^2 in the plane y = 0
COARSE = [(-1.3, -0.1), (1.3, -0.1), (0.0, -2.5)]      # (x, z) corners, seen from above CCW
FINE = [(-1.3, 0.1), (0.0, 2.5), (1.3, 0.1)]
state = {"start": time.time(), "paused_at": None, "cutoff": 22.0, "phong": False}


def subdivide(a, b, c, depth):
    """The triangle abc cut into 4^depth triangles (midpoint subdivision)."""
    if depth == 0:
        return [(a, b, c)]
    ab = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
    bc = ((b[0] + c[0]) / 2, (b[1] + c[1]) / 2)
    ca = ((c[0] + a[0]) / 2, (c[1] + a[1]) / 2)
    out = []
    for t in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)):
        out.extend(subdivide(*t, depth - 1))
    return out


FINE_TRIANGLES = subdivide(*FINE, 4)


def offset():
    """Where the triangles are: they slide along x, 2.4 units each way, in 6 seconds."""
    now = state["paused_at"] if state["paused_at"] is not None else time.time()
    return 1.1 * math.sin((now - state["start"]) * 2.0 * math.pi / 6.0)


def triangles(tris):
    glBegin(GL_TRIANGLES)
    glNormal3f(0.0, 1.0, 0.0)
    for tri in tris:
        for x, z in tri:
            glVertex3f(x, 0.0, z)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 6.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    # the spotlight hangs 3 units above the centre of the square and points down
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 3.0, 0.0, 1.0])
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, [0.0, -1.0, 0.0])
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, state["cutoff"])
    # the bounding square, unlit
    glDisable(GL_LIGHTING)
    glColor3f(0.8, 0.8, 0.8)
    glBegin(GL_LINE_LOOP)
    for x, z in ((-HALF, -HALF), (HALF, -HALF), (HALF, HALF), (-HALF, HALF)):
        glVertex3f(x, 0.0, z)
    glEnd()
    glEnable(GL_LIGHTING)
    glPushMatrix()
    glTranslatef(offset(), 0.0, 0.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.9, 0.5, 0.3, 1.0])
    triangles([COARSE])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.3, 0.6, 0.9, 1.0])
    triangles(FINE_TRIANGLES)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(max(h, 1)), 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b" ":
        if state["paused_at"] is None:
            state["paused_at"] = time.time()
        else:
            state["start"] += time.time() - state["paused_at"]
            state["paused_at"] = None
    elif key == b"+":
        state["cutoff"] = min(90.0, state["cutoff"] + 2.0)
    elif key == b"-":
        state["cutoff"] = max(2.0, state["cutoff"] - 2.0)
    elif key == b"p" and GL_MODULE.__name__.startswith("softgl"):
        import softgl
        state["phong"] = not state["phong"]
        softgl.set_phong_shading(state["phong"])
        print("Phong shading", "on" if state["phong"] else "off")
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(0.05, 0.05, 0.08, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glShadeModel(GL_SMOOTH)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.12, 0.12, 0.12, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 1.0, 0.9, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0)
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.6)
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.15)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.4, 0.4, 0.4, 1.0])


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"Aufgabe 5.5: Spotlight")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
