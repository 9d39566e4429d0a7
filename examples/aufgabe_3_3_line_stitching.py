# reference: frames=1 size=256x128
"""Aufgabe 3.3 (Line-Stitching): a room of four walls on a floor plate, every polygon filled
in a colour and outlined in black, with the depth buffer on.

Lines and polygons are rasterized by different algorithms (§3.2, §4.2.4): along an edge the
outline and the filled polygon have nearly the same depth, and at each pixel either one may
win the depth test.  The black outlines come out broken, as if stitched (left half).  The
wider the line, the worse: a wide line keeps the depth of its centre across its whole width,
while the polygon's depth changes under it.  The cure (right half) is a polygon offset on
the filled polygons, glPolygonOffset(factor, units) with GL_POLYGON_OFFSET_FILL, which
pushes them back by factor * m + units * r (m the polygon's largest depth slope, r the
smallest resolvable depth step); the factor grows with the line width.  The floor plate is
larger than the room, so that it sticks out at two sides.

    python -m softgl run examples/aufgabe_3_3_line_stitching.py --frames 90 --output st%03d.png
    keys: 1-9 line width, + / - wider / narrower, u without offset (unschoen), n with offset
          (schoen), b both side by side, arrow keys turn the room, space stops / starts the
          rotation, q quits; the right mouse button opens the same choices as a menu
"""
import sys
import time

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

FLOOR = ((-1.3, 0.0, -1.3), (1.8, 0.0, -1.3), (1.8, 0.0, 1.8), (-1.3, 0.0, 1.8))
HEIGHT = 0.9
WALLS = (  # (corners, colour): back, right, front, left
    (((-1.0, 0.0, -1.0), (1.0, 0.0, -1.0), (1.0, HEIGHT, -1.0), (-1.0, HEIGHT, -1.0)),
     (0.95, 0.55, 0.45)),
    (((1.0, 0.0, -1.0), (1.0, 0.0, 1.0), (1.0, HEIGHT, 1.0), (1.0, HEIGHT, -1.0)),
     (0.55, 0.75, 0.95)),
    (((1.0, 0.0, 1.0), (-1.0, 0.0, 1.0), (-1.0, HEIGHT, 1.0), (1.0, HEIGHT, 1.0)),
     (0.95, 0.85, 0.45)),
    (((-1.0, 0.0, 1.0), (-1.0, 0.0, -1.0), (-1.0, HEIGHT, -1.0), (-1.0, HEIGHT, 1.0)),
     (0.65, 0.9, 0.6)),
)
FLOOR_COLOUR = (0.75, 0.72, 0.8)

state = {"width": 3, "mode": "both", "yaw": 0.0, "pitch": 32.0, "spinning": True,
         "start": time.time(), "stopped_at": None, "size": (400, 200)}
MENU_UGLY, MENU_NICE, MENU_BOTH = 100, 101, 102


def spin():
    """Degrees turned by the automatic rotation: 12 per second."""
    now = time.time() if state["stopped_at"] is None else state["stopped_at"]
    return 12.0 * (now - state["start"])


def quad(corners):
    glBegin(GL_QUADS)
    for corner in corners:
        glVertex3f(*corner)
    glEnd()


def room(nice):
    """Every polygon filled in its colour, then its outer edge in black."""
    width = state["width"]
    if nice:
        glEnable(GL_POLYGON_OFFSET_FILL)
        glPolygonOffset(1.0 + 0.5 * width, 1.0)       # wider lines need a larger factor
    glColor3f(*FLOOR_COLOUR)
    quad(FLOOR)
    for corners, colour in WALLS:
        glColor3f(*colour)
        quad(corners)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glLineWidth(float(width))
    glColor3f(0.0, 0.0, 0.0)
    quad(FLOOR)
    for corners, _ in WALLS:
        quad(corners)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glLineWidth(1.0)


def view(x, y, w, h, nice):
    glViewport(x, y, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(max(h, 1)), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.1, -6.0)
    glRotatef(state["pitch"], 1.0, 0.0, 0.0)
    glRotatef(state["yaw"] + 20.0 + spin(), 0.0, 1.0, 0.0)
    room(nice)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    w, h = state["size"]
    if state["mode"] == "both":
        view(0, 0, w // 2, h, False)
        view(w // 2, 0, w - w // 2, h, True)
    else:
        view(0, 0, w, h, state["mode"] == "nice")
    glutSwapBuffers()


def reshape(w, h):
    state["size"] = (w, max(h, 1))


def idle():
    if state["spinning"]:
        glutPostRedisplay()


def toggle_spin():
    if state["spinning"]:
        state["stopped_at"] = time.time()
    else:
        state["start"] += time.time() - state["stopped_at"]
        state["stopped_at"] = None
    state["spinning"] = not state["spinning"]


def keyboard(key, x, y):
    if key in b"123456789" and len(key) == 1:
        state["width"] = int(key)
    elif key == b"+":
        state["width"] = min(9, state["width"] + 1)
    elif key == b"-":
        state["width"] = max(1, state["width"] - 1)
    elif key in (b"u", b"n", b"b"):
        state["mode"] = {b"u": "ugly", b"n": "nice", b"b": "both"}[key]
    elif key == b" ":
        toggle_spin()
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def special(key, x, y):
    if key == GLUT_KEY_LEFT:
        state["yaw"] -= 5.0
    elif key == GLUT_KEY_RIGHT:
        state["yaw"] += 5.0
    elif key == GLUT_KEY_UP:
        state["pitch"] = min(89.0, state["pitch"] + 5.0)
    elif key == GLUT_KEY_DOWN:
        state["pitch"] = max(-89.0, state["pitch"] - 5.0)
    glutPostRedisplay()


def menu(value):
    if 1 <= value <= 9:
        state["width"] = value
    else:
        state["mode"] = {MENU_UGLY: "ugly", MENU_NICE: "nice", MENU_BOTH: "both"}[value]
    glutPostRedisplay()
    return 0


def init():
    glClearColor(1.0, 1.0, 1.0, 1.0)
    glEnable(GL_DEPTH_TEST)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(800, 400)
glutCreateWindow(b"Aufgabe 3.3: Line-Stitching")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
widths = glutCreateMenu(menu)
for width in range(1, 10):
    glutAddMenuEntry(("Linienbreite %d  [%d]" % (width, width)).encode(), width)
glutCreateMenu(menu)
glutAddMenuEntry(b"unschoen: ohne Polygon Offset  [u]", MENU_UGLY)
glutAddMenuEntry(b"schoen: mit Polygon Offset  [n]", MENU_NICE)
glutAddMenuEntry(b"beide nebeneinander  [b]", MENU_BOTH)
glutAddSubMenu(b"Linienbreite", widths)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutMainLoop()
