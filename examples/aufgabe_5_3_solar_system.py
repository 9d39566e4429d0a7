# reference: frames=6 size=200x150
"""Aufgabe 5.3 (Sonnensystem): a sun, two planets, one of them with a moon.

The planets circle the sun, the moon circles its planet.  The sun is the only light
source: a positional light placed at the sun's centre after the viewing transformation,
so it lights the side of each body that faces the sun.  The sun itself is lit by nothing
(it is inside its own light); it glows through its emission colour (GL_EMISSION).  The
right mouse button opens a menu that shows each body as a wire frame or as a solid.

    python -m softgl run examples/aufgabe_5_3_solar_system.py --frames 90 --output sun%03d.png
    keys: space pauses, w toggles all bodies between wire frame and solid, q quits
"""
import sys
import time

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BODIES = ["sun", "planet 1", "planet 2", "moon"]
state = {"start": time.time(), "paused_at": None, "wire": {name: False for name in BODIES}}


def days():
    """Simulated time in days: 20 days per second."""
    now = state["paused_at"] if state["paused_at"] is not None else time.time()
    return (now - state["start"]) * 20.0


def material(diffuse, specular=(0.0, 0.0, 0.0, 1.0), shininess=0.0, emission=(0, 0, 0, 1)):
    glMaterialfv(GL_FRONT, GL_AMBIENT, [0.3 * c for c in diffuse[:3]] + [1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)
    glMaterialfv(GL_FRONT, GL_EMISSION, emission)


def sphere(name, radius, slices, stacks):
    if state["wire"][name]:
        glutWireSphere(radius, slices, stacks)
    else:
        glutSolidSphere(radius, slices, stacks)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 5.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    # the light sits in the sun: its position goes through the viewing transformation
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 0.0, 1.0])
    d = days()
    # the sun: emission only, so that it glows whatever the light does
    material((0.0, 0.0, 0.0, 1.0), emission=(1.0, 0.85, 0.3, 1.0))
    glPushMatrix()
    glRotatef(d * 360.0 / 25.0, 0.0, 1.0, 0.0)            # rotates once in 25 days
    sphere("sun", 1.0, 24, 16)
    glPopMatrix()
    # planet 1: close, fast, red
    material((0.8, 0.35, 0.25, 1.0), (0.3, 0.3, 0.3, 1.0), 20.0)
    glPushMatrix()
    glRotatef(d * 360.0 / 88.0, 0.0, 1.0, 0.0)
    glTranslatef(2.2, 0.0, 0.0)
    sphere("planet 1", 0.3, 16, 12)
    glPopMatrix()
    # planet 2 with its moon: the moon's orbit is set up in the planet's frame
    glPushMatrix()
    glRotatef(d * 360.0 / 365.0, 0.0, 1.0, 0.0)
    glTranslatef(4.2, 0.0, 0.0)
    glPushMatrix()
    glRotatef(d * 360.0, 0.0, 1.0, 0.0)                   # a day
    material((0.25, 0.45, 0.9, 1.0), (0.5, 0.5, 0.5, 1.0), 40.0)
    sphere("planet 2", 0.5, 20, 14)
    glPopMatrix()
    glRotatef(d * 360.0 / 27.3, 0.0, 1.0, 0.0)
    glTranslatef(0.9, 0.0, 0.0)
    material((0.7, 0.7, 0.65, 1.0))
    sphere("moon", 0.15, 12, 8)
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


def choose(value):
    name = BODIES[value]
    state["wire"][name] = not state["wire"][name]
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b" ":
        if state["paused_at"] is None:
            state["paused_at"] = time.time()
        else:
            state["start"] += time.time() - state["paused_at"]
            state["paused_at"] = None
    elif key == b"w":
        wire = not all(state["wire"].values())
        for name in BODIES:
            state["wire"][name] = wire
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(0.0, 0.0, 0.05, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.05, 0.05, 0.05, 1.0])
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [1.0, 0.95, 0.85, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightfv(GL_LIGHT0, GL_AMBIENT, [0.1, 0.1, 0.1, 1.0])


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"Aufgabe 5.3: Sonnensystem")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutCreateMenu(choose)
for i, body in enumerate(BODIES):
    glutAddMenuEntry(("%s: wire frame / solid" % body).encode(), i)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutMainLoop()
