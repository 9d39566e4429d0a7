# reference: frames=1 size=200x150
"""Aufgabe 5.6 (Weihnachtsbeleuchtung): a winter scene lit by eight light sources.

A house and a Christmas tree stand on a snow field in front of the sky.  The sun moves
along its arc over the sky (LIGHT0, a positional light far away), so that the scene is
lit from changing directions and the sky darkens when the sun is low; six coloured
bulbs on the tree are point lights with quadratic attenuation (LIGHT1..LIGHT6) that
colour the snow around the tree, and a spotlight over the door (LIGHT7) throws a warm
cone onto the path.  The bulbs, the star and the windows glow by their emission colour.
The snow field is a fine grid, so that the bulbs' small pools of light show under
Gouraud shading.

    python -m softgl run examples/aufgabe_5_6_weihnachtsbeleuchtung.py --frames 90
    keys: n moves the sun on, a starts / stops its motion, l switches the tree lights,
          q quits
"""
import math
import sys
import time

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BULBS = [((0.55, 0.75, 0.35), (1.0, 0.15, 0.1)), ((-0.5, 1.05, 0.4), (0.2, 0.4, 1.0)),
         ((0.35, 1.45, 0.45), (1.0, 0.8, 0.1)), ((-0.35, 0.55, 0.6), (0.2, 1.0, 0.3)),
         ((0.0, 1.9, 0.3), (1.0, 0.3, 0.9)), ((-0.6, 0.8, -0.2), (0.1, 0.9, 1.0))]
TREE = (1.6, 0.0, 0.6)            # where the tree stands
state = {"sun": 40.0, "moving": True, "last": time.time(), "bulbs": True}


def sun_position():
    """The sun on its arc (a little in front of the scene, so that it lights the fronts):
    angle 0 rises on the left, 180 sets on the right."""
    a = math.radians(state["sun"])
    return [-12.0 * math.cos(a), 10.0 * math.sin(a) - 1.0, 3.0, 1.0]


def daylight():
    """How high the sun stands, 0 (below the horizon) .. 1 (noon)."""
    return max(0.0, math.sin(math.radians(state["sun"])))


