# reference: frames=1 size=256x128
"""Aufgabe 4.4 (Hidden Lines): a rotating wire-frame torus with its hidden lines removed by
the z-buffer, done both ways of §4.2.4 and §4.3.

A wire frame drawn with the depth test alone hides almost nothing: lines only hide lines
where they cross.  For a hidden-line picture the faces are drawn as well, filled in the
background colour, so that they cover the lines behind them.  Lines and faces then have
(nearly) the same depth along every edge, and which of the two wins the depth test changes
from pixel to pixel: the outlines come out broken (stitching).  The two cures:

* left, polygon offset: the outlines first, then the filled faces in the background colour
  pushed back by glPolygonOffset(1, 1) (GL_POLYGON_OFFSET_FILL, o = m * factor + r * units).
  Fast: two passes over the object.
* right, stencil buffer: face by face, the outline is drawn with glStencilOp(GL_INVERT) so
  that it marks its pixels in the stencil buffer; the face is filled where the stencil is
  still 0 (glStencilFunc(GL_EQUAL, 0, 1)), i.e. everywhere except on its own outline; the
  outline is drawn once more to invert the marks back.  Exact, whatever the slope, but
  three small primitives per face.

    python -m softgl run examples/aufgabe_4_4_hidden_lines.py --frames 60 --output hl%03d.png
    keys: z / Z move closer / back (to check the result from near by), 1 plain wire frame,
          2 polygon offset, 3 stencil buffer, b both side by side, space pauses, q quits
"""
import math
import sys
import time

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

RINGS, SIDES = 18, 10               # faces around the ring and around the tube
RING_RADIUS, TUBE_RADIUS = 1.0, 0.42
BACKGROUND = (1.0, 1.0, 0.94)
FOREGROUND = (0.1, 0.15, 0.45)

state = {"mode": "both", "distance": 4.6, "start": time.time(), "paused_at": None,
         "size": (360, 180)}


def torus_faces():
    """The torus as a list of quadrilaterals (four (x, y, z) corners each)."""
    def point(i, j):
        u = 2.0 * math.pi * i / RINGS
        v = 2.0 * math.pi * j / SIDES
        r = RING_RADIUS + TUBE_RADIUS * math.cos(v)
        return (r * math.cos(u), r * math.sin(u), TUBE_RADIUS * math.sin(v))

    faces = []
    for i in range(RINGS):
        for j in range(SIDES):
            faces.append((point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)))
    return faces


FACES = torus_faces()


def draw_face(face):
    glBegin(GL_POLYGON)
    for corner in face:
        glVertex3f(*corner)
    glEnd()


def draw_object():
    for face in FACES:
        draw_face(face)


def wire_frame():
    """No hidden-line removal: the outlines of all faces."""
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glColor3f(*FOREGROUND)
    draw_object()
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)


def hidden_lines_offset():
    """§4.2.4: outlines, then the faces in the background colour, pushed away."""
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)          # outline
    glColor3f(*FOREGROUND)
    draw_object()
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)          # opaque object
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(1.0, 1.0)                          # push it away
    glColor3f(*BACKGROUND)
    draw_object()
    glDisable(GL_POLYGON_OFFSET_FILL)


def hidden_lines_stencil():
    """§4.3: per face, outline marks the stencil, the face fills the unmarked pixels."""
    glEnable(GL_STENCIL_TEST)
    glClear(GL_STENCIL_BUFFER_BIT)
    for face in FACES:
        glStencilFunc(GL_ALWAYS, 0, 1)
        glStencilOp(GL_INVERT, GL_INVERT, GL_INVERT)
        glColor3f(*FOREGROUND)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)      # outline, marked in the stencil
        draw_face(face)
        glStencilFunc(GL_EQUAL, 0, 1)
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
        glColor3f(*BACKGROUND)
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)      # inner face, not on the outline
        draw_face(face)
        glStencilFunc(GL_ALWAYS, 0, 1)
        glStencilOp(GL_INVERT, GL_INVERT, GL_INVERT)
        glColor3f(*FOREGROUND)
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)      # outline again: stencil back to 0
        draw_face(face)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glDisable(GL_STENCIL_TEST)


def angle():
    """The rotation in degrees: 30 degrees per second, from a tilted start."""
    now = state["paused_at"] if state["paused_at"] is not None else time.time()
    return 25.0 + 30.0 * (now - state["start"])


def view(x, y, w, h, method):
    glViewport(x, y, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / float(max(h, 1)), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, state["distance"], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)                    # the ring seen from above ...
    glRotatef(angle(), 0.3, 0.0, 1.0)                  # ... turning about a tilted axis
    method()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    w, h = state["size"]
    methods = {"wire": wire_frame, "offset": hidden_lines_offset,
               "stencil": hidden_lines_stencil}
    if state["mode"] == "both":
        view(0, 0, w // 2, h, hidden_lines_offset)
        view(w // 2, 0, w - w // 2, h, hidden_lines_stencil)
    else:
        view(0, 0, w, h, methods[state["mode"]])
    glutSwapBuffers()


def reshape(w, h):
    state["size"] = (w, max(h, 1))


def idle():
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"z":
        state["distance"] = max(1.6, state["distance"] - 0.3)
    elif key == b"Z":
        state["distance"] = min(15.0, state["distance"] + 0.3)
    elif key in (b"1", b"2", b"3", b"b"):
        state["mode"] = {b"1": "wire", b"2": "offset", b"3": "stencil", b"b": "both"}[key]
    elif key == b" ":
        if state["paused_at"] is None:
            state["paused_at"] = time.time()
        else:
            state["start"] += time.time() - state["paused_at"]
            state["paused_at"] = None
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1.0)
    glClearStencil(0)
    glEnable(GL_DEPTH_TEST)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(720, 360)
glutCreateWindow(b"Aufgabe 4.4: Hidden Lines (links Polygon Offset, rechts Stencil Buffer)")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
