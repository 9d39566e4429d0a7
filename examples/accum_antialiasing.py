# reference: frames=1 size=256x128
"""Scene antialiasing with the accumulation buffer (§4.4, §3.3): the scene is drawn several
times, each time through a projection moved by a fraction of a pixel (jittering), and the
pictures are averaged in the accumulation buffer:

    glClearAccum(background); glClear(GL_ACCUM_BUFFER_BIT)
    for each of the N jitter offsets:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        acc_perspective(..., dx, dy)          # the frustum moved by (dx, dy) pixels
        draw the scene
        glAccum(GL_ACCUM, 1.0 / N)
    glAccum(GL_RETURN, 1.0)

Every pixel then holds the mean over N sample positions inside it: an area sampling of the
whole scene, edges, intersections and all, at N times the cost of one picture.  The offsets
are a Hammersley point set (x = (i + 1/2) / N, y = the bit-reversed i), so that no two
samples share a row or a column of the N x N grid.  The window needs GLUT_ACCUM.

Left: one picture, aliased.  Right: N = 8 jittered pictures averaged (the left view is drawn
in every pass too, without jitter, so it passes through the accumulation buffer unchanged).

    python -m softgl run examples/accum_antialiasing.py --output accum.png
    python -m softgl run examples/accum_antialiasing.py --dump-buffers buffers/   # + accum
    keys: + / - more / fewer passes (1, 2, 4, 8, 16, 32), f full window / side by side, q quits
"""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BACKGROUND = (0.08, 0.1, 0.16, 1.0)
PASS_CHOICES = (1, 2, 4, 8, 16, 32)
FOVY, NEAR, FAR = 30.0, 1.0, 20.0
state = {"passes": 8, "full": False, "size": (320, 160)}


def radical_inverse(i):
    """i's binary digits mirrored behind the point: 1 -> 0.5, 2 -> 0.25, 3 -> 0.75, ..."""
    value, scale = 0.0, 0.5
    while i:
        if i & 1:
            value += scale
        i >>= 1
        scale *= 0.5
    return value


def jitter(n):
    """n offsets in pixels, inside the pixel around its centre (a Hammersley set)."""
    return [((i + 0.5) / n - 0.5, radical_inverse(i) + 0.5 / n - 0.5) for i in range(n)]


def acc_frustum(left, right, bottom, top, near, far, pixdx, pixdy, width, height):
    """glFrustum with the picture moved by (pixdx, pixdy) pixels of a width x height view."""
    dx = -pixdx * (right - left) / width
    dy = -pixdy * (top - bottom) / height
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, near, far)


def acc_perspective(fovy, aspect, near, far, pixdx, pixdy, width, height):
    """gluPerspective with the picture moved by (pixdx, pixdy) pixels."""
    top = near * math.tan(math.radians(fovy) / 2.0)
    right = top * aspect
    acc_frustum(-right, right, -top, top, near, far, pixdx, pixdy, width, height)


def material(r, g, b, shininess=40.0):
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [r, g, b, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [0.3, 0.3, 0.3, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)


def scene():
    """A torus, a cube, a sphere, a cone and an octahedron, lit by one light."""
    glLightfv(GL_LIGHT0, GL_POSITION, [2.0, 3.0, 4.0, 0.0])
    glPushMatrix()
    glTranslatef(-0.9, 0.55, 0.0)
    glRotatef(55.0, 1.0, 0.2, 0.0)
    material(0.85, 0.55, 0.15)
    glutSolidTorus(0.17, 0.55, 16, 32)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.9, 0.6, -0.6)
    glRotatef(30.0, 1.0, 1.0, 0.0)
    material(0.25, 0.55, 0.9)
    glutSolidCube(0.75)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(0.0, -0.5, 0.3)
    material(0.85, 0.85, 0.8, 80.0)
    glutSolidSphere(0.5, 24, 16)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(-1.25, -0.75, -0.4)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    material(0.3, 0.8, 0.35)
    glutSolidCone(0.35, 0.9, 16, 4)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.2, -0.6, 0.2)
    glRotatef(25.0, 0.0, 1.0, 1.0)
    glScalef(0.5, 0.5, 0.5)
    material(0.85, 0.3, 0.55)
    glutSolidOctahedron()
    glPopMatrix()


def view(x, y, w, h, pixdx, pixdy):
    glViewport(x, y, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    acc_perspective(FOVY, w / float(h), NEAR, FAR, pixdx, pixdy, w, h)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -8.0)
    glRotatef(15.0, 1.0, 0.0, 0.0)
    scene()


def display():
    w, h = state["size"]
    n = state["passes"]
    glClearAccum(*BACKGROUND)
    glClear(GL_ACCUM_BUFFER_BIT)
    for dx, dy in jitter(n):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        if state["full"]:
            view(0, 0, w, h, dx, dy)
        else:
            view(0, 0, w // 2, h, 0.0, 0.0)             # aliased, the same in every pass
            view(w // 2, 0, w - w // 2, h, dx, dy)      # jittered
        glAccum(GL_ACCUM, 1.0 / n)
    glAccum(GL_RETURN, 1.0)
    glutSwapBuffers()


def reshape(w, h):
    state["size"] = (w, max(h, 1))


def keyboard(key, x, y):
    i = PASS_CHOICES.index(state["passes"])
    if key == b"+":
        state["passes"] = PASS_CHOICES[min(i + 1, len(PASS_CHOICES) - 1)]
    elif key == b"-":
        state["passes"] = PASS_CHOICES[max(i - 1, 0)]
    elif key == b"f":
        state["full"] = not state["full"]
    elif key in (b"q", b"\x1b"):
        sys.exit(0)
    glutPostRedisplay()


def init():
    glClearColor(*BACKGROUND)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)
    # Light and materials keep every colour below full intensity: Mesa's 16-bit accumulation
    # buffer wraps around when N passes of 1/N of a fully saturated channel add up to 1.
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0.15, 0.15, 0.15, 1.0])


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM)
glutInitWindowSize(640, 320)
glutCreateWindow(b"Scene antialiasing with the accumulation buffer")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