def material(diffuse, emission=(0.0, 0.0, 0.0), specular=(0.0, 0.0, 0.0), shininess=10.0):
    glMaterialfv(GL_FRONT, GL_AMBIENT, list(diffuse) + [1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, list(diffuse) + [1.0])
    glMaterialfv(GL_FRONT, GL_EMISSION, list(emission) + [1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, list(specular) + [1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)


def sky():
    """The backdrop: unlit, bluer and brighter the higher the sun stands."""
    d = daylight()
    glDisable(GL_LIGHTING)
    glBegin(GL_QUADS)
    glColor3f(0.05 + 0.35 * d, 0.05 + 0.45 * d, 0.15 + 0.6 * d)
    glVertex3f(-14.0, -1.0, -9.0)
    glVertex3f(14.0, -1.0, -9.0)
    glColor3f(0.0, 0.02 + 0.2 * d, 0.08 + 0.5 * d)
    glVertex3f(14.0, 9.0, -9.0)
    glVertex3f(-14.0, 9.0, -9.0)
    glEnd()
    glEnable(GL_LIGHTING)


def snow_field(n=28, size=7.0):
    material((0.85, 0.88, 0.95), specular=(0.3, 0.3, 0.3), shininess=30.0)
    glNormal3f(0.0, 1.0, 0.0)
    step = 2.0 * size / n
    for i in range(n):
        z0, z1 = -size + i * step, -size + (i + 1) * step
        glBegin(GL_QUAD_STRIP)
        for j in range(n + 1):
            x = -size + j * step
            glVertex3f(x, 0.0, z1)
            glVertex3f(x, 0.0, z0)
        glEnd()


def house():
    glPushMatrix()
    glTranslatef(-1.6, 0.0, -0.5)
    material((0.7, 0.45, 0.3))
    glPushMatrix()                         # the walls: a 2 x 1.4 x 1.6 box
    glTranslatef(0.0, 0.7, 0.0)
    glScalef(2.0, 1.4, 1.6)
    glutSolidCube(1.0)
    glPopMatrix()
    material((0.55, 0.12, 0.1))            # the roof: two slopes and two gables
    glBegin(GL_QUADS)
    glNormal3f(0.0, 0.64, 0.77)
    glVertex3f(-1.1, 1.4, 0.9)
    glVertex3f(1.1, 1.4, 0.9)
    glVertex3f(1.1, 2.15, 0.0)
    glVertex3f(-1.1, 2.15, 0.0)
    glNormal3f(0.0, 0.64, -0.77)
    glVertex3f(1.1, 1.4, -0.9)
    glVertex3f(-1.1, 1.4, -0.9)
    glVertex3f(-1.1, 2.15, 0.0)
    glVertex3f(1.1, 2.15, 0.0)
    glEnd()
    glBegin(GL_TRIANGLES)
    for x, nx in ((1.0, 1.0), (-1.0, -1.0)):
        glNormal3f(nx, 0.0, 0.0)
        glVertex3f(x, 1.4, 0.8 * nx)
        glVertex3f(x, 1.4, -0.8 * nx)
        glVertex3f(x, 2.15, 0.0)
    glEnd()
    # door and two windows, just in front of the wall; the windows glow
    glNormal3f(0.0, 0.0, 1.0)
    for x0, y0, x1, y1, glow in ((-0.2, 0.0, 0.2, 0.75, False), (-0.8, 0.6, -0.45, 0.95, True),
                                 (0.45, 0.6, 0.8, 0.95, True)):
        if glow:
            material((0.2, 0.2, 0.1), emission=(0.95, 0.8, 0.35))
        else:
            material((0.3, 0.18, 0.1))
        glBegin(GL_QUADS)
        glVertex3f(x0, y0, 0.81)
        glVertex3f(x1, y0, 0.81)
        glVertex3f(x1, y1, 0.81)
        glVertex3f(x0, y1, 0.81)
        glEnd()
    glPopMatrix()


def tree():
    glPushMatrix()
    glTranslatef(*TREE)
    quadric = gluNewQuadric()
    glPushMatrix()
    glRotatef(-90.0, 1.0, 0.0, 0.0)        # GLU's cylinders and GLUT's cones point along z
    material((0.35, 0.2, 0.1))
    gluCylinder(quadric, 0.12, 0.12, 0.4, 10, 1)
    material((0.1, 0.45, 0.15), specular=(0.1, 0.2, 0.1), shininess=8.0)
    for base, height, z in ((0.8, 1.0, 0.3), (0.62, 0.9, 0.85), (0.42, 0.8, 1.35)):
        glPushMatrix()
        glTranslatef(0.0, 0.0, z)
        glutSolidCone(base, height, 16, 4)
        glPopMatrix()
    glPopMatrix()
    gluDeleteQuadric(quadric)
    for (x, y, z), color in BULBS:
        glow = color if state["bulbs"] else tuple(0.2 * c for c in color)
        material((0.1, 0.1, 0.1), emission=glow)
        glPushMatrix()
        glTranslatef(x, y, z)
        glutSolidSphere(0.06, 8, 6)
        glPopMatrix()
    material((0.3, 0.3, 0.1), emission=(1.0, 0.9, 0.3))
    glPushMatrix()
    glTranslatef(0.0, 2.2, 0.0)
    glutSolidSphere(0.11, 8, 6)
    glPopMatrix()
    glPopMatrix()


def place_lights():
    """Light positions go through the viewing transformation (set just before)."""
    d = daylight()
    warm = 0.5 + 0.5 * d                   # the low sun is reddish
    glLightfv(GL_LIGHT0, GL_POSITION, sun_position())
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [d, d * warm, d * warm * warm, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [d, d, d, 1.0])
    for i, ((x, y, z), color) in enumerate(BULBS):
        light = GL_LIGHT1 + i
        glLightfv(light, GL_POSITION, [TREE[0] + x, TREE[1] + y, TREE[2] + z, 1.0])
        if state["bulbs"]:
            glEnable(light)
        else:
            glDisable(light)
    glLightfv(GL_LIGHT7, GL_POSITION, [-1.6, 1.3, 0.9, 1.0])
    glLightfv(GL_LIGHT7, GL_SPOT_DIRECTION, [0.0, -1.0, 0.8])


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 2.6, 7.5, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0)
    place_lights()
    sky()
    # the sun's disc, on its arc
    x, y, z, _ = sun_position()
    glPushMatrix()
    glTranslatef(x * 0.7, y * 0.7, -8.5)
    material((0.0, 0.0, 0.0), emission=(1.0, 0.9 * (0.5 + 0.5 * daylight()), 0.5))
    glutSolidSphere(0.5, 16, 10)
    glPopMatrix()
    snow_field()
    house()
    tree()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(max(h, 1)), 1.0, 40.0)
    glMatrixMode(GL_MODELVIEW)


def idle():
    now = time.time()
    if state["moving"]:
        state["sun"] = (state["sun"] + 30.0 * (now - state["last"])) % 200.0
    state["last"] = now
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"n":
        state["sun"] = (state["sun"] + 15.0) % 200.0
    elif key == b"a":
        state["moving"] = not state["moving"]
    elif key == b"l":
        state["bulbs"] = not state["bulbs"]
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_NORMALIZE)                 # the scaled cube's normals
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.08, 0.08, 0.12, 1.0])
    glEnable(GL_LIGHT0)
    for i, (_, color) in enumerate(BULBS):
        light = GL_LIGHT1 + i
        glLightfv(light, GL_DIFFUSE, list(color) + [1.0])
        glLightfv(light, GL_SPECULAR, list(color) + [1.0])
        glLightf(light, GL_CONSTANT_ATTENUATION, 0.2)
        glLightf(light, GL_QUADRATIC_ATTENUATION, 3.0)
    glEnable(GL_LIGHT7)
    glLightfv(GL_LIGHT7, GL_DIFFUSE, [1.0, 0.75, 0.4, 1.0])
    glLightfv(GL_LIGHT7, GL_SPECULAR, [0.0, 0.0, 0.0, 1.0])
    glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 35.0)
    glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 6.0)
    glLightf(GL_LIGHT7, GL_LINEAR_ATTENUATION, 0.3)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(480, 360)
glutCreateWindow(b"Aufgabe 5.6: Weihnachtsbeleuchtung")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
